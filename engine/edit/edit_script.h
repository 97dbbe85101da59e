#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/pose2d.h"
#include "edit/edit_dispatch.h"

namespace augmap {

// A malformed or missing edit script: names the file, the action and the field at fault.
class EditScriptError : public InputError {
public:
    // `field` is a JSON pointer such as "/actions/2/to" (empty for the whole file); line is
    // 1-based (0: none).
    EditScriptError(std::string file, std::string field, const std::string& message, int line = 0);
};

// Edit scripts: operator actions for headless runs (JSON; metres, seconds, degrees):
//   {"frame": "world" | "map",         default "world" (see below)
//    "description": "...",             optional, ignored
//    "actions": [
//      {"t": 12.5, "tool": "line", "from": [x,y], "to": [x,y], "width": 0.1, "value": V},
//      {"t": ..., "tool": "rect", "min": [x,y], "max": [x,y], "value": V, "filled": true},
//      {"t": ..., "tool": "brush", "at": [x,y], "radius": 0.2, "value": V},
//      {"t": ..., "tool": "erase", REGION},
//      {"t": ..., "tool": "revert", REGION},
//      {"t": ..., "tool": "tile", "at": [x,y], "value": "occupied" | "free"},
//      {"t": ..., "tool": "pose", "pose": [x, y, theta_deg]},
//      {"t": ..., "tool": "closure", "pose": [x, y, theta_deg]}]}
//   V is "occupied" (default), "free" or "none" (drops the edit); width defaults to one cell,
//   filled to true. REGION is "min"/"max" (a rectangle), "polygon": [[x,y], ...] or
//   "at"/"radius" (a disc). "tile" acts like the app's single-tile add / delete; "pose" is a
//   pose correction (the filter re-seeds at that pose; the graph mapper takes it as a prior);
//   "closure" is the app's Closure tool on the latest path pose: it belongs at "pose" (graph
//   mapper: a loop closure, the graph re-optimised; other mappers ignore it).
// t is sensor time in seconds since the run's first laser scan. Coordinates are in the
// simulated world's frame ("world"; for a recorded log, whose world frame is unknown, the map
// frame) or in the mapper's map frame ("map": the robot's pose at the first scan at the origin).
// Unknown keys are errors.

struct EditScript {
    std::string file;
    bool map_frame = false;           // "frame": "map"
    std::vector<EditAction> actions;  // sorted by t (stable: file order among equal times)
};

// Parses a script document; `file` names it in errors. Throws EditScriptError.
EditScript parseEditScript(const nlohmann::json& doc, const std::string& file);
// Reads and parses a script file. Throws EditScriptError (missing file, bad JSON, bad field).
EditScript loadEditScript(const std::string& path);

// The cell changes of one action: actionChanges (edit_dispatch.h), the app tools' code. A
// script is played into a mapping pipeline by EditScriptPlayer (pipeline/edit_script_player.h).

}  // namespace augmap
