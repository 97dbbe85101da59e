#pragma once

#include <Eigen/Core>
#include <optional>

#include "grid/occupancy_grid.h"
#include "sim/world.h"

namespace augmap {

struct GroundTruthOptions {
    double robot_height = 0.8;  // obstacles whose z_min lies below this block the robot
    double margin = 0.5;        // m of unknown border around the world
    // When set, only free space connected to this point counts as free (the rest unknown).
    std::optional<Eigen::Vector2d> reachable_from;
};

// The map a navigation stack should hold for `world`: 100 where a fixed obstacle blocks the
// robot (walls, glass, tables at any height below the robot's, never movable furniture),
// 0 for the free interior of the building, -1 outside it. The grid is aligned to the world
// lattice of `resolution` and covers the world's bounds plus the margin.
OccupancyGrid groundTruthMap(const World& world, double resolution,
                             const GroundTruthOptions& options = {});

}  // namespace augmap
