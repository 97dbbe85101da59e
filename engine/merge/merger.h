#pragma once

#include <optional>
#include <span>
#include <vector>

#include "grid/occupancy_grid.h"
#include "merge/edit_layer.h"

namespace augmap {

// M (handed back to the mapper) and H (shown to the operator), both in G's geometry.
struct MergeResult {
    OccupancyGrid m;
    OccupancyGrid h;
    // Grid indices of the cells where an edit is in force (u != 0) inside G (left empty when
    // merge() is asked not to list them).
    std::vector<std::size_t> edited;
    // How many such cells there are (always set).
    std::size_t edited_count = 0;
};

// Folds the operator's edit layer U into each new robot map G by Table I (merge_rule.h).
// Before the first U arrives, M = H = G. Afterwards the last U stays in force until replaced.
class Merger {
public:
    // Replaces U. The layer's resolution must match every later G.
    void setEdits(EditLayer u);
    // Applies incremental changes to U (the first call also counts as receiving U).
    void applyChanges(std::span<const EditChange> changes, double resolution);
    // True once any U has been received.
    bool hasEdits() const { return m_edits.has_value(); }
    const EditLayer* edits() const { return m_edits ? &*m_edits : nullptr; }

    // Merges robot map g. Throws std::invalid_argument if g holds a value outside -1..100 or its
    // resolution differs from U's.
    // With list_edited = false, MergeResult::edited stays empty (a fully edited 10000 x 10000
    // grid would need 800 MB for the list).
    MergeResult merge(const OccupancyGrid& g, bool list_edited = true) const;

private:
    // The edits for one geometry: rebuilt only when U or G's geometry changed, so a publication
    // costs a pass over a flat array, not a hash walk per edit. Sparse: (grid index, value)
    // pairs; dense (most cells edited): one u byte per cell of G, 0 where none.
    struct Placed {
        GridInfo info;
        std::vector<std::uint32_t> index;
        std::vector<std::int8_t> value;
        std::vector<std::int8_t> dense;
        std::size_t count = 0;
    };
    const Placed& placed(const GridInfo& info) const;

    std::optional<EditLayer> m_edits;
    mutable std::optional<Placed> m_placed;  // a cache; the merger belongs to one thread
};

}  // namespace augmap
