#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include "eval/trajectory_eval.h"
#include "sources/carmen_log_source.h"
#include "test_data.h"

using namespace augmap;

class TstTrajectoryEval : public QObject {
    Q_OBJECT
private slots:
    void rigidFitRecoversTransform() {
        std::vector<Pose2D> ref, est;
        const RigidTransform2D truth{0.7, 3.0, -2.0};
        for (int i = 0; i < 50; ++i) {
            const Pose2D p{i * 0.3, std::sin(i * 0.2) * 2.0, i * 0.05};
            ref.push_back(p);
            // est = truth^-1 applied to ref
            const double c = std::cos(-truth.theta), s = std::sin(-truth.theta);
            const double x = p.x - truth.tx, y = p.y - truth.ty;
            est.push_back({c * x - s * y, s * x + c * y, normalizeAngle(p.theta - truth.theta)});
        }
        const AteResult a = absoluteTrajectoryError(est, ref);
        QVERIFY(a.rmse < 1e-9);
        QVERIFY(std::abs(a.fit.theta - 0.7) < 1e-9);
        QVERIFY(std::abs(a.fit.tx - 3.0) < 1e-9);
        const RelativeErrorResult r = relativeErrors(est, ref, 5.0);
        QVERIFY(r.pairs > 0);
        QVERIFY(r.trans_mean < 1e-9);
        QVERIFY(r.rot_mean < 1e-7);
    }
    void ateOfKnownOffsetNoise() {
        // Alternating +-0.1 m offsets perpendicular to a straight line: ATE 0.1 after the fit.
        std::vector<Pose2D> ref, est;
        for (int i = 0; i < 100; ++i) {
            ref.push_back({i * 0.1, 0.0, 0.0});
            est.push_back({i * 0.1, (i % 2 ? 0.1 : -0.1), 0.0});
        }
        const AteResult a = absoluteTrajectoryError(est, ref);
        QVERIFY(std::abs(a.rmse - 0.1) < 1e-3);
        const RelativeErrorResult r = relativeErrors(est, ref, 1000.0);
        QCOMPARE(r.pairs, std::size_t(100 * 99 / 2));
        // Pairs of equal parity have error 0, of different parity 0.2.
        QVERIFY(std::abs(r.trans_mean - 0.2 * 50.0 * 50.0 / 4950.0) < 1e-9);
    }
    void relativeWithinDistance() {
        std::vector<Pose2D> ref{{0, 0, 0}, {1, 0, 0}, {10, 0, 0}};
        std::vector<Pose2D> est{{0, 0, 0}, {1, 0, 0.1}, {10, 0, 0}};
        const RelativeErrorResult r = relativeErrors(est, ref, 5.0);
        QCOMPARE(r.pairs, std::size_t(1));
        QVERIFY(std::abs(r.rot_mean - 0.1 * 180.0 / std::numbers::pi) < 1e-9);
    }
    void pairsByRangeContent() {
        std::vector<LaserScan> raw(10), ref;
        for (int i = 0; i < 10; ++i) raw[i].ranges = {static_cast<float>(i), 2.0f, 3.0f};
        raw[7].ranges = raw[3].ranges;  // duplicate content: pairing stays in time order
        for (int i : {3, 5, 7, 9}) {
            LaserScan s;
            s.ranges = raw[i].ranges;
            ref.push_back(s);
        }
        LaserScan unmatched;
        unmatched.ranges = {42.0f};
        ref.push_back(unmatched);
        const auto p = pairScansByRanges(raw, ref);
        QCOMPARE(p.size(), std::size_t(4));
        QCOMPARE(p[0], (std::pair<std::size_t, std::size_t>(3, 0)));
        QCOMPARE(p[1], (std::pair<std::size_t, std::size_t>(5, 1)));
        QCOMPARE(p[2], (std::pair<std::size_t, std::size_t>(7, 2)));
        QCOMPARE(p[3], (std::pair<std::size_t, std::size_t>(9, 3)));
    }
    void pairsMitCsailCorrected() {
        AUGMAP_REQUIRE_SHARED(raw_path, "mit-csail/mit-csail.clf.gz");
        AUGMAP_REQUIRE_SHARED(ref_path, "mit-csail/csail-corrected.log.gz");
        const auto raw = readCarmenScans(raw_path);
        const auto ref = readCarmenScans(ref_path);
        QCOMPARE(ref.size(), std::size_t(406));
        const auto p = pairScansByRanges(raw, ref);
        QCOMPARE(p.size(), std::size_t(406));
        QCOMPARE(p.front().first, std::size_t(61));
        QCOMPARE(p.back().first, std::size_t(1916));
        // Raw odometry vs corrected: the raw path drifts, so ATE is clearly above zero.
        std::vector<Pose2D> est, gt;
        for (auto [i, j] : p) {
            est.push_back(raw[i].odom);
            gt.push_back(ref[j].odom);
        }
        const AteResult a = absoluteTrajectoryError(est, gt);
        qInfo("raw odometry vs corrected: ATE rmse %.3f m over %zu poses", a.rmse, a.poses);
        QVERIFY(a.rmse > 0.2);
    }
};

QTEST_APPLESS_MAIN(TstTrajectoryEval)
#include "tst_trajectory_eval.moc"
