#include "merge/remote_edits.h"

#include <cmath>
#include <string>

namespace augmap {

EditLayer editLayerFromRemoteGrid(const OccupancyGrid& u, double resolution,
                                  std::size_t max_cells) {
    const GridInfo& in = u.info();
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw EditError("remote edits: map resolution " + std::to_string(resolution) +
                        " is not positive");
    if (!std::isfinite(in.origin_x) || !std::isfinite(in.origin_y) || !(in.resolution > 0.0) ||
        !std::isfinite(in.resolution) || std::abs(in.origin_x) > 1e7 || std::abs(in.origin_y) > 1e7)
        throw EditError("remote edits: origin or resolution out of range");
    if (std::abs(in.resolution - resolution) <= 1e-9 * resolution) {
        EditLayer same = EditLayer::fromGrid(u);
        if (same.resolution() == resolution) return same;
        EditLayer snapped(resolution);
        for (const auto& [w, v] : same.cells()) snapped.set(w, v);
        return snapped;
    }
    // Validate every value first, so a bad grid changes nothing.
    EditLayer::fromGrid(u);
    const double scale = in.resolution / resolution;
    const double cells = static_cast<double>(in.width) * static_cast<double>(in.height) *
                         std::ceil(scale) * std::ceil(scale);
    if (cells > static_cast<double>(max_cells))
        throw EditError("remote edits: " + std::to_string(in.width) + " x " +
                        std::to_string(in.height) + " cells at " + std::to_string(in.resolution) +
                        " m would be more than " + std::to_string(max_cells) + " cells of the map");
    EditLayer layer(resolution);
    // Lattice cells whose centre lies inside the remote grid.
    const auto lo = [&](double world) {
        return static_cast<std::int64_t>(std::ceil(world / resolution - 0.5));
    };
    const std::int64_t x0 = lo(in.origin_x), y0 = lo(in.origin_y);
    const std::int64_t x1 = lo(in.origin_x + in.width * in.resolution);
    const std::int64_t y1 = lo(in.origin_y + in.height * in.resolution);
    const auto& d = u.data();
    for (std::int64_t wy = y0; wy < y1; ++wy) {
        const double cy = (static_cast<double>(wy) + 0.5) * resolution;
        const auto iy = static_cast<int>(std::floor((cy - in.origin_y) / in.resolution));
        if (iy < 0 || iy >= in.height) continue;
        for (std::int64_t wx = x0; wx < x1; ++wx) {
            const double cx = (static_cast<double>(wx) + 0.5) * resolution;
            const auto ix = static_cast<int>(std::floor((cx - in.origin_x) / in.resolution));
            if (ix < 0 || ix >= in.width) continue;
            const std::int8_t v = d[in.index({ix, iy})];
            if (v != kEditNone) layer.set({wx, wy}, v);
        }
    }
    return layer;
}

}  // namespace augmap
