#pragma once

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "core/pose2d.h"

namespace augmap {

// One planar laser sweep. Beam i points at angle_min + i * angle_increment in the laser frame.
// Readings at or above range_max (or non-finite) are "no return", never obstacles.
struct LaserScan {
    double stamp = 0.0;  // sensor time, seconds
    double angle_min = 0.0;
    double angle_increment = 0.0;
    float range_min = 0.0f;
    float range_max = 0.0f;
    std::vector<float> ranges;
    // Odometry pose of the robot base at `stamp` (wheel odometry frame); filled by the source.
    Pose2D odom;
    // Laser pose in the robot base frame.
    Pose2D laser_offset;

    // True when beam i is a usable obstacle return.
    bool isHit(std::size_t i) const {
        const float r = ranges[i];
        return r == r && r > range_min && r < range_max;
    }
};

// Wheel odometry: integrated pose and velocities.
struct Odometry {
    double stamp = 0.0;
    Pose2D pose;
    double linear_velocity = 0.0;
    double angular_velocity = 0.0;
};

// Inertial reading; augmap uses the yaw rate only.
struct Imu {
    double stamp = 0.0;
    double yaw_rate = 0.0;  // rad/s
};

using SensorReading = std::variant<LaserScan, Odometry, Imu>;

}  // namespace augmap
