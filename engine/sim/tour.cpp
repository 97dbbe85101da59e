#include "sim/tour.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace augmap {

namespace {
constexpr double kMaxStep = 0.01;        // s: integration step of the true motion
constexpr double kTurnGain = 2.0;        // 1/s: angular command per rad of heading error
constexpr double kDriveGain = 1.5;       // 1/s: linear command per metre to go
constexpr double kMinDriveSpeed = 0.05;  // m/s: creep speed near a waypoint
}  // namespace

TourDriver::TourDriver(TourConfig cfg, std::vector<SlipEvent> slips)
    : m_cfg(std::move(cfg)), m_slips(std::move(slips)), m_pose(m_cfg.start) {
    std::sort(m_slips.begin(), m_slips.end(),
              [](const SlipEvent& a, const SlipEvent& b) { return a.t0 < b.t0; });
    m_finished = m_cfg.waypoints.empty();
}

const SlipEvent* TourDriver::slipAt(double t) const {
    for (const SlipEvent& s : m_slips)
        if (t >= s.t0 && t < s.t1) return &s;
    return nullptr;
}

double TourDriver::nextSlipBoundary(double t) const {
    double best = std::numeric_limits<double>::infinity();
    for (const SlipEvent& s : m_slips) {
        if (s.t0 > t) best = std::min(best, s.t0);
        if (s.t1 > t) best = std::min(best, s.t1);
    }
    return best;
}

Eigen::Vector2d TourDriver::command() {
    while (m_next < m_cfg.waypoints.size()) {
        const Eigen::Vector2d d = m_cfg.waypoints[m_next] - Eigen::Vector2d(m_pose.x, m_pose.y);
        const double dist = d.norm();
        if (dist <= m_cfg.waypoint_tolerance) {
            ++m_next;
            continue;
        }
        const double err = normalizeAngle(std::atan2(d.y(), d.x()) - m_pose.theta);
        const double w =
            std::clamp(kTurnGain * err, -m_cfg.max_angular_speed, m_cfg.max_angular_speed);
        if (std::abs(err) > m_cfg.turn_in_place_above) return {0.0, w};
        const double v = std::clamp(kDriveGain * dist, kMinDriveSpeed, m_cfg.max_linear_speed);
        return {v * std::cos(err), w};
    }
    return {0.0, 0.0};
}

MotionIncrement TourDriver::advanceTo(double t) {
    MotionIncrement inc;
    while (m_time < t) {
        if (!m_finished && m_time >= m_cfg.max_duration) {
            m_finished = true;
            m_finish_time = m_time;
        }
        const double dt = std::min({kMaxStep, t - m_time, nextSlipBoundary(m_time) - m_time});
        const SlipEvent* slip = m_finished ? nullptr : slipAt(m_time);
        double v = 0.0, w = 0.0;
        if (slip) {
            w = slip->angular_velocity;
        } else if (!m_finished) {
            const Eigen::Vector2d c = command();
            if (m_next >= m_cfg.waypoints.size()) {
                m_finished = true;
                m_finish_time = m_time;
            }
            v = c.x();
            w = c.y();
        }
        // Exact arc for a constant (v, w) over dt.
        const double dth = w * dt;
        if (std::abs(dth) > 1e-12) {
            const double r = v / w;
            m_pose.x += r * (std::sin(m_pose.theta + dth) - std::sin(m_pose.theta));
            m_pose.y -= r * (std::cos(m_pose.theta + dth) - std::cos(m_pose.theta));
        } else {
            m_pose.x += v * dt * std::cos(m_pose.theta);
            m_pose.y += v * dt * std::sin(m_pose.theta);
        }
        m_pose.theta = normalizeAngle(m_pose.theta + dth);
        inc.true_rotation += dth;
        if (!slip) {
            inc.wheel_forward += v * dt;
            inc.wheel_rotation += dth;
        }
        m_time += dt;
    }
    return inc;
}

double TourDriver::plannedDuration() const {
    TourDriver copy = *this;
    while (!copy.finished()) copy.advanceTo(copy.time() + 1.0);
    return copy.finishTime();
}

}  // namespace augmap
