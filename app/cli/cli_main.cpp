// augmap-cli: the headless side of augmap (the engine; with Qt also the rosbridge link).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli_args.h"
#include "cli_check.h"
#include "cli_merge.h"
#include "cli_run.h"
#ifdef AUGMAP_WITH_ROS1
#include "cli_ros.h"
#endif
#include "core/process_stats.h"

namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  augmap-cli merge --robot G.json --edits U.json --out-m M.json --out-h H.json\n"
    "      Table I on nav_msgs/OccupancyGrid messages in rosbridge JSON.\n"
    "  augmap-cli run (--scenario NAME|FILE | --log PATH) [--out DIR] [--particles N] [--seed S]\n"
    "                 [--threads T] [--mapper rbpf|odometry|graph] [--param NAME=VALUE]... [--quiet]\n"
    "                 [--edits SCRIPT.json]\n"
    "      Maps a simulated scenario or a CARMEN log headless; writes DIR/map.yaml, map.pgm,\n"
    "      trajectory.txt, metrics.json, robot.png (G, the robot's map) and edited.png (the\n"
    "      map with the edits in colour). --edits plays an edit script: operator actions at\n"
    "      sensor times (see engine/edit/edit_script.h); scenarios report accuracy against\n"
    "      their ground truth in metrics.json.\n"
    "      --speed X plays sensor time at X times real time (0, the default: as fast as "
    "possible).\n"
    "  augmap-cli run ... --rosbridge-listen [ADDRESS:]PORT\n"
    "      Also serves rosbridge v2 (websocket, JSON / CBOR) on ADDRESS (127.0.0.1 unless given;\n"
    "      port 0: any free port): /map (M, latched), /map_to_unity (H), /map_robot (G), the\n"
    "      stream being mapped (/scan /odom /tf /tf_static /imu); takes /Edited_map. After the\n"
    "      run it keeps serving until Ctrl+C. --rosbridge-wait N: start mapping once N clients\n"
    "      subscribe to /scan.\n"
    "  augmap-cli run --rosbridge ws://HOST:PORT [--out DIR] [--idle-timeout S]\n"
    "                 [--scan-topic T] [--odom-topic T] [--tf-topic T] [--tf-static-topic T]\n"
    "                 [--imu-topic T] [--map-topic T] [--odom-frame F] [--base-frame F]\n"
    "                 [--rosbridge-style auto|ros1|ros2] [--rosbridge-compression none|cbor]\n"
    "      Maps a robot through its rosbridge server (ROS 1 or ROS 2), publishes M back on\n"
    "      /map (latched), reconnects when the link drops; ends on Ctrl+C or after S seconds\n"
    "      without a reading, and writes DIR as above.\n"
    "  augmap-cli ros [--out DIR] [--master URI] [--name NODE] [--wait S] [NAME:=VALUE]...\n"
    "                 [--rosbridge-listen [ADDRESS:]PORT]\n"
    "      A ROS 1 node (ROS_MASTER_URI) mapping a live robot: /scan, tf odom -> base_link (or\n"
    "      /odom) in; /map (M, latched), /map_metadata, /map_to_unity (H), /map_robot (G), tf\n"
    "      map -> odom out; edits in on /Edited_map. slam_gmapping's ~parameters and ROS\n"
    "      remappings apply. Ctrl+C writes DIR as run does (only when built with ROS 1).\n"
    "  augmap-cli check MAP.yaml\n"
    "      Loads a map_server map as nav2's map_server would and prints the lint findings\n"
    "      (exit 2 if nav2 would refuse it). Run it before copying a map to a robot.\n"
    "  augmap-cli params      lists the mapper parameters and their defaults\n"
    "  augmap-cli --version\n"
    "exit codes: 0 success, 1 runtime failure, 2 bad input or usage\n";

}  // namespace

int main(int argc, char** argv) {
    augmap::keepLargeBlocksInHeap();
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string cmd = argv[1];
    if (cmd == "--version" || cmd == "-v") {
        std::printf("augmap-cli %s\n", AUGMAP_VERSION);
        return 0;
    }
    try {
        if (cmd == "merge") return augmap::cli::runMerge(argc, argv);
        if (cmd == "run") return augmap::cli::runRun(argc, argv);
        if (cmd == "params") return augmap::cli::runParams();
#ifdef AUGMAP_WITH_ROS1
        if (cmd == "ros") return augmap::cli::runRos(argc, argv);
#else
        if (cmd == "ros") throw augmap::cli::RunFailure("built without ROS 1 (AUGMAP_WITH_ROS1)");
#endif
        if (cmd == "check") return augmap::cli::runCheck(argc, argv);
        throw augmap::cli::UsageError("unknown command '" + cmd + "'");
    } catch (const augmap::cli::UsageError& e) {
        std::fprintf(stderr, "augmap-cli: %s\n%s", e.what(), kUsage);
        return 2;
    } catch (const augmap::cli::RunFailure& e) {
        std::fprintf(stderr, "augmap-cli: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        // Bad input: unreadable or malformed files, invalid values. Nothing was written.
        std::fprintf(stderr, "augmap-cli: %s\n", e.what());
        return 2;
    }
}
