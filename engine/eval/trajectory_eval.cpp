#include "eval/trajectory_eval.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace augmap {

Pose2D RigidTransform2D::apply(const Pose2D& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty, normalizeAngle(p.theta + theta)};
}

RigidTransform2D fitRigid2D(std::span<const Pose2D> estimate, std::span<const Pose2D> reference) {
    if (estimate.size() != reference.size())
        throw std::invalid_argument("fitRigid2D: trajectories differ in length");
    if (estimate.size() < 2) throw std::invalid_argument("fitRigid2D: need at least 2 poses");
    const double n = static_cast<double>(estimate.size());
    Eigen::Vector2d me = Eigen::Vector2d::Zero(), mr = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        me += Eigen::Vector2d(estimate[i].x, estimate[i].y);
        mr += Eigen::Vector2d(reference[i].x, reference[i].y);
    }
    me /= n;
    mr /= n;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();  // sum (r - mr)(e - me)^T
    for (std::size_t i = 0; i < estimate.size(); ++i)
        cov += (Eigen::Vector2d(reference[i].x, reference[i].y) - mr) *
               (Eigen::Vector2d(estimate[i].x, estimate[i].y) - me).transpose();
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix2d d = Eigen::Matrix2d::Identity();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(1, 1) = -1.0;
    const Eigen::Matrix2d r = svd.matrixU() * d * svd.matrixV().transpose();
    const Eigen::Vector2d t = mr - r * me;
    return {std::atan2(r(1, 0), r(0, 0)), t.x(), t.y()};
}

AteResult absoluteTrajectoryError(std::span<const Pose2D> estimate,
                                  std::span<const Pose2D> reference) {
    AteResult out;
    out.fit = fitRigid2D(estimate, reference);
    out.poses = estimate.size();
    std::vector<double> err(estimate.size());
    double sq = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        const Pose2D p = out.fit.apply(estimate[i]);
        err[i] = std::hypot(p.x - reference[i].x, p.y - reference[i].y);
        sq += err[i] * err[i];
        sum += err[i];
        out.max = std::max(out.max, err[i]);
    }
    const double n = static_cast<double>(err.size());
    out.rmse = std::sqrt(sq / n);
    out.mean = sum / n;
    std::nth_element(err.begin(), err.begin() + static_cast<long>(err.size() / 2), err.end());
    out.median = err[err.size() / 2];
    return out;
}

RelativeErrorResult relativeErrors(std::span<const Pose2D> estimate,
                                   std::span<const Pose2D> reference, double max_distance) {
    if (estimate.size() != reference.size())
        throw std::invalid_argument("relativeErrors: trajectories differ in length");
    RelativeErrorResult out;
    double st = 0.0, st2 = 0.0, sr = 0.0, sr2 = 0.0;
    const double d2 = max_distance * max_distance;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        for (std::size_t j = i + 1; j < reference.size(); ++j) {
            const double dx = reference[j].x - reference[i].x, dy = reference[j].y - reference[i].y;
            if (dx * dx + dy * dy > d2) continue;
            const Pose2D dr = reference[i].between(reference[j]);
            const Pose2D de = estimate[i].between(estimate[j]);
            const Pose2D e = dr.between(de);
            const double et = std::hypot(e.x, e.y);
            const double er = std::abs(normalizeAngle(e.theta)) * 180.0 / std::numbers::pi;
            st += et;
            st2 += et * et;
            sr += er;
            sr2 += er * er;
            ++out.pairs;
        }
    }
    if (out.pairs == 0) return out;
    const double n = static_cast<double>(out.pairs);
    out.trans_mean = st / n;
    out.rot_mean = sr / n;
    out.trans_std = std::sqrt(std::max(0.0, st2 / n - out.trans_mean * out.trans_mean));
    out.rot_std = std::sqrt(std::max(0.0, sr2 / n - out.rot_mean * out.rot_mean));
    return out;
}

namespace {
std::uint64_t rangesKey(const std::vector<float>& r) {
    std::uint64_t h = 1469598103934665603ULL ^ r.size();
    for (float v : r) {
        std::uint32_t b = 0;
        std::memcpy(&b, &v, sizeof b);
        h = (h ^ b) * 1099511628211ULL;
    }
    return h;
}
}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> pairScansByRanges(
    std::span<const LaserScan> raw, std::span<const LaserScan> reference) {
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> by_key;
    for (std::size_t i = 0; i < raw.size(); ++i) by_key[rangesKey(raw[i].ranges)].push_back(i);
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t next_raw = 0;
    for (std::size_t j = 0; j < reference.size(); ++j) {
        const auto it = by_key.find(rangesKey(reference[j].ranges));
        if (it == by_key.end()) continue;
        // The first raw scan at or after next_raw with exactly the same ranges.
        const auto& cand = it->second;
        for (auto c = std::lower_bound(cand.begin(), cand.end(), next_raw); c != cand.end(); ++c) {
            if (raw[*c].ranges == reference[j].ranges) {
                out.emplace_back(*c, j);
                next_raw = *c + 1;
                break;
            }
        }
    }
    return out;
}

}  // namespace augmap
