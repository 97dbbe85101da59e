#include "grid/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace augmap {

namespace {
void checkGeometry(const GridInfo& info) {
    const std::string error = info.geometryError();
    if (!error.empty()) throw std::invalid_argument("OccupancyGrid: " + error);
}
}  // namespace

OccupancyGrid::OccupancyGrid(const GridInfo& info, std::int8_t fill, int tile_size)
    : m_info(info), m_dirty((checkGeometry(info), info.width), info.height, tile_size) {
    m_data.assign(info.cellCount(), fill);
    m_dirty.markAll();
}

void OccupancyGrid::set(CellIndex c, std::int8_t v) {
    auto& cell = m_data[m_info.index(c)];
    if (cell != v) {
        cell = v;
        m_dirty.markCell(c);
    }
}

std::int8_t OccupancyGrid::valueAtWorld(double x, double y) const {
    const CellIndex c = m_info.worldToCell(x, y);
    return m_info.contains(c) ? at(c) : kUnknown;
}

OccupancyGrid OccupancyGrid::reembedded(const GridInfo& info, std::int8_t fill) const {
    if (std::abs(info.resolution - m_info.resolution) > 1e-12)
        throw std::invalid_argument("OccupancyGrid::reembedded: resolution differs");
    OccupancyGrid out(info, fill, m_dirty.tileSize());
    // Offset of the old grid inside the new one, in whole cells (nearest).
    const int dx =
        static_cast<int>(std::lround((m_info.origin_x - info.origin_x) / info.resolution));
    const int dy =
        static_cast<int>(std::lround((m_info.origin_y - info.origin_y) / info.resolution));
    const int x0 = std::max(0, dx), x1 = std::min(info.width, dx + m_info.width);
    if (x1 <= x0) return out;
    for (int y = std::max(0, dy); y < std::min(info.height, dy + m_info.height); ++y) {
        std::memcpy(&out.m_data[info.index({x0, y})], &m_data[m_info.index({x0 - dx, y - dy})],
                    static_cast<std::size_t>(x1 - x0));
    }
    return out;
}

}  // namespace augmap
