#pragma once

#include <cstddef>
#include <vector>

#include "core/pose2d.h"
#include "edit/edit_tools.h"
#include "grid/grid_view.h"

namespace augmap {

// The one definition of what each operator tool does: the app's tools (TileGridItem) and the
// edit scripts (EditScriptPlayer, augmap-cli run --edits) both describe an action as an
// EditAction and turn it into EditChanges with actionChanges, so the figures measured with
// scripts are those of the operator's tools.

// Line and Rect paint their shape with `value`; Brush paints a disc with `value` (the keepout
// zone, forced unknown); Erase frees the robot's obstacles in a region and drops my additions
// there; Revert drops my edits in a region; Tile is the single-tile add (value 100) / delete
// (value -100) on each cell of a disc of `radius` (0: the one cell at `at`); Pose is a pose
// correction (no cell changes); Closure is the operator's loop closure (graph mapper: the robot's
// latest path pose belongs at `pose`; no cell changes).
enum class EditTool { Line, Rect, Brush, Erase, Revert, Tile, Pose, Closure };

// One operator action, in some frame (see actionChanges' `to_map`).
struct EditAction {
    enum class Region { Rect, Polygon, Disc };
    std::size_t index = 0;  // position in a script's "actions"
    double t = 0.0;         // scripts: sensor time since the first scan
    EditTool tool = EditTool::Line;
    int value = kEditOccupied;       // line / rect / brush / tile: 100, -100, -1 or 0
    Region region = Region::Rect;    // erase / revert
    std::vector<WorldPoint> points;  // line: from, to; rect / region Rect: min, max; polygon
    WorldPoint at;                   // brush, tile, region Disc
    double radius = 0.0;             // brush, tile, region Disc
    double width = 0.0;              // line; 0: one cell
    bool filled = true;              // rect
    Pose2D pose;                     // pose, closure (theta in radians)
};

// The cell changes `action` makes on robot map `robot` (G; its grid picks the cells) given the
// edit layer `current` (the layer the action paints into: the edits or the keepout zone); the
// action's geometry is carried into the map frame by `to_map`. Only real changes, one per
// cell; none for Pose. Throws EditError as the tools of edit_tools.h do.
std::vector<EditChange> actionChanges(const EditAction& action, GridView robot,
                                      const EditLayer& current, const Pose2D& to_map = {});

// The app's tools (TileGridItem::Tool without Pan and Pose): Add / Delete are the single-tile
// add / delete on every cell of the brush; Keepout paints the keepout zone (its layer is the
// `current` of actionChanges); Unknown paints forced unknown (-1); Line, Rect, Erase, Revert act
// on a dragged segment or rectangle.
enum class OperatorTool { Add, Delete, Keepout, Unknown, Line, Rect, Erase, Revert };

// The action an app tool makes: brush tools (Add, Delete, Keepout, Unknown) at p0 with the
// brush `radius` (0: one cell); Line from p0 to p1, 2 * radius wide (0: one cell); Rect, Erase,
// Revert over the rectangle p0-p1. `alternate` is Shift: Rect draws the outline, Keepout erases
// the zone. Map-frame points.
EditAction operatorAction(OperatorTool tool, WorldPoint p0, WorldPoint p1, double radius,
                          bool alternate = false);
// True for the tools that act on a drag (segment or rectangle), false for brush tools.
constexpr bool isDragTool(OperatorTool t) {
    return t == OperatorTool::Line || t == OperatorTool::Rect || t == OperatorTool::Erase ||
           t == OperatorTool::Revert;
}

}  // namespace augmap
