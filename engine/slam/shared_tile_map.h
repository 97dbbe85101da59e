#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "grid/grid_info.h"

namespace augmap {

// One cell of a particle's map (GMapping's PointAccumulator): how often a beam ended here (n),
// how often a beam passed or ended here (visits), and the mean end point, as an offset from
// the cell centre in metres.
struct MapCell {
    float mx = 0.0f, my = 0.0f;
    std::uint16_t n = 0, visits = 0;

    bool known() const { return visits > 0; }
    // n / visits > t, the occupied test of the scan matcher (t = 0.1).
    bool fullerThan(double t) const { return visits > 0 && n > t * visits; }
    double fullness() const { return visits > 0 ? static_cast<double>(n) / visits : -1.0; }
    // The scan matcher's tests (GMapping's fullness threshold 0.1): an occupied candidate
    // (n / visits > 0.1), and a free-side cell (unknown or n / visits < 0.1).
    bool matchable() const { return 10 * static_cast<int>(n) > static_cast<int>(visits); }
    bool freeForMatch() const {
        return 10 * static_cast<int>(n) < static_cast<int>(visits) || visits == 0;
    }
    // A beam ended in this cell at offset (ox, oy) from its centre.
    void hit(float ox, float oy) {
        saturate();
        ++visits;
        ++n;
        const float inv = 1.0f / static_cast<float>(n);
        mx += (ox - mx) * inv;
        my += (oy - my) * inv;
    }
    // A beam passed through this cell.
    void pass() {
        saturate();
        ++visits;
    }

private:
    void saturate() {
        if (visits == 0xFFFF) {  // halve both counts, keeping the ratio
            visits = static_cast<std::uint16_t>(visits / 2);
            n = static_cast<std::uint16_t>(n / 2);
        }
    }
};

inline constexpr int kMapTileBits = 5;
inline constexpr int kMapTileSize = 1 << kMapTileBits;  // 32 x 32 cells per tile
inline constexpr int kMapTileMask = kMapTileSize - 1;

struct MapTile {
    std::array<MapCell, kMapTileSize * kMapTileSize> cells{};
};

// A rectangle of tiles [x0, x1) x [y0, y1) in the world tile lattice (tile t holds world
// cells t * 32 .. t * 32 + 31).
struct TileRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool contains(int tx, int ty) const { return tx >= x0 && tx < x1 && ty >= y0 && ty < y1; }
    TileRect united(const TileRect& o) const;
    friend bool operator==(const TileRect&, const TileRect&) = default;
};

// A particle's map: a grid of copy-on-write tiles over the world cell lattice
// (cell (cx, cy) covers [cx * res, (cx + 1) * res) x [cy * res, (cy + 1) * res)). Copying a map
// copies tile pointers only; a tile is cloned the first time a shared copy is written. Unknown
// tiles are null. The extent only grows; cells keep their world positions.
class SharedTileMap {
public:
    SharedTileMap() = default;
    // An empty (all unknown) map of the given resolution covering `extent`.
    SharedTileMap(double resolution, const TileRect& extent);

    double resolution() const { return m_res; }
    const TileRect& extent() const { return m_extent; }

    // The cell at world lattice cell (cx, cy), or nullptr if it is unknown (no tile / outside).
    const MapCell* cell(int cx, int cy) const {
        const int tx = (cx >> kMapTileBits) - m_extent.x0;
        const int ty = (cy >> kMapTileBits) - m_extent.y0;
        if (static_cast<unsigned>(tx) >= static_cast<unsigned>(m_tiles_x) ||
            static_cast<unsigned>(ty) >= static_cast<unsigned>(m_tiles_y))
            return nullptr;
        const MapTile* t = m_tiles[static_cast<std::size_t>(ty) * m_tiles_x + tx].get();
        return t ? &t->cells[((cy & kMapTileMask) << kMapTileBits) | (cx & kMapTileMask)] : nullptr;
    }

    // The tile at world tile (tx, ty), or nullptr (unknown or outside).
    const MapTile* tileAt(int tx, int ty) const {
        if (!m_extent.contains(tx, ty)) return nullptr;
        return m_tiles[slot(tx, ty)].get();
    }
    // Slot of world tile (tx, ty) in tiles(); the tile must be inside the extent.
    std::size_t slot(int tx, int ty) const {
        return static_cast<std::size_t>(ty - m_extent.y0) * m_tiles_x +
               static_cast<std::size_t>(tx - m_extent.x0);
    }

    // Grows the extent to hold `r` (tile pointers move, cells keep their world positions).
    void growTo(const TileRect& r);

    // Marks which tiles this map alone owns. Call it single-threaded after the last copy of any
    // map sharing tiles with this one and before writable(); afterwards maps that were copies
    // of each other can be written from different threads without data races.
    void prepareWrite();
    // A cell to write (its tile allocated or cloned on first write). Requires prepareWrite() and
    // the cell inside the extent.
    MapCell& writable(int cx, int cy);

    // Number of allocated tiles, and the tile pointers (to count sharing; never write through
    // a tile that another map may hold).
    std::size_t tileCount() const;
    const std::vector<std::shared_ptr<MapTile>>& tiles() const { return m_tiles; }
    // Replaces the tile at extent-relative slot `i` (used to apply one edit to shared tiles).
    void replaceTile(std::size_t i, std::shared_ptr<MapTile> t);
    // The tiles that hold anything.
    TileRect usedExtent() const;

private:
    double m_res = kDefaultResolution;
    TileRect m_extent;
    int m_tiles_x = 0, m_tiles_y = 0;
    std::vector<std::shared_ptr<MapTile>> m_tiles;
    std::vector<std::uint8_t> m_owned;  // per tile: this map is the only holder (prepareWrite)
};

// The tile holding world lattice cell (cx, cy).
inline int tileOf(int c) {
    return c >> kMapTileBits;
}

}  // namespace augmap
