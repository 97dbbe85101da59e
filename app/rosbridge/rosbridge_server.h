#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pipeline/map_link.h"

namespace augmap {

struct RosbridgeServerOptions {
    std::string address = "127.0.0.1";  // listen on loopback unless told otherwise
    std::uint16_t port = 9090;          // 0: any free port (see RosbridgeServer::port())
    // Largest message (one frame, or one reassembled set of fragments) taken from a client;
    // larger ones get a status error.
    std::size_t max_message_bytes = 64u << 20;
    // Bytes queued for one client beyond what its socket holds; past it the oldest maps go first.
    std::size_t max_queue_bytes = 64u << 20;
    std::size_t max_clients = 1000;
    // Relay the stream being mapped (/scan, /odom, /tf, /tf_static, /imu): for simulators and
    // logs; a live robot already publishes it.
    bool relay_stream = true;
};

// What one server has done, for logs and tests.
struct RosbridgeServerStats {
    std::size_t clients = 0;
    std::uint64_t frames_sent = 0;
    std::uint64_t frames_dropped = 0;  // for slow clients
    std::uint64_t edits_received = 0;
    std::uint64_t requests_refused = 0;
    std::size_t scan_subscribers = 0;  // subscriptions to /scan now (a client mapping the stream)
};

class RosbridgeServerThread;

// A rosbridge v2 server (websocket, JSON and CBOR) on its own thread: publishes /map (M,
// latched), /map_to_unity (H), /map_robot (G) and the relayed stream, takes /Edited_map from
// clients. As a MapLink its calls from the pipeline's thread only queue work (they never wait on
// a client).
class RosbridgeServer final : public MapLink {
public:
    // Listens at options.address:options.port. Throws std::runtime_error when that fails.
    // Needs a QCoreApplication (see ensureQtCoreApplication()).
    static std::shared_ptr<RosbridgeServer> start(const RosbridgeServerOptions& options);
    ~RosbridgeServer() override;
    RosbridgeServer(const RosbridgeServer&) = delete;
    RosbridgeServer& operator=(const RosbridgeServer&) = delete;

    // "ws://ADDRESS:PORT" it listens on.
    std::string url() const { return m_url; }
    std::uint16_t port() const { return m_port; }
    // True when clients sent edits the pipeline has not taken yet.
    bool hasRemoteEdits() const;
    RosbridgeServerStats stats() const;
    // Stops listening and drops every client, at once (returns once the port is free); what the
    // pipeline still hands it is dropped. For the app, whose worker may hold it a little longer.
    void close();
    // Serves the relayed stream or not from now on (the options' relay_stream): the app's server
    // outlives runs, of a log (relayed) and of a live robot (not: it publishes its own).
    void setRelayStream(bool relay);

    void publishMaps(const MapUpdate& update) override;
    void relayReading(const SensorReading& reading) override;
    std::vector<OccupancyGrid> takeRemoteEdits() override;

private:
    RosbridgeServer() = default;
    std::unique_ptr<RosbridgeServerThread> m_thread;
    std::string m_url;
    std::uint16_t m_port = 0;
};

// Creates the QCoreApplication a headless program needs for Qt networking, if there is none.
// Call from the main thread.
void ensureQtCoreApplication();

}  // namespace augmap
