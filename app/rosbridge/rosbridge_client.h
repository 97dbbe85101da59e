#pragma once

#include <memory>
#include <string>

#include "pipeline/map_link.h"
#include "rosbridge/stream_assembler.h"
#include "sources/live_source.h"

namespace augmap {

struct RosbridgeClientOptions {
    std::string url;  // ws://HOST:PORT of the robot's rosbridge server
    std::string scan_topic = "/scan";
    std::string odom_topic = "/odom";
    std::string tf_topic = "/tf";
    std::string tf_static_topic = "/tf_static";
    std::string imu_topic;           // empty: not subscribed
    std::string map_topic = "/map";  // where M goes back (advertised latched); empty: not sent
    RobotFrames frames;
    // Message style of what it publishes: "auto" (that of the robot's first message; ROS 1 until
    // one came), "ros1" or "ros2".
    std::string style = "auto";
    std::string compression = "none";  // of its subscriptions: "none" or "cbor"
    int reconnect_ms = 1000;
};

class RosbridgeClientThread;

// A client of a robot's rosbridge server (ROS 1 or ROS 2 message styles) on its own thread:
// subscribes to the robot's scans, tf and odometry and pushes them as readings into a
// LiveSource, publishes M back on the map topic, and reconnects when the link drops. As a
// MapLink its calls from the pipeline's thread only queue work.
class RosbridgeClient final : public MapLink {
public:
    // Starts connecting; the link's state shows in live->linkStatus(). Needs a
    // QCoreApplication. Throws std::invalid_argument for a URL that is not ws://HOST:PORT.
    static std::shared_ptr<RosbridgeClient> start(const RosbridgeClientOptions& options,
                                                  std::shared_ptr<LiveSource> live);
    ~RosbridgeClient() override;
    RosbridgeClient(const RosbridgeClient&) = delete;
    RosbridgeClient& operator=(const RosbridgeClient&) = delete;

    void publishMaps(const MapUpdate& update) override;
    std::vector<OccupancyGrid> takeRemoteEdits() override { return {}; }

private:
    RosbridgeClient() = default;
    std::unique_ptr<RosbridgeClientThread> m_thread;
};

}  // namespace augmap
