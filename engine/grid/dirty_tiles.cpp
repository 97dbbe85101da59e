#include "grid/dirty_tiles.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace augmap {

namespace {
// Tiles needed for `cells` cells, after checking the arguments (64-bit: no overflow).
int tilesFor(int cells, int tile_size) {
    if (tile_size <= 0) throw std::invalid_argument("DirtyTiles: tile size must be positive");
    if (cells < 0 || cells > kMaxGridSide)
        throw std::invalid_argument("DirtyTiles: grid side " + std::to_string(cells) +
                                    " is outside 0.." + std::to_string(kMaxGridSide));
    return static_cast<int>((static_cast<std::int64_t>(cells) + tile_size - 1) / tile_size);
}
}  // namespace

DirtyTiles::DirtyTiles(int width, int height, int tile_size)
    : m_w(width),
      m_h(height),
      m_tile(tile_size),
      m_tx(tilesFor(width, tile_size)),
      m_ty(tilesFor(height, tile_size)),
      m_bits(static_cast<std::size_t>(m_tx) * m_ty, false) {}

void DirtyTiles::markCell(CellIndex c) {
    if (c.x < 0 || c.y < 0 || c.x >= m_w || c.y >= m_h) return;
    m_bits[static_cast<std::size_t>(c.y / m_tile) * m_tx + c.x / m_tile] = true;
}

void DirtyTiles::markRect(const CellRect& r) {
    const CellRect c = r.intersected({0, 0, m_w, m_h});
    if (c.empty()) return;
    for (int ty = c.y0 / m_tile; ty <= (c.y1 - 1) / m_tile; ++ty)
        for (int tx = c.x0 / m_tile; tx <= (c.x1 - 1) / m_tile; ++tx)
            m_bits[static_cast<std::size_t>(ty) * m_tx + tx] = true;
}

void DirtyTiles::markAll() {
    std::fill(m_bits.begin(), m_bits.end(), true);
}
void DirtyTiles::clear() {
    std::fill(m_bits.begin(), m_bits.end(), false);
}
bool DirtyTiles::any() const {
    return std::find(m_bits.begin(), m_bits.end(), true) != m_bits.end();
}
bool DirtyTiles::all() const {
    return std::find(m_bits.begin(), m_bits.end(), false) == m_bits.end();
}
int DirtyTiles::count() const {
    return static_cast<int>(std::count(m_bits.begin(), m_bits.end(), true));
}

CellRect DirtyTiles::tileRect(int tx, int ty) const {
    return CellRect{tx * m_tile, ty * m_tile, (tx + 1) * m_tile, (ty + 1) * m_tile}.intersected(
        {0, 0, m_w, m_h});
}

void DirtyTiles::unite(const DirtyTiles& o) {
    if (o.m_w != m_w || o.m_h != m_h || o.m_tile != m_tile) {
        markAll();
        return;
    }
    for (std::size_t i = 0; i < m_bits.size(); ++i)
        if (o.m_bits[i]) m_bits[i] = true;
}

}  // namespace augmap
