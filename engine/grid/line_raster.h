#pragma once

#include <vector>

#include "grid/grid_info.h"

namespace augmap {

// Cells on the segment from a to b (Bresenham, 8-connected), a included, b excluded.
void traceRay(CellIndex a, CellIndex b, std::vector<CellIndex>& out);

}  // namespace augmap
