#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QPointF>

namespace augmap {

// What part of the map a view shows: zoom (item pixels per cell) and the world point at the
// view's lower-left corner. Views given the same camera show the same area (the side-by-side
// panes); the maths from item points to world points lives here, apart from any drawing.
class MapCamera : public QObject {
    Q_OBJECT
    QML_ELEMENT
    Q_PROPERTY(double scale READ scale WRITE setScale NOTIFY changed)  // px per cell
    Q_PROPERTY(double viewX READ viewX WRITE setViewX NOTIFY changed)  // world x at the left
    Q_PROPERTY(double viewY READ viewY WRITE setViewY NOTIFY changed)  // world y at the bottom
    // True once a view framed the map (a second view on this camera keeps that framing).
    Q_PROPERTY(bool framed READ framed NOTIFY changed)

public:
    explicit MapCamera(QObject* parent = nullptr) : QObject(parent) {}

    double scale() const { return m_scale; }
    void setScale(double s);
    double viewX() const { return m_view_x; }
    void setViewX(double x);
    double viewY() const { return m_view_y; }
    void setViewY(double y);
    bool framed() const { return m_framed; }

    // World point under item point p of a view `height` px high, on a map of `resolution`.
    QPointF itemToWorld(QPointF p, double height, double resolution) const;
    // Item point of world point w.
    QPointF worldToItem(QPointF w, double height, double resolution) const;
    // Zooms by `factor` about item point p (the world point under it stays put).
    void zoomAt(double factor, QPointF p, double height, double resolution);
    // Moves by (dx, dy) item pixels (positive dx shows more to the right).
    void panBy(double dx, double dy, double resolution);
    // Shows the world rectangle [x0, x1] x [y0, y1] in a width x height view: whole and centred
    // (fit), or from its lower-left corner at `scale` (setScale first, then frameFrom).
    void fit(double x0, double y0, double x1, double y1, double width, double height,
             double resolution);
    void frameFrom(double x0, double y0, double scale);

    static constexpr double kZoomStep = 1.25;
    static constexpr double kMinScale = 0.02, kMaxScale = 64.0;

signals:
    void changed();

private:
    double m_scale = 4.0;
    double m_view_x = 0.0, m_view_y = 0.0;
    bool m_framed = false;
};

}  // namespace augmap
