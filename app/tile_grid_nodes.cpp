#include "tile_grid_nodes.h"

#include <QPainter>
#include <QQuickWindow>
#include <QSGFlatColorMaterial>
#include <QSGGeometryNode>
#include <QSGSimpleTextureNode>

namespace augmap {

namespace {

// Gives an owning texture node a new texture and deletes the old one.
void replaceTexture(QSGSimpleTextureNode* node, QSGTexture* texture) {
    QSGTexture* old = node->texture();
    node->setOwnsTexture(false);  // setTexture must not delete it while we swap
    node->setTexture(texture);
    node->setOwnsTexture(true);
    delete old;
}

// A texture node that enters the tree with its texture (the software renderer needs one).
QSGSimpleTextureNode* makeTextureNode(QSGTexture* texture) {
    auto* node = new QSGSimpleTextureNode;
    node->setFiltering(QSGTexture::Linear);
    node->setTexture(texture);
    node->setOwnsTexture(true);
    return node;
}

}  // namespace

TileLayerNode::TileLayerNode(bool software) : m_parent(this) {
    if (!software) {
        m_transform = new QSGTransformNode;
        appendChildNode(m_transform);
        m_parent = m_transform;
    }
}

void TileLayerNode::reset(int count) {
    while (QSGNode* n = m_parent->firstChild()) {
        m_parent->removeChildNode(n);
        delete n;  // and its texture
    }
    m_tiles.assign(static_cast<std::size_t>(count), nullptr);
    m_rects.assign(static_cast<std::size_t>(count), QRectF());
    m_images.assign(static_cast<std::size_t>(count), QImage());
}

void TileLayerNode::place(const QMatrix4x4& m) {
    if (m_transform) m_transform->setMatrix(m);
}

void TileLayerNode::paint(QPainter& painter, const QTransform& t) const {
    painter.save();
    painter.setTransform(t);
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    for (std::size_t i = 0; i < m_images.size(); ++i)
        if (!m_images[i].isNull()) painter.drawImage(m_rects[i], m_images[i]);
    painter.restore();
}

void TileLayerNode::setTile(QQuickWindow* window, int index, const QImage& image,
                            const QRectF& rect) {
    m_rects[static_cast<std::size_t>(index)] = rect;
    if (!m_transform) {
        m_images[static_cast<std::size_t>(index)] = image;
        return;
    }
    // Not QQuickWindow::TextureIsOpaque: with it the RHI renderer drew the translucent grid lines
    // of the overlay nowhere over the tiles (tst_map_view test_gridLinesAfterWheelZoom under xcb).
    QSGTexture* texture = window->createTextureFromImage(image);
    texture->setFiltering(QSGTexture::Nearest);
    QSGSimpleTextureNode*& tile = m_tiles[static_cast<std::size_t>(index)];
    if (!tile) {
        tile = makeTextureNode(texture);
        tile->setFiltering(QSGTexture::Nearest);
        m_parent->appendChildNode(tile);
    } else {
        replaceTexture(tile, texture);
    }
    tile->setRect(rect);
}

QSGGeometry::DrawingMode OverlayShapes::mode(Layer l) {
    switch (l) {
        case Trajectory:
        case Brush:
            return QSGGeometry::DrawLineStrip;
        case Robot:
            return QSGGeometry::DrawTriangles;
        default:
            return QSGGeometry::DrawLines;
    }
}

QColor OverlayShapes::colour(Layer l) {
    switch (l) {
        case Trajectory:
            return QColor(255, 143, 0);
        case Scan:
            return QColor(0, 172, 193);  // cyan: never mistaken for deleted (red) cells
        case Robot:
            return QColor(46, 125, 50);
        case GridLines:
            return QColor(120, 144, 156, 110);
        case AxisX:
            return QColor(229, 57, 53);  // x red, y green, as in RViz
        case AxisY:
            return QColor(67, 160, 71);
        case Preview:
            return QColor(255, 111, 0);
        case Brush:
            return QColor(33, 33, 33, 200);
        case Measure:
            return QColor(216, 27, 96);
        case ClosureAutomatic:
            return QColor(30, 136, 229);  // blue
        case ClosureManual:
            return QColor(142, 36, 170);  // purple: the operator's
        case Count:
            break;
    }
    return Qt::black;
}

float OverlayShapes::lineWidth(Layer l) {
    return l == AxisX || l == AxisY || l == Measure || l == ClosureAutomatic || l == ClosureManual
               ? 2.0f
               : 1.5f;
}

OverlayNode::OverlayNode() {
    for (int i = 0; i < OverlayShapes::Count; ++i) {
        const auto layer = static_cast<OverlayShapes::Layer>(i);
        auto* node = new QSGGeometryNode;
        auto* geometry = new QSGGeometry(QSGGeometry::defaultAttributes_Point2D(), 0);
        geometry->setDrawingMode(OverlayShapes::mode(layer));
        geometry->setLineWidth(OverlayShapes::lineWidth(layer));
        node->setGeometry(geometry);
        node->setFlag(QSGNode::OwnsGeometry);
        auto* material = new QSGFlatColorMaterial;
        material->setColor(OverlayShapes::colour(layer));
        node->setMaterial(material);
        node->setFlag(QSGNode::OwnsMaterial);
        appendChildNode(node);
        m_layers[static_cast<std::size_t>(i)] = node;
    }
}

void OverlayNode::update(const OverlayShapes& shapes) {
    for (std::size_t i = 0; i < m_layers.size(); ++i) {
        const std::vector<QPointF>& pts = shapes.points[i];
        QSGGeometry* g = m_layers[i]->geometry();
        if (pts.empty() && g->vertexCount() == 0) continue;
        g->allocate(static_cast<int>(pts.size()));
        QSGGeometry::Point2D* v = g->vertexDataAsPoint2D();
        for (std::size_t k = 0; k < pts.size(); ++k)
            v[k].set(static_cast<float>(pts[k].x()), static_cast<float>(pts[k].y()));
        m_layers[i]->markDirty(QSGNode::DirtyGeometry);
    }
}

void SoftwareOverlayNode::update(QQuickWindow* window, const OverlayShapes& shapes, QSize size,
                                 const TileLayerNode& tiles, const QTransform& map_to_item) {
    QImage img(size, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter painter(&img);
    tiles.paint(painter, map_to_item);
    painter.setRenderHint(QPainter::Antialiasing);
    for (int i = 0; i < OverlayShapes::Count; ++i) {
        const auto layer = static_cast<OverlayShapes::Layer>(i);
        const std::vector<QPointF>& p = shapes.points[static_cast<std::size_t>(i)];
        if (p.empty()) continue;
        const QColor c = OverlayShapes::colour(layer);
        const int n = static_cast<int>(p.size());
        switch (OverlayShapes::mode(layer)) {
            case QSGGeometry::DrawLineStrip:
                painter.setPen(QPen(c, OverlayShapes::lineWidth(layer)));
                painter.drawPolyline(p.data(), n);
                break;
            case QSGGeometry::DrawTriangles:
                painter.setPen(Qt::NoPen);
                painter.setBrush(c);
                for (int k = 0; k + 2 < n; k += 3)
                    painter.drawPolygon(&p[static_cast<std::size_t>(k)], 3);
                painter.setBrush(Qt::NoBrush);
                break;
            default:
                // Grid lines crisp (no antialiasing: one pixel wide on the pixel grid).
                painter.setRenderHint(QPainter::Antialiasing, layer != OverlayShapes::GridLines);
                painter.setPen(QPen(
                    c, layer == OverlayShapes::GridLines ? 1.0 : OverlayShapes::lineWidth(layer)));
                for (int k = 0; k + 1 < n; k += 2)
                    painter.drawLine(p[static_cast<std::size_t>(k)],
                                     p[static_cast<std::size_t>(k) + 1]);
                painter.setRenderHint(QPainter::Antialiasing);
                break;
        }
    }
    painter.end();
    QSGTexture* texture = window->createTextureFromImage(img);
    if (!m_image) {
        m_image = makeTextureNode(texture);
        m_image->setFiltering(QSGTexture::Linear);
        appendChildNode(m_image);
    } else {
        replaceTexture(m_image, texture);
    }
    m_image->setRect(0, 0, size.width(), size.height());
    m_image->markDirty(QSGNode::DirtyMaterial | QSGNode::DirtyGeometry);
}

TileGridRootNode::TileGridRootNode(bool software) : m_tiles(new TileLayerNode(software)) {
    appendChildNode(m_tiles);
    if (software) {
        m_software = new SoftwareOverlayNode;
        appendChildNode(m_software);
    } else {
        m_overlay = new OverlayNode;
        appendChildNode(m_overlay);
    }
}

void TileGridRootNode::updateOverlay(QQuickWindow* window, const OverlayShapes& shapes, QSize size,
                                     const QMatrix4x4& map_to_item) {
    if (m_overlay)
        m_overlay->update(shapes);
    else
        m_software->update(window, shapes, size, *m_tiles, map_to_item.toTransform());
}

}  // namespace augmap
