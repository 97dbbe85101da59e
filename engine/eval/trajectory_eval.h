#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "core/pose2d.h"
#include "core/sensor_types.h"

namespace augmap {

// A rigid 2D transform (rotation theta, translation) mapping estimate frame -> reference frame.
struct RigidTransform2D {
    double theta = 0.0;
    double tx = 0.0, ty = 0.0;
    // Applies the transform to a pose (position rotated and shifted, heading rotated).
    Pose2D apply(const Pose2D& p) const;
};

// Absolute trajectory error (position only) after the best rigid fit.
struct AteResult {
    std::size_t poses = 0;
    double rmse = 0.0;  // metres
    double mean = 0.0;
    double median = 0.0;
    double max = 0.0;
    RigidTransform2D fit;  // estimate -> reference
};

// Relative pose errors over pose pairs (Kümmerle et al. style, all pairs within a distance).
struct RelativeErrorResult {
    std::size_t pairs = 0;
    double trans_mean = 0.0, trans_std = 0.0;  // metres
    double rot_mean = 0.0, rot_std = 0.0;      // degrees
};

// Best rigid 2D fit (Umeyama / Horn, no scale) of estimate positions onto reference positions.
// Throws std::invalid_argument if the sizes differ or fewer than 2 poses are given.
RigidTransform2D fitRigid2D(std::span<const Pose2D> estimate, std::span<const Pose2D> reference);

// ATE of estimate[i] against reference[i] after fitRigid2D.
AteResult absoluteTrajectoryError(std::span<const Pose2D> estimate,
                                  std::span<const Pose2D> reference);

// Relative errors of all pairs (i < j) whose reference positions lie within max_distance:
// e = (ref_i^-1 ref_j)^-1 (est_i^-1 est_j); translation |e.xy|, rotation |e.theta| in degrees.
RelativeErrorResult relativeErrors(std::span<const Pose2D> estimate,
                                   std::span<const Pose2D> reference, double max_distance = 5.0);

// Pairs reference scans to raw scans with identical range readings, in time order: returns
// (raw index, reference index) pairs, each raw index larger than the previous one. Used to
// pair csail-corrected.log (corrected FLASER subset) with the raw mit-csail.clf scans.
std::vector<std::pair<std::size_t, std::size_t>> pairScansByRanges(
    std::span<const LaserScan> raw, std::span<const LaserScan> reference);

}  // namespace augmap
