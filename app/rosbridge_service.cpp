#include "rosbridge_service.h"

#include <QSettings>

#include <stdexcept>

#include "rosbridge/rosbridge_server.h"

namespace augmap {

RosbridgeService::RosbridgeService(QSettings* settings, QObject* parent)
    : QObject(parent), m_settings(settings), m_poll(this) {
    m_address = m_settings->value("rosbridge/address", "127.0.0.1").toString();
    m_port = m_settings->value("rosbridge/port", 9090).toInt();
    m_poll.setInterval(500);
    connect(&m_poll, &QTimer::timeout, this, &RosbridgeService::poll);
}

RosbridgeService::~RosbridgeService() = default;

bool RosbridgeService::serve(const QString& address, int port) {
    const QString a = address.trimmed().isEmpty() ? QStringLiteral("127.0.0.1") : address.trimmed();
    m_address = a;
    m_port = port;
    m_settings->setValue("rosbridge/address", a);
    m_settings->setValue("rosbridge/port", port);
    m_settings->setValue("rosbridge/serve", true);
    if (m_server) {  // the old one first: a new one on the same port could not listen
        m_server->close();  // now: the worker may hold it a little longer
        m_server.reset();
        m_url.clear();
        emit serverChanged();
    }
    try {
        if (port < 0 || port > 65535)
            throw std::runtime_error("rosbridge server: port " + std::to_string(port) +
                                     " is not 0..65535");
        RosbridgeServerOptions o;
        o.address = a.toStdString();
        o.port = static_cast<std::uint16_t>(port);
        m_server = RosbridgeServer::start(o);
    } catch (const std::exception& e) {
        m_error = QString::fromUtf8(e.what());
        m_clients = 0;
        m_poll.stop();
        emit changed();
        emit statsChanged();
        emit failed(m_error);
        return false;
    }
    m_url = QString::fromStdString(m_server->url());
    m_error.clear();
    m_poll.start();
    emit changed();
    emit serverChanged();
    poll();
    return true;
}

void RosbridgeService::stopServing() {
    m_settings->setValue("rosbridge/serve", false);
    m_error.clear();
    m_poll.stop();
    m_clients = 0;
    if (m_server) {
        m_server->close();
        m_server.reset();
        m_url.clear();
        emit serverChanged();
    }
    emit changed();
    emit statsChanged();
}

bool RosbridgeService::restore() {
    if (!m_settings->value("rosbridge/serve", false).toBool()) return true;
    return serve(m_address, m_port);
}

QString RosbridgeService::connectUrl() const {
    return m_settings->value("rosbridge/connectUrl", "ws://127.0.0.1:9090").toString();
}

QVariantMap RosbridgeService::connectTopics() const {
    return m_settings->value("rosbridge/connectTopics").toMap();
}

void RosbridgeService::rememberConnect(const QString& url, const QVariantMap& topics) {
    m_settings->setValue("rosbridge/connectUrl", url);
    m_settings->setValue("rosbridge/connectTopics", topics);
    emit connectSettingsChanged();
}

void RosbridgeService::poll() {
    if (!m_server) return;
    const RosbridgeServerStats s = m_server->stats();
    const int clients = static_cast<int>(s.clients), edits = static_cast<int>(s.edits_received),
              refused = static_cast<int>(s.requests_refused);
    if (clients == m_clients && edits == m_edits && refused == m_refused) return;
    m_clients = clients;
    m_edits = edits;
    m_refused = refused;
    emit statsChanged();
}

}  // namespace augmap
