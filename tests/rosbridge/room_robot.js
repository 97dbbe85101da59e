// A robot driving through a 10 m x 8 m room with a pillar: ray-cast scans and exact odometry,
// as a CARMEN log (writeLog) or as ROS 2 style rosbridge messages (ros2Frames). Shared by the
// rosbridge client tests (augmap-cli and the app).
'use strict';

const fs = require('fs');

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

// The rosbridge publish frames of poses [from, to) in ROS 2 style (sec / nanosec, no seq): a
// /tf_static laser mount, then per pose /odom at t and t + 0.1 around the scan at t + 0.05 (the
// scan waits for its odometry, then interpolates) and the /scan with one NaN (null) range.
function ros2Frames(poses, from, to) {
  const stamp = t => ({ sec: Math.floor(t), nanosec: Math.round((t - Math.floor(t)) * 1e9) });
  const header = (t, frame) => ({ stamp: stamp(t), frame_id: frame });
  const out = [];
  const pub = (topic, msg) => out.push(JSON.stringify({ op: 'publish', topic, msg }));
  pub('/tf_static', { transforms: [{ header: header(0, 'base_link'), child_frame_id: 'laser',
    transform: { translation: { x: 0.1, y: 0, z: 0.2 }, rotation: { x: 0, y: 0, z: 0, w: 1 } } }] });
  for (let i = from; i < to; ++i) {
    const p = poses[i], t = 2000 + i * 0.1;
    for (const [q, tq] of [[p, t], [poses[Math.min(i + 1, poses.length - 1)], t + 0.1]])
      pub('/odom', { header: header(tq, 'odom'), child_frame_id: 'base_link',
        pose: { pose: { position: { x: q[0], y: q[1], z: 0 },
                        orientation: { x: 0, y: 0, z: Math.sin(q[2] / 2), w: Math.cos(q[2] / 2) } },
                covariance: new Array(36).fill(0) },
        twist: { twist: { linear: { x: 0.3, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0.1 } },
                 covariance: new Array(36).fill(0) } });
    const r = scanRanges([p[0] + 0.1 * Math.cos(p[2]), p[1] + 0.1 * Math.sin(p[2]), p[2]]);
    r[5] = null;  // NaN in ROS 2's JSON: no return
    pub('/scan', { header: header(t + 0.05, 'laser'), angle_min: -Math.PI / 2, angle_max: Math.PI / 2,
      angle_increment: Math.PI / 180, time_increment: 0, scan_time: 0.1, range_min: 0.1,
      range_max: 30, ranges: r, intensities: [] });
  }
  return out;
}

module.exports = { castRay, path2, scanRanges, writeLog, ros2Frames };
