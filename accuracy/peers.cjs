'use strict';
// The JavaScript side of the accuracy report: RotLab (the wasm module, through
// the contract v1 functions), three.js and gl-matrix, on the cases
// accuracy/report.py writes.
// Usage: [ROTLAB_MODULE=DIR] node accuracy/peers.cjs CASES OUT
//
// A case line is "id op seq x1 x2 ..." in RotLab's conventions (quaternions
// w,x,y,z, matrices row-major); each result line is "id lib y1 y2 ..." in the
// same conventions. An op or sequence a library has no function for gets no
// line (N/A in the report); a call that throws gets "id lib ERR message".
// Only layouts are converted here (exactly). gl-matrix's quat.fromEuler takes
// degrees: it gets x * 180 / Math.PI and report.py evaluates the reference at
// exactly that many degrees.
const fs = require('fs');
const path = require('path');
const { quat, mat3, mat4, vec3 } = require('gl-matrix');
const { loadRotLab } = require(path.join(__dirname, '..'));

const TB = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

const rows = (a) => [
  [a[0], a[1], a[2]],
  [a[3], a[4], a[5]],
  [a[6], a[7], a[8]],
];
const flat = (m) => [...m[0], ...m[1], ...m[2]];
const Q = (a, o = 0) => ({ w: a[o], x: a[o + 1], y: a[o + 2], z: a[o + 3] });
const fromQ = (q) => [q.w, q.x, q.y, q.z];

function rotlab(rl, op, seq, x) {
  switch (op) {
    case 'quatFromEuler':
      return fromQ(rl.quatFromEuler(seq, x));
    case 'matrixFromEuler':
      return flat(rl.matrixFromEuler(seq, x));
    case 'eulerFromQuat':
      return rl.eulerFromQuat(Q(x), seq).angles;
    case 'eulerFromMatrix':
      return rl.eulerFromMatrix(rows(x), seq).angles;
    case 'matrixFromQuat':
      return flat(rl.matrixFromQuat(Q(x)));
    case 'quatFromMatrix':
      return fromQ(rl.quatFromMatrix(rows(x)));
    case 'quatFromAxisAngle':
      return fromQ(rl.quatFromAxisAngle(x.slice(0, 3), x[3]));
    case 'matrixFromAxisAngle':
      return flat(rl.matrixFromAxisAngle(x.slice(0, 3), x[3]));
    case 'axisAngleFromQuat': {
      const r = rl.axisAngleFromQuat(Q(x));
      return [...r.axis, r.angle];
    }
    case 'axisAngleFromMatrix': {
      const r = rl.axisAngleFromMatrix(rows(x));
      return [...r.axis, r.angle];
    }
    case 'quatFromRotvec':
      return fromQ(rl.quatFromRotvec(x));
    case 'matrixFromRotvec':
      return flat(rl.matrixFromRotvec(x));
    case 'rotvecFromQuat':
      return rl.rotvecFromQuat(Q(x));
    case 'rotvecFromMatrix':
      return rl.rotvecFromMatrix(rows(x));
    case 'slerp':
      return fromQ(rl.slerp(Q(x), Q(x, 4), x[8]));
    case 'rotateVector':
      return rl.rotateVector(Q(x), x.slice(4, 7));
    default:
      return null;
  }
}

// three.js and gl-matrix name the angle about each axis (x, y, z) whatever
// the order; ours come in the sequence's order. byAxis: sequence order -> (x,
// y, z); bySeq: back.
const byAxis = (seq, a) => {
  const r = [0, 0, 0];
  for (let i = 0; i < 3; i++) r['XYZ'.indexOf(seq[i])] = a[i];
  return r;
};
const bySeq = (seq, xyz) => [0, 1, 2].map((i) => xyz['XYZ'.indexOf(seq[i])]);

// three.js: Euler orders are intrinsic Tait-Bryan ('XYZ' is Rx Ry Rz).
let T;
const tQ = (a, o = 0) => T.q.set(a[o + 1], a[o + 2], a[o + 3], a[o]);
const tFromQ = (q) => [q.w, q.x, q.y, q.z];
const tM = (a) => T.m.set(a[0], a[1], a[2], 0, a[3], a[4], a[5], 0, a[6], a[7], a[8], 0, 0, 0, 0, 1);
const tFromM = (m) => {
  const e = m.elements; // column-major 4x4
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
};
function three(op, seq, x) {
  const tb = TB.includes(seq);
  switch (op) {
    case 'quatFromEuler':
      return tb ? tFromQ(T.q.setFromEuler(T.e.set(...byAxis(seq, x), seq))) : null;
    case 'matrixFromEuler':
      return tb ? tFromM(T.m.makeRotationFromEuler(T.e.set(...byAxis(seq, x), seq))) : null;
    case 'eulerFromQuat':
      return tb ? (T.e.setFromQuaternion(tQ(x), seq), bySeq(seq, [T.e.x, T.e.y, T.e.z])) : null;
    case 'eulerFromMatrix':
      return tb ? (T.e.setFromRotationMatrix(tM(x), seq), bySeq(seq, [T.e.x, T.e.y, T.e.z])) : null;
    case 'matrixFromQuat':
      return tFromM(T.m.makeRotationFromQuaternion(tQ(x)));
    case 'quatFromMatrix':
      return tFromQ(T.q.setFromRotationMatrix(tM(x)));
    case 'quatFromAxisAngle':
      return tFromQ(T.q.setFromAxisAngle(T.v.set(x[0], x[1], x[2]), x[3]));
    case 'matrixFromAxisAngle':
      return tFromM(T.m.makeRotationAxis(T.v.set(x[0], x[1], x[2]), x[3]));
    case 'slerp': {
      const a = new THREE.Quaternion(x[1], x[2], x[3], x[0]);
      const b = new THREE.Quaternion(x[5], x[6], x[7], x[4]);
      return tFromQ(T.q.slerpQuaternions(a, b, x[8]));
    }
    case 'rotateVector': {
      const v = T.v.set(x[4], x[5], x[6]).applyQuaternion(tQ(x));
      return [v.x, v.y, v.z];
    }
    default:
      return null;
  }
}

// gl-matrix: quaternions x,y,z,w; mat3 column-major; fromEuler in degrees
// with order 'xyz' = qx qy qz (our intrinsic XYZ; likewise the other five).
const gQ = (a, o = 0) => new Float64Array([a[o + 1], a[o + 2], a[o + 3], a[o]]);
const gFromQ = (q) => [q[3], q[0], q[1], q[2]];
const gM = (a) => new Float64Array([a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]]);
const gFromM3 = (m) => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
const gFromM4 = (m) => [m[0], m[4], m[8], m[1], m[5], m[9], m[2], m[6], m[10]];
const deg = (r) => (r * 180) / Math.PI;
function glmatrix(op, seq, x) {
  const q = new Float64Array(4);
  switch (op) {
    case 'quatFromEuler':
      return TB.includes(seq) ? gFromQ(quat.fromEuler(q, ...byAxis(seq, x).map(deg), seq.toLowerCase())) : null;
    case 'matrixFromQuat':
      return gFromM3(mat3.fromQuat(new Float64Array(9), gQ(x)));
    case 'quatFromMatrix':
      return gFromQ(quat.fromMat3(q, gM(x)));
    case 'quatFromAxisAngle':
      return gFromQ(quat.setAxisAngle(q, new Float64Array(x.slice(0, 3)), x[3]));
    case 'matrixFromAxisAngle':
      return gFromM4(mat4.fromRotation(new Float64Array(16), x[3], new Float64Array(x.slice(0, 3))));
    case 'axisAngleFromQuat': {
      const axis = new Float64Array(3);
      const angle = quat.getAxisAngle(axis, gQ(x));
      return [...axis, angle];
    }
    case 'slerp':
      return gFromQ(quat.slerp(q, gQ(x), gQ(x, 4), x[8]));
    case 'rotateVector':
      return [...vec3.transformQuat(new Float64Array(3), new Float64Array(x.slice(4, 7)), gQ(x))];
    default:
      return null;
  }
}

// The batch functions (contract v1.1) for the ops they cover: [result, numbers per item].
const F = (xs, from, to) => Float64Array.from(xs.flatMap((x) => x.slice(from, to)));
const BATCH = {
  quatFromEuler: (rl, seq, xs) => [rl.batch.quatFromEuler(seq, F(xs, 0, 3)), 4],
  eulerFromQuat: (rl, seq, xs) => [rl.batch.eulerFromQuat(F(xs, 0, 4), seq), 3],
  matrixFromQuat: (rl, seq, xs) => [rl.batch.matrixFromQuat(F(xs, 0, 4)), 9],
  quatFromMatrix: (rl, seq, xs) => [rl.batch.quatFromMatrix(F(xs, 0, 9)), 4],
  slerp: (rl, seq, xs) => [rl.batch.slerp(F(xs, 0, 4), F(xs, 4, 8), F(xs, 8, 9)), 4],
  rotateVector: (rl, seq, xs) => [rl.batch.rotateVectors(F(xs, 0, 4), F(xs, 4, 7)), 3],
};

let THREE;

async function main() {
  const [casesFile, outFile] = process.argv.slice(2);
  // (require('three') works too, but prints a deprecation warning.)
  THREE = await import('three');
  T = { q: new THREE.Quaternion(), e: new THREE.Euler(), m: new THREE.Matrix4(), v: new THREE.Vector3() };
  // ROTLAB_MODULE=DIR: another build of the module (DIR/rotlab_core.{js,wasm}).
  let rl;
  if (process.env.ROTLAB_MODULE) {
    const dir = path.resolve(process.env.ROTLAB_MODULE);
    const create = require(path.join(dir, 'rotlab_core.js'));
    rl = require(path.join(__dirname, '..', 'js', 'api.cjs')).makeApi(
      await create({ wasmBinary: fs.readFileSync(path.join(dir, 'rotlab_core.wasm')) }),
    );
  } else {
    rl = await loadRotLab();
  }
  const out = [];
  const put = (id, lib, f) => {
    let y;
    try {
      y = f();
    } catch (e) {
      out.push(`${id} ${lib} ERR ${String(e.message).replace(/\s+/g, ' ')}`);
      return;
    }
    if (y) out.push(`${id} ${lib} ${Array.from(y, (v) => String(v)).join(' ')}`);
  };
  for (const line of fs.readFileSync(casesFile, 'utf8').split('\n')) {
    if (!line) continue;
    const [id, op, seq, ...rest] = line.split(' ');
    const x = rest.map(Number);
    put(id, 'rotlab', () => rotlab(rl, op, seq, x));
    put(id, 'three', () => three(op, seq, x));
    put(id, 'glmatrix', () => glmatrix(op, seq, x));
  }
  // rl.batch on the same cases, one call per (op, sequence): report.py checks
  // that it gives exactly what the single-item functions give.
  const groups = new Map();
  for (const line of fs.readFileSync(casesFile, 'utf8').split('\n')) {
    if (!line) continue;
    const [id, op, seq, ...rest] = line.split(' ');
    if (!BATCH[op]) continue;
    const key = `${op} ${seq}`;
    if (!groups.has(key)) groups.set(key, { op, seq, ids: [], xs: [] });
    groups.get(key).ids.push(id);
    groups.get(key).xs.push(rest.map(Number));
  }
  for (const { op, seq, ids, xs } of groups.values()) {
    let y, per;
    try {
      [y, per] = BATCH[op](rl, seq, xs);
    } catch (e) {
      for (const id of ids) out.push(`${id} rotlab-batch ERR ${String(e.message).replace(/\s+/g, ' ')}`);
      continue;
    }
    ids.forEach((id, k) => out.push(`${id} rotlab-batch ${Array.from(y.subarray(per * k, per * k + per), String).join(' ')}`));
  }
  fs.writeFileSync(outFile, out.join('\n') + '\n');
}

main().catch((e) => {
  console.error(e.stack || String(e));
  process.exit(1);
});
