#include "grid/grid_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace augmap {

CellRect CellRect::united(const CellRect& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

CellRect CellRect::intersected(const CellRect& o) const {
    CellRect r{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
    if (r.empty()) return {};
    return r;
}

namespace {
std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}  // namespace

std::string GridInfo::geometryError() const {
    if (!std::isfinite(resolution) || resolution < kMinResolution || resolution > kMaxResolution)
        return "resolution " + num(resolution) + " is outside " + num(kMinResolution) + ".." +
               num(kMaxResolution) + " m";
    if (width < 0 || height < 0 || width > kMaxGridSide || height > kMaxGridSide)
        return "size " + std::to_string(width) + " x " + std::to_string(height) +
               " is outside 0.." + std::to_string(kMaxGridSide) + " per side";
    if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) return "origin is not finite";
    const double cx = origin_x / resolution, cy = origin_y / resolution;
    if (std::abs(cx) + width > kMaxWorldCells || std::abs(cy) + height > kMaxWorldCells)
        return "origin (" + num(origin_x) + ", " + num(origin_y) + ") is more than " +
               num(kMaxWorldCells) + " cells from the world origin at resolution " +
               num(resolution);
    return {};
}

bool GridInfo::sameGeometry(const GridInfo& o) const {
    const double tol = resolution * 1e-6;
    return width == o.width && height == o.height && std::abs(resolution - o.resolution) <= 1e-12 &&
           std::abs(origin_x - o.origin_x) <= tol && std::abs(origin_y - o.origin_y) <= tol;
}

}  // namespace augmap
