#pragma once

#include <vector>

#include "grid/line_raster.h"
#include "slam/mapper.h"

namespace augmap {

struct LogOddsMapperConfig {
    double resolution = kDefaultResolution;
    double initial_size = 20.0;  // metres, square, centred on the start pose
    double max_urange = 20.0;    // beams are integrated up to this range
    double l_occ = 0.85;         // log-odds increment at a hit
    double l_free = -0.4;        // log-odds increment along a ray
    double l_min = -4.0, l_max = 4.0;
    double grow_margin = 2.0;  // metres kept between the robot's view and the map edge
};

// The first mapper: integrates each scan by ray casting at the odometry pose (no correction).
// The map grows (origin may move) to keep every ray inside.
class LogOddsMapper final : public Mapper {
public:
    explicit LogOddsMapper(LogOddsMapperConfig cfg = {});
    std::string name() const override { return "log-odds (odometry)"; }
    bool addScan(const LaserScan& scan) override;
    Pose2D pose() const override { return m_pose; }
    std::vector<TimedPose> trajectory() const override { return m_trajectory; }
    OccupancyGrid map() const override;
    void mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) override;
    void resetPose(const Pose2D& pose) override;
    MapperHealth health() const override;

    const GridInfo& info() const { return m_info; }

private:
    void ensureContains(double min_x, double min_y, double max_x, double max_y);
    float& logOdds(CellIndex c) { return m_logodds[m_info.index(c)]; }

    LogOddsMapperConfig m_cfg;
    GridInfo m_info;
    std::vector<float> m_logodds;  // 0 = unknown (never observed): tracked by m_seen
    std::vector<std::uint8_t> m_seen;
    Pose2D m_pose;
    Pose2D m_start_pose;   // map pose of the first scan (the origin unless reset before it)
    Pose2D m_odom_to_map;  // map pose = m_odom_to_map (+) odom pose
    bool m_have_odom = false;
    std::vector<TimedPose> m_trajectory;
    int m_updates = 0;
};

}  // namespace augmap
