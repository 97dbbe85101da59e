#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "grid/occupancy_grid.h"
#include "io/io_error.h"

namespace augmap {

// A ROS time stamp (rosbridge's ROS 1 field names secs / nsecs).
struct RosTime {
    std::int64_t secs = 0;
    std::int64_t nsecs = 0;
    friend bool operator==(const RosTime&, const RosTime&) = default;
};

// A nav_msgs/OccupancyGrid message: the grid plus the header and metadata augmap does not model.
// Yaw policy: a map whose origin is rotated about z is accepted; the rotation is reported in
// `yaw` (radians) while `grid` keeps the cells unrotated with the origin position (augmap grids
// are axis-aligned; the caller decides whether to warn or refuse). An orientation that is not a
// rotation about z (roll / pitch), or not a unit quaternion, is rejected. The all-zero
// quaternion (a default-constructed ROS 1 message) is read as identity.
struct GridMessage {
    OccupancyGrid grid;
    double yaw = 0.0;
    double origin_z = 0.0;
    std::string frame_id = "map";
    std::uint32_t seq = 0;
    RosTime stamp;
    RosTime map_load_time;
};

// An edit layer U in this encoding (augmap-cli merge --edits, /Edited_map) holds per cell 0 (no
// edit), 100 (forced occupied), -100 (forced free), the paper's values, and augmap's extension
// -1 (forced unknown: M and H become -1 there, whatever the robot map says). The paper's peers
// never send -1, so their messages read as before; a peer that does not know the extension
// reads a -1 cell as "unknown", which is what it asks for.
// Parses rosbridge JSON. `source` names the input in error messages. Required: info.resolution,
// info.width, info.height, info.origin.position.x / y, data; header, map_load_time, position.z
// and orientation are optional. Throws IoError for malformed JSON (with byte, line and column),
// a missing or mistyped field, width or height negative or width * height > kMaxIoCells,
// width * height != data size, a non-integer or non-int8 data value, a resolution that is not a
// positive finite number, or a rotation that is not about z. Data values are NOT checked against
// -1..100 (see findInvalidOccupancy()).
GridMessage gridMessageFromJson(std::string_view json,
                                const std::filesystem::path& source = "<json>");
// Reads and parses a JSON file (as gridMessageFromJson()); errors name the file.
GridMessage readGridJson(const std::filesystem::path& file);

// The rosbridge JSON encoding of msg (one line, keys header / info / data).
std::string gridMessageToJson(const GridMessage& msg);
// Writes gridMessageToJson(msg) to file atomically. Throws IoError.
void writeGridJson(const std::filesystem::path& file, const GridMessage& msg);

// A cell whose value is outside what a check allows.
struct BadCell {
    std::size_t index = 0;  // row-major index into data()
    CellIndex cell;
    int value = 0;
};
// The first cell (in data order) whose value is not an occupancy value -1..100, if any.
std::optional<BadCell> findInvalidOccupancy(const OccupancyGrid& grid);

}  // namespace augmap
