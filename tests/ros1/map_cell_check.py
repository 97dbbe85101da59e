#!/usr/bin/python3
"""Waits (wall time) for a /map whose cell at world (X, Y) holds VALUE; exit 0 when seen.

usage: map_cell_check.py X Y VALUE TIMEOUT_S   (ROS_MASTER_URI from the environment)
"""
import math
import sys
import threading
import time

import rospy
from nav_msgs.msg import OccupancyGrid

x, y, want, timeout = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
seen = threading.Event()
last = [None]


def on_map(m):
    i = m.info
    cx = int(math.floor((x - i.origin.position.x) / i.resolution))
    cy = int(math.floor((y - i.origin.position.y) / i.resolution))
    if 0 <= cx < i.width and 0 <= cy < i.height:
        last[0] = m.data[cy * i.width + cx]
        if last[0] == want and m.header.frame_id == 'map':
            seen.set()


rospy.init_node('map_cell_check', anonymous=True, disable_signals=True)
rospy.Subscriber('/map', OccupancyGrid, on_map, queue_size=2, buff_size=2 ** 26)
ok = seen.wait(timeout)
print('cell (%.3f, %.3f) = %s, wanted %d' % (x, y, last[0], want), flush=True)
rospy.signal_shutdown('done')
sys.exit(0 if ok else 1)
