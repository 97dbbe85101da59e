// GraphMapper: parameters, determinism, a simulated loop closed, a false closure rejected, the
// operator's closure and its undo, a pose correction as a prior, world-anchored edits, redraws.
#include <QtTest>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "eval/map_accuracy.h"
#include "eval/trajectory_eval.h"
#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "ring_scenario.h"
#include "sim/scenario.h"
#include "slam/graph/correlative_matcher.h"
#include "slam/graph/graph_mapper.h"
#include "sources/simulator_source.h"
#include "test_data.h"

using namespace augmap;

namespace {

// The ring corridor of ring_scenario.h (tests/support).
Scenario ringScenario(double overlap = 7.0) {
    return parseScenario(augmap::test::ringScenarioJson(overlap),
                         "ring (built by tst_graph_mapper)");
}

// One simulated drive, recorded once and replayed into every mapper under test.
struct Sim {
    std::vector<LaserScan> scans;
    std::vector<Pose2D> truth;  // per scan, in the map frame (the true pose at the first scan)
    OccupancyGrid ground_truth;
    Pose2D map_in_truth;
};

const Sim& ringSim(double overlap = 7.0) {
    static std::map<double, Sim> cache;
    auto it = cache.find(overlap);
    if (it != cache.end()) return it->second;
    SimulatorSource src(ringScenario(overlap));
    Sim s;
    while (auto reading = src.next())
        if (auto* scan = std::get_if<LaserScan>(&*reading)) s.scans.push_back(*scan);
    s.map_in_truth = *mapFrameInWorld(src);
    const Pose2D inv = s.map_in_truth.inverse();
    const std::vector<TimedPose>& truth = src.trueTrajectory();
    for (std::size_t i = 0; i < s.scans.size() && i < truth.size(); ++i)
        s.truth.push_back(inv.compose(truth[i].pose));
    s.ground_truth = src.groundTruth();
    return cache.emplace(overlap, std::move(s)).first->second;
}

struct Run {
    std::vector<TimedPose> trajectory;
    std::vector<Pose2D> truth;
    std::vector<LaserScan> scans;
    double ate = 0.0;
    OccupancyGrid map;
    OccupancyGrid ground_truth;
    Pose2D map_in_truth;
};

double ateOf(const std::vector<TimedPose>& est, const std::vector<Pose2D>& truth) {
    std::vector<Pose2D> e;
    for (const TimedPose& t : est) e.push_back(t.pose);
    std::vector<Pose2D> t(truth.begin(), truth.begin() + static_cast<long>(e.size()));
    return absoluteTrajectoryError(e, t).rmse;
}

// Feeds the ring drive (the first max_scans scans; 0 = all) to `m`.
Run runRing(GraphMapper& m, const Sim& sim, std::size_t max_scans = 0) {
    Run r;
    for (const LaserScan& s : sim.scans) {
        m.addScan(s);
        r.scans.push_back(s);
        if (max_scans && r.scans.size() == max_scans) break;
    }
    r.truth = sim.truth;
    r.map_in_truth = sim.map_in_truth;
    r.trajectory = m.trajectory();
    r.ate = ateOf(r.trajectory, r.truth);
    r.map = m.map();
    r.ground_truth = sim.ground_truth;
    return r;
}

// The chain of nodes from odometry alone (no scan match is trusted): the drive drifts by
// metres around the ring, and only loop closures can bring it back.
GraphParams chained() {
    GraphParams p;
    p.local_min_score = 1.0;
    p.local_retry_score = 0.0;
    p.loop_radius = 5.0;
    p.loop_window_rate = 0.05;
    return p;
}

GraphParams noLoops() {
    GraphParams p = chained();
    p.loop_min_score = 1.0;  // no automatic closure can score this
    return p;
}

// The true pose of node i (map frame), from the scan with the node's stamp.
Pose2D trueNodePose(const GraphMapper& m, const Run& r, std::size_t i) {
    const double stamp = m.nodes()[i].stamp;
    for (std::size_t k = 0; k < r.scans.size(); ++k)
        if (r.scans[k].stamp == stamp) return r.truth[k];
    return {};
}

double maxNodeShift(const std::vector<TimedPose>& a, const std::vector<TimedPose>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        d = std::max(d, std::hypot(a[i].pose.x - b[i].pose.x, a[i].pose.y - b[i].pose.y));
    return d;
}

}  // namespace

class TstGraphMapper : public QObject {
    Q_OBJECT
private slots:
    void params() {
        GraphParams p;
        QCOMPARE(p.node_distance, 0.5);
        QCOMPARE(p.node_angle, 0.5);
        setGraphParam(p, "loop_min_score", 0.7);
        QCOMPARE(getGraphParam(p, "loop_min_score"), 0.7);
        setGraphParam(p, "local_nodes", 12);
        QCOMPARE(p.local_nodes, 12);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGraphParam(p, "local_nodes", 1.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGraphParam(p, "loop_min_score", 2));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, setGraphParam(p, "no_such", 1));
        QVERIFY(listGraphParams().size() > 20);
        // The mapper kind and its name meet in one place.
        QCOMPARE(mapperKindName(SourceSpec::MapperKind::Graph), std::string("graph"));
        QVERIFY(mapperKindFromName("graph") == SourceSpec::MapperKind::Graph);
        QVERIFY(!mapperKindFromName("slam"));
        SourceSpec spec;
        spec.mapper = SourceSpec::MapperKind::Graph;
        SourceSpec back;
        sourceSpecFromJson(sourceSpecToJson(spec), back);
        QVERIFY(back.mapper == SourceSpec::MapperKind::Graph);
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            validateMapperParams(SourceSpec::MapperKind::Graph, {{"particles", 30}}));
    }

    void correlativeMatcherFindsAnOffset() {
        // A U-shaped reference on cell centres (the field holds each point at its cell's
        // centre); the scan is the same points seen from (0.3, -0.2, 0.1).
        std::vector<Point2> ref, scan;
        for (int i = 0; i < 80; ++i) {
            ref.push_back({0.025 + 0.05 * i, 0.025});
            ref.push_back({0.025, 0.025 + 0.05 * i});
            ref.push_back({4.025, 0.025 + 0.05 * i});
        }
        const Pose2D truth{0.3, -0.2, 0.1};
        const Pose2D inv = truth.inverse();
        for (const Point2& p : ref) {
            const Pose2D q = inv.compose({p.x, p.y, 0});
            scan.push_back({q.x, q.y});
        }
        LikelihoodField f(0.05, 0.05, ref, 1.0);
        f.buildLevels(levelsFor(0.5, 0.05));
        const CorrelativeResult r = matchCorrelative(f, scan, {}, {0.5, 0.2}, 0.3);
        QVERIFY(r.found);
        QVERIFY2(std::hypot(r.pose.x - truth.x, r.pose.y - truth.y) < 0.02,
                 qPrintable(QString("%1 %2").arg(r.pose.x).arg(r.pose.y)));
        QVERIFY(std::abs(r.pose.theta - truth.theta) < 0.01);
        QVERIFY(r.score > 0.8);
    }

    void deterministic() {
        // The odometry chain, and the defaults (nodes matched to the local map, the scans
        // between nodes matched too, closures): two runs agree to the bit.
        const Sim& sc = ringSim();
        for (const GraphParams& p : {chained(), GraphParams{}}) {
            GraphMapper a{p}, b{p};
            const Run ra = runRing(a, sc), rb = runRing(b, sc);
            QCOMPARE(ra.trajectory.size(), rb.trajectory.size());
            for (std::size_t i = 0; i < ra.trajectory.size(); ++i) {
                QCOMPARE(ra.trajectory[i].pose.x, rb.trajectory[i].pose.x);
                QCOMPARE(ra.trajectory[i].pose.y, rb.trajectory[i].pose.y);
                QCOMPARE(ra.trajectory[i].pose.theta, rb.trajectory[i].pose.theta);
            }
            QVERIFY(ra.map.data() == rb.map.data());
            QCOMPARE(a.closures().size(), b.closures().size());
        }
    }

    void scanMatchingClosesTheSimulatedLoop() {
        // The defaults (scan matching, scans between nodes matched, closures): the ring closes
        // to under 12 cm, and its closures keep it there. Known limit: with anisotropic match
        // weights (seq_anisotropy > 1) a false closure 2.2 m along a corridor passes the gate
        // and the residual check and folds this ring (ATE 0.65-0.70 m against 0.09 m without
        // closures; the defaults before 2026-12-18 did the same, 0.71 m), so they are not the
        // default: see BENCHMARKS.md.
        const Sim& sc = ringSim();
        GraphParams p;
        GraphParams open = p;
        open.loop_min_score = 1.0;  // no automatic closure can score this
        GraphMapper m{p}, o{open};
        const Run r = runRing(m, sc), ro = runRing(o, sc);
        qInfo("ring, scan matching: %zu nodes, %zu closures, ATE %.3f m (without closures %.3f m)",
              m.nodeCount(), m.closures().size(), r.ate, ro.ate);
        QVERIFY(m.closures().size() >= 3);
        QVERIFY(o.closures().empty());
        QVERIFY(r.ate < 0.12);
        QVERIFY(r.ate <= ro.ate);
    }

    void weakMatchDirectionIsLooselyWeighted() {
        // Two long parallel walls (a bare corridor along x): the score is flat along x and
        // sharp across it.
        std::vector<Point2> ref;
        for (int i = 0; i < 200; ++i) {
            ref.push_back({0.025 + 0.05 * i, -0.975});
            ref.push_back({0.025 + 0.05 * i, 1.025});
        }
        LikelihoodField f(0.05, 0.06, ref, 1.0);
        std::vector<Point2> scan;
        for (int i = 60; i < 140; ++i) {
            scan.push_back({0.05 * i - 5.0, -1.0});
            scan.push_back({0.05 * i - 5.0, 1.0});
        }
        const Curvature k = translationCurvature(f, scan, {5.0, 0.025, 0.0}, 0.05);
        QVERIFY2(k.yy > 50.0 * std::abs(k.xx), qPrintable(QString("%1 %2").arg(k.xx).arg(k.yy)));
        // An edge weighted 4x looser along x than across: the same residual costs 4x fewer
        // sigmas along the corridor.
        PoseGraph g;
        g.addNode({0, 0, 0});
        g.addNode({1.1, 0, 0});
        g.addNode({1.0, 0.1, 0});
        GraphEdge along;
        along.from = 0;
        along.to = 1;
        along.measured = {1.0, 0, 0};
        along.sigma_xy = 0.01;
        along.sqrt_info_xy = {1.0 / 0.04, 0.0, 1.0 / 0.01};
        GraphEdge across = along;
        across.to = 2;
        g.addEdge(along);
        g.addEdge(across);
        QCOMPARE(g.residualSigmas(0), 0.1 / 0.04);
        QCOMPARE(g.residualSigmas(1), 0.1 / 0.01);
    }

    void closesTheSimulatedLoop() {
        const Sim& sc = ringSim();
        GraphMapper with{chained()}, without{noLoops()};
        const Run rw = runRing(with, sc), ro = runRing(without, sc);
        const MapAccuracy fw = computeMapAccuracy(rw.map, rw.ground_truth, rw.map_in_truth);
        const MapAccuracy fo = computeMapAccuracy(ro.map, ro.ground_truth, ro.map_in_truth);
        qInfo(
            "ring: %zu nodes, %zu closures, ATE %.3f m (without closures %.3f m), F1 %.3f "
            "(%.3f)",
            with.nodeCount(), with.closures().size(), rw.ate, ro.ate, fw.f1, fo.f1);
        QVERIFY(!with.closures().empty());
        QVERIFY(without.closures().empty());
        QVERIFY(rw.ate < 0.3);
        QVERIFY(rw.ate < 0.5 * ro.ate);
        QCOMPARE(with.health().resamples, with.stats().accepted);
    }

    void falseClosureIsRejected() {
        const Sim& sc = ringSim();
        GraphMapper m{chained()};
        runRing(m, sc);
        const std::size_t closures = m.closures().size();
        const std::vector<TimedPose> before = m.nodes();
        const std::size_t a = 5, b = m.nodeCount() - 3;
        const Pose2D now = before[a].pose.between(before[b].pose);
        // A plausible-looking match 1.5 m off along the corridor, scored high.
        const Pose2D wrong = now.compose({1.5, 0.0, 0.0});
        QVERIFY(!m.offerClosure(a, b, wrong, 0.9));
        QCOMPARE(m.closures().size(), closures);
        QCOMPARE(maxNodeShift(m.nodes(), before), 0.0);  // the graph is as it was
        // The same check keeps a closure that agrees with the map.
        QVERIFY(m.offerClosure(a, b, now.compose({0.02, 0.0, 0.0}), 0.9));
        QCOMPARE(m.closures().size(), closures + 1);
        // A closure that does not score enough is not even tried.
        QVERIFY(!m.offerClosure(a, b, now, 0.1));
    }

    void falseClosureFoldsNothingWhenForcedThroughTheResidualCheck() {
        // Without the gate (huge), only the check after optimising stands between a wrong
        // closure and the map: it must still refuse, and leave the graph as it was.
        const Sim& sc = ringSim();
        GraphParams p = chained();
        p.gate_translation = 100.0;
        p.odom_sigma_xy = 0.03;  // a chain as stiff as scan matching makes it
        p.odom_sigma_theta = 0.01;
        GraphMapper m{p};
        runRing(m, sc);
        const std::vector<TimedPose> before = m.nodes();
        const std::size_t a = 5, b = m.nodeCount() - 3;
        const Pose2D wrong = before[a].pose.between(before[b].pose).compose({2.0, 0.5, 0.2});
        QVERIFY(!m.closures().empty());
        const int rejected = m.stats().rejected_residual;
        QVERIFY(!m.offerClosure(a, b, wrong, 0.95));
        QCOMPARE(m.stats().rejected_residual, rejected + 1);
        QCOMPARE(maxNodeShift(m.nodes(), before), 0.0);
    }

    void manualClosureAndUndo() {
        // Automatic closures off: the operator drags the last node onto where it belongs.
        const Sim& sc = ringSim();
        GraphMapper m{noLoops()};
        const Run r = runRing(m, sc);
        const std::size_t k = m.nodeCount() - 1;
        const Pose2D truth = trueNodePose(m, r, k);
        const std::vector<TimedPose> before = m.nodes();
        // Dropped 10 cm and 3 degrees off: the scan is matched into place around the drop.
        const Pose2D drop{truth.x + 0.1, truth.y - 0.05, truth.theta + 0.05};
        const std::optional<int> id = m.addManualClosure(k, drop);
        QVERIFY(id);
        const std::vector<LoopClosure> cl = m.closures();
        QCOMPARE(cl.size(), std::size_t(1));
        QVERIFY(cl[0].kind == ClosureKind::Manual);
        QVERIFY(cl[0].enabled);
        QVERIFY(cl[0].to == k);
        const double ate_after = ateOf(m.trajectory(), r.truth);
        qInfo("manual closure: ATE %.3f -> %.3f m; node %zu now %.3f m from its true place", r.ate,
              ate_after, k,
              std::hypot(m.nodes()[k].pose.x - truth.x, m.nodes()[k].pose.y - truth.y));
        QVERIFY(ate_after < 0.5 * r.ate);
        QVERIFY(std::hypot(m.nodes()[k].pose.x - truth.x, m.nodes()[k].pose.y - truth.y) < 0.2);
        // Undo: the closure is removed and the map unfolds back to where it was.
        QVERIFY(m.setClosureEnabled(*id, false));
        QVERIFY(!m.closures()[0].enabled);
        QVERIFY(maxNodeShift(m.nodes(), before) < 0.01);
        QVERIFY(std::abs(ateOf(m.trajectory(), r.truth) - r.ate) < 0.01);
        // Redo.
        QVERIFY(m.setClosureEnabled(*id, true));
        QVERIFY(std::abs(ateOf(m.trajectory(), r.truth) - ate_after) < 0.01);
        QVERIFY(!m.setClosureEnabled(*id + 100, false));
        QVERIFY(!m.addManualClosure(m.nodeCount() + 5, drop));
    }

    void removingAnAutomaticClosureUnfoldsTheMap() {
        const Sim& sc = ringSim();
        GraphMapper m{chained()};
        const Run r = runRing(m, sc);
        std::vector<LoopClosure> cl = m.closures();
        QVERIFY(!cl.empty());
        const double ate_closed = r.ate;
        for (const LoopClosure& c : cl) QVERIFY(m.setClosureEnabled(c.id, false));
        const double ate_open = ateOf(m.trajectory(), r.truth);
        qInfo("all %zu closures removed: ATE %.3f -> %.3f m", cl.size(), ate_closed, ate_open);
        QVERIFY(ate_open > 2.0 * ate_closed);
        for (const LoopClosure& c : m.closures()) QVERIFY(!c.enabled);
        for (const LoopClosure& c : cl) QVERIFY(m.setClosureEnabled(c.id, true));
        QVERIFY(std::abs(ateOf(m.trajectory(), r.truth) - ate_closed) < 0.02);
    }

    void poseCorrectionIsAPriorOnTheCurrentNode() {
        const Sim& sc = ringSim();
        GraphMapper m{chained()};
        const Run r = runRing(m, sc, 60);
        const std::vector<TimedPose> before = m.nodes();
        const Pose2D now = m.pose();
        const Pose2D corrected{now.x + 0.4, now.y - 0.3, now.theta + 0.1};
        m.resetPose(corrected);
        QCOMPARE(m.pose(), corrected);
        QCOMPARE(m.graph().priors().size(), std::size_t(1));
        QCOMPARE(m.graph().priors()[0].node, m.nodeCount() - 1);
        // The older nodes stay where they were; the current one moved by the correction.
        const std::vector<TimedPose> after = m.nodes();
        for (std::size_t i = 0; i + 1 < after.size(); ++i)
            QVERIFY(std::hypot(after[i].pose.x - before[i].pose.x,
                               after[i].pose.y - before[i].pose.y) < 1e-6);
        QVERIFY(std::hypot(after.back().pose.x - before.back().pose.x,
                           after.back().pose.y - before.back().pose.y) > 0.4);
        // Mapping goes on from the corrected pose: the next scan becomes a node near it.
        m.addScan(sc.scans[60]);
        QCOMPARE(m.nodeCount(), after.size() + 1);
        QVERIFY(std::hypot(m.pose().x - corrected.x, m.pose().y - corrected.y) < 0.5);
        (void)r;
    }

    void editsStayInTheWorldThroughAnOptimisation() {
        const Sim& sc = ringSim();
        GraphMapper m{noLoops()};
        const Run r = runRing(m, sc);
        // The operator forces a block of cells occupied in the corridor and one wall cell free.
        OccupancyGrid g = m.map();
        const GridInfo& gi = g.info();
        std::vector<std::size_t> edited;
        auto& d = g.mutableData();
        const CellIndex c0 = gi.worldToCell(12.0, 0.95);  // under the robot's path
        for (int dy = 0; dy < 3; ++dy)
            for (int dx = 0; dx < 3; ++dx) {
                const std::size_t i = gi.index({c0.x + dx, c0.y + dy});
                d[i] = 100;
                edited.push_back(i);
            }
        const std::vector<TimedPose> before = m.nodes();
        m.mapOver(g, edited);
        const OccupancyGrid g1 = m.map();
        QCOMPARE(m.graphMap().lastRenderedTiles(), std::size_t(1));  // only the edited tile
        for (std::size_t i : edited)
            QCOMPARE(
                g1.valueAtWorld(gi.cellCenterX(gi.cellAt(i).x), gi.cellCenterY(gi.cellAt(i).y)),
                std::int8_t(100));
        // A closure that moves the map: the edits stay where the operator put them.
        const std::size_t k = m.nodeCount() - 1;
        QVERIFY(m.addManualClosure(k, trueNodePose(m, r, k)));
        QVERIFY(maxNodeShift(m.nodes(), before) > 0.3);
        const OccupancyGrid g2 = m.map();
        for (std::size_t i : edited) {
            const double x = gi.cellCenterX(gi.cellAt(i).x), y = gi.cellCenterY(gi.cellAt(i).y);
            QCOMPARE(g2.valueAtWorld(x, y), std::int8_t(100));
        }
        // Not every tile was redrawn: the start of the ring did not move.
        const std::size_t tiles = static_cast<std::size_t>((g2.info().width / GraphMap::kTile) *
                                                           (g2.info().height / GraphMap::kTile));
        QVERIFY(m.graphMap().lastRenderedTiles() < tiles);
        // An undone edit (no longer in M's edited set) gives the cells back to the scans.
        m.mapOver(g, {});
        const OccupancyGrid g3 = m.map();
        std::size_t still = 0;
        for (std::size_t i : edited)
            still += g3.valueAtWorld(gi.cellCenterX(gi.cellAt(i).x),
                                     gi.cellCenterY(gi.cellAt(i).y)) == 100;
        QCOMPARE(still, std::size_t(0));
    }

    void gAfterAClosureEqualsAFullRedraw() {
        // Issue 13: after an optimisation only the nodes that moved are redrawn (taken out at
        // the pose they were drawn at, drawn at the new one). With the redraw thresholds at 0
        // every moved node is redrawn, so the incrementally kept G must equal G drawn from
        // scratch from the optimised nodes, cell for cell; a stale copy of a moved scan (old
        // contribution not removed, or only tiles under the new pose rebuilt) breaks it.
        const Sim& sc = ringSim(-5.0);
        GraphParams p = chained();
        p.redraw_translation = 0.0;
        p.redraw_rotation = 0.0;
        GraphMapper m{p};
        const Run r = runRing(m, sc);
        const std::vector<TimedPose> before = m.nodes();
        (void)m.map();  // the cache the next render() updates tile by tile
        const std::size_t k = m.nodeCount() - 1;
        QVERIFY(m.addManualClosure(k, trueNodePose(m, r, k)));
        QVERIFY(maxNodeShift(m.nodes(), before) > 1.0);  // the closure moves the far nodes
        const OccupancyGrid inc = m.map();
        GraphMap full(p.resolution, p.occ_thresh);
        const std::vector<TimedPose> nodes = m.nodes();
        for (std::size_t i = 0; i < nodes.size(); ++i) full.draw(m.nodeScan(i), nodes[i].pose, +1);
        const OccupancyGrid ref = full.render();
        const GridInfo& gi = inc.info();
        std::size_t differ = 0, known = 0;
        for (std::size_t i = 0; i < inc.data().size(); ++i) {
            const CellIndex c = gi.cellAt(i);
            const double x = gi.cellCenterX(c.x), y = gi.cellCenterY(c.y);
            const CellIndex rc = ref.info().worldToCell(x, y);
            const std::int8_t want = ref.info().contains(rc) ? ref.at(rc) : kUnknown;
            differ += inc.data()[i] != want;
            known += want != kUnknown;
        }
        // Every cell the full redraw knows lies inside the incremental map's extent.
        std::size_t ref_known = 0;
        for (std::int8_t v : ref.data()) ref_known += v != kUnknown;
        qInfo("G after the closure: %zu cells differ from a full redraw (%zu known)", differ,
              known);
        QCOMPARE(known, ref_known);
        QCOMPARE(differ, std::size_t(0));
    }

    void handClosureFixesTooLittleOverlap() {
        // The drive stops 5 m short of the start, 4 m of sensor range: too little overlap for
        // the automatic search (its match cannot reach loop_min_score). The operator, who knows
        // where the robot is, drags the last node onto its place.
        const Sim& sc = ringSim(-5.0);
        GraphMapper m{chained()};
        const Run r = runRing(m, sc);
        QVERIFY(m.closures().empty());
        const MapAccuracy before = computeMapAccuracy(r.map, r.ground_truth, r.map_in_truth);
        const std::size_t k = m.nodeCount() - 1;
        const Pose2D truth = trueNodePose(m, r, k);
        QVERIFY(m.addManualClosure(k, {truth.x + 0.1, truth.y + 0.1, truth.theta}));
        const double ate = ateOf(m.trajectory(), r.truth);
        const MapAccuracy after = computeMapAccuracy(m.map(), r.ground_truth, r.map_in_truth);
        qInfo(
            "too little overlap: no automatic closure; by hand ATE %.3f -> %.3f m, F1 %.3f -> "
            "%.3f (precision %.3f -> %.3f, recall %.3f -> %.3f)",
            r.ate, ate, before.f1, after.f1, before.precision, after.precision, before.recall,
            after.recall);
        QVERIFY(ate < 0.5 * r.ate);
    }

    void pipelineCarriesClosuresAndTheOperatorsCommands() {
        // The engine API the app drives: closures published with every map, a hand closure by
        // the scan's stamp, its undo; a mapper that is not a graph mapper refuses politely.
        SourceSpec spec;
        spec.location = augmap::test::sourcePath("resources/scenarios/lab.json");
        spec.mapper = SourceSpec::MapperKind::Graph;
        std::unique_ptr<MappingPipeline> p = makePipeline(spec);
        std::optional<MapUpdate> last;
        while (!p->finished())
            if (auto u = p->step()) last = std::move(u);
        QVERIFY(last);
        QVERIFY(!last->closures.empty());  // the lab's loop closes
        const MapUpdate end = p->publish();
        const std::size_t before = end.closures.size();
        const std::optional<int> id = p->addManualClosure(end.last_scan.stamp, end.pose);
        QVERIFY(id);
        MapUpdate after = p->publish();
        QCOMPARE(after.closures.size(), before + 1);
        QVERIFY(after.closures.back().kind == ClosureKind::Manual);
        QVERIFY(p->setClosureEnabled(*id, false));
        after = p->publish();
        QVERIFY(!after.closures.back().enabled);
        QVERIFY(!p->setClosureEnabled(*id + 1000, false));

        spec.mapper = SourceSpec::MapperKind::Odometry;
        std::unique_ptr<MappingPipeline> q = makePipeline(spec);
        for (int i = 0; i < 50 && !q->finished(); ++i) q->step();
        QVERIFY(!q->addManualClosure(q->stamp(), {}));
        QVERIFY(!q->setClosureEnabled(1, false));
        QVERIFY(q->publish().closures.empty());
    }

    void mapIsRenderedIncrementally() {
        const Sim& sc = ringSim();
        GraphMapper m{chained()};
        runRing(m, sc, 100);
        const OccupancyGrid a = m.map();
        const OccupancyGrid b = m.map();
        QCOMPARE(m.graphMap().lastRenderedTiles(), std::size_t(0));
        QVERIFY(a.data() == b.data());
        QCOMPARE(m.name(), std::string("graph (pose graph)"));
    }
};

QTEST_GUILESS_MAIN(TstGraphMapper)
#include "tst_graph_mapper.moc"
