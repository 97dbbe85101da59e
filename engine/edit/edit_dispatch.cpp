#include "edit/edit_dispatch.h"

#include <algorithm>
#include <cmath>

namespace augmap {

namespace {

WorldPoint transformed(const Pose2D& t, WorldPoint p) {
    const Pose2D q = t.compose({p.x, p.y, 0.0});
    return {q.x, q.y};
}

bool rotates(const Pose2D& t) {
    return std::abs(t.theta) > 1e-9;
}

// The rectangle's corners, counter-clockwise, carried into the map frame.
std::vector<WorldPoint> rectCorners(const Pose2D& t, WorldPoint a, WorldPoint b) {
    const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
    const double y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
    return {transformed(t, {x0, y0}), transformed(t, {x1, y0}), transformed(t, {x1, y1}),
            transformed(t, {x0, y1})};
}

// Cells of a region (rect, polygon, disc) in the map frame.
std::vector<CellIndex> regionCells(const EditAction& a, const GridInfo& info, const Pose2D& t) {
    switch (a.region) {
        case EditAction::Region::Disc:
            return cellsInDisc(info, transformed(t, a.at), a.radius);
        case EditAction::Region::Polygon: {
            std::vector<WorldPoint> poly;
            for (const WorldPoint& p : a.points) poly.push_back(transformed(t, p));
            return cellsInPolygon(info, poly);
        }
        case EditAction::Region::Rect:
            break;
    }
    if (!rotates(t))
        return cellsInRect(info, transformed(t, a.points[0]), transformed(t, a.points[1]));
    return cellsInPolygon(info, rectCorners(t, a.points[0], a.points[1]));
}

// Rect tool cells: filled or the outline, also when the frame rotates the rectangle.
std::vector<CellIndex> rectCells(const EditAction& a, const GridInfo& info, const Pose2D& t) {
    if (!rotates(t))
        return cellsInRect(info, transformed(t, a.points[0]), transformed(t, a.points[1]),
                           a.filled);
    const std::vector<WorldPoint> c = rectCorners(t, a.points[0], a.points[1]);
    if (a.filled) return cellsInPolygon(info, c);
    std::vector<CellIndex> cells;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const std::vector<CellIndex> side =
            cellsOnLine(info, c[i], c[(i + 1) % c.size()], info.resolution);
        cells.insert(cells.end(), side.begin(), side.end());
    }
    return cells;
}

// Single-tile add / delete on each cell of the disc that lies in the robot map.
std::vector<EditChange> tileDiscChanges(GridView robot, WorldPoint at, double radius, int value,
                                        const EditLayer& current) {
    const GridInfo& info = robot.info();
    std::vector<EditChange> out;
    for (const CellIndex& k : cellsInDisc(info, at, radius)) {
        const WorldPoint centre{info.cellCenterX(k.x), info.cellCenterY(k.y)};
        const std::vector<EditChange> one = value == kEditOccupied
                                                ? tileAddChanges(robot, centre, current)
                                                : tileDeleteChanges(robot, centre, current);
        out.insert(out.end(), one.begin(), one.end());
    }
    return out;
}

}  // namespace

std::vector<EditChange> actionChanges(const EditAction& a, GridView robot, const EditLayer& current,
                                      const Pose2D& t) {
    const GridInfo& info = robot.info();
    switch (a.tool) {
        case EditTool::Line: {
            const double width = a.width > 0.0 ? a.width : info.resolution;
            return lineChanges(info, transformed(t, a.points[0]), transformed(t, a.points[1]),
                               width, a.value, current);
        }
        case EditTool::Rect:
            return paintChanges(info, rectCells(a, info, t), a.value, current);
        case EditTool::Brush:
            return brushChanges(info, transformed(t, a.at), a.radius, a.value, current);
        case EditTool::Erase:
            return eraseChanges(robot, regionCells(a, info, t), current);
        case EditTool::Revert:
            return paintChanges(info, regionCells(a, info, t), kEditNone, current);
        case EditTool::Tile:
            return tileDiscChanges(robot, transformed(t, a.at), a.radius, a.value, current);
        case EditTool::Pose:
        case EditTool::Closure:
            break;
    }
    return {};
}

EditAction operatorAction(OperatorTool tool, WorldPoint p0, WorldPoint p1, double radius,
                          bool alternate) {
    EditAction a;
    a.at = p0;
    a.points = {p0, p1};
    a.radius = radius;
    switch (tool) {
        case OperatorTool::Add:
            a.tool = EditTool::Tile;
            a.value = kEditOccupied;
            break;
        case OperatorTool::Delete:
            a.tool = EditTool::Tile;
            a.value = kEditFree;
            break;
        case OperatorTool::Keepout:
            a.tool = EditTool::Brush;
            a.value = alternate ? kEditNone : kEditOccupied;
            break;
        case OperatorTool::Unknown:
            a.tool = EditTool::Brush;
            a.value = kEditUnknown;
            break;
        case OperatorTool::Line:
            a.tool = EditTool::Line;
            a.width = 2.0 * radius;
            a.value = kEditOccupied;
            break;
        case OperatorTool::Rect:
            a.tool = EditTool::Rect;
            a.filled = !alternate;
            a.value = kEditOccupied;
            break;
        case OperatorTool::Erase:
            a.tool = EditTool::Erase;
            a.value = kEditFree;
            break;
        case OperatorTool::Revert:
            a.tool = EditTool::Revert;
            a.value = kEditNone;
            break;
    }
    return a;
}

}  // namespace augmap
