#include "sources/simulator_source.h"

#include <algorithm>

#include "sim/ground_truth.h"

namespace augmap {

namespace {
OccupancyGrid groundTruthOf(const Scenario& s) {
    GroundTruthOptions opt;
    opt.robot_height = s.robot_height;
    opt.reachable_from = Eigen::Vector2d(s.tour.start.x, s.tour.start.y);
    return groundTruthMap(s.world, s.ground_truth_resolution, opt);
}
}  // namespace

SimulatorSource::SimulatorSource(Scenario scenario, std::optional<std::uint64_t> seed)
    : m_scenario(std::move(scenario)),
      m_sim(m_scenario, seed),
      m_ground_truth(groundTruthOf(m_scenario)) {}

std::optional<SensorReading> SimulatorSource::next() {
    return m_sim.next();
}

double SimulatorSource::progress() const {
    if (m_sim.finished()) return 1.0;
    return m_sim.duration() > 0.0 ? std::clamp(m_sim.time() / m_sim.duration(), 0.0, 1.0) : 0.0;
}

std::string SimulatorSource::description() const {
    return (m_scenario.name.empty() ? std::string("simulation") : m_scenario.name) + " (seed " +
           std::to_string(m_sim.seed()) + ")";
}

std::unique_ptr<SimulatorSource> makeSimulatorSource(const Scenario& scenario,
                                                     std::optional<std::uint64_t> seed_override) {
    return std::make_unique<SimulatorSource>(scenario, seed_override);
}

std::optional<Pose2D> mapFrameInWorld(const SimulatorSource& source) {
    const std::vector<TimedPose>& t = source.trueTrajectory();
    if (t.empty()) return std::nullopt;
    return t.front().pose;
}

}  // namespace augmap
