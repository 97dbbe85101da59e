#include "merge/edit_layer.h"

#include <cmath>

namespace augmap {

namespace {
void checkEdit(int value) {
    if (!isValidEdit(value))
        throw EditError("edit value " + std::to_string(value) + " is not one of " +
                        std::string(kEditValuesText));
}
}  // namespace

EditLayer::EditLayer(double resolution) : m_resolution(resolution) {
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw EditError("edit layer resolution must be a positive number");
}

void EditLayer::set(const WorldCell& w, int value) {
    checkEdit(value);
    if (inDense(w)) {
        std::int8_t& cell = m_dense[denseIndex(w)];
        m_dense_count += (value != kEditNone) - (cell != kEditNone);
        cell = static_cast<std::int8_t>(value);
        return;
    }
    if (value == kEditNone)
        m_sparse.erase(w);
    else
        m_sparse[w] = static_cast<std::int8_t>(value);
}

std::int8_t EditLayer::get(const WorldCell& w) const {
    if (inDense(w)) return m_dense[denseIndex(w)];
    auto it = m_sparse.find(w);
    return it == m_sparse.end() ? kEditNone : it->second;
}

void EditLayer::clear() {
    m_sparse.clear();
    m_dense.clear();
    m_dense.shrink_to_fit();
    m_dense_x0 = m_dense_y0 = m_dense_w = m_dense_h = 0;
    m_dense_count = 0;
}

EditLayer::CellRange::iterator EditLayer::CellRange::begin() const {
    iterator it(m_layer, 0, m_layer->m_sparse.begin());
    it.skipZeros();
    return it;
}

EditLayer::CellRange::iterator EditLayer::CellRange::end() const {
    return iterator(m_layer, m_layer->m_dense.size(), m_layer->m_sparse.end());
}

void EditLayer::CellRange::iterator::skipZeros() {
    const auto& d = m_layer->m_dense;
    while (m_dense_i < d.size() && d[m_dense_i] == kEditNone) ++m_dense_i;
}

EditLayer::CellRange::iterator::value_type EditLayer::CellRange::iterator::operator*() const {
    const EditLayer& l = *m_layer;
    if (m_dense_i < l.m_dense.size()) {
        const auto w = static_cast<std::int64_t>(l.m_dense_w);
        const auto i = static_cast<std::int64_t>(m_dense_i);
        return {WorldCell{l.m_dense_x0 + i % w, l.m_dense_y0 + i / w}, l.m_dense[m_dense_i]};
    }
    return *m_it;
}

EditLayer::CellRange::iterator& EditLayer::CellRange::iterator::operator++() {
    if (m_dense_i < m_layer->m_dense.size()) {
        ++m_dense_i;
        skipZeros();
    } else {
        ++m_it;
    }
    return *this;
}

EditLayer EditLayer::fromGrid(const OccupancyGrid& u) {
    EditLayer layer(u.info().resolution);
    const auto& d = u.data();
    const GridInfo& info = u.info();
    std::size_t edited = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (d[i] == kEditNone) continue;
        if (!isValidEdit(d[i])) {
            const CellIndex c = info.cellAt(i);
            throw EditError("edit value " + std::to_string(d[i]) + " at cell (" +
                            std::to_string(c.x) + ", " + std::to_string(c.y) + ") index " +
                            std::to_string(i) + " is not one of " + std::string(kEditValuesText));
        }
        ++edited;
    }
    // A hash-map entry costs ~40 bytes, a dense cell 1: dense once more than 1 cell in 32 is
    // edited. The grid's cells are consecutive world cells (toWorldCell of cell (0, 0) plus
    // the cell index), so the block is the grid itself.
    if (edited * 32 > d.size() && !d.empty()) {
        const WorldCell w0 = info.toWorldCell({0, 0});
        layer.m_dense_x0 = w0.x;
        layer.m_dense_y0 = w0.y;
        layer.m_dense_w = info.width;
        layer.m_dense_h = info.height;
        layer.m_dense = d;
        layer.m_dense_count = edited;
        return layer;
    }
    layer.m_sparse.reserve(edited);
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i] != kEditNone) layer.m_sparse[info.toWorldCell(info.cellAt(i))] = d[i];
    return layer;
}

OccupancyGrid EditLayer::toGrid(const GridInfo& info) const {
    if (std::abs(info.resolution - m_resolution) > 1e-12)
        throw EditError("edit layer resolution differs from the map's");
    OccupancyGrid u(info, kEditNone);
    auto& d = u.mutableData();
    for (const auto& [w, v] : cells()) {
        const CellIndex c = info.fromWorldCell(w);
        if (info.contains(c)) d[info.index(c)] = v;
    }
    return u;
}

std::vector<EditChange> EditLayer::diffFrom(const EditLayer& from) const {
    std::vector<EditChange> out;
    for (const auto& [w, v] : cells())
        if (from.get(w) != v) out.push_back({w, v});
    for (const auto& [w, v] : from.cells())
        if (get(w) == kEditNone) out.push_back({w, kEditNone});
    return out;
}

std::size_t EditLayer::memoryBytes() const {
    // A node of an unordered_map: key, value, next pointer and cached hash, plus its bucket.
    constexpr std::size_t kNode = sizeof(WorldCell) + 2 * sizeof(void*) + sizeof(std::size_t);
    return m_dense.capacity() + m_sparse.size() * kNode + m_sparse.bucket_count() * sizeof(void*);
}

bool operator==(const EditLayer& a, const EditLayer& b) {
    if (a.m_resolution != b.m_resolution || a.size() != b.size()) return false;
    for (const auto& [w, v] : a.cells())
        if (b.get(w) != v) return false;
    return true;
}

}  // namespace augmap
