#include "cli_run.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_args.h"
#include "core/process_stats.h"
#include "edit/edit_script.h"
#include "eval/map_accuracy.h"
#include "io/atomic_file.h"
#include "io/map_picture.h"
#include "io/map_yaml.h"
#include "pipeline/edit_script_player.h"
#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "slam/gmapping_params.h"
#include "slam/graph/graph_params.h"
#include "sources/live_source.h"
#include "sources/simulator_source.h"

#ifdef AUGMAP_WITH_ROSBRIDGE
#include "cli_rosbridge.h"
#endif

namespace augmap::cli {
namespace {

namespace fs = std::filesystem;

std::string executableDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : exe.parent_path().string();
}

// A one-line progress bar on stderr; redrawn in place on a terminal, every 10 % otherwise.
class Progress {
public:
    explicit Progress(bool enabled) : m_enabled(enabled), m_tty(isatty(STDERR_FILENO) != 0) {}
    void update(double fraction, std::size_t scans, double stamp) {
        if (!m_enabled) return;
        const int pct = static_cast<int>(std::floor(std::clamp(fraction, 0.0, 1.0) * 100.0));
        if (m_tty) {
            if (pct == m_last && scans % 50 != 0) return;
            const int filled = pct * 30 / 100;
            std::fprintf(stderr, "\r[%-30s] %3d %%  %zu scans  t=%.1f s",
                         std::string(filled, '#').c_str(), pct, scans, stamp);
            std::fflush(stderr);
        } else if (pct / 10 != m_last / 10) {
            std::fprintf(stderr, "progress %3d %%  %zu scans  t=%.1f s\n", pct, scans, stamp);
        }
        m_last = pct;
    }
    void done() {
        if (m_enabled && m_tty) std::fputc('\n', stderr);
    }

private:
    bool m_enabled, m_tty;
    int m_last = -1;
};

struct CellCounts {
    std::size_t occupied = 0, free = 0, unknown = 0;
};

CellCounts countCells(const OccupancyGrid& g) {
    CellCounts c;
    for (std::int8_t v : g.data()) {
        if (v < 0)
            ++c.unknown;
        else if (v >= kOccupiedThreshold)
            ++c.occupied;
        else
            ++c.free;
    }
    return c;
}

std::string trajectoryText(const std::vector<TimedPose>& traj) {
    std::ostringstream out;
    out.precision(17);
    for (const TimedPose& p : traj) {
        char line[160];
        std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f\n", p.stamp, p.pose.x, p.pose.y,
                      p.pose.theta);
        out << line;
    }
    return out.str();
}

nlohmann::json accuracyJson(const MapAccuracy& a) {
    return {{"precision", a.precision},
            {"recall", a.recall},
            {"f1", a.f1},
            {"free_agreement", a.free_agreement},
            {"predicted_occupied", a.predicted_occupied},
            {"true_positives", a.true_positives},
            {"gt_occupied_seen", a.gt_occupied_seen},
            {"gt_recalled", a.gt_recalled},
            {"seen_cells", a.seen_cells}};
}

// True if every cell of `wanted` shows its edit in the shown map h (in g's geometry): 100 as
// occupied, -100 as operator-freed (or, where g is unknown, as not occupied).
bool editsInForce(const EditLayer& wanted, const EditLayer* held, const OccupancyGrid& g,
                  const OccupancyGrid& h) {
    for (const auto& [w, v] : wanted.cells()) {
        if (!held || held->get(w) != v) return false;
        const CellIndex c = g.info().fromWorldCell(w);
        if (!g.info().contains(c)) return false;
        const std::int8_t shown = h.at(c);
        if (v == kEditOccupied ? shown != 100
                               : !(shown == kEditFree || (g.at(c) < 0 && shown == 0)))
            return false;
    }
    return true;
}

std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int) {
    g_interrupted = true;
}

// Ctrl+C / SIGTERM end a live or served run cleanly (outputs written) instead of killing it.
void catchInterrupts() {
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
}

}  // namespace

OccupancyGrid navigationMap(const OccupancyGrid& g, const Merger& merger) {
    Merger nav;
    nav.setEdits(merger.edits() ? *merger.edits() : EditLayer(g.info().resolution));
    return nav.merge(g).m;
}

nlohmann::json runMetrics(const MappingPipeline& pipeline, const MapUpdate& final_update,
                          const OccupancyGrid& m, std::uint64_t seed, int threads, double wall,
                          double cpu, double first_stamp) {
    const CellCounts cells = countCells(m);
    nlohmann::json metrics = {
        {"source", pipeline.source().description()},
        {"mapper", pipeline.mapper().name()},
        {"particles", final_update.health.particles},
        {"seed", seed},
        {"threads", threads},
        {"wall_seconds", wall},
        {"cpu_seconds", cpu},
        {"peak_rss_mb", processPeakRssMiB()},
        {"scans_read", pipeline.scansProcessed()},
        {"scans_processed", final_update.health.map_updates},
        {"map_publications", final_update.map_updates},
        {"sensor_seconds",
         pipeline.stamp() - (std::isnan(first_stamp) ? pipeline.stamp() : first_stamp)},
        {"skipped_lines", pipeline.source().skippedLines()},
        {"resamples", final_update.health.resamples},
        {"neff", final_update.health.neff},
        {"map",
         {{"width", m.width()},
          {"height", m.height()},
          {"resolution", m.info().resolution},
          {"origin", {m.info().origin_x, m.info().origin_y}}}},
        {"cells",
         {{"total", m.info().cellCount()},
          {"occupied", cells.occupied},
          {"free", cells.free},
          {"unknown", cells.unknown}}},
    };
    const double sensor = metrics["sensor_seconds"].get<double>();
    metrics["realtime_factor"] = wall > 0 ? sensor / wall : 0.0;
    if (const std::optional<LinkStatus> ls = pipeline.source().linkStatus()) {
        metrics["link"] = {{"endpoint", ls->endpoint},
                           {"scans_received", ls->scans_received},
                           {"scans_queued", ls->scans_queued},
                           {"dropped", ls->dropped}};
    }
    return metrics;
}

void writeRunFolder(const fs::path& out_dir, const OccupancyGrid& m, const MapUpdate& final_update,
                    const EditLayer* edits, const std::vector<TimedPose>& trajectory,
                    const nlohmann::json& metrics) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec)
        throw RunFailure("cannot create output folder " + out_dir.string() + ": " + ec.message());
    try {
        saveMap(m, out_dir / "map.yaml");
        const int ppc = m.width() <= 1000 && m.height() <= 1000 ? 2 : 1;
        writeMapPicture(*final_update.robot, out_dir / "robot.png", nullptr, ppc);
        writeMapPicture(m, out_dir / "edited.png", edits, ppc);
        writeFileAtomic(out_dir / "trajectory.txt", trajectoryText(trajectory));
        writeFileAtomic(out_dir / "metrics.json", metrics.dump(2) + "\n");
    } catch (const IoError& e) {
        throw RunFailure(e.what());
    }
}

void printRunSummary(const MappingPipeline& pipeline, const MapUpdate& final_update,
                     const nlohmann::json& metrics, const fs::path& out_dir) {
    std::fprintf(
        stderr,
        "%zu scans (%d integrated) in %.2f s wall, %.2f s CPU (%.1fx real time), peak RSS %.0f "
        "MiB\n"
        "skipped %zu malformed lines\n"
        "wrote %s/{map.yaml,map.pgm,trajectory.txt,metrics.json,robot.png,edited.png}\n",
        pipeline.scansProcessed(), final_update.health.map_updates,
        metrics["wall_seconds"].get<double>(), metrics["cpu_seconds"].get<double>(),
        metrics["realtime_factor"].get<double>(), processPeakRssMiB(),
        pipeline.source().skippedLines(), out_dir.string().c_str());
}

int runParams() {
    std::printf("rbpf (--mapper rbpf, the default):\n");
    for (const GMappingParamInfo& p : listGMappingParams())
        std::printf("%-20s %-10g %s\n", p.name.c_str(), p.value, p.description.c_str());
    std::printf("\ngraph (--mapper graph):\n");
    for (const GraphParamInfo& p : listGraphParams())
        std::printf("%-20s %-10g %s\n", p.name.c_str(), p.value, p.description.c_str());
    return 0;
}

int runRun(int argc, char** argv) {
    std::vector<std::string> value_options = {"scenario", "log",     "out",         "particles",
                                              "seed",     "threads", "mapper",      "param",
                                              "edits",    "speed",   "idle-timeout"};
#ifdef AUGMAP_WITH_ROSBRIDGE
    for (const auto& list : {rosbridgeServerOptions(), rosbridgeClientOptions()})
        value_options.insert(value_options.end(), list.begin(), list.end());
#else
    value_options.insert(value_options.end(), {"rosbridge", "rosbridge-listen"});
#endif
    const Args args(argc, argv, 2, value_options, {"quiet"});
    SourceSpec spec;
    const bool live = args.has("rosbridge");
    if (int(args.has("scenario")) + int(args.has("log")) + int(live) != 1)
        throw UsageError("give exactly one of --scenario, --log or --rosbridge");
#ifndef AUGMAP_WITH_ROSBRIDGE
    if (live || args.has("rosbridge-listen"))
        throw UsageError("this augmap-cli was built without Qt WebSockets (no rosbridge)");
#endif
    const double speed = args.number("speed", 0.0);
    if (!(speed >= 0.0) || !std::isfinite(speed))
        throw UsageError("--speed must be 0 (as fast as possible) or a positive rate");
    const double idle_timeout = args.number("idle-timeout", 0.0);
    if (!(idle_timeout >= 0.0) || !std::isfinite(idle_timeout))
        throw UsageError("--idle-timeout must be 0 (never) or a number of seconds");
    if (live) {
        spec.kind = SourceSpec::Kind::CarmenLog;  // unused: the source is the robot link
    } else if (auto s = args.value("scenario")) {
        spec.kind = SourceSpec::Kind::Scenario;
        spec.location = *s;
    } else {
        spec.kind = SourceSpec::Kind::CarmenLog;
        spec.location = args.required("log");
    }
    spec.particles = static_cast<int>(args.integer("particles", 30, 1, 10000));
    spec.seed = static_cast<std::uint64_t>(
        args.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
    spec.threads = static_cast<int>(args.integer("threads", 0, 0, 256));
    const std::optional<SourceSpec::MapperKind> mapper =
        mapperKindFromName(args.value("mapper").value_or(mapperKindName(SourceSpec{}.mapper)));
    if (!mapper) throw UsageError("--mapper must be " + mapperKindNames());
    spec.mapper = *mapper;
    for (const std::string& p : args.all("param")) {
        const auto eq = p.find('=');
        if (eq == std::string::npos) throw UsageError("--param takes NAME=VALUE, got '" + p + "'");
        try {
            std::size_t used = 0;
            const double v = std::stod(p.substr(eq + 1), &used);
            if (used != p.size() - eq - 1) throw std::invalid_argument("");
            spec.mapper_params[p.substr(0, eq)] = v;
        } catch (const std::logic_error&) {
            throw UsageError("--param " + p + ": the value is not a number");
        }
    }
    try {
        validateMapperParams(spec.mapper, spec.mapper_params);  // before starting
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    spec.scenario_dirs = defaultScenarioDirs(executableDir());
    const fs::path out_dir = args.value("out").value_or("augmap-out");
    const bool quiet = args.has("quiet");
    std::optional<EditScriptPlayer> player;
    if (auto file = args.value("edits")) player.emplace(loadEditScript(*file));  // throws

    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = processCpuSeconds();
    std::unique_ptr<MappingPipeline> pipeline;
    std::shared_ptr<LiveSource> live_source;
#ifdef AUGMAP_WITH_ROSBRIDGE
    std::shared_ptr<RosbridgeServer> server;
    if (live) {
        const RosbridgeClientOptions options = rosbridgeClientOptionsFrom(args);
        ensureQtCoreApplication();
        try {  // the app's File > Connect to rosbridge... builds the same pipeline
            pipeline = makeRosbridgePipeline(spec, options, &live_source);
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
    } else {
        pipeline = makePipeline(spec);  // throws on bad input
    }
    server = startRosbridgeServer(args, !live);
    if (server) pipeline->addLink(server);
    if (live || server) catchInterrupts();
#else
    pipeline = makePipeline(spec);  // throws on bad input
#endif
    if (!quiet)
        std::fprintf(stderr, "mapping %s with %s\n", pipeline->source().description().c_str(),
                     pipeline->mapper().name().c_str());

    const auto* sim = dynamic_cast<const SimulatorSource*>(&pipeline->source());
    // Time that is not mapping: scoring maps against the ground truth, and the operator's side
    // of each edit action (working out its cells and tile clicks; the app does that on the UI
    // thread). Wall and CPU seconds each.
    struct Aside {
        double wall = 0.0, cpu = 0.0;
    } eval_time, action_time;
    const auto timed = [](Aside& into, const auto& f) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = processCpuSeconds();
        auto result = f();
        into.cpu += processCpuSeconds() - c0;
        into.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return result;
    };
    const auto score = [&](const OccupancyGrid& m) {
        return timed(eval_time, [&] {
            return computeMapAccuracy(m, sim->groundTruth(), *mapFrameInWorld(*sim));
        });
    };
    std::optional<MapAccuracy> before_edits, after_edits;
    std::size_t last_edit_publication = 0;
    GridInfo map_after_edits;
    bool frame_known = false;

    Progress progress(!quiet);
    std::size_t warned = 0;
    double first_stamp = std::numeric_limits<double>::quiet_NaN();
    std::string link_state;
    const auto printWarnings = [&] {
        if (const std::optional<LinkStatus> ls = pipeline->source().linkStatus();
            ls && ls->state != link_state) {
            link_state = ls->state;
            std::fprintf(stderr, "rosbridge: %s\n", link_state.c_str());
        }
        const auto& w = pipeline->source().warnings();
        for (; warned < w.size(); ++warned) {
            if (!quiet) std::fprintf(stderr, "\n");
            std::fprintf(stderr, "warning: %s\n", w[warned].c_str());
        }
    };
    std::optional<MapUpdate> last;
    const auto paced_from = std::chrono::steady_clock::now();
    auto last_reading = std::chrono::steady_clock::now();
    while (!pipeline->finished()) {
        if (g_interrupted) {
            if (!live_source) break;  // a log or scenario: stop here and write what is mapped
            live_source->close();     // a robot: map what was received, then finish
        }
        const std::size_t scans_before = pipeline->scansProcessed();
        std::optional<MapUpdate> u = pipeline->step();
        if (pipeline->waiting()) {
            printWarnings();
            const double idle =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - last_reading)
                    .count();
            if (idle_timeout > 0.0 && pipeline->scansProcessed() > 0 && idle >= idle_timeout)
                live_source->close();
            pipeline->waitForReading(std::chrono::milliseconds(100));
            continue;
        }
        last_reading = std::chrono::steady_clock::now();
        const bool scanned = pipeline->scansProcessed() > scans_before;
        if (std::isnan(first_stamp) && scanned) first_stamp = pipeline->stamp();
        if (speed > 0.0 && scanned && !live_source) {
            // Sensor time played at `speed` times real time.
            const auto due =
                paced_from +
                std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::duration<double>((pipeline->stamp() - first_stamp) / speed));
            std::this_thread::sleep_until(due);
        }
        if (scanned && player && !player->done()) {
            if (!frame_known) {
                // Script coordinates in the simulated world go into the map frame, which puts
                // the robot's pose at the first scan at the origin.
                if (sim && !player->script().map_frame)
                    player->setScriptToMap(mapFrameInWorld(*sim)->inverse());
                frame_known = true;
            }
            const double elapsed = pipeline->stamp() - first_stamp;
            const EditAction* next = player->nextAction();
            // Map edits wait for a publication (they look at the latest G); pose corrections
            // land on the scan they were meant for.
            if (elapsed >= next->t && (u || next->tool == EditTool::Pose)) {
                const MapUpdate& latest = u ? *u : *last;
                if (sim && !before_edits)
                    before_edits = score(navigationMap(*latest.robot, pipeline->merger()));
                if (timed(action_time, [&] {
                        return player->applyDue(*pipeline, u ? u->robot.get() : nullptr, elapsed);
                    }) > 0) {
                    u = pipeline->publish();  // the edits take effect now, as after "Send map"
                    last_edit_publication = u->map_updates;
                    map_after_edits = u->robot->info();
                    if (sim && player->done())
                        after_edits = score(navigationMap(*u->robot, pipeline->merger()));
                }
            }
        }
        if (u) last = std::move(u);
        printWarnings();
        if (pipeline->scansProcessed() % 10 == 0)
            progress.update(pipeline->source().progress(), pipeline->scansProcessed(),
                            pipeline->stamp());
    }
    progress.update(1.0, pipeline->scansProcessed(), pipeline->stamp());
    progress.done();
    if (pipeline->scansProcessed() == 0)
        throw std::runtime_error(pipeline->source().description() + ": no laser scans found");
    MapUpdate final_update = pipeline->publish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = processCpuSeconds() - cpu0;

    // The map handed to navigation: M by Table I (occupied iff g >= 60), with any edits in force.
    const OccupancyGrid merged_m = navigationMap(*final_update.robot, pipeline->merger());
    const std::vector<TimedPose> traj = pipeline->mapper().trajectory();
    nlohmann::json metrics = runMetrics(*pipeline, final_update, merged_m, spec.seed, spec.threads,
                                        wall, cpu, first_stamp);
    const double sensor = metrics["sensor_seconds"].get<double>();
    if (sim) {
        nlohmann::json acc = nlohmann::json::object();
        acc["end"] =
            accuracyJson(computeMapAccuracy(merged_m, sim->groundTruth(), *mapFrameInWorld(*sim)));
        if (before_edits) acc["before_edits"] = accuracyJson(*before_edits);
        if (after_edits) acc["after_edits"] = accuracyJson(*after_edits);
        metrics["accuracy"] = std::move(acc);
    }
    if (!final_update.closures.empty()) {  // graph mapper: its loop closures, removed ones too
        nlohmann::json closures = nlohmann::json::array();
        for (const LoopClosure& c : final_update.closures)
            closures.push_back({{"id", c.id},
                                {"from", c.from},
                                {"to", c.to},
                                {"manual", c.kind == ClosureKind::Manual},
                                {"enabled", c.enabled},
                                {"from_pose", {c.from_pose.x, c.from_pose.y, c.from_pose.theta}},
                                {"to_pose", {c.to_pose.x, c.to_pose.y, c.to_pose.theta}}});
        metrics["closures"] = std::move(closures);
    }
    // Scoring (before / after edits) and the script's actions are inside wall_seconds and
    // cpu_seconds; mapping alone:
    metrics["evaluation_seconds"] = eval_time.wall;
    metrics["edit_actions_seconds"] = action_time.wall;
    metrics["mapping_wall_seconds"] = wall - eval_time.wall - action_time.wall;
    metrics["mapping_cpu_seconds"] = cpu - eval_time.cpu - action_time.cpu;
    if (player) {
        const EditLayer none(final_update.robot->info().resolution);
        metrics["edits_file"] = player->script().file;
        metrics["actions"] = player->actionsApplied();
        metrics["actions_in_script"] = player->script().actions.size();
        metrics["tile_clicks_equivalent"] = player->tileClicks();
        metrics["cells_changed"] = player->cellsChanged();
        metrics["edited_cells_at_end"] = player->layer() ? player->layer()->size() : 0;
        metrics["edits_in_force_at_end"] =
            editsInForce(player->layer() ? *player->layer() : none, pipeline->merger().edits(),
                         *final_update.robot, *final_update.merged);
        if (last_edit_publication > 0) {
            metrics["edits_checked_after_updates"] =
                final_update.map_updates - last_edit_publication;
            metrics["map_after_edits"] = {
                {"width", map_after_edits.width},
                {"height", map_after_edits.height},
                {"origin", {map_after_edits.origin_x, map_after_edits.origin_y}}};
        }
        const std::size_t late = player->script().actions.size() - player->actionsApplied();
        if (late > 0)
            std::fprintf(stderr,
                         "warning: %s: %zu actions fall after the end of the run (%.1f s)\n",
                         player->script().file.c_str(), late, sensor);
    }

    writeRunFolder(out_dir, merged_m, final_update, pipeline->merger().edits(), traj, metrics);
    printRunSummary(*pipeline, final_update, metrics, out_dir);
    if (metrics.contains("accuracy")) {
        for (const char* k : {"before_edits", "after_edits", "end"}) {
            if (!metrics["accuracy"].contains(k)) continue;
            const auto& a = metrics["accuracy"][k];
            std::fprintf(stderr, "accuracy %-12s P %.4f  R %.4f  F1 %.4f  free %.4f\n", k,
                         a["precision"].get<double>(), a["recall"].get<double>(),
                         a["f1"].get<double>(), a["free_agreement"].get<double>());
        }
    }
    if (player)
        std::fprintf(
            stderr, "%zu actions (%zu cells changed, %zu tile clicks), edits in force at end: %s\n",
            player->actionsApplied(), player->cellsChanged(), player->tileClicks(),
            metrics["edits_in_force_at_end"].get<bool>() ? "yes" : "no");
#ifdef AUGMAP_WITH_ROSBRIDGE
    if (server && !g_interrupted) {
        // The run is over; web pages keep the last maps (latched) and may still send edits.
        std::fprintf(stderr, "rosbridge: run finished; still serving %s (Ctrl+C to stop)\n",
                     server->url().c_str());
        std::fflush(stderr);
        while (!g_interrupted) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            if (server->hasRemoteEdits()) pipeline->publish();
        }
    }
#endif
    return 0;
}

}  // namespace augmap::cli
