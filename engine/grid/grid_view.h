#pragma once

#include <cstdint>

#include "grid/occupancy_grid.h"
#include "grid/tiled_grid.h"

namespace augmap {

// Read access to the cells of either grid type (one array or shared tiles), for code that only
// looks cells up. Refers to the grid, which must outlive the view; cheap to pass by value.
class GridView {
public:
    GridView(const OccupancyGrid& g) : m_info(&g.info()), m_flat(&g) {}  // NOLINT: implicit
    GridView(const TiledGrid& g) : m_info(&g.info()), m_tiled(&g) {}     // NOLINT: implicit

    const GridInfo& info() const { return *m_info; }
    std::int8_t at(CellIndex c) const { return m_flat ? m_flat->at(c) : m_tiled->at(c); }
    // The cell's value, or kUnknown outside the grid.
    std::int8_t valueOr(CellIndex c) const { return m_info->contains(c) ? at(c) : kUnknown; }

private:
    const GridInfo* m_info;
    const OccupancyGrid* m_flat = nullptr;
    const TiledGrid* m_tiled = nullptr;
};

}  // namespace augmap
