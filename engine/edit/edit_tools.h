#pragma once

#include <span>
#include <vector>

#include "grid/grid_view.h"
#include "merge/edit_layer.h"

namespace augmap {

// A point in the map frame, metres.
struct WorldPoint {
    double x = 0.0;
    double y = 0.0;
    friend bool operator==(const WorldPoint&, const WorldPoint&) = default;
};

// Operator tools as pure functions: each turns world-coordinate geometry into the EditChanges
// that the merger applies (EditLayer::apply / Merger::applyChanges). Cells are chosen on the
// grid `info` (the map the operator sees) and keyed by GridInfo::toWorldCell, so they may lie
// outside the grid. Every tool returns only real changes: one per cell, none that would leave
// `current` (the edit layer now) as it is. Throws EditError for an edit value other than
// 0 / 100 / -100 or a layer whose resolution differs from the grid's.
// Every shape is clipped to the grid and kEditMargin around it (where the map may still grow):
// no cell farther out is listed, so the work and memory of a tool are bounded by the map's size
// whatever the shape's.

// Metres around the grid in which tools still place edits.
inline constexpr double kEditMargin = 20.0;

// Grid cells whose centre lies within `radius` of `center`, and always the cell holding it
// (within the tool bounds).
std::vector<CellIndex> cellsInDisc(const GridInfo& info, WorldPoint center, double radius);
// Cells whose centre lies within width / 2 of the segment a-b (flat ends: nothing beyond a or
// b), and always its 8-connected raster from a's cell to b's cell (both included), so a thin
// line is never broken.
std::vector<CellIndex> cellsOnLine(const GridInfo& info, WorldPoint a, WorldPoint b, double width);
// Cells whose centre lies in the axis-aligned rectangle spanned by two corners (at least one
// cell per axis); with filled = false only its one-cell-wide border.
std::vector<CellIndex> cellsInRect(const GridInfo& info, WorldPoint corner0, WorldPoint corner1,
                                   bool filled = true);
// Cells whose centre lies inside the polygon (even-odd rule); when there is none (fewer than 3
// vertices, or a polygon smaller than a cell), the cells holding its vertices.
std::vector<CellIndex> cellsInPolygon(const GridInfo& info, std::span<const WorldPoint> polygon);

// Sets every cell to `value` (100 occupied, -100 free, 0 drops the edit).
std::vector<EditChange> paintChanges(const GridInfo& info, std::span<const CellIndex> cells,
                                     int value, const EditLayer& current);
// Brush: a disc of `radius` set to `value`.
std::vector<EditChange> brushChanges(const GridInfo& info, WorldPoint center, double radius,
                                     int value, const EditLayer& current);
// Line (walls, glass panes): the segment p0-p1, `width` wide, set to `value`.
std::vector<EditChange> lineChanges(const GridInfo& info, WorldPoint p0, WorldPoint p1,
                                    double width, int value, const EditLayer& current);
// Rectangle (tables): filled or outline, set to `value`.
std::vector<EditChange> rectangleChanges(const GridInfo& info, WorldPoint corner0,
                                         WorldPoint corner1, int value, bool filled,
                                         const EditLayer& current);
// Erase (chairs, ghosts, noise) over `cells` of `robot` (G): cells the robot map holds occupied
// become -100, and my own +100 edits on cells it does not hold occupied are dropped.
std::vector<EditChange> eraseChanges(GridView robot, std::span<const CellIndex> cells,
                                     const EditLayer& current);
// Erase over a polygon / an axis-aligned rectangle of the robot map.
std::vector<EditChange> erasePolygonChanges(GridView robot, std::span<const WorldPoint> polygon,
                                            const EditLayer& current);
std::vector<EditChange> eraseRectChanges(GridView robot, WorldPoint corner0, WorldPoint corner1,
                                         const EditLayer& current);
// Revert to robot: drops my edits (value 0) in a polygon / rectangle / disc.
std::vector<EditChange> revertPolygonChanges(const GridInfo& info,
                                             std::span<const WorldPoint> polygon,
                                             const EditLayer& current);
std::vector<EditChange> revertRectChanges(const GridInfo& info, WorldPoint corner0,
                                          WorldPoint corner1, const EditLayer& current);
std::vector<EditChange> revertBrushChanges(const GridInfo& info, WorldPoint center, double radius,
                                           const EditLayer& current);
// Single tile "add" at a point: 100 on a cell the robot map does not hold occupied; on a cell it
// holds occupied only my own deletion is dropped. Nothing outside the robot map.
std::vector<EditChange> tileAddChanges(GridView robot, WorldPoint at, const EditLayer& current);
// Single tile "delete" at a point: -100 on a cell the robot map holds occupied; on any other
// cell my own addition is dropped. Nothing outside the robot map.
std::vector<EditChange> tileDeleteChanges(GridView robot, WorldPoint at, const EditLayer& current);

// The changes that undo `changes` applied to `before`: each touched cell gets back its exact
// previous value (redo is `changes` itself).
std::vector<EditChange> undoChanges(std::span<const EditChange> changes, const EditLayer& before);

}  // namespace augmap
