#pragma once

#include <cstdint>

#include "grid/occupancy_grid.h"

namespace augmap {

// Operator edit values (the paper's U): none, forced occupied, forced free.
inline constexpr std::int8_t kEditNone = 0;
inline constexpr std::int8_t kEditOccupied = 100;
inline constexpr std::int8_t kEditFree = -100;

constexpr bool isValidEdit(int u) {
    return u == kEditNone || u == kEditOccupied || u == kEditFree;
}
constexpr bool isValidOccupancy(int g) {
    return g >= -1 && g <= 100;
}

// One cell's merge result: m goes back to the mapper, h is shown to the operator.
struct MergedCell {
    std::int8_t m;
    std::int8_t h;
    friend constexpr bool operator==(const MergedCell&, const MergedCell&) = default;
};

// Table I of the paper (DESIGN.md): robot value g (-1, 0..100) and edit u (0, 100, -100).
// Preconditions: isValidOccupancy(g) && isValidEdit(u).
constexpr MergedCell mergeCell(int g, int u) {
    if (u == kEditOccupied) return {100, 100};
    if (g < 0) return {-1, 0};  // unknown stays unknown unless forced occupied
    if (u == kEditFree) return {0, -100};
    if (g >= kOccupiedThreshold) return {100, 100};
    return {0, 0};
}

}  // namespace augmap
