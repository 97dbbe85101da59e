#include "rosbridge/stream_assembler.h"

#include <algorithm>

namespace augmap {

StreamAssembler::StreamAssembler(std::shared_ptr<LiveSource> out, RobotFrames frames,
                                 std::size_t max_waiting)
    : m_out(std::move(out)), m_frames(std::move(frames)), m_max_waiting(max_waiting) {}

void StreamAssembler::onScan(LaserScan scan, const std::string& frame) {
    m_out->noteMessage("scan");
    m_pending.push_back({std::move(scan), frame.empty() ? m_frames.base : frame});
    flush();
}

void StreamAssembler::onOdometry(const Odometry& odom, const std::string& parent,
                                 const std::string& child) {
    m_out->noteMessage("odom");
    m_out->noteOdometry();
    const std::string p = parent.empty() ? m_frames.odom : parent;
    const std::string c = child.empty() ? m_frames.base : child;
    if (!m_base_from_tf && p == m_frames.odom && c == m_frames.base)
        m_tf.set(p, c, odom.stamp, odom.pose, false);
    m_pending.push_back({odom, {}});
    flush();
}

void StreamAssembler::onTf(const std::vector<ros::Transform>& transforms, bool is_static) {
    m_out->noteMessage("tf");
    for (const ros::Transform& t : transforms) {
        if (!is_static && t.parent == m_frames.odom && t.child == m_frames.base) {
            if (!m_base_from_tf) m_tf.erase(m_frames.base);  // tf replaces what /odom gave
            m_base_from_tf = true;
            m_out->noteOdometry();
        }
        m_tf.set(t.parent, t.child, t.stamp, t.pose, is_static);
    }
    flush();
}

void StreamAssembler::onImu(const Imu& imu) {
    m_out->noteMessage("imu");
    m_pending.push_back({imu, {}});
    flush();
}

std::size_t StreamAssembler::waiting() const {
    return static_cast<std::size_t>(std::count_if(
        m_pending.begin(), m_pending.end(),
        [](const Pending& p) { return std::holds_alternative<LaserScan>(p.reading); }));
}

void StreamAssembler::reset() {
    m_pending.clear();
    m_tf = TfBuffer();
    m_base_from_tf = false;
}

void StreamAssembler::flush() {
    while (!m_pending.empty()) {
        Pending& front = m_pending.front();
        auto* scan = std::get_if<LaserScan>(&front.reading);
        if (!scan) {
            m_out->push(std::move(front.reading));
            m_pending.pop_front();
            continue;
        }
        const TfBuffer::Result odom = m_tf.lookup(m_frames.odom, m_frames.base, scan->stamp);
        const TfBuffer::Result laser = m_tf.lookup(m_frames.base, front.frame, scan->stamp);
        if (odom.status == TfBuffer::Lookup::Ok && laser.status == TfBuffer::Lookup::Ok) {
            scan->odom = odom.pose;
            scan->laser_offset = laser.pose;
            m_out->push(std::move(front.reading));
            m_pending.pop_front();
            continue;
        }
        const bool wait =
            (odom.status == TfBuffer::Lookup::NotYet || odom.status == TfBuffer::Lookup::NoChain ||
             laser.status != TfBuffer::Lookup::Ok) &&
            odom.status != TfBuffer::Lookup::TooOld;
        if (wait && waiting() <= m_max_waiting) return;  // the tf may still come
        std::string reason;
        if (odom.status == TfBuffer::Lookup::TooOld)
            reason = "no odometry at the scan's stamp (too old)";
        else if (odom.status != TfBuffer::Lookup::Ok)
            reason = "no odometry " + m_frames.odom + " -> " + m_frames.base;
        else
            reason = "no transform " + m_frames.base + " -> " + front.frame;
        m_out->dropScan(reason);
        m_pending.pop_front();
    }
}

}  // namespace augmap
