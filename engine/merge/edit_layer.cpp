#include "merge/edit_layer.h"

#include <cmath>

namespace augmap {

EditLayer::EditLayer(double resolution) : m_resolution(resolution) {
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw EditError("edit layer resolution must be a positive number");
}

void EditLayer::set(const WorldCell& w, int value) {
    if (!isValidEdit(value))
        throw EditError("edit value " + std::to_string(value) + " is not one of " +
                        std::string(kEditValuesText));
    if (value == kEditNone)
        m_cells.erase(w);
    else
        m_cells[w] = static_cast<std::int8_t>(value);
}

std::int8_t EditLayer::get(const WorldCell& w) const {
    auto it = m_cells.find(w);
    return it == m_cells.end() ? kEditNone : it->second;
}

EditLayer EditLayer::fromGrid(const OccupancyGrid& u) {
    EditLayer layer(u.info().resolution);
    const auto& d = u.data();
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (d[i] == kEditNone) continue;
        const CellIndex c = u.info().cellAt(i);
        if (!isValidEdit(d[i]))
            throw EditError("edit value " + std::to_string(d[i]) + " at cell (" +
                            std::to_string(c.x) + ", " + std::to_string(c.y) + ") index " +
                            std::to_string(i) + " is not one of " + std::string(kEditValuesText));
        layer.m_cells[u.info().toWorldCell(c)] = d[i];
    }
    return layer;
}

OccupancyGrid EditLayer::toGrid(const GridInfo& info) const {
    if (std::abs(info.resolution - m_resolution) > 1e-12)
        throw EditError("edit layer resolution differs from the map's");
    OccupancyGrid u(info, kEditNone);
    auto& d = u.mutableData();
    for (const auto& [w, v] : m_cells) {
        const CellIndex c = info.fromWorldCell(w);
        if (info.contains(c)) d[info.index(c)] = v;
    }
    return u;
}

std::vector<EditChange> EditLayer::diffFrom(const EditLayer& from) const {
    std::vector<EditChange> out;
    for (const auto& [w, v] : m_cells)
        if (from.get(w) != v) out.push_back({w, v});
    for (const auto& [w, v] : from.m_cells)
        if (!m_cells.count(w)) out.push_back({w, kEditNone});
    return out;
}

}  // namespace augmap
