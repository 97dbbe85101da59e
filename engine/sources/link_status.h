#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace augmap {

// What an operator needs to know about a live robot link, as one immutable value.
struct LinkStatus {
    bool connected = false;
    std::string endpoint;  // e.g. "http://127.0.0.1:11311" or "ws://robot:9090"
    std::string state;     // one line: "connected", "waiting for the master", "reconnecting"...
    // Messages per second over the last few seconds of wall time, by channel ("scan", "odom",
    // "tf", "imu").
    std::map<std::string, double> rates_hz;
    // Wall-clock seconds since the last odometry (odom -> base tf or /odom); negative: none yet.
    double odometry_age = -1.0;
    std::uint64_t scans_received = 0;
    std::uint64_t scans_queued = 0;                // handed to the mapper
    std::map<std::string, std::uint64_t> dropped;  // scans dropped, by reason
    std::uint64_t reconnects = 0;  // times the link came back after it was lost
};

}  // namespace augmap
