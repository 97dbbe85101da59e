#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grid/occupancy_grid.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "sources/sensor_source.h"

namespace augmap {

// The lab simulator as a sensor source: yields a scenario's LaserScan (with the odometry pose
// and laser offset filled), Odometry and Imu readings in time order until the tour ends, and
// keeps the truth (poses, world, ground-truth map) for evaluation.
class SimulatorSource : public SensorSource {
public:
    // Runs `scenario`; `seed` replaces the scenario's seed when given.
    explicit SimulatorSource(Scenario scenario, std::optional<std::uint64_t> seed = {});

    std::optional<SensorReading> next() override;
    // Sensor time so far over the tour's duration.
    double progress() const override;
    // "<scenario name> (seed N)".
    std::string description() const override;

    const Scenario& scenario() const { return m_scenario; }
    std::uint64_t seed() const { return m_sim.seed(); }
    // Tour length in sensor seconds.
    double duration() const { return m_sim.duration(); }
    // The world now (furniture moved by the script included).
    const World& world() const { return m_sim.world(); }
    // True base pose at the stamp of every LaserScan yielded so far.
    const std::vector<TimedPose>& trueTrajectory() const { return m_sim.trueTrajectory(); }
    // True base pose at the last reading.
    const Pose2D& truePose() const { return m_sim.truePose(); }
    // The navigation map the run should produce (scenario's resolution and robot height;
    // free space is what the robot's start connects to).
    const OccupancyGrid& groundTruth() const { return m_ground_truth; }

private:
    Scenario m_scenario;
    Simulator m_sim;
    OccupancyGrid m_ground_truth;
};

// A simulator source for `scenario`, seeded with seed_override when given.
std::unique_ptr<SimulatorSource> makeSimulatorSource(const Scenario& scenario,
                                                     std::optional<std::uint64_t> seed_override);

// The pose of a mapper's map frame in the simulated world: mappers put the robot's pose at the
// first scan at the map origin, so it is the true pose at the first scan. Empty before it.
std::optional<Pose2D> mapFrameInWorld(const SimulatorSource& source);

}  // namespace augmap
