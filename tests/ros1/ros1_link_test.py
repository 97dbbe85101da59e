#!/usr/bin/python3
"""augmap-cli ros end to end with the real ROS 1 middleware, everything on 127.0.0.1.

Starts rosmaster on a free port, writes a bag from a simulated scenario (laser mounted upside
down, 0.1 m ahead of the base; NaN / inf ranges) or from a real CARMEN log, plays it with
`rosbag play --clock`, runs `augmap-cli ros` on it and checks as a rospy client:
  - /map arrives latched to a late subscriber, in frame map;
  - its walls match the scenario's ground truth with an F1 at most 0.02 below
    `augmap-cli run --scenario` on the same scenario;
  - tf map -> odom is published at 20 Hz or more;
  - an /Edited_map (another geometry: 0.1 m cells) shows in /map and /map_to_unity by Table I
    and is still there 20 publications later;
  - malformed edits and bad scans are refused (logged, counted) while the node keeps publishing;
  - the master going away and coming back is reported and recovered from;
  - SIGINT makes the node write map.yaml, map.pgm, trajectory.txt, metrics.json and exit 0.
Exit 77 (skip) when the real log is absent.
"""
import argparse
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import xmlrpc.client

FAILURES = []


def check(cond, what):
    print(('ok   ' if cond else 'FAIL ') + what, flush=True)
    if not cond:
        FAILURES.append(what)
    return cond


def free_port():
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    return port


def wait_for(pred, timeout, step=0.05):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(step)
    return pred()


class Procs:
    def __init__(self):
        self.procs = []

    def start(self, name, cmd, log_dir, env):
        log = open(os.path.join(log_dir, name + '.log'), 'w')
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        self.procs.append((name, p))
        return p

    def stop_all(self):
        for name, p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()


def grid_to_json(msg):
    i = msg.info
    return {'header': {'frame_id': msg.header.frame_id,
                       'stamp': {'secs': msg.header.stamp.secs, 'nsecs': msg.header.stamp.nsecs}},
            'info': {'resolution': i.resolution, 'width': i.width, 'height': i.height,
                     'origin': {'position': {'x': i.origin.position.x, 'y': i.origin.position.y,
                                             'z': 0.0},
                                'orientation': {'x': 0, 'y': 0, 'z': 0, 'w': 1}}},
            'data': list(msg.data)}


class Maps:
    """The node's publications, by topic and header stamp (the three grids of one publication
    share a stamp)."""

    def __init__(self):
        self.lock = threading.Lock()
        self.by_topic = {'/map': {}, '/map_to_unity': {}, '/map_robot': {}}
        self.count = 0  # /map messages received

    def add(self, topic, msg):
        with self.lock:
            d = self.by_topic[topic]
            d[msg.header.stamp.to_nsec()] = msg
            while len(d) > 40:
                del d[min(d)]
            if topic == '/map':
                self.count += 1

    def latest_trio(self, newer_than=-1):
        with self.lock:
            common = set(self.by_topic['/map']) & set(self.by_topic['/map_to_unity']) & \
                set(self.by_topic['/map_robot'])
            common = [s for s in common if s > newer_than]
            if not common:
                return None
            s = max(common)
            return s, self.by_topic['/map'][s], self.by_topic['/map_to_unity'][s], \
                self.by_topic['/map_robot'][s]


def cells_in(msg, x0, y0, x1, y1):
    """Indices of the cells of msg whose centres lie inside [x0, x1) x [y0, y1)."""
    i = msg.info
    r = i.resolution
    out = []
    cx0 = int(math.floor((x0 - i.origin.position.x) / r))
    cy0 = int(math.floor((y0 - i.origin.position.y) / r))
    for cy in range(cy0 - 1, cy0 + int((y1 - y0) / r) + 2):
        for cx in range(cx0 - 1, cx0 + int((x1 - x0) / r) + 2):
            if not (0 <= cx < i.width and 0 <= cy < i.height):
                continue
            wx = i.origin.position.x + (cx + 0.5) * r
            wy = i.origin.position.y + (cy + 0.5) * r
            if x0 < wx < x1 and y0 < wy < y1:
                out.append(cy * i.width + cx)
    return out


def table1(g, u):
    """Table I: (m, h) for robot value g and edit u."""
    if u == 100:
        return 100, 100
    if u == -100:
        return (-1, 0) if g < 0 else (0, -100)
    if g < 0:
        return -1, 0
    return (100, 100) if g >= 60 else (0, 0)


def edits_shown(trio, edits):
    """True when every cell under each edited rectangle shows Table I in /map and
    /map_to_unity (against /map_robot of the same publication)."""
    _, m, h, g = trio
    if not (m.info.width == h.info.width == g.info.width and
            m.info.height == h.info.height == g.info.height):
        return False
    for (x0, y0, x1, y1, u) in edits:
        idx = cells_in(m, x0, y0, x1, y1)
        if not idx:
            return False
        for k in idx:
            em, eh = table1(g.data[k], u)
            if em == 0 and m.data[k] >= 0 and m.data[k] < 60:
                em = m.data[k]  # a free cell keeps its (free) value
            if m.data[k] != em or h.data[k] != eh:
                return False
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--cli', required=True)
    ap.add_argument('--helper', required=True)
    ap.add_argument('--make-bag', required=True)
    ap.add_argument('--map-check', default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                        'map_cell_check.py'))
    ap.add_argument('--state', required=True)
    ap.add_argument('--scenario')
    ap.add_argument('--log')
    ap.add_argument('--rate', type=float, default=4.0)
    ap.add_argument('--log-seconds', type=float, default=100.0)
    a = ap.parse_args()
    if a.log and not os.path.exists(a.log):
        print('SKIPPED: real log %s is absent (AUGMAP_SHARED_DATA)' % a.log)
        return 77
    uri, env = fresh_ros_state(a.state)
    os.environ.update(env)
    procs = Procs()
    try:
        return run(a, uri, env, procs)
    finally:
        procs.stop_all()


def fresh_ros_state(state):
    """Empties `state`; returns a master URI on a free 127.0.0.1 port and an environment with
    ROS_HOME and ROS_LOG_DIR under `state`."""
    shutil.rmtree(state, ignore_errors=True)
    os.makedirs(state)
    uri = 'http://127.0.0.1:%d' % free_port()
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_HOSTNAME='127.0.0.1', ROS_IP='127.0.0.1',
               ROS_HOME=os.path.join(state, 'ros_home'),
               ROS_LOG_DIR=os.path.join(state, 'ros_log'), PYTHONUNBUFFERED='1')
    env.pop('ROS_NAMESPACE', None)
    return uri, env


def interrupt_node(node, out):
    """SIGINT to augmap-cli ros; checks it exits 0 and returns its out/metrics.json ({} if none)."""
    node.send_signal(signal.SIGINT)
    try:
        rc = node.wait(60)
    except subprocess.TimeoutExpired:
        rc = None
    check(rc == 0, 'augmap-cli ros exits 0 on SIGINT (%s)' % rc)
    if not os.path.isfile(os.path.join(out, 'metrics.json')):
        return {}
    with open(os.path.join(out, 'metrics.json')) as f:
        return json.load(f)


def advertised(proxy, topic):
    """Whether some node publishes `topic` (the master's view)."""
    try:
        _, _, topics = proxy.getPublishedTopics('/test', '')
        return any(t == topic for t, _ in topics)
    except OSError:
        return False


def start_master(procs, uri, st, env):
    """rosmaster on `uri`'s port; returns (process, XML-RPC proxy), proxy None if it is not up."""
    master = procs.start('rosmaster', ['/usr/bin/python3', '/usr/bin/rosmaster', '--core', '-p',
                                       uri.rsplit(':', 1)[1]], st, env)
    proxy = xmlrpc.client.ServerProxy(uri)
    up = check(wait_for(lambda: master_up(proxy), 15), 'rosmaster up on ' + uri)
    return master, (proxy if up else None)


def master_up(proxy):
    try:
        proxy.getPid('/test')
        return True
    except OSError:
        return False


def run(a, uri, env, procs):
    st = a.state
    t0 = time.monotonic()
    master, proxy = start_master(procs, uri, st, env)
    if proxy is None:
        return 1
    stream = os.path.join(st, 'stream.jsonl')
    bag = os.path.join(st, 'input.bag')
    ref = None
    if a.scenario:
        # The reference: augmap-cli run on the same scenario and seed, meanwhile.
        ref = procs.start('reference', [a.cli, 'run', '--scenario', a.scenario, '--seed', '1',
                                        '--quiet', '--out', os.path.join(st, 'reference')],
                          st, env)
        subprocess.run([a.helper, 'dump', a.scenario, '1', stream], check=True)
        subprocess.run(['/usr/bin/python3', a.make_bag, stream, bag, '--upside-down'], check=True)
    else:
        subprocess.run([a.helper, 'dump', 'log:' + a.log, '1', stream, str(a.log_seconds)],
                       check=True)
        subprocess.run(['/usr/bin/python3', a.make_bag, stream, bag], check=True)
    last_stamp = 0.0
    bag_scans = 0
    with open(stream) as f:
        for line in f:
            r = json.loads(line)
            last_stamp = r['stamp']
            bag_scans += r['t'] == 'scan'
    print('bag written: %d scans, %.1f s (%.1f s wall so far)' %
          (bag_scans, last_stamp, time.monotonic() - t0), flush=True)

    proxy.setParam('/test', '/use_sim_time', True)
    out = os.path.join(st, 'out')
    node = procs.start('augmap', [a.cli, 'ros', '--out', out, '--wait', '15',
                                  '_map_update_interval:=0.5',
                                  # 25 Hz: a loaded machine's stalled sim clock skips a tick
                                  '_transform_publish_period:=0.04'], st, env)

    import rospy
    from nav_msgs.msg import OccupancyGrid
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan
    from tf2_msgs.msg import TFMessage

    rospy.init_node('augmap_checker', anonymous=True, disable_signals=True)
    maps = Maps()
    clock = [0.0]
    tf_times = []
    last_scan = [None]

    def on_tf(msg):
        for t in msg.transforms:
            if t.header.frame_id.lstrip('/') == 'map' and t.child_frame_id.lstrip('/') == 'odom':
                tf_times.append(time.monotonic())

    subs = [rospy.Subscriber(t, OccupancyGrid, lambda m, t=t: maps.add(t, m), queue_size=5)
            for t in ('/map', '/map_to_unity', '/map_robot')]
    subs.append(rospy.Subscriber('/clock', Clock, lambda m: clock.__setitem__(0, m.clock.to_sec())))
    subs.append(rospy.Subscriber('/tf', TFMessage, on_tf, queue_size=100))
    subs.append(rospy.Subscriber('/scan', LaserScan, lambda m: last_scan.__setitem__(0, m)))
    scan_pub = rospy.Publisher('/scan', LaserScan, queue_size=10)
    edit_pub = rospy.Publisher('/Edited_map', OccupancyGrid, queue_size=5)

    if not check(wait_for(lambda: advertised(proxy, '/map'), 20),
                 'augmap-cli ros advertises /map'):
        return 1
    if not check(wait_for(lambda: edit_pub.get_num_connections() > 0 and
                          scan_pub.get_num_connections() > 0, 10),
                 'the node subscribes /Edited_map and /scan'):
        return 1
    play = procs.start('rosbag', ['/usr/bin/python3', '/usr/bin/rosbag', 'play', '--clock',
                                  '-r', str(a.rate), '-q', bag], st, env)

    check(wait_for(lambda: maps.count > 0, 30), '/map published while the bag plays')
    # tf map -> odom rate over two seconds of wall time.
    n0 = len(tf_times)
    time.sleep(2.0)
    window = tf_times[n0:]
    rate = (len(window) - 1) / (window[-1] - window[0]) if len(window) > 1 else 0.0
    check(rate >= 20.0, 'tf map -> odom at %.1f Hz (>= 20 Hz)' % rate)

    edits = []
    edit_count = None
    if a.scenario:
        # An edit at 60 % of the run, in its own geometry (0.1 m cells, its own origin): one U
        # cell forced occupied on free space, one forced free on a wall.
        wait_for(lambda: clock[0] >= 0.6 * last_stamp, 60)
        trio = maps.latest_trio()
        _, m, h, g = trio
        i = m.info
        free_cells = [k for k, v in enumerate(g.data) if 0 <= v < 20]
        occ_cells = [k for k, v in enumerate(g.data) if v >= 80]

        def centre(k):
            return (i.origin.position.x + (k % i.width + 0.5) * i.resolution,
                    i.origin.position.y + (k // i.width + 0.5) * i.resolution)

        fx, fy = centre(free_cells[len(free_cells) // 2])
        ox, oy = centre(occ_cells[len(occ_cells) // 2])
        res = 0.1
        ux = math.floor(min(fx, ox) / res) * res - 0.5
        uy = math.floor(min(fy, oy) / res) * res - 0.5
        w = int(math.ceil((max(fx, ox) - ux) / res)) + 6
        hgt = int(math.ceil((max(fy, oy) - uy) / res)) + 6
        u = OccupancyGrid()
        u.header.frame_id = 'map'
        u.info.resolution = res
        u.info.width, u.info.height = w, hgt
        u.info.origin.position.x, u.info.origin.position.y = ux, uy
        u.info.origin.orientation.w = 1.0
        data = [0] * (w * hgt)
        for (px, py, val) in ((fx, fy, 100), (ox, oy, -100)):
            cx, cy = int((px - ux) / res), int((py - uy) / res)
            data[cy * w + cx] = val
            x0, y0 = ux + cx * res, uy + cy * res
            edits.append((x0, y0, x0 + res, y0 + res, val))
        u.data = data
        check(not edits_shown(trio, edits), 'before the edit, /map does not show it')
        before = maps.count
        edit_pub.publish(u)
        shown = wait_for(lambda: maps.count > before and maps.latest_trio() and
                         edits_shown(maps.latest_trio(), edits), 15)
        check(shown, '/Edited_map shows in /map and /map_to_unity by Table I')
        edit_count = maps.count

        # Malformed edits: refused, logged; the good one stays.
        bad = []
        b = OccupancyGrid()
        b.header.frame_id = 'map'
        b.info.resolution, b.info.width, b.info.height = 0.05, 4, 4
        b.info.origin.orientation.w = 1.0
        b.data = [0] * 15 + [50]
        bad.append(b)
        b2 = OccupancyGrid()
        b2.header.frame_id = 'map'
        b2.info.resolution, b2.info.width, b2.info.height = 0.05, 4, 4
        b2.data = [0] * 10
        bad.append(b2)
        b3 = OccupancyGrid()
        b3.header.frame_id = 'map'
        b3.info.resolution, b3.info.width, b3.info.height = 0.05, 100000, 100000
        bad.append(b3)
        for b in bad:
            edit_pub.publish(b)
            time.sleep(0.1)

    # Bad scans next to the bag's: each refused and counted, mapping goes on.
    wait_for(lambda: last_scan[0] is not None, 10)
    good = last_scan[0]
    soon = clock[0] + 0.2  # stamped a little ahead: they wait for the bag's tf like any scan

    def ahead(k):
        return rospy.Time.from_sec(soon + 0.01 * k)

    def scan(stamp, frame, n, amin, inc):
        s = LaserScan()
        s.header.stamp = stamp
        s.header.frame_id = frame
        s.angle_min, s.angle_increment = amin, inc
        s.angle_max = amin + (n - 1) * inc
        s.range_min, s.range_max = good.range_min, good.range_max
        s.ranges = [1.0] * n
        return s

    n = len(good.ranges)
    wrong = scan(ahead(1), good.header.frame_id, n, good.angle_min, good.angle_increment)
    wrong.ranges = [1.0] * 7  # angles say n
    changed = scan(ahead(2), good.header.frame_id, n // 2, good.angle_min,
                   good.angle_increment * 2)
    nowhere = scan(ahead(3), 'nowhere', n, good.angle_min, good.angle_increment)
    backwards = scan(rospy.Time.from_sec(max(0.01, clock[0] - 5.0)), good.header.frame_id, n,
                     good.angle_min, good.angle_increment)
    future = scan(rospy.Time.from_sec(clock[0] + 1000.0), good.header.frame_id, n,
                  good.angle_min, good.angle_increment)
    for s in (wrong, changed, nowhere, backwards, future):
        scan_pub.publish(s)
        time.sleep(0.05)
    count_after_bad = maps.count

    if edit_count is not None:
        still = wait_for(lambda: maps.count >= edit_count + 20, 60)
        check(still and edits_shown(maps.latest_trio(), edits),
              'the edit is still in /map and /map_to_unity 20 publications later (%d -> %d)' %
              (edit_count, maps.count))
    check(wait_for(lambda: maps.count >= count_after_bad + 3, 30),
          'the node keeps publishing after the bad input')
    check(wait_for(lambda: play.poll() is not None, 120), 'rosbag play finished')

    def newest_map_stamp():
        with maps.lock:
            return max(maps.by_topic['/map'], default=0) * 1e-9
    # The node may lag behind the bag on a loaded machine: wait until it mapped the last scans.
    check(wait_for(lambda: newest_map_stamp() >= last_stamp - 1.0, 90),
          'the node caught up with the bag (last /map at %.1f s, bag ends at %.1f s)' %
          (newest_map_stamp(), last_stamp))

    # A late subscriber gets the latched /map.
    late = []
    late_sub = rospy.Subscriber('/map', OccupancyGrid, lambda m: late.append(m), queue_size=1)
    got = wait_for(lambda: late, 10)
    check(got, '/map latched for a late subscriber')
    if got:
        check(late[0].header.frame_id == 'map', '/map in frame map (%s)' % late[0].header.frame_id)
        with open(os.path.join(st, 'final_map.json'), 'w') as f:
            json.dump(grid_to_json(late[0]), f)
    late_sub.unregister()
    for s in subs:
        s.unregister()

    if edits:
        # The master goes away and comes back (same port): the node says so, registers again
        # and a new client gets the latched /map with the edit in it.
        master.send_signal(signal.SIGINT)
        master.wait(10)
        check(wait_for(lambda: 'unreachable' in open(os.path.join(st, 'augmap.log')).read(), 10),
              'the node reports the master gone')
        procs.start('rosmaster-again', ['/usr/bin/python3', '/usr/bin/rosmaster', '--core',
                                        '-p', uri.rsplit(':', 1)[1]], st, env)
        check(wait_for(lambda: master_up(proxy), 15), 'rosmaster back on ' + uri)
        check(wait_for(lambda: 'is back: topics registered again' in
                       open(os.path.join(st, 'augmap.log')).read(), 15),
              'the node registers again with the new master')
        x0, y0, x1, y1, _ = edits[0]
        seen = subprocess.run(['/usr/bin/python3', a.map_check, '%.4f' % ((x0 + x1) / 2),
                               '%.4f' % ((y0 + y1) / 2), '100', '20'], env=env,
                              capture_output=True, text=True)
        check(seen.returncode == 0, 'after the master came back, /map (with the edit) reaches a '
              'new client: ' + seen.stdout.strip())

    metrics = interrupt_node(node, out)
    for f in ('map.yaml', 'map.pgm', 'trajectory.txt', 'metrics.json'):
        check(os.path.isfile(os.path.join(out, f)), 'wrote ' + f)
    link = metrics.get('link', {})
    dropped = link.get('scans_dropped', {})
    print('link: %s' % json.dumps(link), flush=True)
    for reason in ('wrong number of ranges', 'number of ranges changed', 'no laser pose',
                   'time went backwards', 'no odometry'):
        check(any(reason in k for k in dropped), 'bad scan refused and counted: ' + reason)
    mapped = metrics.get('scans_read', 0)
    check(mapped >= 0.97 * bag_scans, 'mapped %d of the bag\'s %d scans' % (mapped, bag_scans))
    with open(os.path.join(st, 'augmap.log')) as f:
        node_log = f.read()
    if a.scenario:
        refused = node_log.count('ERROR') and node_log.count('Edited_map refused:') // 2
        check(refused >= 3, 'the 3 malformed edits refused with a logged error (%d)' % refused)
        check('outside the encoding' in node_log and 'absurd size' in node_log and
              'data has 10 cells' in node_log, 'each refusal names what was wrong')
        ref.wait(120)
        with open(os.path.join(st, 'reference', 'metrics.json')) as f:
            ref_f1 = json.load(f)['accuracy']['end']['f1']
        score = subprocess.run([a.helper, 'score', a.scenario, '1',
                                os.path.join(st, 'final_map.json')],
                               capture_output=True, text=True)
        f1 = float(score.stdout.split()[0]) if score.returncode == 0 else 0.0
        check(f1 >= ref_f1 - 0.02,
              '/map F1 %.4f vs augmap-cli run %.4f (at most 0.02 below)' % (f1, ref_f1))
    print('%.1f s wall' % (time.monotonic() - t0), flush=True)
    rospy.signal_shutdown('done')
    return 1 if FAILURES else 0


if __name__ == '__main__':
    sys.exit(main())
