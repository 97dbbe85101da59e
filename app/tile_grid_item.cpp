#include "tile_grid_item.h"

#include <QPainter>
#include <QQuickWindow>
#include <QSGFlatColorMaterial>
#include <QSGGeometryNode>
#include <QSGRendererInterface>
#include <QSGSimpleTextureNode>
#include <QSGTransformNode>

#include <algorithm>
#include <cmath>

#include "edit/edit_dispatch.h"
#include "edit_layer_model.h"
#include "grid/line_raster.h"
#include "session_controller.h"
#include "tile_image.h"

namespace augmap {

namespace {

// The nodes under the item's root, in a fixed order.
enum ChildIndex { kMapTransform = 0, kGridLines = 1 };
enum MapChild { kTileParent = 0, kTrajectory = 1, kScan = 2, kRobot = 3 };
constexpr int kPreview = 2;  // root child: the drag tool's outline (GPU scene graph only)

const QColor kTrajectoryColour(255, 143, 0);
const QColor kScanColour(0, 172, 193);  // cyan: never mistaken for deleted (red) cells
const QColor kRobotColour(46, 125, 50);
const QColor kGridLineColour(120, 144, 156, 110);
const QColor kPreviewColour(255, 111, 0);

QSGGeometryNode* makeGeometryNode(QSGGeometry::DrawingMode mode, QColor colour) {
    auto* node = new QSGGeometryNode;
    auto* geometry = new QSGGeometry(QSGGeometry::defaultAttributes_Point2D(), 0);
    geometry->setDrawingMode(mode);
    geometry->setLineWidth(1.5f);
    node->setGeometry(geometry);
    node->setFlag(QSGNode::OwnsGeometry);
    auto* material = new QSGFlatColorMaterial;
    material->setColor(colour);
    node->setMaterial(material);
    node->setFlag(QSGNode::OwnsMaterial);
    return node;
}

// Gives an owning texture node a new texture and deletes the old one.
void replaceTexture(QSGSimpleTextureNode* node, QSGTexture* texture) {
    QSGTexture* old = node->texture();
    node->setOwnsTexture(false);  // setTexture must not delete it while we swap
    node->setTexture(texture);
    node->setOwnsTexture(true);
    delete old;
}

void setPoints(QSGGeometryNode* node, const std::vector<QPointF>& pts) {
    QSGGeometry* g = node->geometry();
    g->allocate(static_cast<int>(pts.size()));
    QSGGeometry::Point2D* v = g->vertexDataAsPoint2D();
    for (std::size_t i = 0; i < pts.size(); ++i)
        v[i].set(static_cast<float>(pts[i].x()), static_cast<float>(pts[i].y()));
    node->markDirty(QSGNode::DirtyGeometry);
}

}  // namespace

static OperatorTool operatorTool(TileGridItem::Tool t) {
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
        case T::Revert:
        default:
            return OperatorTool::Revert;
    }
}

TileGridItem::TileGridItem(QQuickItem* parent) : QQuickItem(parent) {
    setFlag(ItemHasContents, true);
    setAcceptedMouseButtons(Qt::LeftButton | Qt::MiddleButton | Qt::RightButton);
    setAcceptHoverEvents(true);
    setActiveFocusOnTab(true);
    setClip(true);
}

TileGridItem::~TileGridItem() = default;  // the nodes belong to the scene graph

void TileGridItem::clearTiles(QSGNode* tile_parent) {
    while (QSGNode* n = tile_parent->firstChild()) {
        tile_parent->removeChildNode(n);
        delete n;  // and its texture
    }
    m_tiles.clear();
}

void TileGridItem::releaseResources() {
    // The scene graph deletes our nodes (and their textures) with the window's resources.
    m_tiles.clear();
    m_map_transform = nullptr;
    m_all_dirty = true;
}

EditLayerModel* TileGridItem::edits() const {
    return m_session ? m_session->editLayer() : nullptr;
}

void TileGridItem::setSession(SessionController* s) {
    if (m_session == s) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    if (m_session && m_session->editLayer())
        disconnect(m_session->editLayer(), nullptr, this, nullptr);
    m_session = s;
    if (s) {
        connect(s, &SessionController::viewSnapshotChanged, this, &TileGridItem::onSnapshot);
        connect(s->editLayer(), &EditLayerModel::cellsChanged, this, &TileGridItem::onEditCells);
        connect(s->keepoutLayer(), &EditLayerModel::cellsChanged, this, &TileGridItem::onEditCells);
        connect(s, &SessionController::poseCorrectionRequested, this, [this] { update(); });
    }
    emit sessionChanged();
    onSnapshot();
}

void TileGridItem::setTool(Tool t) {
    if (m_tool == t) return;
    m_tool = t;
    emit toolChanged();
}

void TileGridItem::setBrushRadius(double r) {
    r = std::clamp(r, 0.0, 5.0);
    if (r == m_brush_radius) return;
    m_brush_radius = r;
    emit toolChanged();
}

void TileGridItem::setDisplayMode(DisplayMode m) {
    if (m == m_display_mode) return;
    m_display_mode = m;
    m_all_dirty = true;  // every tile changes colour
    emit displayModeChanged();
    update();
}

void TileGridItem::setViewScale(double s) {
    s = std::clamp(s, kMinScale, kMaxScale);
    if (s == m_scale) return;
    m_scale = s;
    m_overlay_dirty = true;
    emit viewChanged();
    update();
}

void TileGridItem::setViewX(double x) {
    if (x == m_view_x) return;
    m_view_x = x;
    emit viewChanged();
    update();
}

void TileGridItem::setViewY(double y) {
    if (y == m_view_y) return;
    m_view_y = y;
    emit viewChanged();
    update();
}

void TileGridItem::onSnapshot() {
    if (m_dragging) {
        m_snapshot_waiting = true;
        return;
    }
    MapSnapshotPtr next = m_session ? m_session->viewSnapshot() : nullptr;
    if (next == m_snapshot) return;
    MapSnapshotPtr prev = std::move(m_snapshot);
    m_snapshot = std::move(next);
    if (!m_snapshot) {
        m_all_dirty = true;
    } else if (!prev || !m_snapshot->merged->info().sameGeometry(prev->merged->info())) {
        m_all_dirty = true;
    } else if (!m_all_dirty) {
        // The tiles not shared with what we show (snapshots share their unchanged tiles).
        DirtyTiles changed = m_snapshot->merged->changedSince(prev->merged.get());
        changed.unite(m_snapshot->robot->changedSince(prev->robot.get()));
        if (changed.tileSize() != m_tile_size || changed.tilesX() != m_tiles_x ||
            changed.tilesY() != m_tiles_y) {
            m_all_dirty = true;
        } else {
            for (int ty = 0; ty < m_tiles_y; ++ty)
                for (int tx = 0; tx < m_tiles_x; ++tx)
                    if (changed.isDirty(tx, ty))
                        m_tile_dirty[static_cast<std::size_t>(ty) * m_tiles_x + tx] = 1;
        }
    }
    if (m_snapshot && !m_view_initialised && width() > 0 && height() > 0) resetView();
    m_overlay_dirty = true;
    emit mapChanged();
    emit cursorChanged();
    update();
}

void TileGridItem::onEditCells(const std::vector<WorldCell>& cells) {
    if (!m_snapshot || m_all_dirty || m_tile_dirty.empty()) {
        update();
        return;
    }
    const GridInfo& info = m_snapshot->merged->info();
    for (const WorldCell& w : cells) {
        const CellIndex c = info.fromWorldCell(w);
        if (!info.contains(c)) continue;
        m_tile_dirty[static_cast<std::size_t>(c.y / m_tile_size) * m_tiles_x + c.x / m_tile_size] =
            1;
    }
    emit cursorChanged();
    update();
}

void TileGridItem::resetView() {
    if (!m_snapshot || width() <= 0 || height() <= 0) return;
    const GridInfo& info = m_snapshot->merged->info();
    const double cells10m = 10.0 / info.resolution;
    m_scale = std::clamp(std::min(width(), height()) / cells10m, kMinScale, kMaxScale);
    m_view_x = info.origin_x;
    m_view_y = info.origin_y;
    m_view_initialised = true;
    m_overlay_dirty = true;
    emit viewChanged();
    update();
}

void TileGridItem::fitMap() {
    if (!m_snapshot || width() <= 0 || height() <= 0) return;
    const GridInfo& info = m_snapshot->merged->info();
    m_scale =
        std::clamp(std::min(width() / info.width, height() / info.height), kMinScale, kMaxScale);
    // Centre the map: the view's lower-left sits half the spare room before the origin.
    m_view_x = info.origin_x - (width() / m_scale - info.width) / 2 * info.resolution;
    m_view_y = info.origin_y - (height() / m_scale - info.height) / 2 * info.resolution;
    m_view_initialised = true;
    m_overlay_dirty = true;
    emit viewChanged();
    update();
}

void TileGridItem::geometryChange(const QRectF& n, const QRectF& o) {
    QQuickItem::geometryChange(n, o);
    if (m_snapshot && !m_view_initialised && n.width() > 0 && n.height() > 0) resetView();
    m_overlay_dirty = true;
    update();
}

QPointF TileGridItem::worldToItem(double wx, double wy) const {
    const double res = m_snapshot ? m_snapshot->merged->info().resolution : 0.05;
    return {(wx - m_view_x) / res * m_scale, height() - (wy - m_view_y) / res * m_scale};
}

QPointF TileGridItem::itemToWorld(const QPointF& p) const {
    const double res = m_snapshot ? m_snapshot->merged->info().resolution : 0.05;
    return {m_view_x + p.x() / m_scale * res, m_view_y + (height() - p.y()) / m_scale * res};
}

void TileGridItem::zoomAt(double factor, double x, double y) {
    const QPointF before = itemToWorld({x, y});
    const double s = std::clamp(m_scale * factor, kMinScale, kMaxScale);
    if (s == m_scale) return;
    m_scale = s;
    const QPointF after = itemToWorld({x, y});
    m_view_x += before.x() - after.x();
    m_view_y += before.y() - after.y();
    m_overlay_dirty = true;
    emit viewChanged();
    update();
}

void TileGridItem::panBy(double dx, double dy) {
    const double res = m_snapshot ? m_snapshot->merged->info().resolution : 0.05;
    m_view_x += dx / m_scale * res;
    m_view_y -= dy / m_scale * res;
    emit viewChanged();
    update();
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
    if (!m_snapshot || !edits()) return 0;
    return edits()->layer().get(m_snapshot->merged->info().toWorldCell({cx, cy}));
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

bool TileGridItem::applyToolToCell(CellIndex c) {
    EditLayerModel* model = strokeModel();
    if (!m_snapshot || !model || !m_snapshot->merged->info().contains(c) || isDragTool() ||
        m_tool == Tool::Pan)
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

bool TileGridItem::isDragTool() const {
    return m_tool == Tool::Line || m_tool == Tool::Rect || m_tool == Tool::Erase ||
           m_tool == Tool::Revert || m_tool == Tool::Pose;
}

int TileGridItem::applyDrag(double x0, double y0, double x1, double y1, bool alternate) {
    if (!m_snapshot || !m_session || !isDragTool()) return 0;
    const TiledGrid& robot = *m_snapshot->robot;
    const QPointF a = itemToWorld({x0, y0}), b = itemToWorld({x1, y1});
    const WorldPoint p0{a.x(), a.y()}, p1{b.x(), b.y()};
    if (m_tool == Tool::Pose) {
        // Press at the robot's real position, drag towards its heading (a short drag keeps it).
        const double theta = std::hypot(x1 - x0, y1 - y0) >= 5.0
                                 ? std::atan2(b.y() - a.y(), b.x() - a.x())
                                 : m_snapshot->pose.theta;
        m_session->correctPose(a.x(), a.y(), theta, m_snapshot->stamp);  // where it was then
        return 1;
    }
    EditLayerModel* model = m_session->editLayer();
    return model->applyChanges(
        actionChanges(operatorAction(operatorTool(m_tool), p0, p1, m_brush_radius, alternate),
                      robot, model->layer()));
}

Pose2D TileGridItem::poseFromDrag(double x0, double y0, double x1, double y1) const {
    // Pressed at the robot's real position, dragged towards its heading (a short drag keeps it).
    const QPointF a = itemToWorld({x0, y0}), b = itemToWorld({x1, y1});
    const double theta = std::hypot(x1 - x0, y1 - y0) >= 5.0
                             ? std::atan2(b.y() - a.y(), b.x() - a.x())
                             : (m_snapshot ? m_snapshot->pose.theta : 0.0);
    return {a.x(), a.y(), theta};
}

std::vector<QPointF> TileGridItem::previewSegments() const {
    if (!m_dragging) return {};
    const QPointF a = m_drag_start, b = m_drag_end;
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
    if (!m_session) return nullptr;
    return m_tool == Tool::Keepout ? m_session->keepoutLayer() : m_session->editLayer();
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
    } else if (isDragTool() && m_snapshot) {
        m_dragging = true;
        m_drag_start = m_drag_end = e->position();
        update();
    } else if (strokeModel() && m_snapshot) {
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
        update();
    } else if (m_painting) {
        const QPoint c = cellAtItemPoint(e->position().x(), e->position().y());
        const CellIndex cell{c.x(), c.y()};
        if (!(cell == m_last_cell)) paintLine(m_last_cell, cell);
        m_last_cell = cell;
    }
    m_last_pos = e->position();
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
    showWaitingSnapshot();
    e->accept();
}

void TileGridItem::mouseUngrabEvent() {
    if (m_painting && strokeModel()) strokeModel()->endStroke();
    m_dragging = m_painting = m_panning = false;  // the drag was taken away: nothing applied
    showWaitingSnapshot();
    update();
}

void TileGridItem::showWaitingSnapshot() {
    if (!m_snapshot_waiting) return;
    m_snapshot_waiting = false;
    onSnapshot();
}

void TileGridItem::hoverMoveEvent(QHoverEvent* e) {
    updateCursor(e->position());
}

void TileGridItem::hoverLeaveEvent(QHoverEvent*) {
    m_cursor_inside = false;
    emit cursorChanged();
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
    if (steps != 0.0) zoomAt(std::pow(kZoomStep, steps), e->position().x(), e->position().y());
    e->accept();
}

void TileGridItem::keyPressEvent(QKeyEvent* e) {
    const double step = std::max(20.0, std::min(width(), height()) / 10.0);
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
        case Qt::Key_Escape:
            setTool(Tool::Delete);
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

QSGNode* TileGridItem::updatePaintNode(QSGNode* old, UpdatePaintNodeData*) {
    QSGNode* root = old;
    // The software adaptation (offscreen, no GPU) has no custom geometry: overlays are painted.
    const bool software =
        window()->rendererInterface()->graphicsApi() == QSGRendererInterface::Software;
    if (!root) {
        root = new QSGNode;
        m_tiles.clear();
        m_map_transform = new QSGTransformNode;
        root->appendChildNode(m_map_transform);
        m_map_transform->appendChildNode(new QSGNode);  // tiles
        if (software) {
            root->appendChildNode(new QSGNode);  // gets the painted overlay once there is one
        } else {
            m_map_transform->appendChildNode(
                makeGeometryNode(QSGGeometry::DrawLineStrip, kTrajectoryColour));
            m_map_transform->appendChildNode(makeGeometryNode(QSGGeometry::DrawLines, kScanColour));
            m_map_transform->appendChildNode(
                makeGeometryNode(QSGGeometry::DrawTriangles, kRobotColour));
            root->appendChildNode(makeGeometryNode(QSGGeometry::DrawLines, kGridLineColour));
            root->appendChildNode(makeGeometryNode(QSGGeometry::DrawLines, kPreviewColour));
        }
        m_all_dirty = true;
        m_overlay_dirty = true;
    }
    QSGNode* tile_parent = m_map_transform->childAtIndex(kTileParent);
    if (!m_snapshot) {
        clearTiles(tile_parent);
        return root;
    }

    const TiledGrid& h = *m_snapshot->merged;
    const TiledGrid& g = *m_snapshot->robot;
    const GridInfo& info = h.info();
    const EditLayer* layer = edits() ? &edits()->layer() : nullptr;
    const EditLayer* keepout = m_session ? &m_session->keepoutLayer()->layer() : nullptr;

    if (m_all_dirty || !info.sameGeometry(m_tile_geometry)) {
        // New geometry: rebuild the tile nodes.
        clearTiles(tile_parent);
        m_tile_geometry = info;
        m_tiles_x = (info.width + m_tile_size - 1) / m_tile_size;
        m_tiles_y = (info.height + m_tile_size - 1) / m_tile_size;
        m_tiles.resize(static_cast<std::size_t>(m_tiles_x) * m_tiles_y, nullptr);
        m_tile_dirty.assign(m_tiles.size(), 1);
        m_all_dirty = false;
    }

    DirtyTiles layout(info.width, info.height, m_tile_size);
    int uploads = 0;
    for (int ty = 0; ty < m_tiles_y; ++ty) {
        for (int tx = 0; tx < m_tiles_x; ++tx) {
            const std::size_t i = static_cast<std::size_t>(ty) * m_tiles_x + tx;
            if (!m_tile_dirty[i]) continue;
            m_tile_dirty[i] = 0;
            const CellRect r = layout.tileRect(tx, ty);
            QSGSimpleTextureNode*& tile = m_tiles[i];
            QSGTexture* tex = window()->createTextureFromImage(
                renderTile(g, h, layer, r, keepout, static_cast<TileMode>(m_display_mode)));
            tex->setFiltering(QSGTexture::Nearest);
            if (!tile) {
                // A node enters the tree with its texture (the software renderer needs one).
                tile = new QSGSimpleTextureNode;
                tile->setFiltering(QSGTexture::Nearest);
                tile->setTexture(tex);
                tile->setOwnsTexture(true);
                tile->setRect(QRectF(r.x0, info.height - r.y1, r.width(), r.height()));
                tile_parent->appendChildNode(tile);
            } else {
                replaceTexture(tile, tex);
            }
            ++uploads;
        }
    }
    if (uploads) {
        m_tile_uploads += uploads;
        QMetaObject::invokeMethod(this, &TileGridItem::tileUploadsChanged, Qt::QueuedConnection);
    }

    // Pan and zoom: map units (1 per cell, y down from the top row) to item pixels.
    const double vcx = (m_view_x - info.origin_x) / info.resolution;
    const double vcy = (m_view_y - info.origin_y) / info.resolution;
    QMatrix4x4 m;
    m.translate(static_cast<float>(-vcx * m_scale),
                static_cast<float>(height() - (info.height - vcy) * m_scale));
    m.scale(static_cast<float>(m_scale), static_cast<float>(m_scale));
    m_map_transform->setMatrix(m);

    auto toMap = [&](double wx, double wy) {
        return QPointF((wx - info.origin_x) / info.resolution,
                       info.height - (wy - info.origin_y) / info.resolution);
    };
    // Overlays in map units: trajectory, scan hits as small crosses of a fixed screen size, and
    // the robot as a triangle 0.55 m long pointing along its heading.
    std::vector<QPointF> trajectory, scan, robot, lines;
    if (m_overlay_dirty || software) {
        if (m_snapshot->trajectory) {
            trajectory.reserve(m_snapshot->trajectory->size());
            for (const TimedPose& p : *m_snapshot->trajectory)
                trajectory.push_back(toMap(p.pose.x, p.pose.y));
        }
        const double k = std::max(0.5, 2.5 / m_scale);
        scan.reserve(m_snapshot->scan_points.size() * 4);
        for (const auto& [x, y] : m_snapshot->scan_points) {
            const QPointF c = toMap(x, y);
            scan.insert(scan.end(), {c + QPointF(-k, 0), c + QPointF(k, 0), c + QPointF(0, -k),
                                     c + QPointF(0, k)});
        }
        const Pose2D& p = m_snapshot->pose;
        auto at = [&](double fx, double fy) {
            return toMap(p.x + std::cos(p.theta) * fx - std::sin(p.theta) * fy,
                         p.y + std::sin(p.theta) * fx + std::cos(p.theta) * fy);
        };
        robot = {at(0.35, 0), at(-0.2, 0.2), at(-0.2, -0.2)};
    }
    // Grid lines in item pixels, only when zoomed in far enough to see single cells.
    if (gridLinesVisible()) {
        const int cx0 = static_cast<int>(std::floor(vcx)),
                  cx1 = static_cast<int>(std::ceil(vcx + width() / m_scale));
        const int cy0 = static_cast<int>(std::floor(vcy)),
                  cy1 = static_cast<int>(std::ceil(vcy + height() / m_scale));
        for (int cx = std::max(0, cx0); cx <= std::min(info.width, cx1); ++cx) {
            const double x = (cx - vcx) * m_scale;
            lines.insert(lines.end(), {QPointF(x, 0), QPointF(x, height())});
        }
        for (int cy = std::max(0, cy0); cy <= std::min(info.height, cy1); ++cy) {
            const double y = height() - (cy - vcy) * m_scale;
            lines.insert(lines.end(), {QPointF(0, y), QPointF(width(), y)});
        }
    }

    if (!software) {
        if (m_overlay_dirty) {
            setPoints(static_cast<QSGGeometryNode*>(m_map_transform->childAtIndex(kTrajectory)),
                      trajectory);
            setPoints(static_cast<QSGGeometryNode*>(m_map_transform->childAtIndex(kScan)), scan);
            setPoints(static_cast<QSGGeometryNode*>(m_map_transform->childAtIndex(kRobot)), robot);
        }
        setPoints(static_cast<QSGGeometryNode*>(root->childAtIndex(kGridLines)), lines);
        setPoints(static_cast<QSGGeometryNode*>(root->childAtIndex(kPreview)), previewSegments());
    } else {
        // One item-sized image, painted through the same transform.
        const QSize size(std::max(1, static_cast<int>(width())),
                         std::max(1, static_cast<int>(height())));
        QImage img(size, QImage::Format_ARGB32_Premultiplied);
        img.fill(Qt::transparent);
        QPainter painter(&img);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(kGridLineColour, 1));
        for (std::size_t i = 0; i + 1 < lines.size(); i += 2)
            painter.drawLine(lines[i], lines[i + 1]);
        painter.setTransform(m.toTransform());
        painter.setPen(QPen(kTrajectoryColour, 1.5 / m_scale));
        painter.drawPolyline(trajectory.data(), static_cast<int>(trajectory.size()));
        painter.setPen(QPen(kScanColour, 1.2 / m_scale));
        for (std::size_t i = 0; i + 1 < scan.size(); i += 2) painter.drawLine(scan[i], scan[i + 1]);
        painter.setPen(Qt::NoPen);
        painter.setBrush(kRobotColour);
        painter.drawPolygon(robot.data(), static_cast<int>(robot.size()));
        painter.end();
        QSGNode* holder = root->childAtIndex(kGridLines);
        auto* node = static_cast<QSGSimpleTextureNode*>(holder->firstChild());
        QSGTexture* texture = window()->createTextureFromImage(img);
        if (!node) {
            node = new QSGSimpleTextureNode;  // added with its texture: none may be textureless
            node->setTexture(texture);
            node->setOwnsTexture(true);
            holder->appendChildNode(node);
        } else {
            replaceTexture(node, texture);
        }
        node->setRect(0, 0, size.width(), size.height());
    }
    m_overlay_dirty = false;
    return root;
}

}  // namespace augmap
