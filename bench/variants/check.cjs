'use strict';
// Checks that a build's batch functions give bit for bit what its own
// single-item functions give (the SIMD loops of bench/variants/simd promise
// that), on random inputs and on awkward ones (non-unit quaternions, angles
// near pi/2 and pi, large angles, q0 = q1, t outside [0, 1], ...), and that
// bad items still throw naming their index. With a second build BASE, also
// that DIR's batch results are bit for bit BASE's (a kernel change that
// must not change any result).
// Usage: node bench/variants/check.cjs DIR [BASE]
const fs = require('fs');
const path = require('path');
const { makeApi } = require('../../js/api.cjs');

const load = async (dir) =>
  makeApi(await require(path.join(dir, 'rotlab_core.js'))({ wasmBinary: fs.readFileSync(path.join(dir, 'rotlab_core.wasm')) }));

// The batch results of rl on the inputs, all in one array.
function allBatch(rl, seqs, E, Q0, Q1, T, V, M) {
  const parts = seqs.map((seq) => rl.batch.quatFromEuler(seq, E));
  parts.push(
    rl.batch.matrixFromQuat(Q0),
    rl.batch.quatFromMatrix(M),
    rl.batch.slerp(Q0, Q1, T),
    rl.batch.slerp(Q0, Q1, 0.3),
    rl.batch.rotateVectors(Q0, V),
  );
  return parts.flatMap((p) => Array.from(p));
}

async function main() {
  const dir = path.resolve(process.argv[2]);
  const rl = await load(dir);
  let s = 7;
  const rnd = () => (s = (s * 16807) % 2147483647) / 2147483647;
  const n = 20001;
  const pick = (xs) => xs[Math.floor(rnd() * xs.length)];
  const angle = () =>
    pick([
      () => (2 * rnd() - 1) * Math.PI,
      () => Math.PI,
      () => -Math.PI,
      () => Math.PI / 2 + (rnd() - 0.5) * 1e-3,
      () => (rnd() - 0.5) * 1e-9,
      () => 0,
      () => -0,
      () => (rnd() - 0.5) * 1e4,
      () => 1e300,
      () => Math.PI * 1.5,
    ])();
  const quat = () => {
    const q = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
    const h = Math.hypot(...q);
    const k = pick([1, 1, 1, 1, 2, 1e-200, 1e200, 1 + 1e-15]);
    return q.map((x) => (x / h) * k);
  };
  const E = new Float64Array(3 * n).map(angle);
  const Q0 = new Float64Array(4 * n),
    Q1 = new Float64Array(4 * n),
    T = new Float64Array(n),
    V = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const a = quat();
    Q0.set(a, 4 * i);
    const r = rnd();
    const b = r < 0.1 ? a : r < 0.2 ? a.map((x) => -x) : r < 0.3 ? a.map((x) => x + (rnd() - 0.5) * 1e-9) : quat();
    Q1.set(b, 4 * i);
    T[i] = pick([rnd(), 0, 1, -0.5, 1.5, rnd()]);
    V.set([rnd() - 0.5, rnd() - 0.5, (rnd() - 0.5) * 1e10], 3 * i);
  }
  const seqs = ['XYZ', 'zyx', 'ZXZ', 'yxy', 'YZX'];
  let bad = 0,
    total = 0;
  const same = (op, i, a, b) => {
    total++;
    for (let k = 0; k < a.length; k++)
      if (!Object.is(a[k], b[k])) {
        if (bad++ < 10) console.log(`${op} item ${i}: batch ${Array.from(a)} vs single ${Array.from(b)}`);
        return;
      }
  };
  const q = (A, i) => ({ w: A[4 * i], x: A[4 * i + 1], y: A[4 * i + 2], z: A[4 * i + 3] });
  const fq = (o) => [o.w, o.x, o.y, o.z];
  for (const seq of seqs) {
    const out = rl.batch.quatFromEuler(seq, E);
    for (let i = 0; i < n; i++)
      same(`quatFromEuler ${seq}`, i, out.subarray(4 * i, 4 * i + 4), fq(rl.quatFromEuler(seq, Array.from(E.subarray(3 * i, 3 * i + 3)))));
  }
  const M = rl.batch.matrixFromQuat(Q0);
  for (let i = 0; i < n; i++) same('matrixFromQuat', i, M.subarray(9 * i, 9 * i + 9), rl.matrixFromQuat(q(Q0, i)).flat());
  // Some matrices a little off orthogonal (still accepted: ||m^T m - I|| <= 1e-6).
  for (let i = 0; i < 9 * n; i++) if (rnd() < 0.02) M[i] += (rnd() - 0.5) * 1e-7;
  const QM = rl.batch.quatFromMatrix(M);
  for (let i = 0; i < n; i++) {
    const m = Array.from(M.subarray(9 * i, 9 * i + 9));
    same('quatFromMatrix', i, QM.subarray(4 * i, 4 * i + 4), fq(rl.quatFromMatrix([m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)])));
  }
  const S = rl.batch.slerp(Q0, Q1, T);
  for (let i = 0; i < n; i++) same('slerp', i, S.subarray(4 * i, 4 * i + 4), fq(rl.slerp(q(Q0, i), q(Q1, i), T[i])));
  const S1 = rl.batch.slerp(Q0, Q1, 0.3);
  for (let i = 0; i < n; i++) same('slerp t=0.3', i, S1.subarray(4 * i, 4 * i + 4), fq(rl.slerp(q(Q0, i), q(Q1, i), 0.3)));
  const R = rl.batch.rotateVectors(Q0, V);
  for (let i = 0; i < n; i++)
    same('rotateVectors', i, R.subarray(3 * i, 3 * i + 3), rl.rotateVector(q(Q0, i), Array.from(V.subarray(3 * i, 3 * i + 3))));
  // Errors name the first bad item, also inside a SIMD pair.
  const errs = [];
  const expectThrow = (f, re) => {
    try {
      f();
      errs.push(`no error (${re})`);
    } catch (e) {
      if (!re.test(e.message)) errs.push(`${e.message} !~ ${re}`);
    }
  };
  const E2 = E.slice(0, 30);
  E2[3 * 7 + 1] = NaN;
  expectThrow(() => rl.batch.quatFromEuler('XYZ', E2), /item 7 /);
  const Q2 = Q0.slice(0, 40);
  Q2.fill(0, 4 * 5, 4 * 6);
  expectThrow(() => rl.batch.matrixFromQuat(Q2), /item 5 is the zero/);
  expectThrow(() => rl.batch.rotateVectors(Q2, V.slice(0, 30)), /item 5 is the zero/);
  expectThrow(() => rl.batch.slerp(Q0.slice(0, 40), Q2, 0.5), /q1s item 5 is the zero/);
  const M2 = M.slice(0, 90);
  M2[9 * 3 + 4] *= -1;
  expectThrow(() => rl.batch.quatFromMatrix(M2), /item 3 is not a rotation/);
  M2[9 * 3 + 4] = NaN;
  expectThrow(() => rl.batch.quatFromMatrix(M2), /item 3 has a value/);
  const T2 = T.slice(0, 10);
  T2[3] = Infinity;
  expectThrow(() => rl.batch.slerp(Q0.slice(0, 40), Q1.slice(0, 40), T2), /t item 3 /);
  const V2 = V.slice(0, 30);
  V2[3 * 6 + 2] = NaN;
  expectThrow(() => rl.batch.rotateVectors(Q0.slice(0, 40), V2), /vectors item 6 /);
  if (process.argv[3]) {
    const base = path.resolve(process.argv[3]);
    const a = allBatch(rl, seqs, E, Q0, Q1, T, V, M),
      b = allBatch(await load(base), seqs, E, Q0, Q1, T, V, M);
    const diff = a.reduce((k, x, i) => k + (Object.is(x, b[i]) ? 0 : 1), 0);
    console.log(
      `${path.relative(process.cwd(), dir)} vs ${path.relative(process.cwd(), base)}: ${a.length - diff} of ${a.length} numbers bit-identical`,
    );
    if (diff) errs.push(`${diff} numbers differ from ${base}`);
  }
  console.log(
    `${path.relative(process.cwd(), dir)}: ${total - bad} of ${total} batch items bit-identical to the single-item functions; error checks: ${errs.length ? errs.join('; ') : 'all right'}`,
  );
  process.exitCode = bad || errs.length ? 1 : 0;
}
main();
