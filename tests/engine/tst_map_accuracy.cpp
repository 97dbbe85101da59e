// Map accuracy against ground truth: tolerance, seen area, free-space agreement, geometry.
#include <QtTest>

#include <numbers>

#include "eval/map_accuracy.h"
#include "merge/merge_rule.h"

using namespace augmap;

namespace {

// A 40 x 30 room at 0.05 m: free inside, a one-cell wall ring at the border, unknown outside.
OccupancyGrid room(const GridInfo& info) {
    OccupancyGrid g(info, kUnknown);
    for (int y = 2; y < info.height - 2; ++y)
        for (int x = 2; x < info.width - 2; ++x) {
            const bool wall = x == 2 || y == 2 || x == info.width - 3 || y == info.height - 3;
            g.set(x, y, wall ? 100 : 0);
        }
    return g;
}

const GridInfo kInfo{0.05, 0.0, 0.0, 40, 30};

}  // namespace

class TstMapAccuracy : public QObject {
    Q_OBJECT
private slots:
    void identicalMapsScoreOne() {
        const OccupancyGrid gt = room(kInfo);
        const MapAccuracy a = computeMapAccuracy(gt, gt);
        QCOMPARE(a.precision, 1.0);
        QCOMPARE(a.recall, 1.0);
        QCOMPARE(a.f1, 1.0);
        QCOMPARE(a.free_agreement, 1.0);
        QCOMPARE(a.predicted_occupied, a.gt_occupied_seen);
        QCOMPARE(a.predicted_occupied, std::size_t(2 * 36 + 2 * 24));
    }
    void oneCellOffIsWithinTolerance() {
        const OccupancyGrid gt = room(kInfo);
        OccupancyGrid map(kInfo, kUnknown);
        // The same room shifted one cell east (and its wall ring with it).
        for (int y = 0; y < kInfo.height; ++y)
            for (int x = 1; x < kInfo.width; ++x) map.set(x, y, gt.at(x - 1, y));
        const MapAccuracy a = computeMapAccuracy(map, gt);
        QCOMPARE(a.precision, 1.0);
        QCOMPARE(a.recall, 1.0);
        // Two cells off: the shifted west and east walls miss, the others still match.
        OccupancyGrid far(kInfo, kUnknown);
        for (int y = 0; y < kInfo.height; ++y)
            for (int x = 2; x < kInfo.width; ++x) far.set(x, y, gt.at(x - 2, y));
        const MapAccuracy b = computeMapAccuracy(far, gt);
        QVERIFY(b.precision < 0.9);
        QVERIFY(b.recall < 0.9);
        QVERIFY(b.f1 < 0.9);
    }
    void obstacleSeenOverCountsAgainstRecall() {
        // A low table in the truth that the robot mapped free (it looked over it).
        OccupancyGrid gt = room(kInfo);
        const OccupancyGrid map = gt;
        for (int y = 10; y < 14; ++y)
            for (int x = 10; x < 16; ++x) gt.set(x, y, 100);
        const MapAccuracy a = computeMapAccuracy(map, gt);
        QCOMPARE(a.precision, 1.0);
        QCOMPARE(a.gt_occupied_seen, std::size_t(120 + 24));
        QCOMPARE(a.gt_recalled, std::size_t(120));
        QVERIFY(a.free_agreement < 1.0);
        QCOMPARE(a.free_both + 24, a.free_either);
    }
    void unseenObstaclesDoNotCount() {
        // The robot saw only the west half: the east wall is beyond the seen margin.
        const OccupancyGrid gt = room(kInfo);
        OccupancyGrid map(kInfo, kUnknown);
        for (int y = 0; y < kInfo.height; ++y)
            for (int x = 0; x < 20; ++x) map.set(x, y, gt.at(x, y));
        const MapAccuracy a = computeMapAccuracy(map, gt);
        QCOMPARE(a.recall, 1.0);
        QCOMPARE(a.precision, 1.0);
        // The seen margin (one cell) takes in the wall cells of column 20 next to column 19.
        QCOMPARE(a.gt_occupied_seen, std::size_t(24 + 2 * 19));
        AccuracyOptions no_margin;
        no_margin.seen_margin_cells = 0;
        QCOMPARE(computeMapAccuracy(map, gt, {}, no_margin).gt_occupied_seen,
                 std::size_t(24 + 2 * 18));
    }
    void falseObstaclesAnywhereCount() {
        const OccupancyGrid gt = room(kInfo);
        // The map is larger than the truth: an obstacle outside it is a false positive too.
        GridInfo big = kInfo;
        big.origin_x = -1.0;
        big.width += 40;
        OccupancyGrid map = gt.reembedded(big);
        map.set(5, 5, 100);    // outside the truth's grid
        map.set(35, 15, 100);  // a chair inside the room
        const MapAccuracy a = computeMapAccuracy(map, gt);
        QCOMPARE(a.predicted_occupied, std::size_t(120 + 2));
        QCOMPARE(a.true_positives, std::size_t(120));
        QCOMPARE(a.recall, 1.0);
        QVERIFY(std::abs(a.precision - 120.0 / 122.0) < 1e-12);
    }
    void otherGeometryAndFrame() {
        const OccupancyGrid gt = room(kInfo);
        // The map frame starts at (0.5, 0.25) of the truth's frame; coarse 0.1 m cells.
        const GridInfo ci{0.1, -0.5, -0.25, 20, 15};
        OccupancyGrid coarse(ci, kUnknown);
        for (int y = 0; y < ci.height; ++y)
            for (int x = 0; x < ci.width; ++x) {
                const double wx = ci.cellCenterX(x) + 0.5, wy = ci.cellCenterY(y) + 0.25;
                bool occ = false, known = false;
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx) {
                        const std::int8_t v =
                            gt.valueAtWorld(wx + (dx - 0.5) * 0.05, wy + (dy - 0.5) * 0.05);
                        occ |= v >= 60;
                        known |= v >= 0;
                    }
                coarse.set(x, y, occ ? 100 : (known ? 0 : kUnknown));
            }
        const MapAccuracy a = computeMapAccuracy(coarse, gt, Pose2D{0.5, 0.25, 0.0});
        QCOMPARE(a.recall, 1.0);
        QVERIFY2(a.precision > 0.95, qPrintable(QString::number(a.precision)));
        // Without the frame the map lies 10 and 5 cells off: far from the walls.
        QVERIFY(computeMapAccuracy(coarse, gt).f1 < 0.5);
    }
    void rotatedMapFrame() {
        // The map frame turned 90 deg: map (x, y) is truth (2 - y, x).
        const OccupancyGrid gt = room(kInfo);
        const Pose2D map_in_truth{2.0, 0.0, std::numbers::pi / 2};
        const GridInfo mi{0.05, 0.0, 0.0, 30, 40};
        OccupancyGrid map(mi, kUnknown);
        for (int y = 0; y < mi.height; ++y)
            for (int x = 0; x < mi.width; ++x) {
                const Pose2D t = map_in_truth.compose({mi.cellCenterX(x), mi.cellCenterY(y), 0});
                map.set(x, y, gt.valueAtWorld(t.x, t.y));
            }
        const MapAccuracy a = computeMapAccuracy(map, gt, map_in_truth);
        QCOMPARE(a.f1, 1.0);
        QCOMPARE(a.free_agreement, 1.0);
        const double unaligned = computeMapAccuracy(map, gt).f1;
        QVERIFY2(unaligned < 0.9, qPrintable(QString::number(unaligned)));
    }
    void operatorFreedCountsAsFree() {
        const OccupancyGrid gt = room(kInfo);
        OccupancyGrid h = gt;
        h.set(10, 10, kEditFree);
        h.set(11, 10, kEditFree);
        const MapAccuracy a = computeMapAccuracy(h, gt);
        QCOMPARE(a.free_agreement, 1.0);
        QCOMPARE(a.seen_cells, computeMapAccuracy(gt, gt).seen_cells);
    }
    void emptyGridThrows() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 computeMapAccuracy(OccupancyGrid(), room(kInfo)));
    }
};

QTEST_APPLESS_MAIN(TstMapAccuracy)
#include "tst_map_accuracy.moc"
