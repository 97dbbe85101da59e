#include "sim/simulator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace augmap {

namespace {
enum Stream : std::uint64_t { kLidarStream = 1, kOdometryStream = 2, kImuStream = 3 };

OdometryConfig odometryFrom(const Scenario& s) {
    OdometryConfig c = s.odometry;
    c.start = s.tour.start;  // the odometry frame coincides with the world frame at t = 0
    return c;
}
}  // namespace

Simulator::Simulator(const Scenario& scenario, std::optional<std::uint64_t> seed)
    : m_seed(seed.value_or(scenario.seed)),
      m_world(scenario.world),
      m_driver(scenario.tour, scenario.slips),
      m_lidar(scenario.lidar),
      m_odometry(odometryFrom(scenario)),
      m_imu(scenario.imu),
      m_moves(scenario.moves),
      m_lidar_rng(m_seed, kLidarStream),
      m_odometry_rng(m_seed, kOdometryStream),
      m_imu_rng(m_seed, kImuStream) {
    if (!(scenario.lidar.rate_hz > 0.0 && scenario.odometry.rate_hz > 0.0 &&
          (!scenario.imu.enabled || scenario.imu.rate_hz > 0.0)))
        throw std::invalid_argument("simulator: sensor rates must be positive");
    std::stable_sort(m_moves.begin(), m_moves.end(),
                     [](const MoveEvent& a, const MoveEvent& b) { return a.t < b.t; });
    m_duration = m_driver.plannedDuration();
}

void Simulator::advanceTo(double t) {
    // Step through the furniture moves due before t, so each applies at its own time.
    while (m_next_move < m_moves.size() && m_moves[m_next_move].t <= t) {
        const MoveEvent& e = m_moves[m_next_move++];
        advanceTo(std::max(m_driver.time(), e.t - 1e-12));  // recursion ends: e is consumed
        if (e.remove)
            m_world.removeObstacle(e.obstacle);
        else
            m_world.moveObstacle(e.obstacle, e.to, e.rotate);
    }
    if (t <= m_driver.time()) return;
    const MotionIncrement inc = m_driver.advanceTo(t);
    m_odometry.addMotion(inc.wheel_forward, inc.wheel_rotation, m_odometry_rng);
    m_imu.addRotation(inc.true_rotation);
}

std::optional<SensorReading> Simulator::next() {
    if (m_finished) return std::nullopt;
    const double t_odom = static_cast<double>(m_odometry_count) / m_odometry.config().rate_hz;
    const double t_imu = m_imu.config().enabled
                             ? static_cast<double>(m_imu_count) / m_imu.config().rate_hz
                             : std::numeric_limits<double>::infinity();  // no IMU: never due
    const double t_laser = static_cast<double>(m_laser_count) / m_lidar.config().rate_hz;
    const double t = std::min({t_odom, t_imu, t_laser});
    advanceTo(t);
    if (m_driver.finished() && t > m_driver.finishTime()) {
        m_finished = true;
        return std::nullopt;
    }
    m_time = t;
    if (t == t_odom) {
        ++m_odometry_count;
        return m_odometry.read(t);
    }
    if (t == t_imu) {
        ++m_imu_count;
        return m_imu.read(t, m_imu_rng);
    }
    ++m_laser_count;
    LaserScan scan = m_lidar.scan(m_world, m_driver.pose(), t, m_lidar_rng);
    scan.odom = m_odometry.pose();
    m_true_trajectory.push_back({t, m_driver.pose()});
    return scan;
}

}  // namespace augmap
