#!/usr/bin/python3
"""Writes a ROS 1 bag from ros1_test_helper's JSON-lines dump of a sensor stream.

/scan (sensor_msgs/LaserScan, frame 'laser'), /tf (odom -> base_link at every odometry reading
and scan), /tf_static (base_link -> laser, repeated every second), /odom (nav_msgs/Odometry),
/imu (sensor_msgs/Imu). With --upside-down the laser is mounted upside down (rolled by pi): the
scans are mirrored accordingly, so a correct node maps the same world. Ranges at or past
range_max are written as +inf and every 50th beam as NaN, as real drivers do.

usage: make_bag.py STREAM.jsonl OUT.bag [--upside-down]
"""
import json
import math
import sys

import rosbag
import rospy
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, LaserScan
from tf2_msgs.msg import TFMessage


def quat(roll, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    # q = q_yaw * q_roll
    return (cy * sr, sy * sr, sy * cr, cy * cr)


def transform(stamp, parent, child, x, y, yaw, roll=0.0):
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x = x
    t.transform.translation.y = y
    q = quat(roll, yaw)
    t.transform.rotation.x, t.transform.rotation.y = q[0], q[1]
    t.transform.rotation.z, t.transform.rotation.w = q[2], q[3]
    return t


def main():
    src, out = sys.argv[1], sys.argv[2]
    upside_down = '--upside-down' in sys.argv[3:]
    laser = None
    last_static = -1e9
    seq = 0
    last_tf = [None]

    def write_tf(stamp, x, y, th):
        if last_tf[0] != stamp:  # one odom -> base_link per stamp (tf ignores repeats)
            bag.write('/tf', TFMessage([transform(stamp, 'odom', 'base_link', x, y, th)]), stamp)
            last_tf[0] = stamp
    with rosbag.Bag(out, 'w') as bag, open(src) as f:
        for line in f:
            r = json.loads(line)
            stamp = rospy.Time.from_sec(max(r['stamp'], 1e-3))
            if r['t'] == 'odom':
                x, y, th = r['pose']
                write_tf(stamp, x, y, th)
                o = Odometry()
                o.header.stamp = stamp
                o.header.frame_id = 'odom'
                o.child_frame_id = 'base_link'
                o.pose.pose.position.x, o.pose.pose.position.y = x, y
                q = quat(0, th)
                o.pose.pose.orientation.z, o.pose.pose.orientation.w = q[2], q[3]
                o.twist.twist.linear.x = r['v']
                o.twist.twist.angular.z = r['w']
                bag.write('/odom', o, stamp)
            elif r['t'] == 'imu':
                m = Imu()
                m.header.stamp = stamp
                m.header.frame_id = 'base_link'
                m.orientation_covariance[0] = -1
                m.angular_velocity.z = r['yaw_rate']
                bag.write('/imu', m, stamp)
            else:
                if laser is None or r['stamp'] - last_static >= 1.0:
                    laser = r['laser']
                    st = transform(stamp, 'base_link', 'laser', laser[0], laser[1], laser[2],
                                   math.pi if upside_down else 0.0)
                    bag.write('/tf_static', TFMessage([st]), stamp)
                    last_static = r['stamp']
                x, y, th = r['odom']
                write_tf(stamp, x, y, th)
                s = LaserScan()
                s.header.stamp = stamp
                s.header.frame_id = 'laser'
                s.header.seq = seq
                seq += 1
                ranges = [float('inf') if v >= r['range_max'] else v for v in r['ranges']]
                for i in range(0, len(ranges), 50):
                    ranges[i] = float('nan')
                n = len(ranges)
                amin, inc = r['angle_min'], r['angle_increment']
                if upside_down:  # beam at angle a is at -a in the rolled frame
                    amin = -(amin + (n - 1) * inc)
                    ranges.reverse()
                s.angle_min = amin
                s.angle_increment = inc
                s.angle_max = amin + (n - 1) * inc
                s.range_min = r['range_min']
                s.range_max = r['range_max']
                s.ranges = ranges
                bag.write('/scan', s, stamp)


if __name__ == '__main__':
    main()
