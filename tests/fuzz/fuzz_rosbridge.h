#pragma once

// Shared by the rosbridge fuzz targets: what augmap does with one received frame, as the
// rosbridge server (app/rosbridge/rosbridge_server.cpp) and client (rosbridge_client.cpp) do it,
// minus the socket: a "fragment" goes to the reassembler and, when complete, is parsed again; a
// "publish" has its msg read as its topic's message type, and the readings go through the stream
// assembler (tf buffer, odometry interpolation) into a live source, which is drained.

#include <memory>
#include <string>

#include "rosbridge/ros_messages.h"
#include "rosbridge/rosbridge_frame.h"
#include "rosbridge/stream_assembler.h"
#include "sources/live_source.h"

namespace augmap::fuzz {

struct RosbridgeSession {
    std::shared_ptr<LiveSource> live = std::make_shared<LiveSource>("fuzz", 64);
    StreamAssembler assembler{live, {}, 8};
    ros::FragmentAssembler fragments{1 << 20, 4};
};

// A "publish" read as its topic's message, as the client (scan, tf, odom, imu) and the server
// (/Edited_map) pick the reader by topic; a frame on another topic is not read.
inline void readMessages(RosbridgeSession& s, const ros::Frame& f) {
    const auto op = f.doc.find("op");
    if (op == f.doc.end() || !op->is_string() || *op != "publish") return;
    const auto msg = f.doc.find("msg");
    const auto topic_it = f.doc.find("topic");
    if (msg == f.doc.end() || topic_it == f.doc.end() || !topic_it->is_string()) return;
    const std::string& topic = topic_it->get_ref<const std::string&>();
    (void)ros::styleOf(*msg);
    try {
        if (topic == "/Edited_map") {
            (void)ros::readOccupancyGrid(*msg, f.data ? &*f.data : nullptr);
        } else if (topic == "/scan") {
            std::string frame;
            LaserScan scan = ros::readLaserScan(*msg, &frame);
            s.assembler.onScan(std::move(scan), frame);
        } else if (topic == "/odom") {
            s.assembler.onOdometry(ros::readOdometry(*msg), "", "");
        } else if (topic == "/tf" || topic == "/tf_static") {
            s.assembler.onTf(ros::readTfMessage(*msg), topic == "/tf_static");
        } else if (topic == "/imu") {
            s.assembler.onImu(ros::readImu(*msg));
        }
    } catch (const ros::MessageError&) {
    }
    while (s.live->next()) {
    }
}

// One text frame: parsed, reassembled when it is a fragment (the whole text parsed once more,
// with fragments no longer allowed, as the server does), and read.
inline void textFrame(RosbridgeSession& s, std::string_view text, bool allow_fragment = true) {
    try {
        const ros::Frame f = ros::parseJsonFrame(text);
        const auto op = f.doc.find("op");
        if (allow_fragment && op != f.doc.end() && op->is_string() && *op == "fragment") {
            if (const auto whole = s.fragments.add(f.doc)) textFrame(s, *whole, false);
            return;
        }
        readMessages(s, f);
    } catch (const ros::FrameError&) {
    }
}

}  // namespace augmap::fuzz
