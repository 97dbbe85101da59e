#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "grid/occupancy_grid.h"
#include "merge/merge_rule.h"

namespace augmap {

// Raised for an edit value other than 0 / 100 / -100 / -1, or a geometry that does not fit.
class EditError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// One cell change of the edit layer: value kEditNone removes the edit.
struct EditChange {
    WorldCell cell;
    std::int8_t value = kEditNone;
    friend bool operator==(const EditChange&, const EditChange&) = default;
};

// The operator's edit layer U, sparse and anchored in world coordinates: it holds 100 / -100
// (or -1, forced unknown) only where the operator acted, keyed by the world-lattice cell, so it
// survives any growth or origin shift of the robot map.
class EditLayer {
public:
    explicit EditLayer(double resolution = 0.05);

    double resolution() const { return m_resolution; }
    // Sets world cell w to value (0 removes). Throws EditError for any other value.
    void set(const WorldCell& w, int value);
    // The edit at w, kEditNone if none.
    std::int8_t get(const WorldCell& w) const;
    void apply(const EditChange& c) { set(c.cell, c.value); }
    std::size_t size() const { return m_cells.size(); }
    bool empty() const { return m_cells.empty(); }
    void clear() { m_cells.clear(); }
    const std::unordered_map<WorldCell, std::int8_t, WorldCellHash>& cells() const {
        return m_cells;
    }

    // A paper-style full U array: every non-zero cell becomes an edit (-1: forced unknown).
    // Throws EditError naming the first cell whose value is not 0 / 100 / -100 / -1.
    static EditLayer fromGrid(const OccupancyGrid& u);
    // U laid out in the geometry `info` (same resolution), 0 where no edit; edits outside are
    // left out of the array but kept in the layer.
    OccupancyGrid toGrid(const GridInfo& info) const;
    // The changes that turn `from` into this layer.
    std::vector<EditChange> diffFrom(const EditLayer& from) const;

    friend bool operator==(const EditLayer& a, const EditLayer& b) {
        return a.m_resolution == b.m_resolution && a.m_cells == b.m_cells;
    }

private:
    double m_resolution;
    std::unordered_map<WorldCell, std::int8_t, WorldCellHash> m_cells;
};

}  // namespace augmap
