#include "sim/lidar.h"

#include <algorithm>
#include <cmath>

namespace augmap {

const std::vector<Segment2d>& LidarSim::segments(const World& world) {
    if (m_cached_world != &world || m_cached_revision != world.revision()) {
        m_segments = world.visibleSegments(m_cfg.height);
        m_cached_world = &world;
        m_cached_revision = world.revision();
    }
    return m_segments;
}

std::vector<double> LidarSim::trueRanges(const World& world, const Pose2D& base) {
    const std::vector<Segment2d>& segs = segments(world);
    const Pose2D laser = base.compose(m_cfg.offset);
    const Eigen::Vector2d origin(laser.x, laser.y);
    const int n = std::max(1, m_cfg.beams);
    const double increment = n > 1 ? m_cfg.fov / (n - 1) : 0.0;
    std::vector<double> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double a = laser.theta - 0.5 * m_cfg.fov + i * increment;
        const std::optional<double> hit =
            castRay(segs, origin, Eigen::Vector2d(std::cos(a), std::sin(a)), m_cfg.range_max);
        out[static_cast<std::size_t>(i)] = hit ? *hit : m_cfg.range_max;
    }
    return out;
}

LaserScan LidarSim::scan(const World& world, const Pose2D& base, double stamp, SimRandom& rng) {
    LaserScan s;
    s.stamp = stamp;
    const int n = std::max(1, m_cfg.beams);
    s.angle_min = -0.5 * m_cfg.fov;
    s.angle_increment = n > 1 ? m_cfg.fov / (n - 1) : 0.0;
    s.range_min = static_cast<float>(m_cfg.range_min);
    s.range_max = static_cast<float>(m_cfg.range_max);
    s.laser_offset = m_cfg.offset;
    const std::vector<double> truth = trueRanges(world, base);
    s.ranges.reserve(truth.size());
    for (const double t : truth) {
        // Draw the same number of deviates for every beam, so one beam's fate (hit or not)
        // never shifts the noise of the beams after it.
        const double noise = rng.gaussian(m_cfg.noise_sigma);
        const bool outlier = rng.chance(m_cfg.outlier_probability);
        const double fraction = m_cfg.outlier_probability > 0.0 ? rng.uniform() : 0.0;
        double r = m_cfg.range_max;
        if (t < m_cfg.range_max) {
            r = outlier ? m_cfg.range_min + fraction * (t - m_cfg.range_min) : t + noise;
            r = std::clamp(r, m_cfg.range_min, m_cfg.range_max);
        } else if (outlier) {
            r = m_cfg.range_min + fraction * (m_cfg.range_max - m_cfg.range_min);
        }
        s.ranges.push_back(static_cast<float>(r));
    }
    return s;
}

}  // namespace augmap
