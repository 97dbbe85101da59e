#pragma once

#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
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

// The operator's edit layer U, anchored in world coordinates: it holds 100 / -100 (or -1, forced
// unknown) only where the operator acted, keyed by the world-lattice cell, so it survives any
// growth or origin shift of the robot map. Edits are kept sparse (a hash map) or, for a layer
// made from a densely edited grid (fromGrid), in a dense block of one byte per cell over that
// grid, so that a fully edited 10000 x 10000 grid costs 100 MB, not 10 GB. Which one holds a
// cell is invisible to users.
class EditLayer {
    using Sparse = std::unordered_map<WorldCell, std::int8_t, WorldCellHash>;

public:
    explicit EditLayer(double resolution = kDefaultResolution);

    double resolution() const { return m_resolution; }
    // Sets world cell w to value (0 removes). Throws EditError for any other value.
    void set(const WorldCell& w, int value);
    // The edit at w, kEditNone if none.
    std::int8_t get(const WorldCell& w) const;
    void apply(const EditChange& c) { set(c.cell, c.value); }
    std::size_t size() const { return m_sparse.size() + m_dense_count; }
    bool empty() const { return size() == 0; }
    void clear();

    // The edits as (cell, value) pairs, each once, in no particular order:
    // `for (const auto& [w, v] : layer.cells())`.
    class CellRange {
    public:
        class iterator {
        public:
            using iterator_category = std::forward_iterator_tag;
            using value_type = std::pair<WorldCell, std::int8_t>;
            using difference_type = std::ptrdiff_t;
            using pointer = void;
            using reference = value_type;
            iterator() = default;
            value_type operator*() const;
            iterator& operator++();
            iterator operator++(int) {
                iterator old = *this;
                ++*this;
                return old;
            }
            friend bool operator==(const iterator& a, const iterator& b) {
                return a.m_dense_i == b.m_dense_i && a.m_it == b.m_it;
            }

        private:
            friend class CellRange;
            iterator(const EditLayer* l, std::size_t dense_i, Sparse::const_iterator it)
                : m_layer(l), m_dense_i(dense_i), m_it(it) {}
            void skipZeros();
            const EditLayer* m_layer = nullptr;
            std::size_t m_dense_i = 0;  // position in the dense block; its size once past it
            Sparse::const_iterator m_it;
        };
        iterator begin() const;
        iterator end() const;
        std::size_t size() const { return m_layer->size(); }

    private:
        friend class EditLayer;
        explicit CellRange(const EditLayer* l) : m_layer(l) {}
        const EditLayer* m_layer;
    };
    CellRange cells() const { return CellRange(this); }

    // A paper-style full U array: every non-zero cell becomes an edit (-1: forced unknown; dense
    // storage when most cells are edited). Throws EditError naming the first cell whose value is
    // not 0 / 100 / -100 / -1.
    static EditLayer fromGrid(const OccupancyGrid& u);
    // U laid out in the geometry `info` (same resolution), 0 where no edit; edits outside are
    // left out of the array but kept in the layer.
    OccupancyGrid toGrid(const GridInfo& info) const;
    // The changes that turn `from` into this layer.
    std::vector<EditChange> diffFrom(const EditLayer& from) const;
    // Bytes held by the edits (for benchmarks and tests of the dense storage).
    std::size_t memoryBytes() const;

    // Same resolution and the same edits (however they are stored).
    friend bool operator==(const EditLayer& a, const EditLayer& b);

private:
    bool inDense(const WorldCell& w) const {
        return w.x >= m_dense_x0 && w.y >= m_dense_y0 && w.x - m_dense_x0 < m_dense_w &&
               w.y - m_dense_y0 < m_dense_h;
    }
    std::size_t denseIndex(const WorldCell& w) const {
        return static_cast<std::size_t>(w.y - m_dense_y0) * static_cast<std::size_t>(m_dense_w) +
               static_cast<std::size_t>(w.x - m_dense_x0);
    }

    double m_resolution;
    Sparse m_sparse;  // edits outside the dense block
    // The dense block: world cells [x0, x0 + w) x [y0, y0 + h), row-major, 0 = no edit.
    std::int64_t m_dense_x0 = 0, m_dense_y0 = 0, m_dense_w = 0, m_dense_h = 0;
    std::vector<std::int8_t> m_dense;
    std::size_t m_dense_count = 0;  // non-zero cells in m_dense
};

}  // namespace augmap
