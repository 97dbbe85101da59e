#include "sim/odometry_sim.h"

#include <cmath>

namespace augmap {

void OdometrySim::addMotion(double forward, double rotation, SimRandom& rng) {
    const double af = std::abs(forward), ar = std::abs(rotation);
    const double f = forward * (1.0 + m_cfg.translation_bias) +
                     rng.gaussian(m_cfg.translation_noise * std::sqrt(af));
    const double rot_sigma =
        std::sqrt(m_cfg.rotation_noise * m_cfg.rotation_noise * ar +
                  m_cfg.rotation_per_translation_noise * m_cfg.rotation_per_translation_noise * af);
    const double r =
        rotation * (1.0 + m_cfg.rotation_bias) + m_cfg.heading_drift * af + rng.gaussian(rot_sigma);
    // Midpoint integration of a differential-drive increment.
    const double mid = m_pose.theta + 0.5 * r;
    m_pose.x += f * std::cos(mid);
    m_pose.y += f * std::sin(mid);
    m_pose.theta = normalizeAngle(m_pose.theta + r);
    m_forward_since += f;
    m_rotation_since += r;
}

Odometry OdometrySim::read(double stamp) {
    Odometry o;
    o.stamp = stamp;
    o.pose = m_pose;
    const double dt = stamp - m_last_stamp;
    if (dt > 0.0) {
        o.linear_velocity = m_forward_since / dt;
        o.angular_velocity = m_rotation_since / dt;
    }
    m_forward_since = m_rotation_since = 0.0;
    m_last_stamp = stamp;
    return o;
}

Imu ImuSim::read(double stamp, SimRandom& rng) {
    Imu m;
    m.stamp = stamp;
    const double dt = stamp - m_last_stamp;
    const double rate = dt > 0.0 ? m_rotation_since / dt : 0.0;
    m.yaw_rate = rate + m_cfg.bias + rng.gaussian(m_cfg.noise_sigma);
    m_rotation_since = 0.0;
    m_last_stamp = stamp;
    return m;
}

}  // namespace augmap
