// The ROS 1 tests' C++ side (no ROS): dumps a simulated scenario's sensor stream as JSON lines for
// the bag writer, and scores a map received on /map against the scenario's ground truth.
//   ros1_test_helper dump SCENARIO SEED OUT.jsonl [MAX_SECONDS]   (log:PATH: a CARMEN log)
//   ros1_test_helper score SCENARIO SEED MAP.json      prints the F1 (as augmap-cli run does)
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "eval/map_accuracy.h"
#include "io/grid_json.h"
#include "sim/scenario.h"
#include "sources/carmen_log_source.h"
#include "sources/simulator_source.h"

namespace {

std::unique_ptr<augmap::SimulatorSource> simulator(const std::string& name, std::uint64_t seed) {
    const augmap::Scenario s = augmap::loadScenario(
        augmap::findScenario(name, {std::string(AUGMAP_SOURCE_DIR) + "/resources/scenarios"}));
    return augmap::makeSimulatorSource(s, seed);
}

nlohmann::json pose(const augmap::Pose2D& p) {
    return {p.x, p.y, p.theta};
}

int dump(augmap::SensorSource& sim, const std::string& out_path, double max_seconds) {
    std::ofstream out(out_path);
    if (!out) {
        std::fprintf(stderr, "cannot write %s\n", out_path.c_str());
        return 1;
    }
    double first = -1.0;
    while (auto r = sim.next()) {
        const double t = std::visit([](const auto& v) { return v.stamp; }, *r);
        if (first < 0) first = t;
        if (max_seconds > 0 && t - first > max_seconds) break;
        nlohmann::json j;
        if (const auto* s = std::get_if<augmap::LaserScan>(&*r)) {
            j = {{"t", "scan"},
                 {"stamp", s->stamp},
                 {"angle_min", s->angle_min},
                 {"angle_increment", s->angle_increment},
                 {"range_min", s->range_min},
                 {"range_max", s->range_max},
                 {"ranges", s->ranges},
                 {"odom", pose(s->odom)},
                 {"laser", pose(s->laser_offset)}};
        } else if (const auto* o = std::get_if<augmap::Odometry>(&*r)) {
            j = {{"t", "odom"},
                 {"stamp", o->stamp},
                 {"pose", pose(o->pose)},
                 {"v", o->linear_velocity},
                 {"w", o->angular_velocity}};
        } else if (const auto* i = std::get_if<augmap::Imu>(&*r)) {
            j = {{"t", "imu"}, {"stamp", i->stamp}, {"yaw_rate", i->yaw_rate}};
        }
        out << j.dump() << "\n";
    }
    return out.good() ? 0 : 1;
}

int score(augmap::SimulatorSource& sim, const std::string& map_path) {
    const augmap::GridMessage msg = augmap::readGridJson(map_path);
    while (auto r = sim.next())
        if (std::holds_alternative<augmap::LaserScan>(*r)) break;  // the map frame is now known
    const augmap::MapAccuracy a =
        augmap::computeMapAccuracy(msg.grid, sim.groundTruth(), *augmap::mapFrameInWorld(sim));
    std::printf("%.6f %.6f %.6f\n", a.f1, a.precision, a.recall);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5 && argc != 6) {
        std::fprintf(stderr, "usage: %s dump|score SCENARIO SEED FILE [MAX_SECONDS]\n", argv[0]);
        return 2;
    }
    try {
        const std::string what = argv[2];
        const double max_seconds = argc == 6 ? std::stod(argv[5]) : 0.0;
        if (what.rfind("log:", 0) == 0 && std::string(argv[1]) == "dump")
            return dump(*augmap::openCarmenLog(what.substr(4)), argv[4], max_seconds);
        auto sim = simulator(argv[2], std::stoull(argv[3]));
        const std::string mode = argv[1];
        if (mode == "dump") return dump(*sim, argv[4], max_seconds);
        if (mode == "score") return score(*sim, argv[4]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 2;
}
