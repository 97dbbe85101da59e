#include <QtTest>

#include "grid/grid_view.h"
#include "grid/occupancy_grid.h"
#include "grid/tiled_grid.h"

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

    // A grid whose size is not a multiple of the tile size: edge tiles are clipped.
    static OccupancyGrid patterned() {
        OccupancyGrid g(GridInfo{0.05, -1.0, 2.0, 70, 45}, kUnknown, 16);
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x)
                g.set(x, y, static_cast<std::int8_t>((x * 7 + y * 3) % 102 - 1));
        return g;
    }
    void tiledGridHoldsEveryCell() {
        const OccupancyGrid g = patterned();
        const TiledGrid t(g, nullptr, 16);
        QCOMPARE(t.tilesX(), 5);
        QCOMPARE(t.tilesY(), 3);
        QCOMPARE(t.tileRect(4, 2), (CellRect{64, 32, 70, 45}));
        QCOMPARE(t.tile(4, 2).size(), std::size_t(6 * 13));
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x) QCOMPARE(t.at(x, y), g.at(x, y));
        QVERIFY(t.toGrid() == g);
        QCOMPARE(t.valueAtWorld(g.info().cellCenterX(69), g.info().cellCenterY(44)), g.at(69, 44));
        QCOMPARE(t.valueAtWorld(-1.01, 2.0), kUnknown);
        const GridView flat(g), tiled(t);
        QCOMPARE(flat.at({33, 21}), tiled.at({33, 21}));
        QCOMPARE(tiled.valueOr({70, 0}), kUnknown);
        QVERIFY(TiledGrid(OccupancyGrid()).empty());
    }
    void tiledSnapshotSharesUnchangedTiles() {
        OccupancyGrid g = patterned();
        const TiledGrid a(g, nullptr, 16);
        QVERIFY(a.changedSince(nullptr).all());
        QCOMPARE(a.bytesNotIn(nullptr), g.info().cellCount());
        // The same cells: every tile shared, nothing carried.
        const TiledGrid same(g, &a, 16);
        QVERIFY(!same.changedSince(&a).any());
        QCOMPARE(same.bytesNotIn(&a), std::size_t(0));
        // Two cells in two tiles (one a clipped edge tile) change: those two are new, their
        // neighbours still shared, and the old snapshot is untouched.
        const std::int8_t old = g.at(20, 5);
        g.set(20, 5, old == 100 ? 0 : 100);
        g.set(69, 44, 55);
        const TiledGrid b(g, &a, 16);
        const DirtyTiles d = b.changedSince(&a);
        QCOMPARE(d.count(), 2);
        QVERIFY(d.isDirty(1, 0) && d.isDirty(4, 2));
        QCOMPARE(b.bytesNotIn(&a), std::size_t(16 * 16 + 6 * 13));
        QCOMPARE(a.at(20, 5), old);
        QCOMPARE(b.at(20, 5), g.at(20, 5));
        QVERIFY(b.toGrid() == g);
        // Pointer identity holds across snapshots that are not consecutive.
        const TiledGrid c(g, &b, 16);
        QCOMPARE(c.changedSince(&a).count(), 2);
        // Another geometry or tile size shares nothing.
        const OccupancyGrid grown = g.reembedded(GridInfo{0.05, -1.5, 2.0, 80, 45});
        QVERIFY(TiledGrid(grown, &b, 16).changedSince(&b).all());
        QVERIFY(TiledGrid(g, &b, 32).changedSince(&b).all());
        QCOMPARE(TiledGrid(g, &b, 32).bytesNotIn(&b), g.info().cellCount());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TiledGrid(g, nullptr, 0));
    }
};

QTEST_APPLESS_MAIN(TstGrid)
#include "tst_grid.moc"
