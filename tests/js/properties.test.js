'use strict';
// Properties of contract v1 checked with fast-check over random rotations,
// 10,000 runs each: round trips through every form, q and -q, the
// homomorphism matrixFromQuat(a b) = matrixFromQuat(a) matrixFromQuat(b),
// rotateVector = matrix times vector, slerp at constant angular speed, and
// nearestRotation.

const fc = require('fast-check');
const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, ALL_SEQS, isProper } = h;
const RUNS = { numRuns: 10000 };
const near = h.assertNear;
const nearUpToSign = h.assertQuatUpToSign;
const ok = h.assertTrue;

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// Mostly spread-out values, with fast-check's edge cases (0, -0, tiny,
// subnormal, +-1) and a few exact special values mixed in.
const spread = (lo, hi) =>
  fc.oneof(
    { weight: 6, arbitrary: fc.integer({ min: 0, max: 1 << 30 }).map((i) => lo + ((hi - lo) * i) / (1 << 30)) },
    { weight: 1, arbitrary: fc.double({ min: lo, max: hi, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, 1, -1, 0.5, -0.5, Math.SQRT1_2, -Math.SQRT1_2).filter((x) => x >= lo && x <= hi) },
  );
const vec3 = (lo, hi) => fc.tuple(spread(lo, hi), spread(lo, hi), spread(lo, hi));
const rawQuat = fc
  .tuple(spread(-1, 1), spread(-1, 1), spread(-1, 1), spread(-1, 1), fc.constantFrom(1, 1e-3, 0.25, 7, 1e3))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 0.1)
  .map(([w, x, y, z, s]) => h.qscale(h.Q(w, x, y, z), s));
const unitQuat = rawQuat.map(h.qunit);
const seqArb = fc.constantFrom(...ALL_SEQS);
const direction = vec3(-10, 10).filter((v) => h.norm(v) > 1e-3);

describe('round trips through every form', () => {
  test('quat -> matrix -> quat gives q up to sign, with w >= 0; the matrix is a rotation', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        const m = rl.matrixFromQuat(q);
        ok(h.orthogonalityError(m) < 1e-14, `orthogonality error ${h.orthogonalityError(m)}`);
        near(h.det(m), 1, 1e-14);
        const back = rl.quatFromMatrix(m);
        ok(back.w >= 0, `w = ${back.w} < 0`);
        nearUpToSign(back, h.qunit(q), 1e-14);
        near(rl.matrixFromQuat(back), m, 1e-14);
      }),
      RUNS,
    );
  });

  test('quat -> Euler (random sequence) -> quat, angles in their ranges', () => {
    fc.assert(
      fc.property(unitQuat, seqArb, (q, seq) => {
        const e = rl.eulerFromQuat(q, seq);
        ok(h.eulerInRanges(seq, e.angles), `Euler angles ${e.angles} out of range for ${seq}`);
        // Contract v1.2: locked or not, the angles reproduce the rotation (the
        // third angle is 0 only within 2^-50 of lock, where that costs an ulp).
        const tol = 1e-13;
        nearUpToSign(rl.quatFromEuler(seq, e.angles), q, tol);
        nearUpToSign(h.eulerQuat(seq, e.angles), q, tol);
      }),
      RUNS,
    );
  });

  test('matrix -> Euler (random sequence) -> matrix', () => {
    fc.assert(
      fc.property(unitQuat, seqArb, (q, seq) => {
        const m = h.quatMatrix(q);
        const e = rl.eulerFromMatrix(m, seq);
        ok(h.eulerInRanges(seq, e.angles), `Euler angles ${e.angles} out of range for ${seq}`);
        const tol = 1e-13; // contract v1.2: in the lock band too
        near(rl.matrixFromEuler(seq, e.angles), m, tol);
        near(h.eulerMatrix(seq, e.angles), m, tol);
      }),
      RUNS,
    );
  });

  test('Euler angles in range and away from lock come back unchanged', () => {
    const away = 0.05;
    const angles = fc.tuple(spread(-PI + 1e-9, PI - 1e-9), spread(0, 1), spread(-PI + 1e-9, PI - 1e-9));
    fc.assert(
      fc.property(seqArb, angles, (seq, [a, u, c]) => {
        const b = isProper(seq) ? away + u * (PI - 2 * away) : -PI / 2 + away + u * (PI - 2 * away);
        const fromMatrix = rl.eulerFromMatrix(rl.matrixFromEuler(seq, [a, b, c]), seq);
        ok(fromMatrix.gimbalLock === false, 'eulerFromMatrix reports gimbal lock away from it');
        near(fromMatrix.angles, [a, b, c], 1e-12);
        const fromQuat = rl.eulerFromQuat(rl.quatFromEuler(seq, [a, b, c]), seq);
        ok(fromQuat.gimbalLock === false, 'eulerFromQuat reports gimbal lock away from it');
        near(fromQuat.angles, [a, b, c], 1e-12);
      }),
      RUNS,
    );
  });

  test('quat and matrix -> axis-angle -> back; angle in [0, pi], unit axis', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        const u = h.qunit(q);
        const aq = rl.axisAngleFromQuat(q);
        ok(aq.angle >= 0, `angle ${aq.angle} < 0`);
        ok(aq.angle <= PI, `angle ${aq.angle} > pi`);
        near(h.norm(aq.axis), 1, 1e-15);
        nearUpToSign(rl.quatFromAxisAngle(aq.axis, aq.angle), u, 1e-14);
        const m = h.quatMatrix(u);
        const am = rl.axisAngleFromMatrix(m);
        ok(am.angle >= 0, `angle ${am.angle} < 0`);
        ok(am.angle <= PI, `angle ${am.angle} > pi`);
        near(h.norm(am.axis), 1, 1e-15);
        near(rl.matrixFromAxisAngle(am.axis, am.angle), m, 1e-14);
        near(am.angle, aq.angle, 1e-14);
      }),
      RUNS,
    );
  });

  test('axis-angle -> quat and matrix: w >= 0, the reference values', () => {
    fc.assert(
      fc.property(direction, spread(-10, 10), (axis, angle) => {
        const q = rl.quatFromAxisAngle(axis, angle);
        ok(q.w >= 0, `w = ${q.w} < 0`);
        nearUpToSign(q, h.qAxisAngle(axis, angle), 1e-14);
        near(rl.matrixFromAxisAngle(axis, angle), h.axisAngleMatrix(axis, angle), 1e-14);
      }),
      RUNS,
    );
  });

  test('quat and matrix -> rotation vector -> back; length <= pi', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        const u = h.qunit(q);
        const v = rl.rotvecFromQuat(q);
        ok(h.norm(v) <= PI + 1e-15, `rotation vector length ${h.norm(v)} > pi`);
        nearUpToSign(rl.quatFromRotvec(v), u, 1e-14);
        const m = h.quatMatrix(u);
        const vm = rl.rotvecFromMatrix(m);
        ok(h.norm(vm) <= PI + 1e-15, `rotation vector length ${h.norm(vm)} > pi`);
        near(rl.matrixFromRotvec(vm), m, 1e-14);
      }),
      RUNS,
    );
  });

  test('a rotation vector shorter than pi comes back unchanged', () => {
    const short = vec3(-PI, PI).filter((v) => h.norm(v) < PI - 1e-6);
    fc.assert(
      fc.property(short, (v) => {
        near(rl.rotvecFromQuat(rl.quatFromRotvec(v)), v, 1e-13);
        near(rl.rotvecFromMatrix(rl.matrixFromRotvec(v)), v, 1e-12);
      }),
      RUNS,
    );
  });

  test('quat -> matrix -> Euler -> quat -> axis-angle -> matrix -> rotvec -> quat is q', () => {
    fc.assert(
      fc.property(unitQuat, seqArb, (q, seq) => {
        const m = rl.matrixFromQuat(q);
        const e = rl.eulerFromMatrix(m, seq);
        const q2 = rl.quatFromEuler(seq, e.angles);
        const aa = rl.axisAngleFromQuat(q2);
        const m2 = rl.matrixFromAxisAngle(aa.axis, aa.angle);
        const v = rl.rotvecFromMatrix(m2);
        const q3 = rl.quatFromRotvec(v);
        nearUpToSign(q3, q, e.gimbalLock ? 3e-7 : 1e-13);
        ok(q3.w >= 0, `w = ${q3.w} < 0`);
      }),
      RUNS,
    );
  });
});

describe('algebra', () => {
  test('q and -q give one matrix', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        near(rl.matrixFromQuat(h.qneg(q)), rl.matrixFromQuat(q), 1e-15);
      }),
      RUNS,
    );
  });

  test('matrixFromQuat(a b) = matrixFromQuat(a) matrixFromQuat(b), for raw quaternions', () => {
    fc.assert(
      fc.property(rawQuat, rawQuat, (a, b) => {
        const ab = rl.quatMultiply(a, b);
        near(ab, h.qmul(a, b), 1e-14 * h.qnorm(a) * h.qnorm(b));
        near(rl.matrixFromQuat(ab), h.mul(rl.matrixFromQuat(a), rl.matrixFromQuat(b)), 1e-14);
      }),
      RUNS,
    );
  });

  test('rotateVector(q, v) = matrixFromQuat(q) v', () => {
    fc.assert(
      fc.property(rawQuat, vec3(-100, 100), (q, v) => {
        const scale = Math.max(1, h.norm(v));
        near(rl.rotateVector(q, v), h.mulv(rl.matrixFromQuat(q), v), 1e-14 * scale);
        near(rl.rotateVector(q, v), h.qrotate(h.qunit(q), v), 1e-14 * scale);
      }),
      RUNS,
    );
  });

  test('quatInverse(q) = q*/|q|^2 and q q^-1 = 1', () => {
    fc.assert(
      fc.property(rawQuat, (q) => {
        const inv = rl.quatInverse(q);
        const n2 = h.qdot(q, q);
        near(inv, h.qscale(h.qconj(q), 1 / n2), 1e-14 / Math.sqrt(n2));
        near(rl.quatMultiply(q, inv), h.Q(1, 0, 0, 0), 1e-14);
      }),
      RUNS,
    );
  });
});

describe('interpolation', () => {
  // The rotation from q0 to q1 on the shorter arc, as (half angle, unit axis).
  function relative(q0, q1) {
    const b = h.qdot(q0, q1) < 0 ? h.qneg(q1) : q1;
    const r = h.qmul(h.qconj(q0), b);
    const s = h.norm(h.qvec(r));
    return { b, half: Math.atan2(s, r.w), axis: s === 0 ? [1, 0, 0] : h.vscale(h.qvec(r), 1 / s) };
  }
  // Pairs whose shorter arc is well defined (q0 . q1 is not ~0).
  const pair = fc.tuple(unitQuat, unitQuat).filter(([a, b]) => Math.abs(h.qdot(a, b)) > 1e-6);

  test('slerp moves at constant angular speed along the shorter arc', () => {
    fc.assert(
      fc.property(pair, spread(0, 1), ([q0, q1], t) => {
        const { half, axis } = relative(q0, q1);
        const s = rl.slerp(q0, q1, t);
        near(h.qnorm(s), 1, 1e-15);
        near(h.quatAngleBetween(q0, s), 2 * half * t, 1e-13);
        near(h.quatAngleBetween(s, q1), 2 * half * (1 - t), 1e-13);
        const step = h.Q(Math.cos(t * half), ...h.vscale(axis, Math.sin(t * half)));
        near(s, h.qmul(q0, step), 1e-13);
      }),
      RUNS,
    );
  });

  test('slerp is exact at both ends and matches interpolate(slerp)', () => {
    fc.assert(
      fc.property(pair, spread(-1, 2), ([q0, q1], t) => {
        const { b } = relative(q0, q1);
        near(rl.slerp(q0, q1, 0), q0, 1e-15);
        near(rl.slerp(q0, q1, 1), b, 1e-15);
        const viaInterpolate = rl.interpolate('slerp', q0, q1, t);
        near(viaInterpolate.matrix, h.quatMatrix(rl.slerp(q0, q1, t)), 1e-13);
        near(viaInterpolate.matrix, rl.interpolate('rotvec-offset', q0, q1, t).matrix, 1e-12);
      }),
      RUNS,
    );
  });
});

describe('nearestRotation', () => {
  const matrix = fc.tuple(vec3(-2, 2), vec3(-2, 2), vec3(-2, 2)).map((rows) => rows.map((r) => [...r]));

  test('is a rotation, idempotent, and no nearby rotation is closer', () => {
    fc.assert(
      fc.property(matrix, direction, (m, axis) => {
        const n = rl.nearestRotation(m);
        ok(h.orthogonalityError(n) < 1e-13, `orthogonality error ${h.orthogonalityError(n)}`);
        near(h.det(n), 1, 1e-13);
        ok(rl.checkMatrix(n).isRotation === true, 'checkMatrix says the nearest rotation is not a rotation');
        near(rl.nearestRotation(n), n, 1e-13);
        const dist = h.frobenius(h.mdiff(m, n));
        for (const t of [1e-3, -1e-3]) {
          const other = h.mul(n, h.axisAngleMatrix(axis, t));
          ok(h.frobenius(h.mdiff(m, other)) >= dist - 1e-12, `a rotation nearby is closer: ${h.frobenius(h.mdiff(m, other))} < ${dist}`);
        }
      }),
      RUNS,
    );
  });

  test('of a rotation is that rotation', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = h.quatMatrix(q);
        near(rl.nearestRotation(m), m, 1e-14);
      }),
      RUNS,
    );
  });
});
