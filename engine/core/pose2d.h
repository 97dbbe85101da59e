#pragma once

#include <cmath>
#include <numbers>

namespace augmap {

// Wraps an angle to (-pi, pi].
inline double normalizeAngle(double a) {
    a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
    if (a <= 0.0) a += 2.0 * std::numbers::pi;
    return a - std::numbers::pi;
}

// A planar pose: position in metres, heading in radians (counter-clockwise from +x).
struct Pose2D {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;

    // Composition this (+) b: b expressed in this pose's frame, returned in the parent frame.
    Pose2D compose(const Pose2D& b) const {
        const double c = std::cos(theta), s = std::sin(theta);
        return {x + c * b.x - s * b.y, y + s * b.x + c * b.y, normalizeAngle(theta + b.theta)};
    }
    // Inverse pose: this (+) inverse() == identity.
    Pose2D inverse() const {
        const double c = std::cos(theta), s = std::sin(theta);
        return {-c * x - s * y, s * x - c * y, normalizeAngle(-theta)};
    }
    // The pose of b relative to this pose (this^-1 (+) b).
    Pose2D between(const Pose2D& b) const { return inverse().compose(b); }

    friend bool operator==(const Pose2D&, const Pose2D&) = default;
};

// A pose with the sensor time it belongs to.
struct TimedPose {
    double stamp = 0.0;
    Pose2D pose;
};

// Linear interpolation of poses (angle along the shortest arc), t in [0, 1].
inline Pose2D interpolate(const Pose2D& a, const Pose2D& b, double t) {
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t,
            normalizeAngle(a.theta + normalizeAngle(b.theta - a.theta) * t)};
}

}  // namespace augmap
