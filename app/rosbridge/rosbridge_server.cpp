#include "rosbridge/rosbridge_server.h"

#include <QCoreApplication>
#include <QHostAddress>
#include <QThread>
#include <QTimer>
#include <QWebSocket>
#include <QWebSocketServer>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "merge/edit_layer.h"
#include "pipeline/mapping_pipeline.h"
#include "rosbridge/png_compression.h"
#include "rosbridge/ros_messages.h"
#include "rosbridge/rosbridge_frame.h"

namespace augmap {

namespace {

using Clock = std::chrono::steady_clock;
using ros::Json;
// Bytes handed to one client's socket and not yet written to the network; more waits in the
// client's own queue, where old maps can still be dropped.
constexpr qint64 kSocketHighWater = 1 << 20;
constexpr std::size_t kMaxReadingsQueued = 20000;  // pipeline -> server, per wake-up
constexpr std::size_t kMaxFragmentSets = 16;       // per client, incoming

enum class Compression { None, Png, Cbor, CborRaw };

struct TopicInfo {
    const char* name;
    const char* package;
    const char* type;
    bool latched;
    bool stream;  // relayed sensor stream (only with relay_stream)
};
constexpr TopicInfo kTopics[] = {
    {"/map", "nav_msgs", "OccupancyGrid", true, false},
    {"/map_to_unity", "nav_msgs", "OccupancyGrid", false, false},
    {"/map_robot", "nav_msgs", "OccupancyGrid", false, false},
    {"/scan", "sensor_msgs", "LaserScan", false, true},
    {"/odom", "nav_msgs", "Odometry", false, true},
    {"/tf", "tf2_msgs", "TFMessage", false, false},
    {"/tf_static", "tf2_msgs", "TFMessage", true, true},
    {"/imu", "sensor_msgs", "Imu", false, true},
};
constexpr const char* kEditTopic = "/Edited_map";

// One message on one topic, encoded on demand once for every subscription that wants it.
struct Outgoing {
    std::string topic;
    bool is_map = false;
    std::shared_ptr<const OccupancyGrid> grid;  // maps
    double stamp = 0.0;
    std::uint32_t seq = 0;
    std::function<Json(bool typed)> make;  // other messages

    const QString& json() {
        if (!m_json) {
            const std::string text =
                is_map ? ros::publishGridJsonText(topic, *grid, stamp, seq, "map", ros::Style::Ros1)
                       : Json{{"op", "publish"}, {"topic", topic}, {"msg", make(false)}}.dump();
            m_json = QString::fromStdString(text);
        }
        return *m_json;
    }
    const QString& png() {
        if (!m_png) m_png = pngCompressedFrame(json().toUtf8());
        return *m_png;
    }
    const QByteArray& cbor() {
        if (!m_cbor) {
            const Json msg =
                is_map ? ros::occupancyGridJson(*grid, stamp, seq, "map", ros::Style::Ros1, true)
                       : make(true);
            const std::vector<std::uint8_t> bytes =
                Json::to_cbor(Json{{"op", "publish"}, {"topic", topic}, {"msg", msg}});
            m_cbor = QByteArray(reinterpret_cast<const char*>(bytes.data()),
                                static_cast<qsizetype>(bytes.size()));
        }
        return *m_cbor;
    }
    const QByteArray& cborRaw() {  // maps only
        if (!m_cbor_raw) {
            const auto now = std::chrono::system_clock::now().time_since_epoch();
            const double t = std::chrono::duration<double>(now).count();
            const Json time = ros::timeJson(t, ros::Style::Ros1);
            Json msg = {
                {"secs", time["secs"]},
                {"nsecs", time["nsecs"]},
                {"bytes", Json::binary(ros::serializeOccupancyGridRos1(*grid, stamp, seq, "map"))}};
            const std::vector<std::uint8_t> bytes =
                Json::to_cbor(Json{{"op", "publish"}, {"topic", topic}, {"msg", msg}});
            m_cbor_raw = QByteArray(reinterpret_cast<const char*>(bytes.data()),
                                    static_cast<qsizetype>(bytes.size()));
        }
        return *m_cbor_raw;
    }

private:
    std::optional<QString> m_json, m_png;
    std::optional<QByteArray> m_cbor, m_cbor_raw;
};
using OutgoingPtr = std::shared_ptr<Outgoing>;

struct Subscription {
    std::string id, topic;
    Compression compression = Compression::None;
    int throttle_ms = 0;
    int queue_length = 0;
    int fragment_size = 0;
    bool sent_once = false;
    Clock::time_point last_sent;
    std::deque<OutgoingPtr> held;  // throttled
    bool timer_armed = false;
};

struct QueuedFrame {
    QString text;
    QByteArray binary;
    bool is_binary = false;
    bool is_map = false;
    std::string sub_id;
    qint64 bytes = 0;
};

enum Level { kInfo = 0, kWarning = 1, kError = 2, kNone = 3 };

struct Client {
    QWebSocket* socket = nullptr;
    std::map<std::string, Subscription> subs;
    std::deque<QueuedFrame> queue;
    qint64 queued_bytes = 0;
    std::uint64_t dropped_unreported = 0;
    int level = kError;
    std::set<std::string> advertised;
    ros::FragmentAssembler fragments{0, kMaxFragmentSets};  // limit set when connected
    std::uint64_t next_sub = 0;
};

// What the pipeline's thread hands to the server's thread.
struct Maps {
    std::shared_ptr<const OccupancyGrid> g, h, m;
    double stamp = 0.0;
    Pose2D pose, odom;
    bool have_scan = false;
};

struct Inbox {
    std::mutex mutex;
    std::deque<SensorReading> readings;
    std::optional<Maps> maps;
    bool posted = false;
    std::vector<OccupancyGrid> edits;
    RosbridgeServerStats stats;
};

class ServerCore : public QObject {
public:
    ServerCore(RosbridgeServerOptions options, std::shared_ptr<Inbox> inbox)
        : m_options(std::move(options)), m_inbox(std::move(inbox)) {}

    // Listens; "" on success, else why not. Runs on the server's thread.
    std::string listen() {
        m_server =
            new QWebSocketServer(QStringLiteral("augmap"), QWebSocketServer::NonSecureMode, this);
        QHostAddress address;
        const QString a = QString::fromStdString(m_options.address);
        if (a == QLatin1String("localhost"))
            address = QHostAddress(QHostAddress::LocalHost);
        else if (!address.setAddress(a))
            return "'" + m_options.address + "' is not an IP address";
        QObject::connect(m_server, &QWebSocketServer::newConnection, this,
                         [this] { onNewConnection(); });
        if (!m_server->listen(address, m_options.port))
            return "cannot listen on " + m_options.address + ":" + std::to_string(m_options.port) +
                   ": " + m_server->errorString().toStdString();
        return {};
    }
    std::uint16_t port() const { return m_server ? m_server->serverPort() : 0; }
    void setRelayStream(bool relay) { m_options.relay_stream = relay; }
    void close() {
        if (m_server) m_server->close();
        for (auto& [socket, client] : m_clients) {
            QObject::disconnect(socket, nullptr, this, nullptr);
            socket->abort();
            socket->deleteLater();
        }
        m_clients.clear();
        m_latched.clear();
        updateStats();
    }

    // Takes what the pipeline queued and sends it to the subscribers.
    void drain() {
        std::deque<SensorReading> readings;
        std::optional<Maps> maps;
        {
            std::lock_guard lock(m_inbox->mutex);
            readings.swap(m_inbox->readings);
            maps.swap(m_inbox->maps);
            m_inbox->posted = false;
        }
        for (const SensorReading& r : readings) relay(r);
        if (maps) publishMaps(*maps);
        updateStats();
    }

private:
    // ---- outgoing -------------------------------------------------------------------------
    OutgoingPtr gridMessage(const char* topic, std::shared_ptr<const OccupancyGrid> grid,
                            double stamp) {
        auto o = std::make_shared<Outgoing>();
        o->topic = topic;
        o->is_map = true;
        o->grid = std::move(grid);
        o->stamp = stamp;
        o->seq = m_seq[topic]++;
        return o;
    }
    OutgoingPtr message(const char* topic, std::function<Json(std::uint32_t, bool)> make) {
        auto o = std::make_shared<Outgoing>();
        o->topic = topic;
        o->seq = m_seq[topic]++;
        o->make = [make = std::move(make), seq = o->seq](bool typed) { return make(seq, typed); };
        return o;
    }

    void publishMaps(const Maps& maps) {
        if (maps.m) broadcast(gridMessage("/map", maps.m, maps.stamp));
        if (maps.h) broadcast(gridMessage("/map_to_unity", maps.h, maps.stamp));
        if (maps.g) broadcast(gridMessage("/map_robot", maps.g, maps.stamp));
        if (maps.have_scan) {
            // map -> odom: the correction that puts the odometry pose onto the mapper's pose.
            const Pose2D map_to_odom = maps.pose.compose(maps.odom.inverse());
            const ros::Transform t{"map", "odom", maps.stamp, map_to_odom};
            broadcast(message("/tf", [t](std::uint32_t, bool) {
                return ros::tfMessageJson({t}, ros::Style::Ros1);
            }));
        }
    }

    void relay(const SensorReading& r) {
        if (!m_options.relay_stream) return;
        if (const auto* scan = std::get_if<LaserScan>(&r)) {
            if (!m_laser_offset || !(*m_laser_offset == scan->laser_offset)) {
                m_laser_offset = scan->laser_offset;
                const ros::Transform t{"base_link", "laser", scan->stamp, scan->laser_offset};
                broadcast(message("/tf_static", [t](std::uint32_t, bool) {
                    return ros::tfMessageJson({t}, ros::Style::Ros1);
                }));
            }
            const ros::Transform t{"odom", "base_link", scan->stamp, scan->odom};
            broadcast(message("/tf", [t](std::uint32_t, bool) {
                return ros::tfMessageJson({t}, ros::Style::Ros1);
            }));
            auto s = std::make_shared<const LaserScan>(*scan);
            broadcast(message("/scan", [s](std::uint32_t seq, bool typed) {
                return ros::laserScanJson(*s, seq, "laser", ros::Style::Ros1, typed);
            }));
        } else if (const auto* odom = std::get_if<Odometry>(&r)) {
            const Odometry o = *odom;
            broadcast(message("/odom", [o](std::uint32_t seq, bool) {
                return ros::odometryJson(o, seq, "odom", "base_link", ros::Style::Ros1);
            }));
        } else if (const auto* imu = std::get_if<Imu>(&r)) {
            const Imu i = *imu;
            broadcast(message("/imu", [i](std::uint32_t seq, bool) {
                return ros::imuJson(i, seq, "imu", ros::Style::Ros1);
            }));
        }
    }

    void broadcast(const OutgoingPtr& out) {
        if (const TopicInfo* t = topic(out->topic); t && t->latched) m_latched[out->topic] = out;
        for (auto& [socket, client] : m_clients)
            for (auto& [id, sub] : client->subs)
                if (sub.topic == out->topic) deliver(*client, sub, out);
    }

    void deliver(Client& c, Subscription& s, const OutgoingPtr& out) {
        const auto now = Clock::now();
        const auto period = std::chrono::milliseconds(s.throttle_ms);
        if (s.throttle_ms == 0 || !s.sent_once || now - s.last_sent >= period) {
            s.sent_once = true;
            s.last_sent = now;
            s.held.clear();  // older than `out` (a late timer must not send them after it)
            send(c, s, *out);
            return;
        }
        // Throttled: keep the newest queue_length (at least one, so the last map is not lost).
        s.held.push_back(out);
        while (s.held.size() > static_cast<std::size_t>(std::max(1, s.queue_length)))
            s.held.pop_front();
        armThrottle(
            c, s,
            std::chrono::duration_cast<std::chrono::milliseconds>(s.last_sent + period - now));
    }

    void armThrottle(Client& c, Subscription& s, std::chrono::milliseconds wait) {
        if (s.timer_armed) return;
        s.timer_armed = true;
        QWebSocket* socket = c.socket;
        const std::string id = s.id;
        QTimer::singleShot(std::max<std::chrono::milliseconds>(wait, std::chrono::milliseconds(1)),
                           this, [this, socket, id] {
                               auto ci = m_clients.find(socket);
                               if (ci == m_clients.end()) return;
                               auto si = ci->second->subs.find(id);
                               if (si == ci->second->subs.end()) return;
                               Subscription& sub = si->second;
                               sub.timer_armed = false;
                               if (sub.held.empty()) return;
                               const OutgoingPtr next = sub.held.front();
                               sub.held.pop_front();
                               sub.last_sent = Clock::now();
                               send(*ci->second, sub, *next);
                               if (!sub.held.empty())
                                   armThrottle(*ci->second, sub,
                                               std::chrono::milliseconds(sub.throttle_ms));
                           });
    }

    void send(Client& c, const Subscription& s, Outgoing& out) {
        QueuedFrame f;
        f.is_map = out.is_map;
        f.sub_id = s.id;
        switch (s.compression) {
            case Compression::Cbor:
            case Compression::CborRaw:
                f.is_binary = true;
                f.binary = s.compression == Compression::Cbor ? out.cbor() : out.cborRaw();
                f.bytes = f.binary.size();
                enqueue(c, std::move(f));
                return;
            case Compression::Png:
                f.text = out.png();
                break;
            case Compression::None:
                f.text = out.json();
                break;
        }
        const qsizetype n = f.text.size();
        if (s.fragment_size <= 0 || n <= s.fragment_size) {
            f.bytes = n;
            enqueue(c, std::move(f));
            return;
        }
        const std::string id = s.id + ":" + std::to_string(out.seq);
        const qsizetype total = (n + s.fragment_size - 1) / s.fragment_size;
        for (qsizetype i = 0; i < total; ++i) {
            QueuedFrame part;
            part.is_map = f.is_map;
            part.sub_id = s.id;
            const Json j = {
                {"op", "fragment"},
                {"id", id},
                {"data", f.text.mid(i * s.fragment_size, s.fragment_size).toStdString()},
                {"num", i},
                {"total", total}};
            part.text = QString::fromStdString(j.dump());
            part.bytes = part.text.size();
            enqueue(c, std::move(part));
        }
    }

    void enqueue(Client& c, QueuedFrame f) {
        if (f.is_map && f.bytes > 0) {
            // Only the newest map of a subscription waits: drop older ones still queued.
            for (auto it = c.queue.begin(); it != c.queue.end();) {
                if (it->is_map && it->sub_id == f.sub_id && !isFragmentOf(*it, f)) {
                    c.queued_bytes -= it->bytes;
                    ++c.dropped_unreported;
                    ++m_dropped;
                    it = c.queue.erase(it);
                } else {
                    ++it;
                }
            }
        }
        c.queued_bytes += f.bytes;
        c.queue.push_back(std::move(f));
        while (c.queued_bytes > static_cast<qint64>(m_options.max_queue_bytes) &&
               c.queue.size() > 1) {
            auto victim = std::find_if(c.queue.begin(), c.queue.end() - 1,
                                       [](const QueuedFrame& q) { return q.is_map; });
            if (victim == c.queue.end() - 1) victim = c.queue.begin();
            c.queued_bytes -= victim->bytes;
            ++c.dropped_unreported;
            ++m_dropped;
            c.queue.erase(victim);
        }
        pump(c);
    }

    // Fragments of one map share their subscription; a later fragment must not drop an earlier
    // one of the same set (they are told apart by the fragment id in the text).
    static bool isFragmentOf(const QueuedFrame& queued, const QueuedFrame& f) {
        if (!f.text.startsWith(QLatin1String("{\"op\":\"fragment\""))) return false;
        const auto idOf = [](const QString& t) {
            const qsizetype a = t.indexOf(QLatin1String("\"id\":\""));
            const qsizetype b = t.indexOf(QLatin1Char('"'), a + 6);
            return t.mid(a + 6, b - a - 6);
        };
        return queued.text.startsWith(QLatin1String("{\"op\":\"fragment\"")) &&
               idOf(queued.text) == idOf(f.text);
    }

    void pump(Client& c) {
        while (!c.queue.empty() && c.socket->bytesToWrite() < kSocketHighWater) {
            if (c.dropped_unreported > 0 && c.level <= kWarning) {
                const std::uint64_t n = c.dropped_unreported;
                c.dropped_unreported = 0;
                status(c, kWarning, "",
                       "dropped " + std::to_string(n) +
                           " messages for this slow connection (oldest maps first)");
            }
            QueuedFrame f = std::move(c.queue.front());
            c.queue.pop_front();
            c.queued_bytes -= f.bytes;
            if (f.is_binary)
                c.socket->sendBinaryMessage(f.binary);
            else
                c.socket->sendTextMessage(f.text);
            ++m_sent;
        }
    }

    void sendText(Client& c, const Json& j) {
        QueuedFrame f;
        f.text = QString::fromStdString(j.dump());
        f.bytes = f.text.size();
        enqueue(c, std::move(f));
    }

    void status(Client& c, int level, const std::string& id, const std::string& msg) {
        if (level == kError) ++m_refused;
        if (level < c.level) return;
        static const char* names[] = {"info", "warning", "error"};
        Json j = {{"op", "status"}, {"level", names[level]}, {"msg", msg}};
        if (!id.empty()) j["id"] = id;
        QueuedFrame f;
        f.text = QString::fromStdString(j.dump());
        f.bytes = f.text.size();
        c.queued_bytes += f.bytes;
        c.queue.push_back(std::move(f));
        pump(c);
    }

    // ---- connections ----------------------------------------------------------------------
    void onNewConnection() {
        while (QWebSocket* socket = m_server->nextPendingConnection()) {
            if (m_clients.size() >= m_options.max_clients) {
                socket->close(QWebSocketProtocol::CloseCodePolicyViolated,
                              QStringLiteral("too many clients"));
                socket->deleteLater();
                continue;
            }
            // Qt closes a connection past its own limits; below them (twice ours) a message that
            // is too large gets a status error and the connection stays up.
            const auto qt_limit = static_cast<quint64>(m_options.max_message_bytes) * 2 + 1024;
            socket->setMaxAllowedIncomingMessageSize(qt_limit);
            socket->setMaxAllowedIncomingFrameSize(qt_limit);
            auto client = std::make_unique<Client>();
            client->socket = socket;
            client->fragments =
                ros::FragmentAssembler(m_options.max_message_bytes, kMaxFragmentSets);
            m_clients.emplace(socket, std::move(client));
            QObject::connect(socket, &QWebSocket::textMessageReceived, this,
                             [this, socket](const QString& text) { onText(socket, text); });
            QObject::connect(socket, &QWebSocket::binaryMessageReceived, this,
                             [this, socket](const QByteArray& b) { onBinary(socket, b); });
            QObject::connect(socket, &QWebSocket::bytesWritten, this, [this, socket](qint64) {
                auto it = m_clients.find(socket);
                if (it != m_clients.end()) pump(*it->second);
            });
            QObject::connect(socket, &QWebSocket::disconnected, this, [this, socket] {
                m_clients.erase(socket);
                socket->deleteLater();
                updateStats();
            });
        }
        updateStats();
    }

    void onText(QWebSocket* socket, const QString& text) {
        auto it = m_clients.find(socket);
        if (it == m_clients.end()) return;
        const QByteArray utf8 = text.toUtf8();
        handleText(*it->second, std::string_view(utf8.constData(), utf8.size()), true);
        updateStats();
    }

    void onBinary(QWebSocket* socket, const QByteArray& bytes) {
        auto it = m_clients.find(socket);
        if (it == m_clients.end()) return;
        Client& c = *it->second;
        if (static_cast<std::size_t>(bytes.size()) > m_options.max_message_bytes) {
            status(c, kError, "", tooLarge(static_cast<std::size_t>(bytes.size())));
            return;
        }
        try {
            ros::Frame f = ros::parseCborFrame(std::string_view(bytes.constData(), bytes.size()));
            dispatch(c, f, true);
        } catch (const ros::FrameError& e) {
            status(c, kError, "", e.what());
        }
        updateStats();
    }

    std::string tooLarge(std::size_t n) const {
        return "message of " + std::to_string(n) + " bytes is larger than the limit of " +
               std::to_string(m_options.max_message_bytes) + " bytes";
    }

    void handleText(Client& c, std::string_view text, bool allow_fragment) {
        if (text.size() > m_options.max_message_bytes) {
            status(c, kError, "", tooLarge(text.size()));
            return;
        }
        try {
            ros::Frame f = ros::parseJsonFrame(text);
            dispatch(c, f, allow_fragment);
        } catch (const ros::FrameError& e) {
            status(c, kError, "", e.what());
        }
    }

    void dispatch(Client& c, ros::Frame& f, bool allow_fragment) {
        std::string id;
        try {
            id = ros::stringField(f.doc, "id").value_or("");
        } catch (const ros::FrameError&) {
            if (f.doc["id"].is_number()) id = f.doc["id"].dump();
        }
        try {
            const std::optional<std::string> op = ros::stringField(f.doc, "op");
            if (!op) throw ros::FrameError("the message has no \"op\"");
            if (*op == "subscribe")
                subscribe(c, f.doc, id);
            else if (*op == "unsubscribe")
                unsubscribe(c, f.doc, id);
            else if (*op == "advertise")
                advertise(c, f.doc, id);
            else if (*op == "unadvertise")
                c.advertised.erase(requiredTopic(f.doc));
            else if (*op == "publish")
                publish(c, f, id);
            else if (*op == "call_service")
                callService(c, f.doc, id);
            else if (*op == "fragment" && allow_fragment)
                fragment(c, f.doc);
            else if (*op == "set_level")
                setLevel(c, f.doc, id);
            else
                throw ros::FrameError("unknown op '" + *op + "'");
        } catch (const ros::FrameError& e) {
            status(c, kError, id, e.what());
        } catch (const ros::MessageError& e) {
            status(c, kError, id, e.what());
        } catch (const EditError& e) {
            status(c, kError, id, e.what());
        } catch (const nlohmann::json::exception& e) {
            status(c, kError, id, e.what());
        }
    }

    static const TopicInfo* topic(const std::string& name) {
        for (const TopicInfo& t : kTopics)
            if (name == t.name) return &t;
        return nullptr;
    }
    const TopicInfo* served(const std::string& name) const {
        const TopicInfo* t = topic(name);
        return t && (!t->stream || m_options.relay_stream) ? t : nullptr;
    }

    static std::string requiredTopic(const nlohmann::json& doc) {
        std::optional<std::string> t = ros::stringField(doc, "topic");
        if (!t || t->empty()) throw ros::FrameError("the message has no \"topic\"");
        return *t;
    }

    void subscribe(Client& c, const nlohmann::json& doc, std::string id) {
        const std::string name = requiredTopic(doc);
        const TopicInfo* t = served(name);
        if (!t) throw ros::FrameError("topic " + name + " is not served here (see /rosapi/topics)");
        if (auto type = ros::stringField(doc, "type");
            type && !type->empty() && !ros::isType(*type, t->package, t->type))
            throw ros::FrameError("topic " + name + " has type " + t->package + "/" + t->type +
                                  ", not " + *type);
        Subscription s;
        s.topic = name;
        const std::string comp = ros::stringField(doc, "compression").value_or("none");
        if (comp == "none" || comp.empty())
            s.compression = Compression::None;
        else if (comp == "png")
            s.compression = Compression::Png;
        else if (comp == "cbor")
            s.compression = Compression::Cbor;
        else if (comp == "cbor-raw")
            s.compression = Compression::CborRaw;
        else
            throw ros::FrameError("compression '" + comp +
                                  "' is not one of none, png, cbor, cbor-raw");
        if (s.compression == Compression::CborRaw && std::string(t->type) != "OccupancyGrid")
            throw ros::FrameError("cbor-raw is served for the map topics only");
        s.throttle_ms = static_cast<int>(ros::integerField(doc, "throttle_rate", 0, 0, 86'400'000));
        s.queue_length = static_cast<int>(ros::integerField(doc, "queue_length", 0, 0, 10000));
        s.fragment_size =
            static_cast<int>(ros::integerField(doc, "fragment_size", 0, 0, 1LL << 30));
        if (id.empty()) id = "subscribe:" + name + ":" + std::to_string(++c.next_sub);
        s.id = id;
        Subscription& sub = c.subs[id] = std::move(s);
        if (auto l = m_latched.find(name); l != m_latched.end()) {
            sub.sent_once = true;
            sub.last_sent = Clock::now();
            send(c, sub, *l->second);
        }
    }

    void unsubscribe(Client& c, const nlohmann::json& doc, const std::string& id) {
        const std::string name = requiredTopic(doc);
        if (!id.empty()) {
            auto it = c.subs.find(id);
            if (it == c.subs.end() || it->second.topic != name) {
                status(c, kWarning, id, "no subscription " + id + " to " + name);
                return;
            }
            c.subs.erase(it);
            return;
        }
        std::erase_if(c.subs, [&](const auto& e) { return e.second.topic == name; });
    }

    void advertise(Client& c, const nlohmann::json& doc, const std::string&) {
        const std::string name = requiredTopic(doc);
        if (name != kEditTopic)
            throw ros::FrameError("augmap takes " + std::string(kEditTopic) +
                                  " only; cannot advertise " + name);
        const std::string type = ros::stringField(doc, "type").value_or("");
        if (!ros::isType(type, "nav_msgs", "OccupancyGrid"))
            throw ros::FrameError(name + " takes nav_msgs/OccupancyGrid, not '" + type + "'");
        c.advertised.insert(name);
    }

    void publish(Client&, ros::Frame& f, const std::string&) {
        const std::string name = requiredTopic(f.doc);
        if (name != kEditTopic)
            throw ros::FrameError("augmap takes " + std::string(kEditTopic) +
                                  " only; cannot publish on " + name);
        if (!f.data_error.empty()) throw ros::MessageError(f.data_error);
        auto msg = f.doc.find("msg");
        if (msg == f.doc.end() || !msg->is_object())
            throw ros::FrameError("publish has no \"msg\" object");
        ros::GridIn in = ros::readOccupancyGrid(*msg, f.data ? &*f.data : nullptr);
        if (std::abs(in.yaw) > 1e-9)
            throw ros::MessageError("info.origin.orientation is rotated; " + name +
                                    " takes maps aligned with the map frame");
        if (!in.frame_id.empty() && in.frame_id != "map")
            throw ros::MessageError("header.frame_id is '" + in.frame_id + "'; " + name +
                                    " takes maps in the map frame");
        EditLayer::fromGrid(in.grid);  // throws EditError naming the first bad value
        std::lock_guard lock(m_inbox->mutex);
        m_inbox->edits.push_back(std::move(in.grid));
        ++m_inbox->stats.edits_received;
    }

    void callService(Client& c, const nlohmann::json& doc, const std::string& id) {
        const std::string service = ros::stringField(doc, "service").value_or("");
        Json reply = {{"op", "service_response"}, {"service", service}};
        if (!id.empty()) reply["id"] = id;
        if (service == "/rosapi/topics") {
            Json topics = Json::array(), types = Json::array();
            for (const TopicInfo& t : kTopics) {
                if (!served(t.name)) continue;
                topics.push_back(t.name);
                types.push_back(ros::typeName(t.package, t.type, ros::Style::Ros1));
            }
            topics.push_back(kEditTopic);
            types.push_back("nav_msgs/OccupancyGrid");
            reply["values"] = {{"topics", topics}, {"types", types}};
            reply["result"] = true;
        } else if (service == "/rosapi/topic_type") {
            std::string name;
            auto args = doc.find("args");
            if (args != doc.end() && args->is_object())
                name = ros::stringField(*args, "topic").value_or("");
            std::string type;
            if (name == kEditTopic)
                type = "nav_msgs/OccupancyGrid";
            else if (const TopicInfo* t = served(name))
                type = ros::typeName(t->package, t->type, ros::Style::Ros1);
            reply["values"] = {{"type", type}};
            reply["result"] = true;
        } else {
            reply["values"] = "service " + service + " is not offered here";
            reply["result"] = false;
            sendText(c, reply);
            status(c, kError, id, "service " + service + " is not offered here");
            return;
        }
        sendText(c, reply);
    }

    void fragment(Client& c, const nlohmann::json& doc) {
        if (std::optional<std::string> whole = c.fragments.add(doc))
            handleText(c, *whole, false);
    }

    void setLevel(Client& c, const nlohmann::json& doc, const std::string&) {
        const std::string level = ros::stringField(doc, "level").value_or("");
        if (level == "info")
            c.level = kInfo;
        else if (level == "warning")
            c.level = kWarning;
        else if (level == "error")
            c.level = kError;
        else if (level == "none")
            c.level = kNone;
        else
            throw ros::FrameError("level '" + level + "' is not info, warning, error or none");
    }

    void updateStats() {
        std::lock_guard lock(m_inbox->mutex);
        m_inbox->stats.clients = m_clients.size();
        m_inbox->stats.frames_sent = m_sent;
        m_inbox->stats.frames_dropped = m_dropped;
        m_inbox->stats.requests_refused = m_refused;
        std::size_t scans = 0;
        for (const auto& [socket, client] : m_clients)
            for (const auto& [id, sub] : client->subs) scans += sub.topic == "/scan";
        m_inbox->stats.scan_subscribers = scans;
    }

    RosbridgeServerOptions m_options;
    std::shared_ptr<Inbox> m_inbox;
    QWebSocketServer* m_server = nullptr;  // child, made on the server's thread
    std::map<QWebSocket*, std::unique_ptr<Client>> m_clients;
    std::map<std::string, OutgoingPtr> m_latched;
    std::map<std::string, std::uint32_t> m_seq;
    std::optional<Pose2D> m_laser_offset;
    std::uint64_t m_sent = 0, m_dropped = 0, m_refused = 0;
};

}  // namespace

// The server's thread and the core living in it.
class RosbridgeServerThread {
public:
    QThread thread;
    ServerCore* core = nullptr;
    std::shared_ptr<Inbox> inbox = std::make_shared<Inbox>();

    ~RosbridgeServerThread() {
        if (core) {
            ServerCore* c = core;
            QMetaObject::invokeMethod(
                c,
                [c] {
                    delete c;
                    QThread::currentThread()->quit();
                },
                Qt::QueuedConnection);
        } else {
            thread.quit();
        }
        thread.wait();
    }
    void post() {
        ServerCore* c = core;
        QMetaObject::invokeMethod(
            c, [c] { c->drain(); }, Qt::QueuedConnection);
    }
};

std::shared_ptr<RosbridgeServer> RosbridgeServer::start(const RosbridgeServerOptions& options) {
    if (!QCoreApplication::instance())
        throw std::runtime_error("rosbridge server: no QCoreApplication");
    std::shared_ptr<RosbridgeServer> server(new RosbridgeServer());
    auto t = std::make_unique<RosbridgeServerThread>();
    t->thread.setObjectName(QStringLiteral("rosbridge-server"));
    t->core = new ServerCore(options, t->inbox);
    t->core->moveToThread(&t->thread);
    t->thread.start();
    std::promise<std::pair<std::string, std::uint16_t>> listened;
    ServerCore* core = t->core;
    QMetaObject::invokeMethod(
        core,
        [core, &listened] {
            listened.set_value({core->listen(), core->port()});
        },
        Qt::QueuedConnection);
    const auto [error, port] = listened.get_future().get();  // once, at start-up
    if (!error.empty()) throw std::runtime_error("rosbridge server: " + error);
    server->m_thread = std::move(t);
    server->m_port = port;
    const bool v6 = options.address.find(':') != std::string::npos;
    server->m_url =
        "ws://" + (v6 ? "[" + options.address + "]" : options.address) + ":" + std::to_string(port);
    return server;
}

RosbridgeServer::~RosbridgeServer() = default;

bool RosbridgeServer::hasRemoteEdits() const {
    std::lock_guard lock(m_thread->inbox->mutex);
    return !m_thread->inbox->edits.empty();
}

RosbridgeServerStats RosbridgeServer::stats() const {
    std::lock_guard lock(m_thread->inbox->mutex);
    return m_thread->inbox->stats;
}

void RosbridgeServer::close() {
    std::promise<void> closed;
    ServerCore* c = m_thread->core;
    QMetaObject::invokeMethod(
        c,
        [c, &closed] {
            c->close();
            closed.set_value();
        },
        Qt::QueuedConnection);
    closed.get_future().wait();
}

void RosbridgeServer::setRelayStream(bool relay) {
    ServerCore* c = m_thread->core;
    QMetaObject::invokeMethod(
        c, [c, relay] { c->setRelayStream(relay); }, Qt::QueuedConnection);
}

void RosbridgeServer::publishMaps(const MapUpdate& update) {
    Maps maps;
    maps.g = update.robot;
    maps.h = update.merged;
    maps.m = update.navigation;
    maps.stamp = update.stamp;
    maps.pose = update.pose;
    maps.odom = update.last_scan.odom;
    maps.have_scan = !update.last_scan.ranges.empty();
    bool post = false;
    {
        std::lock_guard lock(m_thread->inbox->mutex);
        m_thread->inbox->maps = std::move(maps);  // a newer map replaces one not sent yet
        post = !std::exchange(m_thread->inbox->posted, true);
    }
    if (post) m_thread->post();
}

void RosbridgeServer::relayReading(const SensorReading& reading) {
    bool post = false;
    {
        std::lock_guard lock(m_thread->inbox->mutex);
        auto& q = m_thread->inbox->readings;
        q.push_back(reading);
        if (q.size() > kMaxReadingsQueued) {
            q.pop_front();
            ++m_thread->inbox->stats.frames_dropped;
        }
        post = !std::exchange(m_thread->inbox->posted, true);
    }
    if (post) m_thread->post();
}

std::vector<OccupancyGrid> RosbridgeServer::takeRemoteEdits() {
    std::lock_guard lock(m_thread->inbox->mutex);
    return std::exchange(m_thread->inbox->edits, {});
}

void ensureQtCoreApplication() {
    if (QCoreApplication::instance()) return;
    static int argc = 1;
    static char name[] = "augmap-cli";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);
}

}  // namespace augmap
