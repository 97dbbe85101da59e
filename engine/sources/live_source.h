#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "sources/sensor_source.h"

namespace augmap {

// A live source fed by a robot link: the link's threads push readings and status, the pipeline's
// thread pulls them. The only state shared between the two sides is behind one mutex, and the
// consumer gets copies; nothing it reads can change under it.
class LiveSource : public SensorSource {
public:
    // `capacity` readings are queued at most; past it the oldest is dropped (and counted).
    explicit LiveSource(std::string description, std::size_t capacity = 4096);

    // --- producer side (any thread) ---
    // Queues a reading in arrival order. Scans must already carry their odometry pose.
    void push(SensorReading reading);
    // Counts a scan the link refused (no odometry at its stamp, wrong size...) under `reason`.
    void dropScan(std::string_view reason);
    // Records a message received on `channel` ("scan", "odom", "tf", "imu") for the rates.
    void noteMessage(std::string_view channel);
    // Records that odometry arrived now (for the odometry age).
    void noteOdometry();
    // Keeps a warning for the operator (capped, oldest kept first), e.g. "time went backwards".
    void warn(std::string message);
    // Sets the connection state shown to the operator.
    void setConnection(bool connected, std::string state);
    // Ends the stream: once the queue is drained, ended() is true.
    void close();

    // --- consumer side (the pipeline's thread) ---
    std::optional<SensorReading> next() override;
    double progress() const override { return 0.0; }
    std::string description() const override { return m_description; }
    std::size_t skippedLines() const override;
    const std::vector<std::string>& warnings() const override;
    bool isLive() const override { return true; }
    bool ended() const override;
    void waitForReading(std::chrono::milliseconds timeout) override;
    void setReadyCallback(std::function<void()> ready) override;
    std::optional<LinkStatus> linkStatus() const override;

private:
    using Clock = std::chrono::steady_clock;
    void notifyReady(std::unique_lock<std::mutex>& lock);

    const std::string m_description;
    const std::size_t m_capacity;
    mutable std::mutex m_mutex;
    std::condition_variable m_cv;
    std::deque<SensorReading> m_queue;
    bool m_closed = false;
    bool m_was_connected = false;  // connected once: a later connection is a reconnect
    std::function<void()> m_ready;
    LinkStatus m_status;
    std::map<std::string, std::deque<Clock::time_point>, std::less<>> m_arrivals;
    std::optional<Clock::time_point> m_last_odometry;
    std::vector<std::string> m_pending_warnings;
    std::size_t m_refused = 0;
    // Consumer-side copy of the warnings, so warnings() can hand out a stable reference.
    mutable std::vector<std::string> m_warnings;
};

// A SensorSource for the pipeline that reads a LiveSource the link keeps feeding: the link owns
// the LiveSource (shared), the pipeline owns this handle.
std::unique_ptr<SensorSource> readerOf(std::shared_ptr<LiveSource> live);

}  // namespace augmap
