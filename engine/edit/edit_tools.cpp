#include "edit/edit_tools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "grid/line_raster.h"

namespace augmap {

namespace {

struct CellHash {
    std::size_t operator()(const CellIndex& c) const noexcept {
        return WorldCellHash{}(WorldCell{c.x, c.y});
    }
};

// Appends cells not seen before, keeping the first-seen order.
class CellSet {
public:
    void add(CellIndex c) {
        if (m_seen.insert(c).second) m_cells.push_back(c);
    }
    std::vector<CellIndex> take() { return std::move(m_cells); }

private:
    std::unordered_set<CellIndex, CellHash> m_seen;
    std::vector<CellIndex> m_cells;
};

void checkLayer(const GridInfo& info, const EditLayer& current) {
    if (std::abs(info.resolution - current.resolution()) > 1e-12)
        throw EditError("edit layer resolution differs from the map's");
}

void checkValue(int value) {
    if (!isValidEdit(value))
        throw EditError("edit value " + std::to_string(value) + " is not one of " +
                        std::string(kEditValuesText));
}

// Range of cell columns whose centres lie in [lo, hi] (lo <= hi) on one axis.
std::pair<int, int> centreRange(double lo, double hi, double origin, double res) {
    int a = saturatingInt(std::ceil((lo - origin) / res - 0.5));
    int b = saturatingInt(std::floor((hi - origin) / res - 0.5));
    if (a > b) a = b = saturatingInt(std::floor((0.5 * (lo + hi) - origin) / res));
    return {a, b};
}

// The cells a tool may touch: the grid and kEditMargin around it (where the map may grow), as an
// inclusive cell range per axis. Shapes are clipped to it, so that a rectangle of +-2000 m lists
// the map's cells, not 6 billion.
struct ToolBounds {
    int x0, y0, x1, y1;
    bool contains(CellIndex c) const { return c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1; }
};

ToolBounds toolBounds(const GridInfo& info) {
    const int m = saturatingInt(std::ceil(kEditMargin / info.resolution));
    const auto grow = [](int v, int by) {
        return saturatingInt(static_cast<double>(v) + static_cast<double>(by));
    };
    return {-m, -m, grow(info.width - 1, m), grow(info.height - 1, m)};
}

// The part of the inclusive range [a, b] inside [lo, hi]; false when none.
bool clipRange(std::pair<int, int>& r, int lo, int hi) {
    r.first = std::max(r.first, lo);
    r.second = std::min(r.second, hi);
    return r.first <= r.second;
}

// Clips the segment a-b to the world rectangle [x0, x1] x [y0, y1] (Liang-Barsky); false when
// it misses the rectangle.
bool clipSegment(WorldPoint& a, WorldPoint& b, double x0, double y0, double x1, double y1) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    double t0 = 0.0, t1 = 1.0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const WorldPoint a0 = a;
    a = {a0.x + t0 * dx, a0.y + t0 * dy};
    b = {a0.x + t1 * dx, a0.y + t1 * dy};
    return true;
}

// Distance from p to the segment a-b across it, or infinity beyond its ends (flat caps).
double acrossDistance(double px, double py, WorldPoint a, WorldPoint b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    if (len2 <= 0.0) return std::hypot(px - a.x, py - a.y);
    const double t = ((px - a.x) * dx + (py - a.y) * dy) / len2;
    constexpr double kSlack = 1e-9;  // points on the caps count as inside
    if (t < -kSlack || t > 1.0 + kSlack) return std::numeric_limits<double>::infinity();
    return std::abs((px - a.x) * dy - (py - a.y) * dx) / std::sqrt(len2);
}

bool insidePolygon(double px, double py, std::span<const WorldPoint> poly) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const WorldPoint& a = poly[i];
        const WorldPoint& b = poly[j];
        if ((a.y > py) != (b.y > py) && px < (b.x - a.x) * (py - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
}

// The app's single-tile tools. Add: 100 on a cell G does not hold occupied; on one it does, my
// deletion is dropped. Delete: -100 on a cell G holds occupied; on any other, my addition is
// dropped.
std::vector<EditChange> tileChanges(GridView robot, WorldPoint at, const EditLayer& current,
                                    bool add) {
    const GridInfo& info = robot.info();
    checkLayer(info, current);
    const CellIndex c = info.worldToCell(at.x, at.y);
    if (!info.contains(c)) return {};
    const WorldCell w = info.toWorldCell(c);
    const std::int8_t u = current.get(w);
    const bool occupied = robot.at(c) >= kOccupiedThreshold;
    std::int8_t want = u;
    if (add)
        want = occupied ? (u == kEditFree ? kEditNone : u) : kEditOccupied;
    else
        want = occupied ? kEditFree : (u == kEditOccupied ? kEditNone : u);
    if (want == u) return {};
    return {{w, want}};
}

}  // namespace

std::vector<CellIndex> cellsInDisc(const GridInfo& info, WorldPoint center, double radius) {
    CellSet out;
    const ToolBounds box = toolBounds(info);
    const CellIndex at = info.worldToCell(center.x, center.y);
    if (box.contains(at)) out.add(at);
    const double r = std::max(0.0, radius);
    auto xs = centreRange(center.x - r, center.x + r, info.origin_x, info.resolution);
    auto ys = centreRange(center.y - r, center.y + r, info.origin_y, info.resolution);
    if (!clipRange(xs, box.x0, box.x1) || !clipRange(ys, box.y0, box.y1)) return out.take();
    const auto [x0, x1] = xs;
    const auto [y0, y1] = ys;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (std::hypot(info.cellCenterX(x) - center.x, info.cellCenterY(y) - center.y) <= r)
                out.add({x, y});
    return out.take();
}

std::vector<CellIndex> cellsOnLine(const GridInfo& info, WorldPoint a, WorldPoint b, double width) {
    CellSet out;
    const ToolBounds box = toolBounds(info);
    const double h = std::max(0.0, width) / 2.0;
    // The raster only over the part of the segment near the tool bounds (a cell beyond them
    // is never listed, so the raster's length is bounded by the map's).
    const double res = info.resolution;
    WorldPoint ra = a, rb = b;
    if (clipSegment(ra, rb, info.origin_x + (box.x0 - 1) * res, info.origin_y + (box.y0 - 1) * res,
                    info.origin_x + (box.x1 + 2.0) * res, info.origin_y + (box.y1 + 2.0) * res)) {
        const CellIndex ca = info.worldToCell(ra.x, ra.y);
        const CellIndex cb = info.worldToCell(rb.x, rb.y);
        std::vector<CellIndex> ray;
        traceRay(ca, cb, ray);
        for (const CellIndex& c : ray)
            if (box.contains(c)) out.add(c);
        if (box.contains(cb)) out.add(cb);
    }
    auto xs =
        centreRange(std::min(a.x, b.x) - h, std::max(a.x, b.x) + h, info.origin_x, info.resolution);
    auto ys =
        centreRange(std::min(a.y, b.y) - h, std::max(a.y, b.y) + h, info.origin_y, info.resolution);
    if (!clipRange(xs, box.x0, box.x1) || !clipRange(ys, box.y0, box.y1)) return out.take();
    const auto [x0, x1] = xs;
    const auto [y0, y1] = ys;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (acrossDistance(info.cellCenterX(x), info.cellCenterY(y), a, b) <= h)
                out.add({x, y});
    return out.take();
}

std::vector<CellIndex> cellsInRect(const GridInfo& info, WorldPoint corner0, WorldPoint corner1,
                                   bool filled) {
    // The whole rectangle decides where its border is; only its part inside the tool bounds is
    // listed (an outline's sides are walked, not its area).
    const auto [x0, x1] =
        centreRange(std::min(corner0.x, corner1.x), std::max(corner0.x, corner1.x), info.origin_x,
                    info.resolution);
    const auto [y0, y1] =
        centreRange(std::min(corner0.y, corner1.y), std::max(corner0.y, corner1.y), info.origin_y,
                    info.resolution);
    const ToolBounds box = toolBounds(info);
    std::pair<int, int> xs{x0, x1}, ys{y0, y1};
    std::vector<CellIndex> out;
    if (!clipRange(xs, box.x0, box.x1) || !clipRange(ys, box.y0, box.y1)) return out;
    for (int y = ys.first; y <= ys.second; ++y) {
        if (filled || y == y0 || y == y1) {
            for (int x = xs.first; x <= xs.second; ++x) out.push_back({x, y});
            continue;
        }
        if (x0 >= xs.first) out.push_back({x0, y});
        if (x1 <= xs.second && x1 != x0) out.push_back({x1, y});
    }
    return out;
}

std::vector<CellIndex> cellsInPolygon(const GridInfo& info, std::span<const WorldPoint> polygon) {
    CellSet out;
    const ToolBounds box = toolBounds(info);
    if (polygon.size() >= 3) {
        double lx = polygon[0].x, hx = lx, ly = polygon[0].y, hy = ly;
        for (const WorldPoint& p : polygon) {
            lx = std::min(lx, p.x);
            hx = std::max(hx, p.x);
            ly = std::min(ly, p.y);
            hy = std::max(hy, p.y);
        }
        auto xs = centreRange(lx, hx, info.origin_x, info.resolution);
        auto ys = centreRange(ly, hy, info.origin_y, info.resolution);
        if (clipRange(xs, box.x0, box.x1) && clipRange(ys, box.y0, box.y1))
            for (int y = ys.first; y <= ys.second; ++y)
                for (int x = xs.first; x <= xs.second; ++x)
                    if (insidePolygon(info.cellCenterX(x), info.cellCenterY(y), polygon))
                        out.add({x, y});
    }
    std::vector<CellIndex> cells = out.take();
    if (cells.empty())  // smaller than a cell: the cells holding its vertices
        for (const WorldPoint& p : polygon) {
            const CellIndex c = info.worldToCell(p.x, p.y);
            if (box.contains(c) && std::find(cells.begin(), cells.end(), c) == cells.end())
                cells.push_back(c);
        }
    return cells;
}

std::vector<EditChange> paintChanges(const GridInfo& info, std::span<const CellIndex> cells,
                                     int value, const EditLayer& current) {
    checkValue(value);
    checkLayer(info, current);
    std::vector<EditChange> out;
    std::unordered_set<WorldCell, WorldCellHash> done;
    for (const CellIndex& c : cells) {
        const WorldCell w = info.toWorldCell(c);
        if (!done.insert(w).second || current.get(w) == value) continue;
        out.push_back({w, static_cast<std::int8_t>(value)});
    }
    return out;
}

std::vector<EditChange> brushChanges(const GridInfo& info, WorldPoint center, double radius,
                                     int value, const EditLayer& current) {
    return paintChanges(info, cellsInDisc(info, center, radius), value, current);
}

std::vector<EditChange> lineChanges(const GridInfo& info, WorldPoint p0, WorldPoint p1,
                                    double width, int value, const EditLayer& current) {
    return paintChanges(info, cellsOnLine(info, p0, p1, width), value, current);
}

std::vector<EditChange> rectangleChanges(const GridInfo& info, WorldPoint corner0,
                                         WorldPoint corner1, int value, bool filled,
                                         const EditLayer& current) {
    return paintChanges(info, cellsInRect(info, corner0, corner1, filled), value, current);
}

std::vector<EditChange> eraseChanges(GridView robot, std::span<const CellIndex> cells,
                                     const EditLayer& current) {
    const GridInfo& info = robot.info();
    checkLayer(info, current);
    std::vector<EditChange> out;
    std::unordered_set<WorldCell, WorldCellHash> done;
    for (const CellIndex& c : cells) {
        const WorldCell w = info.toWorldCell(c);
        if (!done.insert(w).second) continue;
        const bool occupied = robot.valueOr(c) >= kOccupiedThreshold;
        const std::int8_t u = current.get(w);
        if (occupied && u != kEditFree)
            out.push_back({w, kEditFree});
        else if (!occupied && u == kEditOccupied)
            out.push_back({w, kEditNone});
    }
    return out;
}

std::vector<EditChange> erasePolygonChanges(GridView robot, std::span<const WorldPoint> polygon,
                                            const EditLayer& current) {
    return eraseChanges(robot, cellsInPolygon(robot.info(), polygon), current);
}

std::vector<EditChange> eraseRectChanges(GridView robot, WorldPoint corner0, WorldPoint corner1,
                                         const EditLayer& current) {
    return eraseChanges(robot, cellsInRect(robot.info(), corner0, corner1), current);
}

std::vector<EditChange> revertPolygonChanges(const GridInfo& info,
                                             std::span<const WorldPoint> polygon,
                                             const EditLayer& current) {
    return paintChanges(info, cellsInPolygon(info, polygon), kEditNone, current);
}

std::vector<EditChange> revertRectChanges(const GridInfo& info, WorldPoint corner0,
                                          WorldPoint corner1, const EditLayer& current) {
    return paintChanges(info, cellsInRect(info, corner0, corner1), kEditNone, current);
}

std::vector<EditChange> revertBrushChanges(const GridInfo& info, WorldPoint center, double radius,
                                           const EditLayer& current) {
    return paintChanges(info, cellsInDisc(info, center, radius), kEditNone, current);
}

std::vector<EditChange> tileAddChanges(GridView robot, WorldPoint at, const EditLayer& current) {
    return tileChanges(robot, at, current, true);
}

std::vector<EditChange> tileDeleteChanges(GridView robot, WorldPoint at, const EditLayer& current) {
    return tileChanges(robot, at, current, false);
}

std::vector<EditChange> undoChanges(std::span<const EditChange> changes, const EditLayer& before) {
    std::vector<EditChange> out;
    std::unordered_set<WorldCell, WorldCellHash> done;
    for (const EditChange& c : changes)
        if (done.insert(c.cell).second) out.push_back({c.cell, before.get(c.cell)});
    return out;
}

}  // namespace augmap
