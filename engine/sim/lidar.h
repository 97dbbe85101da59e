#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include "core/pose2d.h"
#include "core/sensor_types.h"
#include "sim/sim_random.h"
#include "sim/world.h"

namespace augmap {

// A planar scanning LIDAR mounted on the robot.
struct LidarConfig {
    double height = 0.30;           // scan plane above the floor, metres
    double fov = std::numbers::pi;  // field of view, radians, centred on the laser's x axis
    int beams = 361;
    double range_min = 0.05;
    double range_max = 12.0;           // a reading of range_max means "no return"
    double noise_sigma = 0.01;         // Gaussian range noise, metres
    double outlier_probability = 0.0;  // chance that a beam returns a random short reading
    double rate_hz = 10.0;
    Pose2D offset{0.10, 0.0, 0.0};  // laser pose in the robot base frame
};

// Ray-casts scans against the geometry of a World that the LIDAR sees (glass and obstacles
// outside the scan plane are invisible; seen geometry replaces true geometry where given).
class LidarSim {
public:
    explicit LidarSim(LidarConfig cfg) : m_cfg(cfg) {}
    const LidarConfig& config() const { return m_cfg; }

    // A scan taken at `stamp` with the robot base at true pose `base`; noise drawn from `rng`.
    // `odom` and `laser_offset` of the result are filled (odom left for the caller).
    LaserScan scan(const World& world, const Pose2D& base, double stamp, SimRandom& rng);
    // Noise-free range of each beam (range_max where nothing is hit).
    std::vector<double> trueRanges(const World& world, const Pose2D& base);

private:
    const std::vector<Segment2d>& segments(const World& world);

    LidarConfig m_cfg;
    std::vector<Segment2d> m_segments;
    const World* m_cached_world = nullptr;
    std::uint64_t m_cached_revision = ~std::uint64_t{0};
};

}  // namespace augmap
