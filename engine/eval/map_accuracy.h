#pragma once

#include <cstddef>
#include <optional>

#include "core/pose2d.h"
#include "grid/occupancy_grid.h"

namespace augmap {

// How a map is scored against the ground truth (all distances in ground-truth cells).
struct AccuracyOptions {
    // A predicted occupied cell is right if a ground-truth occupied cell lies within this many
    // cells (8-neighbourhood, Chebyshev distance), and a ground-truth occupied cell is found if
    // a predicted occupied cell lies within it.
    int tolerance_cells = 1;
    // The seen area for recall: the map's known cells grown by this many cells, so that the
    // cells just behind a wall face the robot saw count, and an obstacle the LIDAR looked over
    // or under (a low table: its cells are known, mapped free) counts against recall.
    int seen_margin_cells = 1;
};

// Scores of a map against the ground truth on the ground truth's lattice.
//   precision      = true_positives / predicted_occupied (1 when nothing is predicted occupied)
//   recall         = gt_recalled / gt_occupied_seen (1 when no ground-truth obstacle was seen)
//   f1             = 2 p r / (p + r) (0 when both are 0)
//   free_agreement = free_both / free_either over the cells known in both maps (intersection
//                    over union of the free sets; 1 when neither has free cells): it falls both
//                    for free ground mapped occupied (ghosts, chairs) and for obstacles mapped
//                    free (low tables). Cells the ground truth leaves unknown are not counted.
struct MapAccuracy {
    double precision = 1.0;
    double recall = 1.0;
    double f1 = 1.0;
    double free_agreement = 1.0;
    std::size_t predicted_occupied = 0;  // map cells >= 60, anywhere (also outside the truth)
    std::size_t true_positives = 0;      // of those, with a ground-truth obstacle in tolerance
    std::size_t gt_occupied_seen = 0;    // ground-truth obstacles inside the seen area
    std::size_t gt_recalled = 0;         // of those, with a predicted obstacle in tolerance
    std::size_t free_both = 0;
    std::size_t free_either = 0;
    std::size_t seen_cells = 0;  // cells known in the map
};

// Scores `map` (a robot map G or a merged map M: >= 60 occupied, 0..59 free, -1 unknown; -100
// counts as free, so a shown map H with operator deletions works too, but H shows unknown
// cells as 0) against `ground_truth` (100 obstacle, 0 free, -1 unknown). `map_in_truth` is the
// pose of the map frame in the ground truth's frame; the map is resampled onto the ground
// truth's lattice (its resolution and origin, extended to cover both maps), so the two may
// differ in resolution and extent. Throws std::invalid_argument for an empty grid.
MapAccuracy computeMapAccuracy(const OccupancyGrid& map, const OccupancyGrid& ground_truth,
                               const Pose2D& map_in_truth = {}, const AccuracyOptions& opts = {});

// A simulated run's map_in_truth: mapFrameInWorld (sources/simulator_source.h).

}  // namespace augmap
