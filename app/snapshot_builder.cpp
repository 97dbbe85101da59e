#include "snapshot_builder.h"

#include <cmath>

#include "io/session.h"
#include "merge/merger.h"

namespace augmap {

void SnapshotBuilder::reset() {
    m_prev_robot.reset();
    m_prev_merged.reset();
    m_prev_robot_source.reset();
    m_prev_merged_source.reset();
}

MapSnapshotPtr SnapshotBuilder::build(MapUpdate&& u, std::uint64_t run_id,
                                      std::uint64_t edits_revision,
                                      std::optional<MapAccuracy> accuracy) {
    auto s = std::make_shared<MapSnapshot>();
    // A quiet cycle republishes the same arrays: the snapshot then shares the same tiled grids.
    // Otherwise only the tiles that differ from the last snapshot's are copied.
    auto tiled = [](const std::shared_ptr<const OccupancyGrid>& now,
                    const std::shared_ptr<const OccupancyGrid>& before_source,
                    const std::shared_ptr<const TiledGrid>& before) {
        if (now == before_source && before) return before;
        return std::make_shared<const TiledGrid>(*now, before.get());
    };
    s->robot = tiled(u.robot, m_prev_robot_source, m_prev_robot);
    s->merged = tiled(u.merged, m_prev_merged_source, m_prev_merged);
    s->pose = u.pose;
    s->trajectory = std::make_shared<const std::vector<TimedPose>>(std::move(u.trajectory));
    const LaserScan& scan = u.last_scan;
    const Pose2D laser = u.pose.compose(scan.laser_offset);
    s->scan_points.reserve(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        if (!scan.isHit(i)) continue;
        const double a =
            laser.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
        s->scan_points.emplace_back(static_cast<float>(laser.x + scan.ranges[i] * std::cos(a)),
                                    static_cast<float>(laser.y + scan.ranges[i] * std::sin(a)));
    }
    s->stamp = u.stamp;
    s->start_stamp = u.start_stamp;
    s->scans_processed = u.scans_processed;
    s->map_updates = u.map_updates;
    s->run_id = run_id;
    s->edits_revision = edits_revision;
    s->health = u.health;
    s->closures = std::move(u.closures);
    s->progress = u.progress;
    s->accuracy = std::move(accuracy);
    m_prev_robot = s->robot;
    m_prev_merged = s->merged;
    m_prev_robot_source = u.robot;
    m_prev_merged_source = u.merged;
    return s;
}

MapUpdate sessionUpdate(const Session& session, double stamp) {
    MapUpdate u;
    Merger merger;
    merger.setEdits(session.edits);
    MergeResult merged = merger.merge(session.robot_map);
    u.robot = std::make_shared<const OccupancyGrid>(session.robot_map);
    u.merged = std::make_shared<const OccupancyGrid>(std::move(merged.h));
    u.navigation = std::make_shared<const OccupancyGrid>(std::move(merged.m));
    u.trajectory = session.trajectory;
    if (!session.trajectory.empty()) u.pose = session.trajectory.back().pose;
    u.stamp = stamp;
    u.start_stamp = session.trajectory.empty() ? stamp : session.trajectory.front().stamp;
    return u;
}

}  // namespace augmap
