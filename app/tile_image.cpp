#include "tile_image.h"

namespace augmap {

namespace {

// Calls f(cell) for every cell of `layer` inside rect: by visiting each entry when the layer is
// small, by looking up each cell when it is larger than the rectangle.
template <class F>
void forEachCellIn(const EditLayer& layer, const GridInfo& info, const CellRect& rect, F f) {
    const std::size_t cells = static_cast<std::size_t>(rect.width()) * rect.height();
    if (layer.size() < cells) {
        for (const auto& [w, u] : layer.cells()) {
            const CellIndex c = info.fromWorldCell(w);
            if (rect.contains(c)) f(c, u);
        }
    } else {
        for (int y = rect.y0; y < rect.y1; ++y)
            for (int x = rect.x0; x < rect.x1; ++x)
                if (const int u = layer.get(info.toWorldCell({x, y}))) f(CellIndex{x, y}, u);
    }
}

}  // namespace

QImage renderTile(const OccupancyGrid& robot, const OccupancyGrid& merged, const EditLayer* edits,
                  const CellRect& rect, const EditLayer* keepout, TileMode mode) {
    QImage img(rect.width(), rect.height(), QImage::Format_ARGB32_Premultiplied);
    const GridInfo& info = robot.info();
    const auto& g = robot.data();
    const auto& h = merged.data();
    for (int y = rect.y0; y < rect.y1; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - y));
        const std::size_t row = info.index({rect.x0, y});
        for (int x = 0; x < rect.width(); ++x)
            line[x] = modeColour(mode, g[row + x], h[row + x], 0);
    }
    auto pixel = [&](CellIndex c) -> QRgb& {
        return reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - c.y))[c.x - rect.x0];
    };
    if (mode == TileMode::Robot) return img;  // the robot's own map: no edits, no zones
    if (edits && !edits->empty())
        forEachCellIn(*edits, info, rect, [&](CellIndex c, int u) {
            const std::size_t i = info.index(c);
            pixel(c) = modeColour(mode, g[i], h[i], u);
        });
    if (keepout && !keepout->empty())
        forEachCellIn(*keepout, info, rect,
                      [&](CellIndex c, int) { pixel(c) = keepoutTint(pixel(c)); });
    return img;
}

}  // namespace augmap
