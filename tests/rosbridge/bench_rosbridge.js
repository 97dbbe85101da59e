// Benchmarks against a running augmap-cli --rosbridge-listen (see BENCHMARKS.md); not a test.
//   node bench_rosbridge.js latency ws://127.0.0.1:PORT [edits]
//       after the run finished: edit -> /map round trip (roslibjs publishes a 1-cell /Edited_map,
//       a new free cell each time,
//       time until its JSON / CBOR / PNG subscriber sees it in M), median and max in ms.
//   node bench_rosbridge.js clients N ws://127.0.0.1:PORT
//       N roslibjs clients subscribed to /map, /map_to_unity (JSON) and /scan until the server
//       closes (start the server with --rosbridge-wait N); prints what they received.
'use strict';

process.env.AUGMAP_CLI = process.env.AUGMAP_CLI || 'unused';
const L = require('./rosbridge_test_lib');
const { ROSLIB } = L;

async function latency(url, edits) {
  const subs = {};
  for (const compression of ['none', 'cbor', 'png']) {
    const ros = await L.connectRos(url);
    subs[compression] = new ROSLIB.Topic({ ros, name: '/map', messageType: 'nav_msgs/OccupancyGrid', compression });
  }
  const ros = await L.connectRos(url);
  const m0 = await L.nextMessage(subs.none, 60000);
  console.error('latched map', m0.info.width, m0.info.height);
  const pub = new ROSLIB.Topic({ ros, name: '/Edited_map', messageType: 'nav_msgs/OccupancyGrid' });
  const res = m0.info.resolution, o = m0.info.origin.position;
  // A different free cell each time (a filled cell enters the mapper's map: G keeps it).
  const free = [];
  for (let i = 0; i < m0.data.length && free.length < edits; i += 997)
    if (m0.data[i] >= 0 && m0.data[i] < 20) free.push(i);  // free (the odometry mapper: not always 0)
  const times = { none: [], cbor: [], png: [] };
  for (let k = 0; k < edits; ++k) {
    const x = free[k] % m0.info.width, y = Math.floor(free[k] / m0.info.width);
    const [wx, wy] = L.cellCentre(m0, x, y), want = 100;
    const t0 = process.hrtime.bigint();
    const arrived = Object.entries(subs).map(([c, topic]) =>
      L.nextMessage(topic, 30000, m => L.valueAt(m, wx, wy) === want).then(() => {
        times[c].push(Number(process.hrtime.bigint() - t0) / 1e6);
      }));
    pub.publish(new ROSLIB.Message({
      header: { seq: 0, stamp: { secs: 0, nsecs: 0 }, frame_id: 'map' },
      info: { map_load_time: { secs: 0, nsecs: 0 }, resolution: res, width: 1, height: 1,
              origin: { position: { x: o.x + x * res, y: o.y + y * res, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } } },
      data: [100] }));
    await Promise.all(arrived);
    console.error('edit', k, JSON.stringify(times));
  }
  console.log(`map ${m0.info.width} x ${m0.info.height}, ${edits} edits`);
  for (const [c, t] of Object.entries(times)) {
    t.sort((a, b) => a - b);
    console.log(`${c.padEnd(5)} median ${t[Math.floor(t.length / 2)].toFixed(0)} ms  max ${t[t.length - 1].toFixed(0)} ms`);
  }
}

async function clients(n, url) {
  const rs = await Promise.all(Array.from({ length: n }, () => L.connectRos(url)));
  const got = { '/map': 0, '/map_to_unity': 0, '/scan': 0 };
  let closed = 0;
  for (const ros of rs) {
    ros.on('close', () => ++closed);
    new ROSLIB.Topic({ ros, name: '/map', messageType: 'nav_msgs/OccupancyGrid' }).subscribe(() => ++got['/map']);
    new ROSLIB.Topic({ ros, name: '/map_to_unity', messageType: 'nav_msgs/OccupancyGrid' }).subscribe(() => ++got['/map_to_unity']);
    new ROSLIB.Topic({ ros, name: '/scan', messageType: 'sensor_msgs/LaserScan' }).subscribe(() => ++got['/scan']);
  }
  while (closed < n) await L.sleep(200);
  console.log(`${n} clients received`, got);
}

(async () => {
  const [mode, a, b] = process.argv.slice(2);
  if (mode === 'latency') await latency(a, Number(b || 10));
  else if (mode === 'clients') await clients(Number(a), b);
  else { console.error('usage: see the top of bench_rosbridge.js'); process.exit(2); }
  process.exit(0);
})().catch(e => { console.error(e); process.exit(1); });
