#include "cli_rosbridge.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli_run.h"

namespace augmap::cli {

std::vector<std::string> rosbridgeServerOptions() {
    return {"rosbridge-listen", "rosbridge-wait"};
}

std::vector<std::string> rosbridgeClientOptions() {
    return {"rosbridge",       "scan-topic",           "odom-topic",
            "tf-topic",        "tf-static-topic",      "imu-topic",
            "map-topic",       "odom-frame",           "base-frame",
            "rosbridge-style", "rosbridge-compression"};
}

std::shared_ptr<RosbridgeServer> startRosbridgeServer(const Args& args, bool relay_stream) {
    const std::optional<std::string> listen = args.value("rosbridge-listen");
    if (!listen) return nullptr;
    RosbridgeServerOptions o;
    o.relay_stream = relay_stream;
    std::string port = *listen;
    if (const auto colon = listen->rfind(':'); colon != std::string::npos) {
        o.address = listen->substr(0, colon);
        if (o.address.size() >= 2 && o.address.front() == '[' && o.address.back() == ']')
            o.address = o.address.substr(1, o.address.size() - 2);
        port = listen->substr(colon + 1);
    }
    try {
        std::size_t used = 0;
        const long p = std::stol(port, &used);
        if (used != port.size() || p < 0 || p > 65535) throw std::invalid_argument("");
        o.port = static_cast<std::uint16_t>(p);
    } catch (const std::logic_error&) {
        throw UsageError("--rosbridge-listen takes [ADDRESS:]PORT (0..65535), got '" + *listen +
                         "'");
    }
    ensureQtCoreApplication();
    try {
        std::shared_ptr<RosbridgeServer> server = RosbridgeServer::start(o);
        std::fprintf(stderr, "rosbridge: serving %s\n", server->url().c_str());
        std::fflush(stderr);
        const long long wait = args.integer("rosbridge-wait", 0, 0, 1000);
        if (wait > 0) {
            std::fprintf(stderr, "rosbridge: waiting for %lld subscriber(s) of /scan\n", wait);
            while (server->stats().scan_subscribers < static_cast<std::size_t>(wait))
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return server;
    } catch (const std::runtime_error& e) {
        throw RunFailure(e.what());
    }
}

RosbridgeClientOptions rosbridgeClientOptionsFrom(const Args& args) {
    RosbridgeClientOptions o;
    o.url = args.required("rosbridge");
    const auto set = [&](const char* name, std::string& into) {
        if (auto v = args.value(name)) into = *v;
    };
    set("scan-topic", o.scan_topic);
    set("odom-topic", o.odom_topic);
    set("tf-topic", o.tf_topic);
    set("tf-static-topic", o.tf_static_topic);
    set("imu-topic", o.imu_topic);
    set("map-topic", o.map_topic);
    set("odom-frame", o.frames.odom);
    set("base-frame", o.frames.base);
    set("rosbridge-style", o.style);
    set("rosbridge-compression", o.compression);
    if (o.style != "auto" && o.style != "ros1" && o.style != "ros2")
        throw UsageError("--rosbridge-style must be auto, ros1 or ros2");
    if (o.compression != "none" && o.compression != "cbor")
        throw UsageError("--rosbridge-compression must be none or cbor");
    return o;
}

}  // namespace augmap::cli
