#pragma once

#include <QtQml/qqmlregistration.h>
#include <QPointer>
#include <QQuickItem>

#include <vector>

#include "map_snapshot.h"

class QSGNode;
class QSGTransformNode;
class QSGGeometryNode;
class QSGSimpleTextureNode;

namespace augmap {

class SessionController;
class EditLayerModel;

// The tile-grid view: draws the acquired map H (with G for unknown cells and the operator's
// edit layer on top) from texture tiles, re-uploading only dirty tiles; pan and zoom are a
// transform. Robot, trajectory and scan are geometry nodes. Tools: pan, add, delete.
class TileGridItem : public QQuickItem {
    Q_OBJECT
    QML_ELEMENT
    Q_PROPERTY(
        augmap::SessionController* session READ session WRITE setSession NOTIFY sessionChanged)
    Q_PROPERTY(Tool tool READ tool WRITE setTool NOTIFY toolChanged)
    // Brush radius in metres (0: one cell); also half the width of the line tool.
    Q_PROPERTY(double brushRadius READ brushRadius WRITE setBrushRadius NOTIFY toolChanged)
    Q_PROPERTY(
        DisplayMode displayMode READ displayMode WRITE setDisplayMode NOTIFY displayModeChanged)
    Q_PROPERTY(double scale READ viewScale WRITE setViewScale NOTIFY viewChanged)  // px per cell
    Q_PROPERTY(double viewX READ viewX WRITE setViewX NOTIFY viewChanged)  // world x at the left
    Q_PROPERTY(double viewY READ viewY WRITE setViewY NOTIFY viewChanged)  // world y at the bottom
    Q_PROPERTY(bool gridLinesVisible READ gridLinesVisible NOTIFY viewChanged)
    Q_PROPERTY(bool hasMap READ hasMap NOTIFY mapChanged)
    Q_PROPERTY(int mapWidth READ mapWidth NOTIFY mapChanged)
    Q_PROPERTY(int mapHeight READ mapHeight NOTIFY mapChanged)
    Q_PROPERTY(double resolution READ resolution NOTIFY mapChanged)
    // Publication count of the map shown (it holds still while a region or pose drag is on).
    Q_PROPERTY(int shownMapUpdates READ shownMapUpdates NOTIFY mapChanged)
    Q_PROPERTY(bool cursorInside READ cursorInside NOTIFY cursorChanged)
    Q_PROPERTY(int cursorCellX READ cursorCellX NOTIFY cursorChanged)
    Q_PROPERTY(int cursorCellY READ cursorCellY NOTIFY cursorChanged)
    Q_PROPERTY(double cursorWorldX READ cursorWorldX NOTIFY cursorChanged)
    Q_PROPERTY(double cursorWorldY READ cursorWorldY NOTIFY cursorChanged)
    Q_PROPERTY(int cursorValue READ cursorValue NOTIFY cursorChanged)            // H
    Q_PROPERTY(int cursorRobotValue READ cursorRobotValue NOTIFY cursorChanged)  // G
    Q_PROPERTY(int cursorEdit READ cursorEdit NOTIFY cursorChanged)              // U
    Q_PROPERTY(int tileUploads READ tileUploads NOTIFY tileUploadsChanged)

public:
    // Pan; Add / Delete / Keepout paint with the brush; Line, Rect, Erase (a region: robot
    // obstacles in it become free), Revert (a region: my edits in it dropped) act on a dragged
    // segment or rectangle; Pose sets the robot's real pose (press at it, drag towards its
    // heading).
    enum class Tool { Pan, Add, Delete, Keepout, Line, Rect, Erase, Revert, Pose, Unknown };
    Q_ENUM(Tool)
    enum class DisplayMode { Merged, Robot, Difference };
    Q_ENUM(DisplayMode)

    explicit TileGridItem(QQuickItem* parent = nullptr);
    ~TileGridItem() override;

    SessionController* session() const { return m_session; }
    void setSession(SessionController* s);
    Tool tool() const { return m_tool; }
    void setTool(Tool t);
    double brushRadius() const { return m_brush_radius; }
    void setBrushRadius(double r);
    DisplayMode displayMode() const { return m_display_mode; }
    void setDisplayMode(DisplayMode m);
    double viewScale() const { return m_scale; }
    void setViewScale(double s);
    double viewX() const { return m_view_x; }
    void setViewX(double x);
    double viewY() const { return m_view_y; }
    void setViewY(double y);
    bool gridLinesVisible() const { return m_scale >= kGridLineScale; }
    bool hasMap() const { return m_snapshot != nullptr; }
    int shownMapUpdates() const {
        return m_snapshot ? static_cast<int>(m_snapshot->map_updates) : 0;
    }
    int mapWidth() const { return m_snapshot ? m_snapshot->merged->width() : 0; }
    int mapHeight() const { return m_snapshot ? m_snapshot->merged->height() : 0; }
    double resolution() const { return m_snapshot ? m_snapshot->merged->info().resolution : 0.0; }
    bool cursorInside() const { return m_cursor_inside; }
    int cursorCellX() const { return m_cursor_cell.x; }
    int cursorCellY() const { return m_cursor_cell.y; }
    double cursorWorldX() const { return m_cursor_world.x(); }
    double cursorWorldY() const { return m_cursor_world.y(); }
    int cursorValue() const;
    int cursorRobotValue() const;
    int cursorEdit() const;
    int tileUploads() const { return m_tile_uploads; }

    // Zoom by `factor` about item point (x, y) (the world point under it stays put).
    Q_INVOKABLE void zoomAt(double factor, double x, double y);
    Q_INVOKABLE void zoomIn() { zoomAt(kZoomStep, width() / 2, height() / 2); }
    Q_INVOKABLE void zoomOut() { zoomAt(1.0 / kZoomStep, width() / 2, height() / 2); }
    // Moves the view by (dx, dy) item pixels (positive dx shows more to the right).
    Q_INVOKABLE void panBy(double dx, double dy);
    // The paper's initial view: 10 m x 10 m from the map's lower-left corner.
    Q_INVOKABLE void resetView();
    // Shows the whole map, centred.
    Q_INVOKABLE void fitMap();
    // Item coordinates of the centre of grid cell (cx, cy) of the shown map.
    Q_INVOKABLE QPointF itemPointOfCell(int cx, int cy) const;
    // Grid cell under item point (x, y) (may be outside the map).
    Q_INVOKABLE QPoint cellAtItemPoint(double x, double y) const;
    // Values of cell (cx, cy) of the shown map: H, G (-2 outside the map), and the edit U.
    Q_INVOKABLE int mergedValueAt(int cx, int cy) const;
    Q_INVOKABLE int robotValueAt(int cx, int cy) const;
    Q_INVOKABLE int editValueAt(int cx, int cy) const;
    // Applies the current tool to the cell under item point (x, y) as one undo step.
    Q_INVOKABLE bool applyToolAt(double x, double y);
    // Applies a drag tool (Line, Rect, Erase, Revert, Pose) from item point (x0, y0) to (x1, y1)
    // as one undo step; `alternate` is Shift (Rect: outline only). Returns the cells changed
    // (Pose: 1 when a correction was sent).
    Q_INVOKABLE int applyDrag(double x0, double y0, double x1, double y1, bool alternate = false);

    static constexpr double kZoomStep = 1.25;
    static constexpr double kGridLineScale = 8.0;
    static constexpr double kMinScale = 0.02, kMaxScale = 64.0;

signals:
    void sessionChanged();
    void toolChanged();
    void displayModeChanged();
    void viewChanged();
    void mapChanged();
    void cursorChanged();
    void tileUploadsChanged();

protected:
    QSGNode* updatePaintNode(QSGNode* old, UpdatePaintNodeData*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseUngrabEvent() override;
    void hoverMoveEvent(QHoverEvent* e) override;
    void hoverLeaveEvent(QHoverEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void geometryChange(const QRectF& newGeometry, const QRectF& oldGeometry) override;
    void releaseResources() override;

private:
    void onSnapshot();
    void showWaitingSnapshot();
    // Removes the tile nodes (render thread, in updatePaintNode).
    void clearTiles(QSGNode* tile_parent);
    void onEditCells(const std::vector<WorldCell>& cells);
    void updateCursor(const QPointF& p);
    bool applyToolToCell(CellIndex c);
    bool isDragTool() const;
    // The pose a Pose-tool drag from item point (x0, y0) to (x1, y1) stands for (map frame).
    Pose2D poseFromDrag(double x0, double y0, double x1, double y1) const;
    std::vector<QPointF> previewSegments() const;
    void paintLine(CellIndex from, CellIndex to);
    EditLayerModel* edits() const;
    // The layer the current tool paints into (edits, or the keepout zone).
    EditLayerModel* strokeModel() const;
    QPointF worldToItem(double wx, double wy) const;
    QPointF itemToWorld(const QPointF& p) const;

    QPointer<SessionController> m_session;
    MapSnapshotPtr m_snapshot;
    Tool m_tool = Tool::Add;
    double m_brush_radius = 0.0;
    DisplayMode m_display_mode = DisplayMode::Merged;
    bool m_dragging = false;
    // A snapshot arrived during a drag: the view holds still under the drag (the pose tool's
    // scan preview and the press point refer to the map shown) and shows it on release.
    bool m_snapshot_waiting = false;
    QPointF m_drag_start, m_drag_end;
    double m_scale = 4.0;
    double m_view_x = 0.0, m_view_y = 0.0;
    bool m_view_initialised = false;

    // Rendering state (touched in updatePaintNode only, with the GUI thread blocked).
    std::vector<QSGSimpleTextureNode*> m_tiles;  // one per tile, owned by the scene graph
    // Texture tiles are the snapshots' shared tiles (TiledGrid's default size).
    int m_tiles_x = 0, m_tiles_y = 0, m_tile_size = kDefaultTileSize;
    GridInfo m_tile_geometry;
    std::vector<char> m_tile_dirty;  // pending re-uploads, set on the GUI thread
    bool m_all_dirty = true;
    bool m_overlay_dirty = true;
    QSGTransformNode* m_map_transform = nullptr;
    int m_tile_uploads = 0;

    // Interaction.
    bool m_panning = false, m_painting = false, m_erase_modifier = false;
    QPointF m_last_pos;
    CellIndex m_last_cell;
    bool m_cursor_inside = false;
    CellIndex m_cursor_cell;
    QPointF m_cursor_world;
};

}  // namespace augmap
