#include "sim/world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace augmap {

void World::add(Obstacle o) {
    if (!o.id.empty() && find(o.id))
        throw std::invalid_argument("duplicate obstacle id '" + o.id + "'");
    if (o.footprint.size() < 3)
        throw std::invalid_argument("obstacle '" + o.id + "' needs at least 3 vertices");
    m_obstacles.push_back(std::move(o));
    ++m_revision;
}

const Obstacle* World::find(const std::string& id) const {
    const auto it = std::find_if(m_obstacles.begin(), m_obstacles.end(),
                                 [&](const Obstacle& o) { return o.id == id; });
    return it == m_obstacles.end() ? nullptr : &*it;
}

std::vector<Obstacle>::iterator World::locate(const std::string& id) {
    const auto it = std::find_if(m_obstacles.begin(), m_obstacles.end(),
                                 [&](const Obstacle& o) { return o.id == id; });
    if (it == m_obstacles.end()) throw std::invalid_argument("no obstacle '" + id + "'");
    return it;
}

void World::moveObstacle(const std::string& id, const Eigen::Vector2d& to, double rotate) {
    Obstacle& o = *locate(id);
    const Eigen::Vector2d pivot = polygonCentroid(o.footprint);
    const Eigen::Vector2d shift = to - pivot;
    o.footprint = transformPolygon(o.footprint, pivot, rotate, shift);
    if (o.seen_footprint)
        o.seen_footprint = transformPolygon(*o.seen_footprint, pivot, rotate, shift);
    ++m_revision;
}

void World::removeObstacle(const std::string& id) {
    m_obstacles.erase(locate(id));
    ++m_revision;
}

std::vector<Segment2d> World::visibleSegments(double height) const {
    std::vector<Segment2d> out;
    for (const Obstacle& o : m_obstacles) {
        if (!o.visibleAt(height)) continue;
        const Polygon2d& p = o.seenFootprint();
        for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p[i], p[(i + 1) % p.size()]});
    }
    return out;
}

Bounds2d World::bounds() const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Bounds2d b{{inf, inf}, {-inf, -inf}};
    const auto extend = [&](const Polygon2d& p) {
        for (const Eigen::Vector2d& v : p) {
            b.min = b.min.cwiseMin(v);
            b.max = b.max.cwiseMax(v);
        }
    };
    for (const Obstacle& o : m_obstacles) {
        extend(o.footprint);
        if (o.seen_footprint) extend(*o.seen_footprint);
    }
    for (const Polygon2d& p : m_interior) extend(p);
    return b.valid() ? b : Bounds2d{};
}

Polygon2d wallPolygon(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness) {
    const Eigen::Vector2d d = b - a;
    const double len = d.norm();
    const Eigen::Vector2d n =
        len > 0.0 ? Eigen::Vector2d(-d.y() / len, d.x() / len) : Eigen::Vector2d(0.0, 1.0);
    const Eigen::Vector2d h = 0.5 * thickness * n;
    return {a - h, b - h, b + h, a + h};
}

Polygon2d boxPolygon(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double yaw) {
    const Eigen::Rotation2Dd r(yaw);
    const Eigen::Vector2d h = 0.5 * size;
    Polygon2d p;
    for (const Eigen::Vector2d& c :
         {Eigen::Vector2d(-h.x(), -h.y()), Eigen::Vector2d(h.x(), -h.y()),
          Eigen::Vector2d(h.x(), h.y()), Eigen::Vector2d(-h.x(), h.y())})
        p.push_back(center + r * c);
    return p;
}

Eigen::Vector2d polygonCentroid(const Polygon2d& p) {
    double area2 = 0.0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& a = p[i];
        const Eigen::Vector2d& b = p[(i + 1) % p.size()];
        const double cross = a.x() * b.y() - b.x() * a.y();
        area2 += cross;
        c += cross * (a + b);
    }
    if (std::abs(area2) < 1e-12) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const Eigen::Vector2d& v : p) mean += v;
        return p.empty() ? mean : Eigen::Vector2d(mean / static_cast<double>(p.size()));
    }
    return c / (3.0 * area2);
}

Polygon2d transformPolygon(const Polygon2d& p, const Eigen::Vector2d& pivot, double angle,
                           const Eigen::Vector2d& shift) {
    const Eigen::Rotation2Dd r(angle);
    Polygon2d out;
    out.reserve(p.size());
    for (const Eigen::Vector2d& v : p) out.push_back(pivot + r * (v - pivot) + shift);
    return out;
}

std::optional<double> castRay(const std::vector<Segment2d>& segments, const Eigen::Vector2d& origin,
                              const Eigen::Vector2d& dir, double max_range) {
    double best = std::numeric_limits<double>::infinity();
    for (const Segment2d& s : segments) {
        // origin + t * dir == a + u * (b - a), t > 0, u in [0, 1]
        const Eigen::Vector2d e = s.b - s.a;
        const double denom = dir.x() * e.y() - dir.y() * e.x();
        if (std::abs(denom) < 1e-12) continue;  // parallel
        const Eigen::Vector2d w = s.a - origin;
        const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
        if (t <= 1e-9 || t >= best) continue;
        const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
        if (u < 0.0 || u > 1.0) continue;
        best = t;
    }
    if (best > max_range) return std::nullopt;
    return best;
}

bool pointInPolygon(const Polygon2d& poly, const Eigen::Vector2d& p) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

}  // namespace augmap
