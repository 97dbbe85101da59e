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

const { path2, ros2Frames, writeLog } = require('./room_robot');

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
    const poses = path2(120);
    const play = (c, from, to) => { for (const f of ros2Frames(poses, from, to)) c.ws.send(f); };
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
