#include "grid/grid_info.h"

#include <algorithm>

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

bool GridInfo::sameGeometry(const GridInfo& o) const {
    const double tol = resolution * 1e-6;
    return width == o.width && height == o.height && std::abs(resolution - o.resolution) <= 1e-12 &&
           std::abs(origin_x - o.origin_x) <= tol && std::abs(origin_y - o.origin_y) <= tol;
}

}  // namespace augmap
