// Helpers for the rosbridge tests: start and stop augmap-cli, connect roslibjs and raw
// websocket clients, wait for messages. Everything on 127.0.0.1, free ports picked by the
// server (port 0), temporary folders of their own.
'use strict';

const assert = require('assert');
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

let ROSLIB, WebSocket;
try {
  ROSLIB = require('roslib');
  WebSocket = require('ws');
} catch (e) {
  console.error('roslib / ws are not installed in tests/rosbridge/node_modules: run ' +
                'scripts/install-deps.sh (npm ci --prefix tests/rosbridge)');
  process.exit(1);
}

const CLI = process.env.AUGMAP_CLI;
if (!CLI) {
  console.error('AUGMAP_CLI (the augmap-cli to test) is not set');
  process.exit(1);
}

const children = new Set();
// Scratch folders go when the test passes; a failed test keeps them and names them.
const tempDirs = new Set();
process.on('exit', (code) => {
  for (const c of children) c.kill('SIGKILL');
  for (const d of tempDirs) {
    if (code === 0) fs.rmSync(d, { recursive: true, force: true });
    else console.error('kept for inspection: ' + d);
  }
});

function tempDir(name) {
  const d = fs.mkdtempSync(path.join(os.tmpdir(), 'augmap-rosbridge-' + name + '-'));
  tempDirs.add(d);
  return d;
}

// Starts `augmap-cli run ARGS`; resolves with {proc, port, url, stderr()} once it listens
// (when `listen`) or at once. waitFor(regex) resolves when stderr matches.
function startCli(args, { listen = true } = {}) {
  const proc = spawn(CLI, ['run', ...args], { stdio: ['ignore', 'ignore', 'pipe'] });
  children.add(proc);
  let err = '';
  const waiters = [];
  proc.stderr.on('data', d => {
    err += d.toString();
    for (const w of waiters.slice()) {
      if (w.re.test(err)) { waiters.splice(waiters.indexOf(w), 1); w.resolve(); }
    }
  });
  const exited = new Promise(resolve => proc.on('exit', (code, signal) => {
    children.delete(proc);
    for (const w of waiters) w.reject(new Error('augmap-cli exited (' + code + ', ' + signal + ') before ' + w.re + '\n' + err));
    resolve({ code, signal });
  }));
  const handle = {
    proc, exited,
    stderr: () => err,
    waitFor(re, ms = 60000) {
      if (re.test(err)) return Promise.resolve();
      return withTimeout(new Promise((resolve, reject) => waiters.push({ re, resolve, reject })), ms,
                         'augmap-cli stderr to match ' + re + '; it says:\n' + err);
    },
    async stop() {
      if (proc.exitCode === null && proc.signalCode === null) proc.kill('SIGTERM');
      return exited;
    },
  };
  if (!listen) return Promise.resolve(handle);
  return handle.waitFor(/rosbridge: serving ws:\/\/[^\s]+/).then(() => {
    const m = /rosbridge: serving (ws:\/\/[^\s]+):(\d+)/.exec(err);
    handle.url = m[1] + ':' + m[2];
    handle.port = Number(m[2]);
    return handle;
  });
}

function withTimeout(promise, ms, what) {
  let timer;
  return Promise.race([
    promise.finally(() => clearTimeout(timer)),
    new Promise((_, reject) => { timer = setTimeout(() => reject(new Error('timed out waiting for ' + what)), ms); }),
  ]);
}

function connectRos(url) {
  const ros = new ROSLIB.Ros({ url });
  return withTimeout(new Promise((resolve, reject) => {
    ros.on('connection', () => resolve(ros));
    ros.on('error', e => reject(new Error('roslib could not connect: ' + (e.message || e))));
  }), 10000, 'roslib to connect to ' + url);
}

// A raw websocket client that keeps every message: {ws, messages, next(pred, ms)}.
function connectRaw(url) {
  const ws = new WebSocket(url);
  ws.binaryType = 'nodebuffer';
  const client = { ws, messages: [], waiters: [] };
  ws.on('message', (data, isBinary) => {
    const m = isBinary ? { binary: data } : JSON.parse(data.toString());
    client.messages.push(m);
    for (const w of client.waiters.slice())
      if (w.pred(m)) { client.waiters.splice(client.waiters.indexOf(w), 1); w.resolve(m); }
  });
  client.send = obj => ws.send(typeof obj === 'string' || Buffer.isBuffer(obj) ? obj : JSON.stringify(obj));
  client.next = (pred, ms = 10000, what = 'a message') => {
    const found = client.messages.find(pred);
    if (found) { client.messages.splice(client.messages.indexOf(found), 1); return Promise.resolve(found); }
    return withTimeout(new Promise(resolve => client.waiters.push({ pred, resolve: m => {
      client.messages.splice(client.messages.indexOf(m), 1); resolve(m); } })), ms, what);
  };
  return withTimeout(new Promise((resolve, reject) => {
    ws.on('open', () => resolve(client));
    ws.on('error', reject);
  }), 10000, 'a websocket to ' + url);
}

// The next message on a roslib topic (subscribes, then unsubscribes that callback).
function nextMessage(topic, ms = 10000, pred = () => true) {
  return withTimeout(new Promise(resolve => {
    const cb = m => { if (pred(m)) { topic.unsubscribe(cb); resolve(m); } };
    topic.subscribe(cb);
  }), ms, 'a message on ' + topic.name);
}

const sleep = ms => new Promise(r => setTimeout(r, ms));

// Runs the named case of `cases` (process.argv[2]) and exits 0 / 1.
function main(cases) {
  const name = process.argv[2];
  if (!cases[name]) {
    console.error('usage: node ' + path.basename(process.argv[1]) + ' ' + Object.keys(cases).join('|'));
    process.exit(2);
  }
  const t0 = Date.now();
  cases[name]().then(() => {
    console.log('PASS ' + name + ' (' + ((Date.now() - t0) / 1000).toFixed(1) + ' s)');
    process.exit(0);
  }, e => {
    console.error('FAIL ' + name + ': ' + (e && e.stack || e));
    process.exit(1);
  });
}

// World position of the centre of cell (x, y) of a nav_msgs/OccupancyGrid.
function cellCentre(msg, x, y) {
  const r = msg.info.resolution, o = msg.info.origin.position;
  return [o.x + (x + 0.5) * r, o.y + (y + 0.5) * r];
}
// Value at a world point (undefined outside).
function valueAt(msg, wx, wy) {
  const r = msg.info.resolution, o = msg.info.origin.position;
  const x = Math.floor((wx - o.x) / r), y = Math.floor((wy - o.y) / r);
  if (x < 0 || y < 0 || x >= msg.info.width || y >= msg.info.height) return undefined;
  return msg.data[y * msg.info.width + x];
}

module.exports = { ROSLIB, WebSocket, assert, startCli, connectRos, connectRaw, nextMessage,
                   sleep, main, tempDir, withTimeout, cellCentre, valueAt, CLI };
