#include "grid/tiled_grid.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace augmap {

TiledGrid::TiledGrid(const OccupancyGrid& grid, const TiledGrid* previous, int tile_size)
    : m_info(grid.info()), m_tile(tile_size) {
    if (tile_size <= 0) throw std::invalid_argument("TiledGrid: tile size must be positive");
    m_tx = (m_info.width + tile_size - 1) / tile_size;
    m_ty = (m_info.height + tile_size - 1) / tile_size;
    if (previous && !sameLayout(*previous)) previous = nullptr;
    const std::vector<std::int8_t>& cells = grid.data();
    m_tiles.reserve(static_cast<std::size_t>(m_tx) * m_ty);
    for (int ty = 0; ty < m_ty; ++ty) {
        for (int tx = 0; tx < m_tx; ++tx) {
            const CellRect r = tileRect(tx, ty);
            const auto w = static_cast<std::size_t>(r.width());
            const std::size_t k = static_cast<std::size_t>(ty) * m_tx + tx;
            auto row = [&](int y) { return &cells[m_info.index({r.x0, y})]; };
            if (previous) {
                const std::vector<std::int8_t>& old = *previous->m_tiles[k];
                int y = r.y0;
                while (y < r.y1 &&
                       std::memcmp(&old[static_cast<std::size_t>(y - r.y0) * w], row(y), w) == 0)
                    ++y;
                if (y == r.y1) {  // unchanged: share it
                    m_tiles.push_back(previous->m_tiles[k]);
                    continue;
                }
            }
            auto t = std::make_shared<std::vector<std::int8_t>>(
                w * static_cast<std::size_t>(r.height()));
            for (int y = r.y0; y < r.y1; ++y)
                std::memcpy(&(*t)[static_cast<std::size_t>(y - r.y0) * w], row(y), w);
            m_tiles.push_back(std::move(t));
        }
    }
}

std::int8_t TiledGrid::valueAtWorld(double x, double y) const {
    const CellIndex c = m_info.worldToCell(x, y);
    return m_info.contains(c) ? at(c) : kUnknown;
}

CellRect TiledGrid::tileRect(int tx, int ty) const {
    return {tx * m_tile, ty * m_tile, std::min(m_info.width, (tx + 1) * m_tile),
            std::min(m_info.height, (ty + 1) * m_tile)};
}

DirtyTiles TiledGrid::changedSince(const TiledGrid* before) const {
    DirtyTiles d(m_info.width, m_info.height, m_tile);
    if (!before || !sameLayout(*before)) {
        d.markAll();
        return d;
    }
    for (int ty = 0; ty < m_ty; ++ty)
        for (int tx = 0; tx < m_tx; ++tx) {
            const std::size_t k = static_cast<std::size_t>(ty) * m_tx + tx;
            if (m_tiles[k] != before->m_tiles[k]) d.markRect(tileRect(tx, ty));
        }
    return d;
}

std::size_t TiledGrid::bytesNotIn(const TiledGrid* before) const {
    const bool comparable = before && sameLayout(*before);
    std::size_t bytes = 0;
    for (std::size_t k = 0; k < m_tiles.size(); ++k)
        if (!comparable || m_tiles[k] != before->m_tiles[k]) bytes += m_tiles[k]->size();
    return bytes;
}

OccupancyGrid TiledGrid::toGrid() const {
    OccupancyGrid g(m_info, kUnknown, m_tile);
    std::vector<std::int8_t>& cells = g.mutableData();
    for (int ty = 0; ty < m_ty; ++ty)
        for (int tx = 0; tx < m_tx; ++tx) {
            const CellRect r = tileRect(tx, ty);
            const auto w = static_cast<std::size_t>(r.width());
            const std::span<const std::int8_t> t = tile(tx, ty);
            for (int y = r.y0; y < r.y1; ++y)
                std::memcpy(&cells[m_info.index({r.x0, y})],
                            &t[static_cast<std::size_t>(y - r.y0) * w], w);
        }
    return g;
}

}  // namespace augmap
