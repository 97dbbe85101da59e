#include "slam/graph/graph_map.h"

#include <cmath>

#include "grid/line_raster.h"

namespace augmap {

namespace {
std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
}
}  // namespace

GraphMap::GraphMap(double resolution, double occ_thresh) : m_res(resolution), m_thr(occ_thresh) {}

void GraphMap::touch(std::int64_t tx, std::int64_t ty) {
    if (m_x1 <= m_x0) {
        m_x0 = tx;
        m_y0 = ty;
        m_x1 = tx + 1;
        m_y1 = ty + 1;
    } else {
        m_x0 = std::min(m_x0, tx);
        m_y0 = std::min(m_y0, ty);
        m_x1 = std::max(m_x1, tx + 1);
        m_y1 = std::max(m_y1, ty + 1);
    }
    m_dirty.insert({tx, ty});
}

GraphMap::Tile& GraphMap::tileFor(std::int64_t tx, std::int64_t ty) {
    std::unique_ptr<Tile>& t = m_tiles[key(tx, ty)];
    if (!t) t = std::make_unique<Tile>();
    touch(tx, ty);
    return *t;
}

void GraphMap::draw(const NodeScan& s, const Pose2D& pose, int sign) {
    const double c = std::cos(pose.theta), sn = std::sin(pose.theta), inv = 1.0 / m_res;
    auto cellOf = [&](const Point2& p) {
        return CellIndex{static_cast<int>(std::floor((pose.x + c * p.x - sn * p.y) * inv)),
                         static_cast<int>(std::floor((pose.y + sn * p.x + c * p.y) * inv))};
    };
    const CellIndex origin = cellOf(s.laser);
    std::vector<CellIndex> ray;
    Tile* cur = nullptr;
    std::int64_t ctx = 0, cty = 0;
    auto add = [&](CellIndex cell, bool hit) {
        const std::int64_t tx = floorDiv(cell.x, kTile), ty = floorDiv(cell.y, kTile);
        if (!cur || tx != ctx || ty != cty) {
            cur = &tileFor(tx, ty);
            ctx = tx;
            cty = ty;
        }
        const std::size_t i =
            static_cast<std::size_t>((cell.y - ty * kTile) * kTile + (cell.x - tx * kTile));
        cur->visits[i] =
            static_cast<std::uint32_t>(static_cast<std::int64_t>(cur->visits[i]) + sign);
        if (hit)
            cur->hits[i] =
                static_cast<std::uint32_t>(static_cast<std::int64_t>(cur->hits[i]) + sign);
    };
    for (std::size_t k = 0; k < s.ends.size(); ++k) {
        const CellIndex end = cellOf(s.ends[k]);
        traceRay(origin, end, ray);
        for (const CellIndex& cell : ray) add(cell, false);
        if (s.hit[k]) add(end, true);
    }
}

void GraphMap::setForced(std::unordered_map<WorldCell, std::int8_t, WorldCellHash> forced) {
    for (const auto& [cell, v] : m_forced) touch(floorDiv(cell.x, kTile), floorDiv(cell.y, kTile));
    m_forced = std::move(forced);
    for (const auto& [cell, v] : m_forced) touch(floorDiv(cell.x, kTile), floorDiv(cell.y, kTile));
}

std::int8_t GraphMap::value(const Tile* t, int local) const {
    if (!t) return kUnknown;
    const std::uint32_t v = t->visits[static_cast<std::size_t>(local)];
    if (v == 0) return kUnknown;
    const double p = static_cast<double>(t->hits[static_cast<std::size_t>(local)]) / v;
    if (p < m_thr) return static_cast<std::int8_t>(std::lround(59.0 * p / m_thr));
    return static_cast<std::int8_t>(
        std::min<long>(100, 60 + std::lround(40.0 * (p - m_thr) / std::max(1e-9, 1.0 - m_thr))));
}

OccupancyGrid GraphMap::render() const {
    const GridInfo info{
        m_res, static_cast<double>(m_x0 * kTile) * m_res, static_cast<double>(m_y0 * kTile) * m_res,
        static_cast<int>((m_x1 - m_x0) * kTile), static_cast<int>((m_y1 - m_y0) * kTile)};
    std::vector<std::pair<std::int64_t, std::int64_t>> todo;
    if (!m_cache.info().sameGeometry(info) || m_cache.data().size() != info.cellCount()) {
        m_cache = OccupancyGrid(info, kUnknown);
        for (std::int64_t ty = m_y0; ty < m_y1; ++ty)
            for (std::int64_t tx = m_x0; tx < m_x1; ++tx) todo.push_back({tx, ty});
    } else {
        todo.assign(m_dirty.begin(), m_dirty.end());
    }
    m_dirty.clear();
    auto& d = m_cache.mutableData();
    for (const auto& [tx, ty] : todo) {
        auto it = m_tiles.find(key(tx, ty));
        const Tile* t = it == m_tiles.end() ? nullptr : it->second.get();
        for (int cy = 0; cy < kTile; ++cy) {
            const std::size_t row = static_cast<std::size_t>((ty - m_y0) * kTile + cy) *
                                        static_cast<std::size_t>(info.width) +
                                    static_cast<std::size_t>((tx - m_x0) * kTile);
            for (int cx = 0; cx < kTile; ++cx) {
                std::int8_t v = value(t, cy * kTile + cx);
                if (!m_forced.empty()) {
                    auto f = m_forced.find({tx * kTile + cx, ty * kTile + cy});
                    if (f != m_forced.end()) v = f->second >= kOccupiedThreshold ? 100 : 0;
                }
                d[row + static_cast<std::size_t>(cx)] = v;
            }
        }
    }
    m_last_rendered = todo.size();
    return m_cache;
}

}  // namespace augmap
