#pragma once

#include <span>

#include "core/pose2d.h"
#include "slam/graph/likelihood_field.h"

namespace augmap {

// Search window of a correlative match around an initial pose.
struct MatchWindow {
    double xy = 0.4;      // translation half-width, metres
    double theta = 0.25;  // rotation half-width, radians
    // Prior towards the initial pose: the score is multiplied by
    // exp(-(translation_cost |t|^2 + rotation_cost theta^2)) of the offset, so that along a bare
    // corridor (every offset scores alike) the prediction wins, not the window's edge.
    double translation_cost = 0.0;  // per square metre
    double rotation_cost = 0.0;     // per square radian
};

struct CorrelativeResult {
    bool found = false;  // a pose scoring at least the minimum score was found
    Pose2D pose;         // best pose (map frame), refined below the cell size
    double score = 0.0;  // mean field value at the scan points (0..1) times the prior factor
};

// Correlative scan matching after Olson (2009), multi-resolution by branch and bound over the
// field's max levels (as Cartographer's fast matcher): every rotation step and cell offset in
// the window is covered exactly, whole blocks of offsets are discarded by their upper bound.
// `points` are in the robot frame; the field must have levels built (buildLevels) for windows
// wider than one cell. The discrete optimum is refined by hill climbing on the interpolated
// field. Deterministic.
CorrelativeResult matchCorrelative(const LikelihoodField& field, std::span<const Point2> points,
                                   const Pose2D& init, const MatchWindow& window, double min_score);

// Mean interpolated field value of `points` (robot frame) at `pose`.
double scoreAt(const LikelihoodField& field, std::span<const Point2> points, const Pose2D& pose);

// Curvature of the score at `pose` over translation (world frame): minus the Hessian of
// scoreAt in x and y by central differences of step `h`, as {xx, xy, yy}. Large along
// directions the scan pins down, near zero along a bare corridor.
struct Curvature {
    double xx = 0.0, xy = 0.0, yy = 0.0;
};
Curvature translationCurvature(const LikelihoodField& field, std::span<const Point2> points,
                               const Pose2D& pose, double h);

// Levels a window of half-width `xy` needs on a field of `resolution` (at most 8).
int levelsFor(double xy, double resolution);

}  // namespace augmap
