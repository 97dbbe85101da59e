// bench_rbpf: runs the RBPF mapper over a CARMEN log and reports time, memory and accuracy.
//
//   bench_rbpf [--log PATH] [--reference PATH] [--threads N] [--seed S] [--max-scans K]
//              [--param name=value ...] [--png OUT.png]
//
// With a reference log (corrected FLASER poses, e.g. csail-corrected.log.gz) the trajectory is
// evaluated on the scans paired by identical range content: ATE after a rigid fit and relative
// errors over pose pairs within 5 m.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/process_stats.h"
#include "eval/trajectory_eval.h"
#include "slam/rbpf_mapper.h"
#include "sources/carmen_log_source.h"

using namespace augmap;

namespace {

// Writes the known part of g as a grey-level PNG (north up): occupied black, free white.
void writePng(const OccupancyGrid& g, const std::string& path) {
    int x0 = g.width(), y0 = g.height(), x1 = -1, y1 = -1;
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x)
            if (g.at(x, y) >= 0) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
                y0 = std::min(y0, y);
                y1 = std::max(y1, y);
            }
    if (x1 < 0) throw std::runtime_error("empty map, no PNG written");
    cv::Mat img(y1 - y0 + 1, x1 - x0 + 1, CV_8UC1);
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const int v = g.at(x, y);
            const int pix = v < 0 ? 205 : (v >= kOccupiedThreshold ? 0 : 255 - v * 2);
            img.at<std::uint8_t>(y1 - y, x - x0) = static_cast<std::uint8_t>(pix);
        }
    }
    if (!cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9}))
        throw std::runtime_error("cannot write " + path);
}

[[noreturn]] void usage() {
    std::fprintf(
        stderr,
        "usage: bench_rbpf [--log PATH] [--reference PATH] [--threads N] [--seed S]\n"
        "                  [--max-scans K] [--param name=value ...] [--png OUT.png]\n"
        "                  [--fov RAD] [--dump ERRORS.txt] [--neff TRACE.txt] [--list-params]\n");
    std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
    augmap::keepLargeBlocksInHeap();
    std::string log = std::string(AUGMAP_SHARED_DATA) + "/mit-csail/mit-csail.clf.gz";
    std::string reference = std::string(AUGMAP_SHARED_DATA) + "/mit-csail/csail-corrected.log.gz";
    std::string png, dump, neff_trace;
    GMappingParams params;
    RbpfOptions opts;
    CarmenOptions copts;
    std::size_t max_scans = 0;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) usage();
                return argv[++i];
            };
            if (a == "--log") {
                log = value();
            } else if (a == "--reference") {
                reference = value();
            } else if (a == "--threads") {
                opts.threads = std::stoi(value());
            } else if (a == "--seed") {
                opts.seed = std::stoull(value());
            } else if (a == "--max-scans") {
                max_scans = std::stoull(value());
            } else if (a == "--dump") {
                dump = value();
            } else if (a == "--neff") {
                neff_trace = value();
            } else if (a == "--png") {
                png = value();
            } else if (a == "--fov") {
                copts.fov = std::stod(value());
            } else if (a == "--param") {
                const std::string kv = value();
                const auto eq = kv.find('=');
                if (eq == std::string::npos) usage();
                setGMappingParam(params, kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
            } else if (a == "--list-params") {
                for (const auto& p : listGMappingParams(params))
                    std::printf("%-18s %10g  %s\n", p.name.c_str(), p.value, p.description.c_str());
                return 0;
            } else {
                usage();
            }
        }

        RbpfMapper mapper(params, opts);
        CarmenLogSource src(log, copts);
        std::vector<LaserScan> scans_for_eval;
        const bool evaluate = !reference.empty();
        std::size_t scans = 0;
        struct NeffPoint {
            double stamp, neff;
            bool resampled;
        };
        std::vector<NeffPoint> neff;
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = processCpuSeconds();
        while (auto r = src.next()) {
            if (auto* s = std::get_if<LaserScan>(&*r)) {
                const int resamples = mapper.health().resamples;
                if (mapper.addScan(*s)) {
                    // Neff after the weight update, and whether the update resampled.
                    const MapperHealth h = mapper.health();
                    neff.push_back({s->stamp, h.neff, h.resamples > resamples});
                }
                if (evaluate) {
                    LaserScan keep;
                    keep.ranges = std::move(s->ranges);
                    keep.odom = s->odom;
                    scans_for_eval.push_back(std::move(keep));
                }
                if (++scans == max_scans) break;
            } else if (auto* imu = std::get_if<Imu>(&*r)) {
                mapper.addImu(*imu);
            }
        }
        const OccupancyGrid g = mapper.map();
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = processCpuSeconds() - cpu0;
        const MapperHealth h = mapper.health();

        std::printf("log            %s\n", log.c_str());
        std::printf("scans          %zu (skipped lines %zu), updates %d, resamples %d\n", scans,
                    src.skippedLines(), h.map_updates, h.resamples);
        std::printf("particles      %d, threads %d, seed %llu\n", h.particles, mapper.threads(),
                    static_cast<unsigned long long>(opts.seed));
        std::printf("wall           %.2f s\n", wall);
        std::printf("cpu            %.2f s\n", cpu);
        std::printf("peak rss       %.1f MB\n", processPeakRssMiB());
        std::printf(
            "map            %d x %d cells, %zu distinct tiles (%.1f MB) over all particles, "
            "%zu tiles in the best particle's map\n",
            g.width(), g.height(), mapper.distinctTiles(),
            static_cast<double>(mapper.mapBytes()) / (1024.0 * 1024.0),
            mapper.particleTiles(mapper.bestParticle()));
        if (!neff.empty()) {
            double lo = neff.front().neff, sum = 0.0;
            for (const NeffPoint& q : neff) {
                lo = std::min(lo, q.neff);
                sum += q.neff;
            }
            std::printf("neff           lowest %.2f, mean %.2f over %zu updates\n", lo,
                        sum / static_cast<double>(neff.size()), neff.size());
        }
        if (!neff_trace.empty()) {
            std::FILE* f = std::fopen(neff_trace.c_str(), "w");
            if (!f) throw std::runtime_error("cannot write " + neff_trace);
            std::fprintf(f, "# stamp neff resampled\n");
            for (const NeffPoint& q : neff)
                std::fprintf(f, "%.6f %.4f %d\n", q.stamp, q.neff, q.resampled ? 1 : 0);
            std::fclose(f);
        }

        if (evaluate) {
            const std::vector<LaserScan> ref = readCarmenScans(reference, copts);
            const auto pairs = pairScansByRanges(scans_for_eval, ref);
            const std::vector<TimedPose> traj = mapper.trajectory();
            std::vector<Pose2D> est, gt, odo;
            for (const auto& [i, j] : pairs) {
                if (i >= traj.size()) continue;
                est.push_back(traj[i].pose);
                gt.push_back(ref[j].odom);
                odo.push_back(scans_for_eval[i].odom);
            }
            if (est.size() >= 2) {
                const AteResult ate = absoluteTrajectoryError(est, gt);
                const RelativeErrorResult rel = relativeErrors(est, gt, 5.0);
                std::printf("paired         %zu of %zu reference scans\n", est.size(), ref.size());
                std::printf("ATE            rmse %.3f m, mean %.3f m, median %.3f m, max %.3f m\n",
                            ate.rmse, ate.mean, ate.median, ate.max);
                std::printf(
                    "relative       trans %.3f +- %.3f m, rot %.2f +- %.2f deg (%zu pairs "
                    "within 5 m)\n",
                    rel.trans_mean, rel.trans_std, rel.rot_mean, rel.rot_std, rel.pairs);
                if (!dump.empty()) {
                    // raw index, reference index, estimate (fitted), reference, error
                    FILE* f = std::fopen(dump.c_str(), "w");
                    if (!f) throw std::runtime_error("cannot write " + dump);
                    for (std::size_t k = 0; k < est.size(); ++k) {
                        const Pose2D e = ate.fit.apply(est[k]);
                        std::fprintf(f, "%zu %zu %.4f %.4f %.4f %.4f %.4f %.4f %.4f\n",
                                     pairs[k].first, pairs[k].second, e.x, e.y, e.theta, gt[k].x,
                                     gt[k].y, gt[k].theta,
                                     std::hypot(e.x - gt[k].x, e.y - gt[k].y));
                    }
                    std::fclose(f);
                }
                const std::vector<std::uint8_t> matched = mapper.trajectoryMatched();
                std::vector<Pose2D> est_m, gt_m;
                for (std::size_t k = 0; k < est.size(); ++k)
                    if (matched[pairs[k].first]) {
                        est_m.push_back(est[k]);
                        gt_m.push_back(gt[k]);
                    }
                if (est_m.size() >= 2) {
                    const AteResult am = absoluteTrajectoryError(est_m, gt_m);
                    const RelativeErrorResult rm = relativeErrors(est_m, gt_m, 5.0);
                    std::printf(
                        "on own updates %zu poses: ATE rmse %.3f m, relative trans %.3f m, "
                        "rot %.2f deg\n",
                        est_m.size(), am.rmse, rm.trans_mean, rm.rot_mean);
                }
                const AteResult oate = absoluteTrajectoryError(odo, gt);
                const RelativeErrorResult orel = relativeErrors(odo, gt, 5.0);
                std::printf("odometry only  ATE rmse %.3f m, relative trans %.3f m, rot %.2f deg\n",
                            oate.rmse, orel.trans_mean, orel.rot_mean);
            } else {
                std::printf("paired         %zu scans: no evaluation\n", est.size());
            }
        }
        if (!png.empty()) {
            writePng(g, png);
            std::printf("png            %s\n", png.c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_rbpf: %s\n", e.what());
        return 1;
    }
    return 0;
}
