#include "cli_ros.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "cli_args.h"
#ifdef AUGMAP_WITH_ROSBRIDGE
#include "cli_rosbridge.h"
#endif
#include "cli_run.h"
#include "core/process_stats.h"
#include "ros1_link.h"

namespace augmap::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onStopSignal(int) {
    g_stop = 1;
}

nlohmann::json linkStatusJson(const LinkStatus& s) {
    return {{"endpoint", s.endpoint},
            {"state", s.state},
            {"scans_received", s.scans_received},
            {"scans_queued", s.scans_queued},
            {"scans_dropped", s.dropped}};
}

}  // namespace

int runRos(int argc, char** argv) {
    // ROS arguments (remappings "scan:=/front/scan", private parameters "_particles:=50",
    // "__name:=...") go to roscpp; the rest are ours.
    std::vector<std::string> ros_args;
    std::vector<char*> ours;
    for (int i = 0; i < argc; ++i) {
        if (i >= 2 && std::strstr(argv[i], ":=") != nullptr)
            ros_args.emplace_back(argv[i]);
        else
            ours.push_back(argv[i]);
    }
    std::vector<std::string> value_options = {"out", "master", "name", "wait"};
#ifdef AUGMAP_WITH_ROSBRIDGE
    const std::vector<std::string> bridge = rosbridgeServerOptions();
    value_options.insert(value_options.end(), bridge.begin(), bridge.end());
#endif
    const Args args(static_cast<int>(ours.size()), ours.data(), 2, value_options, {"quiet"});
    ros1::NodeOptions opts;
    opts.node_name = args.value("name").value_or("augmap");
    opts.master_uri = args.value("master").value_or("");
    opts.args = ros_args;
    const double wait = args.number("wait", 10.0);
    const std::filesystem::path out_dir = args.value("out").value_or("augmap-out");
    const bool quiet = args.has("quiet");

    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = processCpuSeconds();
    Ros1Session session;
    try {
        session = startRos1Session(opts, wait);
    } catch (const std::invalid_argument&) {
        throw;  // a bad parameter: exit 2
    } catch (const std::exception& e) {
        throw RunFailure(e.what());
    }
    std::unique_ptr<MappingPipeline> pipeline = makeRos1Pipeline(session);
#ifdef AUGMAP_WITH_ROSBRIDGE
    // Web and Unity clients beside ROS: the maps and /Edited_map; the robot's own stream is on
    // ROS already, so it is not relayed.
    const std::shared_ptr<RosbridgeServer> bridge_server =
        startRosbridgeServer(args, /*relay_stream=*/false);
    if (bridge_server) pipeline->addLink(bridge_server);
#endif
    if (!quiet)
        std::fprintf(stderr,
                     "augmap ROS node %s: %s -> /map, /map_to_unity, /map_robot, tf %s -> %s; "
                     "edits on /Edited_map; Ctrl+C writes %s\n",
                     opts.node_name.c_str(), pipeline->mapper().name().c_str(),
                     session.settings.map_frame.c_str(), session.settings.odom_frame.c_str(),
                     out_dir.string().c_str());

    double first_stamp = std::numeric_limits<double>::quiet_NaN();
    std::size_t warned = 0, link_warned = 0;
    while (!g_stop && !pipeline->finished() && session.link->node().ok()) {
        const std::size_t before = pipeline->scansProcessed();
        pipeline->step();
        if (std::isnan(first_stamp) && pipeline->scansProcessed() > before)
            first_stamp = pipeline->stamp();
        if (pipeline->waiting()) pipeline->waitForReading(std::chrono::milliseconds(200));
        const auto& w = pipeline->source().warnings();
        for (; warned < w.size(); ++warned)
            std::fprintf(stderr, "warning: %s\n", w[warned].c_str());
        const auto& lw = pipeline->linkWarnings();
        for (; link_warned < lw.size(); ++link_warned)
            std::fprintf(stderr, "warning: %s\n", lw[link_warned].c_str());
    }
    if (pipeline->scansProcessed() == 0) {
        session.link->shutdown();
        throw RunFailure("no laser scan was mapped (is /scan published, with tf " +
                         session.settings.odom_frame + " -> " + session.settings.base_frame +
                         "?); nothing written");
    }
    MapUpdate final_update = pipeline->publish();  // the last map goes out on /map too
    const LinkStatus status = pipeline->source().linkStatus().value_or(LinkStatus{});
    session.link->shutdown();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = processCpuSeconds() - cpu0;
    const OccupancyGrid m = navigationMap(*final_update.robot, pipeline->merger());
    nlohmann::json metrics =
        runMetrics(*pipeline, final_update, m, static_cast<std::uint64_t>(session.settings.seed),
                   session.settings.threads, wall, cpu, first_stamp);
    metrics["link"] = linkStatusJson(status);
    metrics["remote_edits_refused"] = pipeline->linkWarnings().size();
    writeRunFolder(out_dir, m, final_update, pipeline->merger().edits(),
                   pipeline->mapper().trajectory(), metrics);
    printRunSummary(*pipeline, final_update, metrics, out_dir);
    std::uint64_t dropped = 0;
    for (const auto& [reason, n] : status.dropped) {
        std::fprintf(stderr, "dropped %llu scans: %s\n", static_cast<unsigned long long>(n),
                     reason.c_str());
        dropped += n;
    }
    std::fprintf(stderr, "%llu scans received, %llu dropped\n",
                 static_cast<unsigned long long>(status.scans_received),
                 static_cast<unsigned long long>(dropped));
    return 0;
}

}  // namespace augmap::cli
