// Operator tools: which cells each one changes, and to what, on the edit layer.
#include <QtTest>

#include <algorithm>
#include <set>
#include <utility>

#include "edit/edit_tools.h"
#include "merge/merger.h"

using namespace augmap;

namespace {

// A 4 m x 3 m grid at 0.05 m whose origin is not on the world lattice.
const GridInfo kInfo{0.05, -1.0125, 0.5, 80, 60};

std::set<std::pair<int, int>> cellsOf(const GridInfo& info, const std::vector<EditChange>& c) {
    std::set<std::pair<int, int>> out;
    for (const EditChange& e : c) {
        const CellIndex i = info.fromWorldCell(e.cell);
        out.insert({i.x, i.y});
    }
    return out;
}

bool allValues(const std::vector<EditChange>& c, int v) {
    return std::all_of(c.begin(), c.end(), [v](const EditChange& e) { return e.value == v; });
}

EditLayer applied(EditLayer layer, const std::vector<EditChange>& c) {
    for (const EditChange& e : c) layer.apply(e);
    return layer;
}

}  // namespace

class TstEditTools : public QObject {
    Q_OBJECT
private slots:
    void brushIsADisc() {
        const EditLayer none(0.05);
        const WorldPoint c{kInfo.cellCenterX(20), kInfo.cellCenterY(20)};
        const auto one = brushChanges(kInfo, c, 0.0, kEditOccupied, none);
        QCOMPARE(one.size(), std::size_t(1));
        QCOMPARE(kInfo.fromWorldCell(one[0].cell), (CellIndex{20, 20}));
        // Radius of 2 cells: centres within 0.101 m: 13 cells (a diamond plus the 4 diagonals).
        const auto disc = brushChanges(kInfo, c, 0.101, kEditFree, none);
        QCOMPARE(disc.size(), std::size_t(13));
        QVERIFY(allValues(disc, kEditFree));
        for (const auto& [x, y] : cellsOf(kInfo, disc))
            QVERIFY((x - 20) * (x - 20) + (y - 20) * (y - 20) <= 4);
        // Painting again changes nothing; another value changes every cell.
        const EditLayer painted = applied(none, disc);
        QVERIFY(brushChanges(kInfo, c, 0.101, kEditFree, painted).empty());
        QCOMPARE(brushChanges(kInfo, c, 0.101, kEditNone, painted).size(), std::size_t(13));
        QVERIFY_THROWS_EXCEPTION(EditError, brushChanges(kInfo, c, 0.101, 50, none));
        QVERIFY_THROWS_EXCEPTION(EditError, brushChanges(kInfo, c, 0.101, 100, EditLayer(0.1)));
    }
    void lineIsUnbrokenAndWide() {
        const EditLayer none(0.05);
        const WorldPoint a{kInfo.cellCenterX(5), kInfo.cellCenterY(5)};
        const WorldPoint b{kInfo.cellCenterX(45), kInfo.cellCenterY(25)};
        const auto thin = lineChanges(kInfo, a, b, 0.0, kEditOccupied, none);
        const auto cells = cellsOf(kInfo, thin);
        QVERIFY(cells.count({5, 5}) && cells.count({45, 25}));
        // 8-connected: every column from 5 to 45 has a cell.
        for (int x = 5; x <= 45; ++x)
            QVERIFY(std::any_of(cells.begin(), cells.end(),
                                [x](const auto& c) { return c.first == x; }));
        QCOMPARE(thin.size(), std::size_t(41));
        // A 0.15 m wall along a row is three cells thick.
        const WorldPoint w0{kInfo.cellCenterX(10), kInfo.cellCenterY(40)};
        const WorldPoint w1{kInfo.cellCenterX(29), kInfo.cellCenterY(40)};
        const auto wall = cellsOf(kInfo, lineChanges(kInfo, w0, w1, 0.15, kEditOccupied, none));
        QCOMPARE(wall.size(), std::size_t(20 * 3));
        for (const auto& [x, y] : wall) QVERIFY(x >= 10 && x <= 29 && y >= 39 && y <= 41);
    }
    void rectangleFilledAndOutline() {
        const EditLayer none(0.05);
        // Corners on cell edges: cells 10..19 x 20..27 have their centres inside.
        const WorldPoint c0{kInfo.origin_x + 10 * 0.05, kInfo.origin_y + 20 * 0.05};
        const WorldPoint c1{kInfo.origin_x + 20 * 0.05, kInfo.origin_y + 28 * 0.05};
        const auto filled = rectangleChanges(kInfo, c1, c0, kEditOccupied, true, none);
        QCOMPARE(filled.size(), std::size_t(10 * 8));
        const auto cells = cellsOf(kInfo, filled);
        QCOMPARE(*cells.begin(), std::make_pair(10, 20));
        QCOMPARE(*cells.rbegin(), std::make_pair(19, 27));
        const auto outline = rectangleChanges(kInfo, c0, c1, kEditOccupied, false, none);
        QCOMPARE(outline.size(), std::size_t(2 * 10 + 2 * 6));
        // A rectangle thinner than a cell still covers one.
        QCOMPARE(rectangleChanges(kInfo, c0, {c0.x + 0.01, c0.y + 0.01}, 100, true, none).size(),
                 std::size_t(1));
    }
    void eraseFreesRobotObstaclesAndDropsMyAdditions() {
        OccupancyGrid g(kInfo, 0);
        g.set(12, 12, 100);
        g.set(13, 12, 80);
        g.set(14, 12, 59);  // free (below 60)
        g.set(15, 12, kUnknown);
        EditLayer u(0.05);
        u.set(kInfo.toWorldCell({14, 12}), kEditOccupied);  // my addition on a free cell
        u.set(kInfo.toWorldCell({13, 12}), kEditFree);      // already erased
        u.set(kInfo.toWorldCell({30, 30}), kEditOccupied);  // outside the region: kept
        const auto c = eraseRectChanges(g, {kInfo.origin_x + 0.5, kInfo.origin_y + 0.5},
                                        {kInfo.origin_x + 0.8, kInfo.origin_y + 0.7}, u);
        const EditLayer after = applied(u, c);
        QCOMPARE(after.get(kInfo.toWorldCell({12, 12})), kEditFree);
        QCOMPARE(after.get(kInfo.toWorldCell({13, 12})), kEditFree);
        QCOMPARE(after.get(kInfo.toWorldCell({14, 12})), kEditNone);
        QCOMPARE(after.get(kInfo.toWorldCell({15, 12})), kEditNone);
        QCOMPARE(after.get(kInfo.toWorldCell({30, 30})), kEditOccupied);
        QCOMPARE(c.size(), std::size_t(2));
        // A triangle: only the robot obstacle under it.
        const std::vector<WorldPoint> tri{{kInfo.cellCenterX(11), kInfo.cellCenterY(11)},
                                          {kInfo.cellCenterX(15), kInfo.cellCenterY(11)},
                                          {kInfo.cellCenterX(12), kInfo.cellCenterY(14)}};
        const auto t = erasePolygonChanges(g, tri, EditLayer(0.05));
        QCOMPARE(cellsOf(kInfo, t), (std::set<std::pair<int, int>>{{12, 12}, {13, 12}}));
    }
    void revertDropsMyEdits() {
        EditLayer u(0.05);
        for (int x = 0; x < 10; ++x) u.set(kInfo.toWorldCell({x, 5}), x % 2 ? 100 : -100);
        const auto c = revertRectChanges(kInfo, {kInfo.origin_x, kInfo.origin_y},
                                         {kInfo.origin_x + 0.25, kInfo.origin_y + 0.5}, u);
        QCOMPARE(c.size(), std::size_t(5));  // columns 0..4 of row 5
        QVERIFY(allValues(c, kEditNone));
        QCOMPARE(applied(u, c).size(), std::size_t(5));
        const auto b =
            revertBrushChanges(kInfo, {kInfo.cellCenterX(7), kInfo.cellCenterY(5)}, 0.051, u);
        QCOMPARE(cellsOf(kInfo, b), (std::set<std::pair<int, int>>{{6, 5}, {7, 5}, {8, 5}}));
        const std::vector<WorldPoint> everything{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
        QCOMPARE(applied(u, revertPolygonChanges(kInfo, everything, u)).size(), std::size_t(0));
    }
    void tilesActLikeTheApp() {
        OccupancyGrid g(kInfo, 0);
        g.set(3, 3, 100);
        g.set(4, 3, kUnknown);
        const auto at = [](int x, int y) {
            return WorldPoint{kInfo.cellCenterX(x), kInfo.cellCenterY(y)};
        };
        EditLayer u(0.05);
        // Add: free and unknown cells become occupied; an occupied cell needs nothing.
        u = applied(u, tileAddChanges(g, at(2, 3), u));
        u = applied(u, tileAddChanges(g, at(4, 3), u));
        QVERIFY(tileAddChanges(g, at(3, 3), u).empty());
        QVERIFY(tileAddChanges(g, at(2, 3), u).empty());
        QCOMPARE(u.get(kInfo.toWorldCell({2, 3})), kEditOccupied);
        QCOMPARE(u.get(kInfo.toWorldCell({4, 3})), kEditOccupied);
        // Delete: an occupied robot cell gets -100; my own addition is dropped.
        u = applied(u, tileDeleteChanges(g, at(3, 3), u));
        QCOMPARE(u.get(kInfo.toWorldCell({3, 3})), kEditFree);
        u = applied(u, tileDeleteChanges(g, at(2, 3), u));
        QCOMPARE(u.get(kInfo.toWorldCell({2, 3})), kEditNone);
        QVERIFY(tileDeleteChanges(g, at(5, 3), u).empty());  // free, no edit: nothing
        // Add on a cell I deleted restores the robot's obstacle by dropping the deletion.
        u = applied(u, tileAddChanges(g, at(3, 3), u));
        QCOMPARE(u.get(kInfo.toWorldCell({3, 3})), kEditNone);
        // Outside the map: nothing.
        QVERIFY(tileAddChanges(g, {-50.0, -50.0}, u).empty());
    }
    void undoRestoresExactValues() {
        OccupancyGrid g(kInfo, 0);
        g.set(20, 20, 100);
        EditLayer before(0.05);
        before.set(kInfo.toWorldCell({19, 20}), kEditFree);
        before.set(kInfo.toWorldCell({21, 20}), kEditOccupied);
        const auto stroke =
            lineChanges(kInfo, {kInfo.cellCenterX(15), kInfo.cellCenterY(20)},
                        {kInfo.cellCenterX(25), kInfo.cellCenterY(20)}, 0.0, kEditOccupied, before);
        const EditLayer after = applied(before, stroke);
        QVERIFY(!(after == before));
        QCOMPARE(applied(after, undoChanges(stroke, before)), before);
        QCOMPARE(applied(applied(after, undoChanges(stroke, before)), stroke), after);
    }
    void toolsFeedTheMergerAsChanges() {
        OccupancyGrid g(kInfo, 0);
        Merger merger;
        const auto c =
            rectangleChanges(kInfo, {0.0, 1.0}, {0.5, 1.4}, kEditOccupied, true, EditLayer(0.05));
        merger.applyChanges(c, 0.05);
        const MergeResult r = merger.merge(g);
        QCOMPARE(r.edited.size(), c.size());
        for (std::size_t i : r.edited) QCOMPARE(r.h.data()[i], std::int8_t(100));
    }
};

QTEST_APPLESS_MAIN(TstEditTools)
#include "tst_edit_tools.moc"
