#pragma once

#include <QtQml/qqmlregistration.h>
#include <QImage>
#include <QPointer>
#include <QQuickItem>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "edit/edit_dispatch.h"
#include "edit_layer_model.h"
#include "map_camera.h"
#include "map_snapshot_ref.h"

namespace augmap {

struct OverlayShapes;

// The tile-grid view: draws the snapshot it is given (H, with G for unknown cells) and the edit
// layer and keepout zone it is given, from texture tiles; pan and zoom are the camera's (shared
// by views given the same MapCamera). Tile images are coloured off the GUI and render threads:
// updatePolish hands the tiles that changed in view to a thread pool, with the immutable
// snapshot and the edits in those tiles (the rest follow, a few batches at a time, once the view
// is drawn); the images come back by a queued call and the
// render thread only uploads them (updatePaintNode colours nothing).
// Tools edit the given layers through the engine's dispatcher (edit_dispatch.h); a pose
// correction is a request (poseCorrectionRequested), not a call into a controller.
class TileGridItem : public QQuickItem {
    Q_OBJECT
    QML_ELEMENT
    Q_PROPERTY(
        augmap::MapSnapshotRef snapshot READ snapshot WRITE setSnapshot NOTIFY snapshotChanged)
    Q_PROPERTY(
        augmap::EditLayerModel* editLayer READ editLayer WRITE setEditLayer NOTIFY layersChanged)
    Q_PROPERTY(augmap::EditLayerModel* keepoutLayer READ keepoutLayer WRITE setKeepoutLayer NOTIFY
                   layersChanged)
    Q_PROPERTY(augmap::MapCamera* camera READ camera WRITE setCamera NOTIFY cameraChanged)
    Q_PROPERTY(Tool tool READ tool WRITE setTool NOTIFY toolChanged)
    // Brush radius in metres (0: one cell); also half the width of the line tool.
    Q_PROPERTY(double brushRadius READ brushRadius WRITE setBrushRadius NOTIFY toolChanged)
    Q_PROPERTY(
        DisplayMode displayMode READ displayMode WRITE setDisplayMode NOTIFY displayModeChanged)
    Q_PROPERTY(double scale READ viewScale WRITE setViewScale NOTIFY viewChanged)  // px per cell
    Q_PROPERTY(double viewX READ viewX WRITE setViewX NOTIFY viewChanged)  // world x at the left
    Q_PROPERTY(double viewY READ viewY WRITE setViewY NOTIFY viewChanged)  // world y at the bottom
    Q_PROPERTY(bool gridLinesVisible READ gridLinesVisible NOTIFY viewChanged)
    // Layers that can be hidden.
    Q_PROPERTY(bool showTrajectory MEMBER m_show_trajectory NOTIFY layersVisibleChanged)
    Q_PROPERTY(bool showScan MEMBER m_show_scan NOTIFY layersVisibleChanged)
    Q_PROPERTY(bool showGridLines MEMBER m_show_grid_lines NOTIFY layersVisibleChanged)
    Q_PROPERTY(bool showEdits READ showEdits WRITE setShowEdits NOTIFY layersVisibleChanged)
    Q_PROPERTY(bool showAxes MEMBER m_show_axes NOTIFY layersVisibleChanged)
    // The graph mapper's loop closures as lines between their two nodes (automatic and the
    // operator's in their own colours; removed ones not drawn).
    Q_PROPERTY(bool showClosures MEMBER m_show_closures NOTIFY layersVisibleChanged)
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
    // Tile textures uploaded so far (each one a tile image coloured in the thread pool).
    Q_PROPERTY(int tileUploads READ tileUploads NOTIFY tileUploadsChanged)
    // Tiles whose image is due, being coloured, or made and not yet uploaded (0: every tile
    // drawn shows the map and edits as they are now).
    Q_PROPERTY(int tilesPending READ tilesPending NOTIFY tilesPendingChanged)
    // The measuring tool's segment (metres, degrees counter-clockwise from +x).
    Q_PROPERTY(bool hasMeasure READ hasMeasure NOTIFY measureChanged)
    Q_PROPERTY(double measureDistance READ measureDistance NOTIFY measureChanged)
    Q_PROPERTY(double measureAngle READ measureAngle NOTIFY measureChanged)

public:
    // Pan; Add / Delete / Keepout / Unknown paint with the brush; Line, Rect, Erase (a region:
    // robot obstacles in it become free), Revert (a region: my edits in it dropped) act on a
    // dragged segment or rectangle; Pose sets the robot's real pose (press at it, drag towards
    // its heading); Measure drags a segment and shows its length and angle; Closure (graph
    // mapper) drags a place of the robot's path onto where it belongs (a loop closure), or a
    // click on a closure line removes that closure.
    enum class Tool {
        Pan,
        Add,
        Delete,
        Keepout,
        Line,
        Rect,
        Erase,
        Revert,
        Pose,
        Unknown,
        Measure,
        Closure
    };
    Q_ENUM(Tool)
    enum class DisplayMode { Merged, Robot, Difference };
    Q_ENUM(DisplayMode)

    explicit TileGridItem(QQuickItem* parent = nullptr);
    ~TileGridItem() override;

    MapSnapshotRef snapshot() const { return m_given; }
    // Shows `s` (held back while a drag is on, shown on release).
    void setSnapshot(const MapSnapshotRef& s);
    EditLayerModel* editLayer() const { return m_edits; }
    void setEditLayer(EditLayerModel* m);
    EditLayerModel* keepoutLayer() const { return m_keepout; }
    void setKeepoutLayer(EditLayerModel* m);
    MapCamera* camera() const { return m_camera; }
    void setCamera(MapCamera* c);
    Tool tool() const { return m_tool; }
    void setTool(Tool t);
    double brushRadius() const { return m_brush_radius; }
    void setBrushRadius(double r);
    DisplayMode displayMode() const { return m_display_mode; }
    void setDisplayMode(DisplayMode m);
    double viewScale() const { return m_camera->scale(); }
    void setViewScale(double s) { m_camera->setScale(s); }
    double viewX() const { return m_camera->viewX(); }
    void setViewX(double x) { m_camera->setViewX(x); }
    double viewY() const { return m_camera->viewY(); }
    void setViewY(double y) { m_camera->setViewY(y); }
    bool gridLinesVisible() const { return m_show_grid_lines && viewScale() >= kGridLineScale; }
    bool showEdits() const { return m_show_edits; }
    void setShowEdits(bool on);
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
    int tilesPending() const { return m_tiles_pending; }
    // Tiles under the item not yet drawn as they are now (for the benchmark's first frame).
    int tilesPendingInView() const;
    bool hasMeasure() const { return m_measure.has_value(); }
    double measureDistance() const;
    double measureAngle() const;

    // Zoom by `factor` about item point (x, y) (the world point under it stays put).
    Q_INVOKABLE void zoomAt(double factor, double x, double y);
    Q_INVOKABLE void zoomIn() { zoomAt(MapCamera::kZoomStep, width() / 2, height() / 2); }
    Q_INVOKABLE void zoomOut() { zoomAt(1.0 / MapCamera::kZoomStep, width() / 2, height() / 2); }
    // Moves the view by (dx, dy) item pixels (positive dx shows more to the right).
    Q_INVOKABLE void panBy(double dx, double dy);
    // The paper's initial view: 10 m x 10 m from the lower-left corner of the known area (the
    // cells the robot has seen, not the grid's unknown padding).
    Q_INVOKABLE void resetView();
    // Shows the whole known area, centred.
    Q_INVOKABLE void fitMap();
    // The known area (cells the robot map does not hold unknown) in world metres as
    // {x, y, width, height}; the whole grid when nothing is known.
    Q_INVOKABLE QRectF knownArea() const;
    // Item coordinates of the centre of grid cell (cx, cy) of the shown map.
    Q_INVOKABLE QPointF itemPointOfCell(int cx, int cy) const;
    // Grid cell under item point (x, y) (may be outside the map).
    Q_INVOKABLE QPoint cellAtItemPoint(double x, double y) const;
    // Values of cell (cx, cy) of the shown map: H, G (-2 outside the map), and the edit U.
    Q_INVOKABLE int mergedValueAt(int cx, int cy) const;
    Q_INVOKABLE int robotValueAt(int cx, int cy) const;
    Q_INVOKABLE int editValueAt(int cx, int cy) const;
    // Applies the current brush tool to the cell under item point (x, y) as one undo step.
    Q_INVOKABLE bool applyToolAt(double x, double y);
    // Applies a drag tool (Line, Rect, Erase, Revert, Pose, Measure) from item point (x0, y0) to
    // (x1, y1) as one undo step; `alternate` is Shift (Rect: outline only). Returns the cells
    // changed (Pose: 1 when a correction was requested; Measure: 1).
    // Closure: a drag from the path near (x0, y0) requests a closure there (1); a click (under
    // 4 px) on a closure line requests its removal (1); otherwise 0.
    Q_INVOKABLE int applyDrag(double x0, double y0, double x1, double y1, bool alternate = false);
    // Id of the drawn (enabled) loop closure whose line passes within 6 px of item point (x, y),
    // the nearest; 0 when none.
    Q_INVOKABLE int closureAt(double x, double y) const;

    static constexpr double kGridLineScale = 8.0;

signals:
    void snapshotChanged();
    void layersChanged();
    void cameraChanged();
    void toolChanged();
    void displayModeChanged();
    void viewChanged();
    void layersVisibleChanged();
    void mapChanged();
    void cursorChanged();
    void tileUploadsChanged();
    void tilesPendingChanged();
    void measureChanged();
    // The operator says the robot is at (x, y, theta) in the map frame; it was there at sensor
    // time `stamp` (the time of the map shown).
    void poseCorrectionRequested(double x, double y, double theta, double stamp);
    // The Closure tool: the path pose (px, py, pt) of the scan at sensor time `stamp` belongs at
    // (wx, wy, wt) (map frame).
    void closureRequested(double stamp, double px, double py, double pt, double wx, double wy,
                          double wt);
    // The Closure tool: the operator removes loop closure `id`.
    void closureRemovalRequested(int id);

protected:
    QSGNode* updatePaintNode(QSGNode* old, UpdatePaintNodeData*) override;
    void updatePolish() override;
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
    void show(MapSnapshotPtr next);
    void onCameraChanged();
    void onEditCells(const std::vector<WorldCell>& cells);
    void markAllTilesDirty();
    void markTileDirty(std::size_t i);
    // Hands the due tiles to the thread pool (in view first); their images come back in
    // takeTileImages.
    void colourDueTiles();
    // The tiles under the item (inclusive bounds), `ring` tiles more all round.
    CellRect viewTiles(int ring) const;
    struct TileBatch;
    void takeTileImages(const TileBatch& batch);
    void updatePending();
    void redraw();  // new tiles may be due (polish) and a frame
    void updateCursor(const QPointF& p);
    bool applyToolToCell(CellIndex c);
    bool isDragTool() const;
    bool isBrushTool() const;
    void updateCursorShape();
    // The pose a Pose-tool drag from item point (x0, y0) to (x1, y1) stands for (map frame).
    Pose2D poseFromDrag(double x0, double y0, double x1, double y1) const;
    // The path pose nearest to item point (x, y), within 15 px (the Closure tool's pick).
    std::optional<TimedPose> pathPoseNear(double x, double y) const;
    std::vector<QPointF> previewSegments() const;
    OverlayShapes overlayShapes() const;
    void paintLine(CellIndex from, CellIndex to);
    // The layer the current tool paints into (edits, or the keepout zone).
    EditLayerModel* strokeModel() const;
    QPointF worldToItem(double wx, double wy) const;
    QPointF itemToWorld(const QPointF& p) const;
    double res() const { return m_snapshot ? m_snapshot->merged->info().resolution : kDefaultResolution; }

    MapSnapshotRef m_given;
    MapSnapshotPtr m_snapshot;  // the map shown
    QPointer<EditLayerModel> m_edits, m_keepout;
    MapCamera* m_own_camera;  // used until a camera is given
    QPointer<MapCamera> m_camera;
    Tool m_tool = Tool::Add;
    double m_brush_radius = 0.0;
    DisplayMode m_display_mode = DisplayMode::Merged;
    bool m_show_trajectory = true, m_show_scan = true, m_show_grid_lines = true,
         m_show_edits = true, m_show_axes = true, m_show_closures = true;
    bool m_dragging = false;
    // A snapshot arrived during a drag: the view holds still under the drag (the pose tool's
    // scan preview and the press point refer to the map shown) and shows it on release.
    bool m_snapshot_waiting = false;
    QPointF m_drag_start, m_drag_end;
    std::optional<std::pair<QPointF, QPointF>> m_measure;  // world points
    std::optional<TimedPose> m_closure_pick;               // Closure drag: the path pose picked
    mutable std::optional<QRectF> m_known;                 // of m_snapshot

    // Tiles. A tile is Dirty (its image is due), Colouring (in the pool), Ready (its image is
    // made, for the render thread to upload in updatePaintNode while the GUI thread waits) or
    // Clean. Each marking dirty bumps the tile's version; an image made for an older version, or
    // for an older tiling (epoch), is dropped.
    enum class TileState : char { Clean, Dirty, Colouring, Ready };
    int m_tiles_x = 0, m_tiles_y = 0, m_tile_size = kDefaultTileSize;
    std::vector<TileState> m_tile_state;
    std::vector<std::uint32_t> m_tile_version;
    std::vector<QImage> m_tile_image;  // Ready tiles' images
    std::uint64_t m_tile_epoch = 0;
    bool m_new_geometry = true;  // the tile nodes must be rebuilt
    GridInfo m_tile_geometry;
    int m_tile_uploads = 0;
    int m_tiles_pending = 0;
    int m_prefetch_in_flight = 0;  // batches of tiles out of view in the pool
    // Where the pool's images are delivered; cut off when the item goes.
    struct Mailbox;
    std::shared_ptr<Mailbox> m_mailbox;

    // Interaction.
    bool m_panning = false, m_painting = false, m_erase_modifier = false;
    QPointF m_last_pos;
    CellIndex m_last_cell;
    bool m_cursor_inside = false, m_hovering = false;
    CellIndex m_cursor_cell;
    QPointF m_cursor_world, m_hover_pos;
};

}  // namespace augmap
