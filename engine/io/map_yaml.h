#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grid/occupancy_grid.h"
#include "io/io_error.h"

namespace augmap {

// nav2 map_server image interpretation (the YAML's `mode`).
enum class MapMode { Trinary, Scale, Raw };

// "trinary", "scale" or "raw".
std::string_view mapModeName(MapMode mode);
// The mode named exactly as in nav2 ("trinary", "scale", "raw"), nullopt otherwise.
std::optional<MapMode> parseMapMode(std::string_view name);

// One finding of the map lint: a problem that blocks loading or saving (Error) or a surprise
// worth telling the operator about (Warning).
struct MapIssue {
    enum class Severity { Warning, Error };
    Severity severity = Severity::Warning;
    std::filesystem::path file;  // the YAML or the image it concerns
    int line = 0;                // 1-based line in the YAML; 0 when not tied to a line
    std::string message;
    // "map.yaml:3: warning: origin yaw is 0.5 rad ..." (line left out when 0).
    std::string text() const;
};

// A map loaded from a map_server YAML and its image.
struct LoadedMap {
    OccupancyGrid grid;  // row 0 = the image's bottom row; origin = origin[0], origin[1]
    double yaw = 0.0;    // origin[2]; the grid itself is axis-aligned (a warning says so)
    MapMode mode = MapMode::Trinary;
    double free_thresh = 0.0;
    double occupied_thresh = 0.0;
    bool negate = false;
    std::filesystem::path image;   // the image file actually read
    std::vector<MapIssue> issues;  // warnings found while loading (errors throw instead)
};

// Loads a nav2 / map_server map with nav2's semantics (nav2_map_server map_io): `image`
// relative to the YAML's folder unless absolute; grey = mean of R, G, B (and, in trinary mode
// only, of the alpha channel as well, as nav2 does); p = 1 - grey (grey with negate);
// trinary: p > occupied_thresh -> 100, p < free_thresh -> 0, else -1; scale: a pixel not fully
// opaque -> -1, then as trinary but in between rint(100 (p - free) / (occ - free)); raw: the
// grey level 0..255 itself, values above 100 -> -1 (negate does not apply). `image`,
// `resolution`, `origin` [x, y, yaw], `negate`, `occupied_thresh` and `free_thresh` are
// required, `mode` defaults to trinary. 8- and 16-bit PGM / PNG (or anything OpenCV reads).
// Throws IoError naming the YAML or image file (and the YAML line where known) for unreadable,
// malformed or truncated files, missing or invalid fields, a missing image, or an image larger
// than kMaxIoCells pixels.
LoadedMap loadMap(const std::filesystem::path& yaml);

// Everything loadMap() would report for this map, without throwing: the warnings, and the
// error(s) that would make it fail.
std::vector<MapIssue> lintMap(const std::filesystem::path& yaml);

// How saveMap() writes a map.
struct MapSaveOptions {
    MapMode mode = MapMode::Trinary;
    bool negate = false;  // invert the grey levels (not applied in raw mode, as nav2)
    // Thresholds written to the YAML. Defaults: trinary / raw 0.196 / 0.65 (so that the unknown
    // grey 205, p = 0.196, reloads as unknown, as ROS map_saver writes); scale 0 / 1, which
    // makes scale maps reload losslessly.
    std::optional<double> free_thresh;
    std::optional<double> occupied_thresh;
    // Trinary only: a cell 0..trinary_free_max is written free (254), trinary_occupied_min..100
    // occupied (0), anything else unknown (205). Defaults are ROS map_saver's.
    int trinary_free_max = 25;
    int trinary_occupied_min = 65;
    double yaw = 0.0;  // written as origin[2]
    // The image to write; relative paths are taken from the YAML's folder. Empty: the YAML's
    // name with .pgm (trinary, raw) or .png (scale). The extension picks the format: .pgm (P5)
    // or .png.
    std::filesystem::path image;
};

// The issues saveMap() would report for writing grid with these options (nothing is written).
std::vector<MapIssue> lintMapSave(const OccupancyGrid& grid, const std::filesystem::path& yaml,
                                  const MapSaveOptions& options = {});

// Writes grid as a map_server YAML plus image, both atomically together (a failure leaves
// neither file new). Trinary pixels: 254 free, 0 occupied, 205 unknown; scale: grey
// (100 - v) / 100, unknown transparent (PNG only); raw: grey = v, unknown 255. Cells outside
// -1..100 are written as unknown. The YAML names the image relative to its own folder.
// Returns the lint warnings; throws IoError (before writing anything) if the lint finds an
// error, or if writing fails.
std::vector<MapIssue> saveMap(const OccupancyGrid& grid, const std::filesystem::path& yaml,
                              const MapSaveOptions& options = {});

}  // namespace augmap
