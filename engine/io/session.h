#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/pose2d.h"
#include "grid/occupancy_grid.h"
#include "io/io_error.h"
#include "merge/edit_layer.h"

namespace augmap {

// The version saveSession() writes; loadSession() reads this and every older version.
inline constexpr int kSessionFormatVersion = 1;

// Everything needed to resume a mapping session.
struct Session {
    OccupancyGrid robot_map;  // G, values -1..100
    EditLayer edits{kDefaultResolution};    // U; its resolution must match robot_map's (unless the map is empty)
    EditLayer keepout{kDefaultResolution};  // keepout zone for nav2 (cells 100); same resolution as edits
    std::vector<TimedPose> trajectory;
    nlohmann::json settings = nlohmann::json::object();
};

// The session as one JSON document: {"format": "augmap-session", "version": 1, "robot_map":
// {resolution, origin_x, origin_y, width, height, encoding "zlib+base64", crc32, data},
// "edits": {resolution, cells [[x, y, value], ...] sorted}, "trajectory": [[t, x, y, theta],
// ...], "keepout": {cells [[x, y], ...] sorted} (optional; absent in older files), "settings":
// {...}}. Throws std::invalid_argument if the session breaks the rules
// loadSession() checks.
std::string sessionToJson(const Session& session);

// Parses sessionToJson() output. Throws IoError naming `source` for malformed JSON, a wrong
// format tag or a newer version, missing or mistyped fields, a grid over kMaxIoCells cells,
// undecodable or checksum-failing grid data, map values outside -1..100, edit values other than
// 100 / -100, an edit resolution different from the map's, or non-finite poses.
Session sessionFromJson(std::string_view json, const std::filesystem::path& source = "<session>");

// Writes the session file atomically (nothing partial is ever left). Throws IoError.
void saveSession(const std::filesystem::path& file, const Session& session);
// Reads a session file (see sessionFromJson()). Throws IoError naming the file.
Session loadSession(const std::filesystem::path& file);

}  // namespace augmap
