#pragma once

#include <cstdint>
#include <vector>

#include "grid/dirty_tiles.h"
#include "grid/grid_info.h"

namespace augmap {

// ROS occupancy semantics: -1 unknown, 0..100 probability of occupancy in percent.
inline constexpr std::int8_t kUnknown = -1;
inline constexpr std::int8_t kOccupiedThreshold = 60;  // occupied iff value >= 60
inline constexpr int kDefaultTileSize = 256;

// An int8 occupancy grid (nav_msgs/OccupancyGrid layout: row-major, row 0 at the bottom)
// that remembers which tiles changed since the last clearDirty().
class OccupancyGrid {
public:
    OccupancyGrid() = default;
    // A grid of the given geometry filled with `fill`; all tiles dirty.
    explicit OccupancyGrid(const GridInfo& info, std::int8_t fill = kUnknown,
                           int tile_size = kDefaultTileSize);

    const GridInfo& info() const { return m_info; }
    int width() const { return m_info.width; }
    int height() const { return m_info.height; }
    bool empty() const { return m_data.empty(); }

    std::int8_t at(CellIndex c) const { return m_data[m_info.index(c)]; }
    std::int8_t at(int x, int y) const { return at(CellIndex{x, y}); }
    // Sets a cell and marks its tile dirty when the value changes.
    void set(CellIndex c, std::int8_t v);
    void set(int x, int y, std::int8_t v) { set(CellIndex{x, y}, v); }
    // Value at a world point, or kUnknown outside the grid.
    std::int8_t valueAtWorld(double x, double y) const;

    const std::vector<std::int8_t>& data() const { return m_data; }
    // Direct write access; the caller marks what it changed (or calls markAllDirty()).
    std::vector<std::int8_t>& mutableData() { return m_data; }

    const DirtyTiles& dirty() const { return m_dirty; }
    void markDirty(const CellRect& r) { m_dirty.markRect(r); }
    void markAllDirty() { m_dirty.markAll(); }
    void clearDirty() { m_dirty.clear(); }

    // A copy of this grid re-embedded into `info` (same resolution): cells keep their world
    // position, cells outside the old extent get `fill`.
    OccupancyGrid reembedded(const GridInfo& info, std::int8_t fill = kUnknown) const;

    friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
        return a.m_info.sameGeometry(b.m_info) && a.m_data == b.m_data;
    }

private:
    GridInfo m_info;
    std::vector<std::int8_t> m_data;
    DirtyTiles m_dirty;
};

}  // namespace augmap
