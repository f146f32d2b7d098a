'use strict';
// Reference math for the Jest suites, written independently of the core:
// elementary rotations, products, Hamilton quaternions, Rodrigues' formula.
// The suites compare the API (contract v1, shared/api.md) against these.

const PI = Math.PI;
const DEG = PI / 180;

const TAIT_BRYAN = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
const PROPER_EULER = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const AXIS_SEQS = [...TAIT_BRYAN, ...PROPER_EULER];
const ALL_SEQS = [...AXIS_SEQS, ...AXIS_SEQS.map((s) => s.toLowerCase())];

const isProper = (seq) => seq[0].toUpperCase() === seq[2].toUpperCase();
const isIntrinsic = (seq) => seq === seq.toUpperCase();

// ---- matrices (row-major, m[i][j] = row i, column j) ----

const I3 = () => [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

function Rx(a) {
  const c = Math.cos(a),
    s = Math.sin(a);
  return [
    [1, 0, 0],
    [0, c, -s],
    [0, s, c],
  ];
}
function Ry(a) {
  const c = Math.cos(a),
    s = Math.sin(a);
  return [
    [c, 0, s],
    [0, 1, 0],
    [-s, 0, c],
  ];
}
function Rz(a) {
  const c = Math.cos(a),
    s = Math.sin(a);
  return [
    [c, -s, 0],
    [s, c, 0],
    [0, 0, 1],
  ];
}
const R_OF = { X: Rx, Y: Ry, Z: Rz };
const elementary = (letter, a) => R_OF[letter.toUpperCase()](a);

function mul(A, B) {
  return A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
}
const mulAll = (...ms) => ms.reduce((acc, m) => mul(acc, m));
const mulv = (A, v) => A.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
const transpose = (A) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => A[j][i]));
const madd = (A, B) => A.map((row, i) => row.map((x, j) => x + B[i][j]));
const mscale = (A, s) => A.map((row) => row.map((x) => x * s));
const column = (A, j) => [A[0][j], A[1][j], A[2][j]];
function det(A) {
  return (
    A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
    A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
    A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0])
  );
}
function frobenius(A) {
  let s = 0;
  for (const row of A) for (const x of row) s += x * x;
  return Math.sqrt(s);
}
const mdiff = (A, B) => A.map((row, i) => row.map((x, j) => x - B[i][j]));
// ||m^T m - I||_F, the contract's orthogonality error.
const orthogonalityError = (m) => frobenius(mdiff(mul(transpose(m), m), I3()));
const diag = (a, b, c) => [
  [a, 0, 0],
  [0, b, 0],
  [0, 0, c],
];

// Intrinsic 'ABC' [a, b, c] = R_A(a) R_B(b) R_C(c); extrinsic 'abc' [a, b, c]
// = R_C(c) R_B(b) R_A(a) (contract, "Types and conventions").
function eulerMatrix(seq, [a, b, c]) {
  const [A, B, C] = seq.split('');
  if (isIntrinsic(seq)) return mulAll(elementary(A, a), elementary(B, b), elementary(C, c));
  return mulAll(elementary(C, c), elementary(B, b), elementary(A, a));
}

// ---- vectors ----

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (v) => Math.hypot(v[0], v[1], v[2]);
const vscale = (v, s) => v.map((x) => x * s);
const unit = (v) => vscale(v, 1 / norm(v));

// Rodrigues: R = I + sin(t) K + (1 - cos t) K^2, with 1 - cos t written as
// 2 sin^2(t/2) so that tiny angles keep their digits.
function axisAngleMatrix(axis, angle) {
  const [x, y, z] = unit(axis);
  const s = Math.sin(angle);
  const h = 2 * Math.sin(angle / 2) ** 2;
  return [
    [1 - h * (y * y + z * z), -s * z + h * x * y, s * y + h * x * z],
    [s * z + h * x * y, 1 - h * (x * x + z * z), -s * x + h * y * z],
    [-s * y + h * x * z, s * x + h * y * z, 1 - h * (x * x + y * y)],
  ];
}
function rotvecMatrix(v) {
  const t = norm(v);
  return t === 0 ? I3() : axisAngleMatrix(v, t);
}
// Half turn about n: 2 n n^T - I.
function halfTurnMatrix(n) {
  const u = unit(n);
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => 2 * u[i] * u[j] - (i === j ? 1 : 0)));
}

// ---- quaternions {w, x, y, z}, Hamilton product ----

const Q = (w, x, y, z) => ({ w, x, y, z });
const qmul = (a, b) =>
  Q(
    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  );
const qconj = (q) => Q(q.w, -q.x, -q.y, -q.z);
const qneg = (q) => Q(-q.w, -q.x, -q.y, -q.z);
const qscale = (q, s) => Q(q.w * s, q.x * s, q.y * s, q.z * s);
const qdot = (a, b) => a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
const qnorm = (q) => Math.hypot(q.w, q.x, q.y, q.z);
const qunit = (q) => qscale(q, 1 / qnorm(q));
const qvec = (q) => [q.x, q.y, q.z];
const canonical = (q) => (q.w < 0 ? qneg(q) : q);
function qAxisAngle(axis, angle) {
  const [x, y, z] = unit(axis);
  const s = Math.sin(angle / 2);
  return Q(Math.cos(angle / 2), s * x, s * y, s * z);
}
const Q_AXIS = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
function eulerQuat(seq, [a, b, c]) {
  const [A, B, C] = seq.toUpperCase().split('');
  const qa = qAxisAngle(Q_AXIS[A], a),
    qb = qAxisAngle(Q_AXIS[B], b),
    qc = qAxisAngle(Q_AXIS[C], c);
  return isIntrinsic(seq) ? qmul(qmul(qa, qb), qc) : qmul(qmul(qc, qb), qa);
}
// p' = q p q* for a unit q.
function qrotate(q, v) {
  const p = qmul(qmul(q, Q(0, v[0], v[1], v[2])), qconj(q));
  return [p.x, p.y, p.z];
}
// The matrix whose column j is q e_j q* (for unit q).
function quatMatrix(q) {
  const u = qunit(q);
  const cols = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ].map((e) => qrotate(u, e));
  return transpose(cols);
}
// Angle between two rotations given as quaternions, in [0, pi].
function quatAngleBetween(a, b) {
  const r = qmul(qconj(qunit(a)), qunit(b));
  return 2 * Math.atan2(norm(qvec(r)), Math.abs(r.w));
}
// ---- comparison ----

// Largest absolute difference between two numbers, nested arrays, or
// objects with the same keys; Infinity when the shapes differ.
function maxDiff(a, b) {
  if (typeof a === 'number' && typeof b === 'number') {
    if (Number.isNaN(a) || Number.isNaN(b)) return Infinity;
    return Math.abs(a - b);
  }
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) return Infinity;
    return a.reduce((m, x, i) => Math.max(m, maxDiff(x, b[i])), 0);
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    const keys = Object.keys(b);
    return keys.reduce((m, k) => Math.max(m, k in a ? maxDiff(a[k], b[k]) : Infinity), 0);
  }
  return Infinity;
}

const fmt = (v) => JSON.stringify(v, (k, x) => (typeof x === 'number' && !Number.isFinite(x) ? String(x) : x));

expect.extend({
  // expect(got).toBeNear(want, tol): every entry within tol.
  toBeNear(received, expected, tol) {
    const d = maxDiff(received, expected);
    const pass = d <= tol;
    return {
      pass,
      message: () => `expected ${fmt(received)}\n${pass ? 'not ' : ''}to be within ${tol} of ${fmt(expected)}\n(largest difference ${d})`,
    };
  },
  // expect(gotQuat).toBeQuatUpToSign(want, tol): q or -q, within tol.
  toBeQuatUpToSign(received, expected, tol) {
    const d = Math.min(maxDiff(received, expected), maxDiff(received, qneg(expected)));
    const pass = d <= tol;
    return {
      pass,
      message: () =>
        `expected ${fmt(received)}\n${pass ? 'not ' : ''}to be within ${tol} of \u00b1${fmt(expected)}\n(largest difference ${d})`,
    };
  },
});

// Fast assertions for property tests (jest's expect costs too much per call
// at 10,000 runs): they throw an Error that shows the values.
function assertNear(received, expected, tol, what = 'value') {
  const d = maxDiff(received, expected);
  if (!(d <= tol)) throw new Error(`${what}: got ${fmt(received)}, want ${fmt(expected)} within ${tol} (difference ${d})`);
}
function assertQuatUpToSign(received, expected, tol, what = 'quaternion') {
  const d = Math.min(maxDiff(received, expected), maxDiff(received, qneg(expected)));
  if (!(d <= tol)) throw new Error(`${what}: got ${fmt(received)}, want \u00b1${fmt(expected)} within ${tol} (difference ${d})`);
}
function assertTrue(cond, what) {
  if (!cond) throw new Error(what);
}
function eulerInRanges(seq, [a, b, c]) {
  const outer = (x) => x > -PI && x <= PI;
  const middle = isProper(seq) ? b >= 0 && b <= PI : b >= -PI / 2 && b <= PI / 2;
  return outer(a) && outer(c) && middle;
}

// Euler ranges (contract): first and third in (-pi, pi]; second in
// [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
function expectEulerRanges(seq, angles) {
  const [a, b, c] = angles;
  for (const x of [a, c]) {
    expect(x).toBeGreaterThan(-PI);
    expect(x).toBeLessThanOrEqual(PI);
  }
  if (isProper(seq)) {
    expect(b).toBeGreaterThanOrEqual(0);
    expect(b).toBeLessThanOrEqual(PI);
  } else {
    expect(b).toBeGreaterThanOrEqual(-PI / 2);
    expect(b).toBeLessThanOrEqual(PI / 2);
  }
}

module.exports = {
  PI,
  DEG,
  ALL_SEQS,
  isProper,
  isIntrinsic,
  I3,
  Rx,
  Ry,
  Rz,
  elementary,
  mul,
  mulAll,
  mulv,
  transpose,
  madd,
  mscale,
  mdiff,
  column,
  det,
  frobenius,
  orthogonalityError,
  diag,
  eulerMatrix,
  dot,
  cross,
  norm,
  vscale,
  unit,
  axisAngleMatrix,
  rotvecMatrix,
  halfTurnMatrix,
  Q,
  qmul,
  qconj,
  qneg,
  qscale,
  qdot,
  qnorm,
  qunit,
  qvec,
  canonical,
  qAxisAngle,
  eulerQuat,
  qrotate,
  quatMatrix,
  quatAngleBetween,
  maxDiff,
  expectEulerRanges,
  assertNear,
  assertQuatUpToSign,
  assertTrue,
  eulerInRanges,
};
