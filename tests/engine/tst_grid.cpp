#include <QtTest>

#include "grid/occupancy_grid.h"

using namespace augmap;

class TstGrid : public QObject {
    Q_OBJECT
private slots:
    void worldCellRoundTrip() {
        GridInfo info{0.05, -3.0, 2.0, 100, 80};
        const CellIndex c = info.worldToCell(-3.0 + 0.05 * 10.5, 2.0 + 0.05 * 7.2);
        QCOMPARE(c.x, 10);
        QCOMPARE(c.y, 7);
        QCOMPARE(info.worldToCell(info.cellCenterX(42), info.cellCenterY(17)), (CellIndex{42, 17}));
        QVERIFY(!info.contains(info.worldToCell(-3.01, 2.0)));
        // The world-lattice cell is independent of the grid origin.
        GridInfo shifted{0.05, -8.0, -1.0, 300, 300};
        const WorldCell w = info.toWorldCell({42, 17});
        const CellIndex in_shifted = shifted.fromWorldCell(w);
        QCOMPARE(shifted.cellCenterX(in_shifted.x), info.cellCenterX(42));
        QCOMPARE(shifted.cellCenterY(in_shifted.y), info.cellCenterY(17));
    }
    void rowOrderIsRosOrder() {
        GridInfo info{0.1, 0, 0, 4, 3};
        QCOMPARE(info.index({1, 2}), std::size_t(9));
        QCOMPARE(info.cellAt(9), (CellIndex{1, 2}));
    }
    void dirtyTracking() {
        GridInfo info{0.05, 0, 0, 600, 300};
        OccupancyGrid g(info, kUnknown, 256);
        QVERIFY(g.dirty().all());
        g.clearDirty();
        QVERIFY(!g.dirty().any());
        g.set(300, 10, 100);
        QCOMPARE(g.dirty().count(), 1);
        QVERIFY(g.dirty().isDirty(1, 0));
        g.clearDirty();
        g.set(300, 10, 100);  // same value: nothing changes
        QVERIFY(!g.dirty().any());
        g.markDirty({250, 250, 520, 260});
        QCOMPARE(g.dirty().count(), 6);  // x tiles 0..2, y tiles 0..1
        QCOMPARE(g.dirty().tileRect(2, 1), (CellRect{512, 256, 600, 300}));
    }
    void markDifferences() {
        GridInfo info{0.05, 0, 0, 600, 600};
        OccupancyGrid a(info, 0);
        OccupancyGrid b = a;
        b.mutableData()[info.index({520, 300})] = 100;
        const DirtyTiles d = changedTiles(b, &a, 256);
        QCOMPARE(d.count(), 1);
        QVERIFY(d.isDirty(2, 1));
        QVERIFY(changedTiles(b, nullptr, 256).all());
        QVERIFY(changedTiles(b, &b, 256).count() == 0);
    }
    void reembedKeepsWorldPositions() {
        GridInfo info{0.05, 0.0, 0.0, 10, 10};
        OccupancyGrid g(info, 0);
        g.set(3, 4, 100);
        GridInfo grown{0.05, -0.5, -0.25, 40, 30};
        const OccupancyGrid e = g.reembedded(grown);
        QCOMPARE(e.valueAtWorld(info.cellCenterX(3), info.cellCenterY(4)), std::int8_t(100));
        QCOMPARE(e.valueAtWorld(info.cellCenterX(2), info.cellCenterY(4)), std::int8_t(0));
        QCOMPARE(e.at(0, 0), kUnknown);
    }
    void rejectsBadGeometry() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, OccupancyGrid(GridInfo{0.0, 0, 0, 3, 3}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, OccupancyGrid(GridInfo{0.05, 0, 0, -1, 3}));
    }
};

QTEST_APPLESS_MAIN(TstGrid)
#include "tst_grid.moc"
