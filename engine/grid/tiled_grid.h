#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "grid/dirty_tiles.h"
#include "grid/occupancy_grid.h"

namespace augmap {

// An immutable occupancy grid held as square tiles that snapshots share. A snapshot made with
// the previous one at hand owns only the tiles whose cells changed and points at the others, so
// when little changed it costs little and carries little: this is what the mapper thread hands
// to the UI at every publication. Which tiles changed between two snapshots is a pointer
// comparison, whatever lies between them.
class TiledGrid {
public:
    TiledGrid() = default;
    // A snapshot of `grid` in tiles of tile_size cells. Tiles whose cells equal those of
    // `previous` (same geometry and tile size) are shared with it, not copied.
    explicit TiledGrid(const OccupancyGrid& grid, const TiledGrid* previous = nullptr,
                       int tile_size = kDefaultTileSize);

    const GridInfo& info() const { return m_info; }
    int width() const { return m_info.width; }
    int height() const { return m_info.height; }
    bool empty() const { return m_tiles.empty(); }
    int tileSize() const { return m_tile; }
    int tilesX() const { return m_tx; }
    int tilesY() const { return m_ty; }

    std::int8_t at(CellIndex c) const {
        const int tx = c.x / m_tile, ty = c.y / m_tile;
        const int w = tileWidth(tx);
        return (
            *m_tiles[static_cast<std::size_t>(ty) * m_tx +
                     tx])[static_cast<std::size_t>(c.y - ty * m_tile) * w + (c.x - tx * m_tile)];
    }
    std::int8_t at(int x, int y) const { return at(CellIndex{x, y}); }
    // Value at a world point, or kUnknown outside the grid.
    std::int8_t valueAtWorld(double x, double y) const;

    // The cells covered by tile (tx, ty), clipped to the grid.
    CellRect tileRect(int tx, int ty) const;
    // The cells of tile (tx, ty), row by row from its bottom row, tileRect(tx, ty).width() each.
    std::span<const std::int8_t> tile(int tx, int ty) const {
        return *m_tiles[static_cast<std::size_t>(ty) * m_tx + tx];
    }
    // The tiles that are not shared with `before`: all of them when `before` is null or has
    // another geometry or tile size, none when it is this snapshot.
    DirtyTiles changedSince(const TiledGrid* before) const;
    // Bytes of cells held by this snapshot and not shared with `before`.
    std::size_t bytesNotIn(const TiledGrid* before) const;

    // The whole grid as one array (for exports, merging and scoring).
    OccupancyGrid toGrid() const;

private:
    bool sameLayout(const TiledGrid& o) const {
        return m_tile == o.m_tile && m_info.sameGeometry(o.m_info);
    }
    int tileWidth(int tx) const { return tx + 1 < m_tx ? m_tile : m_info.width - tx * m_tile; }

    GridInfo m_info;
    int m_tile = kDefaultTileSize, m_tx = 0, m_ty = 0;
    std::vector<std::shared_ptr<const std::vector<std::int8_t>>> m_tiles;
};

}  // namespace augmap
