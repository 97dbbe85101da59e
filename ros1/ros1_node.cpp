// The ROS 1 node (C++17: the generated message headers do not build as C++20 with GCC 12).
#include "ros1_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace augmap::ros1 {
namespace {

constexpr std::size_t kMaxEditCells = 64'000'000;
constexpr auto kTfWait = std::chrono::milliseconds(1000);  // how long a scan waits for its tf
constexpr std::size_t kMaxPendingScans = 400;

double yawOf(const tf2::Quaternion& q) {
    double roll = 0, pitch = 0, yaw = 0;
    tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
    return yaw;
}

tf2::Transform toTf(const PlainPose& p) {
    tf2::Quaternion q;
    q.setRPY(0, 0, p.theta);
    return tf2::Transform(q, tf2::Vector3(p.x, p.y, 0));
}

tf2::Transform toTf(const geometry_msgs::Transform& t) {
    return tf2::Transform(tf2::Quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
                          tf2::Vector3(t.translation.x, t.translation.y, t.translation.z));
}

PlainPose planar(const tf2::Transform& t) {
    return {t.getOrigin().x(), t.getOrigin().y(), yawOf(t.getRotation())};
}

void fillGrid(nav_msgs::OccupancyGrid& msg, const PlainGrid& g, const std::string& frame,
              const ros::Time& stamp) {
    msg.header.frame_id = frame;
    msg.header.stamp = stamp;
    msg.info.map_load_time = stamp;
    msg.info.resolution = static_cast<float>(g.resolution);
    msg.info.width = static_cast<std::uint32_t>(g.width);
    msg.info.height = static_cast<std::uint32_t>(g.height);
    msg.info.origin.position.x = g.origin_x;
    msg.info.origin.position.y = g.origin_y;
    msg.info.origin.orientation.w = 1.0;
    const std::size_t n = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
    msg.data.assign(g.data.get(), g.data.get() + n);
}

class RosNode final : public Node {
public:
    RosNode(const NodeOptions& opts, NodeSink sink, const std::vector<std::string>& names)
        : m_opts(opts), m_sink(std::move(sink)), m_nh(), m_pnh("~"), m_tf(ros::Duration(120.0)) {
        readSettings(names);
        registerWithMaster();
        // Scans wait (up to kTfWait) for the odometry tf at their stamp, as slam_gmapping's
        // tf MessageFilter; retried on every scan and on this timer (same spinner thread).
        m_retry = m_nh.createWallTimer(ros::WallDuration(0.02),
                                       [this](const ros::WallTimerEvent&) { drainScans(); });
        m_spinner = std::make_unique<ros::AsyncSpinner>(1);
        m_spinner->start();
        m_publisher = std::thread([this] { publisherLoop(); });
        m_tf_thread = std::thread([this] { tfLoop(); });
        m_monitor = std::thread([this] { monitorLoop(); });
    }

    ~RosNode() override { shutdown(); }

    // Advertises and subscribes everything (again, when the master came back: roscpp does not
    // re-register with a restarted master by itself).
    void registerWithMaster() {
        std::lock_guard lock(m_handles_mutex);
        const NodeOptions& opts = m_opts;
        m_listener.reset();
        m_listener = std::make_unique<tf2_ros::TransformListener>(m_tf, m_nh, true);
        m_broadcaster = std::make_unique<tf2_ros::TransformBroadcaster>();
        m_map_pub = m_nh.advertise<nav_msgs::OccupancyGrid>(opts.map_topic, 1, true);
        m_meta_pub = m_nh.advertise<nav_msgs::MapMetaData>(opts.map_topic + "_metadata", 1, true);
        m_unity_pub = m_nh.advertise<nav_msgs::OccupancyGrid>("map_to_unity", 1, true);
        m_robot_pub = m_nh.advertise<nav_msgs::OccupancyGrid>("map_robot", 1, true);
        m_edit_sub = m_nh.subscribe(opts.edits_topic, 2, &RosNode::onEdit, this);
        // tf for the link status only (rates, age of the odometry); the listener has its own.
        m_tf_sub = m_nh.subscribe("/tf", 100, &RosNode::onTf, this);
        if (m_settings.use_imu)
            m_imu_sub = m_nh.subscribe(opts.imu_topic, 200, &RosNode::onImu, this);
        if (m_settings.use_odom_topic)
            m_odom_sub = m_nh.subscribe(opts.odom_topic, 200, &RosNode::onOdom, this);
        // A deep queue: a busy machine must not lose scans before they are counted.
        m_scan_sub = m_nh.subscribe(opts.scan_topic, 200, &RosNode::onScanArrived, this);
    }

    // Drops every registration (the master is gone; a new one knows none of them).
    void unregisterAll() {
        std::lock_guard lock(m_handles_mutex);
        for (ros::Subscriber* sub : {&m_edit_sub, &m_tf_sub, &m_imu_sub, &m_odom_sub, &m_scan_sub})
            sub->shutdown();
        for (ros::Publisher* pub : {&m_map_pub, &m_meta_pub, &m_unity_pub, &m_robot_pub})
            pub->shutdown();
    }

    void publish(PlainMaps maps) override {
        {
            std::lock_guard lock(m_tf_mutex);
            m_map_to_odom = toTf(maps.pose) * toTf(maps.odom).inverse();
        }
        {
            std::lock_guard lock(m_mutex);
            m_pending = std::move(maps);
        }
        m_cv.notify_all();
    }

    const NodeSettings& settings() const override { return m_settings; }
    bool ok() const override { return ros::ok() && !m_stop; }

    void shutdown() override {
        {
            std::lock_guard lock(m_mutex);
            if (m_stop) return;
            m_stop = true;
        }
        m_cv.notify_all();
        if (m_publisher.joinable()) m_publisher.join();
        if (m_tf_thread.joinable()) m_tf_thread.join();
        if (m_monitor.joinable()) m_monitor.join();
        if (m_spinner) m_spinner->stop();
        m_listener.reset();
        ros::shutdown();
    }

private:
    void readSettings(const std::vector<std::string>& names) {
        NodeSettings& s = m_settings;
        m_pnh.param("base_frame", s.base_frame, s.base_frame);
        m_pnh.param("odom_frame", s.odom_frame, s.odom_frame);
        m_pnh.param("map_frame", s.map_frame, s.map_frame);
        m_pnh.param("map_update_interval", s.map_update_interval, s.map_update_interval);
        m_pnh.param("transform_publish_period", s.transform_publish_period,
                    s.transform_publish_period);
        s.tf_delay = s.transform_publish_period;
        m_pnh.param("tf_delay", s.tf_delay, s.tf_delay);
        m_pnh.param("use_odom_topic", s.use_odom_topic, s.use_odom_topic);
        m_pnh.param("use_imu", s.use_imu, s.use_imu);
        m_pnh.param("seed", s.seed, s.seed);
        m_pnh.param("threads", s.threads, s.threads);
        m_pnh.param("mapper", s.mapper, s.mapper);
        for (const std::string& name : names) {
            double v = 0;
            if (m_pnh.getParam(name, v)) s.mapper_params[name] = v;
        }
    }

    void warn(const std::string& text) {
        ROS_WARN_STREAM(ros::this_node::getName() << ": " << text);
        if (m_sink.warn) m_sink.warn(text);
    }
    void drop(const std::string& reason) {
        ROS_WARN_STREAM_THROTTLE(5.0, ros::this_node::getName() << ": scan dropped: " << reason);
        if (m_sink.dropScan) m_sink.dropScan(reason);
    }

    void onScanArrived(const sensor_msgs::LaserScan::ConstPtr& msg) {
        if (m_sink.message) m_sink.message("scan");
        if (m_pending_scans.size() >= kMaxPendingScans) {
            m_pending_scans.pop_front();
            drop("no odometry at the scan stamp (waited for tf)");
        }
        m_pending_scans.push_back({msg, std::chrono::steady_clock::now()});
        drainScans();
    }

    // Maps the waiting scans in arrival order while their odometry is known; one that waited
    // too long is dropped. In order: a later scan never overtakes one still waiting for its tf.
    void drainScans() {
        const auto now = std::chrono::steady_clock::now();
        while (!m_pending_scans.empty()) {
            const PendingScan& p = m_pending_scans.front();
            if (!onScan(p.msg, now - p.since > kTfWait)) return;
            m_pending_scans.pop_front();
        }
    }

    std::optional<PlainPose> odomFromTopic(double t) {
        std::lock_guard lock(m_odom_mutex);
        if (m_odom_history.empty() || t < m_odom_history.front().first - 1e-6 ||
            t > m_odom_history.back().first + 1e-6)
            return std::nullopt;
        auto it = std::lower_bound(m_odom_history.begin(), m_odom_history.end(), t,
                                   [](const auto& e, double s) { return e.first < s; });
        if (it == m_odom_history.end()) return m_odom_history.back().second;
        if (it == m_odom_history.begin() || std::abs(it->first - t) < 1e-6) return it->second;
        const auto& a = *std::prev(it);
        const auto& b = *it;
        const double f = (t - a.first) / (b.first - a.first);
        const double dth = std::remainder(b.second.theta - a.second.theta, 2 * M_PI);
        return PlainPose{a.second.x + f * (b.second.x - a.second.x),
                         a.second.y + f * (b.second.y - a.second.y),
                         std::remainder(a.second.theta + f * dth, 2 * M_PI)};
    }

    // Checks and converts one scan; false: its odometry may still come (retry later), unless
    // `last_try`.
    bool onScan(const sensor_msgs::LaserScan::ConstPtr& msg, bool last_try) {
        const double t = msg->header.stamp.toSec();
        const std::size_t n = msg->ranges.size();
        if (n < 2 || !std::isfinite(msg->angle_min) || !std::isfinite(msg->angle_increment) ||
            msg->angle_increment == 0.0f || !std::isfinite(msg->range_max) ||
            msg->range_max <= 0.0f) {
            drop("malformed scan (angles or range limits)");
            return true;
        }
        const double expected =
            std::round((msg->angle_max - msg->angle_min) / msg->angle_increment) + 1.0;
        if (std::abs(expected - static_cast<double>(n)) > 1.0) {
            drop("wrong number of ranges for the scan's angles");
            return true;
        }
        if (m_beam_count == 0) m_beam_count = n;
        if (n != m_beam_count) {
            drop("number of ranges changed");
            return true;
        }
        PlainScan s;
        s.stamp = t;
        const std::string& laser_frame = msg->header.frame_id;
        tf2::Transform base_laser;
        try {
            base_laser = toTf(
                m_tf.lookupTransform(m_settings.base_frame, laser_frame, ros::Time(0)).transform);
        } catch (const tf2::TransformException& e) {
            if (!last_try) return false;
            drop("no laser pose (tf " + m_settings.base_frame + " -> " + laser_frame + ")");
            return true;
        }
        if (t < m_last_mapped_stamp) {  // equal stamps (coarse clocks) are mapped in order
            if (!m_time_went_back) {
                std::ostringstream w;
                w.setf(std::ios::fixed);
                w.precision(3);
                w << "time went backwards (a scan at " << t << " s after one mapped at "
                  << m_last_mapped_stamp
                  << " s; a bag played in a loop?): odometry buffer reset; scans up to that "
                     "time are refused";
                warn(w.str());
                std::lock_guard odom_lock(m_odom_mutex);
                m_odom_history.clear();
                m_time_went_back = true;
            }
            drop("time went backwards");
            return true;
        }
        std::optional<PlainPose> odom;
        try {
            odom = planar(toTf(m_tf.lookupTransform(m_settings.odom_frame, m_settings.base_frame,
                                                    msg->header.stamp)
                                   .transform));
        } catch (const tf2::TransformException&) {
            if (m_settings.use_odom_topic) odom = odomFromTopic(t);
        }
        if (!odom) {
            if (!last_try) return false;
            drop("no odometry at the scan stamp");
            return true;
        }
        s.odom = *odom;
        // The laser's beam directions on the base: its x axis gives the yaw; a laser mounted
        // upside down (its z axis pointing down) sweeps the other way round.
        const tf2::Matrix3x3 r(base_laser.getRotation());
        const tf2::Vector3 x_axis = r * tf2::Vector3(1, 0, 0);
        const tf2::Vector3 z_axis = r * tf2::Vector3(0, 0, 1);
        s.laser = {base_laser.getOrigin().x(), base_laser.getOrigin().y(),
                   std::atan2(x_axis.y(), x_axis.x())};
        double amin = msg->angle_min, inc = msg->angle_increment;
        s.ranges.assign(msg->ranges.begin(), msg->ranges.end());
        if (inc < 0) {  // counter-clockwise order
            amin = amin + static_cast<double>(n - 1) * inc;
            inc = -inc;
            std::reverse(s.ranges.begin(), s.ranges.end());
        }
        if (z_axis.z() < 0) {
            amin = -(amin + static_cast<double>(n - 1) * inc);
            std::reverse(s.ranges.begin(), s.ranges.end());
        }
        s.angle_min = amin;
        s.angle_increment = inc;
        s.range_min = std::isfinite(msg->range_min) ? std::max(0.0f, msg->range_min) : 0.0f;
        s.range_max = msg->range_max;
        for (float& v : s.ranges)  // NaN and -inf are no return, as +inf and anything past max
            if (!std::isfinite(v) || v < 0.0f) v = std::numeric_limits<float>::infinity();
        m_last_mapped_stamp = t;
        m_time_went_back = false;
        if (m_sink.scan) m_sink.scan(std::move(s));
        return true;
    }

    void onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
        if (m_sink.message) m_sink.message("odom");
        if (m_sink.odometry) m_sink.odometry();
        const auto& p = msg->pose.pose;
        const tf2::Quaternion q(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w);
        if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || q.length2() < 1e-6)
            return;
        const double t = msg->header.stamp.toSec();
        std::lock_guard lock(m_odom_mutex);
        if (!m_odom_history.empty() && t < m_odom_history.back().first) m_odom_history.clear();
        m_odom_history.emplace_back(t,
                                    PlainPose{p.position.x, p.position.y, yawOf(q.normalized())});
        while (m_odom_history.size() > 2 && m_odom_history.front().first < t - 30.0)
            m_odom_history.pop_front();
    }

    void onTf(const tf2_msgs::TFMessage::ConstPtr& msg) {
        bool others = false;  // not only this node's own map -> odom
        for (const auto& t : msg->transforms) {
            if (t.header.frame_id == m_settings.map_frame &&
                t.child_frame_id == m_settings.odom_frame)
                continue;
            others = true;
            if (t.child_frame_id == m_settings.base_frame &&
                t.header.frame_id == m_settings.odom_frame && m_sink.odometry)
                m_sink.odometry();
        }
        if (others && m_sink.message) m_sink.message("tf");
    }

    void onImu(const sensor_msgs::Imu::ConstPtr& msg) {
        if (m_sink.message) m_sink.message("imu");
        if (m_sink.imu && std::isfinite(msg->angular_velocity.z))
            m_sink.imu(msg->header.stamp.toSec(), msg->angular_velocity.z);
    }

    void onEdit(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
        const auto refuse = [&](const std::string& why) {
            ROS_ERROR_STREAM(ros::this_node::getName()
                             << ": " << m_opts.edits_topic << " refused: " << why);
            if (m_sink.warn) m_sink.warn(m_opts.edits_topic + " refused: " + why);
        };
        const auto& info = msg->info;
        const std::size_t cells =
            static_cast<std::size_t>(info.width) * static_cast<std::size_t>(info.height);
        if (info.width == 0 || info.height == 0) return refuse("empty grid");
        if (cells > kMaxEditCells) {
            std::ostringstream w;
            w << "absurd size " << info.width << " x " << info.height;
            return refuse(w.str());
        }
        if (msg->data.size() != cells) {
            std::ostringstream w;
            w << "data has " << msg->data.size() << " cells, width x height is " << cells;
            return refuse(w.str());
        }
        if (!std::isfinite(info.resolution) || info.resolution <= 0.0f || info.resolution > 100.0f)
            return refuse("resolution is not a positive number of metres");
        if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y))
            return refuse("origin is not finite");
        const auto& o = info.origin.orientation;
        const bool identity = (o.x == 0 && o.y == 0 && o.z == 0 && (o.w == 0 || o.w == 1)) ||
                              (std::abs(o.x) < 1e-9 && std::abs(o.y) < 1e-9 &&
                               std::abs(o.z) < 1e-6 && std::abs(std::abs(o.w) - 1) < 1e-6);
        if (!identity) return refuse("a rotated origin is not supported");
        if (!msg->header.frame_id.empty() && msg->header.frame_id != m_settings.map_frame &&
            "/" + msg->header.frame_id != "/" + m_settings.map_frame)
            return refuse("frame '" + msg->header.frame_id + "' is not '" + m_settings.map_frame +
                          "'");
        for (std::size_t i = 0; i < cells; ++i) {
            const int v = msg->data[i];
            if (v != 0 && v != 100 && v != -100) {
                std::ostringstream w;
                w << "value " << v << " at cell (" << i % info.width << ", " << i / info.width
                  << ") is outside the encoding 0 / 100 / -100";
                return refuse(w.str());
            }
        }
        PlainEdit e;
        e.data.assign(msg->data.begin(), msg->data.end());
        e.width = static_cast<int>(info.width);
        e.height = static_cast<int>(info.height);
        e.resolution = info.resolution;
        e.origin_x = info.origin.position.x;
        e.origin_y = info.origin.position.y;
        ROS_INFO_STREAM(ros::this_node::getName() << ": edits received on " << m_opts.edits_topic
                                                  << " (" << e.width << " x " << e.height << ")");
        if (m_sink.edit) m_sink.edit(std::move(e));
    }

    void publisherLoop() {
        for (;;) {
            PlainMaps maps;
            {
                std::unique_lock lock(m_mutex);
                m_cv.wait(lock, [this] { return m_stop || m_pending.has_value(); });
                if (m_stop) return;
                maps = std::move(*m_pending);
                m_pending.reset();
                m_last_sent = maps;  // sent again to a master that came back
            }
            std::lock_guard handles(m_handles_mutex);
            if (!m_map_pub) continue;  // the master is gone: sent again once it is back
            const ros::Time stamp(std::max(0.0, maps.stamp));
            const std::string& frame = m_settings.map_frame;
            nav_msgs::OccupancyGrid m;
            fillGrid(m, maps.m, frame, stamp);
            m_map_pub.publish(m);
            m_meta_pub.publish(m.info);
            if (maps.h.data.get() != m_last_h || m_unity_pub.getNumSubscribers() > 0) {
                nav_msgs::OccupancyGrid h;
                fillGrid(h, maps.h, frame, stamp);
                m_unity_pub.publish(h);
                m_last_h = maps.h.data.get();
            }
            nav_msgs::OccupancyGrid g;
            fillGrid(g, maps.g, frame, stamp);
            m_robot_pub.publish(g);
        }
    }

    void tfLoop() {
        const double period = m_settings.transform_publish_period;
        if (period <= 0) return;
        const auto step = std::chrono::duration<double>(period);
        auto next = std::chrono::steady_clock::now();
        ros::Time last;
        for (;;) {
            next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(step);
            {
                std::unique_lock lock(m_mutex);
                if (m_cv.wait_until(lock, next, [this] { return m_stop; })) return;
            }
            const ros::Time now = ros::Time::now();
            if (now.isZero()) continue;  // simulated time: no clock yet
            const ros::Time stamp = now + ros::Duration(m_settings.tf_delay);
            if (stamp <= last) continue;
            last = stamp;
            geometry_msgs::TransformStamped t;
            {
                std::lock_guard lock(m_tf_mutex);
                t.transform.translation.x = m_map_to_odom.getOrigin().x();
                t.transform.translation.y = m_map_to_odom.getOrigin().y();
                t.transform.translation.z = 0;
                const tf2::Quaternion q = m_map_to_odom.getRotation();
                t.transform.rotation.x = q.x();
                t.transform.rotation.y = q.y();
                t.transform.rotation.z = q.z();
                t.transform.rotation.w = q.w();
            }
            t.header.stamp = stamp;
            t.header.frame_id = m_settings.map_frame;
            t.child_frame_id = m_settings.odom_frame;
            std::lock_guard handles(m_handles_mutex);
            m_broadcaster->sendTransform(t);
        }
    }

    void monitorLoop() {
        bool was = true;
        bool first = true;
        for (;;) {
            const bool up = ros::master::check();
            if (up != was || first) {
                const std::string uri = ros::master::getURI();
                if (!up) {
                    warn("master " + uri + " unreachable; waiting for it to come back");
                    unregisterAll();
                } else if (!first) {
                    registerWithMaster();
                    {
                        std::lock_guard lock(m_mutex);  // /map again, latched for the new master
                        if (!m_pending && m_last_sent) m_pending = m_last_sent;
                    }
                    m_cv.notify_all();
                    warn("master " + uri + " is back: topics registered again");
                }
                if (m_sink.connection)
                    m_sink.connection(up, up ? (first ? "connected to " : "reconnected to ") + uri
                                             : "master " + uri + " unreachable; retrying");
                was = up;
                first = false;
            }
            std::unique_lock lock(m_mutex);
            if (m_cv.wait_for(lock, std::chrono::seconds(1), [this] { return m_stop; })) return;
        }
    }

    NodeOptions m_opts;
    NodeSink m_sink;
    NodeSettings m_settings;
    ros::NodeHandle m_nh, m_pnh;
    tf2_ros::Buffer m_tf;
    std::unique_ptr<tf2_ros::TransformListener> m_listener;
    std::unique_ptr<tf2_ros::TransformBroadcaster> m_broadcaster;
    ros::Publisher m_map_pub, m_meta_pub, m_unity_pub, m_robot_pub;
    ros::Subscriber m_edit_sub, m_imu_sub, m_odom_sub, m_scan_sub, m_tf_sub;
    ros::WallTimer m_retry;
    std::unique_ptr<ros::AsyncSpinner> m_spinner;

    std::mutex m_mutex;  // m_pending, m_stop
    std::condition_variable m_cv;
    std::optional<PlainMaps> m_pending, m_last_sent;
    std::mutex m_handles_mutex;  // publishers, subscribers, listener and broadcaster
    bool m_stop = false;
    const std::int8_t* m_last_h = nullptr;  // publisher thread only

    std::mutex m_tf_mutex;
    tf2::Transform m_map_to_odom = tf2::Transform::getIdentity();

    // Spinner thread only (one thread runs every subscription and timer callback).
    struct PendingScan {
        sensor_msgs::LaserScan::ConstPtr msg;
        std::chrono::steady_clock::time_point since;
    };
    std::deque<PendingScan> m_pending_scans;
    double m_last_mapped_stamp = -1e300;
    bool m_time_went_back = false;
    std::size_t m_beam_count = 0;

    std::mutex m_odom_mutex;
    std::deque<std::pair<double, PlainPose>> m_odom_history;

    std::thread m_publisher, m_tf_thread, m_monitor;
};

std::mutex g_init_mutex;
bool g_node_created = false;  // roscpp joins the graph once per process

}  // namespace

std::unique_ptr<Node> startNode(const NodeOptions& opts, NodeSink sink,
                                const std::vector<std::string>& mapper_param_names,
                                double wait_seconds) {
    std::lock_guard init_lock(g_init_mutex);
    if (g_node_created || (ros::isInitialized() && ros::isShuttingDown()))
        throw std::runtime_error(
            "the ROS node already ran in this process and roscpp cannot join again: restart "
            "augmap to connect to ROS again");
    if (ros::isInitialized()) {
        // An earlier attempt found no master: try again, with the same master (fixed at init).
        if (!opts.master_uri.empty() && opts.master_uri != ros::master::getURI())
            throw std::runtime_error("this process already chose the ROS master " +
                                     ros::master::getURI() + "; restart augmap to use " +
                                     opts.master_uri);
    } else {
        std::vector<std::string> args = {opts.node_name};
        for (const std::string& a : opts.args) args.push_back(a);
        if (!opts.master_uri.empty()) args.push_back("__master:=" + opts.master_uri);
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        int argc = static_cast<int>(argv.size());
        ros::init(argc, argv.data(), opts.node_name, ros::init_options::NoSigintHandler);
    }
    if (sink.connection) sink.connection(false, "waiting for the master " + ros::master::getURI());
    const auto t0 = std::chrono::steady_clock::now();
    while (!ros::master::check()) {
        const double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (wait_seconds >= 0 && waited > wait_seconds)
            throw std::runtime_error("ROS master " + ros::master::getURI() +
                                     " not reachable (set ROS_MASTER_URI)");
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    g_node_created = true;
    return std::make_unique<RosNode>(opts, std::move(sink), mapper_param_names);
}

}  // namespace augmap::ros1
