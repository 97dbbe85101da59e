#pragma once

#include <cstdint>

#include "grid/occupancy_grid.h"

namespace augmap {

// Operator edit values (the paper's U): none, forced occupied, forced free, and augmap's
// extension forced unknown (-1: not in the paper, whose peers send only 0 / 100 / -100, so the
// wire format stays compatible; DESIGN.md).
inline constexpr std::int8_t kEditNone = 0;
inline constexpr std::int8_t kEditOccupied = 100;
inline constexpr std::int8_t kEditFree = -100;
inline constexpr std::int8_t kEditUnknown = -1;

constexpr bool isValidEdit(int u) {
    return u == kEditNone || u == kEditOccupied || u == kEditFree || u == kEditUnknown;
}
// The accepted edit values, for error messages.
inline constexpr const char* kEditValuesText = "0, 100, -100 or -1";
constexpr bool isValidOccupancy(int g) {
    return g >= -1 && g <= 100;
}

// One cell's merge result: m goes back to the mapper, h is shown to the operator.
struct MergedCell {
    std::int8_t m;
    std::int8_t h;
    friend constexpr bool operator==(const MergedCell&, const MergedCell&) = default;
};

// Table I of the paper (DESIGN.md): robot value g (-1, 0..100) and edit u (0, 100, -100),
// extended by one row: u = -1 (forced unknown) gives m = -1, h = -1 for any g.
// Preconditions: isValidOccupancy(g) && isValidEdit(u).
constexpr MergedCell mergeCell(int g, int u) {
    if (u == kEditUnknown) return {-1, -1};
    if (u == kEditOccupied) return {100, 100};
    if (g < 0) return {-1, 0};  // unknown stays unknown unless forced occupied
    if (u == kEditFree) return {0, -100};
    if (g >= kOccupiedThreshold) return {100, 100};
    return {0, 0};
}

}  // namespace augmap
