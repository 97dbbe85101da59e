#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/sensor_types.h"
#include "sim/lidar.h"
#include "sim/odometry_sim.h"
#include "sim/scenario.h"
#include "sim/sim_random.h"
#include "sim/tour.h"
#include "sim/world.h"

namespace augmap {

// Runs a scenario: drives the robot along its tour, applies the script's events and yields
// LIDAR, wheel odometry and IMU readings in time order (ties: odometry, IMU, then laser);
// no IMU readings when the scenario's IMU is disabled.
// Deterministic: the same scenario and seed give bit-identical readings.
class Simulator {
public:
    // Starts the scenario at t = 0; `seed` replaces the scenario's seed when given.
    // Throws std::invalid_argument when a sensor rate (of an enabled sensor) is not positive.
    explicit Simulator(const Scenario& scenario, std::optional<std::uint64_t> seed = {});

    // The next reading, or nullopt once the tour has ended.
    std::optional<SensorReading> next();
    bool finished() const { return m_finished; }
    // Sensor time of the last reading.
    double time() const { return m_time; }
    // Sensor time the tour takes (known in advance: the motion has no noise).
    double duration() const { return m_duration; }
    std::uint64_t seed() const { return m_seed; }

    // The world as it is now (moved and removed furniture included).
    const World& world() const { return m_world; }
    // True robot base pose at time().
    const Pose2D& truePose() const { return m_driver.pose(); }
    // Wheel odometry pose at time() (drifting; frame = world frame at t = 0).
    const Pose2D& odometryPose() const { return m_odometry.pose(); }
    // True robot base pose at the stamp of every LaserScan yielded so far.
    const std::vector<TimedPose>& trueTrajectory() const { return m_true_trajectory; }

private:
    // Advances truth and sensor integration to `t`, applying the events due by then.
    void advanceTo(double t);

    std::uint64_t m_seed;
    World m_world;
    TourDriver m_driver;
    LidarSim m_lidar;
    OdometrySim m_odometry;
    ImuSim m_imu;
    std::vector<MoveEvent> m_moves;  // by time
    std::size_t m_next_move = 0;
    SimRandom m_lidar_rng;
    SimRandom m_odometry_rng;
    SimRandom m_imu_rng;
    std::uint64_t m_laser_count = 0, m_odometry_count = 0, m_imu_count = 0;
    double m_time = 0.0;
    double m_duration = 0.0;
    bool m_finished = false;
    std::vector<TimedPose> m_true_trajectory;
};

}  // namespace augmap
