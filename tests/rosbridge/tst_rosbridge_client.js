// augmap-cli run --rosbridge: mapping through a rosbridge server. One case per ctest:
//   relay: against a second augmap-cli serving a CARMEN log (--rosbridge-listen); the map built
//          from the relayed stream is the map of `run --log` on that log.
//   ros2:  against a rosbridge server played here in Node with ROS 2 style messages; M comes back
//          on /map (advertised latched, nav_msgs/msg/OccupancyGrid) and the link is re-made when
//          it drops.
'use strict';

const fs = require('fs');
const path = require('path');
const L = require('./rosbridge_test_lib');
const { assert, sleep } = L;

// A robot driving through a 10 m x 8 m room with a pillar: ray-cast scans and exact odometry.
const ROOM = [[0, 0, 10, 8]];
const PILLAR = [4.5, 3.5, 5.5, 4.5];
function castRay(x, y, a, max) {
  let best = max;
  const dx = Math.cos(a), dy = Math.sin(a);
  const hitBox = ([x0, y0, x1, y1], inside) => {
    // Slab intersection; inside: the ray starts in the box and leaves it.
    let tmin = -Infinity, tmax = Infinity;
    for (const [o, d, lo, hi] of [[x, dx, x0, x1], [y, dy, y0, y1]]) {
      if (Math.abs(d) < 1e-12) { if (o < lo || o > hi) return; continue; }
      let t0 = (lo - o) / d, t1 = (hi - o) / d;
      if (t0 > t1) [t0, t1] = [t1, t0];
      tmin = Math.max(tmin, t0); tmax = Math.min(tmax, t1);
    }
    if (tmin > tmax) return;
    const t = inside ? tmax : tmin;
    if (t > 0 && t < best) best = t;
  };
  hitBox(ROOM[0], true);
  hitBox(PILLAR, false);
  return best;
}
function path2(n) {
  const poses = [];
  for (let i = 0; i < n; ++i) {
    const s = i / n, a = 2 * Math.PI * s;
    poses.push([5 + 3 * Math.cos(a), 4 + 2.5 * Math.sin(a), a + Math.PI / 2]);
  }
  return poses;
}
function scanRanges(p, beams = 181) {
  const r = [];
  for (let i = 0; i < beams; ++i) r.push(castRay(p[0], p[1], p[2] - Math.PI / 2 + i * Math.PI / (beams - 1), 30));
  return r;
}
function writeLog(file, n) {
  const lines = [];
  path2(n).forEach((p, i) => {
    const t = (1000 + i * 0.1).toFixed(3);
    lines.push(`ODOM ${p[0].toFixed(6)} ${p[1].toFixed(6)} ${p[2].toFixed(6)} 0.3 0.1 0 ${t} sim ${t}`);
    const r = scanRanges(p).map(v => v.toFixed(3));
    lines.push(`FLASER ${r.length} ${r.join(' ')} ${p[0].toFixed(6)} ${p[1].toFixed(6)} ${p[2].toFixed(6)} ` +
               `${p[0].toFixed(6)} ${p[1].toFixed(6)} ${p[2].toFixed(6)} ${t} sim ${t}`);
  });
  fs.writeFileSync(file, lines.join('\n') + '\n');
}

const cases = {
  async relay() {
    const dir = L.tempDir('relay');
    const log = path.join(dir, 'room.clf');
    writeLog(log, 300);
    const common = ['--seed', '7', '--particles', '8', '--threads', '1'];
    const server = await L.startCli(['--log', log, '--out', path.join(dir, 'served'), ...common,
                                     '--rosbridge-listen', '127.0.0.1:0', '--rosbridge-wait', '1']);
    const client = await L.startCli(['--rosbridge', server.url, '--out', path.join(dir, 'client'),
                                     '--map-topic', '', '--idle-timeout', '3', ...common],
                                    { listen: false });
    const said = () => '\nserver:\n' + server.stderr() + '\nclient:\n' + client.stderr();
    await server.waitFor(/run finished/, 120000).catch(e => { throw new Error(e.message + said()); });
    const done = await L.withTimeout(client.exited, 60000, 'the client to finish' + said());
    assert.strictEqual(done.code, 0, 'client exit code; stderr:\n' + client.stderr());
    await server.stop();
    const read = (who, f) => fs.readFileSync(path.join(dir, who, f));
    const ms = JSON.parse(read('served', 'metrics.json')), mc = JSON.parse(read('client', 'metrics.json'));
    assert.strictEqual(mc.scans_read, ms.scans_read, 'every scan came through');
    assert.strictEqual(mc.scans_read, 300);
    assert.strictEqual(mc.source, server.url);
    assert.deepStrictEqual(mc.map, ms.map, 'same map geometry');
    assert.ok(read('client', 'trajectory.txt').equals(read('served', 'trajectory.txt')),
              'the same trajectory');
    assert.ok(read('client', 'map.pgm').equals(read('served', 'map.pgm')),
              'the map built from the relayed stream is the one built from the log');
  },

  async ros2() {
    const { WebSocketServer } = require('ws');
    const wss = new WebSocketServer({ host: '127.0.0.1', port: 0 });
    await new Promise(r => wss.on('listening', r));
    const url = 'ws://127.0.0.1:' + wss.address().port;
    const conns = [];
    wss.on('connection', ws => {
      const c = { ws, ops: [] };
      ws.on('message', d => c.ops.push(JSON.parse(d.toString())));
      conns.push(c);
    });
    const dir = L.tempDir('ros2');
    const client = await L.startCli(['--rosbridge', url, '--out', path.join(dir, 'out'), '--mapper',
                                     'odometry', '--idle-timeout', '3', '--quiet'], { listen: false });
    const until = async (pred, ms, what) => L.withTimeout((async () => { while (!pred()) await sleep(20); })(), ms, what);
    const subscribed = c => ['/scan', '/tf', '/tf_static', '/odom'].every(t => c.ops.some(o => o.op === 'subscribe' && o.topic === t));
    await until(() => conns.length > 0 && subscribed(conns[0]), 15000, 'subscriptions');
    const stamp = t => ({ sec: Math.floor(t), nanosec: Math.round((t - Math.floor(t)) * 1e9) });
    const header = (t, frame) => ({ stamp: stamp(t), frame_id: frame });
    const send = (c, topic, msg) => c.ws.send(JSON.stringify({ op: 'publish', topic, msg }));
    const poses = path2(120);
    const play = (c, from, to) => {
      send(c, '/tf_static', { transforms: [{ header: header(0, 'base_link'), child_frame_id: 'laser',
        transform: { translation: { x: 0.1, y: 0, z: 0.2 }, rotation: { x: 0, y: 0, z: 0, w: 1 } } }] });
      for (let i = from; i < to; ++i) {
        const p = poses[i], t = 2000 + i * 0.1;
        // Odometry at t and t + 0.1 around the scan at t + 0.05: the scan waits, then interpolates.
        for (const [q, tq] of [[p, t], [poses[Math.min(i + 1, poses.length - 1)], t + 0.1]])
          send(c, '/odom', { header: header(tq, 'odom'), child_frame_id: 'base_link',
            pose: { pose: { position: { x: q[0], y: q[1], z: 0 },
                            orientation: { x: 0, y: 0, z: Math.sin(q[2] / 2), w: Math.cos(q[2] / 2) } },
                    covariance: new Array(36).fill(0) },
            twist: { twist: { linear: { x: 0.3, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0.1 } },
                     covariance: new Array(36).fill(0) } });
        const r = scanRanges([p[0] + 0.1 * Math.cos(p[2]), p[1] + 0.1 * Math.sin(p[2]), p[2]]);
        r[5] = null;  // NaN in ROS 2's JSON: no return
        send(c, '/scan', { header: header(t + 0.05, 'laser'), angle_min: -Math.PI / 2, angle_max: Math.PI / 2,
          angle_increment: Math.PI / 180, time_increment: 0, scan_time: 0.1, range_min: 0.1,
          range_max: 30, ranges: r, intensities: [] });
      }
    };
    play(conns[0], 0, 60);
    await until(() => conns[0].ops.some(o => o.op === 'publish' && o.topic === '/map'), 30000, 'M on /map');
    const adv = conns[0].ops.find(o => o.op === 'advertise' && o.topic === '/map');
    assert.ok(adv, 'the client advertises /map');
    assert.strictEqual(adv.type, 'nav_msgs/msg/OccupancyGrid', 'ROS 2 type, as the robot speaks');
    assert.strictEqual(adv.latch, true);
    const m = conns[0].ops.filter(o => o.op === 'publish' && o.topic === '/map').pop().msg;
    assert.ok('sec' in m.header.stamp && 'nanosec' in m.header.stamp && !('seq' in m.header),
              'ROS 2 header: ' + JSON.stringify(m.header));
    assert.strictEqual(m.data.length, m.info.width * m.info.height);
    assert.ok(m.data.some(v => v === 100 || v > 60), 'walls in M');
    // The link drops: the client connects again, subscribes again and re-sends the latest M.
    conns[0].ws.terminate();
    await until(() => conns.length > 1 && subscribed(conns[1]), 15000, 'a new connection');
    await until(() => conns[1].ops.some(o => o.op === 'publish' && o.topic === '/map'), 15000, 'M again');
    play(conns[1], 60, 120);
    const done = await L.withTimeout(client.exited, 60000, 'the client to finish');
    assert.strictEqual(done.code, 0, client.stderr());
    const metrics = JSON.parse(fs.readFileSync(path.join(dir, 'out', 'metrics.json')));
    assert.strictEqual(metrics.scans_read, 120, 'every scan mapped; ' + client.stderr());
    assert.strictEqual(metrics.source, url);
    wss.close();
  },
};

L.main(cases);
