#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace augmap {

// The most cells any map may hold: a mapper's grid, a file read or written, an image. Guards
// against a corrupt or hostile input (a pose jump, a header claiming 30000 x 30000) making
// augmap allocate gigabytes. Raise it at configure time: cmake -DAUGMAP_MAX_MAP_CELLS=N.
#ifndef AUGMAP_MAX_MAP_CELLS
#define AUGMAP_MAX_MAP_CELLS 100000000
#endif
inline constexpr std::uint64_t kMaxMapCells = AUGMAP_MAX_MAP_CELLS;

// A map would exceed kMaxMapCells.
class MapLimitError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws MapLimitError unless a width x height map (64-bit, any sign) fits kMaxMapCells; `what`
// says which map ("odometry mapper", "particle maps"), resolution turns the size into metres.
inline void checkMapSize(std::int64_t width, std::int64_t height, double resolution,
                         const char* what) {
    if (width >= 0 && height >= 0 && width <= (std::int64_t{1} << 31) &&
        height <= (std::int64_t{1} << 31) &&
        static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) <= kMaxMapCells)
        return;
    throw MapLimitError(std::string(what) + ": the map would grow to " + std::to_string(width) +
                        " x " + std::to_string(height) + " cells (" +
                        std::to_string(static_cast<double>(width) * resolution) + " x " +
                        std::to_string(static_cast<double>(height) * resolution) +
                        " m), more than the limit of " + std::to_string(kMaxMapCells) +
                        " cells: a pose jumped or the input is corrupt (raise the limit with "
                        "cmake -DAUGMAP_MAX_MAP_CELLS=N)");
}

}  // namespace augmap
