#include "ros_link_status.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "rosbridge/rosbridge_source.h"
#include "sources/link_status.h"
#ifdef AUGMAP_WITH_ROS1
#include "ros1_link.h"
#endif

namespace augmap {
namespace {

// The status of the link that maps now, and its kind.
std::optional<LinkStatus> currentStatus(QString& kind) {
#ifdef AUGMAP_WITH_ROS1
    if (std::optional<LinkStatus> s = ros1LinkStatus()) {
        kind = QStringLiteral("ROS 1");
        return s;
    }
#endif
    kind = QStringLiteral("rosbridge");
    return rosbridgeLinkStatus();
}

double rate(const LinkStatus& s, const char* channel) {
    auto it = s.rates_hz.find(channel);
    return it == s.rates_hz.end() ? 0.0 : it->second;
}

}  // namespace

RosLinkStatus::RosLinkStatus(QObject* parent) : QObject(parent), m_timer(this) {
    m_timer.setInterval(500);
    connect(&m_timer, &QTimer::timeout, this, &RosLinkStatus::poll);
    m_timer.start();
}

bool RosLinkStatus::available() const {
#ifdef AUGMAP_WITH_ROS1
    return true;
#else
    return false;
#endif
}

QString RosLinkStatus::defaultMasterUri() const {
    const QString env = qEnvironmentVariable("ROS_MASTER_URI");
    return env.isEmpty() ? QStringLiteral("http://localhost:11311") : env;
}

void RosLinkStatus::poll() {
    QString kind;
    const std::optional<LinkStatus> s = currentStatus(kind);
    m_active = s.has_value();
    if (s) {
        m_kind = kind;
        m_endpoint = QString::fromStdString(s->endpoint);
        m_reconnects = static_cast<int>(s->reconnects);
        m_connected = s->connected;
        m_state = QString::fromStdString(s->state);
        m_scan_rate = rate(*s, "scan");
        m_odom_rate = rate(*s, "odom");
        m_tf_rate = rate(*s, "tf");
        m_odometry_age = s->odometry_age;
        m_received = static_cast<int>(s->scans_received);
        m_queued = static_cast<int>(s->scans_queued);
        std::vector<std::pair<std::uint64_t, std::string>> reasons;
        m_dropped = 0;
        for (const auto& [why, n] : s->dropped) {
            reasons.emplace_back(n, why);
            m_dropped += static_cast<int>(n);
        }
        std::sort(reasons.rbegin(), reasons.rend());
        QStringList lines;
        for (const auto& [n, why] : reasons)
            lines << QStringLiteral("%1: %2").arg(QString::fromStdString(why)).arg(n);
        m_reasons = lines.join(QLatin1Char('\n'));
    } else {
        m_kind.clear();
        m_endpoint.clear();
        m_connected = false;
        m_state = tr("not connected");
    }
    emit changed();
}

}  // namespace augmap
