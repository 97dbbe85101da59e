// augmap-cli: the headless side of augmap (engine only, no Qt).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli_args.h"
#include "cli_check.h"
#include "cli_merge.h"
#include "cli_run.h"
#include "core/process_stats.h"

namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  augmap-cli merge --robot G.json --edits U.json --out-m M.json --out-h H.json\n"
    "      Table I on nav_msgs/OccupancyGrid messages in rosbridge JSON.\n"
    "  augmap-cli run (--scenario NAME|FILE | --log PATH) [--out DIR] [--particles N] [--seed S]\n"
    "                 [--threads T] [--mapper rbpf|odometry] [--param NAME=VALUE]... [--quiet]\n"
    "                 [--edits SCRIPT.json]\n"
    "      Maps a simulated scenario or a CARMEN log headless; writes DIR/map.yaml, map.pgm,\n"
    "      trajectory.txt, metrics.json, robot.png (G, the robot's map) and edited.png (the\n"
    "      map with the edits in colour). --edits plays an edit script: operator actions at\n"
    "      sensor times (see engine/edit/edit_script.h); scenarios report accuracy against\n"
    "      their ground truth in metrics.json.\n"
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
