#include <QtTest>

#include <atomic>
#include <cmath>
#include <numbers>

#include "eval/trajectory_eval.h"
#include "sim/scenario.h"
#include "slam/particle_weights.h"
#include "slam/rbpf_mapper.h"
#include "slam/thread_pool.h"
#include "sources/carmen_log_source.h"
#include "sources/simulator_source.h"
#include "test_data.h"

using namespace augmap;

namespace {

// Parameters for the small simulated lab (10 x 12 m): a modest map extent and particle count
// keep every test to a second or two.
GMappingParams labParams(int particles = 10) {
    GMappingParams p;
    p.particles = particles;
    p.xmin = -5;
    p.ymin = -5;
    p.xmax = 15;
    p.ymax = 15;
    p.maxUrange = 11.0;
    return p;
}

struct RunResult {
    std::vector<TimedPose> trajectory;
    std::vector<Pose2D> truth, odometry;
    double ate = 0.0, odometry_ate = 0.0;
    double max_heading_error = 0.0;  // of pose() after each scan, radians
    MapperHealth health;
};

Scenario shippedScenario(const std::string& name) {
    return loadScenario(test::sourcePath("resources/scenarios/" + name + ".json"));
}

// Feeds `scenario` (first max_scans scans; 0 = all) to a mapper and measures the ATE of its
// trajectory and of raw odometry against the simulator's true poses.
RunResult runScenario(const Scenario& scenario, Mapper& mapper, std::size_t max_scans = 0) {
    SimulatorSource src(scenario);
    RunResult r;
    std::size_t scans = 0;
    while (auto reading = src.next()) {
        if (auto* s = std::get_if<LaserScan>(&*reading)) {
            mapper.addScan(*s);
            r.odometry.push_back(s->odom);
            // The map frame is the start pose: compare headings relative to it.
            const auto& truth = src.trueTrajectory();
            const double truth_heading =
                normalizeAngle(truth.back().pose.theta - truth.front().pose.theta);
            r.max_heading_error = std::max(
                r.max_heading_error, std::abs(normalizeAngle(mapper.pose().theta - truth_heading)));
            if (++scans == max_scans) break;
        } else if (auto* imu = std::get_if<Imu>(&*reading)) {
            mapper.addImu(*imu);
        }
    }
    r.trajectory = mapper.trajectory();
    for (const TimedPose& t : src.trueTrajectory()) r.truth.push_back(t.pose);
    r.truth.resize(r.odometry.size());
    std::vector<Pose2D> est;
    for (const TimedPose& t : r.trajectory) est.push_back(t.pose);
    r.ate = absoluteTrajectoryError(est, r.truth).rmse;
    r.odometry_ate = absoluteTrajectoryError(r.odometry, r.truth).rmse;
    r.health = mapper.health();
    return r;
}

RunResult runScenario(const std::string& name, Mapper& mapper, std::size_t max_scans = 0) {
    return runScenario(shippedScenario(name), mapper, max_scans);
}

}  // namespace

class TstRbpfMapper : public QObject {
    Q_OBJECT
private slots:
    void paramsByName() {
        GMappingParams p;
        QCOMPARE(p.particles, 30);
        QCOMPARE(p.linearUpdate, 1.0);
        QCOMPARE(p.lsigma, 0.075);
        setGMappingParam(p, "particles", 12);
        setGMappingParam(p, "srt", 0.3);
        QCOMPARE(p.particles, 12);
        QCOMPARE(getGMappingParam(p, "srt"), 0.3);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGMappingParam(p, "nonsense", 1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGMappingParam(p, "particles", 2.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGMappingParam(p, "particles", 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGMappingParam(p, "delta", -0.05));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGMappingParam(p, "sigma", NAN));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGMappingParam(p, "temporalUpdate", -2));
        setGMappingParam(p, "temporalUpdate", -1);
        const auto list = listGMappingParams(p);
        QVERIFY(list.size() >= 29);
        for (const char* n : {"particles",
                              "linearUpdate",
                              "angularUpdate",
                              "temporalUpdate",
                              "resampleThreshold",
                              "sigma",
                              "kernelSize",
                              "lstep",
                              "astep",
                              "iterations",
                              "lsigma",
                              "ogain",
                              "lskip",
                              "srr",
                              "srt",
                              "str",
                              "stt",
                              "delta",
                              "maxUrange",
                              "maxRange",
                              "xmin",
                              "ymin",
                              "xmax",
                              "ymax",
                              "llsamplerange",
                              "llsamplestep",
                              "lasamplerange",
                              "lasamplestep",
                              "minimumScore"}) {
            const bool found = std::any_of(list.begin(), list.end(),
                                           [&](const GMappingParamInfo& i) { return i.name == n; });
            QVERIFY2(found, n);
        }
        GMappingParams bad;
        bad.xmin = 10;
        bad.xmax = -10;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, RbpfMapper{bad});
    }
    void effectiveSampleSize_() {
        const std::vector<double> uniform(8, 1.0 / 8);
        QVERIFY(std::abs(effectiveSampleSize(uniform) - 8.0) < 1e-12);
        const std::vector<double> one{0.0, 1.0, 0.0, 0.0};
        QVERIFY(std::abs(effectiveSampleSize(one) - 1.0) < 1e-12);
        const std::vector<double> w{0.5, 0.25, 0.25};
        QVERIFY(std::abs(effectiveSampleSize(w) - 1.0 / 0.375) < 1e-12);
    }
    void normalisedWeights() {
        const std::vector<double> lw{-10.0, -11.0, -1000.0, -10.0};
        const auto w = normalizeLogWeights(lw, 1.0);
        double sum = 0.0;
        for (double x : w) sum += x;
        QVERIFY(std::abs(sum - 1.0) < 1e-12);
        QVERIFY(std::abs(w[0] - w[3]) < 1e-15);
        QVERIFY(std::abs(w[1] / w[0] - std::exp(-1.0)) < 1e-12);
        // A smaller gain flattens the weights.
        const auto flat = normalizeLogWeights(lw, 0.01);
        QVERIFY(effectiveSampleSize(flat) > effectiveSampleSize(w));
        const std::vector<double> none{-INFINITY, NAN};
        const auto u = normalizeLogWeights(none, 1.0);
        QCOMPARE(u[0], 0.5);
    }
    void systematicResamplingPicksByWeight() {
        const std::vector<double> w{0.5, 0.25, 0.0, 0.25};
        for (double u : {0.0, 0.3, 0.999}) {
            const auto idx = systematicResample(w, u);
            QCOMPARE(idx.size(), std::size_t(4));
            QVERIFY(std::is_sorted(idx.begin(), idx.end()));
            // Low variance: each index is picked floor(n w) or ceil(n w) times.
            std::vector<int> count(4, 0);
            for (auto i : idx) ++count[i];
            QCOMPARE(count[0], 2);
            QCOMPARE(count[1], 1);
            QCOMPARE(count[2], 0);
            QCOMPARE(count[3], 1);
        }
        // Many particles: counts track n * w within one.
        std::vector<double> w2(100);
        double s = 0.0;
        for (std::size_t i = 0; i < w2.size(); ++i) s += (w2[i] = static_cast<double>(i % 7));
        for (double& x : w2) x /= s;
        const auto idx = systematicResample(w2, 0.42);
        std::vector<int> count(100, 0);
        for (auto i : idx) ++count[i];
        for (std::size_t i = 0; i < w2.size(); ++i)
            QVERIFY(std::abs(count[i] - 100.0 * w2[i]) < 1.0 + 1e-9);
    }
    void threadPoolRunsEverything() {
        ThreadPool pool(3);
        QCOMPARE(pool.size(), 3);
        std::vector<std::atomic<int>> hits(1000);
        for (int round = 0; round < 20; ++round)
            pool.parallelFor(hits.size(), [&](std::size_t i) { ++hits[i]; });
        for (auto& h : hits) QCOMPARE(h.load(), 20);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, pool.parallelFor(10, [](std::size_t i) {
            if (i == 7) throw std::runtime_error("boom");
        }));
        ThreadPool inline_pool(1);
        int n = 0;
        inline_pool.parallelFor(5, [&](std::size_t) { ++n; });
        QCOMPARE(n, 5);
    }
    void sameSeedSameTrajectoryAnyThreads() {
        auto run = [](std::uint64_t seed, int threads) {
            RbpfMapper m(labParams(8), {seed, threads});
            return runScenario("lab", m, 150).trajectory;
        };
        const auto a = run(7, 1);
        const auto b = run(7, 1);
        const auto c = run(7, 2);
        const auto d = run(8, 2);
        QCOMPARE(a.size(), std::size_t(150));
        bool same_ab = a.size() == b.size();
        for (std::size_t i = 0; same_ab && i < a.size(); ++i)
            same_ab = a[i].pose == b[i].pose && a[i].stamp == b[i].stamp;
        QVERIFY2(same_ab, "same seed, different trajectory");
        bool same_ac = a.size() == c.size();
        for (std::size_t i = 0; same_ac && i < a.size(); ++i) same_ac = a[i].pose == c[i].pose;
        QVERIFY2(same_ac, "1 and 2 threads differ");
        bool same_ad = true;
        for (std::size_t i = 0; i < a.size(); ++i) same_ad = same_ad && a[i].pose == d[i].pose;
        QVERIFY2(!same_ad, "another seed gave the identical trajectory");
    }
    void labLoopBeatsOdometry() {
        // The full lab loop (~40 m, back to the start). The simulated LIDAR has 1 cm noise and
        // the map 5 cm cells, so a scan-matched path within half a cell RMS (2.5 cm) is a
        // sound fit; raw odometry drifts by decimetres over the loop.
        RbpfMapper m(labParams(10), {1, 2});
        const RunResult r = runScenario("lab", m);
        qInfo("lab: %zu scans, RBPF ATE %.3f m, odometry ATE %.3f m, updates %d, resamples %d",
              r.trajectory.size(), r.ate, r.odometry_ate, r.health.map_updates, r.health.resamples);
        QVERIFY(r.ate < 0.05);
        QVERIFY(r.ate < 0.5 * r.odometry_ate);
        QCOMPARE(m.name(), std::string("rbpf (GMapping)"));
    }
    void neffStaysUpThroughTheLoop() {
        // The lab loop closes back at the start. The weights must not collapse onto one
        // particle on the way (adaptive resampling, smoothed likelihoods): Neff after every
        // update stays above a fifth of the particles, and resampling stays occasional.
        const int n = 10;
        RbpfMapper m(labParams(n), {1, 2});
        SimulatorSource src(shippedScenario("lab"));
        double min_neff = n;
        int updates = 0;
        while (auto reading = src.next()) {
            if (auto* s = std::get_if<LaserScan>(&*reading)) {
                if (m.addScan(*s)) {
                    min_neff = std::min(min_neff, m.health().neff);
                    ++updates;
                }
            } else if (auto* imu = std::get_if<Imu>(&*reading)) {
                m.addImu(*imu);
            }
        }
        qInfo("lab loop: %d updates, %d resamplings, lowest Neff %.2f of %d", updates,
              m.health().resamples, min_neff, n);
        QVERIFY(updates > 40);
        QVERIFY(min_neff > 0.2 * n);
        QVERIFY(m.health().resamples * 4 < updates);
    }
    void imuRemovesSlipGhost() {
        // lab-slip: the robot is spun 56 deg while the encoders read nothing. Its robot has no
        // IMU; given one, the IMU yaw rate replaces the odometry rotation in the motion step,
        // so the heading never goes wrong. Without it the filter believes the odometry, and the
        // error is beyond what the scan matcher pulls back: the heading stays wrong to the end
        // (the ghost). A 35 deg spin it did pull back.
        Scenario slip = shippedScenario("lab-slip");
        QVERIFY(!slip.imu.enabled);
        slip.imu = ImuConfig{};  // 50 Hz, 0.002 rad/s noise, 0.0005 rad/s bias
        RbpfMapper with(labParams(10), {3, 2, true});
        RbpfMapper without(labParams(10), {3, 2, false});
        const RunResult a = runScenario(slip, with);
        const RunResult b = runScenario(slip, without);
        qInfo(
            "lab-slip: max heading error with IMU %.3f rad, without %.3f rad; ATE %.3f / %.3f m "
            "(odometry %.3f m)",
            a.max_heading_error, b.max_heading_error, a.ate, b.ate, a.odometry_ate);
        const auto lastHeadingError = [](const RunResult& r) {
            const double truth = r.truth.back().theta - r.truth.front().theta;
            return std::abs(normalizeAngle(r.trajectory.back().pose.theta - truth));
        };
        qInfo("lab-slip: heading error at the end with IMU %.3f rad, without %.3f rad",
              lastHeadingError(a), lastHeadingError(b));
        QVERIFY(a.max_heading_error < 0.1);
        QVERIFY(b.max_heading_error > 0.4);
        QVERIFY(lastHeadingError(a) < 0.05);
        QVERIFY(lastHeadingError(b) > 0.5);
        QVERIFY(a.ate < 0.06);
        QVERIFY(a.ate < b.ate);
    }
    void fusedImuNoWorseThanEither() {
        // lab-slip with a drifting gyro (bias 0.03 rad/s: 2.7 rad over the tour if integrated
        // raw). The odometry alone misses the 56 deg spin; the raw gyro alone drifts; the
        // fused rotation (gyro, its bias learnt against the odometry while the wheels report
        // no turn) must be no worse than either. (imuRemovesSlipGhost has the default bias.)
        for (const double bias : {0.03}) {
            Scenario slip = shippedScenario("lab-slip");
            slip.imu = ImuConfig{};
            slip.imu.bias = bias;
            RbpfOptions fused{3, 2, true, true}, gyro{3, 2, true, false}, odometry{3, 2, false};
            RbpfMapper mf(labParams(10), fused), mg(labParams(10), gyro),
                mo(labParams(10), odometry);
            const RunResult f = runScenario(slip, mf);
            const RunResult g = runScenario(slip, mg);
            const RunResult o = runScenario(slip, mo);
            qInfo(
                "lab-slip, gyro bias %.4f rad/s: ATE fused %.3f m, gyro alone %.3f m, odometry "
                "alone %.3f m; max heading error %.3f / %.3f / %.3f rad",
                bias, f.ate, g.ate, o.ate, f.max_heading_error, g.max_heading_error,
                o.max_heading_error);
            QVERIFY(f.ate <= std::min(g.ate, o.ate) + 0.005);
            QVERIFY(f.max_heading_error < 0.1);
            QVERIFY(f.ate < 0.06);
            // The learnt bias keeps the heading closer than the raw gyro does.
            QVERIFY(f.max_heading_error < 0.75 * g.max_heading_error);
        }
    }
    void copyOnWriteTiles() {
        SharedTileMap a(0.05, {-2, -2, 2, 2});
        a.prepareWrite();
        for (int x = -64; x < 64; ++x) a.writable(x, 5).hit(0.0f, 0.0f);  // 4 tiles
        QCOMPARE(a.tileCount(), std::size_t(4));
        SharedTileMap b = a;  // shares all tiles
        a.prepareWrite();
        b.prepareWrite();
        b.writable(3, 5).pass();  // clones one tile only
        QCOMPARE(b.cell(3, 5)->visits, std::uint16_t(2));
        QCOMPARE(a.cell(3, 5)->visits, std::uint16_t(1));  // the original is untouched
        std::size_t shared = 0;
        for (std::size_t i = 0; i < a.tiles().size(); ++i)
            if (a.tiles()[i] && a.tiles()[i] == b.tiles()[i]) ++shared;
        QCOMPARE(shared, std::size_t(3));
        // Growth moves tile pointers, never cells: world cell (3, 5) keeps its value.
        b.growTo({-10, -7, 9, 4});
        QCOMPARE(b.cell(3, 5)->visits, std::uint16_t(2));
        QCOMPARE(b.cell(-64, 5)->n, std::uint16_t(1));
        QVERIFY(b.cell(-300, 5) == nullptr);
    }
    void sharedTilesKeepMemorySmall() {
        // In the 40 m x 30 m building a particle clones only the tiles in view (10 m beams)
        // after a resampling; the rest stays shared.
        GMappingParams p = labParams(30);
        p.xmin = p.ymin = -10;
        p.xmax = p.ymax = 50;
        p.maxUrange = 10.0;
        RbpfMapper m(p, {5, 2});
        runScenario("building", m, 900);
        std::size_t references = 0;
        for (std::size_t i = 0; i < 30; ++i) references += m.particleTiles(i);
        qInfo("30 particles: %zu distinct tiles for %zu tile references (one map: %zu tiles)",
              m.distinctTiles(), references, m.particleTiles(m.bestParticle()));
        QVERIFY(m.particleTiles(0) > 0);
        QVERIFY(m.distinctTiles() < references * 6 / 10);
    }
    void trajectoryTreeSharesAndFreesIteratively() {
        // Two branches share their past; a million-node chain is freed without deep recursion.
        auto root = std::make_shared<TrajectoryNode>(TimedPose{0.0, {}}, Pose2D{}, true, nullptr);
        std::shared_ptr<const TrajectoryNode> tip = root;
        for (int i = 1; i < 1000000; ++i)
            tip = std::make_shared<TrajectoryNode>(TimedPose{double(i), {}}, Pose2D{}, false, tip);
        auto a = std::make_shared<TrajectoryNode>(TimedPose{-1.0, {}}, Pose2D{}, true, tip);
        auto b = std::make_shared<TrajectoryNode>(TimedPose{-2.0, {}}, Pose2D{}, true, tip);
        QCOMPARE(a->parent.get(), b->parent.get());
        tip.reset();
        a.reset();
        QCOMPARE(root.use_count(), 2L);  // still held through b's chain
        b.reset();
        QCOMPARE(root.use_count(), 1L);
    }
    void mapOverReachesEveryParticle() {
        RbpfMapper m(labParams(6), {2, 1});
        runScenario("lab", m, 60);
        OccupancyGrid g = m.map();
        // An occupied cell (a wall) and a free cell; the operator flips both.
        std::size_t wall = g.data().size(), free = g.data().size();
        for (std::size_t i = 0; i < g.data().size(); ++i) {
            if (wall == g.data().size() && g.data()[i] >= 90) wall = i;
            if (free == g.data().size() && g.data()[i] == 0) free = i;
        }
        QVERIFY(wall < g.data().size() && free < g.data().size());
        g.mutableData()[wall] = 0;
        g.mutableData()[free] = 100;
        const std::size_t edited[] = {wall, free};
        m.mapOver(g, edited);
        for (std::size_t p = 0; p < 6; ++p) {
            const OccupancyGrid pm = m.particleMap(p);
            const GridInfo& gi = g.info();
            const CellIndex wc = gi.cellAt(wall), fc = gi.cellAt(free);
            QVERIFY(pm.valueAtWorld(gi.cellCenterX(wc.x), gi.cellCenterY(wc.y)) <
                    kOccupiedThreshold);
            QVERIFY(pm.valueAtWorld(gi.cellCenterX(fc.x), gi.cellCenterY(fc.y)) >=
                    kOccupiedThreshold);
        }
    }
    void resetPoseReseedsParticles() {
        RbpfMapper m(labParams(10), {4, 2});
        runScenario("lab", m, 30);
        const Pose2D target{3.0, -2.0, 1.0};
        const OccupancyGrid shown = m.map();
        const std::vector<TimedPose> path = m.trajectory();
        m.resetPose(target);
        // Every hypothesis continues from the map and path the operator saw.
        QVERIFY(m.map() == shown);
        for (std::size_t p = 0; p < m.particlePoses().size(); ++p)
            QVERIFY(m.particleMap(p) == shown);
        const std::vector<TimedPose> after = m.trajectory();
        QCOMPARE(after.size(), path.size());
        QCOMPARE(after.back().pose.x, path.back().pose.x);
        for (const Pose2D& p : m.particlePoses()) {
            QVERIFY(std::hypot(p.x - target.x, p.y - target.y) < 0.2);
            QVERIFY(std::abs(normalizeAngle(p.theta - target.theta)) < 0.1);
        }
        double sum = 0.0;
        for (double w : m.weights()) sum += w;
        QVERIFY(std::abs(sum - 1.0) < 1e-12);
    }
    void mitCsailSlice() {
        AUGMAP_REQUIRE_SHARED(raw_path, "mit-csail/mit-csail.clf.gz");
        AUGMAP_REQUIRE_SHARED(ref_path, "mit-csail/csail-corrected.log.gz");
        std::vector<LaserScan> raw = readCarmenScans(raw_path);
        raw.resize(200);
        const std::vector<LaserScan> ref = readCarmenScans(ref_path);
        GMappingParams p;
        p.particles = 15;
        p.xmin = p.ymin = -30;
        p.xmax = p.ymax = 30;
        RbpfMapper m(p, {0, 2});
        for (const LaserScan& s : raw) m.addScan(s);
        const auto traj = m.trajectory();
        QCOMPARE(traj.size(), std::size_t(200));
        std::vector<Pose2D> est, gt, odo;
        for (auto [i, j] : pairScansByRanges(raw, ref)) {
            est.push_back(traj[i].pose);
            gt.push_back(ref[j].odom);
            odo.push_back(raw[i].odom);
        }
        QVERIFY(est.size() >= 25);
        const double ate = absoluteTrajectoryError(est, gt).rmse;
        const double odo_ate = absoluteTrajectoryError(odo, gt).rmse;
        qInfo("mit-csail first 200 scans: %zu paired, ATE %.3f m (odometry %.3f m)", est.size(),
              ate, odo_ate);
        QVERIFY(ate < 0.15);
        QVERIFY(ate < odo_ate);
    }
};

QTEST_APPLESS_MAIN(TstRbpfMapper)
#include "tst_rbpf_mapper.moc"
