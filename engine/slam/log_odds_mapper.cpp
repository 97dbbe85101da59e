#include "slam/log_odds_mapper.h"

#include <algorithm>
#include <cmath>

#include "grid/map_limits.h"

namespace augmap {

LogOddsMapper::LogOddsMapper(LogOddsMapperConfig cfg) : m_cfg(cfg) {
    const int n = static_cast<int>(std::ceil(cfg.initial_size / cfg.resolution));
    m_info = GridInfo{cfg.resolution, -n * cfg.resolution / 2, -n * cfg.resolution / 2, n, n};
    m_logodds.assign(m_info.cellCount(), 0.0f);
    m_seen.assign(m_info.cellCount(), 0);
}

void LogOddsMapper::ensureContains(double min_x, double min_y, double max_x, double max_y) {
    const double m = m_cfg.grow_margin, r = m_info.resolution;
    if (min_x >= m_info.origin_x && min_y >= m_info.origin_y && max_x < m_info.maxX() &&
        max_y < m_info.maxY())
        return;
    // Grow in whole cells so that old cells keep their exact world position.
    // Cell counts in double first: a pose jump must meet the map limit, not an int overflow.
    double dl = 0.0, db = 0.0, dr = 0.0, dt = 0.0;
    if (min_x < m_info.origin_x) dl = std::ceil((m_info.origin_x - min_x + m) / r);
    if (min_y < m_info.origin_y) db = std::ceil((m_info.origin_y - min_y + m) / r);
    if (max_x >= m_info.maxX()) dr = std::ceil((max_x - m_info.maxX() + m) / r);
    if (max_y >= m_info.maxY()) dt = std::ceil((max_y - m_info.maxY() + m) / r);
    checkMapSize(saturatingInt64(m_info.width + dl + dr), saturatingInt64(m_info.height + db + dt),
                 r, "odometry mapper");
    const int add_l = static_cast<int>(dl), add_b = static_cast<int>(db);
    const int add_r = static_cast<int>(dr), add_t = static_cast<int>(dt);
    GridInfo ni = m_info;
    ni.origin_x -= add_l * r;
    ni.origin_y -= add_b * r;
    ni.width += add_l + add_r;
    ni.height += add_b + add_t;
    std::vector<float> lo(ni.cellCount(), 0.0f);
    std::vector<std::uint8_t> seen(ni.cellCount(), 0);
    for (int y = 0; y < m_info.height; ++y) {
        std::copy_n(&m_logodds[m_info.index({0, y})], m_info.width,
                    &lo[ni.index({add_l, y + add_b})]);
        std::copy_n(&m_seen[m_info.index({0, y})], m_info.width,
                    &seen[ni.index({add_l, y + add_b})]);
    }
    m_info = ni;
    m_logodds.swap(lo);
    m_seen.swap(seen);
}

bool LogOddsMapper::addScan(const LaserScan& scan) {
    if (!m_have_odom) {
        m_odom_to_map = m_start_pose.compose(scan.odom.inverse());  // first scan at the start pose
        m_have_odom = true;
    }
    m_pose = m_odom_to_map.compose(scan.odom);
    m_trajectory.push_back({scan.stamp, m_pose});
    const Pose2D laser = m_pose.compose(scan.laser_offset);
    const double urange = std::min<double>(m_cfg.max_urange, scan.range_max);

    // Endpoints first, to grow the grid once per scan.
    std::vector<std::pair<double, double>> ends;
    std::vector<bool> hit;
    ends.reserve(scan.ranges.size());
    double min_x = laser.x, max_x = laser.x, min_y = laser.y, max_y = laser.y;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        float r = scan.ranges[i];
        if (!std::isfinite(r) || r <= scan.range_min) continue;
        const bool is_hit = scan.isHit(i) && r <= urange;
        const double len = std::min<double>(r, urange);
        const double a =
            laser.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
        const double ex = laser.x + len * std::cos(a), ey = laser.y + len * std::sin(a);
        ends.emplace_back(ex, ey);
        hit.push_back(is_hit);
        min_x = std::min(min_x, ex);
        max_x = std::max(max_x, ex);
        min_y = std::min(min_y, ey);
        max_y = std::max(max_y, ey);
    }
    ensureContains(min_x, min_y, max_x, max_y);

    const CellIndex start = m_info.worldToCell(laser.x, laser.y);
    std::vector<CellIndex> ray;
    for (std::size_t k = 0; k < ends.size(); ++k) {
        const CellIndex end = m_info.worldToCell(ends[k].first, ends[k].second);
        traceRay(start, end, ray);
        for (const CellIndex& c : ray) {
            const std::size_t i = m_info.index(c);
            m_logodds[i] = std::max(static_cast<float>(m_cfg.l_min),
                                    m_logodds[i] + static_cast<float>(m_cfg.l_free));
            m_seen[i] = 1;
        }
        if (hit[k]) {
            const std::size_t i = m_info.index(end);
            m_logodds[i] = std::min(static_cast<float>(m_cfg.l_max),
                                    m_logodds[i] + static_cast<float>(m_cfg.l_occ));
            m_seen[i] = 1;
        }
    }
    ++m_updates;
    return true;
}

OccupancyGrid LogOddsMapper::map() const {
    OccupancyGrid g(m_info, kUnknown);
    auto& d = g.mutableData();
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (!m_seen[i]) continue;
        const double p = 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(m_logodds[i])));
        d[i] = static_cast<std::int8_t>(std::lround(p * 100.0));
    }
    return g;
}

void LogOddsMapper::mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) {
    const GridInfo& mi = m.info();
    if (!edited.empty())
        ensureContains(mi.origin_x, mi.origin_y, mi.maxX() - 1e-9, mi.maxY() - 1e-9);
    for (std::size_t idx : edited) {
        const CellIndex mc = mi.cellAt(idx);
        const CellIndex c = m_info.worldToCell(mi.cellCenterX(mc.x), mi.cellCenterY(mc.y));
        if (!m_info.contains(c)) continue;
        const std::int8_t v = m.data()[idx];
        const std::size_t i = m_info.index(c);
        if (v < 0) continue;  // unknown stays as the mapper has it
        m_logodds[i] = static_cast<float>(v >= kOccupiedThreshold ? m_cfg.l_max : m_cfg.l_min);
        m_seen[i] = 1;
    }
}

void LogOddsMapper::resetPose(const Pose2D& pose) {
    // Before the first scan this sets the start pose; afterwards odometry is followed from the
    // corrected pose: map = correction (+) odom.
    if (!m_have_odom) m_start_pose = pose;
    if (!m_trajectory.empty()) {
        const Pose2D odom_now = m_odom_to_map.inverse().compose(m_pose);
        m_odom_to_map = pose.compose(odom_now.inverse());
    }
    m_pose = pose;
}

MapperHealth LogOddsMapper::health() const {
    MapperHealth h;
    h.map_updates = m_updates;
    return h;
}

}  // namespace augmap
