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

QImage renderTile(const TiledGrid& robot, const TiledGrid& merged, const EditLayer* edits,
                  const CellRect& rect, const EditLayer* keepout, TileMode mode) {
    QImage img(rect.width(), rect.height(), QImage::Format_ARGB32_Premultiplied);
    const GridInfo& info = robot.info();
    for (int y = rect.y0; y < rect.y1; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - y));
        for (int x = rect.x0; x < rect.x1; ++x)
            line[x - rect.x0] = modeColour(mode, robot.at(x, y), merged.at(x, y), 0);
    }
    auto pixel = [&](CellIndex c) -> QRgb& {
        return reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - c.y))[c.x - rect.x0];
    };
    if (mode == TileMode::Robot) return img;  // the robot's own map: no edits, no zones
    if (edits && !edits->empty())
        forEachCellIn(*edits, info, rect, [&](CellIndex c, int u) {
            pixel(c) = modeColour(mode, robot.at(c), merged.at(c), u);
        });
    if (keepout && !keepout->empty())
        forEachCellIn(*keepout, info, rect,
                      [&](CellIndex c, int) { pixel(c) = keepoutTint(pixel(c)); });
    return img;
}

}  // namespace augmap
