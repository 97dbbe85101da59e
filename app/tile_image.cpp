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

// The colour of every (g, h >= occupied) pair for u = 0 in one mode.
struct ColourTable {
    QRgb c[2][256];
    explicit ColourTable(TileMode mode) {
        for (int occ = 0; occ < 2; ++occ)
            for (int g = -128; g < 128; ++g)
                c[occ][static_cast<std::uint8_t>(g)] = modeColour(mode, g, occ ? 100 : 0, 0);
    }
};

const ColourTable& colourTable(TileMode mode) {
    static const ColourTable tables[3] = {ColourTable(TileMode::Merged),
                                          ColourTable(TileMode::Robot),
                                          ColourTable(TileMode::Difference)};
    return tables[static_cast<int>(mode)];
}

// The cells of `rect` as one tile (tx, ty) of g's and h's tiling, or false.
bool asTile(const TiledGrid& g, const TiledGrid& h, const CellRect& rect, int& tx, int& ty) {
    const int t = g.tileSize();
    if (t <= 0 || h.tileSize() != t || !g.info().sameGeometry(h.info())) return false;
    if (rect.x0 % t || rect.y0 % t) return false;
    tx = rect.x0 / t;
    ty = rect.y0 / t;
    if (tx >= g.tilesX() || ty >= g.tilesY()) return false;
    const CellRect r = g.tileRect(tx, ty);
    return r.x0 == rect.x0 && r.y0 == rect.y0 && r.x1 == rect.x1 && r.y1 == rect.y1;
}

}  // namespace

QImage renderTile(const TiledGrid& robot, const TiledGrid& merged, const EditLayer* edits,
                  const CellRect& rect, const EditLayer* keepout, TileMode mode) {
    QImage img(rect.width(), rect.height(), QImage::Format_ARGB32_Premultiplied);
    const GridInfo& info = robot.info();
    int tx = 0, ty = 0;
    if (asTile(robot, merged, rect, tx, ty)) {
        const ColourTable& table = colourTable(mode);
        const std::span<const std::int8_t> gs = robot.tile(tx, ty), hs = merged.tile(tx, ty);
        const int w = rect.width();
        for (int row = 0; row < rect.height(); ++row) {
            auto* line = reinterpret_cast<QRgb*>(img.scanLine(rect.height() - 1 - row));
            const std::int8_t* gr = gs.data() + static_cast<std::size_t>(row) * w;
            const std::int8_t* hr = hs.data() + static_cast<std::size_t>(row) * w;
            for (int x = 0; x < w; ++x)
                line[x] = table.c[hr[x] >= kOccupiedThreshold][static_cast<std::uint8_t>(gr[x])];
        }
    } else {
        for (int y = rect.y0; y < rect.y1; ++y) {
            auto* line = reinterpret_cast<QRgb*>(img.scanLine(rect.y1 - 1 - y));
            for (int x = rect.x0; x < rect.x1; ++x)
                line[x - rect.x0] = modeColour(mode, robot.at(x, y), merged.at(x, y), 0);
        }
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
