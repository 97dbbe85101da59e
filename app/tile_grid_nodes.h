#pragma once

#include <QColor>
#include <QImage>
#include <QMatrix4x4>
#include <QPointF>
#include <QSGGeometry>
#include <QSGNode>
#include <QSGTransformNode>

#include <array>
#include <vector>

class QPainter;
class QQuickWindow;
class QSGGeometryNode;
class QSGSimpleTextureNode;

namespace augmap {

// The scene-graph nodes of the tile grid (render thread only, in updatePaintNode). Each kind of
// content has its own node class; the item keeps typed pointers, never child indices.

// The map's texture tiles (map units: one per cell, y down from the top row). Tiles get their
// images ready-made (coloured on the GUI thread); this node only uploads them.
class TileLayerNode : public QSGNode {
public:
    explicit TileLayerNode(bool software);
    // Drops every tile and makes room for `count` (a new map geometry).
    void reset(int count);
    int count() const { return static_cast<int>(m_tiles.size()); }
    // Uploads `image` as tile `index`, drawn over `rect` (map units).
    void setTile(QQuickWindow* window, int index, const QImage& image, const QRectF& rect);
    // Places the tiles: `m` takes map units to item pixels. With the GPU scene graph it is a
    // transform node's matrix (panning moves no tile); the software renderer draws a nested
    // transform node from the window's origin, not the item's, so there each tile gets its
    // rect in item pixels.
    void place(const QMatrix4x4& m);
    // Software adaptation: draws the tiles' images with `t` (map units to item pixels).
    void paint(QPainter& painter, const QTransform& t) const;

private:
    std::vector<QImage> m_images;             // software: the tiles, painted into the overlay image
    QSGNode* m_parent;                        // of the tiles: this, or the transform
    QSGTransformNode* m_transform = nullptr;  // GPU only
    std::vector<QSGSimpleTextureNode*> m_tiles;  // owned by the scene graph (children)
    std::vector<QRectF> m_rects;                 // map units
};

// What the overlay draws, in item pixels: one list of points per layer.
struct OverlayShapes {
    enum Layer {
        Trajectory,
        Scan,
        Robot,
        GridLines,
        AxisX,
        AxisY,
        ClosureAutomatic,  // loop closures found by the graph mapper
        ClosureManual,     // the operator's
        Preview,
        Brush,
        Measure,
        Count
    };
    std::array<std::vector<QPointF>, Count> points;
    // How each layer's points are drawn and in what colour.
    static QSGGeometry::DrawingMode mode(Layer l);
    static QColor colour(Layer l);
    static float lineWidth(Layer l);
};

// The overlay with the GPU scene graph: one geometry node per layer.
class OverlayNode : public QSGNode {
public:
    OverlayNode();
    void update(const OverlayShapes& shapes);

private:
    std::array<QSGGeometryNode*, OverlayShapes::Count> m_layers{};
};

// The software adaptation (no custom geometry there): one painted image of the tiles and the
// overlay (its nested texture nodes would be drawn from the window's origin, not the item's).
class SoftwareOverlayNode : public QSGNode {
public:
    void update(QQuickWindow* window, const OverlayShapes& shapes, QSize size,
                const TileLayerNode& tiles, const QTransform& map_to_item);

private:
    QSGSimpleTextureNode* m_image = nullptr;
};

// The item's root: the tile layer below, the overlay (GPU or software) above.
class TileGridRootNode : public QSGNode {
public:
    explicit TileGridRootNode(bool software);
    TileLayerNode* tiles() const { return m_tiles; }
    bool software() const { return m_software != nullptr; }
    // Draws `shapes` with whichever overlay this root has.
    void updateOverlay(QQuickWindow* window, const OverlayShapes& shapes, QSize size,
                       const QMatrix4x4& map_to_item);

private:
    TileLayerNode* m_tiles;
    OverlayNode* m_overlay = nullptr;
    SoftwareOverlayNode* m_software = nullptr;
};

}  // namespace augmap
