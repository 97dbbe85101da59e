// engine/rosbridge: rosbridge's JSON / CBOR message encodings (ROS 1 and ROS 2 styles, NaN as
// null), frame parsing, the planar tf buffer and the stream assembler that gives scans their
// odometry.
#include <QtTest>

#include <cmath>
#include <limits>

#include "rosbridge/ros_messages.h"
#include "rosbridge/rosbridge_frame.h"
#include "rosbridge/stream_assembler.h"
#include "rosbridge/tf_buffer.h"

using namespace augmap;
using nlohmann::json;

class TstRosMessages : public QObject {
    Q_OBJECT
private slots:
    void scanNanIsNullBothWays() {
        LaserScan s;
        s.stamp = 12.25;
        s.angle_min = -1.0;
        s.angle_increment = 0.5;
        s.range_max = 10.0f;
        s.ranges = {1.0f, std::numeric_limits<float>::quiet_NaN(),
                    std::numeric_limits<float>::infinity(), 2.5f};
        const std::string text = ros::laserScanJson(s, 3, "laser", ros::Style::Ros1, false).dump();
        QVERIFY2(text.find("\"ranges\":[1.0,null,null,2.5]") != std::string::npos, text.c_str());
        QVERIFY(text.find("\"stamp\":{\"secs\":12,\"nsecs\":250000000}") != std::string::npos);
        std::string frame;
        const LaserScan back = ros::readLaserScan(json::parse(text), &frame);
        QCOMPARE(frame, std::string("laser"));
        QCOMPARE(back.stamp, 12.25);
        QVERIFY(std::isnan(back.ranges[1]) && std::isnan(back.ranges[2]));
        QCOMPARE(back.ranges[3], 2.5f);
        // CBOR: ranges as a float32 typed array, read back the same.
        const auto cbor = json::to_cbor(ros::laserScanJson(s, 3, "laser", ros::Style::Ros1, true));
        const json decoded = json::from_cbor(cbor, true, true, json::cbor_tag_handler_t::store);
        QVERIFY(decoded["ranges"].is_binary());
        QCOMPARE(decoded["ranges"].get_binary().subtype(), ros::kCborTagFloat32LE);
        QCOMPARE(ros::readLaserScan(decoded).ranges[3], 2.5f);
    }

    void ros2StylesAreRead() {
        const json odom = json::parse(R"({"header":{"stamp":{"sec":5,"nanosec":500000000},
            "frame_id":"/odom"},"child_frame_id":"base_link","pose":{"pose":{"position":
            {"x":1,"y":2,"z":0},"orientation":{"x":0,"y":0,"z":0.7071067811865476,
            "w":0.7071067811865476}}}})");
        QCOMPARE(*ros::styleOf(odom), ros::Style::Ros2);
        const Odometry o = ros::readOdometry(odom);
        QCOMPARE(o.stamp, 5.5);
        QCOMPARE(o.pose.x, 1.0);
        QVERIFY(std::abs(o.pose.theta - M_PI / 2) < 1e-12);
        const json h = ros::headerJson(1.0, 7, "map", ros::Style::Ros2);
        QVERIFY(!h.contains("seq") && h["stamp"].contains("nanosec"));
        QCOMPARE(ros::typeName("nav_msgs", "OccupancyGrid", ros::Style::Ros2),
                 std::string("nav_msgs/msg/OccupancyGrid"));
        QVERIFY(ros::isType("nav_msgs/OccupancyGrid", "nav_msgs", "OccupancyGrid"));
        QVERIFY(!ros::isType("std_msgs/String", "nav_msgs", "OccupancyGrid"));
        // A stamp just below a whole second rounds up cleanly.
        QCOMPARE(ros::timeJson(2.9999999999, ros::Style::Ros1).dump(),
                 std::string(R"({"secs":3,"nsecs":0})"));
    }

    void gridFramesPullTheDataOut() {
        OccupancyGrid g(GridInfo{0.1, -1.0, 2.0, 3, 2}, 0);
        g.set(2, 1, 100);
        const std::string text =
            ros::publishGridJsonText("/Edited_map", g, 1.0, 0, "map", ros::Style::Ros1);
        ros::Frame f = ros::parseJsonFrame(text);
        QVERIFY(f.data.has_value());
        QCOMPARE(f.data->size(), std::size_t(6));
        QVERIFY(f.doc["msg"]["data"].empty());  // not in the DOM
        const ros::GridIn in = ros::readOccupancyGrid(f.doc["msg"], &*f.data);
        QCOMPARE(in.grid.info().origin_x, -1.0);
        QCOMPARE(int(in.grid.at(2, 1)), 100);
        f = ros::parseJsonFrame(R"({"op":"publish","msg":{"data":[1,300,2]}})");
        QVERIFY2(f.data_error.find("msg.data[1] = 300") != std::string::npos, f.data_error.c_str());
        QVERIFY_THROWS_EXCEPTION(ros::FrameError, ros::parseJsonFrame("{\"op\":"));
        QVERIFY_THROWS_EXCEPTION(ros::FrameError, ros::parseCborFrame("\xff\x01"));
        // Sizes that do not match.
        json bad = json::parse(text)["msg"];
        bad["info"]["width"] = 4;
        QVERIFY_THROWS_EXCEPTION(ros::MessageError, ros::readOccupancyGrid(bad));
        // CBOR int8 typed array.
        const json cbor = ros::occupancyGridJson(g, 1.0, 0, "map", ros::Style::Ros1, true);
        QCOMPARE(int(ros::readOccupancyGrid(cbor).grid.at(2, 1)), 100);
    }

    void tfBufferInterpolatesAndChains() {
        TfBuffer tf;
        tf.set("base_link", "laser", 0.0, {0.2, 0.0, 0.0}, true);
        tf.set("odom", "base_link", 1.0, {0.0, 0.0, 0.0}, false);
        tf.set("odom", "base_link", 2.0, {1.0, 0.0, 1.0}, false);
        auto r = tf.lookup("odom", "base_link", 1.5);
        QCOMPARE(r.status, TfBuffer::Lookup::Ok);
        QCOMPARE(r.pose.x, 0.5);
        QCOMPARE(r.pose.theta, 0.5);
        QCOMPARE(tf.lookup("odom", "base_link", 2.5).status, TfBuffer::Lookup::NotYet);
        QCOMPARE(tf.lookup("odom", "base_link", 0.5).status, TfBuffer::Lookup::TooOld);
        QCOMPARE(tf.lookup("map", "base_link", 1.5).status, TfBuffer::Lookup::NoChain);
        r = tf.lookup("odom", "laser", 2.0);
        QCOMPARE(r.status, TfBuffer::Lookup::Ok);
        QVERIFY(std::abs(r.pose.x - (1.0 + 0.2 * std::cos(1.0))) < 1e-12);
        // An exact stamp gives the stored pose bit for bit.
        tf.set("odom", "base_link", 3.0, {0.1, 0.2, 0.3}, false);
        QCOMPARE(tf.lookup("odom", "base_link", 3.0).pose, (Pose2D{0.1, 0.2, 0.3}));
    }

    void assemblerWaitsForOdometryInOrder() {
        auto live = std::make_shared<LiveSource>("test");
        StreamAssembler a(live, {}, 2);
        a.onTf({{"base_link", "laser", 0.0, {0.3, 0.0, 0.0}}}, true);
        a.onOdometry({1.0, {0.0, 0.0, 0.0}, 0.0, 0.0}, "odom", "base_link");
        LaserScan s;
        s.stamp = 1.5;
        s.range_max = 5.0f;
        s.ranges = {1.0f};
        a.onScan(s, "laser");
        a.onImu({1.6, 0.1});  // waits behind the scan
        QCOMPARE(a.waiting(), std::size_t(1));
        auto first = live->next();
        QVERIFY(first && std::holds_alternative<Odometry>(*first));
        QVERIFY(!live->next());
        a.onOdometry({2.0, {2.0, 0.0, 0.0}, 0.0, 0.0}, "odom", "base_link");
        auto scan = live->next();
        QVERIFY(scan && std::holds_alternative<LaserScan>(*scan));
        QCOMPARE(std::get<LaserScan>(*scan).odom.x, 1.0);
        QCOMPARE(std::get<LaserScan>(*scan).laser_offset.x, 0.3);
        QVERIFY(std::holds_alternative<Imu>(*live->next()));
        // A scan whose laser frame never appears is dropped once too many wait.
        for (int i = 0; i < 4; ++i) {
            s.stamp = 1.9;
            a.onScan(s, "nowhere");
        }
        QCOMPARE(live->linkStatus()->dropped.begin()->second, std::uint64_t(2));
    }
};

QTEST_GUILESS_MAIN(TstRosMessages)
#include "tst_ros_messages.moc"
