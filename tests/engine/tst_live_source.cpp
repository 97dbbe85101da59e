// LiveSource and the pipeline on a live stream: "nothing yet" apart from the end of the stream,
// readings pushed from another thread, drops and rates counted, remote edits merged by Table I.
#include <QtTest>

#include <atomic>
#include <thread>

#include "merge/merge_rule.h"
#include "merge/remote_edits.h"
#include "pipeline/mapping_pipeline.h"
#include "sim/scenario.h"
#include "slam/log_odds_mapper.h"
#include "sources/live_source.h"
#include "sources/simulator_source.h"
#include "test_data.h"

using namespace augmap;
using namespace std::chrono_literals;

namespace {
std::vector<SensorReading> labReadings(std::size_t max_scans) {
    auto sim = makeSimulatorSource(
        loadScenario(augmap::test::sourcePath("resources/scenarios/lab.json")), std::nullopt);
    std::vector<SensorReading> out;
    std::size_t scans = 0;
    while (auto r = sim->next()) {
        if (std::holds_alternative<LaserScan>(*r) && ++scans > max_scans) break;
        out.push_back(std::move(*r));
    }
    return out;
}

// A link that hands the pipeline the edit grids a test gives it and counts publications.
class TestLink final : public MapLink {
public:
    void publishMaps(const MapUpdate& u) override {
        ++published;
        last_m = u.navigation;
        last_h = u.merged;
    }
    void relayReading(const SensorReading&) override { ++relayed; }
    std::vector<OccupancyGrid> takeRemoteEdits() override { return std::exchange(edits, {}); }

    std::vector<OccupancyGrid> edits;
    std::size_t published = 0, relayed = 0;
    std::shared_ptr<const OccupancyGrid> last_m, last_h;
};
}  // namespace

class TstLiveSource : public QObject {
    Q_OBJECT
private slots:
    void nothingYetIsNotTheEnd() {
        auto live = std::make_shared<LiveSource>("test robot");
        MappingPipeline p(readerOf(live), std::make_unique<LogOddsMapper>());
        QVERIFY(!p.step());
        QVERIFY(p.waiting());
        QVERIFY(!p.finished());
        live->close();
        QVERIFY(!p.step());
        QVERIFY(!p.waiting());
        QVERIFY(p.finished());
    }

    void readingsPushedFromAnotherThreadAreAllMapped() {
        const std::vector<SensorReading> readings = labReadings(120);
        std::size_t scans = 0;
        for (const SensorReading& r : readings) scans += std::holds_alternative<LaserScan>(r);
        auto live = std::make_shared<LiveSource>("test robot");
        std::atomic<int> wakeups{0};
        MappingPipeline p(readerOf(live), std::make_unique<LogOddsMapper>());
        p.setReadyCallback([&] { ++wakeups; });
        std::thread robot([&] {
            for (std::size_t i = 0; i < readings.size(); ++i) {
                live->push(readings[i]);
                if (i % 50 == 0) std::this_thread::sleep_for(2ms);
            }
            live->close();
        });
        std::size_t publications = 0, waits = 0;
        while (!p.finished()) {
            if (p.step()) ++publications;
            if (p.waiting()) {
                ++waits;
                p.waitForReading(100ms);
            }
        }
        robot.join();
        QCOMPARE(p.scansProcessed(), scans);
        QVERIFY(publications >= 5);
        QVERIFY(wakeups.load() >= static_cast<int>(readings.size()));
        p.setReadyCallback({});
        (void)waits;
    }

    void fullQueueDropsTheOldestAndCountsIt() {
        LiveSource live("test robot", 4);
        for (const SensorReading& r : labReadings(10))
            if (std::holds_alternative<LaserScan>(r)) live.push(r);
        const LinkStatus s = *live.linkStatus();
        QCOMPARE(s.scans_queued, std::uint64_t{10});
        QCOMPARE(s.dropped.at("queue full"), std::uint64_t{6});
        std::size_t left = 0;
        while (live.next()) ++left;
        QCOMPARE(left, std::size_t{4});
    }

    void statusCountsDropsRatesAndWarnings() {
        LiveSource live("ros://test");
        live.setConnection(true, "connected");
        for (int i = 0; i < 10; ++i) live.noteMessage("scan");
        live.dropScan("no odometry at the scan's stamp");
        live.dropScan("no odometry at the scan's stamp");
        live.noteOdometry();
        live.warn("time went backwards by 3.0 s: buffers cleared");
        const LinkStatus s = *live.linkStatus();
        QVERIFY(s.connected);
        QCOMPARE(s.scans_received, std::uint64_t{10});
        QCOMPARE(s.dropped.at("no odometry at the scan's stamp"), std::uint64_t{2});
        QVERIFY(s.rates_hz.at("scan") > 1.9 && s.rates_hz.at("scan") < 2.1);  // 10 in 5 s
        QVERIFY(s.odometry_age >= 0.0 && s.odometry_age < 1.0);
        QCOMPARE(live.skippedLines(), std::size_t{2});
        QCOMPARE(s.reconnects, std::uint64_t{0});
        live.setConnection(false, "link lost; reconnecting");
        live.setConnection(false, "connecting");
        live.setConnection(true, "connected");
        QCOMPARE(live.linkStatus()->reconnects, std::uint64_t{1});
        QVERIFY(live.warnings().empty());  // handed to the consumer at its next read
        live.next();
        QCOMPARE(live.warnings().size(), std::size_t{1});
    }

    void waitReturnsWhenAReadingArrivesOrTheStreamEnds() {
        LiveSource live("test robot");
        std::thread closer([&] {
            std::this_thread::sleep_for(30ms);
            live.close();
        });
        const auto t0 = std::chrono::steady_clock::now();
        live.waitForReading(5s);
        QVERIFY(std::chrono::steady_clock::now() - t0 < 4s);
        closer.join();
        QVERIFY(live.ended());
    }

    // A remote UI's U in its own (coarser) geometry lands in the world where it was drawn, is
    // merged by Table I, relayed readings and publications reach the link, and a newer remote U
    // replaces the older one.
    void remoteEditsAreMergedWorldAnchored() {
        const std::vector<SensorReading> readings = labReadings(60);
        auto live = std::make_shared<LiveSource>("test robot");
        auto link = std::make_shared<TestLink>();
        MappingPipeline p(readerOf(live), std::make_unique<LogOddsMapper>());
        p.addLink(link);
        for (const SensorReading& r : readings) live->push(r);
        while (!p.waiting()) p.step();
        QVERIFY(link->published > 0);
        QCOMPARE(link->relayed, readings.size());
        // 0.2 m cells: a 1 m x 0.2 m forced-occupied bar at x 1..2, y 1..1.2.
        OccupancyGrid u(GridInfo{0.2, 0.0, 0.0, 20, 20}, 0);
        for (int x = 5; x < 10; ++x) u.mutableData()[u.info().index({x, 5})] = kEditOccupied;
        link->edits.push_back(u);
        p.step();
        const MapUpdate up = p.publish();
        const GridInfo& info = up.merged->info();
        const auto at = [&](const OccupancyGrid& g, double x, double y) {
            return g.data()[info.index(info.worldToCell(x, y))];
        };
        QCOMPARE(int(at(*up.merged, 1.5, 1.1)), 100);
        QCOMPARE(int(at(*up.navigation, 1.5, 1.1)), 100);
        QCOMPARE(int(at(*up.merged, 1.5, 1.3)), int(mergeCell(at(*up.robot, 1.5, 1.3), 0).h));
        // The operator's own whole layer (sent from the app) keeps the remote U where it has
        // no edit of its own.
        EditLayer local(info.resolution);
        const WorldCell elsewhere = info.toWorldCell(info.worldToCell(3.5, 3.5));
        local.set(elsewhere, kEditOccupied);
        p.setEdits(local);
        const MapUpdate mixed = p.publish();
        QCOMPARE(int(at(*mixed.merged, 1.5, 1.1)), 100);
        QCOMPARE(int(at(*mixed.merged, 3.5, 3.5)), 100);
        // The newer U (empty) replaces it.
        link->edits.push_back(OccupancyGrid(GridInfo{0.2, 0.0, 0.0, 20, 20}, 0));
        p.step();
        const MapUpdate up2 = p.publish();
        QCOMPARE(int(at(*up2.merged, 1.5, 1.1)), int(mergeCell(at(*up2.robot, 1.5, 1.1), 0).h));
        // A bad one is refused with a warning and changes nothing.
        OccupancyGrid bad(GridInfo{0.2, 0.0, 0.0, 2, 2}, 0);
        bad.mutableData()[0] = 42;
        link->edits.push_back(bad);
        p.step();
        QCOMPARE(p.linkWarnings().size(), std::size_t{1});
        QVERIFY(!p.finished());
    }

    void remoteGridResampledOntoTheMapLattice() {
        OccupancyGrid u(GridInfo{0.1, -1.0, -1.0, 4, 4}, 0);
        u.mutableData()[u.info().index({1, 2})] = kEditFree;  // world x -0.9..-0.8, y -0.8..-0.7
        const EditLayer l = editLayerFromRemoteGrid(u, 0.05);
        QCOMPARE(l.size(), std::size_t{4});
        QCOMPARE(int(l.get({-18, -16})), int(kEditFree));  // centre (-0.875, -0.775)
        QCOMPARE(int(l.get({-17, -15})), int(kEditFree));
        QCOMPARE(int(l.get({-16, -16})), int(kEditNone));
        OccupancyGrid huge(GridInfo{10.0, 0.0, 0.0, 100, 100}, 0);
        QVERIFY_THROWS_EXCEPTION(EditError, editLayerFromRemoteGrid(huge, 0.05, 1'000'000));
    }
};

QTEST_APPLESS_MAIN(TstLiveSource)
#include "tst_live_source.moc"
