#pragma once

// ROS messages in rosbridge's encodings (JSON and CBOR), without ROS: what augmap publishes
// (OccupancyGrid, LaserScan, Odometry, TFMessage, Imu) and what it reads from a robot or a UI.
// ROS 1 style: header.seq, stamps as secs / nsecs, types "pkg/Type"; ROS 2 style: no seq,
// sec / nanosec, types "pkg/msg/Type". Readers accept both. Outgoing objects keep the message
// definition's field order (nlohmann::ordered_json); floats that are NaN or infinite are written
// as null, and null is read back as NaN.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/pose2d.h"
#include "core/sensor_types.h"
#include "grid/occupancy_grid.h"

namespace augmap::ros {

using Json = nlohmann::ordered_json;

enum class Style { Ros1, Ros2 };

// A message that does not have the fields or types its topic needs. what() names the field.
class MessageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// CBOR typed-array tags (RFC 8746) rosbridge uses for numeric arrays.
inline constexpr std::uint64_t kCborTagUint8 = 64;
inline constexpr std::uint64_t kCborTagInt8 = 72;
inline constexpr std::uint64_t kCborTagFloat32LE = 85;
inline constexpr std::uint64_t kCborTagFloat64LE = 86;

// "nav_msgs/OccupancyGrid" (ROS 1) or "nav_msgs/msg/OccupancyGrid" (ROS 2) from "nav_msgs",
// "OccupancyGrid".
std::string typeName(std::string_view package, std::string_view type, Style style);
// True if `type` names package/Type in either style.
bool isType(std::string_view type, std::string_view package, std::string_view name);

// A stamp as {"secs","nsecs"} or {"sec","nanosec"} (nanoseconds rounded, never 1e9).
Json timeJson(double stamp, Style style);
// Reads either style (and a bare number of seconds). Throws MessageError naming `field`.
double readTime(const nlohmann::json& t, const std::string& field);
// The style of a message's header.stamp: Ros2 when it has "sec", Ros1 otherwise.
std::optional<Style> styleOf(const nlohmann::json& msg);

// std_msgs/Header.
Json headerJson(double stamp, std::uint32_t seq, std::string_view frame, Style style);

// nav_msgs/OccupancyGrid. With `typed_data` the data is a CBOR int8 typed array (binary tagged
// kCborTagInt8, for rosbridge's "cbor" compression); without it data is left out and
// occupancyGridJsonText() writes it as an int array.
Json occupancyGridJson(const OccupancyGrid& grid, double stamp, std::uint32_t seq,
                       std::string_view frame, Style style, bool typed_data);
// The JSON text of a rosbridge "publish" of `grid` on `topic`, data as an int array (the
// common case, written without building a DOM of the cells).
std::string publishGridJsonText(std::string_view topic, const OccupancyGrid& grid, double stamp,
                                std::uint32_t seq, std::string_view frame, Style style);
// The ROS 1 serialisation of a nav_msgs/OccupancyGrid (for rosbridge's "cbor-raw").
std::vector<std::uint8_t> serializeOccupancyGridRos1(const OccupancyGrid& grid, double stamp,
                                                     std::uint32_t seq, std::string_view frame);

// The parts of a received OccupancyGrid augmap uses.
struct GridIn {
    OccupancyGrid grid;
    double yaw = 0.0;  // rotation of the origin about z (augmap keeps grids axis-aligned)
    std::string frame_id;
};
// Reads a nav_msgs/OccupancyGrid. Its data is `data` when given (the caller pulled the array out
// while parsing), else msg["data"]: an int array or an int8 / uint8 typed array. Throws
// MessageError for a missing or mistyped field, sizes that do not match, or a non-int8 value.
GridIn readOccupancyGrid(const nlohmann::json& msg, const std::vector<std::int8_t>* data = nullptr);

// sensor_msgs/LaserScan. With `typed` the ranges are a float32 typed array (CBOR).
Json laserScanJson(const LaserScan& scan, std::uint32_t seq, std::string_view frame, Style style,
                   bool typed);
// The scan's geometry, stamp and ranges (null / NaN read as no return); odom and laser_offset
// are left for the tf lookup. Throws MessageError.
LaserScan readLaserScan(const nlohmann::json& msg, std::string* frame_id = nullptr);

// nav_msgs/Odometry of a planar pose and velocities, frame `parent` -> `child`.
Json odometryJson(const Odometry& odom, std::uint32_t seq, std::string_view parent,
                  std::string_view child, Style style);
// Reads nav_msgs/Odometry (the pose's yaw; roll and pitch are dropped). Throws MessageError.
Odometry readOdometry(const nlohmann::json& msg);

// sensor_msgs/Imu with only the yaw rate (orientation_covariance[0] = -1: no orientation).
Json imuJson(const Imu& imu, std::uint32_t seq, std::string_view frame, Style style);
// Reads the yaw rate of sensor_msgs/Imu. Throws MessageError.
Imu readImu(const nlohmann::json& msg);

// One planar transform of a tf2_msgs/TFMessage: `child` in `parent` at `stamp`.
struct Transform {
    std::string parent;
    std::string child;
    double stamp = 0.0;
    Pose2D pose;
};
// tf2_msgs/TFMessage.
Json tfMessageJson(const std::vector<Transform>& transforms, Style style);
// Reads tf2_msgs/TFMessage (yaw of each rotation; leading '/' of frame names dropped).
std::vector<Transform> readTfMessage(const nlohmann::json& msg);

// A frame name without its leading '/' (tf2 and ROS 1 tf spellings of one frame).
std::string frameName(std::string_view name);

}  // namespace augmap::ros
