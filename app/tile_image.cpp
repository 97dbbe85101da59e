#include "tile_image.h"

namespace augmap {

QImage renderTile(const OccupancyGrid& robot, const OccupancyGrid& merged, const EditLayer* edits,
                  const CellRect& rect) {
    QImage img(rect.width(), rect.height(), QImage::Format_ARGB32_Premultiplied);
    const GridInfo& info = robot.info();
    const auto& g = robot.data();
    const auto& h = merged.data();
    for (int y = rect.y0; y < rect.y1; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - y));
        const std::size_t row = info.index({rect.x0, y});
        for (int x = 0; x < rect.width(); ++x) line[x] = cellColour(g[row + x], h[row + x], 0);
    }
    if (!edits || edits->empty()) return img;
    auto overlay = [&](CellIndex c, int u) {
        const std::size_t i = info.index(c);
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - c.y));
        line[c.x - rect.x0] = cellColour(g[i], h[i], u);
    };
    const std::size_t cells = static_cast<std::size_t>(rect.width()) * rect.height();
    if (edits->size() < cells) {
        // Few edits: visit each edit once.
        for (const auto& [w, u] : edits->cells()) {
            const CellIndex c = info.fromWorldCell(w);
            if (rect.contains(c)) overlay(c, u);
        }
    } else {
        for (int y = rect.y0; y < rect.y1; ++y)
            for (int x = rect.x0; x < rect.x1; ++x)
                if (const int u = edits->get(info.toWorldCell({x, y}))) overlay({x, y}, u);
    }
    return img;
}

}  // namespace augmap
