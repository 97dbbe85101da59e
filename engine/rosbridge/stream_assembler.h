#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "rosbridge/ros_messages.h"
#include "rosbridge/tf_buffer.h"
#include "sources/live_source.h"

namespace augmap {

// Frame names of a robot (ROS conventions).
struct RobotFrames {
    std::string odom = "odom";       // the wheel odometry frame
    std::string base = "base_link";  // the robot base
};

// Turns a robot's messages (scans, tf, odometry, IMU, in arrival order) into readings for a
// LiveSource: each scan gets the odometry pose of the base at its stamp (odom -> base
// interpolated) and the laser's pose on the base (base -> scan frame, usually from /tf_static).
// A scan whose odometry has not arrived yet waits, and the readings behind it wait with it, so
// the source sees them in order; a scan that cannot be placed is dropped with a reason.
// Not thread-safe: one link thread feeds it.
class StreamAssembler {
public:
    StreamAssembler(std::shared_ptr<LiveSource> out, RobotFrames frames = {},
                    std::size_t max_waiting = 100);

    // A sensor_msgs/LaserScan in frame `frame` (empty: the base frame).
    void onScan(LaserScan scan, const std::string& frame);
    // A nav_msgs/Odometry `child` in `parent` (empty names: the configured frames). Queued as an
    // Odometry reading; its pose also serves as odom -> base while no tf message gives that link.
    void onOdometry(const Odometry& odom, const std::string& parent, const std::string& child);
    // A tf2_msgs/TFMessage from /tf (is_static false) or /tf_static.
    void onTf(const std::vector<ros::Transform>& transforms, bool is_static);
    void onImu(const Imu& imu);
    // Scans still waiting for their odometry.
    std::size_t waiting() const;
    // Forgets the waiting readings and the tf history (after a reconnection: stamps may restart).
    void reset();

private:
    // Hands over every reading at the front that can go now.
    void flush();

    std::shared_ptr<LiveSource> m_out;
    RobotFrames m_frames;
    std::size_t m_max_waiting;
    TfBuffer m_tf;
    bool m_base_from_tf = false;  // a tf message gave odom -> base: /odom no longer does
    struct Pending {
        SensorReading reading;
        std::string frame;  // scans: the laser frame
    };
    std::deque<Pending> m_pending;
};

}  // namespace augmap
