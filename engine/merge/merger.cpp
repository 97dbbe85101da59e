#include "merge/merger.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "grid/map_limits.h"

namespace augmap {
namespace {

static_assert(kMaxMapCells <= 0xffffffffu, "Placed keeps grid indices in 32 bits");

// Table I for u = 0 in branch-free arithmetic, which vectorises: occupied -> 100, unknown -> M
// -1 and H 0, free -> 0. Checked against mergeCell for every g below.
constexpr std::int8_t uneditedM(std::int8_t g) {
    return static_cast<std::int8_t>((g >= kOccupiedThreshold) * 100 - (g < 0));
}
constexpr std::int8_t uneditedH(std::int8_t g) {
    return static_cast<std::int8_t>((g >= kOccupiedThreshold) * 100);
}
constexpr bool uneditedMatchesTableI() {
    for (int g = -1; g <= 100; ++g) {
        const MergedCell c = mergeCell(g, kEditNone);
        if (uneditedM(static_cast<std::int8_t>(g)) != c.m ||
            uneditedH(static_cast<std::int8_t>(g)) != c.h)
            return false;
    }
    return true;
}
static_assert(uneditedMatchesTableI());

void validateRobotMap(const OccupancyGrid& g) {
    const auto& d = g.data();
    // One branch-free pass over the grid (it vectorises); the bad cell is looked for only then.
    const std::int8_t* p = d.data();
    const std::size_t n = d.size();
    int bad = 0;
    for (std::size_t i = 0; i < n; ++i) bad |= !isValidOccupancy(p[i]);
    if (!bad) return;
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (!isValidOccupancy(d[i])) {
            const CellIndex c = g.info().cellAt(i);
            throw std::invalid_argument("robot map value " + std::to_string(d[i]) + " at cell (" +
                                        std::to_string(c.x) + ", " + std::to_string(c.y) +
                                        ") is outside -1..100");
        }
    }
}

}  // namespace

void Merger::setEdits(EditLayer u) {
    m_edits = std::move(u);
    m_placed.reset();
}

const Merger::Placed& Merger::placed(const GridInfo& info) const {
    if (m_placed && m_placed->info.sameGeometry(info)) return *m_placed;
    Placed p{info, {}, {}, {}, 0};
    // Five bytes per edit as pairs, one per cell as a dense array: dense when that is smaller.
    const bool dense = m_edits->size() * 5 > info.cellCount();
    if (dense) {
        p.dense.assign(info.cellCount(), kEditNone);
    } else {
        p.index.reserve(m_edits->size());
        p.value.reserve(m_edits->size());
    }
    for (const auto& [w, u] : m_edits->cells()) {
        const CellIndex c = info.fromWorldCell(w);
        if (!info.contains(c)) continue;
        ++p.count;
        if (dense) {
            p.dense[info.index(c)] = u;
        } else {
            p.index.push_back(static_cast<std::uint32_t>(info.index(c)));
            p.value.push_back(u);
        }
    }
    m_placed = std::move(p);
    return *m_placed;
}

void Merger::applyChanges(std::span<const EditChange> changes, double resolution) {
    if (!m_edits) m_edits.emplace(resolution);
    if (std::abs(m_edits->resolution() - resolution) > 1e-12)
        throw EditError("edit changes at a resolution different from the edit layer's");
    for (const auto& c : changes) {
        if (!isValidEdit(c.value))
            throw EditError("edit value " + std::to_string(c.value) + " is not one of " +
                            std::string(kEditValuesText));
    }
    for (const auto& c : changes) m_edits->apply(c);
    m_placed.reset();
}

MergeResult Merger::merge(const OccupancyGrid& g, bool list_edited) const {
    validateRobotMap(g);
    MergeResult r;
    if (!m_edits) {  // first step: U = M = H = G
        r.m = g;
        r.h = g;
        return r;
    }
    if (std::abs(m_edits->resolution() - g.info().resolution) > 1e-12)
        throw std::invalid_argument("robot map resolution differs from the edit layer's");
    const GridInfo& info = g.info();
    r.m = OccupancyGrid(info, kUnknown);
    r.h = OccupancyGrid(info, kUnknown);
    const auto& gd = g.data();
    auto& md = r.m.mutableData();
    auto& hd = r.h.mutableData();
    // Table I for u = 0 on every cell, M and H in separate passes so that each vectorises (raw
    // pointers and a fixed count: int8 stores could otherwise alias the vectors' own fields).
    const std::int8_t* gp = gd.data();
    std::int8_t* mp = md.data();
    std::int8_t* hp = hd.data();
    const std::size_t n = gd.size();
    for (std::size_t i = 0; i < n; ++i) mp[i] = uneditedM(gp[i]);
    for (std::size_t i = 0; i < n; ++i) hp[i] = uneditedH(gp[i]);
    const Placed& p = placed(info);
    r.edited_count = p.count;
    if (list_edited) r.edited.reserve(p.count);
    for (std::size_t k = 0; k < p.index.size(); ++k) {
        const std::size_t i = p.index[k];
        const MergedCell mc = mergeCell(gp[i], p.value[k]);
        mp[i] = mc.m;
        hp[i] = mc.h;
        if (list_edited) r.edited.push_back(i);
    }
    const std::int8_t* up = p.dense.data();
    for (std::size_t i = 0; i < p.dense.size(); ++i) {
        if (up[i] == kEditNone) continue;
        const MergedCell mc = mergeCell(gp[i], up[i]);
        mp[i] = mc.m;
        hp[i] = mc.h;
        if (list_edited) r.edited.push_back(i);
    }
    return r;
}

}  // namespace augmap
