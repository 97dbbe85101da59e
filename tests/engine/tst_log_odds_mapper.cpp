#include <QtTest>

#include <cmath>
#include <numbers>

#include "slam/log_odds_mapper.h"

using namespace augmap;

namespace {
// A scan from the origin of a robot facing +x inside a square room of half-size `half`.
LaserScan roomScan(double half, Pose2D odom) {
    LaserScan s;
    s.angle_min = -std::numbers::pi / 2;
    s.angle_increment = std::numbers::pi / 360;
    s.range_max = 30.0f;
    s.odom = odom;
    for (int i = 0; i <= 360; ++i) {
        const double a = odom.theta + s.angle_min + i * s.angle_increment;
        const double c = std::cos(a), sn = std::sin(a);
        double t = 1e9;
        if (std::abs(c) > 1e-9) t = std::min(t, ((c > 0 ? half : -half) - odom.x) / c);
        if (std::abs(sn) > 1e-9) t = std::min(t, ((sn > 0 ? half : -half) - odom.y) / sn);
        s.ranges.push_back(static_cast<float>(t));
    }
    return s;
}
}  // namespace

class TstLogOddsMapper : public QObject {
    Q_OBJECT
private slots:
    void mapsAWall() {
        LogOddsMapper m;
        for (int i = 0; i < 3; ++i) m.addScan(roomScan(3.0, {}));
        const OccupancyGrid g = m.map();
        QVERIFY(g.valueAtWorld(3.01, 0.0) >= kOccupiedThreshold);
        QVERIFY(g.valueAtWorld(1.5, 0.0) >= 0);
        QVERIFY(g.valueAtWorld(1.5, 0.0) < 40);
        QCOMPARE(g.valueAtWorld(-2.0, 0.0), kUnknown);  // behind the robot: never seen
    }
    void growsToFitTheScan() {
        LogOddsMapperConfig cfg;
        cfg.initial_size = 2.0;
        LogOddsMapper m(cfg);
        const GridInfo before = m.info();
        m.addScan(roomScan(6.0, {}));
        QVERIFY(m.info().width > before.width);
        QVERIFY(m.map().valueAtWorld(6.01, 0.0) >= kOccupiedThreshold);
    }
    void mapsOverEdits() {
        LogOddsMapper m;
        m.addScan(roomScan(3.0, {}));
        OccupancyGrid g = m.map();
        const CellIndex wall = g.info().worldToCell(3.01, 0.0);
        const CellIndex free = g.info().worldToCell(1.0, 0.0);
        g.set(wall, 0);
        g.set(free, 100);
        const std::size_t edited[] = {g.info().index(wall), g.info().index(free)};
        m.mapOver(g, edited);
        const OccupancyGrid after = m.map();
        QVERIFY(after.at(wall) < 10);
        QVERIFY(after.at(free) > 90);
    }
    void followsOdometryFromTheStartPose() {
        LogOddsMapper m;
        m.addScan(roomScan(3.0, {10.0, 5.0, 0.0}));
        m.addScan(roomScan(3.0, {10.5, 5.0, 0.0}));
        QCOMPARE(m.trajectory().size(), std::size_t(2));
        QVERIFY(std::abs(m.pose().x - 0.5) < 1e-9);
        m.resetPose({1.0, 1.0, 0.0});
        m.addScan(roomScan(3.0, {11.0, 5.0, 0.0}));
        QVERIFY(std::abs(m.pose().x - 1.5) < 1e-9);
        QVERIFY(std::abs(m.pose().y - 1.0) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TstLogOddsMapper)
#include "tst_log_odds_mapper.moc"
