#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace augmap {

// The largest width or height of any grid, even an empty one (a 0 x 2147483647 grid is refused).
inline constexpr int kMaxGridSide = 1 << 24;
// World-lattice cell indices (world coordinate / resolution) a grid may reach: every cell of a
// valid grid, and its origin, lie within +-kMaxWorldCells of the world origin, so that cell
// arithmetic never leaves int.
inline constexpr double kMaxWorldCells = 1 << 30;
// Resolutions a grid may have, metres per cell.
inline constexpr double kMinResolution = 1e-6;
inline constexpr double kMaxResolution = 1e6;

// The int nearest to v within int's range (NaN gives INT_MIN, outside every grid): a double ->
// int cast without undefined behaviour for values out of range.
inline int saturatingInt(double v) {
    if (!(v == v)) return std::numeric_limits<int>::min();
    if (v <= -2147483648.0) return std::numeric_limits<int>::min();
    if (v >= 2147483647.0) return std::numeric_limits<int>::max();
    return static_cast<int>(v);
}
// The same for std::int64_t.
inline std::int64_t saturatingInt64(double v) {
    if (!(v == v)) return std::numeric_limits<std::int64_t>::min();
    if (v <= -9.2e18) return std::numeric_limits<std::int64_t>::min();
    if (v >= 9.2e18) return std::numeric_limits<std::int64_t>::max();
    return static_cast<std::int64_t>(v);
}

// A cell index in one grid: x is the column (east), y is the row (north). Row 0 is the bottom.
struct CellIndex {
    int x = 0;
    int y = 0;
    friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

// A cell in the world lattice of a given resolution: (floor(x / res), floor(y / res)).
// Independent of any grid's origin, so edits keyed by it survive growth and origin shifts.
struct WorldCell {
    std::int64_t x = 0;
    std::int64_t y = 0;
    friend bool operator==(const WorldCell&, const WorldCell&) = default;
};

struct WorldCellHash {
    std::size_t operator()(const WorldCell& c) const noexcept {
        return std::hash<std::uint64_t>{}(static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ULL ^
                                          static_cast<std::uint64_t>(c.y));
    }
};

// A rectangle of cells [x0, x1) x [y0, y1).
struct CellRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    // Smallest rectangle holding both.
    CellRect united(const CellRect& o) const;
    CellRect intersected(const CellRect& o) const;
    bool contains(CellIndex c) const { return c.x >= x0 && c.x < x1 && c.y >= y0 && c.y < y1; }
    friend bool operator==(const CellRect&, const CellRect&) = default;
};

// The default map resolution, metres per cell (GMapping's delta, map_server's usual 5 cm): the
// one constant every default grid, edit layer, mapper and session starts from.
inline constexpr double kDefaultResolution = 0.05;

// Geometry of a grid: the single place for world <-> cell conversion.
// origin is the world position of the lower-left corner of cell (0, 0); no rotation.
struct GridInfo {
    double resolution = kDefaultResolution;  // metres per cell
    double origin_x = 0.0;
    double origin_y = 0.0;
    int width = 0;
    int height = 0;

    std::size_t cellCount() const { return static_cast<std::size_t>(width) * height; }
    bool contains(CellIndex c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
    // Row-major index, row 0 at the bottom (ROS nav_msgs/OccupancyGrid order).
    std::size_t index(CellIndex c) const { return static_cast<std::size_t>(c.y) * width + c.x; }
    CellIndex cellAt(std::size_t index) const {
        return {static_cast<int>(index % width), static_cast<int>(index / width)};
    }
    // The cell holding world point (x, y); may lie outside the grid. Points beyond int's range
    // of cells (or NaN) give a saturated index, which no grid contains.
    CellIndex worldToCell(double x, double y) const {
        return {saturatingInt(std::floor((x - origin_x) / resolution)),
                saturatingInt(std::floor((y - origin_y) / resolution))};
    }
    // World coordinates of a cell's centre.
    double cellCenterX(int cx) const { return origin_x + (cx + 0.5) * resolution; }
    double cellCenterY(int cy) const { return origin_y + (cy + 0.5) * resolution; }
    // The world-lattice cell that this grid cell's centre falls in.
    WorldCell toWorldCell(CellIndex c) const {
        return {saturatingInt64(std::floor(cellCenterX(c.x) / resolution)),
                saturatingInt64(std::floor(cellCenterY(c.y) / resolution))};
    }
    // The grid cell whose centre lies in world-lattice cell w (may be outside the grid).
    CellIndex fromWorldCell(const WorldCell& w) const {
        return worldToCell((static_cast<double>(w.x) + 0.5) * resolution,
                           (static_cast<double>(w.y) + 0.5) * resolution);
    }
    CellRect bounds() const { return {0, 0, width, height}; }
    double maxX() const { return origin_x + width * resolution; }
    double maxY() const { return origin_y + height * resolution; }
    // Why this geometry is unusable ("" when it is fine): a resolution outside
    // kMinResolution..kMaxResolution or not finite, a negative side or one above kMaxGridSide, a
    // non-finite origin, or cells beyond +-kMaxWorldCells of the world origin.
    std::string geometryError() const;
    // Same resolution, origin and size (origin compared to a millionth of a cell).
    bool sameGeometry(const GridInfo& o) const;
};

}  // namespace augmap
