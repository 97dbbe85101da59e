#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QVariantMap>

#include <memory>

class QSettings;

namespace augmap {

class RosbridgeServer;

// The app's rosbridge server (File > Serve rosbridge...): web pages, Unity and Foxglove get the
// running session's /map (M, latched), /map_to_unity (H), /map_robot (G) and, for a log or a
// simulation, the stream being mapped; their /Edited_map grids are merged like any remote U.
// The same RosbridgeServer as `augmap-cli run --rosbridge-listen`; it outlives runs (the worker
// adds it to each new pipeline). Where it listens, whether it serves and the last
// File > Connect to rosbridge... settings are kept in the operator's QSettings.
class RosbridgeService : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_UNCREATABLE("RosbridgeService is owned by SessionController")
    Q_PROPERTY(bool serving READ serving NOTIFY changed)
    // "ws://ADDRESS:PORT" while serving, else empty.
    Q_PROPERTY(QString url READ url NOTIFY changed)
    // The address and port to serve on (the last ones asked for; 127.0.0.1:9090 at first).
    Q_PROPERTY(QString address READ address NOTIFY changed)
    Q_PROPERTY(int port READ port NOTIFY changed)
    Q_PROPERTY(int clients READ clients NOTIFY statsChanged)
    Q_PROPERTY(int editsReceived READ editsReceived NOTIFY statsChanged)
    Q_PROPERTY(int requestsRefused READ requestsRefused NOTIFY statsChanged)
    // Why the last serve() failed ("cannot listen on 127.0.0.1:9090: ..."); empty after success.
    Q_PROPERTY(QString error READ error NOTIFY changed)
    // File > Connect to rosbridge...: the last URL and topic names connected to.
    Q_PROPERTY(QString connectUrl READ connectUrl NOTIFY connectSettingsChanged)
    Q_PROPERTY(QVariantMap connectTopics READ connectTopics NOTIFY connectSettingsChanged)

public:
    // `settings` (the session's, outliving this) keeps the settings under "rosbridge/".
    RosbridgeService(QSettings* settings, QObject* parent = nullptr);
    ~RosbridgeService() override;

    bool serving() const { return m_server != nullptr; }
    QString url() const { return m_url; }
    QString address() const { return m_address; }
    int port() const { return m_port; }
    int clients() const { return m_clients; }
    int editsReceived() const { return m_edits; }
    int requestsRefused() const { return m_refused; }
    QString error() const { return m_error; }
    QString connectUrl() const;
    QVariantMap connectTopics() const;
    std::shared_ptr<RosbridgeServer> server() const { return m_server; }

    // Serves on `address`:`port` (0: a free port), replacing a server that runs; remembered, so
    // the next start of the app serves there again. False (and error()) when it cannot listen.
    Q_INVOKABLE bool serve(const QString& address, int port);
    // Stops serving (remembered too).
    Q_INVOKABLE void stopServing();
    // Serves again when the operator served when the app last ran. False when that failed.
    bool restore();
    // Keeps what File > Connect to rosbridge... was last given.
    void rememberConnect(const QString& url, const QVariantMap& topics);

signals:
    void changed();
    void statsChanged();
    void connectSettingsChanged();
    // The server started or stopped: server() is the new one (null: none).
    void serverChanged();
    // serve() failed (also in error()).
    void failed(QString message);

private:
    void poll();

    QSettings* m_settings;
    std::shared_ptr<RosbridgeServer> m_server;
    QTimer m_poll;
    QString m_url, m_address, m_error;
    int m_port = 9090;
    int m_clients = 0, m_edits = 0, m_refused = 0;
};

}  // namespace augmap
