#include <QtTest>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "sim/ground_truth.h"
#include "sim/lidar.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "sources/simulator_source.h"
#include "test_data.h"

using namespace augmap;

namespace {

const std::string kScenarioDir = test::sourcePath("resources/scenarios");

Scenario shipped(const std::string& name) {
    return loadScenario(findScenario(name, {kScenarioDir}));
}

// A closed square room [0, size]^2 of 0.1 m thick walls.
World squareRoom(double size) {
    World w;
    const Eigen::Vector2d c[] = {{0, 0}, {size, 0}, {size, size}, {0, size}};
    for (int i = 0; i < 4; ++i) {
        Obstacle o;
        o.is_wall = true;
        o.footprint = wallPolygon(c[i], c[(i + 1) % 4], 0.1);
        w.add(o);
    }
    return w;
}

Obstacle box(const std::string& id, Eigen::Vector2d center, double z_min, double z_max,
             Material m = Material::Opaque, bool movable = false) {
    Obstacle o;
    o.id = id;
    o.footprint = boxPolygon(center, {0.4, 0.4}, 0.0);
    o.z_min = z_min;
    o.z_max = z_max;
    o.material = m;
    o.movable = movable;
    return o;
}

// Noise-free range of the beam straight ahead of a robot at (2, 5) facing +x.
double rangeAhead(const World& w) {
    LidarConfig cfg;
    cfg.noise_sigma = 0.0;
    cfg.offset = {};
    LidarSim lidar(cfg);
    return lidar.trueRanges(w, {2.0, 5.0, 0.0})[180];
}

// A scenario in the 10 m room driving from (2, 5) east to (8, 5).
Scenario straightRun() {
    Scenario s;
    s.name = "straight";
    s.world = squareRoom(10.0);
    s.tour.start = {2.0, 5.0, 0.0};
    s.tour.waypoints = {{8.0, 5.0}};
    return s;
}

double stampOf(const SensorReading& r) {
    return std::visit([](const auto& v) { return v.stamp; }, r);
}

QString scenarioErrorOf(const nlohmann::json& doc, std::string* field = nullptr) {
    try {
        parseScenario(doc, "bad.json");
    } catch (const ScenarioError& e) {
        if (field) *field = e.field();
        return QString::fromStdString(e.what());
    }
    return {};
}

nlohmann::json minimalDoc() {
    return nlohmann::json::parse(R"({
        "world": { "walls": [ { "from": [0, 0], "to": [4, 0] } ] },
        "tour": { "start": { "x": 1, "y": 1 }, "waypoints": [[2, 1]] }
    })");
}

}  // namespace

class TstSimulator : public QObject {
    Q_OBJECT
private slots:
    void sameSeedGivesIdenticalReadings() {
        const Scenario s = shipped("lab-clutter");
        Simulator a(s), b(s), c(s, s.seed + 1);
        bool differs = false;
        for (int i = 0; i < 400; ++i) {
            const auto ra = a.next(), rb = b.next(), rc = c.next();
            QVERIFY(ra && rb && rc);
            QCOMPARE(ra->index(), rb->index());
            if (const auto* la = std::get_if<LaserScan>(&*ra)) {
                const auto& lb = std::get<LaserScan>(*rb);
                QVERIFY(la->ranges == lb.ranges);
                QVERIFY(la->odom == lb.odom);
                differs = differs || la->ranges != std::get<LaserScan>(*rc).ranges;
            } else if (const auto* oa = std::get_if<Odometry>(&*ra)) {
                QVERIFY(oa->pose == std::get<Odometry>(*rb).pose);
            } else {
                QCOMPARE(std::get<Imu>(*ra).yaw_rate, std::get<Imu>(*rb).yaw_rate);
            }
        }
        QVERIFY(differs);
    }

    void lidarSeesWallsAtTheirRange() {
        const World w = squareRoom(10.0);
        // Inner face of the east wall is at x = 9.95.
        QVERIFY(std::abs(rangeAhead(w) - 7.95) < 1e-9);
        LidarConfig cfg;
        cfg.offset = {};
        cfg.noise_sigma = 0.0;
        LidarSim lidar(cfg);
        const std::vector<double> r = lidar.trueRanges(w, {2.0, 5.0, 0.0});
        QVERIFY(std::abs(r.front() - 4.95) < 1e-9);  // right: south wall
        QVERIFY(std::abs(r.back() - 4.95) < 1e-9);   // left: north wall
        // Noise has the configured spread; range_max means no return.
        cfg.noise_sigma = 0.01;
        cfg.range_max = 6.0;
        LidarSim noisy(cfg);
        SimRandom rng(7, 1);
        const LaserScan s = noisy.scan(w, {2.0, 5.0, 0.0}, 0.0, rng);
        QCOMPARE(s.ranges.size(), std::size_t(361));
        QVERIFY(!s.isHit(180));
        QCOMPARE(s.ranges[180], 6.0f);
        QVERIFY(std::abs(s.ranges[0] - 4.95f) < 0.05f);
        QVERIFY(s.ranges[0] != 4.95f);
    }

    void outliersAreRandomShortReadings() {
        const World w = squareRoom(10.0);
        LidarConfig cfg;
        cfg.noise_sigma = 0.0;
        cfg.outlier_probability = 0.1;
        LidarSim lidar(cfg);
        SimRandom rng(3, 1);
        const std::vector<double> truth = lidar.trueRanges(w, {2.0, 5.0, 0.3});
        int shorter = 0, total = 0;
        for (int k = 0; k < 20; ++k) {
            const LaserScan s = lidar.scan(w, {2.0, 5.0, 0.3}, 0.1 * k, rng);
            for (std::size_t i = 0; i < s.ranges.size(); ++i, ++total) {
                QVERIFY(s.ranges[i] >= s.range_min && s.ranges[i] <= truth[i] + 1e-5);
                if (s.ranges[i] < truth[i] - 0.01) ++shorter;
            }
        }
        const double fraction = static_cast<double>(shorter) / total;
        QVERIFY2(fraction > 0.08 && fraction < 0.12, std::to_string(fraction).c_str());
    }

    void lidarMissesGlassLowAndHighTablesButSeesChairs() {
        const double wall = 7.95;
        const Eigen::Vector2d ahead(5.0, 5.0);  // 3 m ahead; near face at 2.8 m
        World glass = squareRoom(10.0);
        glass.add(box("glass", ahead, 0.0, 2.0, Material::Glass));
        QVERIFY(std::abs(rangeAhead(glass) - wall) < 1e-9);
        World low = squareRoom(10.0);
        low.add(box("low_table", ahead, 0.0, 0.25));
        QVERIFY(std::abs(rangeAhead(low) - wall) < 1e-9);
        World high = squareRoom(10.0);
        high.add(box("high_table", ahead, 0.6, 1.0));
        QVERIFY(std::abs(rangeAhead(high) - wall) < 1e-9);
        World chair = squareRoom(10.0);
        chair.add(box("chair", ahead, 0.0, 0.9, Material::Opaque, true));
        QVERIFY(std::abs(rangeAhead(chair) - 2.8) < 1e-9);
    }

    void skewedWallIsSeenRotated() {
        World w = squareRoom(10.0);
        Obstacle o = box("pillar", {5.0, 5.0}, 0.0, 2.0);
        o.seen_footprint = transformPolygon(o.footprint, {5.0, 5.0}, 0.0, {1.0, 0.0});
        w.add(o);
        QVERIFY(std::abs(rangeAhead(w) - 3.8) < 1e-9);
        const OccupancyGrid gt = groundTruthMap(w, 0.05);
        QCOMPARE(gt.valueAtWorld(5.0, 5.0), std::int8_t(100));
        QCOMPARE(gt.valueAtWorld(6.0, 5.0), std::int8_t(0));
    }

    void readingsComeInTimeOrderWithOdomInScans() {
        SimulatorSource src(straightRun());
        double last = -1.0;
        int scans = 0, odoms = 0, imus = 0;
        while (auto r = src.next()) {
            QVERIFY(stampOf(*r) >= last);
            last = stampOf(*r);
            if (const auto* s = std::get_if<LaserScan>(&*r)) {
                ++scans;
                QCOMPARE(s->laser_offset, LidarConfig{}.offset);
                QVERIFY(std::abs(s->odom.x - src.truePose().x) < 0.1);
            } else if (std::holds_alternative<Odometry>(*r)) {
                ++odoms;
            } else {
                ++imus;
            }
        }
        QCOMPARE(src.progress(), 1.0);
        QVERIFY(src.duration() > 10.0);
        QVERIFY(std::abs(last - src.duration()) < 0.1);
        QVERIFY(std::abs(scans - 10.0 * src.duration()) < 2.0);
        QVERIFY(std::abs(odoms - 20.0 * src.duration()) < 2.0);
        QVERIFY(std::abs(imus - 50.0 * src.duration()) < 2.0);
        QCOMPARE(src.trueTrajectory().size(), std::size_t(scans));
        QVERIFY(std::abs(src.truePose().x - 8.0) < 0.06);
        QVERIFY(src.description().find("straight") != std::string::npos);
    }

    void robotWithoutImuYieldsNoImuReadings() {
        Scenario s = straightRun();
        s.imu.enabled = false;
        s.imu.rate_hz = 0.0;  // ignored when there is no IMU
        SimulatorSource src(s);
        int scans = 0, odoms = 0, imus = 0;
        while (auto r = src.next()) {
            if (std::holds_alternative<LaserScan>(*r))
                ++scans;
            else if (std::holds_alternative<Odometry>(*r))
                ++odoms;
            else
                ++imus;
        }
        QCOMPARE(imus, 0);
        QCOMPARE(src.progress(), 1.0);
        QVERIFY(std::abs(scans - 10.0 * src.duration()) < 2.0);
        QVERIFY(std::abs(odoms - 20.0 * src.duration()) < 2.0);
        // The same scenario with its IMU yields them, and an enabled IMU needs a rate.
        s.imu.enabled = true;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Simulator{s});
        s.imu.rate_hz = 50.0;
        Simulator with(s);
        bool any_imu = false;
        for (int i = 0; i < 20 && !any_imu; ++i) {
            const auto r = with.next();
            QVERIFY(r);
            any_imu = std::holds_alternative<Imu>(*r);
        }
        QVERIFY(any_imu);
    }

    void odometryDriftGrowsButStaysBounded() {
        Scenario s = shipped("lab");
        Simulator sim(s);
        double early = -1.0, late = 0.0;
        while (auto r = sim.next()) {
            const auto* scan = std::get_if<LaserScan>(&*r);
            if (!scan) continue;
            const Pose2D truth = sim.truePose();
            const double err = std::hypot(scan->odom.x - truth.x, scan->odom.y - truth.y);
            if (early < 0.0 && scan->stamp >= 5.0) early = err;
            late = err;
            QVERIFY(err < 1.0);
            QVERIFY(std::abs(normalizeAngle(scan->odom.theta - truth.theta)) < 0.3);
        }
        QVERIFY(sim.duration() > 60.0 && sim.duration() < 120.0);
        QVERIFY(late > early);
        QVERIFY(late > 0.01);
    }

    void slipTurnsTheRobotWhileEncodersReadNothing() {
        Scenario s = straightRun();
        s.slips.push_back({2.0, 3.5, 25.0 * std::numbers::pi / 180.0});  // 37.5 deg
        Simulator sim(s);
        Pose2D odom_before, true_before;
        double imu_sum = 0.0;
        int imu_n = 0;
        while (auto r = sim.next()) {
            const double t = stampOf(*r);
            if (const auto* o = std::get_if<Odometry>(&*r)) {
                if (std::abs(t - 2.0) < 1e-9) {
                    odom_before = o->pose;
                    true_before = sim.truePose();
                }
                if (std::abs(t - 3.5) < 1e-9) {
                    QCOMPARE(o->pose, odom_before);  // the encoders saw nothing
                    QVERIFY(std::abs(o->angular_velocity) < 1e-12);
                    const double turned = normalizeAngle(sim.truePose().theta - true_before.theta);
                    QVERIFY(std::abs(turned - 37.5 * std::numbers::pi / 180.0) < 1e-6);
                }
            } else if (const auto* imu = std::get_if<Imu>(&*r)) {
                if (t > 2.0 + 1e-9 && t < 3.5 - 1e-9) {
                    imu_sum += imu->yaw_rate;
                    ++imu_n;
                }
            }
        }
        QVERIFY(imu_n > 50);
        QVERIFY(std::abs(imu_sum / imu_n - 25.0 * std::numbers::pi / 180.0) < 0.01);
        // After the slip the robot turned back to its goal: odometry heading is off by the slip.
        QVERIFY(std::abs(std::abs(normalizeAngle(sim.odometryPose().theta - sim.truePose().theta)) -
                         37.5 * std::numbers::pi / 180.0) < 0.05);
    }

    void movedChairLeavesTheScans() {
        Scenario s = straightRun();
        s.tour.max_duration = 2.0;  // drives 1 m of the way, then the tour ends
        s.lidar.noise_sigma = 0.0;
        s.world.add(box("chair", {6.0, 5.0}, 0.0, 0.9, Material::Opaque, true));
        s.moves.push_back({1.0, "chair", true, {}, 0.0});
        Simulator sim(s);
        int before = 0, after = 0;
        while (auto r = sim.next()) {
            const auto* scan = std::get_if<LaserScan>(&*r);
            if (!scan) continue;
            // Laser x in the world; the chair's near face is at x = 5.8, the wall's at 9.95.
            const double laser_x = sim.truePose().x + s.lidar.offset.x;
            if (scan->stamp < 1.0) {
                QVERIFY(std::abs(scan->ranges[180] - (5.8 - laser_x)) < 1e-4);
                ++before;
            } else {
                QVERIFY(std::abs(scan->ranges[180] - (9.95 - laser_x)) < 1e-4);
                ++after;
            }
        }
        QVERIFY(before >= 10 && after >= 10);
        QVERIFY(!sim.world().find("chair"));
    }

    void groundTruthHoldsTablesAndGlassNotChairs() {
        const Scenario s = shipped("lab");
        SimulatorSource src(s);
        const OccupancyGrid& gt = src.groundTruth();
        QCOMPARE(gt.info().resolution, 0.05);
        QCOMPARE(gt.valueAtWorld(3.0, 6.0), std::int8_t(100));  // low table
        QCOMPARE(gt.valueAtWorld(6.5, 9.0), std::int8_t(100));  // high table
        QCOMPARE(gt.valueAtWorld(6.5, 3.5), std::int8_t(100));  // glass pane (2 cm thick)
        QCOMPARE(gt.valueAtWorld(0.0, 6.0), std::int8_t(100));  // west wall
        QCOMPARE(gt.valueAtWorld(3.0, 6.9), std::int8_t(0));    // chair1: movable
        QCOMPARE(gt.valueAtWorld(5.0, 3.0), std::int8_t(0));    // room interior
        QCOMPARE(gt.valueAtWorld(11.0, 6.0), std::int8_t(0));   // corridor through the door
        QCOMPARE(gt.valueAtWorld(-0.3, 6.0), kUnknown);         // outside
        QCOMPARE(gt.valueAtWorld(5.0, 12.3), kUnknown);
        // A shelf above the robot is not in the map.
        World w = squareRoom(4.0);
        w.add(box("shelf", {2.0, 2.0}, 1.2, 2.0));
        QCOMPARE(groundTruthMap(w, 0.05).valueAtWorld(2.0, 2.0), std::int8_t(0));
    }

    void everyShippedScenarioRunsToTheEnd() {
        int count = 0;
        for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
            if (entry.path().extension() != ".json") continue;
            ++count;
            const std::string name = entry.path().stem().string();
            SimulatorSource src(loadScenario(entry.path().string()));
            QVERIFY2(!src.scenario().description.empty(), name.c_str());
            const OccupancyGrid& gt = src.groundTruth();
            std::size_t readings = 0;
            while (auto r = src.next()) {
                ++readings;
                // The scripted robot stays in free space of the ground truth.
                const Pose2D p = src.truePose();
                const double clearance = 0.2;  // a robot of radius 0.2 m fits
                bool fits = true;
                for (int k = 0; k < 8; ++k) {
                    const double a = k * std::numbers::pi / 4;
                    fits = fits && gt.valueAtWorld(p.x + clearance * std::cos(a),
                                                   p.y + clearance * std::sin(a)) == 0;
                }
                QVERIFY2(fits && gt.valueAtWorld(p.x, p.y) == 0,
                         (name + " robot off free space at t=" + std::to_string(stampOf(*r)) +
                          " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")")
                             .c_str());
            }
            QVERIFY2(src.progress() == 1.0, name.c_str());
            QVERIFY2(readings > 1000, name.c_str());
            const Pose2D end = src.truePose();
            const Pose2D start = src.scenario().tour.start;
            QVERIFY2(std::hypot(end.x - start.x, end.y - start.y) < 2.0, name.c_str());
        }
        QVERIFY(count >= 6);
    }

    void findsScenariosByNameOrPath() {
        const std::string lab = findScenario("lab", {"/nonexistent", kScenarioDir});
        QCOMPARE(std::filesystem::path(lab).filename().string(), std::string("lab.json"));
        QCOMPARE(findScenario(lab, {}), lab);
        const std::vector<std::string> names = listScenarios({kScenarioDir, "/nonexistent"});
        QVERIFY(std::find(names.begin(), names.end(), "lab") != names.end());
        QVERIFY(std::find(names.begin(), names.end(), "building") != names.end());
        QVERIFY(std::is_sorted(names.begin(), names.end()));
        try {
            findScenario("no-such-world", {kScenarioDir});
            QFAIL("expected ScenarioError");
        } catch (const ScenarioError& e) {
            QVERIFY(std::string(e.what()).find("no-such-world") != std::string::npos);
            QVERIFY(std::string(e.what()).find(kScenarioDir) != std::string::npos);
        }
    }

    void parseErrorsNameTheFileAndField() {
        QVERIFY(scenarioErrorOf(minimalDoc()).isEmpty());
        std::string field;

        nlohmann::json d = minimalDoc();
        d["lidar"]["beams"] = "many";
        QVERIFY(scenarioErrorOf(d, &field).startsWith("bad.json: /lidar/beams:"));
        QCOMPARE(field, std::string("/lidar/beams"));

        d = minimalDoc();
        d.erase("tour");
        QCOMPARE(scenarioErrorOf(d, &field), QString("bad.json: /tour: is missing"));

        d = minimalDoc();
        d["world"]["obstacles"] = nlohmann::json::parse(R"([{"box": {"center": [1, 1],
                                                          "size": [1, 1]}, "z": [0.5, 0.2]}])");
        scenarioErrorOf(d, &field);
        QCOMPARE(field, std::string("/world/obstacles/0/z"));

        d = minimalDoc();
        d["world"]["walls"][0]["material"] = "wood";
        scenarioErrorOf(d, &field);
        QCOMPARE(field, std::string("/world/walls/0/material"));

        d = minimalDoc();
        d["lidar"]["heigth"] = 0.3;
        QVERIFY(scenarioErrorOf(d, &field).contains("unknown field"));
        QCOMPARE(field, std::string("/lidar/heigth"));

        d = minimalDoc();
        d["events"] = nlohmann::json::parse(R"([{"type": "remove", "t": 3, "obstacle": "x"}])");
        scenarioErrorOf(d, &field);
        QCOMPARE(field, std::string("/events/0/obstacle"));

        d = minimalDoc();
        QVERIFY(parseScenario(d, "ok.json").imu.enabled);  // a robot has an IMU by default
        d["imu"] = nlohmann::json::parse(R"({"enabled": false})");
        QVERIFY(!parseScenario(d, "ok.json").imu.enabled);
        d["imu"] = nlohmann::json::parse(R"({"enabled": true, "rate_hz": 100})");
        QVERIFY(parseScenario(d, "ok.json").imu.enabled);
        QCOMPARE(parseScenario(d, "ok.json").imu.rate_hz, 100.0);
        d["imu"] = nlohmann::json::parse(R"({"enabled": 3})");
        QVERIFY(scenarioErrorOf(d, &field).startsWith("bad.json: /imu/enabled:"));
        QCOMPARE(field, std::string("/imu/enabled"));
        d["imu"] = nlohmann::json::parse(R"({"enable": false})");
        QVERIFY(scenarioErrorOf(d, &field).contains("unknown field"));
        QCOMPARE(field, std::string("/imu/enable"));

        const std::string missing = "/nonexistent/dir/lab.json";
        try {
            loadScenario(missing);
            QFAIL("expected ScenarioError");
        } catch (const ScenarioError& e) {
            QCOMPARE(e.file(), missing);
        }
        const QString broken = QDir::temp().filePath("augmap_tst_broken_scenario.json");
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{ \"world\": [1, 2,");
        }
        try {
            loadScenario(broken.toStdString());
            QFAIL("expected ScenarioError");
        } catch (const ScenarioError& e) {
            QCOMPARE(e.file(), broken.toStdString());
            QVERIFY(std::string(e.what()).find("invalid JSON") != std::string::npos);
        }
        QFile::remove(broken);
    }
};

QTEST_APPLESS_MAIN(TstSimulator)
#include "tst_simulator.moc"
