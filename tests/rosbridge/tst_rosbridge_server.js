// augmap-cli run --rosbridge-listen against roslibjs (the real client library) and raw
// websocket clients. One case per ctest: node tst_rosbridge_server.js CASE.
'use strict';

const fs = require('fs');
const path = require('path');
const CBOR = require('cbor-js');
const L = require('./rosbridge_test_lib');
const { ROSLIB, assert, sleep } = L;

// The lab scenario with the plain odometry mapper: quick, and maps keep coming while it runs.
function serve(name, extra = []) {
  const out = L.tempDir(name);
  return L.startCli(['--scenario', 'lab', '--mapper', 'odometry', '--quiet', '--out', out,
                     '--rosbridge-listen', '127.0.0.1:0', ...extra]).then(s => { s.out = out; return s; });
}
const finished = s => s.waitFor(/run finished; still serving/, 90000);

function mapTopic(ros, name, opts = {}) {
  return new ROSLIB.Topic({ ros, name, messageType: 'nav_msgs/OccupancyGrid', ...opts });
}

async function callService(client, service, args = {}, id = 'call:' + service + ':' + Math.random()) {
  client.send({ op: 'call_service', id, service, args });
  return client.next(m => m.op === 'service_response' && m.id === id, 10000, 'a reply to ' + id);
}

const cases = {
  // README.md's roslibjs example, taken from the README as it stands, against the lab scenario
  // mapped in real time (/map_to_unity is not latched: the page sees the maps while they come):
  // it shows the map (draw) and its addWall() puts a wall where the map is free.
  async readme() {
    const readme = fs.readFileSync(path.join(__dirname, '..', '..', 'README.md'), 'utf8');
    const m = /A web page \(roslibjs\)[\s\S]*?```js\n([\s\S]*?)```/.exec(readme);
    assert.ok(m, 'README.md has the roslibjs example');
    const lines = m[1].trimEnd().split('\n');
    assert.ok(lines.length <= 10, 'ten lines: ' + lines.length);
    const s = await serve('readme', ['--speed', '1']);
    assert.ok(m[1].includes("'ws://127.0.0.1:9090'"));
    const code = m[1].replace("'ws://127.0.0.1:9090'", JSON.stringify(s.url));
    let shown = null;
    const draw = (width, height, data) => { shown = { width, height, data }; };
    const page = new Function('ROSLIB', 'draw', code + '\nreturn { ros, addWall };')(ROSLIB, draw);
    const geometry = await L.nextMessage(mapTopic(page.ros, '/map'), 10000);  // where the cells are
    const until = (pred, ms, what) => L.withTimeout((async () => { while (!pred()) await sleep(20); })(), ms, what);
    await until(() => shown, 10000, 'draw() to show the map');
    assert.strictEqual(shown.width, geometry.info.width);
    assert.strictEqual(shown.data.length, shown.width * shown.height);
    const w = shown.width;
    let cell = -1;  // a free cell near the middle
    for (let i = Math.floor(shown.data.length / 2); i < shown.data.length && cell < 0; ++i)
      if (shown.data[i] >= 0 && shown.data[i] < 20) cell = i;
    assert.ok(cell >= 0, 'a free cell');
    const res = geometry.info.resolution, o = geometry.info.origin.position;
    page.addWall(o.x + (cell % w) * res, o.y + Math.floor(cell / w) * res, res);
    await until(() => shown.data[cell] === 100, 10000, 'the wall in the map draw() shows');
    page.ros.close();
  },

  // /map is latched: a subscriber that comes after the last publication still gets it (in
  // JSON, PNG, CBOR and cbor-raw); /map_to_unity is not latched.
  async latched() {
    const s = await serve('latched');
    await finished(s);
    const metrics = JSON.parse(fs.readFileSync(path.join(s.out, 'metrics.json')));
    const ros = await L.connectRos(s.url);
    const map = await L.nextMessage(mapTopic(ros, '/map'), 5000);
    assert.strictEqual(map.info.width, metrics.map.width);
    assert.strictEqual(map.info.height, metrics.map.height);
    assert.strictEqual(map.data.length, map.info.width * map.info.height);
    assert.ok(Array.isArray(map.data), 'JSON data is an int array');
    assert.strictEqual(map.header.frame_id, 'map');
    assert.ok('secs' in map.header.stamp && 'nsecs' in map.header.stamp && 'seq' in map.header,
              'ROS 1 style header: ' + JSON.stringify(map.header));
    const occupied = map.data.filter(v => v >= 60).length;  // occupied by Table I
    assert.strictEqual(occupied, metrics.cells.occupied, 'the served M is the map written');
    const ros2 = await L.connectRos(s.url);
    const png = await L.nextMessage(mapTopic(ros2, '/map', { compression: 'png' }), 5000);
    assert.deepStrictEqual(Array.from(png.data), Array.from(map.data), 'png carries the same map');
    const ros3 = await L.connectRos(s.url);
    const cbor = await L.nextMessage(mapTopic(ros3, '/map', { compression: 'cbor' }), 5000);
    assert.ok(cbor.data instanceof Int8Array, 'cbor data is an int8 typed array');
    assert.deepStrictEqual(Array.from(cbor.data), Array.from(map.data));
    const raw = await L.connectRaw(s.url);
    raw.send({ op: 'subscribe', id: 'raw', topic: '/map', compression: 'cbor-raw' });
    const rawMsg = CBOR.decode(new Uint8Array((await raw.next(m => m.binary, 5000)).binary).buffer);
    assert.strictEqual(rawMsg.op, 'publish');
    const frameLen = 3 * 4 + 4 + 3; // seq, stamp, frame_id "map"
    assert.strictEqual(rawMsg.msg.bytes.length, frameLen + 8 + 4 + 8 + 56 + 4 + map.data.length,
                       'cbor-raw carries the ROS 1 serialisation');
    const unity = mapTopic(ros, '/map_to_unity');
    let got = 0;
    unity.subscribe(() => ++got);
    await sleep(1000);
    assert.strictEqual(got, 0, '/map_to_unity is not latched');
    await s.stop();
  },

  // /rosapi/topics lists what is served, /rosapi/topic_type names a type, others are refused.
  async rosapi() {
    const s = await serve('rosapi');
    const ros = await L.connectRos(s.url);
    const topics = await L.withTimeout(new Promise((res, rej) => ros.getTopics(res, rej)), 5000, 'topics');
    const want = { '/map': 'nav_msgs/OccupancyGrid', '/map_to_unity': 'nav_msgs/OccupancyGrid',
                   '/map_robot': 'nav_msgs/OccupancyGrid', '/scan': 'sensor_msgs/LaserScan',
                   '/odom': 'nav_msgs/Odometry', '/tf': 'tf2_msgs/TFMessage',
                   '/tf_static': 'tf2_msgs/TFMessage', '/Edited_map': 'nav_msgs/OccupancyGrid' };
    for (const [t, type] of Object.entries(want)) {
      const i = topics.topics.indexOf(t);
      assert.ok(i >= 0, t + ' is listed: ' + JSON.stringify(topics));
      assert.strictEqual(topics.types[i], type);
    }
    const type = await L.withTimeout(new Promise((res, rej) => ros.getTopicType('/scan', res, rej)), 5000, 'type');
    assert.strictEqual(type, 'sensor_msgs/LaserScan');
    const failed = await L.withTimeout(new Promise(res => ros.getServices(() => res('answered'), e => res('failed: ' + e))), 5000, 'services');
    assert.ok(failed.startsWith('failed'), 'an unknown service is refused: ' + failed);
    await s.stop();
  },

  // An /Edited_map from roslibjs (a 2 x 1 grid placed in the world on a wall's edge) shows in /map
  // (M) and /map_to_unity (H) by Table I, for JSON and CBOR subscribers at once; bad ones are
  // refused with a status error and change nothing.
  async edits() {
    const s = await serve('edits');
    await finished(s);
    const ros = await L.connectRos(s.url);
    const rosCbor = await L.connectRos(s.url);
    const m0 = await L.nextMessage(mapTopic(ros, '/map'), 5000);
    const w = m0.info.width;
    let cell = null;
    for (let i = 0; i + 1 < m0.data.length && !cell; ++i)
      if (m0.data[i] >= 60 && m0.data[i + 1] >= 0 && m0.data[i + 1] < 60 && (i + 1) % w !== 0)
        cell = [i % w, Math.floor(i / w)];
    assert.ok(cell, 'the map has a wall with free space beside it');
    const [x, y] = cell;
    const res = m0.info.resolution;
    const occ = L.cellCentre(m0, x, y), free = L.cellCentre(m0, x + 1, y);
    const edit = (data, width = 2) => ({
      header: { seq: 0, stamp: { secs: 0, nsecs: 0 }, frame_id: 'map' },
      info: { map_load_time: { secs: 0, nsecs: 0 }, resolution: res, width, height: 1,
              origin: { position: { x: m0.info.origin.position.x + x * res,
                                    y: m0.info.origin.position.y + y * res, z: 0 },
                        orientation: { x: 0, y: 0, z: 0, w: 1 } } },
      data });
    const pub = new ROSLIB.Topic({ ros, name: '/Edited_map', messageType: 'nav_msgs/OccupancyGrid' });
    pub.advertise();
    // Refused (status errors with the request's id): a value outside 0 / 100 / -100, a size that
    // does not match.
    const raw = await L.connectRaw(s.url);
    raw.send({ op: 'publish', id: 'bad1', topic: '/Edited_map', msg: edit([55, 100]) });
    raw.send({ op: 'publish', id: 'bad2', topic: '/Edited_map', msg: edit([100, 100, 100]) });
    const st1 = await raw.next(m => m.op === 'status' && m.id === 'bad1', 5000, 'status bad1');
    const st2 = await raw.next(m => m.op === 'status' && m.id === 'bad2', 5000, 'status bad2');
    assert.strictEqual(st1.level, 'error');
    assert.match(st1.msg, /edit value 55/);
    assert.match(st2.msg, /3 values for 2 x 1/);
    const unityJson = mapTopic(ros, '/map_to_unity');
    const unityCbor = mapTopic(rosCbor, '/map_to_unity', { compression: 'cbor' });
    const mapNext = L.nextMessage(mapTopic(rosCbor, '/map', { compression: 'cbor' }), 10000,
                                  m => m.header.seq > m0.header.seq);
    const hJson = L.nextMessage(unityJson, 10000), hCbor = L.nextMessage(unityCbor, 10000);
    await sleep(300);
    pub.publish(new ROSLIB.Message(edit([-100, 100])));  // the wall cell freed, the free one filled
    const [m1, h1, h2] = await Promise.all([mapNext, hJson, hCbor]);
    assert.strictEqual(L.valueAt(m1, ...occ), 0, 'M: an occupied cell the operator freed is 0');
    assert.strictEqual(L.valueAt(m1, ...free), 100, 'M: a free cell the operator filled is 100');
    for (const h of [h1, h2]) {
      assert.strictEqual(L.valueAt(h, ...occ), -100, 'H shows the freed cell as -100');
      assert.strictEqual(L.valueAt(h, ...free), 100);
    }
    assert.ok(h2.data instanceof Int8Array);
    // Elsewhere M is G by Table I (occupied iff g >= 60): only the two edited cells differ.
    const table = g => (g < 0 ? -1 : g >= 60 ? 100 : 0);
    let changed = 0;
    for (let i = 0; i < m0.data.length; ++i) if (table(m0.data[i]) !== m1.data[i]) ++changed;
    assert.strictEqual(changed, 2, 'only the two edited cells changed in M');
    await s.stop();
  },

  // Subscriptions are tracked by id: two of one client to one topic (JSON and CBOR) are two;
  // unsubscribing one by its id leaves the other.
  async unsubscribe() {
    const s = await serve('unsubscribe', ['--speed', '4']);
    const c = await L.connectRaw(s.url);
    c.send({ op: 'set_level', level: 'warning' });
    c.send({ op: 'subscribe', id: 'subscribe:/map_to_unity:1', topic: '/map_to_unity' });
    c.send({ op: 'subscribe', id: 'subscribe:/map_to_unity:2', topic: '/map_to_unity', compression: 'cbor' });
    await c.next(m => m.op === 'publish' && m.topic === '/map_to_unity', 15000, 'a JSON map');
    await c.next(m => m.binary, 15000, 'a CBOR map');
    c.send({ op: 'unsubscribe', id: 'subscribe:/map_to_unity:1', topic: '/map_to_unity' });
    await callService(c, '/rosapi/topics');  // answered after the unsubscribe was handled
    c.messages.length = 0;
    await sleep(2000);
    const json = c.messages.filter(m => m.op === 'publish').length;
    const bin = c.messages.filter(m => m.binary).length;
    assert.strictEqual(json, 0, 'no JSON map after its subscription was removed');
    assert.ok(bin >= 2, 'the CBOR subscription goes on (' + bin + ' maps)');
    c.send({ op: 'unsubscribe', id: 'no-such-id', topic: '/map_to_unity' });
    const warn = await c.next(m => m.op === 'status' && m.id === 'no-such-id', 5000, 'a warning');
    assert.strictEqual(warn.level, 'warning');
    // roslibjs: subscribe, then unsubscribe by the id it made.
    const ros = await L.connectRos(s.url);
    const t = mapTopic(ros, '/map_robot');
    let n = 0;
    const cb = () => ++n;
    t.subscribe(cb);
    await L.withTimeout((async () => { while (n === 0) await sleep(20); })(), 10000, 'a /map_robot');
    t.unsubscribe(cb);
    await sleep(300);
    const after = n;
    await sleep(1500);
    assert.strictEqual(n, after, 'roslibjs unsubscribe stopped the messages');
    await s.stop();
  },

  // throttle_rate: at most one message per period on that subscription, while an unthrottled one
  // gets every map.
  async throttle() {
    const s = await serve('throttle', ['--speed', '4']);
    const ros = await L.connectRos(s.url);
    const slow = [], fast = [];
    const seqs = [];
    mapTopic(ros, '/map_to_unity', { throttle_rate: 1000, queue_length: 1 }).subscribe(m => {
      slow.push(Date.now());
      seqs.push(m.header.seq);
    });
    // The unthrottled one counts frames without parsing them (keeps this event loop free).
    const ws = new L.WebSocket(s.url);
    ws.on('open', () => ws.send(JSON.stringify({ op: 'subscribe', id: 'all', topic: '/map_to_unity' })));
    ws.on('message', () => fast.push(Date.now()));
    await sleep(4500);
    assert.ok(fast.length >= 10, 'unthrottled: ' + fast.length + ' maps in 4.5 s');
    assert.ok(slow.length >= 3 && slow.length <= 6, 'throttled to 1 s: ' + slow.length + ' maps');
    // Arrival times jitter on a loaded machine (the first map may come late): the count is the
    // measure, 1 s apart at the server.
    assert.ok(slow.length < fast.length / 2, slow.length + ' throttled against ' + fast.length);
    const mean = (slow[slow.length - 1] - slow[0]) / (slow.length - 1);
    assert.ok(mean >= 700, 'mean interval ' + mean + ' ms');
    for (let i = 1; i < seqs.length; ++i)
      assert.ok(seqs[i] > seqs[i - 1], 'throttled maps in order, newest kept: ' + seqs);
    await s.stop();
  },

  // 50 roslibjs clients at once, each getting maps, odometry and answers. Maps in CBOR every 3 s
  // per client, so that this one Node process can decode 50 streams on a loaded machine (the
  // server drops old maps for whoever lags).
  async clients50() {
    const s = await serve('clients50', ['--speed', '1']);
    const rs = await Promise.all(Array.from({ length: 50 }, () => L.connectRos(s.url)));
    const maps = rs.map(() => 0), odom = rs.map(() => 0);
    rs.forEach((ros, i) => {
      mapTopic(ros, '/map_to_unity', { throttle_rate: 3000, compression: 'cbor' }).subscribe(() => ++maps[i]);
      new ROSLIB.Topic({ ros, name: '/odom', messageType: 'nav_msgs/Odometry' }).subscribe(() => ++odom[i]);
    });
    await L.withTimeout((async () => {
      while (maps.some(c => c < 2) || odom.some(c => c < 10)) await sleep(50);
    })(), 90000, 'two maps and ten odometry messages on each of 50 clients: ' + maps + ' / ' + odom);
    const topics = await Promise.all(rs.map(ros => new Promise((res, rej) => ros.getTopics(res, rej))));
    assert.ok(topics.every(t => t.topics.includes('/map')));
    await s.stop();
  },

  // A client that stops reading while maps keep coming: the others keep their rate, and when it
  // reads again it is told how many old messages were dropped for it (its queue is bounded).
  async stalled() {
    const s = await serve('stalled', ['--speed', '4']);
    const a = await L.connectRaw(s.url);
    a.send({ op: 'set_level', level: 'warning' });
    for (const t of ['/map', '/map_to_unity', '/map_robot', '/scan'])
      a.send({ op: 'subscribe', id: 'a:' + t, topic: t });
    await a.next(m => m.op === 'publish' && m.topic === '/map_robot', 15000, 'a first map');
    const ros = await L.connectRos(s.url);
    const got = [];
    mapTopic(ros, '/map_to_unity').subscribe(() => got.push(Date.now()));
    await L.withTimeout((async () => { while (got.length < 3) await sleep(20); })(), 30000, 'maps to B');
    a.ws._socket.pause();  // stops reading: the kernel buffers fill, then the server's queue
    const t0 = Date.now();
    await sleep(6000);
    const during = got.filter(t => t >= t0).length;
    assert.ok(during >= 3, 'maps to the reading client while the other is stalled: ' + during + ' in 6 s');
    a.messages.length = 0;
    a.ws._socket.resume();
    const warn = await a.next(m => m.op === 'status' && /dropped \d+ messages/.test(m.msg), 15000, 'a drop warning');
    assert.strictEqual(warn.level, 'warning');
    const dropped = Number(/dropped (\d+)/.exec(warn.msg)[1]);
    assert.ok(dropped > 0);
    await s.stop();
  },

  // Malformed JSON / CBOR, unknown ops and wrong types get a status error; the connection stays up.
  async malformed() {
    const s = await serve('malformed');
    const c = await L.connectRaw(s.url);
    const bad = [
      ['not json at all', /malformed JSON/],
      ['[1, 2, 3]', /not a JSON object/],
      [{ op: 'frobnicate', id: 'x1' }, /unknown op 'frobnicate'/, 'x1'],
      [{ id: 'x2' }, /no "op"/, 'x2'],
      [{ op: 'subscribe', id: 'x3', topic: 5 }, /"topic" is not a string/, 'x3'],
      [{ op: 'subscribe', id: 'x4', topic: '/map', throttle_rate: 'fast' }, /throttle_rate/, 'x4'],
      [{ op: 'subscribe', id: 'x5', topic: '/map', compression: 'zip' }, /compression 'zip'/, 'x5'],
      [{ op: 'subscribe', id: 'x6', topic: '/nowhere' }, /not served/, 'x6'],
      [{ op: 'subscribe', id: 'x7', topic: '/map', type: 'std_msgs/String' }, /has type/, 'x7'],
      [{ op: 'publish', id: 'x8', topic: '/map', msg: {} }, /Edited_map only/, 'x8'],
      [{ op: 'publish', id: 'x9', topic: '/Edited_map', msg: { info: {} } }, /resolution is missing/, 'x9'],
      [{ op: 'advertise', id: 'x10', topic: '/Edited_map', type: 'std_msgs/String' }, /OccupancyGrid/, 'x10'],
      [Buffer.from([0xff, 0x00, 0x13]), /malformed CBOR/],
      [Buffer.from(CBOR.encode({ nothing: 1 })), /no "op"/],
    ];
    for (const [frame, re, id] of bad) {
      c.send(frame);
      const st = await c.next(m => m.op === 'status', 5000, 'a status for ' + frame);
      assert.strictEqual(st.level, 'error');
      assert.match(st.msg, re);
      if (id) assert.strictEqual(st.id, id);
      const r = await callService(c, '/rosapi/topic_type', { topic: '/map' });
      assert.strictEqual(r.values.type, 'nav_msgs/OccupancyGrid', 'still connected and answering');
    }
    // A CBOR request is answered too.
    c.send(Buffer.from(CBOR.encode({ op: 'call_service', id: 'cb', service: '/rosapi/topics' })));
    await c.next(m => m.op === 'service_response' && m.id === 'cb', 5000, 'a reply to a CBOR call');
    await s.stop();
  },

  // Past 64 MiB (one frame, or a set of fragments) a message is refused with a status error and
  // the connection stays up; fragments in and out are reassembled.
  async oversize() {
    const s = await serve('oversize');
    await finished(s);
    const c = await L.connectRaw(s.url);
    const big = '{"op":"call_service","id":"big","service":"/rosapi/topics","args":{"pad":"' +
                'x'.repeat(65 * 1024 * 1024) + '"}}';
    c.send(big);
    const st = await c.next(m => m.op === 'status', 90000, 'a status for 65 MiB');
    assert.match(st.msg, /larger than the limit of 67108864 bytes/);
    let r = await callService(c, '/rosapi/topics');
    assert.ok(r.values.topics.includes('/map'), 'still connected');
    // A request in three fragments is answered.
    const req = JSON.stringify({ op: 'call_service', id: 'frag', service: '/rosapi/topic_type', args: { topic: '/odom' } });
    const n = Math.ceil(req.length / 3);
    for (let i = 2; i >= 0; --i)  // out of order
      c.send({ op: 'fragment', id: 'f1', data: req.slice(i * n, (i + 1) * n), num: i, total: 3 });
    r = await c.next(m => m.op === 'service_response' && m.id === 'frag', 5000, 'a reply to fragments');
    assert.strictEqual(r.values.type, 'nav_msgs/Odometry');
    // Fragments adding up to more than 64 MiB are refused.
    const piece = 'y'.repeat(33 * 1024 * 1024);
    c.send({ op: 'fragment', id: 'f2', data: piece, num: 0, total: 3 });
    c.send({ op: 'fragment', id: 'f2', data: piece, num: 1, total: 3 });
    const st2 = await c.next(m => m.op === 'status', 90000, 'a status for 66 MiB of fragments');
    assert.match(st2.msg, /fragments f2: .*larger than the limit/);
    r = await callService(c, '/rosapi/topics');
    // fragment_size out: the latched map in pieces of 10 000 characters.
    c.send({ op: 'subscribe', id: 'pieces', topic: '/map', fragment_size: 10000 });
    const first = await c.next(m => m.op === 'fragment', 5000, 'a fragment');
    const parts = [first];
    while (parts.length < first.total)
      parts.push(await c.next(m => m.op === 'fragment' && m.id === first.id, 5000, 'fragment ' + parts.length));
    parts.sort((p, q) => p.num - q.num);
    assert.ok(parts.every(p => p.data.length <= 10000));
    const whole = JSON.parse(parts.map(p => p.data).join(''));
    assert.strictEqual(whole.op, 'publish');
    assert.strictEqual(whole.msg.data.length, whole.msg.info.width * whole.msg.info.height);
    await s.stop();
  },
};

L.main(cases);
