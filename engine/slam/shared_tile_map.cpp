#include "slam/shared_tile_map.h"

#include <algorithm>
#include <stdexcept>

#include "grid/map_limits.h"

namespace augmap {

TileRect TileRect::united(const TileRect& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

SharedTileMap::SharedTileMap(double resolution, const TileRect& extent) : m_res(resolution) {
    if (!(resolution > 0.0)) throw std::invalid_argument("SharedTileMap: resolution must be > 0");
    growTo(extent);
}

void SharedTileMap::growTo(const TileRect& r) {
    const TileRect ne = m_extent.united(r);
    if (ne == m_extent) return;
    checkMapSize((std::int64_t{ne.x1} - ne.x0) * kMapTileSize,
                 (std::int64_t{ne.y1} - ne.y0) * kMapTileSize, m_res, "particle maps");
    const int nx = ne.x1 - ne.x0, ny = ne.y1 - ne.y0;
    std::vector<std::shared_ptr<MapTile>> tiles(static_cast<std::size_t>(nx) * ny);
    std::vector<std::uint8_t> owned(tiles.size(), 0);
    for (int y = 0; y < m_tiles_y; ++y) {
        for (int x = 0; x < m_tiles_x; ++x) {
            const std::size_t from = static_cast<std::size_t>(y) * m_tiles_x + x;
            const std::size_t to = static_cast<std::size_t>(y + m_extent.y0 - ne.y0) * nx +
                                   static_cast<std::size_t>(x + m_extent.x0 - ne.x0);
            tiles[to] = std::move(m_tiles[from]);
            owned[to] = m_owned[from];
        }
    }
    m_extent = ne;
    m_tiles_x = nx;
    m_tiles_y = ny;
    m_tiles.swap(tiles);
    m_owned.swap(owned);
}

void SharedTileMap::prepareWrite() {
    for (std::size_t i = 0; i < m_tiles.size(); ++i)
        m_owned[i] = m_tiles[i] && m_tiles[i].use_count() == 1 ? 1 : 0;
}

MapCell& SharedTileMap::writable(int cx, int cy) {
    const int tx = tileOf(cx) - m_extent.x0, ty = tileOf(cy) - m_extent.y0;
    const std::size_t i = static_cast<std::size_t>(ty) * m_tiles_x + tx;
    std::shared_ptr<MapTile>& t = m_tiles[i];
    if (!m_owned[i]) {
        // First write since prepareWrite(): this map gets its own tile (new or a clone).
        t = t ? std::make_shared<MapTile>(*t) : std::make_shared<MapTile>();
        m_owned[i] = 1;
    }
    // The tile is owned by this map alone, so writing through it is safe.
    return t->cells[((cy & kMapTileMask) << kMapTileBits) | (cx & kMapTileMask)];
}

std::size_t SharedTileMap::tileCount() const {
    return static_cast<std::size_t>(
        std::count_if(m_tiles.begin(), m_tiles.end(), [](const auto& t) { return t != nullptr; }));
}

void SharedTileMap::replaceTile(std::size_t i, std::shared_ptr<MapTile> t) {
    m_tiles[i] = std::move(t);
    m_owned[i] = 0;
}

TileRect SharedTileMap::usedExtent() const {
    TileRect r;
    for (int y = 0; y < m_tiles_y; ++y)
        for (int x = 0; x < m_tiles_x; ++x)
            if (m_tiles[static_cast<std::size_t>(y) * m_tiles_x + x])
                r = r.united(
                    {x + m_extent.x0, y + m_extent.y0, x + m_extent.x0 + 1, y + m_extent.y0 + 1});
    return r;
}

}  // namespace augmap
