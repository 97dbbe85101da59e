#include "map_camera.h"

#include <algorithm>

namespace augmap {

void MapCamera::setScale(double s) {
    s = std::clamp(s, kMinScale, kMaxScale);
    if (s == m_scale) return;
    m_scale = s;
    emit changed();
}

void MapCamera::setViewX(double x) {
    if (x == m_view_x) return;
    m_view_x = x;
    emit changed();
}

void MapCamera::setViewY(double y) {
    if (y == m_view_y) return;
    m_view_y = y;
    emit changed();
}

QPointF MapCamera::itemToWorld(QPointF p, double height, double res) const {
    return {m_view_x + p.x() / m_scale * res, m_view_y + (height - p.y()) / m_scale * res};
}

QPointF MapCamera::worldToItem(QPointF w, double height, double res) const {
    return {(w.x() - m_view_x) / res * m_scale, height - (w.y() - m_view_y) / res * m_scale};
}

void MapCamera::zoomAt(double factor, QPointF p, double height, double res) {
    const QPointF before = itemToWorld(p, height, res);
    const double s = std::clamp(m_scale * factor, kMinScale, kMaxScale);
    if (s == m_scale) return;
    m_scale = s;
    const QPointF after = itemToWorld(p, height, res);
    m_view_x += before.x() - after.x();
    m_view_y += before.y() - after.y();
    emit changed();
}

void MapCamera::panBy(double dx, double dy, double res) {
    if (dx == 0.0 && dy == 0.0) return;
    m_view_x += dx / m_scale * res;
    m_view_y -= dy / m_scale * res;
    emit changed();
}

void MapCamera::fit(double x0, double y0, double x1, double y1, double width, double height,
                    double res) {
    const double cw = std::max(res, x1 - x0) / res, ch = std::max(res, y1 - y0) / res;
    m_scale = std::clamp(std::min(width / cw, height / ch), kMinScale, kMaxScale);
    // Centred: the view's lower-left sits half the spare room before the rectangle.
    m_view_x = x0 - (width / m_scale - cw) / 2 * res;
    m_view_y = y0 - (height / m_scale - ch) / 2 * res;
    m_framed = true;
    emit changed();
}

void MapCamera::frameFrom(double x0, double y0, double scale) {
    m_scale = std::clamp(scale, kMinScale, kMaxScale);
    m_view_x = x0;
    m_view_y = y0;
    m_framed = true;
    emit changed();
}

}  // namespace augmap
