#pragma once

#include <QColor>
#include <QImage>

#include <span>
#include <vector>

#include "grid/tiled_grid.h"
#include "merge/edit_layer.h"

namespace augmap {

// The colours of the tile grid. Edited cells look different from robot cells.
namespace palette {
inline constexpr QRgb kOccupied = 0xff000000;       // black
inline constexpr QRgb kFree = 0xffffffff;           // white
inline constexpr QRgb kUnknown = 0xff9e9e9e;        // grey
inline constexpr QRgb kAdded = 0xff1565c0;          // operator-added: blue
inline constexpr QRgb kDeleted = 0xffef5350;        // operator-deleted: red
inline constexpr QRgb kKeepout = 0xff8e24aa;        // keepout zone tint: purple
inline constexpr QRgb kForcedUnknown = 0xff5d4037;  // operator-forced unknown: dark brown
}  // namespace palette

// A keepout cell: the cell's colour, half-way to the keepout tint.
constexpr QRgb keepoutTint(QRgb c) {
    auto mix = [](unsigned a, unsigned b) { return (a + b) / 2; };
    return 0xff000000u | (mix((c >> 16) & 0xff, (palette::kKeepout >> 16) & 0xff) << 16) |
           (mix((c >> 8) & 0xff, (palette::kKeepout >> 8) & 0xff) << 8) |
           mix(c & 0xff, palette::kKeepout & 0xff);
}

// Colour of one cell from the robot value g, the merged value h and the operator's edit u.
constexpr QRgb cellColour(int g, int h, int u) {
    if (u == kEditUnknown) return palette::kForcedUnknown;
    if (u == kEditOccupied) return palette::kAdded;
    if (u == kEditFree) return g < 0 ? palette::kUnknown : palette::kDeleted;
    if (h >= kOccupiedThreshold) return palette::kOccupied;
    if (g < 0) return palette::kUnknown;
    return palette::kFree;
}

// What the tiles show: the merged map H (with edits), the robot's own map G, or H with every
// cell where it disagrees with G highlighted and the rest faded.
enum class TileMode { Merged, Robot, Difference };

// Colour of a cell in `mode` (u is the operator's edit; ignored for Robot).
constexpr QRgb modeColour(TileMode mode, int g, int h, int u) {
    if (mode == TileMode::Robot) return cellColour(g, g >= kOccupiedThreshold ? 100 : 0, 0);
    if (mode == TileMode::Merged || u != 0) return cellColour(g, h, u);
    const bool occ_g = g >= kOccupiedThreshold, occ_h = h >= kOccupiedThreshold;
    if (occ_h && !occ_g) return palette::kAdded;
    if (!occ_h && occ_g) return palette::kDeleted;
    const QRgb c = cellColour(g, h, 0);  // agreement: faded towards white
    auto fade = [](unsigned v) { return 255u - (255u - v) * 3u / 10u; };
    return 0xff000000u | (fade((c >> 16) & 0xff) << 16) | (fade((c >> 8) & 0xff) << 8) |
           fade(c & 0xff);
}

// One edited cell of a tile: grid cell and edit value u.
struct CellEdit {
    CellIndex cell;
    std::int8_t value = 0;
};

// The image of cells `rect` of the map in `mode`, from G and H and the edits and keepout cells
// that lie in `rect` (grid cells; keepout values are not looked at). Pure: safe on any thread while
// the grids are not changed (a snapshot's grids never are).
QImage renderTile(const TiledGrid& robot, const TiledGrid& merged, const CellRect& rect,
                  TileMode mode, std::span<const CellEdit> edits,
                  std::span<const CellEdit> keepout);

// The edits of `layer` that lie in each of `rects` (grid cells of `info`; disjoint tiles of a
// tiling of side `tile_size`, at most `tiles_x` across): out[k] for rects[k]. One pass over the
// layer when it is smaller than the rectangles, a look-up per cell otherwise.
std::vector<std::vector<CellEdit>> editsInTiles(const EditLayer& layer, const GridInfo& info,
                                                std::span<const CellRect> rects, int tile_size,
                                                int tiles_x);

// The image of cells `rect` of the map (top image row = highest grid row), coloured by
// cellColour from G, H and the edit layer, keepout cells tinted. G and H share one geometry;
// either layer may be null. A rect that is one tile of G's and H's own tiling is coloured
// straight from the tiles' cells through a colour table (the fast path the view uses).
QImage renderTile(const TiledGrid& robot, const TiledGrid& merged, const EditLayer* edits,
                  const CellRect& rect, const EditLayer* keepout = nullptr,
                  TileMode mode = TileMode::Merged);

}  // namespace augmap
