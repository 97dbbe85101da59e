// Table I exhaustively: every robot value g in -1..100 with every edit u in {0, 100, -100}.
#include <QtTest>

#include "merge/edit_layer.h"
#include "merge/merge_rule.h"

using namespace augmap;

class TstMergeRule : public QObject {
    Q_OBJECT
private slots:
    void tableExhaustive() {
        int checked = 0;
        for (int g = -1; g <= 100; ++g) {
            for (int u : {0, 100, -100}) {
                // Expected values written row by row from DESIGN.md's table.
                int m = 0, h = 0;
                if (g == -1) {
                    if (u == 0) {
                        m = -1;
                        h = 0;
                    }
                    if (u == 100) {
                        m = 100;
                        h = 100;
                    }
                    if (u == -100) {
                        m = -1;
                        h = 0;
                    }
                } else if (g < 60) {
                    if (u == 0) {
                        m = 0;
                        h = 0;
                    }
                    if (u == 100) {
                        m = 100;
                        h = 100;
                    }
                    if (u == -100) {
                        m = 0;
                        h = -100;
                    }
                } else {
                    if (u == 0) {
                        m = 100;
                        h = 100;
                    }
                    if (u == 100) {
                        m = 100;
                        h = 100;
                    }
                    if (u == -100) {
                        m = 0;
                        h = -100;
                    }
                }
                const MergedCell c = mergeCell(g, u);
                QVERIFY2(c.m == m && c.h == h,
                         qPrintable(QStringLiteral("g=%1 u=%2: got m=%3 h=%4, want m=%5 h=%6")
                                        .arg(g)
                                        .arg(u)
                                        .arg(c.m)
                                        .arg(c.h)
                                        .arg(m)
                                        .arg(h)));
                ++checked;
            }
        }
        QCOMPARE(checked, 102 * 3);
    }
    // augmap's extension of Table I (DESIGN.md): u = -1 forces the cell unknown, m = h = -1.
    void forcedUnknownRow() {
        QVERIFY(isValidEdit(kEditUnknown));
        for (int g = -1; g <= 100; ++g)
            QVERIFY2(mergeCell(g, -1) == (MergedCell{-1, -1}), qPrintable(QString::number(g)));
        EditLayer u(0.05);
        u.set({3, 4}, -1);
        QCOMPARE(u.get({3, 4}), kEditUnknown);
        OccupancyGrid grid({0.05, 0.0, 0.0, 2, 1}, 0);
        grid.set(1, 0, -1);
        QCOMPARE(EditLayer::fromGrid(grid).get(grid.info().toWorldCell({1, 0})), kEditUnknown);
    }
    void thresholdBoundary() {
        QCOMPARE(mergeCell(59, 0).h, std::int8_t(0));
        QCOMPARE(mergeCell(60, 0).h, std::int8_t(100));
    }
    void isConstexpr() {
        static_assert(mergeCell(-1, 100) == MergedCell{100, 100});
        static_assert(mergeCell(80, -100) == MergedCell{0, -100});
        static_assert(!isValidEdit(50) && isValidEdit(-100) && !isValidOccupancy(101));
    }
};

QTEST_APPLESS_MAIN(TstMergeRule)
#include "tst_merge_rule.moc"
