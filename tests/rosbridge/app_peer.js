// The other end of the app's rosbridge tests (tst_rosbridge_app), one role per run:
//   writelog FILE N   a CARMEN log of the room robot (room_robot.js), N scans
//   edit URL K [stream]  a roslibjs web page against the app's server: the latched /map (with
//                     `stream` one message of the relayed /scan), then an /Edited_map that fills
//                     the K-th free cell of M, seen back in /map_to_unity (H); prints
//                     "EDITED x y"
//   robot             a robot's rosbridge server (ROS 2 style, on a free port; prints
//                     "LISTENING ws://..."): plays the room to the app once it subscribed, takes
//                     M on /map, drops the link, plays the rest on the new link; prints "MAPS n"
'use strict';

const L = require('./rosbridge_test_lib');
const { ROSLIB, assert, sleep } = L;
const { path2, ros2Frames, writeLog } = require('./room_robot');

const arg = i => process.argv[3 + i];
const until = (pred, ms, what) => L.withTimeout((async () => { while (!pred()) await sleep(20); })(), ms, what);

const cases = {
  async writelog() {
    writeLog(arg(0), Number(arg(1)));
  },

  async edit() {
    const ros = await L.connectRos(arg(0));
    const k = Number(arg(1));
    const topic = (name, opts = {}) => new ROSLIB.Topic({ ros, name, messageType: 'nav_msgs/OccupancyGrid', ...opts });
    const m = await L.nextMessage(topic('/map'), 10000);  // latched: there at once
    if (arg(2) === 'stream') {  // the run is not paused: the stream it maps is relayed
      const scan = await L.nextMessage(new ROSLIB.Topic({ ros, name: '/scan', messageType: 'sensor_msgs/LaserScan' }), 10000);
      assert.ok(scan.ranges.length > 0, 'the relayed stream');
    }
    // The k-th free cell of M with free cells around it, from the middle of the map outwards.
    const w = m.info.width, h = m.info.height;
    const free = (x, y) => m.data[y * w + x] >= 0 && m.data[y * w + x] < 20;
    const cells = [];
    for (let y = 2; y < h - 2; ++y)
      for (let x = 2; x < w - 2; ++x)
        if (free(x, y) && free(x - 1, y) && free(x + 1, y) && free(x, y - 1) && free(x, y + 1)) cells.push([x, y]);
    assert.ok(cells.length > k * 7, 'free cells in M: ' + cells.length);
    cells.sort((a, b) => Math.hypot(a[0] - w / 2, a[1] - h / 2) - Math.hypot(b[0] - w / 2, b[1] - h / 2));
    const [cx, cy] = cells[k * 7];  // spread out: neighbours' edits would not be told apart
    const res = m.info.resolution, o = m.info.origin.position;
    const [wx, wy] = L.cellCentre(m, cx, cy);
    const unity = topic('/map_to_unity');
    const seen = L.nextMessage(unity, 20000, u => L.valueAt(u, wx, wy) === 100);
    const edits = topic('/Edited_map');
    edits.publish(new ROSLIB.Message({ header: { frame_id: 'map' },
      info: { resolution: res, width: 1, height: 1,
              origin: { position: { x: o.x + cx * res, y: o.y + cy * res, z: 0 }, orientation: { w: 1 } } },
      data: [100] }));
    await seen;
    console.log('EDITED ' + wx.toFixed(4) + ' ' + wy.toFixed(4));
    ros.close();
  },

  async robot() {
    const { WebSocketServer } = require('ws');
    const wss = new WebSocketServer({ host: '127.0.0.1', port: 0 });
    await new Promise(r => wss.on('listening', r));
    const conns = [];
    wss.on('connection', ws => {
      const c = { ws, ops: [] };
      ws.on('message', d => c.ops.push(JSON.parse(d.toString())));
      conns.push(c);
    });
    console.log('LISTENING ws://127.0.0.1:' + wss.address().port);
    const subscribed = c => ['/scan', '/tf', '/tf_static', '/odom'].every(t => c.ops.some(o => o.op === 'subscribe' && o.topic === t));
    const maps = c => c.ops.filter(o => o.op === 'publish' && o.topic === '/map');
    const poses = path2(120);
    const play = (c, from, to) => { for (const f of ros2Frames(poses, from, to)) c.ws.send(f); };
    await until(() => conns.length > 0 && subscribed(conns[0]), 30000, 'the app to subscribe');
    play(conns[0], 0, 60);
    await until(() => maps(conns[0]).length > 0, 30000, 'M on /map');
    const adv = conns[0].ops.find(o => o.op === 'advertise' && o.topic === '/map');
    assert.ok(adv && adv.latch === true, 'the app advertises /map latched');
    assert.strictEqual(adv.type, 'nav_msgs/msg/OccupancyGrid', 'ROS 2 type, as the robot speaks');
    const m = maps(conns[0]).pop().msg;
    assert.strictEqual(m.data.length, m.info.width * m.info.height);
    assert.ok(m.data.some(v => v > 60), "walls in M");
    conns[0].ws.terminate();  // the link drops
    await until(() => conns.length > 1 && subscribed(conns[1]), 30000, 'the app to connect again');
    play(conns[1], 60, 120);
    await until(() => maps(conns[1]).length > 0, 30000, 'M again on the new link');
    console.log('MAPS ' + (maps(conns[0]).length + maps(conns[1]).length));
    await sleep(500);
    wss.close();
  },
};

L.main(cases);
