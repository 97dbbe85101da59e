#include "tile_image.h"

#include <algorithm>
#include <bit>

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

// A QRgb (0xAARRGGBB) as the 32-bit word of a Format_RGBA8888 pixel (bytes R, G, B, A in
// memory: 0xAABBGGRR on little-endian machines), and back: the same swap both ways.
constexpr std::uint32_t swapRgba(std::uint32_t c) {
    if constexpr (std::endian::native == std::endian::little)
        return (c & 0xff00ff00u) | ((c >> 16) & 0xffu) | ((c & 0xffu) << 16);
    else
        return (c << 8) | (c >> 24);
}

// The colour of every (g, h >= occupied) pair for u = 0 in one mode, as RGBA8888 words.
struct ColourTable {
    std::uint32_t c[2][256];
    explicit ColourTable(TileMode mode) {
        for (int occ = 0; occ < 2; ++occ)
            for (int g = -128; g < 128; ++g)
                c[occ][static_cast<std::uint8_t>(g)] =
                    swapRgba(modeColour(mode, g, occ ? 100 : 0, 0));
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

QImage renderTile(const TiledGrid& robot, const TiledGrid& merged, const CellRect& rect,
                  TileMode mode, std::span<const CellEdit> edits,
                  std::span<const CellEdit> keepout) {
    // RGBA byte order, every pixel opaque: what the scene graph uploads as it is (no conversion
    // of the image before the upload).
    QImage img(rect.width(), rect.height(), QImage::Format_RGBA8888_Premultiplied);
    int tx = 0, ty = 0;
    if (asTile(robot, merged, rect, tx, ty)) {
        const ColourTable& table = colourTable(mode);
        const std::span<const std::int8_t> gs = robot.tile(tx, ty), hs = merged.tile(tx, ty);
        const int w = rect.width();
        for (int row = 0; row < rect.height(); ++row) {
            auto* line = reinterpret_cast<std::uint32_t*>(img.scanLine(rect.height() - 1 - row));
            const std::int8_t* gr = gs.data() + static_cast<std::size_t>(row) * w;
            const std::int8_t* hr = hs.data() + static_cast<std::size_t>(row) * w;
            for (int x = 0; x < w; ++x)
                line[x] = table.c[hr[x] >= kOccupiedThreshold][static_cast<std::uint8_t>(gr[x])];
        }
    } else {
        for (int y = rect.y0; y < rect.y1; ++y) {
            auto* line = reinterpret_cast<std::uint32_t*>(img.scanLine(rect.y1 - 1 - y));
            for (int x = rect.x0; x < rect.x1; ++x)
                line[x - rect.x0] = swapRgba(modeColour(mode, robot.at(x, y), merged.at(x, y), 0));
        }
    }
    auto pixel = [&](CellIndex c) -> std::uint32_t& {
        return reinterpret_cast<std::uint32_t*>(img.scanLine(rect.y1 - 1 - c.y))[c.x - rect.x0];
    };
    if (mode == TileMode::Robot) return img;  // the robot's own map: no edits, no zones
    for (const CellEdit& e : edits)
        if (rect.contains(e.cell))
            pixel(e.cell) =
                swapRgba(modeColour(mode, robot.at(e.cell), merged.at(e.cell), e.value));
    for (const CellEdit& k : keepout)
        if (rect.contains(k.cell)) pixel(k.cell) = swapRgba(keepoutTint(swapRgba(pixel(k.cell))));
    return img;
}

std::vector<std::vector<CellEdit>> editsInTiles(const EditLayer& layer, const GridInfo& info,
                                                std::span<const CellRect> rects, int tile_size,
                                                int tiles_x) {
    std::vector<std::vector<CellEdit>> out(rects.size());
    if (layer.empty() || rects.empty()) return out;
    std::size_t cells = 0;
    for (const CellRect& r : rects) cells += static_cast<std::size_t>(r.width()) * r.height();
    if (layer.size() < cells) {
        // Which of `rects` holds each tile of the tiling (-1: none asked for).
        std::vector<int> slot;
        for (std::size_t k = 0; k < rects.size(); ++k) {
            const std::size_t t = static_cast<std::size_t>(rects[k].y0 / tile_size) * tiles_x +
                                  rects[k].x0 / tile_size;
            if (slot.size() <= t) slot.resize(t + 1, -1);
            slot[t] = static_cast<int>(k);
        }
        for (const auto& [w, u] : layer.cells()) {
            const CellIndex c = info.fromWorldCell(w);
            if (!info.contains(c)) continue;
            const std::size_t t =
                static_cast<std::size_t>(c.y / tile_size) * tiles_x + c.x / tile_size;
            if (t < slot.size() && slot[t] >= 0 && rects[slot[t]].contains(c))
                out[static_cast<std::size_t>(slot[t])].push_back({c, u});
        }
    } else {
        for (std::size_t k = 0; k < rects.size(); ++k) {
            const CellRect& r = rects[k];
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x)
                    if (const int u = layer.get(info.toWorldCell({x, y})))
                        out[k].push_back({CellIndex{x, y}, static_cast<std::int8_t>(u)});
        }
    }
    return out;
}

QImage renderTile(const TiledGrid& robot, const TiledGrid& merged, const EditLayer* edits,
                  const CellRect& rect, const EditLayer* keepout, TileMode mode) {
    std::vector<CellEdit> e, k;
    if (edits)
        forEachCellIn(*edits, robot.info(), rect, [&](CellIndex c, int u) {
            e.push_back({c, static_cast<std::int8_t>(u)});
        });
    if (keepout)
        forEachCellIn(*keepout, robot.info(), rect, [&](CellIndex c, int) { k.push_back({c, 0}); });
    return renderTile(robot, merged, rect, mode, e, k);
}

}  // namespace augmap
