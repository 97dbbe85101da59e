#include "sources/live_source.h"

#include <utility>

namespace augmap {
namespace {
constexpr auto kRateWindow = std::chrono::seconds(5);
constexpr std::size_t kMaxWarnings = 200;
}  // namespace

LiveSource::LiveSource(std::string description, std::size_t capacity)
    : m_description(std::move(description)), m_capacity(capacity == 0 ? 1 : capacity) {
    m_status.endpoint = m_description;
    m_status.state = "not connected";
}

void LiveSource::notifyReady(std::unique_lock<std::mutex>& lock) {
    // Called under the lock, so that once setReadyCallback({}) returned it is never called again
    // (the callback only posts a wake-up; it must not call back into this source).
    if (m_ready) m_ready();
    lock.unlock();
    m_cv.notify_all();
}

void LiveSource::push(SensorReading reading) {
    std::unique_lock lock(m_mutex);
    if (m_closed) return;
    if (m_queue.size() >= m_capacity) {
        if (std::holds_alternative<LaserScan>(m_queue.front())) ++m_status.dropped["queue full"];
        m_queue.pop_front();
    }
    if (std::holds_alternative<LaserScan>(reading)) ++m_status.scans_queued;
    m_queue.push_back(std::move(reading));
    notifyReady(lock);
}

void LiveSource::dropScan(std::string_view reason) {
    std::lock_guard lock(m_mutex);
    ++m_status.dropped[std::string(reason)];
    ++m_refused;
}

void LiveSource::noteMessage(std::string_view channel) {
    std::lock_guard lock(m_mutex);
    const Clock::time_point now = Clock::now();
    auto it = m_arrivals.find(channel);
    if (it == m_arrivals.end())
        it = m_arrivals.emplace(std::string(channel), std::deque<Clock::time_point>{}).first;
    it->second.push_back(now);
    while (!it->second.empty() && now - it->second.front() > kRateWindow) it->second.pop_front();
    if (channel == "scan") ++m_status.scans_received;
}

void LiveSource::noteOdometry() {
    std::lock_guard lock(m_mutex);
    m_last_odometry = Clock::now();
}

void LiveSource::warn(std::string message) {
    std::lock_guard lock(m_mutex);
    if (m_warnings.size() + m_pending_warnings.size() < kMaxWarnings)
        m_pending_warnings.push_back(std::move(message));
}

void LiveSource::setConnection(bool connected, std::string state) {
    std::lock_guard lock(m_mutex);
    if (connected && !m_status.connected && m_was_connected) ++m_status.reconnects;
    m_was_connected = m_was_connected || connected;
    m_status.connected = connected;
    m_status.state = std::move(state);
}

void LiveSource::close() {
    std::unique_lock lock(m_mutex);
    m_closed = true;
    m_status.connected = false;
    notifyReady(lock);
}

std::optional<SensorReading> LiveSource::next() {
    std::lock_guard lock(m_mutex);
    if (!m_pending_warnings.empty()) {
        for (std::string& w : m_pending_warnings) m_warnings.push_back(std::move(w));
        m_pending_warnings.clear();
    }
    if (m_queue.empty()) return std::nullopt;
    SensorReading r = std::move(m_queue.front());
    m_queue.pop_front();
    return r;
}

std::size_t LiveSource::skippedLines() const {
    std::lock_guard lock(m_mutex);
    return m_refused;
}

const std::vector<std::string>& LiveSource::warnings() const {
    return m_warnings;
}

bool LiveSource::ended() const {
    std::lock_guard lock(m_mutex);
    return m_closed && m_queue.empty();
}

void LiveSource::waitForReading(std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_mutex);
    m_cv.wait_for(lock, timeout, [this] { return m_closed || !m_queue.empty(); });
}

void LiveSource::setReadyCallback(std::function<void()> ready) {
    std::lock_guard lock(m_mutex);
    m_ready = std::move(ready);
}

std::optional<LinkStatus> LiveSource::linkStatus() const {
    std::lock_guard lock(m_mutex);
    LinkStatus s = m_status;
    const Clock::time_point now = Clock::now();
    for (const auto& [channel, times] : m_arrivals) {
        std::size_t recent = 0;
        for (const Clock::time_point& t : times)
            if (now - t <= kRateWindow) ++recent;
        s.rates_hz[channel] =
            static_cast<double>(recent) / std::chrono::duration<double>(kRateWindow).count();
    }
    if (m_last_odometry)
        s.odometry_age = std::chrono::duration<double>(now - *m_last_odometry).count();
    return s;
}

namespace {
class LiveReader final : public SensorSource {
public:
    explicit LiveReader(std::shared_ptr<LiveSource> live) : m_live(std::move(live)) {}
    ~LiveReader() override { m_live->setReadyCallback({}); }
    std::optional<SensorReading> next() override { return m_live->next(); }
    double progress() const override { return m_live->progress(); }
    std::string description() const override { return m_live->description(); }
    std::size_t skippedLines() const override { return m_live->skippedLines(); }
    const std::vector<std::string>& warnings() const override { return m_live->warnings(); }
    bool isLive() const override { return true; }
    bool ended() const override { return m_live->ended(); }
    void waitForReading(std::chrono::milliseconds timeout) override {
        m_live->waitForReading(timeout);
    }
    void setReadyCallback(std::function<void()> ready) override {
        m_live->setReadyCallback(std::move(ready));
    }
    std::optional<LinkStatus> linkStatus() const override { return m_live->linkStatus(); }

private:
    std::shared_ptr<LiveSource> m_live;
};
}  // namespace

std::unique_ptr<SensorSource> readerOf(std::shared_ptr<LiveSource> live) {
    return std::make_unique<LiveReader>(std::move(live));
}

}  // namespace augmap
