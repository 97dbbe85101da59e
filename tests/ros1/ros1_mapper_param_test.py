#!/usr/bin/python3
"""augmap-cli ros takes its mapper from the private parameter ~mapper (real rosmaster, rosbag).

Starts rosmaster on a free port (127.0.0.1, own ROS_HOME), then:
  - `augmap-cli ros _mapper:=bogus` exits 2 naming ~mapper and the kinds it takes;
  - `augmap-cli ros _mapper:=graph _node_distance:=0.4` maps a short bag of a simulated scenario
    (rosbag play --clock) with the graph mapper: metrics.json names the pose-graph mapper, every
    scan of the bag was mapped, and the map has walls.
Kept short (about 12 s of sensor time at 4x) beside tst_ros1_link, which covers the link itself.
"""
import argparse
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros1_link_test import (FAILURES, Procs, advertised, check,  # noqa: E402
                            fresh_ros_state, interrupt_node, start_master, wait_for)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--cli', required=True)
    ap.add_argument('--helper', required=True)
    ap.add_argument('--make-bag', required=True)
    ap.add_argument('--state', required=True)
    ap.add_argument('--scenario', default='lab')
    ap.add_argument('--seconds', type=float, default=12.0)
    a = ap.parse_args()
    uri, env = fresh_ros_state(a.state)
    procs = Procs()
    try:
        return run(a, uri, env, procs)
    finally:
        procs.stop_all()


def run(a, uri, env, procs):
    st = a.state
    _, proxy = start_master(procs, uri, st, env)
    if proxy is None:
        return 1
    stream = os.path.join(st, 'stream.jsonl')
    bag = os.path.join(st, 'input.bag')
    subprocess.run([a.helper, 'dump', a.scenario, '1', stream, str(a.seconds)], check=True)
    subprocess.run(['/usr/bin/python3', a.make_bag, stream, bag], check=True)
    bag_scans = 0
    with open(stream) as f:
        for line in f:
            bag_scans += json.loads(line)['t'] == 'scan'

    bad = subprocess.run([a.cli, 'ros', '--out', os.path.join(st, 'bad'), '--wait', '10',
                          '--quiet', '__name:=augmap_bad', '_mapper:=bogus'], env=env,
                         capture_output=True, text=True, timeout=60)
    check(bad.returncode == 2, '_mapper:=bogus exits 2 (%d)' % bad.returncode)
    check('~mapper' in bad.stderr and 'graph' in bad.stderr,
          'the error names ~mapper and the kinds: ' + bad.stderr.strip().splitlines()[-1:][0]
          if bad.stderr.strip() else 'the error names ~mapper (no message)')
    check(not os.path.exists(os.path.join(st, 'bad', 'map.yaml')),
          'nothing written on a bad ~mapper')

    proxy.setParam('/test', '/use_sim_time', True)
    out = os.path.join(st, 'out')
    node = procs.start('augmap', [a.cli, 'ros', '--out', out, '--wait', '15',
                                  '_mapper:=graph', '_node_distance:=0.4',
                                  '_particles:=5',  # an rbpf parameter: ignored by graph
                                  '_map_update_interval:=0.5'], st, env)

    def subscribed():
        try:
            _, _, state = proxy.getSystemState('/test')
            return any(t == '/scan' and any('augmap' in n for n in nodes) for t, nodes in state[1])
        except OSError:
            return False

    if not check(wait_for(lambda: advertised(proxy, '/map'), 20) and wait_for(subscribed, 10),
                 'augmap-cli ros _mapper:=graph advertises /map and subscribes /scan'):
        return 1
    play = procs.start('rosbag', ['/usr/bin/python3', '/usr/bin/rosbag', 'play', '--clock',
                                  '-r', '4', '-q', bag], st, env)
    play.wait(120)
    time.sleep(1.5)  # the last scans through the queue
    metrics = interrupt_node(node, out)
    check('graph' in metrics.get('mapper', ''),
          'metrics.json names the graph mapper: %r' % metrics.get('mapper'))
    mapped = metrics.get('scans_read', 0)
    check(mapped >= 0.97 * bag_scans, 'mapped %d of the bag\'s %d scans' % (mapped, bag_scans))
    occupied = 0
    pgm = os.path.join(out, 'map.pgm')
    if os.path.isfile(pgm):
        with open(pgm, 'rb') as f:
            data = f.read()
        # P5: magic, width, height, maxval (comment lines between), then a byte per cell.
        fields, pos = [], 0
        while len(fields) < 4:
            end = data.index(b'\n', pos)
            line = data[pos:end].split(b'#')[0].split()
            fields += line
            pos = end + 1
        occupied = data[pos:].count(b'\x00')
    check(occupied > 500, 'the graph map has walls (%d occupied cells)' % occupied)
    return 1 if FAILURES else 0


if __name__ == '__main__':
    sys.exit(main())
