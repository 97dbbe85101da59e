#pragma once

#include "grid/occupancy_grid.h"
#include "merge/edit_layer.h"

namespace augmap {

// The edit layer of a paper-style U received from a remote UI (0 none, 100 forced occupied,
// -100 forced free), in any geometry, placed in the world through its own origin and resolution
// and laid onto the world lattice of `resolution` (the robot map's): a lattice cell takes the
// value of the U cell under its centre. Throws EditError naming the first bad value, or when the
// resampled layer would exceed `max_cells` cells.
EditLayer editLayerFromRemoteGrid(const OccupancyGrid& u, double resolution,
                                  std::size_t max_cells = 64'000'000);

}  // namespace augmap
