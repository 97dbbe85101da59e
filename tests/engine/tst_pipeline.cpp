// MappingPipeline: publication period, edits handed back as M, resuming a saved session.
#include <QtTest>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/input_error.h"
#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "sim/scenario.h"
#include "slam/log_odds_mapper.h"
#include "sources/simulator_source.h"
#include "test_data.h"

using namespace augmap;

namespace {
std::unique_ptr<MappingPipeline> labPipeline(SourceSpec::MapperKind kind) {
    SourceSpec spec;
    spec.location = "lab";
    spec.mapper = kind;
    spec.particles = 6;
    spec.scenario_dirs = {augmap::test::sourcePath("resources/scenarios")};
    return makePipeline(spec);
}

// The lab with its stamps rewritten by `clock`: e.g. printed to six digits, as some CARMEN logs
// have them (the clock jumps by 10 s at a time and stands still in between), or on Unix time.
class Restamped final : public SensorSource {
public:
    explicit Restamped(std::function<double(double)> clock)
        : m_sim(makeSimulatorSource(
              loadScenario(augmap::test::sourcePath("resources/scenarios/lab.json")),
              std::nullopt)),
          m_clock(std::move(clock)) {}
    std::optional<SensorReading> next() override {
        std::optional<SensorReading> r = m_sim->next();
        if (r) std::visit([this](auto& v) { v.stamp = m_clock(v.stamp); }, *r);
        return r;
    }
    double progress() const override { return m_sim->progress(); }
    std::string description() const override { return "restamped lab"; }

private:
    std::unique_ptr<SensorSource> m_sim;
    std::function<double(double)> m_clock;
};
}  // namespace

class TstPipeline : public QObject {
    Q_OBJECT
private slots:
    void publishesAtMostEveryHalfSecond() {
        auto p = labPipeline(SourceSpec::MapperKind::Odometry);
        std::vector<double> stamps;
        while (stamps.size() < 10) {
            if (auto u = p->step()) stamps.push_back(u->stamp);
            QVERIFY(!p->finished());
        }
        for (std::size_t i = 1; i < stamps.size(); ++i)
            QVERIFY(stamps[i] - stamps[i - 1] >= 0.5 - 1e-9);
    }

    void publishesWhileTheSensorClockStandsStill() {
        MappingPipeline p(
            std::make_unique<Restamped>([](double t) { return std::floor(t / 10.0) * 10.0; }),
            std::make_unique<LogOddsMapper>());
        std::vector<std::size_t> scans;
        while (!p.finished())
            if (auto u = p.step()) scans.push_back(u->scans_processed);
        // 91 s of tour, 10 scans a second: far more than the ten clock steps would publish.
        QVERIFY2(scans.size() >= 40, std::to_string(scans.size()).c_str());
        for (std::size_t i = 1; i < scans.size(); ++i) QVERIFY(scans[i] - scans[i - 1] <= 20);
    }

    // The operator corrected the pose on a map that was 3 s old while the robot drove on: the
    // correction holds for then, and the pose now follows from it by the odometry since.
    void poseCorrectionForAnEarlierTimeIsCarriedForward() {
        auto p = labPipeline(SourceSpec::MapperKind::Odometry);
        std::optional<MapUpdate> then;
        while (!then || then->stamp < 20.0) then = p->step();
        std::optional<MapUpdate> now;
        while (!now || now->stamp < then->stamp + 3.0) now = p->step();
        const Pose2D moved = then->pose.between(now->pose);
        QVERIFY(std::hypot(moved.x, moved.y) > 0.5);  // the robot did drive on
        const Pose2D corrected = then->pose.compose({0.4, -0.2, 0.15});
        p->resetPose(corrected, then->stamp);
        const Pose2D expected = corrected.compose(moved);
        const Pose2D got = p->publish().pose;
        QVERIFY2(
            std::hypot(got.x - expected.x, got.y - expected.y) < 1e-6,
            qPrintable(
                QString("%1 %2 vs %3 %4").arg(got.x).arg(got.y).arg(expected.x).arg(expected.y)));
        QVERIFY(std::abs(normalizeAngle(got.theta - expected.theta)) < 1e-9);
        // Without a time, or with one older than the odometry kept, the pose is for now.
        p->resetPose(corrected);
        QCOMPARE(p->publish().pose.x, corrected.x);
        p->resetPose(corrected, -1000.0);
        QCOMPARE(p->publish().pose.x, corrected.x);
    }

    // Updates carry the stream's first stamp, so the time since the start can be shown whatever
    // the log's own clock (CARMEN logs count Unix seconds).
    void updatesCarryTheStreamsStart() {
        const double epoch = 1.134e9;
        MappingPipeline p(std::make_unique<Restamped>([epoch](double t) { return t + epoch; }),
                          std::make_unique<LogOddsMapper>());
        std::optional<MapUpdate> u;
        while (!u || u->stamp < epoch + 5.0) u = p.step();
        QCOMPARE(u->start_stamp, epoch);
        QVERIFY(u->stamp - u->start_stamp >= 5.0 && u->stamp - u->start_stamp < 6.0);
    }

    void editsStayInForceAndEnterTheMapper() {
        auto p = labPipeline(SourceSpec::MapperKind::Odometry);
        std::optional<MapUpdate> u;
        while (!u) u = p->step();
        const GridInfo info = u->robot->info();
        // A free cell near the robot, forced occupied.
        const CellIndex c = info.worldToCell(u->pose.x + 0.5, u->pose.y);
        EditLayer layer(info.resolution);
        layer.set(info.toWorldCell(c), 100);
        p->setEdits(layer);
        const double wx = info.cellCenterX(c.x), wy = info.cellCenterY(c.y);
        MapUpdate first = p->publish();
        QCOMPARE(first.merged->valueAtWorld(wx, wy), std::int8_t(100));
        int updates = 0;
        while (updates < 100 && !p->finished())
            if (auto next = p->step()) {
                ++updates;
                QCOMPARE(next->merged->valueAtWorld(wx, wy), std::int8_t(100));
            }
        QCOMPARE(updates, 100);
        // The mapper itself was handed M: its own map holds the cell as occupied too, unless
        // the robot has since seen through it many times.
        QVERIFY(p->mapper().map().valueAtWorld(wx, wy) >= 0);
    }

    void poseCorrectionShowsAtOnce() {
        for (auto kind :
             {SourceSpec::MapperKind::Odometry, SourceSpec::MapperKind::ParticleFilter}) {
            auto p = labPipeline(kind);
            std::optional<MapUpdate> u;
            while (!u) u = p->step();
            const Pose2D corrected{1.25, -0.5, 0.7};
            p->resetPose(corrected);
            // The operator sees the marker where they put it, before the next scan arrives.
            const MapUpdate now = p->publish();
            QCOMPARE(now.pose.x, corrected.x);
            QCOMPARE(now.pose.y, corrected.y);
            QCOMPARE(now.pose.theta, corrected.theta);
        }
    }

    void resumeContinuesOverTheSavedMap() {
        for (auto kind :
             {SourceSpec::MapperKind::Odometry, SourceSpec::MapperKind::ParticleFilter}) {
            auto first = labPipeline(kind);
            std::optional<MapUpdate> last;
            while (!last || last->stamp < 30.0) {
                if (auto u = first->step()) last = std::move(u);
            }
            const OccupancyGrid saved = *last->robot;
            const std::vector<TimedPose> traj = last->trajectory;
            std::size_t occupied = 0;
            for (auto v : saved.data()) occupied += v >= kOccupiedThreshold;
            QVERIFY(occupied > 200);

            auto resumed = labPipeline(kind);
            resumed->resumeFrom(saved, traj, last->stamp);
            std::optional<MapUpdate> u;
            while (!u) u = resumed->step();
            QVERIFY(u->stamp >= last->stamp);
            QVERIFY(resumed->scansProcessed() <= 2);  // the first 30 s were skipped, not mapped
            // The saved walls are in the resumed map, in place.
            std::size_t kept = 0;
            for (std::size_t i = 0; i < saved.data().size(); ++i) {
                if (saved.data()[i] < kOccupiedThreshold) continue;
                const CellIndex c = saved.info().cellAt(i);
                kept += u->robot->valueAtWorld(saved.info().cellCenterX(c.x),
                                               saved.info().cellCenterY(c.y)) >= kOccupiedThreshold;
            }
            QVERIFY2(kept >= occupied * 95 / 100,
                     qPrintable(QString("%1 of %2").arg(kept).arg(occupied)));
            // The trajectory goes on from the saved one.
            QVERIFY(u->trajectory.size() > traj.size());
            QCOMPARE(u->trajectory.front().stamp, traj.front().stamp);
            const Pose2D a = traj.back().pose, b = u->trajectory[traj.size()].pose;
            QVERIFY(std::hypot(a.x - b.x, a.y - b.y) < 0.5);
        }
    }

    // A bad source spec (a session's /settings/source, the journal's source) is an InputError
    // naming the field, like every other bad input; nlohmann's type errors do not escape.
    void badSourceSpecIsAnInputErrorNamingTheField() {
        const nlohmann::json good = sourceSpecToJson(SourceSpec{});
        const auto fieldOf = [](nlohmann::json j) -> std::string {
            SourceSpec spec;
            try {
                sourceSpecFromJson(j, spec);
            } catch (const InputError& e) {
                return e.field();
            }
            return "(accepted)";
        };
        nlohmann::json j = good;
        j["kind"] = "tape";
        QCOMPARE(fieldOf(j), std::string("/kind"));
        j = good;
        j["mapper"] = "slam";
        QCOMPARE(fieldOf(j), std::string("/mapper"));
        j = good;
        j["particles"] = 0;
        QCOMPARE(fieldOf(j), std::string("/particles"));
        j = good;
        j.erase("location");
        QCOMPARE(fieldOf(j), std::string("/location"));
        j = good;
        j["seed"] = "one";  // a wrong type
        QCOMPARE(fieldOf(j), std::string("/seed"));
        j = good;
        j["seed"] = -1;
        QCOMPARE(fieldOf(j), std::string("/seed"));
        j = good;
        j["particles"] = 1.5;  // not a whole number
        QCOMPARE(fieldOf(j), std::string("/particles"));
        j = good;
        j["params"] = {{"minimumScore", "high"}};
        QCOMPARE(fieldOf(j), std::string("/params/minimumScore"));
        j = good;
        j["threads"] = -2;
        QCOMPARE(fieldOf(j), std::string("/threads"));
        QCOMPARE(fieldOf(good), std::string("(accepted)"));
    }
};

QTEST_APPLESS_MAIN(TstPipeline)
#include "tst_pipeline.moc"
