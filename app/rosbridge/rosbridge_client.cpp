#include "rosbridge/rosbridge_client.h"

#include <QCoreApplication>
#include <QThread>
#include <QTimer>
#include <QUrl>
#include <QWebSocket>

#include <mutex>
#include <optional>
#include <stdexcept>

#include "pipeline/mapping_pipeline.h"
#include "rosbridge/ros_messages.h"
#include "rosbridge/rosbridge_frame.h"

namespace augmap {

namespace {

using ros::Json;

struct ClientInbox {
    std::mutex mutex;
    std::shared_ptr<const OccupancyGrid> map;
    double stamp = 0.0;
    bool posted = false;
};

class ClientCore : public QObject {
public:
    ClientCore(RosbridgeClientOptions options, std::shared_ptr<LiveSource> live,
               std::shared_ptr<ClientInbox> inbox)
        : m_options(std::move(options)),
          m_live(std::move(live)),
          m_inbox(std::move(inbox)),
          m_assembler(m_live, m_options.frames) {
        if (m_options.style == "ros2") m_style = ros::Style::Ros2;
        if (m_options.style == "ros1") m_style = ros::Style::Ros1;
    }

    void begin() {
        m_socket = new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this);
        m_socket->setMaxAllowedIncomingMessageSize(256u << 20);
        QObject::connect(m_socket, &QWebSocket::connected, this, [this] { onConnected(); });
        QObject::connect(m_socket, &QWebSocket::disconnected, this, [this] { onDisconnected(); });
        QObject::connect(m_socket, &QWebSocket::textMessageReceived, this,
                         [this](const QString& t) {
                             const QByteArray u = t.toUtf8();
                             handle(false, std::string_view(u.constData(), u.size()));
                         });
        QObject::connect(m_socket, &QWebSocket::binaryMessageReceived, this,
                         [this](const QByteArray& b) {
                             handle(true, std::string_view(b.constData(), b.size()));
                         });
        m_retry = new QTimer(this);
        m_retry->setSingleShot(true);
        QObject::connect(m_retry, &QTimer::timeout, this, [this] { open(); });
        open();
    }

    void sendMap() {
        std::shared_ptr<const OccupancyGrid> map;
        double stamp = 0.0;
        {
            std::lock_guard lock(m_inbox->mutex);
            map = m_inbox->map;
            stamp = m_inbox->stamp;
            m_inbox->posted = false;
        }
        if (!map || m_options.map_topic.empty()) return;
        m_map = map;
        m_map_stamp = stamp;
        if (m_socket->state() != QAbstractSocket::ConnectedState) return;
        if (!m_advertised) advertise();
        // A map still being written waits: only the newest goes out.
        if (m_socket->bytesToWrite() > (4 << 20)) return;
        m_socket->sendTextMessage(QString::fromStdString(ros::publishGridJsonText(
            m_options.map_topic, *m_map, m_map_stamp, m_seq++, "map", style())));
    }

private:
    ros::Style style() const { return m_style.value_or(ros::Style::Ros1); }

    void open() {
        m_live->setConnection(false, "connecting to " + m_options.url);
        m_socket->open(QUrl(QString::fromStdString(m_options.url)));
    }

    void send(const Json& j) { m_socket->sendTextMessage(QString::fromStdString(j.dump())); }

    void subscribe(const std::string& topic, const char* package, const char* type) {
        if (topic.empty()) return;
        Json j = {{"op", "subscribe"},
                  {"id", "augmap:" + topic},
                  {"topic", topic},
                  {"type", ros::typeName(package, type, style())},
                  {"compression", m_options.compression}};
        if (!m_style) j.erase("type");  // the server knows it; our style is not known yet
        send(j);
    }

    void advertise() {
        send({{"op", "advertise"},
              {"id", "augmap:advertise:" + m_options.map_topic},
              {"topic", m_options.map_topic},
              {"type", ros::typeName("nav_msgs", "OccupancyGrid", style())},
              {"latch", true},
              {"queue_size", 1}});
        m_advertised = true;
    }

    void onConnected() {
        m_live->setConnection(true, "connected to " + m_options.url);
        m_advertised = false;
        subscribe(m_options.tf_static_topic, "tf2_msgs", "TFMessage");
        subscribe(m_options.tf_topic, "tf2_msgs", "TFMessage");
        subscribe(m_options.odom_topic, "nav_msgs", "Odometry");
        subscribe(m_options.imu_topic, "sensor_msgs", "Imu");
        subscribe(m_options.scan_topic, "sensor_msgs", "LaserScan");
        if (m_map && m_style) {
            advertise();
            m_socket->sendTextMessage(QString::fromStdString(ros::publishGridJsonText(
                m_options.map_topic, *m_map, m_map_stamp, m_seq++, "map", style())));
        }
    }

    void onDisconnected() {
        const std::string why = m_socket->closeReason().toStdString();
        m_live->setConnection(
            false, "link lost" + (why.empty() ? std::string() : ": " + why) + "; reconnecting");
        m_assembler.reset();
        m_retry->start(m_options.reconnect_ms);
    }

    // A string member of a frame or message, "" when absent or not a string (json::value()
    // would throw type_error for a number, which a frame from the robot must not do to us).
    static std::string textOf(const nlohmann::json& obj, const char* key) {
        if (!obj.is_object()) return {};
        const auto it = obj.find(key);
        return it != obj.end() && it->is_string() ? it->get<std::string>() : std::string();
    }

    void handle(bool binary, std::string_view bytes) {
        ros::Frame f;
        try {
            f = binary ? ros::parseCborFrame(bytes) : ros::parseJsonFrame(bytes);
        } catch (const ros::FrameError& e) {
            m_live->warn(m_options.url + ": " + e.what());
            return;
        }
        const auto op = f.doc.find("op");
        if (op == f.doc.end() || !op->is_string()) return;
        if (*op == "status") {
            if (textOf(f.doc, "level") == "error")
                m_live->warn(m_options.url + ": " + textOf(f.doc, "msg"));
            return;
        }
        if (*op == "png") {
            m_live->warn(m_options.url + ": png-compressed messages are not read");
            return;
        }
        if (*op != "publish") return;
        const std::string topic = textOf(f.doc, "topic");
        const auto msg = f.doc.find("msg");
        if (msg == f.doc.end()) return;
        if (!m_style) {
            m_style = ros::styleOf(*msg);
            if (m_style && m_map && m_socket->state() == QAbstractSocket::ConnectedState) sendMap();
        }
        try {
            if (topic == m_options.scan_topic) {
                std::string frame;
                LaserScan scan = ros::readLaserScan(*msg, &frame);
                m_assembler.onScan(std::move(scan), frame);
            } else if (topic == m_options.tf_topic || topic == m_options.tf_static_topic) {
                m_assembler.onTf(ros::readTfMessage(*msg), topic == m_options.tf_static_topic);
            } else if (topic == m_options.odom_topic) {
                const Odometry o = ros::readOdometry(*msg);
                std::string parent, child;
                if (auto h = msg->find("header"); h != msg->end())
                    parent = ros::frameName(textOf(*h, "frame_id"));
                child = ros::frameName(textOf(*msg, "child_frame_id"));
                m_assembler.onOdometry(o, parent, child);
            } else if (topic == m_options.imu_topic) {
                m_assembler.onImu(ros::readImu(*msg));
            }
        } catch (const ros::MessageError& e) {
            if (topic == m_options.scan_topic) m_live->dropScan("malformed scan message");
            m_live->warn(m_options.url + " " + topic + ": " + e.what());
        }
    }

    RosbridgeClientOptions m_options;
    std::shared_ptr<LiveSource> m_live;
    std::shared_ptr<ClientInbox> m_inbox;
    StreamAssembler m_assembler;
    QWebSocket* m_socket = nullptr;
    QTimer* m_retry = nullptr;
    std::optional<ros::Style> m_style;
    bool m_advertised = false;
    std::shared_ptr<const OccupancyGrid> m_map;
    double m_map_stamp = 0.0;
    std::uint32_t m_seq = 0;
};

}  // namespace

class RosbridgeClientThread {
public:
    QThread thread;
    ClientCore* core = nullptr;
    std::shared_ptr<ClientInbox> inbox = std::make_shared<ClientInbox>();
    ~RosbridgeClientThread() {
        ClientCore* c = core;
        QMetaObject::invokeMethod(
            c,
            [c] {
                delete c;
                QThread::currentThread()->quit();
            },
            Qt::QueuedConnection);
        thread.wait();
    }
};

std::shared_ptr<RosbridgeClient> RosbridgeClient::start(const RosbridgeClientOptions& options,
                                                        std::shared_ptr<LiveSource> live) {
    if (!QCoreApplication::instance())
        throw std::runtime_error("rosbridge client: no QCoreApplication");
    const QUrl url(QString::fromStdString(options.url));
    if (!url.isValid() ||
        (url.scheme() != QLatin1String("ws") && url.scheme() != QLatin1String("wss")) ||
        url.host().isEmpty() || url.port() <= 0)
        throw std::invalid_argument("rosbridge: '" + options.url + "' is not ws://HOST:PORT");
    if (options.compression != "none" && options.compression != "cbor")
        throw std::invalid_argument("rosbridge: compression must be none or cbor");
    if (options.style != "auto" && options.style != "ros1" && options.style != "ros2")
        throw std::invalid_argument("rosbridge: style must be auto, ros1 or ros2");
    std::shared_ptr<RosbridgeClient> client(new RosbridgeClient());
    auto t = std::make_unique<RosbridgeClientThread>();
    t->thread.setObjectName(QStringLiteral("rosbridge-client"));
    t->core = new ClientCore(options, std::move(live), t->inbox);
    t->core->moveToThread(&t->thread);
    t->thread.start();
    ClientCore* core = t->core;
    QMetaObject::invokeMethod(
        core, [core] { core->begin(); }, Qt::QueuedConnection);
    client->m_thread = std::move(t);
    return client;
}

RosbridgeClient::~RosbridgeClient() = default;

void RosbridgeClient::publishMaps(const MapUpdate& update) {
    bool post = false;
    {
        std::lock_guard lock(m_thread->inbox->mutex);
        m_thread->inbox->map = update.navigation;
        m_thread->inbox->stamp = update.stamp;
        post = !std::exchange(m_thread->inbox->posted, true);
    }
    if (post) {
        ClientCore* c = m_thread->core;
        QMetaObject::invokeMethod(
            c, [c] { c->sendMap(); }, Qt::QueuedConnection);
    }
}

}  // namespace augmap
