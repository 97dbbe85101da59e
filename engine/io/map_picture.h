#pragma once

#include <filesystem>

#include "grid/occupancy_grid.h"
#include "merge/edit_layer.h"

namespace augmap {

// Colours of a map picture (RGB).
struct PictureColours {
    static constexpr unsigned char occupied[3] = {0, 0, 0};       // value >= 60
    static constexpr unsigned char free[3] = {255, 255, 255};     // 0..59
    static constexpr unsigned char unknown[3] = {205, 205, 205};  // -1 (and anything else)
    static constexpr unsigned char added[3] = {40, 90, 230};      // operator-forced occupied
    static constexpr unsigned char deleted[3] = {220, 40, 40};    // operator-forced free
};

// Writes grid as a picture (format by extension, normally .png; written atomically): black
// occupied (>= 60), white free (0..59), grey unknown, north up (row 0 at the bottom). With
// `edits`, cells the operator forced occupied are blue and cells forced free red; the value
// -100 (an operator-freed cell in a merged H map) is red too. Each cell becomes a square of
// pixels_per_cell pixels (1..64). Throws IoError if writing fails or the format is unknown,
// std::invalid_argument for an empty grid, a bad pixels_per_cell or an edit layer whose
// resolution differs from the grid's.
void writeMapPicture(const OccupancyGrid& grid, const std::filesystem::path& file,
                     const EditLayer* edits = nullptr, int pixels_per_cell = 1);

}  // namespace augmap
