#include "tile_grid_item.h"

#include <QCursor>
#include <QQuickWindow>
#include <QSGRendererInterface>
#include <QThreadPool>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>

#include "edit_layer_model.h"
#include "grid/line_raster.h"
#include "tile_grid_nodes.h"
#include "tile_image.h"

namespace augmap {

namespace {

// Tiles per pool task: the tiles in view come back in a few batches, both cores colouring.
constexpr std::size_t kTilesPerBatch = 8;
// Tiles out of view uploaded per frame (those in view all at once).
constexpr int kUploadsPerFrame = 8;
// Batches of tiles out of view in the pool at a time.
constexpr int kPrefetchBatches = 2;

// What one pool task colours: tile rectangles and the edits and keepout cells in each.
struct TileJob {
    std::vector<CellRect> rects;
    std::vector<std::vector<CellEdit>> edits, keepout;
};

OperatorTool operatorTool(TileGridItem::Tool t) {
    using T = TileGridItem::Tool;
    switch (t) {
        case T::Add:
            return OperatorTool::Add;
        case T::Delete:
            return OperatorTool::Delete;
        case T::Keepout:
            return OperatorTool::Keepout;
        case T::Unknown:
            return OperatorTool::Unknown;
        case T::Line:
            return OperatorTool::Line;
        case T::Rect:
            return OperatorTool::Rect;
        case T::Erase:
            return OperatorTool::Erase;
        default:
            return OperatorTool::Revert;
    }
}

}  // namespace

// The item the pool's images go to, while it exists (the destructor clears it under the lock,
// so no task posts to a deleted item; posted calls die with their receiver).
struct TileGridItem::Mailbox {
    std::mutex mutex;
    TileGridItem* item = nullptr;
};

// Images coloured by one pool task: tile index, the tile's version when it was handed out.
struct TileGridItem::TileBatch {
    std::uint64_t epoch = 0;
    bool prefetch = false;  // tiles out of view
    std::vector<int> tiles;
    std::vector<std::uint32_t> versions;
    std::vector<QImage> images;
};

TileGridItem::TileGridItem(QQuickItem* parent)
    : QQuickItem(parent),
      m_own_camera(new MapCamera(this)),
      m_camera(m_own_camera),
      m_mailbox(std::make_shared<Mailbox>()) {
    m_mailbox->item = this;
    setFlag(ItemHasContents, true);
    setAcceptedMouseButtons(Qt::LeftButton | Qt::MiddleButton | Qt::RightButton);
    setAcceptHoverEvents(true);
    setActiveFocusOnTab(true);
    setClip(true);
    connect(m_camera, &MapCamera::changed, this, &TileGridItem::onCameraChanged);
    connect(this, &TileGridItem::layersVisibleChanged, this, [this] { update(); });
    updateCursorShape();
}

TileGridItem::~TileGridItem() {  // the nodes belong to the scene graph
    const std::lock_guard lock(m_mailbox->mutex);
    m_mailbox->item = nullptr;  // tasks still colouring deliver nowhere
}

void TileGridItem::releaseResources() {
    // The scene graph deletes our nodes (and their textures) with the window's resources: the
    // next frame makes every tile again.
    m_new_geometry = true;
    for (std::size_t i = 0; i < m_tile_state.size(); ++i) markTileDirty(i);
    updatePending();
}

void TileGridItem::setSnapshot(const MapSnapshotRef& s) {
    if (s == m_given) return;
    m_given = s;
    emit snapshotChanged();
    if (m_dragging) {
        m_snapshot_waiting = true;
        return;
    }
    show(s.get());
}

void TileGridItem::show(MapSnapshotPtr next) {
    if (next == m_snapshot) return;
    MapSnapshotPtr prev = std::move(m_snapshot);
    m_snapshot = std::move(next);
    m_known.reset();
    if (!m_snapshot || !prev || !m_snapshot->merged->info().sameGeometry(prev->merged->info())) {
        markAllTilesDirty();
    } else {
        // The tiles not shared with what we show (snapshots share their unchanged tiles).
        const DirtyTiles changed = m_snapshot->merged->changedSince(prev->merged.get());
        const DirtyTiles robot_changed = m_snapshot->robot->changedSince(prev->robot.get());
        for (int ty = 0; ty < m_tiles_y; ++ty)
            for (int tx = 0; tx < m_tiles_x; ++tx)
                if (changed.isDirty(tx, ty) || robot_changed.isDirty(tx, ty))
                    markTileDirty(static_cast<std::size_t>(ty) * m_tiles_x + tx);
        updatePending();
    }
    if (m_snapshot && !m_camera->framed() && width() > 0 && height() > 0) resetView();
    emit mapChanged();
    redraw();
}

void TileGridItem::markAllTilesDirty() {
    if (!m_snapshot) {
        m_tiles_x = m_tiles_y = 0;
        m_tile_state.clear();
        m_tile_version.clear();
        m_tile_image.clear();
        ++m_tile_epoch;
        m_new_geometry = true;
        updatePending();
        return;
    }
    const GridInfo& info = m_snapshot->merged->info();
    if (!info.sameGeometry(m_tile_geometry) || m_tile_state.empty()) {
        m_tile_geometry = info;
        m_tiles_x = (info.width + m_tile_size - 1) / m_tile_size;
        m_tiles_y = (info.height + m_tile_size - 1) / m_tile_size;
        const std::size_t n = static_cast<std::size_t>(m_tiles_x) * m_tiles_y;
        m_new_geometry = true;
        ++m_tile_epoch;  // images on their way are for the old tiling
        m_tile_state.assign(n, TileState::Dirty);
        m_tile_version.assign(n, 0);
        m_tile_image.assign(n, QImage());
    } else {
        for (std::size_t i = 0; i < m_tile_state.size(); ++i) markTileDirty(i);
    }
    updatePending();
}

void TileGridItem::markTileDirty(std::size_t i) {
    ++m_tile_version[i];  // an image on its way for this tile is out of date
    m_tile_state[i] = TileState::Dirty;
    m_tile_image[i] = QImage();
}

void TileGridItem::updatePending() {
    const int n =
        static_cast<int>(std::count_if(m_tile_state.begin(), m_tile_state.end(),
                                       [](TileState t) { return t != TileState::Clean; }));
    if (n == m_tiles_pending) return;
    m_tiles_pending = n;
    emit tilesPendingChanged();
}

void TileGridItem::redraw() {
    polish();
    update();
}

void TileGridItem::setEditLayer(EditLayerModel* m) {
    if (m_edits == m) return;
    if (m_edits) disconnect(m_edits, nullptr, this, nullptr);
    m_edits = m;
    if (m) connect(m, &EditLayerModel::cellsChanged, this, &TileGridItem::onEditCells);
    markAllTilesDirty();
    emit layersChanged();
    redraw();
}

void TileGridItem::setKeepoutLayer(EditLayerModel* m) {
    if (m_keepout == m) return;
    if (m_keepout) disconnect(m_keepout, nullptr, this, nullptr);
    m_keepout = m;
    if (m) connect(m, &EditLayerModel::cellsChanged, this, &TileGridItem::onEditCells);
    markAllTilesDirty();
    emit layersChanged();
    redraw();
}

void TileGridItem::setCamera(MapCamera* c) {
    if (!c) c = m_own_camera;
    if (m_camera == c) return;
    disconnect(m_camera, nullptr, this, nullptr);
    m_camera = c;
    connect(c, &MapCamera::changed, this, &TileGridItem::onCameraChanged);
    emit cameraChanged();
    onCameraChanged();
}

void TileGridItem::onCameraChanged() {
    emit viewChanged();
    if (m_hovering) updateCursor(m_hover_pos);  // the cell under a still pointer changed
    redraw();
}

void TileGridItem::setTool(Tool t) {
    if (m_tool == t) return;
    m_tool = t;
    if (t != Tool::Measure && m_measure) {
        m_measure.reset();
        emit measureChanged();
    }
    updateCursorShape();
    emit toolChanged();
    update();
}

void TileGridItem::setBrushRadius(double r) {
    r = std::clamp(r, 0.0, 5.0);
    if (r == m_brush_radius) return;
    m_brush_radius = r;
    emit toolChanged();
    update();
}

void TileGridItem::setDisplayMode(DisplayMode m) {
    if (m == m_display_mode) return;
    m_display_mode = m;
    markAllTilesDirty();  // every tile changes colour
    emit displayModeChanged();
    redraw();
}

void TileGridItem::setShowEdits(bool on) {
    if (on == m_show_edits) return;
    m_show_edits = on;
    markAllTilesDirty();
    emit layersVisibleChanged();
    redraw();
}

void TileGridItem::onEditCells(const std::vector<WorldCell>& cells) {
    if (!m_snapshot || m_tile_state.empty()) return;
    const GridInfo& info = m_snapshot->merged->info();
    for (const WorldCell& w : cells) {
        const CellIndex c = info.fromWorldCell(w);
        if (!info.contains(c)) continue;
        markTileDirty(static_cast<std::size_t>(c.y / m_tile_size) * m_tiles_x + c.x / m_tile_size);
    }
    updatePending();
    redraw();
}

QRectF TileGridItem::knownArea() const {
    if (!m_snapshot) return {};
    if (m_known) return *m_known;
    const TiledGrid& g = *m_snapshot->robot;
    const GridInfo& info = g.info();
    int x0 = info.width, y0 = info.height, x1 = -1, y1 = -1;
    for (int ty = 0; ty < g.tilesY(); ++ty)
        for (int tx = 0; tx < g.tilesX(); ++tx) {
            const CellRect r = g.tileRect(tx, ty);
            const std::span<const std::int8_t> cells = g.tile(tx, ty);
            const int w = r.width();
            for (int row = 0; row < r.height(); ++row) {
                const std::int8_t* p = cells.data() + static_cast<std::size_t>(row) * w;
                int first = -1, last = -1;
                for (int x = 0; x < w; ++x)
                    if (p[x] >= 0) {
                        if (first < 0) first = x;
                        last = x;
                    }
                if (first < 0) continue;
                x0 = std::min(x0, r.x0 + first);
                x1 = std::max(x1, r.x0 + last);
                y0 = std::min(y0, r.y0 + row);
                y1 = std::max(y1, r.y0 + row);
            }
        }
    if (x1 < 0) x0 = y0 = 0, x1 = info.width - 1, y1 = info.height - 1;
    m_known = QRectF(info.origin_x + x0 * info.resolution, info.origin_y + y0 * info.resolution,
                     (x1 - x0 + 1) * info.resolution, (y1 - y0 + 1) * info.resolution);
    return *m_known;
}

void TileGridItem::resetView() {
    if (!m_snapshot || width() <= 0 || height() <= 0) return;
    const QRectF k = knownArea();
    const double cells = 10.0 / res();  // 10 m across the shorter side
    m_camera->frameFrom(k.x(), k.y(), std::min(width(), height()) / cells);
}

void TileGridItem::fitMap() {
    if (!m_snapshot || width() <= 0 || height() <= 0) return;
    const QRectF k = knownArea();
    m_camera->fit(k.left(), k.top(), k.right(), k.bottom(), width(), height(), res());
}

void TileGridItem::geometryChange(const QRectF& n, const QRectF& o) {
    QQuickItem::geometryChange(n, o);
    if (m_snapshot && !m_camera->framed() && n.width() > 0 && n.height() > 0) resetView();
    redraw();
}

QPointF TileGridItem::worldToItem(double wx, double wy) const {
    return m_camera->worldToItem({wx, wy}, height(), res());
}

QPointF TileGridItem::itemToWorld(const QPointF& p) const {
    return m_camera->itemToWorld(p, height(), res());
}

void TileGridItem::zoomAt(double factor, double x, double y) {
    m_camera->zoomAt(factor, {x, y}, height(), res());
}

void TileGridItem::panBy(double dx, double dy) {
    m_camera->panBy(dx, dy, res());
}

QPointF TileGridItem::itemPointOfCell(int cx, int cy) const {
    if (!m_snapshot) return {};
    const GridInfo& info = m_snapshot->merged->info();
    return worldToItem(info.cellCenterX(cx), info.cellCenterY(cy));
}

QPoint TileGridItem::cellAtItemPoint(double x, double y) const {
    if (!m_snapshot) return {-1, -1};
    const QPointF w = itemToWorld({x, y});
    const CellIndex c = m_snapshot->merged->info().worldToCell(w.x(), w.y());
    return {c.x, c.y};
}

int TileGridItem::mergedValueAt(int cx, int cy) const {
    if (!m_snapshot || !m_snapshot->merged->info().contains({cx, cy})) return -2;
    return m_snapshot->merged->at(cx, cy);
}

int TileGridItem::robotValueAt(int cx, int cy) const {
    if (!m_snapshot || !m_snapshot->robot->info().contains({cx, cy})) return -2;
    return m_snapshot->robot->at(cx, cy);
}

int TileGridItem::editValueAt(int cx, int cy) const {
    if (!m_snapshot || !m_edits) return 0;
    return m_edits->layer().get(m_snapshot->merged->info().toWorldCell({cx, cy}));
}

int TileGridItem::cursorValue() const {
    return mergedValueAt(m_cursor_cell.x, m_cursor_cell.y);
}
int TileGridItem::cursorRobotValue() const {
    return robotValueAt(m_cursor_cell.x, m_cursor_cell.y);
}
int TileGridItem::cursorEdit() const {
    return editValueAt(m_cursor_cell.x, m_cursor_cell.y);
}

double TileGridItem::measureDistance() const {
    if (!m_measure) return 0.0;
    const QPointF delta = m_measure->second - m_measure->first;
    return std::hypot(delta.x(), delta.y());
}

double TileGridItem::measureAngle() const {
    if (!m_measure) return 0.0;
    const QPointF delta = m_measure->second - m_measure->first;
    return std::atan2(delta.y(), delta.x()) * 180.0 / std::numbers::pi;
}

bool TileGridItem::isBrushTool() const {
    return m_tool == Tool::Add || m_tool == Tool::Delete || m_tool == Tool::Keepout ||
           m_tool == Tool::Unknown;
}

bool TileGridItem::isDragTool() const {
    return m_tool == Tool::Line || m_tool == Tool::Rect || m_tool == Tool::Erase ||
           m_tool == Tool::Revert || m_tool == Tool::Pose || m_tool == Tool::Measure ||
           m_tool == Tool::Closure;
}

void TileGridItem::updateCursorShape() {
    if (m_panning)
        setCursor(Qt::ClosedHandCursor);
    else if (m_tool == Tool::Pan)
        setCursor(Qt::OpenHandCursor);
    else if (m_tool == Tool::Pose || m_tool == Tool::Closure)
        setCursor(Qt::PointingHandCursor);
    else if (isBrushTool())
        setCursor(Qt::BlankCursor);  // the brush outline is drawn under the pointer
    else
        setCursor(Qt::CrossCursor);
}

bool TileGridItem::applyToolToCell(CellIndex c) {
    EditLayerModel* model = strokeModel();
    if (!m_snapshot || !model || !isBrushTool() || !m_snapshot->merged->info().contains(c))
        return false;
    const GridInfo& info = m_snapshot->robot->info();
    const WorldPoint at{info.cellCenterX(c.x), info.cellCenterY(c.y)};
    const std::vector<EditChange> changes = actionChanges(
        operatorAction(operatorTool(m_tool), at, at, m_brush_radius, m_erase_modifier),
        *m_snapshot->robot, model->layer());
    bool changed = false;
    for (const EditChange& e : changes) changed |= model->setCell(e.cell, e.value);
    return changed;
}

int TileGridItem::applyDrag(double x0, double y0, double x1, double y1, bool alternate) {
    if (!m_snapshot || !isDragTool()) return 0;
    const QPointF a = itemToWorld({x0, y0}), b = itemToWorld({x1, y1});
    if (m_tool == Tool::Measure) {
        m_measure = std::make_pair(a, b);
        emit measureChanged();
        update();
        return 1;
    }
    if (m_tool == Tool::Pose) {
        const Pose2D p = poseFromDrag(x0, y0, x1, y1);
        emit poseCorrectionRequested(p.x, p.y, p.theta, m_snapshot->stamp);  // where it was then
        return 1;
    }
    if (m_tool == Tool::Closure) {
        if (std::hypot(x1 - x0, y1 - y0) < 4.0) {  // a click: remove the closure under it
            const int id = closureAt(x0, y0);
            if (id > 0) emit closureRemovalRequested(id);
            return id > 0 ? 1 : 0;
        }
        const std::optional<TimedPose> pick = pathPoseNear(x0, y0);
        if (!pick) return 0;
        const Pose2D& p = pick->pose;
        emit closureRequested(pick->stamp, p.x, p.y, p.theta, p.x + (b.x() - a.x()),
                              p.y + (b.y() - a.y()), p.theta);
        return 1;
    }
    if (!m_edits) return 0;
    return m_edits->applyChanges(
        actionChanges(operatorAction(operatorTool(m_tool), {a.x(), a.y()}, {b.x(), b.y()},
                                     m_brush_radius, alternate),
                      *m_snapshot->robot, m_edits->layer()));
}

Pose2D TileGridItem::poseFromDrag(double x0, double y0, double x1, double y1) const {
    // Pressed at the robot's real position, dragged towards its heading (a short drag keeps it).
    const QPointF a = itemToWorld({x0, y0}), b = itemToWorld({x1, y1});
    const double theta = std::hypot(x1 - x0, y1 - y0) >= 5.0
                             ? std::atan2(b.y() - a.y(), b.x() - a.x())
                             : (m_snapshot ? m_snapshot->pose.theta : 0.0);
    return {a.x(), a.y(), theta};
}

std::optional<TimedPose> TileGridItem::pathPoseNear(double x, double y) const {
    if (!m_snapshot || !m_snapshot->trajectory) return std::nullopt;
    std::optional<TimedPose> best;
    double best_d = 15.0;
    for (const TimedPose& p : *m_snapshot->trajectory) {
        const QPointF q = worldToItem(p.pose.x, p.pose.y);
        const double dist = std::hypot(q.x() - x, q.y() - y);
        if (dist <= best_d) {
            best_d = dist;
            best = p;
        }
    }
    return best;
}

int TileGridItem::closureAt(double x, double y) const {
    if (!m_snapshot || !m_show_closures) return 0;
    int best = 0;
    double best_d = 6.0;
    const QPointF p(x, y);
    for (const LoopClosure& c : m_snapshot->closures) {
        if (!c.enabled) continue;
        const QPointF a = worldToItem(c.from_pose.x, c.from_pose.y);
        const QPointF b = worldToItem(c.to_pose.x, c.to_pose.y);
        const QPointF ab = b - a;
        const double len2 = QPointF::dotProduct(ab, ab);
        const double t =
            len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const QPointF q = a + ab * t;
        const double dist = std::hypot(p.x() - q.x(), p.y() - q.y());
        if (dist <= best_d) {
            best_d = dist;
            best = c.id;
        }
    }
    return best;
}

std::vector<QPointF> TileGridItem::previewSegments() const {
    if (!m_dragging || m_tool == Tool::Measure) return {};
    const QPointF a = m_drag_start, b = m_drag_end;
    if (m_tool == Tool::Closure) {
        if (!m_closure_pick || !m_snapshot || !m_snapshot->trajectory) return {};
        // The picked place and the path around it (3 m each way), moved with the drag: line it
        // up with where it belongs.
        const Pose2D& p = m_closure_pick->pose;
        const QPointF from = worldToItem(p.x, p.y), shift = b - a;
        std::vector<QPointF> out{from, from + shift};
        bool joined = false;  // the previous path pose was near too: join them
        QPointF last;
        for (const TimedPose& t : *m_snapshot->trajectory) {
            if (std::hypot(t.pose.x - p.x, t.pose.y - p.y) > 3.0) {
                joined = false;
                continue;
            }
            const QPointF q = worldToItem(t.pose.x, t.pose.y) + shift;
            if (joined) out.insert(out.end(), {last, q});
            last = q;
            joined = true;
        }
        return out;
    }
    if (m_tool == Tool::Line) return {a, b};
    if (m_tool == Tool::Pose) {
        const QPointF delta = b - a;
        const double len = std::hypot(delta.x(), delta.y());
        if (len < 1.0)
            return {a + QPointF(-6, 0), a + QPointF(6, 0), a + QPointF(0, -6), a + QPointF(0, 6)};
        const QPointF u = delta / len, n(-u.y(), u.x());
        std::vector<QPointF> out{a, b, b, b - u * 10 + n * 6, b, b - u * 10 - n * 6};
        // The last scan as it would lie at the candidate pose: line it up with the walls.
        if (m_snapshot) {
            const Pose2D move =
                poseFromDrag(a.x(), a.y(), b.x(), b.y()).compose(m_snapshot->pose.inverse());
            const double c = std::cos(move.theta), sn = std::sin(move.theta);
            for (const auto& [x, y] : m_snapshot->scan_points) {
                const QPointF q = worldToItem(move.x + c * x - sn * y, move.y + sn * x + c * y);
                out.insert(out.end(), {q + QPointF(-2, -2), q + QPointF(2, 2), q + QPointF(-2, 2),
                                       q + QPointF(2, -2)});
            }
        }
        return out;
    }
    const QPointF c(b.x(), a.y()), e(a.x(), b.y());
    return {a, c, c, b, b, e, e, a};
}

bool TileGridItem::applyToolAt(double x, double y) {
    const QPoint c = cellAtItemPoint(x, y);
    EditLayerModel* model = strokeModel();
    if (!model) return false;
    model->beginStroke();
    const bool changed = applyToolToCell({c.x(), c.y()});
    model->endStroke();
    return changed;
}

EditLayerModel* TileGridItem::strokeModel() const {
    return m_tool == Tool::Keepout ? m_keepout.data() : m_edits.data();
}

void TileGridItem::paintLine(CellIndex a, CellIndex b) {
    // Every cell between the last and this mouse position, so that a fast drag leaves no gaps.
    std::vector<CellIndex> cells;
    traceRay(a, b, cells);
    cells.push_back(b);
    for (const CellIndex& c : cells) applyToolToCell(c);
}

void TileGridItem::mousePressEvent(QMouseEvent* e) {
    forceActiveFocus(Qt::MouseFocusReason);
    m_last_pos = e->position();
    if (m_tool == Tool::Pan || e->button() != Qt::LeftButton) {
        m_panning = true;
        updateCursorShape();
    } else if (isDragTool() && m_snapshot) {
        m_dragging = true;
        m_drag_start = m_drag_end = e->position();
        if (m_tool == Tool::Closure)
            m_closure_pick = pathPoseNear(e->position().x(), e->position().y());
        if (m_tool == Tool::Measure) {
            const QPointF w = itemToWorld(e->position());
            m_measure = std::make_pair(w, w);
            emit measureChanged();
        }
        update();
    } else if (strokeModel() && m_snapshot && isBrushTool()) {
        m_painting = true;
        m_erase_modifier = e->modifiers().testFlag(Qt::ShiftModifier);
        const QPoint c = cellAtItemPoint(e->position().x(), e->position().y());
        m_last_cell = {c.x(), c.y()};
        strokeModel()->beginStroke();
        applyToolToCell(m_last_cell);
    }
    e->accept();
}

void TileGridItem::mouseMoveEvent(QMouseEvent* e) {
    if (m_panning) {
        const QPointF delta = e->position() - m_last_pos;
        panBy(-delta.x(), -delta.y());
    } else if (m_dragging) {
        m_drag_end = e->position();
        if (m_tool == Tool::Measure && m_measure) {
            m_measure->second = itemToWorld(e->position());
            emit measureChanged();
        }
        update();
    } else if (m_painting) {
        const QPoint c = cellAtItemPoint(e->position().x(), e->position().y());
        const CellIndex cell{c.x(), c.y()};
        if (!(cell == m_last_cell)) paintLine(m_last_cell, cell);
        m_last_cell = cell;
    }
    m_last_pos = e->position();
    m_hover_pos = e->position();
    updateCursor(e->position());
    e->accept();
}

void TileGridItem::mouseReleaseEvent(QMouseEvent* e) {
    if (m_painting && strokeModel()) strokeModel()->endStroke();
    if (m_dragging) {
        m_dragging = false;
        applyDrag(m_drag_start.x(), m_drag_start.y(), e->position().x(), e->position().y(),
                  e->modifiers().testFlag(Qt::ShiftModifier));
        update();
    }
    m_painting = m_panning = false;
    updateCursorShape();
    if (m_snapshot_waiting) {
        m_snapshot_waiting = false;
        show(m_given.get());
    }
    e->accept();
}

void TileGridItem::mouseUngrabEvent() {
    if (m_painting && strokeModel()) strokeModel()->endStroke();
    m_dragging = m_painting = m_panning = false;  // the drag was taken away: nothing applied
    updateCursorShape();
    if (m_snapshot_waiting) {
        m_snapshot_waiting = false;
        show(m_given.get());
    }
    update();
}

void TileGridItem::hoverMoveEvent(QHoverEvent* e) {
    m_hovering = true;
    m_hover_pos = e->position();
    updateCursor(e->position());
    if (isBrushTool()) update();  // the brush outline follows the pointer
}

void TileGridItem::hoverLeaveEvent(QHoverEvent*) {
    m_hovering = false;
    m_cursor_inside = false;
    emit cursorChanged();
    update();
}

void TileGridItem::updateCursor(const QPointF& p) {
    const QPoint c = cellAtItemPoint(p.x(), p.y());
    m_cursor_cell = {c.x(), c.y()};
    m_cursor_world = itemToWorld(p);
    m_cursor_inside = m_snapshot && m_snapshot->merged->info().contains(m_cursor_cell);
    emit cursorChanged();
}

void TileGridItem::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (steps != 0.0)
        zoomAt(std::pow(MapCamera::kZoomStep, steps), e->position().x(), e->position().y());
    e->accept();
}

void TileGridItem::keyPressEvent(QKeyEvent* e) {
    const double step = std::max(20.0, std::min(width(), height()) / 10.0);
    if (e->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
        QQuickItem::keyPressEvent(e);
        return;
    }
    // Tool keys are not here: each tool's single-key shortcut is its action's (AppActions.qml),
    // the one definition the menu, toolbar and tooltip show. The map has only view keys.
    switch (e->key()) {
        case Qt::Key_Left:
            panBy(-step, 0);
            break;
        case Qt::Key_Right:
            panBy(step, 0);
            break;
        case Qt::Key_Up:
            panBy(0, -step);
            break;
        case Qt::Key_Down:
            panBy(0, step);
            break;
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomIn();
            break;
        case Qt::Key_Minus:
            zoomOut();
            break;
        default:
            QQuickItem::keyPressEvent(e);
            return;
    }
    e->accept();
}

void TileGridItem::updatePolish() {
    colourDueTiles();
}

CellRect TileGridItem::viewTiles(int ring) const {
    // Tiles [x0, x1] x [y0, y1] (inclusive) under the item, and `ring` more all round.
    const GridInfo& info = m_snapshot->merged->info();
    const QPointF lo = itemToWorld({0, height()}), hi = itemToWorld({width(), 0});
    const double t = m_tile_size * info.resolution;
    auto at = [&](double w, double o) { return static_cast<int>(std::floor((w - o) / t)); };
    return {std::max(0, at(lo.x(), info.origin_x) - ring),
            std::max(0, at(lo.y(), info.origin_y) - ring),
            std::min(m_tiles_x - 1, at(hi.x(), info.origin_x) + ring),
            std::min(m_tiles_y - 1, at(hi.y(), info.origin_y) + ring)};
}

int TileGridItem::tilesPendingInView() const {
    if (!m_snapshot || m_tile_state.empty()) return 0;
    const CellRect v = viewTiles(0);
    int n = 0;
    for (int ty = v.y0; ty <= v.y1; ++ty)
        for (int tx = v.x0; tx <= v.x1; ++tx)
            n += m_tile_state[static_cast<std::size_t>(ty) * m_tiles_x + tx] != TileState::Clean;
    return n;
}

void TileGridItem::colourDueTiles() {
    // GUI thread: hand the due tiles to the pool, those in view (and one tile round them) first.
    if (!m_snapshot || m_tile_state.empty()) return;
    const GridInfo& info = m_snapshot->merged->info();
    const auto [vx0, vy0, vx1, vy1] = viewTiles(1);
    std::vector<int> due;
    auto take = [&](std::size_t i) {
        if (m_tile_state[i] != TileState::Dirty) return;
        m_tile_state[i] = TileState::Colouring;
        due.push_back(static_cast<int>(i));
    };
    for (int ty = vy0; ty <= vy1; ++ty)
        for (int tx = vx0; tx <= vx1; ++tx) take(static_cast<std::size_t>(ty) * m_tiles_x + tx);
    const std::size_t in_view = due.size();  // batches do not mix these with the rest
    // The rest only once the view is drawn, and a few batches at a time: colouring the whole map
    // at once took both cores from the frame that shows the view.
    bool view_drawn = true;
    for (int ty = vy0; ty <= vy1 && view_drawn; ++ty)
        for (int tx = vx0; tx <= vx1 && view_drawn; ++tx)
            view_drawn =
                m_tile_state[static_cast<std::size_t>(ty) * m_tiles_x + tx] == TileState::Clean;
    const std::size_t room =
        view_drawn
            ? static_cast<std::size_t>(std::max(0, kPrefetchBatches - m_prefetch_in_flight)) *
                  kTilesPerBatch
            : 0;
    for (std::size_t i = 0; i < m_tile_state.size() && due.size() < in_view + room; ++i) take(i);
    if (due.empty()) return;

    // What the pool needs, immutable or its own: the snapshot, and the edits in the due tiles.
    DirtyTiles layout(info.width, info.height, m_tile_size);
    std::vector<CellRect> rects;
    rects.reserve(due.size());
    for (const int i : due) rects.push_back(layout.tileRect(i % m_tiles_x, i / m_tiles_x));
    const bool edits_shown = m_show_edits && m_display_mode != DisplayMode::Robot;
    auto editsIn = [&](const EditLayerModel* m) {
        return edits_shown && m ? editsInTiles(m->layer(), info, rects, m_tile_size, m_tiles_x)
                                : std::vector<std::vector<CellEdit>>(rects.size());
    };
    std::vector<std::vector<CellEdit>> edits = editsIn(m_edits), keepout = editsIn(m_keepout);
    const auto mode = static_cast<TileMode>(m_display_mode);
    for (std::size_t b = 0, e = 0; b < due.size(); b = e) {
        e = std::min(b < in_view ? in_view : due.size(), b + kTilesPerBatch);
        TileBatch batch;
        batch.epoch = m_tile_epoch;
        batch.prefetch = b >= in_view;
        m_prefetch_in_flight += batch.prefetch;
        batch.tiles.assign(due.begin() + static_cast<std::ptrdiff_t>(b),
                           due.begin() + static_cast<std::ptrdiff_t>(e));
        for (const int i : batch.tiles)
            batch.versions.push_back(m_tile_version[static_cast<std::size_t>(i)]);
        auto job = std::make_shared<TileJob>();
        auto slice = [&](auto& v) {
            return std::vector(std::make_move_iterator(v.begin() + static_cast<std::ptrdiff_t>(b)),
                               std::make_move_iterator(v.begin() + static_cast<std::ptrdiff_t>(e)));
        };
        job->rects = slice(rects);
        job->edits = slice(edits);
        job->keepout = slice(keepout);
        auto out = std::make_shared<TileBatch>(std::move(batch));
        QThreadPool::globalInstance()->start(
            [snap = m_snapshot, mode, job, out, mailbox = m_mailbox] {
                for (std::size_t k = 0; k < job->rects.size(); ++k)
                    out->images.push_back(renderTile(*snap->robot, *snap->merged, job->rects[k],
                                                     mode, job->edits[k], job->keepout[k]));
                const std::lock_guard lock(mailbox->mutex);
                if (TileGridItem* item = mailbox->item)
                    QMetaObject::invokeMethod(
                        item, [item, out] { item->takeTileImages(*out); }, Qt::QueuedConnection);
            });
    }
}

void TileGridItem::takeTileImages(const TileBatch& batch) {
    if (batch.prefetch) {
        --m_prefetch_in_flight;
        QMetaObject::invokeMethod(this, &TileGridItem::colourDueTiles, Qt::QueuedConnection);
    }
    if (batch.epoch != m_tile_epoch) return;  // made for another tiling
    bool any = false;
    for (std::size_t k = 0; k < batch.tiles.size(); ++k) {
        const auto i = static_cast<std::size_t>(batch.tiles[k]);
        if (m_tile_state[i] != TileState::Colouring || m_tile_version[i] != batch.versions[k])
            continue;  // changed again since: a newer image is due
        m_tile_image[i] = batch.images[k];
        m_tile_state[i] = TileState::Ready;
        any = true;
    }
    if (!any) return;
    // One frame for the view once all its tiles are made (not one per batch: each frame costs a
    // whole render on a CPU rasteriser); tiles out of view go up as they come.
    const CellRect v = viewTiles(1);
    for (int ty = v.y0; ty <= v.y1; ++ty)
        for (int tx = v.x0; tx <= v.x1; ++tx) {
            const TileState st = m_tile_state[static_cast<std::size_t>(ty) * m_tiles_x + tx];
            if (st == TileState::Dirty || st == TileState::Colouring) return;
        }
    update();
}

OverlayShapes TileGridItem::overlayShapes() const {
    OverlayShapes s;
    if (!m_snapshot) return s;
    const GridInfo& info = m_snapshot->merged->info();
    auto item = [&](double wx, double wy) { return worldToItem(wx, wy); };
    if (m_show_trajectory && m_snapshot->trajectory) {
        auto& t = s.points[OverlayShapes::Trajectory];
        t.reserve(m_snapshot->trajectory->size());
        for (const TimedPose& p : *m_snapshot->trajectory) t.push_back(item(p.pose.x, p.pose.y));
    }
    if (m_show_scan) {
        auto& scan = s.points[OverlayShapes::Scan];
        const double k = std::clamp(viewScale() * 0.5, 1.0, 2.5);
        scan.reserve(m_snapshot->scan_points.size() * 4);
        for (const auto& [x, y] : m_snapshot->scan_points) {
            const QPointF c = item(x, y);
            scan.insert(scan.end(), {c + QPointF(-k, 0), c + QPointF(k, 0), c + QPointF(0, -k),
                                     c + QPointF(0, k)});
        }
    }
    {
        // The robot as a triangle 0.55 m long pointing along its heading.
        const Pose2D& p = m_snapshot->pose;
        auto at = [&](double fx, double fy) {
            return item(p.x + std::cos(p.theta) * fx - std::sin(p.theta) * fy,
                        p.y + std::sin(p.theta) * fx + std::cos(p.theta) * fy);
        };
        s.points[OverlayShapes::Robot] = {at(0.35, 0), at(-0.2, 0.2), at(-0.2, -0.2)};
    }
    if (gridLinesVisible()) {
        // Cell borders in item pixels, only when zoomed in far enough to see single cells.
        auto& lines = s.points[OverlayShapes::GridLines];
        const double vcx = (viewX() - info.origin_x) / info.resolution;
        const double vcy = (viewY() - info.origin_y) / info.resolution;
        const double sc = viewScale();
        const int cx0 = std::max(0, static_cast<int>(std::floor(vcx)));
        const int cx1 = std::min(info.width, static_cast<int>(std::ceil(vcx + width() / sc)));
        const int cy0 = std::max(0, static_cast<int>(std::floor(vcy)));
        const int cy1 = std::min(info.height, static_cast<int>(std::ceil(vcy + height() / sc)));
        for (int cx = cx0; cx <= cx1; ++cx) {
            const double x = std::round((cx - vcx) * sc) + 0.5;
            lines.insert(lines.end(), {QPointF(x, 0), QPointF(x, height())});
        }
        for (int cy = cy0; cy <= cy1; ++cy) {
            const double y = std::round(height() - (cy - vcy) * sc) + 0.5;
            lines.insert(lines.end(), {QPointF(0, y), QPointF(width(), y)});
        }
    }
    if (m_show_axes) {
        // The map frame's origin: x red, y green, 1 m long.
        const QPointF o = item(0, 0);
        s.points[OverlayShapes::AxisX] = {o, item(1, 0)};
        s.points[OverlayShapes::AxisY] = {o, item(0, 1)};
    }
    if (m_show_closures) {
        for (const LoopClosure& c : m_snapshot->closures) {
            if (!c.enabled) continue;
            auto& l = s.points[c.kind == ClosureKind::Manual ? OverlayShapes::ClosureManual
                                                              : OverlayShapes::ClosureAutomatic];
            l.insert(l.end(), {item(c.from_pose.x, c.from_pose.y), item(c.to_pose.x, c.to_pose.y)});
        }
    }
    s.points[OverlayShapes::Preview] = previewSegments();
    if (m_hovering && isBrushTool() && !m_panning) {
        // The brush under the pointer: a circle of its radius (one cell: the cell's square).
        auto& b = s.points[OverlayShapes::Brush];
        const QPointF w = itemToWorld(m_hover_pos);
        if (m_brush_radius <= 0.0) {
            const CellIndex c = info.worldToCell(w.x(), w.y());
            const double x0 = info.origin_x + c.x * info.resolution,
                         y0 = info.origin_y + c.y * info.resolution, r = info.resolution;
            b = {item(x0, y0), item(x0 + r, y0), item(x0 + r, y0 + r), item(x0, y0 + r),
                 item(x0, y0)};
        } else {
            for (int k = 0; k <= 48; ++k) {
                const double a = 2 * std::numbers::pi * k / 48;
                b.push_back(item(w.x() + m_brush_radius * std::cos(a),
                                 w.y() + m_brush_radius * std::sin(a)));
            }
        }
    }
    if (m_measure) {
        const QPointF a = worldToItem(m_measure->first.x(), m_measure->first.y());
        const QPointF b = worldToItem(m_measure->second.x(), m_measure->second.y());
        s.points[OverlayShapes::Measure] = {a,
                                            b,
                                            a + QPointF(-5, -5),
                                            a + QPointF(5, 5),
                                            a + QPointF(-5, 5),
                                            a + QPointF(5, -5),
                                            b + QPointF(-5, -5),
                                            b + QPointF(5, 5),
                                            b + QPointF(-5, 5),
                                            b + QPointF(5, -5)};
    }
    return s;
}

QSGNode* TileGridItem::updatePaintNode(QSGNode* old, UpdatePaintNodeData*) {
    // Render thread, GUI thread blocked: upload the images the pool made (Ready tiles), set the
    // transform, redraw the overlay. Nothing is coloured here.
    auto* root = static_cast<TileGridRootNode*>(old);
    if (!root) {
        root = new TileGridRootNode(window()->rendererInterface()->graphicsApi() ==
                                    QSGRendererInterface::Software);
        if (!m_new_geometry && m_tile_uploads > 0) {
            // The window dropped our nodes (and textures): every tile must be made again.
            m_new_geometry = true;
            QMetaObject::invokeMethod(
                this, [this] { markAllTilesDirty(), redraw(); }, Qt::QueuedConnection);
        }
    }
    TileLayerNode* tiles = root->tiles();
    if (m_new_geometry) {
        tiles->reset(m_tiles_x * m_tiles_y);
        m_new_geometry = false;
    }
    if (!m_snapshot) {
        root->updateOverlay(window(), OverlayShapes{}, QSize(1, 1), QMatrix4x4());
        return root;
    }
    const GridInfo& info = m_snapshot->merged->info();
    DirtyTiles layout(info.width, info.height, m_tile_size);
    // Every ready tile in view (and the ring round it) now, at most kUploadsPerFrame others:
    // a frame never waits on a whole map's uploads; the rest go in the frames after.
    int uploads = 0, others = 0;
    bool more = false;
    const int count = std::min(tiles->count(), static_cast<int>(m_tile_state.size()));
    const CellRect view = viewTiles(1);
    for (int i = 0; i < count; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (m_tile_state[k] != TileState::Ready) continue;
        const int tx = i % m_tiles_x, ty = i / m_tiles_x;
        if (tx < view.x0 || tx > view.x1 || ty < view.y0 || ty > view.y1) {
            if (others == kUploadsPerFrame) {
                more = true;
                continue;
            }
            ++others;
        }
        const CellRect r = layout.tileRect(tx, ty);
        tiles->setTile(window(), i, m_tile_image[k],
                       QRectF(r.x0, info.height - r.y1, r.width(), r.height()));
        m_tile_image[k] = QImage();
        m_tile_state[k] = TileState::Clean;
        ++uploads;
    }
    if (more)
        QMetaObject::invokeMethod(
            this, [this] { update(); }, Qt::QueuedConnection);
    if (uploads) {
        m_tile_uploads += uploads;
        QMetaObject::invokeMethod(this, &TileGridItem::tileUploadsChanged, Qt::QueuedConnection);
        // Then the next tiles out of view (those wait until the view is drawn).
        QMetaObject::invokeMethod(
            this, [this] { updatePending(), colourDueTiles(); }, Qt::QueuedConnection);
    }

    // Pan and zoom: map units (1 per cell, y down from the top row) to item pixels.
    const double vcx = (viewX() - info.origin_x) / info.resolution;
    const double vcy = (viewY() - info.origin_y) / info.resolution;
    const double sc = viewScale();
    QMatrix4x4 m;
    m.translate(static_cast<float>(-vcx * sc),
                static_cast<float>(height() - (info.height - vcy) * sc));
    m.scale(static_cast<float>(sc), static_cast<float>(sc));
    tiles->place(m);
    root->updateOverlay(
        window(), overlayShapes(),
        QSize(std::max(1, static_cast<int>(width())), std::max(1, static_cast<int>(height()))), m);
    return root;
}

}  // namespace augmap
