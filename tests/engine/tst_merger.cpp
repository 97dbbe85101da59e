// Merger: first step, U persistence, incremental changes, growth and origin shifts.
#include <QtTest>

#include "merge/merger.h"

using namespace augmap;

namespace {
OccupancyGrid makeRobotMap(const GridInfo& info) {
    OccupancyGrid g(info, kUnknown);
    for (int y = 0; y < info.height; ++y)
        for (int x = 0; x < info.width; ++x)
            g.set(x, y, static_cast<std::int8_t>((x * 7 + y * 3) % 102 - 1));
    return g;
}
}  // namespace

class TstMerger : public QObject {
    Q_OBJECT
private slots:
    void firstStepIsIdentity() {
        Merger merger;
        const OccupancyGrid g = makeRobotMap({0.05, 1.0, 2.0, 30, 20});
        QVERIFY(!merger.hasEdits());
        const MergeResult r = merger.merge(g);
        QVERIFY(r.m == g);
        QVERIFY(r.h == g);
        QVERIFY(r.edited.empty());
    }
    void everyCellFollowsTheTable() {
        const GridInfo info{0.05, 0.0, 0.0, 102, 3};
        OccupancyGrid g(info, kUnknown);
        for (int x = 0; x < 102; ++x)
            for (int y = 0; y < 3; ++y) g.set(x, y, static_cast<std::int8_t>(x - 1));
        OccupancyGrid u(info, 0);
        for (int x = 0; x < 102; ++x) {
            u.set(x, 1, 100);
            u.set(x, 2, -100);
        }
        Merger merger;
        merger.setEdits(EditLayer::fromGrid(u));
        const MergeResult r = merger.merge(g);
        const int us[3] = {0, 100, -100};
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 102; ++x) {
                const MergedCell want = mergeCell(x - 1, us[y]);
                QCOMPARE(r.m.at(x, y), want.m);
                QCOMPARE(r.h.at(x, y), want.h);
            }
        QCOMPARE(r.edited.size(), std::size_t(204));
    }
    void lastEditsStayInForce() {
        const GridInfo info{0.05, 0.0, 0.0, 20, 20};
        OccupancyGrid g(info, 0);
        EditLayer u(0.05);
        u.set(info.toWorldCell({5, 5}), 100);
        Merger merger;
        merger.setEdits(u);
        for (int i = 0; i < 100; ++i) {
            g.set(i % 20, (i / 20) % 20, static_cast<std::int8_t>(i % 2 ? 0 : 80));
            g.set(5, 5, 0);  // the robot keeps seeing free space there
            const MergeResult r = merger.merge(g);
            QCOMPARE(r.h.at(5, 5), std::int8_t(100));
            QCOMPARE(r.m.at(5, 5), std::int8_t(100));
        }
    }
    void growthAndOriginShiftKeepEditsInTheWorld() {
        const GridInfo small{0.05, 0.0, 0.0, 40, 40};
        EditLayer u(0.05);
        const CellIndex occ{10, 12}, del{30, 31};
        u.set(small.toWorldCell(occ), 100);
        u.set(small.toWorldCell(del), -100);
        Merger merger;
        merger.setEdits(u);
        // The map grows to the left and down: the origin moves by whole cells.
        const GridInfo grown{0.05, -2.0, -1.5, 200, 150};
        OccupancyGrid g(grown, 100);
        const MergeResult r = merger.merge(g);
        const double ox = small.cellCenterX(occ.x), oy = small.cellCenterY(occ.y);
        const double dx = small.cellCenterX(del.x), dy = small.cellCenterY(del.y);
        QCOMPARE(r.h.valueAtWorld(ox, oy), std::int8_t(100));
        QCOMPARE(r.h.valueAtWorld(dx, dy), std::int8_t(-100));
        QCOMPARE(r.m.valueAtWorld(dx, dy), std::int8_t(0));
        // Neighbours are untouched robot cells.
        QCOMPARE(r.h.valueAtWorld(dx + 0.05, dy), std::int8_t(100));
        QCOMPARE(r.edited.size(), std::size_t(2));
        // An origin that is not a multiple of the resolution still maps each edit to one cell.
        const GridInfo odd{0.05, -1.013, 0.007, 120, 120};
        const MergeResult r2 = merger.merge(OccupancyGrid(odd, 0));
        QCOMPARE(r2.h.valueAtWorld(ox, oy), std::int8_t(100));
        QCOMPARE(r2.h.valueAtWorld(dx, dy), std::int8_t(-100));
        int edited = 0;
        for (auto v : r2.h.data()) edited += v != 0;
        QCOMPARE(edited, 2);
    }
    void editsOutsideTheMapWaitForGrowth() {
        EditLayer u(0.05);
        const GridInfo big{0.05, -5.0, -5.0, 200, 200};
        u.set(big.toWorldCell({5, 5}), 100);
        Merger merger;
        merger.setEdits(u);
        const MergeResult r = merger.merge(OccupancyGrid(GridInfo{0.05, 0, 0, 20, 20}, 0));
        QVERIFY(r.edited.empty());
        const MergeResult r2 = merger.merge(OccupancyGrid(big, 0));
        QCOMPARE(r2.h.at(5, 5), std::int8_t(100));
    }
    void incrementalChanges() {
        const GridInfo info{0.05, 0.0, 0.0, 20, 20};
        Merger merger;
        const EditChange add[] = {{info.toWorldCell({1, 1}), 100},
                                  {info.toWorldCell({2, 2}), -100}};
        merger.applyChanges(add, 0.05);
        QVERIFY(merger.hasEdits());
        QCOMPARE(merger.edits()->size(), std::size_t(2));
        const EditChange drop[] = {{info.toWorldCell({1, 1}), 0}};
        merger.applyChanges(drop, 0.05);
        const MergeResult r = merger.merge(OccupancyGrid(info, 0));
        QCOMPARE(r.h.at(1, 1), std::int8_t(0));
        QCOMPARE(r.h.at(2, 2), std::int8_t(-100));
    }
    void rejectsBadEditValues() {
        EditLayer u(0.05);
        QVERIFY_THROWS_EXCEPTION(EditError, u.set({0, 0}, 50));
        QVERIFY_THROWS_EXCEPTION(EditError, u.set({0, 0}, -2));  // -1 is forced unknown
        OccupancyGrid grid(GridInfo{0.05, 0, 0, 4, 4}, 0);
        grid.set(2, 3, 42);
        try {
            (void)EditLayer::fromGrid(grid);
            QFAIL("fromGrid accepted 42");
        } catch (const EditError& e) {
            QVERIFY(std::string(e.what()).find("(2, 3)") != std::string::npos);
        }
        Merger merger;
        const EditChange bad[] = {{{0, 0}, 100}, {{1, 0}, 7}};
        QVERIFY_THROWS_EXCEPTION(EditError, merger.applyChanges(bad, 0.05));
        QVERIFY(!merger.hasEdits() || merger.edits()->empty());  // all-or-nothing
    }
    void rejectsBadRobotValues() {
        OccupancyGrid g(GridInfo{0.05, 0, 0, 4, 4}, 0);
        g.mutableData()[5] = 101;
        Merger merger;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)merger.merge(g));
    }
    void diffFrom() {
        EditLayer a(0.05), b(0.05);
        a.set({1, 1}, 100);
        a.set({2, 2}, -100);
        b.set({2, 2}, -100);
        b.set({3, 3}, 100);
        auto d = b.diffFrom(a);
        QCOMPARE(d.size(), std::size_t(2));
        EditLayer c = a;
        for (auto& ch : d) c.apply(ch);
        QVERIFY(c == b);
    }
};

QTEST_APPLESS_MAIN(TstMerger)
#include "tst_merger.moc"
