#pragma once

#include "core/pose2d.h"
#include "core/sensor_types.h"
#include "sim/sim_random.h"

namespace augmap {

// Wheel odometry errors. Random errors are a random walk: their variance grows in proportion
// to the motion (sigma = k * sqrt(|motion|)), so drift grows with distance whatever the rate.
struct OdometryConfig {
    double rate_hz = 20.0;
    double translation_noise = 0.01;                // m per sqrt(m) travelled
    double rotation_noise = 0.01;                   // rad per sqrt(rad) turned
    double rotation_per_translation_noise = 0.005;  // rad per sqrt(m) travelled
    double translation_bias = 0.002;  // systematic scale error: measured = true * (1 + bias)
    double rotation_bias = 0.005;     // systematic scale error of turns
    double heading_drift = 0.002;     // rad of spurious turn per metre travelled (wheel mismatch)
    Pose2D start;                     // odometry frame pose reported at t = 0
};

// Integrates the wheel encoders' view of the motion into a drifting odometry pose.
class OdometrySim {
public:
    explicit OdometrySim(OdometryConfig cfg) : m_cfg(cfg), m_pose(cfg.start) {}
    const OdometryConfig& config() const { return m_cfg; }

    // Adds what the wheels turned: `forward` metres and `rotation` radians (0, 0 while slipping).
    void addMotion(double forward, double rotation, SimRandom& rng);
    // Current integrated odometry pose.
    const Pose2D& pose() const { return m_pose; }
    // An odometry reading at `stamp`; velocities are averaged since the previous reading.
    Odometry read(double stamp);

private:
    OdometryConfig m_cfg;
    Pose2D m_pose;
    double m_forward_since = 0.0;
    double m_rotation_since = 0.0;
    double m_last_stamp = 0.0;
};

// Gyro yaw rate with a constant bias and white noise.
struct ImuConfig {
    bool enabled = true;  // false: the robot has no IMU (the simulator yields no Imu readings)
    double rate_hz = 50.0;
    double noise_sigma = 0.002;  // rad/s
    double bias = 0.0005;        // rad/s
};

// Reports the true rotation (slip included) as a noisy yaw rate.
class ImuSim {
public:
    explicit ImuSim(ImuConfig cfg) : m_cfg(cfg) {}
    const ImuConfig& config() const { return m_cfg; }
    // Adds the true rotation of the robot in radians.
    void addRotation(double rotation) { m_rotation_since += rotation; }
    // A reading at `stamp`: mean true yaw rate since the previous reading + bias + noise.
    Imu read(double stamp, SimRandom& rng);

private:
    ImuConfig m_cfg;
    double m_rotation_since = 0.0;
    double m_last_stamp = 0.0;
};

}  // namespace augmap
