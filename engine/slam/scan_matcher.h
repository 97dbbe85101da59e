#pragma once

#include <vector>

#include "core/pose2d.h"
#include "core/sensor_types.h"
#include "slam/gmapping_params.h"
#include "slam/shared_tile_map.h"

namespace augmap {

// A scan reduced to what the filter needs, in the robot base frame, computed once per scan.
struct PreparedScan {
    double stamp = 0.0;
    double laser_x = 0.0, laser_y = 0.0;  // laser origin
    // Matching beams (usable hits, every lskip+1-th): end point and a point sqrt(2) cells short.
    std::vector<double> hit_x, hit_y, free_x, free_y;
    // Registration beams: end point (cropped at maxUrange) and whether it is an obstacle.
    std::vector<double> end_x, end_y;
    std::vector<std::uint8_t> end_hit;
    // Bounding box of the registration end points and the laser origin (robot frame).
    double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

// Builds the PreparedScan of `scan` under the filter parameters (maxRange, maxUrange, lskip,
// delta): beams at or beyond the max range and non-returns are dropped.
PreparedScan prepareScan(const LaserScan& scan, const GMappingParams& p);

// Score (sum of exp(-d^2 / sigma) over matched beams) and log likelihood of a pose.
struct MatchResult {
    double score = 0.0;
    double likelihood = 0.0;
};

// GMapping's scan matcher over a SharedTileMap: each beam end point is matched to the nearest
// occupied cell mean within a (2k+1)^2 window whose free-side neighbour is free.
class ScanMatcher {
public:
    explicit ScanMatcher(const GMappingParams& p);

    // Score and likelihood of `pose` on `map`.
    MatchResult evaluate(const SharedTileMap& map, const PreparedScan& s, const Pose2D& pose) const;
    // Score only / likelihood only (cheaper).
    double score(const SharedTileMap& map, const PreparedScan& s, const Pose2D& pose) const;
    double likelihood(const SharedTileMap& map, const PreparedScan& s, const Pose2D& pose) const;
    // Hill climbing from `init` with steps lstep/astep halved `iterations` times; returns the
    // best score and sets *best.
    double optimize(const SharedTileMap& map, const PreparedScan& s, const Pose2D& init,
                    Pose2D* best) const;
    // Integrates the scan at `pose`: cells along each beam are passed, end cells hit. The map
    // must cover scanTiles(s, pose) and be prepared for writing.
    void registerScan(SharedTileMap& map, const PreparedScan& s, const Pose2D& pose) const;
    // Tiles touched by registering `s` at `pose`.
    TileRect scanTiles(const PreparedScan& s, const Pose2D& pose) const;

private:
    template <bool kScore, bool kLikelihood>
    MatchResult evaluateImpl(const SharedTileMap& map, const PreparedScan& s,
                             const Pose2D& pose) const;

    double m_res, m_inv_res;
    int m_kernel;
    double m_sigma, m_lsigma, m_null_likelihood;
    double m_lstep, m_astep;
    int m_iterations;
};

}  // namespace augmap
