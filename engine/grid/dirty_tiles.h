#pragma once

#include <vector>

#include "grid/grid_info.h"

namespace augmap {

// Which square tiles of a grid changed. Tiles are tile_size x tile_size cells from cell (0, 0).
class DirtyTiles {
public:
    DirtyTiles() = default;
    // An empty set for a grid of width x height cells. Throws std::invalid_argument for a side
    // outside 0..kMaxGridSide (even when the other is 0) or a tile size below 1.
    DirtyTiles(int width, int height, int tile_size);

    int tileSize() const { return m_tile; }
    int tilesX() const { return m_tx; }
    int tilesY() const { return m_ty; }
    // Marks the tile holding cell c (cells outside the grid are ignored).
    void markCell(CellIndex c);
    // Marks every tile touching rect r.
    void markRect(const CellRect& r);
    void markAll();
    void clear();
    bool isDirty(int tx, int ty) const { return m_bits[static_cast<std::size_t>(ty) * m_tx + tx]; }
    bool any() const;
    bool all() const;
    int count() const;
    // The cells covered by tile (tx, ty), clipped to the grid.
    CellRect tileRect(int tx, int ty) const;
    // Adds the marks of o (same geometry required; otherwise marks all).
    void unite(const DirtyTiles& o);

private:
    int m_w = 0, m_h = 0, m_tile = 256, m_tx = 0, m_ty = 0;
    std::vector<bool> m_bits;
};

}  // namespace augmap
