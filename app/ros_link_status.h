#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QString>
#include <QTimer>

namespace augmap {

// The live robot link's health for the connection panel, the ROS 1 link's or the rosbridge
// link's (whichever maps now): connected or not, message rates of scan / odometry / tf, age of
// the last odometry, scans dropped and why, reconnects. Polls the link's status (a copied value)
// twice a second on the UI thread; everything here is a plain value.
class RosLinkStatus : public QObject {
    Q_OBJECT
    QML_ELEMENT
    Q_PROPERTY(bool available READ available CONSTANT)
    Q_PROPERTY(QString defaultMasterUri READ defaultMasterUri CONSTANT)
    Q_PROPERTY(bool active READ active NOTIFY changed)
    // "ROS 1" or "rosbridge" while active, else empty.
    Q_PROPERTY(QString kind READ kind NOTIFY changed)
    // The master URI or the ws:// URL.
    Q_PROPERTY(QString endpoint READ endpoint NOTIFY changed)
    Q_PROPERTY(int reconnects READ reconnects NOTIFY changed)
    Q_PROPERTY(bool connected READ connected NOTIFY changed)
    Q_PROPERTY(QString state READ state NOTIFY changed)
    Q_PROPERTY(double scanRate READ scanRate NOTIFY changed)
    Q_PROPERTY(double odomRate READ odomRate NOTIFY changed)
    Q_PROPERTY(double tfRate READ tfRate NOTIFY changed)
    Q_PROPERTY(double odometryAge READ odometryAge NOTIFY changed)
    Q_PROPERTY(int scansReceived READ scansReceived NOTIFY changed)
    Q_PROPERTY(int scansQueued READ scansQueued NOTIFY changed)
    Q_PROPERTY(int scansDropped READ scansDropped NOTIFY changed)
    Q_PROPERTY(QString droppedReasons READ droppedReasons NOTIFY changed)
public:
    explicit RosLinkStatus(QObject* parent = nullptr);

    // True when augmap was built with the ROS 1 link (rosbridge is always there).
    bool available() const;
    // $ROS_MASTER_URI, or http://localhost:11311.
    QString defaultMasterUri() const;
    // True while a ROS 1 or rosbridge source is mapped.
    bool active() const { return m_active; }
    QString kind() const { return m_kind; }
    QString endpoint() const { return m_endpoint; }
    int reconnects() const { return m_reconnects; }
    bool connected() const { return m_connected; }
    QString state() const { return m_state; }
    double scanRate() const { return m_scan_rate; }
    double odomRate() const { return m_odom_rate; }
    double tfRate() const { return m_tf_rate; }
    double odometryAge() const { return m_odometry_age; }
    int scansReceived() const { return m_received; }
    int scansQueued() const { return m_queued; }
    int scansDropped() const { return m_dropped; }
    // "reason: count" lines, most frequent first.
    QString droppedReasons() const { return m_reasons; }

signals:
    void changed();

private:
    void poll();

    QTimer m_timer;
    bool m_active = false, m_connected = false;
    QString m_state, m_reasons, m_kind, m_endpoint;
    int m_reconnects = 0;
    double m_scan_rate = 0, m_odom_rate = 0, m_tf_rate = 0, m_odometry_age = -1;
    int m_received = 0, m_queued = 0, m_dropped = 0;
};

}  // namespace augmap
