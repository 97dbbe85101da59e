#pragma once
// The ROS 1 node behind a plain interface. This header is C++17 and C++20 alike and includes no
// ROS header and no engine header: the generated ROS 1 message headers only build as C++17 and
// the engine's headers only as C++20, so each side talks through these plain types.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace augmap::ros1 {

struct PlainPose {
    double x = 0.0, y = 0.0, theta = 0.0;
};

// A checked scan ready for the mapper: odometry at its stamp and the laser's pose on the base
// filled, an upside-down laser already turned the right way up.
struct PlainScan {
    double stamp = 0.0;
    double angle_min = 0.0, angle_increment = 0.0;
    float range_min = 0.0f, range_max = 0.0f;
    std::vector<float> ranges;
    PlainPose odom;   // odom_frame -> base_frame at stamp
    PlainPose laser;  // base_frame -> the scan's frame
};

// A grid shared without copying: `data` points at width * height cells kept alive by itself.
struct PlainGrid {
    std::shared_ptr<const std::int8_t> data;
    int width = 0, height = 0;
    double resolution = 0.05, origin_x = 0.0, origin_y = 0.0;
};

// An edit grid received on /Edited_map, already checked (paper encoding, size).
struct PlainEdit {
    std::vector<std::int8_t> data;
    int width = 0, height = 0;
    double resolution = 0.05, origin_x = 0.0, origin_y = 0.0;
};

// One publication of the pipeline.
struct PlainMaps {
    PlainGrid m, h, g;  // navigation (/map), operator view (/map_to_unity), robot map (/map_robot)
    PlainPose pose;     // map_frame -> base_frame at the last scan
    PlainPose odom;     // odom_frame -> base_frame at the last scan
    double stamp = 0.0;
};

// Where the node's readings and status go; called on the node's ROS threads.
struct NodeSink {
    std::function<void(PlainScan)> scan;
    std::function<void(double stamp, double yaw_rate)> imu;
    std::function<void(const std::string& reason)> dropScan;
    std::function<void(const std::string& channel)> message;  // "scan", "odom", "tf", "imu"
    std::function<void()> odometry;
    std::function<void(const std::string&)> warn;
    std::function<void(bool connected, const std::string& state)> connection;
    std::function<void(PlainEdit)> edit;
};

struct NodeOptions {
    std::string node_name = "augmap";
    std::string master_uri;  // empty: ROS_MASTER_URI
    // Extra command-line arguments (remappings "scan:=/front/scan", "_particles:=50", "__ns:=").
    std::vector<std::string> args;
    // Topic names (relative names resolve in the node's namespace, remappable the ROS way).
    std::string scan_topic = "scan", odom_topic = "odom", imu_topic = "imu";
    std::string map_topic = "map", edits_topic = "Edited_map";
};

// Settings read from the node's private parameters (slam_gmapping's names and defaults).
struct NodeSettings {
    std::string base_frame = "base_link", odom_frame = "odom", map_frame = "map";
    double map_update_interval = 5.0;        // seconds between published maps
    double transform_publish_period = 0.05;  // map -> odom period, seconds (0: never)
    double tf_delay = 0.05;                  // map -> odom is stamped this far ahead
    bool use_odom_topic = true;              // fall back to /odom when tf has no odometry
    bool use_imu = false;
    int seed = 1, threads = 0;
    std::string mapper = "rbpf";                  // ~mapper: rbpf, odometry or graph
    std::map<std::string, double> mapper_params;  // mapper parameters the server set
};

class Node {
public:
    virtual ~Node() = default;
    // Hands a publication to the publisher thread (the newest replaces one not yet sent); never
    // blocks on the network.
    virtual void publish(PlainMaps maps) = 0;
    // The settings read at start.
    virtual const NodeSettings& settings() const = 0;
    // False once ROS shut down (master gone for good, or shutdown()).
    virtual bool ok() const = 0;
    // Stops the threads and leaves the ROS graph. Idempotent.
    virtual void shutdown() = 0;
};

// Joins the ROS graph as `opts.node_name` (once per process: roscpp cannot init twice), reads
// the private parameters named in `mapper_param_names` (plus the node's own), subscribes and
// starts its spinner, publisher and tf threads. Throws std::runtime_error when the master cannot
// be reached within `wait_seconds` (negative: wait forever).
std::unique_ptr<Node> startNode(const NodeOptions& opts, NodeSink sink,
                                const std::vector<std::string>& mapper_param_names,
                                double wait_seconds = 10.0);

}  // namespace augmap::ros1
