#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose2d.h"

namespace augmap {

// A scripted drive: the robot turns toward each waypoint in turn, then drives to it.
struct TourConfig {
    Pose2D start;
    std::vector<Eigen::Vector2d> waypoints;
    double max_linear_speed = 0.5;     // m/s
    double max_angular_speed = 1.0;    // rad/s
    double waypoint_tolerance = 0.05;  // m: a waypoint counts as reached within this distance
    double turn_in_place_above = 0.2;  // rad: heading error above which the robot stops to turn
    double max_duration = 1800.0;      // s: the tour ends here even if waypoints remain
};

// Between t0 and t1 the robot turns in place at angular_velocity (rad/s) while its wheels
// read no motion: the gyro sees the turn, the encoders do not.
struct SlipEvent {
    double t0 = 0.0;
    double t1 = 0.0;
    double angular_velocity = 0.0;
};

// At time t a movable obstacle is carried to `to` (and turned by `rotate` rad), or removed.
struct MoveEvent {
    double t = 0.0;
    std::string obstacle;
    bool remove = false;
    Eigen::Vector2d to{0.0, 0.0};
    double rotate = 0.0;
};

// What the robot did over one advance: the wheels' view and the truth.
struct MotionIncrement {
    double wheel_forward = 0.0;   // m the encoders measured (0 while slipping)
    double wheel_rotation = 0.0;  // rad the encoders measured (0 while slipping)
    double true_rotation = 0.0;   // rad the robot really turned
};

// Drives the true robot pose along a tour; deterministic (no noise).
class TourDriver {
public:
    TourDriver(TourConfig cfg, std::vector<SlipEvent> slips);

    // Advances the truth from time() to t (>= time()) in small exact arc steps.
    MotionIncrement advanceTo(double t);
    double time() const { return m_time; }
    const Pose2D& pose() const { return m_pose; }
    // True once the last waypoint is reached (or max_duration passed); the robot then stands.
    bool finished() const { return m_finished; }
    // Sensor time at which the tour ended (meaningful once finished()).
    double finishTime() const { return m_finish_time; }
    // Index of the waypoint being driven to.
    std::size_t currentWaypoint() const { return m_next; }
    // Total tour time, found by driving a copy of this driver to the end.
    double plannedDuration() const;

private:
    // Velocity command (v, w) toward the current waypoint; advances past reached waypoints.
    Eigen::Vector2d command();
    // The slip active at time t, or nullptr.
    const SlipEvent* slipAt(double t) const;
    // Next slip boundary strictly after t (or +inf).
    double nextSlipBoundary(double t) const;

    TourConfig m_cfg;
    std::vector<SlipEvent> m_slips;
    Pose2D m_pose;
    double m_time = 0.0;
    std::size_t m_next = 0;
    bool m_finished = false;
    double m_finish_time = 0.0;
};

}  // namespace augmap
