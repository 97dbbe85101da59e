// bench_graph: runs the graph mapper (engine/slam/graph/graph_mapper.h) over a CARMEN log, scan
// by scan, without the merger or the UI. Reports wall and CPU time, peak RSS, nodes, loop
// closures and optimisations; writes the trajectory (timestamp x y theta per scan; with --nodes
// also the optimised nodes alone) for
// ../shared/tools/traj_eval.py. See BENCHMARKS.md.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <variant>

#include "core/process_stats.h"
#include "slam/graph/graph_mapper.h"
#include "sources/carmen_log_source.h"

using namespace augmap;

int main(int argc, char** argv) {
    keepLargeBlocksInHeap();
    std::string log = std::string(AUGMAP_SHARED_DATA) + "/mit-csail/mit-csail.clf.gz";
    std::string out, nodes_out;
    bool verbose = false;
    GraphParams params;
    CarmenOptions carmen;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto next = [&]() -> std::string {
                if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
                return argv[++i];
            };
            if (a == "--log") {
                log = next();
            } else if (a == "--trajectory") {
                out = next();
            } else if (a == "--fov-deg") {
                carmen.fov = std::stod(next()) * 3.14159265358979323846 / 180.0;
            } else if (a == "--nodes") {
                nodes_out = next();
            } else if (a == "--param") {
                const std::string p = next();
                const auto eq = p.find('=');
                if (eq == std::string::npos) throw std::invalid_argument("--param NAME=VALUE");
                setGraphParam(params, p.substr(0, eq), std::stod(p.substr(eq + 1)));
            } else if (a == "--verbose") {
                verbose = true;
            } else if (a == "--list-params") {
                for (const GraphParamInfo& p : listGraphParams())
                    std::printf("%-20s %-10g %s\n", p.name.c_str(), p.value, p.description.c_str());
                return 0;
            } else {
                throw std::invalid_argument("unknown argument " + a);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(
            stderr,
            "bench_graph: %s\nusage: bench_graph [--log PATH] [--trajectory OUT] "
            "[--nodes OUT] [--fov-deg DEG] [--param NAME=VALUE]... [--verbose] [--list-params]\n",
            e.what());
        return 2;
    }
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = processCpuSeconds();
    std::unique_ptr<SensorSource> src = openCarmenLog(log, carmen);
    GraphMapper mapper(params);
    std::size_t scans = 0;
    double first = 0.0, last = 0.0;
    while (auto r = src->next()) {
        if (auto* s = std::get_if<LaserScan>(&*r)) {
            if (scans == 0) first = s->stamp;
            last = s->stamp;
            mapper.addScan(*s);
            ++scans;
        }
    }
    const OccupancyGrid g = mapper.map();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = processCpuSeconds() - cpu0;
    const GraphStats& st = mapper.stats();
    std::printf("%s: %zu scans over %.0f s, %zu nodes, map %d x %d cells\n", log.c_str(), scans,
                last - first, mapper.nodeCount(), g.info().width, g.info().height);
    std::printf("wall %.2f s, CPU %.2f s (%.1fx real time), peak RSS %.1f MiB\n", wall, cpu,
                (last - first) / std::max(wall, 1e-9), processPeakRssMiB());
    std::printf(
        "loop searches %d, matched %d, rejected by gate %d, by residual %d, accepted %d; "
        "optimisations %d, node redraws %zu\n",
        st.searches, st.matched, st.rejected_gate, st.rejected_residual, st.accepted,
        st.optimizations, st.redrawn_nodes);
    if (verbose)
        for (const LoopClosure& c : mapper.closures()) {
            const Pose2D r = c.measured.between(c.from_pose.between(c.to_pose));
            std::printf("closure %d: %zu -> %zu score %.3f residual %.3f m %.4f rad%s\n", c.id,
                        c.from, c.to, c.score, std::hypot(r.x, r.y), r.theta,
                        c.enabled ? "" : " (disabled)");
        }
    auto write = [](const std::string& path, const std::vector<TimedPose>& poses) {
        std::ofstream f(path);
        char line[160];
        for (const TimedPose& p : poses) {
            std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f\n", p.stamp, p.pose.x, p.pose.y,
                          p.pose.theta);
            f << line;
        }
        if (!f) std::fprintf(stderr, "bench_graph: cannot write %s\n", path.c_str());
        return static_cast<bool>(f);
    };
    if (!out.empty() && !write(out, mapper.trajectory())) return 1;
    if (!nodes_out.empty() && !write(nodes_out, mapper.nodes())) return 1;
    return 0;
}
