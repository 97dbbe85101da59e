#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/pose2d.h"
#include "core/sensor_types.h"
#include "grid/occupancy_grid.h"

namespace augmap {

// Live health figures of a mapper (a single-hypothesis mapper reports one particle).
struct MapperHealth {
    int particles = 1;
    double neff = 1.0;         // effective sample size after the last weight update
    int resamples = 0;         // resampling events so far
    double match_score = 0.0;  // scan-match score of the best particle's last scan
    int map_updates = 0;       // scans integrated into the map
};

enum class ClosureKind { Automatic, Manual };

// A loop closure of a graph mapper: node `to` seen from the older node `from`.
struct LoopClosure {
    int id = 0;
    std::size_t from = 0, to = 0;
    Pose2D from_pose, to_pose;  // the nodes' current (optimised) poses: a line for the view
    Pose2D measured;
    double score = 0.0;
    ClosureKind kind = ClosureKind::Automatic;
    bool enabled = true;
};

// A 2D mapper: takes scans (with the odometry pose at their stamp) and IMU readings, and
// produces the robot map G. It maps on over the merged map M it is handed back.
class Mapper {
public:
    virtual ~Mapper() = default;
    virtual std::string name() const = 0;
    // Feeds a yaw-rate reading; mappers that do not use an IMU ignore it.
    virtual void addImu(const Imu& imu) { (void)imu; }
    // Processes one scan (scan.odom is the odometry pose at scan.stamp); true if the map changed.
    virtual bool addScan(const LaserScan& scan) = 0;
    // Best estimate of the robot pose in the map frame.
    virtual Pose2D pose() const = 0;
    // Best hypothesis's path, one pose per processed scan.
    virtual std::vector<TimedPose> trajectory() const = 0;
    // The robot map G (best hypothesis).
    virtual OccupancyGrid map() const = 0;
    // Maps on over M: the cells at `edited` (indices in m's geometry) take m's value in every
    // hypothesis's map, so later scan matching and updates start from the corrected map.
    virtual void mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) = 0;
    // Maps on over a saved map (resuming a session): the cells at `cells` enter every
    // hypothesis's map as observations that later scans may overturn. Defaults to mapOver.
    virtual void loadPrior(const OccupancyGrid& m, std::span<const std::size_t> cells) {
        mapOver(m, cells);
    }
    // Pose correction by the operator: re-seeds the estimate at `pose` (map frame).
    virtual void resetPose(const Pose2D& pose) = 0;
    virtual MapperHealth health() const { return {}; }
    // Loop closures to draw as lines between two poses (graph mappers; none for the others).
    virtual std::vector<LoopClosure> loopClosures() const { return {}; }
};

}  // namespace augmap
