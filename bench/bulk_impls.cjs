'use strict';
// The bulk benchmark's data and implementations (bench/run.cjs): every
// implementation reads flat Float64Arrays and writes a preallocated flat
// Float64Array (in its own layout: three.js and gl-matrix keep quaternions as
// x,y,z,w and gl-matrix matrices column-major; preparing those layouts is not
// timed), plus the streaming floor (bench/floor.cpp).
const fs = require('fs');
const path = require('path');
const { quat, mat3, vec3 } = require('gl-matrix');

const ROOT = path.join(__dirname, '..');

// A small seeded generator (mulberry32, two draws per double).
function rng(seed) {
  let s = seed >>> 0;
  const u32 = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (t ^ (t >>> 14)) >>> 0;
  };
  const uniform = () => ((u32() >>> 5) * 67108864 + (u32() >>> 6)) / 9007199254740992;
  const gauss = () => Math.sqrt(-2 * Math.log(1 - uniform())) * Math.cos(2 * Math.PI * uniform());
  return { uniform, gauss, u32 };
}

function makeData(n, rl) {
  const r = rng(20240601);
  const euler = new Float64Array(3 * n);
  for (let i = 0; i < euler.length; i++) euler[i] = (2 * r.uniform() - 1) * Math.PI;
  const randomQuats = () => {
    const q = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) {
      const a = [r.gauss(), r.gauss(), r.gauss(), r.gauss()];
      const s = Math.hypot(...a);
      for (let k = 0; k < 4; k++) q[4 * i + k] = a[k] / s;
    }
    return q;
  };
  const q0 = randomQuats();
  const q1 = randomQuats();
  const t = new Float64Array(n);
  for (let i = 0; i < n; i++) t[i] = r.uniform();
  const v = new Float64Array(3 * n);
  for (let i = 0; i < v.length; i++) v[i] = r.gauss();
  const m = rl.batch.matrixFromQuat(q0);
  // The peers' layouts.
  const xyzw = (q) => {
    const o = new Float64Array(q.length);
    for (let i = 0; i < q.length; i += 4) {
      o[i] = q[i + 1];
      o[i + 1] = q[i + 2];
      o[i + 2] = q[i + 3];
      o[i + 3] = q[i];
    }
    return o;
  };
  const colMajor = new Float64Array(9 * n);
  for (let i = 0; i < 9 * n; i += 9)
    for (let r0 = 0; r0 < 3; r0++) for (let c = 0; c < 3; c++) colMajor[i + 3 * c + r0] = m[i + 3 * r0 + c];
  const eulerDeg = euler.map((x) => (x * 180) / Math.PI);
  return { n, euler, eulerDeg, q0, q1, t, v, m, q0xyzw: xyzw(q0), q1xyzw: xyzw(q1), colMajor };
}

const OPS = [
  ['eulerToQuat', 'Euler XYZ → quaternion'],
  ['quatToMatrix', 'quaternion → matrix'],
  ['matrixToQuat', 'matrix → quaternion'],
  ['slerp', 'slerp'],
  ['rotateVectors', 'rotate vectors'],
];

const fromXyzw = (o) => {
  const q = new Float64Array(o.length);
  for (let i = 0; i < o.length; i += 4) {
    q[i] = o[i + 3];
    q[i + 1] = o[i];
    q[i + 2] = o[i + 1];
    q[i + 3] = o[i + 2];
  }
  return q;
};
const fromColMajor = (o) => {
  const m = new Float64Array(o.length);
  for (let i = 0; i < o.length; i += 9) for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m[i + 3 * r + c] = o[i + 3 * c + r];
  return m;
};

// RotLab batch, zero-copy: inputs and outputs are buffers in wasm memory.
function zeroCopy(rl, d) {
  const n = d.n;
  const buf = (src) => {
    const b = rl.batch.alloc(src.length);
    b.array.set(src);
    return b;
  };
  const B = { euler: buf(d.euler), q0: buf(d.q0), q1: buf(d.q1), t: buf(d.t), v: buf(d.v), m: buf(d.m) };
  const outQ = rl.batch.alloc(4 * n),
    outM = rl.batch.alloc(9 * n),
    outV = rl.batch.alloc(3 * n);
  return {
    name: 'RotLab batch, zero-copy',
    key: 'zeroCopy',
    n,
    ops: {
      eulerToQuat: () => rl.batch.quatFromEuler('XYZ', B.euler, outQ),
      quatToMatrix: () => rl.batch.matrixFromQuat(B.q0, outM),
      matrixToQuat: () => rl.batch.quatFromMatrix(B.m, outQ),
      slerp: () => rl.batch.slerp(B.q0, B.q1, B.t, outQ),
      rotateVectors: () => rl.batch.rotateVectors(B.q0, B.v, outV),
    },
    result: {
      eulerToQuat: () => outQ.array.slice(),
      quatToMatrix: () => outM.array.slice(),
      matrixToQuat: () => outQ.array.slice(),
      slerp: () => outQ.array.slice(),
      rotateVectors: () => outV.array.slice(),
    },
  };
}

// RotLab batch with plain Float64Arrays: one copy in, one copy out.
function copying(rl, d) {
  const n = d.n;
  const outQ = new Float64Array(4 * n),
    outM = new Float64Array(9 * n),
    outV = new Float64Array(3 * n);
  return {
    name: 'RotLab batch, Float64Array (copies)',
    key: 'copy',
    n,
    ops: {
      eulerToQuat: () => rl.batch.quatFromEuler('XYZ', d.euler, outQ),
      quatToMatrix: () => rl.batch.matrixFromQuat(d.q0, outM),
      matrixToQuat: () => rl.batch.quatFromMatrix(d.m, outQ),
      slerp: () => rl.batch.slerp(d.q0, d.q1, d.t, outQ),
      rotateVectors: () => rl.batch.rotateVectors(d.q0, d.v, outV),
    },
    result: { eulerToQuat: () => outQ, quatToMatrix: () => outM, matrixToQuat: () => outQ, slerp: () => outQ, rotateVectors: () => outV },
  };
}

// RotLab one call per item (the contract v1 functions; their argument
// shapes are built in the loop, as a caller with flat data would).
function perItem(rl, d, perItemN) {
  const n = d.n;
  const k = perItemN;
  const outQ = new Float64Array(4 * n),
    outM = new Float64Array(9 * n),
    outV = new Float64Array(3 * n);
  const E = d.euler,
    Q0 = d.q0,
    Q1 = d.q1,
    T = d.t,
    V = d.v,
    M = d.m;
  const putQ = (i, q) => {
    outQ[4 * i] = q.w;
    outQ[4 * i + 1] = q.x;
    outQ[4 * i + 2] = q.y;
    outQ[4 * i + 3] = q.z;
  };
  const getQ = (A, i) => ({ w: A[4 * i], x: A[4 * i + 1], y: A[4 * i + 2], z: A[4 * i + 3] });
  return {
    name: 'RotLab one call per item',
    key: 'perItem',
    n: k,
    ops: {
      eulerToQuat: () => {
        for (let i = 0; i < k; i++) putQ(i, rl.quatFromEuler('XYZ', [E[3 * i], E[3 * i + 1], E[3 * i + 2]]));
      },
      quatToMatrix: () => {
        for (let i = 0; i < k; i++) {
          const m = rl.matrixFromQuat(getQ(Q0, i));
          for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) outM[9 * i + 3 * r + c] = m[r][c];
        }
      },
      matrixToQuat: () => {
        for (let i = 0; i < k; i++) {
          const j = 9 * i;
          putQ(
            i,
            rl.quatFromMatrix([
              [M[j], M[j + 1], M[j + 2]],
              [M[j + 3], M[j + 4], M[j + 5]],
              [M[j + 6], M[j + 7], M[j + 8]],
            ]),
          );
        }
      },
      slerp: () => {
        for (let i = 0; i < k; i++) putQ(i, rl.slerp(getQ(Q0, i), getQ(Q1, i), T[i]));
      },
      rotateVectors: () => {
        for (let i = 0; i < k; i++) {
          const r = rl.rotateVector(getQ(Q0, i), [V[3 * i], V[3 * i + 1], V[3 * i + 2]]);
          outV[3 * i] = r[0];
          outV[3 * i + 1] = r[1];
          outV[3 * i + 2] = r[2];
        }
      },
    },
    result: {
      eulerToQuat: () => outQ.subarray(0, 4 * k),
      quatToMatrix: () => outM.subarray(0, 9 * k),
      matrixToQuat: () => outQ.subarray(0, 4 * k),
      slerp: () => outQ.subarray(0, 4 * k),
      rotateVectors: () => outV.subarray(0, 3 * k),
    },
  };
}

// three.js: Euler, Quaternion, Matrix4 and Vector3 objects reused across items.
function three(THREE, d) {
  const n = d.n;
  const outQ = new Float64Array(4 * n),
    outM = new Float64Array(9 * n),
    outV = new Float64Array(3 * n);
  const e = new THREE.Euler(),
    q = new THREE.Quaternion(),
    m4 = new THREE.Matrix4(),
    vv = new THREE.Vector3();
  const E = d.euler,
    Q0 = d.q0xyzw,
    Q1 = d.q1xyzw,
    T = d.t,
    V = d.v,
    M = d.m;
  return {
    name: 'three.js',
    key: 'three',
    n,
    ops: {
      eulerToQuat: () => {
        for (let i = 0; i < n; i++) {
          e.set(E[3 * i], E[3 * i + 1], E[3 * i + 2], 'XYZ');
          q.setFromEuler(e);
          outQ[4 * i] = q.x;
          outQ[4 * i + 1] = q.y;
          outQ[4 * i + 2] = q.z;
          outQ[4 * i + 3] = q.w;
        }
      },
      quatToMatrix: () => {
        const el = m4.elements;
        for (let i = 0; i < n; i++) {
          q.set(Q0[4 * i], Q0[4 * i + 1], Q0[4 * i + 2], Q0[4 * i + 3]);
          m4.makeRotationFromQuaternion(q);
          const j = 9 * i; // row-major out; elements are column-major
          outM[j] = el[0];
          outM[j + 1] = el[4];
          outM[j + 2] = el[8];
          outM[j + 3] = el[1];
          outM[j + 4] = el[5];
          outM[j + 5] = el[9];
          outM[j + 6] = el[2];
          outM[j + 7] = el[6];
          outM[j + 8] = el[10];
        }
      },
      matrixToQuat: () => {
        const el = m4.elements;
        for (let i = 0; i < n; i++) {
          const j = 9 * i;
          el[0] = M[j];
          el[4] = M[j + 1];
          el[8] = M[j + 2];
          el[1] = M[j + 3];
          el[5] = M[j + 4];
          el[9] = M[j + 5];
          el[2] = M[j + 6];
          el[6] = M[j + 7];
          el[10] = M[j + 8];
          q.setFromRotationMatrix(m4);
          outQ[4 * i] = q.x;
          outQ[4 * i + 1] = q.y;
          outQ[4 * i + 2] = q.z;
          outQ[4 * i + 3] = q.w;
        }
      },
      // Quaternion.slerpFlat works on flat arrays directly (faster here
      // than Quaternion.slerpQuaternions on objects).
      slerp: () => {
        for (let i = 0; i < n; i++) THREE.Quaternion.slerpFlat(outQ, 4 * i, Q0, 4 * i, Q1, 4 * i, T[i]);
      },
      rotateVectors: () => {
        for (let i = 0; i < n; i++) {
          q.set(Q0[4 * i], Q0[4 * i + 1], Q0[4 * i + 2], Q0[4 * i + 3]);
          vv.set(V[3 * i], V[3 * i + 1], V[3 * i + 2]).applyQuaternion(q);
          outV[3 * i] = vv.x;
          outV[3 * i + 1] = vv.y;
          outV[3 * i + 2] = vv.z;
        }
      },
    },
    result: {
      eulerToQuat: () => fromXyzw(outQ),
      quatToMatrix: () => outM,
      matrixToQuat: () => fromXyzw(outQ),
      slerp: () => fromXyzw(outQ),
      rotateVectors: () => outV,
    },
  };
}

// gl-matrix: its functions take small arrays; items are copied into
// reused Float64Array scratch arrays and the results copied out.
function glMatrix(d) {
  const n = d.n;
  const outQ = new Float64Array(4 * n),
    outM = new Float64Array(9 * n),
    outV = new Float64Array(3 * n);
  const qa = new Float64Array(4),
    qb = new Float64Array(4),
    qo = new Float64Array(4);
  const ma = new Float64Array(9),
    mo = new Float64Array(9),
    va = new Float64Array(3),
    vo = new Float64Array(3);
  const D = d.eulerDeg,
    Q0 = d.q0xyzw,
    Q1 = d.q1xyzw,
    T = d.t,
    V = d.v,
    C = d.colMajor;
  return {
    name: 'gl-matrix',
    key: 'glmatrix',
    n,
    ops: {
      // quat.fromEuler takes degrees; order 'xyz' is q = qx qy qz, our intrinsic XYZ.
      eulerToQuat: () => {
        for (let i = 0; i < n; i++) {
          quat.fromEuler(qo, D[3 * i], D[3 * i + 1], D[3 * i + 2], 'xyz');
          outQ.set(qo, 4 * i);
        }
      },
      quatToMatrix: () => {
        for (let i = 0; i < n; i++) {
          qa[0] = Q0[4 * i];
          qa[1] = Q0[4 * i + 1];
          qa[2] = Q0[4 * i + 2];
          qa[3] = Q0[4 * i + 3];
          mat3.fromQuat(mo, qa);
          for (let k = 0; k < 9; k++) outM[9 * i + k] = mo[k];
        }
      },
      matrixToQuat: () => {
        for (let i = 0; i < n; i++) {
          for (let k = 0; k < 9; k++) ma[k] = C[9 * i + k];
          quat.fromMat3(qo, ma);
          outQ[4 * i] = qo[0];
          outQ[4 * i + 1] = qo[1];
          outQ[4 * i + 2] = qo[2];
          outQ[4 * i + 3] = qo[3];
        }
      },
      slerp: () => {
        for (let i = 0; i < n; i++) {
          const j = 4 * i;
          qa[0] = Q0[j];
          qa[1] = Q0[j + 1];
          qa[2] = Q0[j + 2];
          qa[3] = Q0[j + 3];
          qb[0] = Q1[j];
          qb[1] = Q1[j + 1];
          qb[2] = Q1[j + 2];
          qb[3] = Q1[j + 3];
          quat.slerp(qo, qa, qb, T[i]);
          outQ[j] = qo[0];
          outQ[j + 1] = qo[1];
          outQ[j + 2] = qo[2];
          outQ[j + 3] = qo[3];
        }
      },
      rotateVectors: () => {
        for (let i = 0; i < n; i++) {
          qa[0] = Q0[4 * i];
          qa[1] = Q0[4 * i + 1];
          qa[2] = Q0[4 * i + 2];
          qa[3] = Q0[4 * i + 3];
          va[0] = V[3 * i];
          va[1] = V[3 * i + 1];
          va[2] = V[3 * i + 2];
          vec3.transformQuat(vo, va, qa);
          outV[3 * i] = vo[0];
          outV[3 * i + 1] = vo[1];
          outV[3 * i + 2] = vo[2];
        }
      },
    },
    result: {
      eulerToQuat: () => fromXyzw(outQ),
      quatToMatrix: () => fromColMajor(outM),
      matrixToQuat: () => fromXyzw(outQ),
      slerp: () => fromXyzw(outQ),
      rotateVectors: () => outV,
    },
  };
}

// The streaming floor (bench/floor.cpp): the same bytes in and out as each
// operation, in wasm SIMD, with no math. Its own module and memory; the
// arrays are laid out after the module's data, 64-byte aligned, and filled
// with the same inputs.
async function floor(d) {
  const n = d.n;
  const file = path.join(ROOT, 'build', 'bench', 'floor.wasm');
  const { instance } = await WebAssembly.instantiate(fs.readFileSync(file), {});
  const ex = instance.exports;
  if (ex._initialize) ex._initialize();
  const sizes = { euler: 3 * n, q0: 4 * n, q1: 4 * n, t: n, v: 3 * n, m: 9 * n, outQ: 4 * n, outM: 9 * n, outV: 3 * n };
  const at = {};
  let top = Math.ceil(ex.memory.buffer.byteLength / 64) * 64;
  for (const [k, len] of Object.entries(sizes)) {
    at[k] = top;
    top += Math.ceil((8 * len) / 64) * 64;
  }
  ex.memory.grow(Math.ceil((top - ex.memory.buffer.byteLength) / 65536));
  for (const k of ['euler', 'q0', 'q1', 't', 'v', 'm']) new Float64Array(ex.memory.buffer, at[k], sizes[k]).set(d[k]);
  return {
    name: 'wasm streaming floor (bench/floor.cpp)',
    key: 'floor',
    n,
    ops: {
      eulerToQuat: () => ex.eulerToQuat(at.euler, at.outQ, n),
      quatToMatrix: () => ex.quatToMatrix(at.q0, at.outM, n),
      matrixToQuat: () => ex.matrixToQuat(at.m, at.outQ, n),
      slerp: () => ex.slerp(at.q0, at.q1, at.t, at.outQ, n),
      rotateVectors: () => ex.rotateVectors(at.q0, at.v, at.outV, n),
    },
    result: null, // computes nothing to compare
  };
}

// Each implementation: {name, key, n (items per call), ops: {op: () => void},
// result: {op: () => Float64Array in RotLab's layout} or null}.
async function implementations(rl, THREE, d, perItemN) {
  return [zeroCopy(rl, d), copying(rl, d), perItem(rl, d, perItemN), three(THREE, d), glMatrix(d), await floor(d)];
}

module.exports = { OPS, rng, makeData, implementations };
