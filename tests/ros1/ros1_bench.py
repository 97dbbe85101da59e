#!/usr/bin/python3
"""Benchmark of augmap-cli ros on a CARMEN log played as a bag (not a test; see BENCHMARKS.md).

usage: ros1_bench.py --cli augmap-cli --helper ros1_test_helper --make-bag make_bag.py
                     --log LOG.gz --rate R --state DIR [--gt GT.txt --traj-eval traj_eval.py]

Writes the log as a bag, plays it with `rosbag play --clock -r R` into `augmap-cli ros`
(rosmaster on a free port, everything on 127.0.0.1) and prints one JSON line: scans in the bag,
received, mapped, dropped by reason; the latency from a scan's arrival on /scan to the arrival
of the first /map whose stamp covers it (p50 / p95, wall seconds); the node's CPU seconds and
peak RSS (its metrics.json); and, with --gt, the ATE of the node's trajectory.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import xmlrpc.client

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros1_link_test import Procs, free_port, wait_for  # noqa: E402


def percentile(v, p):
    if not v:
        return None
    v = sorted(v)
    return v[min(len(v) - 1, int(round(p / 100.0 * (len(v) - 1))))]


def main():
    ap = argparse.ArgumentParser()
    for k in ('--cli', '--helper', '--make-bag', '--log', '--state'):
        ap.add_argument(k, required=True)
    ap.add_argument('--rate', type=float, default=1.0)
    ap.add_argument('--gt')
    ap.add_argument('--traj-eval')
    a = ap.parse_args()
    st = a.state
    shutil.rmtree(st, ignore_errors=True)
    os.makedirs(st)
    port = free_port()
    uri = 'http://127.0.0.1:%d' % port
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_HOSTNAME='127.0.0.1', ROS_IP='127.0.0.1',
               ROS_HOME=os.path.join(st, 'ros_home'), ROS_LOG_DIR=os.path.join(st, 'ros_log'))
    os.environ.update(env)
    procs = Procs()
    try:
        stream, bag = os.path.join(st, 'stream.jsonl'), os.path.join(st, 'input.bag')
        subprocess.run([a.helper, 'dump', 'log:' + a.log, '1', stream], check=True)
        subprocess.run(['/usr/bin/python3', a.make_bag, stream, bag], check=True)
        scans = [json.loads(l)['stamp'] for l in open(stream) if '"t":"scan"' in l]
        procs.start('rosmaster', ['/usr/bin/python3', '/usr/bin/rosmaster', '--core', '-p',
                                  str(port)], st, env)
        proxy = xmlrpc.client.ServerProxy(uri)

        def up():
            try:
                proxy.getPid('/b')
                return True
            except OSError:
                return False

        wait_for(up, 15)
        proxy.setParam('/b', '/use_sim_time', True)
        out = os.path.join(st, 'out')
        node = procs.start('augmap', [a.cli, 'ros', '--out', out, '--quiet',
                                      '_map_update_interval:=0.5'], st, env)
        import rospy
        from nav_msgs.msg import OccupancyGrid
        from sensor_msgs.msg import LaserScan
        rospy.init_node('augmap_bench', anonymous=True, disable_signals=True)
        lock = threading.Lock()
        arrivals = {}  # scan stamp -> wall arrival on /scan
        maps = []  # (wall arrival, stamp) of /map

        def on_scan(m):
            with lock:
                arrivals.setdefault(m.header.stamp.to_sec(), time.monotonic())

        def on_map(m):
            with lock:
                maps.append((time.monotonic(), m.header.stamp.to_sec()))

        rospy.Subscriber('/scan', LaserScan, on_scan, queue_size=1000)
        rospy.Subscriber('/map', OccupancyGrid, on_map, queue_size=10, buff_size=2 ** 26)

        def node_up():
            try:
                return any(t == '/map' for t, _ in proxy.getPublishedTopics('/b', '')[2])
            except OSError:
                return False

        wait_for(node_up, 20)
        time.sleep(1.0)
        t0 = time.monotonic()
        play = procs.start('rosbag', ['/usr/bin/python3', '/usr/bin/rosbag', 'play', '--clock',
                                      '-r', str(a.rate), '-q', bag], st, env)
        play.wait()
        play_wall = time.monotonic() - t0
        # Wait until the node published the map of the last scan (or gives up 120 s later).
        wait_for(lambda: maps and maps[-1][1] >= scans[-1] - 0.6, 120, 0.2)
        caught_up = time.monotonic() - t0
        node.send_signal(signal.SIGINT)
        node.wait(120)
        with lock:
            lat = []
            for s, w in arrivals.items():
                covering = [mw for (mw, ms) in maps if ms >= s - 1e-6 and mw >= w]
                if covering:
                    lat.append(min(covering) - w)
        metrics = json.load(open(os.path.join(out, 'metrics.json')))
        res = {'log': os.path.basename(a.log), 'rate': a.rate, 'bag_scans': len(scans),
               'received': metrics['link']['scans_received'],
               'mapped': metrics['scans_read'], 'dropped': metrics['link']['scans_dropped'],
               'lost_before_node': len(scans) - metrics['link']['scans_received'],
               'latency_p50_s': percentile(lat, 50), 'latency_p95_s': percentile(lat, 95),
               'latency_samples': len(lat), 'play_wall_s': play_wall,
               'caught_up_wall_s': caught_up, 'node_cpu_s': metrics['cpu_seconds'],
               'node_peak_rss_mb': metrics['peak_rss_mb'],
               'publications': metrics['map_publications']}
        if a.gt and a.traj_eval:
            r = subprocess.run(['/usr/bin/python3', a.traj_eval,
                                os.path.join(out, 'trajectory.txt'), a.gt, '--json'],
                               capture_output=True, text=True)
            try:
                res['traj_eval'] = json.loads(r.stdout)
            except ValueError:
                res['traj_eval'] = r.stdout + r.stderr
        print(json.dumps(res), flush=True)
        rospy.signal_shutdown('done')
        return 0
    finally:
        procs.stop_all()


if __name__ == '__main__':
    sys.exit(main())
