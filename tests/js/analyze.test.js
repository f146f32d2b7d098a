'use strict';
// Contract v1.2, "Analysis" and "Contract v1.2: structured messages":
// analyze(input, {seq, digits}) for every input form, options.seq and
// options.digits, and every warning code in the situations the contract
// names. Warnings are exactly {code, params, message}: params carry the
// numbers of the sentence (thresholds from the core's constants), message is
// the catalogue's English for them (js/messages).
//
// Tests whose names carry [v1.2 euler] follow the gimbal-lock rule of v1.2
// (the third angle is 0 only within 2^-50 rad of lock; inside the 1e-7 band
// the angles reproduce the rotation to working precision). They fail until
// the eulerFromMatrix/eulerFromQuat change of the euler branch is merged.

const { loadRotLab } = require('../..');
const { render } = require('../../js/messages/index.cjs');
const h = require('./helpers');

const { PI, DEG, Q, I3, ALL_SEQS } = h;
const TIGHT = 1e-14;
const LOCK_BAND = 1e-7; // the contract's gimbal-lock band (euler.hpp kGimbalLockTolerance)
const SPLIT_FREE = 2 ** -50; // within this of lock the third angle is 0 (contract v1.2)
const NEAR_MARGIN = 2 * DEG; // NEAR_GIMBAL_LOCK
const AXIS_TOLERANCE = 1e-7;
const ROTATION_TOLERANCE = 1e-6;
const UNIT_TOLERANCE = 1e-9;
// The params of each warning code, as contract v1.2 lists them (at least)
// and as wire/codes/analysis.cjs defines them (exactly).
const PARAMS = {
  GIMBAL_LOCK: ['seq', 'distance', 'tolerance', 'second', 'angles', 'other', 'sum', 'exact'],
  NEAR_GIMBAL_LOCK: ['seq', 'distance', 'margin', 'second', 'singular'],
  AXIS_UNDEFINED: ['angle', 'tolerance'],
  AXIS_SIGN_AMBIGUOUS: ['angle', 'tolerance'],
  NOT_ORTHOGONAL: ['error', 'tolerance'],
  ROUNDED_ROTATION: ['error', 'digits', 'tolerance'],
  REFLECTION: ['determinant'],
  NOT_UNIT: ['norm', 'tolerance'],
};
const CODES = Object.keys(PARAMS);

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const codes = (result) => result.warnings.map((w) => w.code);
const warning = (result, code) => result.warnings.find((w) => w.code === code);

// Every representation of the rotation with unit quaternion q, by the
// contract's conventions (w >= 0, angle in [0, pi]).
function expectRepresents(result, q, seq = 'XYZ', tol = 1e-13) {
  const c = h.canonical(h.qunit(q));
  const R = h.quatMatrix(c);
  expect(result.matrix).toBeNear(R, tol);
  expect(result.quat.w).toBeGreaterThanOrEqual(0);
  expect(result.quat).toBeNear(c, tol);
  expect(result.euler.seq).toBe(seq);
  h.expectEulerRanges(seq, result.euler.angles);
  expect(h.eulerMatrix(seq, result.euler.angles)).toBeNear(R, tol);
  const { axis, angle } = result.axisAngle;
  expect(angle).toBeGreaterThanOrEqual(0);
  expect(angle).toBeLessThanOrEqual(PI);
  expect(h.norm(axis)).toBeNear(1, tol);
  expect(h.axisAngleMatrix(axis, angle)).toBeNear(R, tol);
  expect(h.rotvecMatrix(result.rotvec)).toBeNear(R, tol);
  expect(h.norm(result.rotvec)).toBeNear(angle, tol);
  expect(h.norm(result.rotvec)).toBeLessThanOrEqual(PI + 1e-15);
}

// Contract v1.2: {code, params, message}, params a plain object with the
// code's params (finite numbers, booleans, a sequence name, Vec3s), message
// the English rendering, never NaN or Infinity.
function expectWellFormedWarnings(result) {
  expect(Array.isArray(result.warnings)).toBe(true);
  for (const w of result.warnings) {
    expect(Object.keys(w).sort()).toEqual(['code', 'message', 'params']);
    expect(CODES).toContain(w.code);
    expect(Object.getPrototypeOf(w.params)).toBe(Object.prototype);
    expect(Object.keys(w.params).sort()).toEqual([...PARAMS[w.code]].sort());
    for (const [name, v] of Object.entries(w.params)) {
      if (typeof v === 'number') expect([name, Number.isFinite(v)]).toEqual([name, true]);
      else if (Array.isArray(v)) expect(v.every(Number.isFinite)).toBe(true);
      else if (name === 'seq') expect(ALL_SEQS).toContain(v);
      else expect(typeof v).toBe('boolean');
    }
    expect(typeof w.message).toBe('string');
    expect(w.message.length).toBeGreaterThan(20);
    expect(w.message).toBe(render(w.code, w.params, 'en'));
    expect(w.message).not.toMatch(/NaN|Infinity|\{\w+(\|[\w:.]+)?\}/);
  }
}

// One rotation, given in every form: intrinsic ZXY [0.3, -0.5, 1.2].
const E = { seq: 'ZXY', angles: [0.3, -0.5, 1.2] };
const QE = h.canonical(h.eulerQuat(E.seq, E.angles));
const ANGLE = 2 * Math.atan2(h.norm(h.qvec(QE)), QE.w);
const AXIS = h.unit(h.qvec(QE));
const FORMS = [
  ['matrix', { matrix: h.eulerMatrix(E.seq, E.angles) }],
  ['quat', { quat: QE }],
  ['quat with w < 0', { quat: h.qneg(QE) }],
  ['euler', { euler: E }],
  ['euler, extrinsic', { euler: { seq: 'yxz', angles: [1.2, -0.5, 0.3] } }],
  ['axisAngle', { axisAngle: { axis: h.vscale(AXIS, 3), angle: ANGLE } }],
  ['axisAngle, negated', { axisAngle: { axis: h.vscale(AXIS, -1), angle: -ANGLE } }],
  ['rotvec', { rotvec: h.vscale(AXIS, ANGLE) }],
];

describe('every input form gives every representation of the same rotation', () => {
  test.each(FORMS)('%s', (name, input) => {
    const r = rl.analyze(input);
    expect(Object.keys(r).sort()).toEqual(['axisAngle', 'euler', 'matrix', 'quat', 'rotvec', 'warnings']);
    expect(Object.keys(r.euler).sort()).toEqual(['angles', 'gimbalLock', 'seq']);
    expectRepresents(r, QE);
    expect(r.euler.gimbalLock).toBe(false);
    expect(r.axisAngle.angle).toBeNear(ANGLE, TIGHT);
    expect(r.axisAngle.axis).toBeNear(AXIS, 1e-13);
    expect(r.rotvec).toBeNear(h.vscale(AXIS, ANGLE), 1e-13);
    expect(r.warnings).toEqual([]);
  });

  test('the forms agree with each other', () => {
    const results = FORMS.map(([, input]) => rl.analyze(input));
    for (const r of results.slice(1)) {
      expect(r.matrix).toBeNear(results[0].matrix, 1e-13);
      expect(r.quat).toBeNear(results[0].quat, 1e-13);
      expect(r.euler.angles).toBeNear(results[0].euler.angles, 1e-13);
    }
  });

  test('digits changes nothing for a rotation given exactly', () => {
    for (const [, input] of FORMS) for (const digits of [1, 3, 6, 17]) expect(rl.analyze(input, { digits })).toEqual(rl.analyze(input));
  });
});

describe('options.seq', () => {
  test("defaults to 'XYZ'", () => {
    expect(rl.analyze({ quat: QE }).euler.seq).toBe('XYZ');
    expect(rl.analyze({ quat: QE }, {}).euler.seq).toBe('XYZ');
    expect(rl.analyze({ quat: QE }).euler.angles).toBeNear(rl.analyze({ quat: QE }, { seq: 'XYZ' }).euler.angles, 0);
  });

  test.each(ALL_SEQS)('reports the Euler angles of %s', (seq) => {
    const r = rl.analyze({ quat: QE }, { seq });
    expectRepresents(r, QE, seq);
  });

  test('the Euler input is converted to the reported sequence', () => {
    const r = rl.analyze({ euler: E }, { seq: E.seq });
    expect(r.euler.angles).toBeNear(E.angles, 1e-13);
    const other = rl.analyze({ euler: E }, { seq: 'zyz' });
    expectRepresents(other, QE, 'zyz');
  });
});

// δ of an Euler input: the distance of its second angle from the singular
// value, exactly (PI/2 and PI are below π/2 and π by these amounts).
const HALF_PI_LOW = 6.123233995736766e-17;
const PI_LOW = 1.2246467991473532e-16;
function lockDistance(seq, b) {
  if (!h.isProper(seq)) return PI / 2 - Math.abs(b) + HALF_PI_LOW;
  return b < PI / 2 ? Math.abs(b) : PI - b + PI_LOW;
}

describe('warnings', () => {
  test('a generic rotation has none', () => {
    expect(rl.analyze({ quat: QE }).warnings).toEqual([]);
  });

  describe('GIMBAL_LOCK and NEAR_GIMBAL_LOCK, for the reported sequence (contract v1.2)', () => {
    const lockCase = (seq, angles) => rl.analyze({ euler: { seq, angles } }, { seq });
    // A proper-Euler triple at pi is also a half turn (AXIS_SIGN_AMBIGUOUS).
    const lockCodes = (r) => codes(r).filter((c) => c.includes('GIMBAL'));

    // At the singular value to working precision (δ <= 2^-50): the split is
    // not unique, the third angle is 0 (v1 and v1.2 agree here).
    const EXACT_LOCK = [
      ['XYZ', [0.3, PI / 2, 0.2]],
      ['XYZ', [0.3, -PI / 2, 0.2]],
      ['zyx', [0.3, PI / 2, 0.2]],
      ['ZYZ', [0.3, 0, 0.2]],
      ['ZYZ', [0.3, PI, 0.2]],
      ['xzx', [0.3, 1e-17, 0.2]],
      ['XYZ', [0.3, PI / 2 - 2 ** -52, 0.2]], // δ ≈ 2.8e-16, a factor 4 below 2^-50
      ['YXY', [-2.5, PI - 2 ** -52, 1]],
    ];
    test.each(EXACT_LOCK)('%s %j is at exact lock: GIMBAL_LOCK {exact: true}, third angle 0, the rotation reproduced', (seq, angles) => {
      const r = lockCase(seq, angles);
      expectWellFormedWarnings(r);
      expect(lockCodes(r)).toEqual(['GIMBAL_LOCK']);
      expect(r.euler.gimbalLock).toBe(true);
      expect(r.euler.angles[2] === 0).toBe(true);
      h.expectEulerRanges(seq, r.euler.angles);
      expect(h.eulerMatrix(seq, r.euler.angles)).toBeNear(h.eulerMatrix(seq, angles), 1e-15);
      const p = warning(r, 'GIMBAL_LOCK').params;
      expect(p.exact).toBe(true);
      expect(p.distance).toBeGreaterThanOrEqual(0);
      expect(p.distance).toBeLessThanOrEqual(SPLIT_FREE);
      // The message says the split is not unique.
      expect(warning(r, 'GIMBAL_LOCK').message).toMatch(/not unique/);
    });

    // Inside the band but not at lock: unique but ill-conditioned; v1.2
    // returns the split that reproduces the rotation.
    const IN_BAND = [
      ['XYZ', [0.3, PI / 2 - 5e-8, 0.2]],
      ['XYZ', [0.3, -PI / 2 + 1e-10, 0.2]],
      ['zyx', [0.3, PI / 2 - 1e-9, 0.2]],
      ['xzx', [0.3, 5e-8, 0.2]],
      ['xzx', [0.3, PI - 5e-8, 0.2]],
      ['ZYZ', [0.3, 1e-12, 0.2]],
      ['XYZ', [0.3, PI / 2 - 0.99e-7, 0.2]],
      ['XYZ', [0.3, PI / 2 - 2 ** -48, 0.2]], // δ ≈ 3.6e-15, a factor 4 above 2^-50
    ];
    test.each(IN_BAND)('%s %j is inside the band: GIMBAL_LOCK {exact: false} with its params; no NEAR_GIMBAL_LOCK', (seq, angles) => {
      const r = lockCase(seq, angles);
      expectWellFormedWarnings(r);
      expect(lockCodes(r)).toEqual(['GIMBAL_LOCK']);
      expect(r.euler.gimbalLock).toBe(true);
      const w = warning(r, 'GIMBAL_LOCK');
      expect(w.params.exact).toBe(false);
      expect(w.params.distance).toBeGreaterThan(SPLIT_FREE);
      expect(w.params.distance).toBeLessThanOrEqual(LOCK_BAND);
      expect(w.message).toMatch(/ill-conditioned/);
      expect(w.message).not.toMatch(/third angle to 0/);
      // Even the v1 rule reproduces the rotation to about δ.
      expect(h.eulerMatrix(seq, r.euler.angles)).toBeNear(h.eulerMatrix(seq, angles), 2 * lockDistance(seq, angles[1]) + 1e-15);
    });

    test.each(IN_BAND)(
      '[v1.2 euler] %s %j inside the band: the angles reproduce the rotation to 1e-12, the third angle is not 0',
      (seq, angles) => {
        const r = lockCase(seq, angles);
        expect(h.eulerMatrix(seq, r.euler.angles)).toBeNear(h.eulerMatrix(seq, angles), 1e-12);
        expect(r.euler.angles[2]).not.toBe(0);
        h.expectEulerRanges(seq, r.euler.angles);
        // The angles shown are the ones in params, and the only split that reproduces the rotation.
        const p = warning(r, 'GIMBAL_LOCK').params;
        expect(p.angles).toEqual(r.euler.angles);
        if (lockDistance(seq, angles[1]) >= 1e-8) expect(r.euler.angles).toBeNear(angles, 1e-6);
      },
    );

    test.each(IN_BAND)("[v1.2 euler] %s %j inside the band: distance is δ, the rotation's own distance from lock", (seq, angles) => {
      const p = warning(lockCase(seq, angles), 'GIMBAL_LOCK').params;
      const delta = lockDistance(seq, angles[1]);
      expect(Math.abs(p.distance - delta)).toBeLessThanOrEqual(1e-6 * delta + 4e-16);
    });

    test.each([...EXACT_LOCK, ...IN_BAND])('%s %j: GIMBAL_LOCK params are the reported ones', (seq, angles) => {
      const r = lockCase(seq, angles);
      const p = warning(r, 'GIMBAL_LOCK').params;
      expect(p.seq).toBe(seq);
      expect(p.seq).toBe(r.euler.seq);
      expect(p.tolerance).toBe(LOCK_BAND);
      expect(p.second).toBe(r.euler.angles[1]);
      expect(p.angles).toEqual(r.euler.angles);
      expect(p.exact).toBe(p.distance <= SPLIT_FREE);
      // other: another triple of the same rotation (almost, inside the band),
      // differing from angles by a shift of the first and third angle that
      // keeps their sum (or difference), as params.sum says.
      const [a, b, c] = p.angles;
      const [oa, ob, oc] = p.other;
      expect(ob).toBe(b);
      const combine = (x, z) => (p.sum ? x + z : x - z);
      expect(combine(oa, oc)).toBeCloseTo(combine(a, c), 12);
      expect(Math.abs(oa - a)).toBeGreaterThan(0.1);
      expect(h.eulerMatrix(seq, p.other)).toBeNear(h.eulerMatrix(seq, p.angles), 2 * p.distance + 1e-14);
      // The other combination does change the rotation: sum is the right one.
      const wrong = [oa, b, 2 * c - oc];
      expect(h.maxDiff(h.eulerMatrix(seq, wrong), h.eulerMatrix(seq, p.angles))).toBeGreaterThan(0.1);
    });

    test('at exact lock the sum (or difference) is the one the rotation fixes: XYZ +90° sum, XYZ -90° difference', () => {
      expect(warning(lockCase('XYZ', [0.3, PI / 2, 0.2]), 'GIMBAL_LOCK').params.sum).toBe(true);
      expect(warning(lockCase('XYZ', [0.3, -PI / 2, 0.2]), 'GIMBAL_LOCK').params.sum).toBe(false);
      expect(warning(lockCase('ZYZ', [0.3, 0, 0.2]), 'GIMBAL_LOCK').params.sum).toBe(true);
      expect(warning(lockCase('ZYZ', [0.3, PI, 0.2]), 'GIMBAL_LOCK').params.sum).toBe(false);
      // And the first angle then carries it all.
      expect(lockCase('XYZ', [0.3, PI / 2, 0.2]).euler.angles[0]).toBeCloseTo(0.5, 15);
      expect(lockCase('XYZ', [0.3, -PI / 2, 0.2]).euler.angles[0]).toBeCloseTo(0.1, 15);
    });

    test.each([
      ['XYZ', [0.3, PI / 2 - 1e-6, 0.2]],
      ['XYZ', [0.3, PI / 2 - 1 * DEG, 0.2]],
      ['XYZ', [0.3, -PI / 2 + 1.9 * DEG, 0.2]],
      ['zyx', [0.3, PI / 2 - 1.5 * DEG, 0.2]],
      ['ZYZ', [0.3, 1 * DEG, 0.2]],
      ['ZYZ', [0.3, PI - 1.9 * DEG, 0.2]],
      ['xzx', [0.3, 1e-6, 0.2]],
      ['XYZ', [0.3, PI / 2 - 1.99 * DEG, 0.2]],
      ['ZYZ', [0.3, 1.99 * DEG, 0.2]],
      ['XYZ', [0.3, PI / 2 - 1.01e-7, 0.2]],
    ])('%s %j is within 2deg: NEAR_GIMBAL_LOCK only, with {seq, distance, margin, second, singular}', (seq, angles) => {
      const r = lockCase(seq, angles);
      expectWellFormedWarnings(r);
      expect(lockCodes(r)).toEqual(['NEAR_GIMBAL_LOCK']);
      expect(r.euler.gimbalLock).toBe(false);
      const p = warning(r, 'NEAR_GIMBAL_LOCK').params;
      expect(p.seq).toBe(seq);
      expect(p.margin).toBe(NEAR_MARGIN);
      expect(p.second).toBe(r.euler.angles[1]);
      const b = angles[1];
      const singular = h.isProper(seq) ? (b < PI / 2 ? 0 : PI) : Math.sign(b) * (PI / 2);
      expect(p.singular).toBe(singular);
      expect(p.distance).toBeGreaterThan(LOCK_BAND);
      expect(p.distance).toBeLessThanOrEqual(NEAR_MARGIN);
      expect(p.distance).toBeNear(Math.abs(p.second - p.singular), 1e-15);
      expect(p.distance).toBeNear(lockDistance(seq, b), 1e-12);
    });

    test.each([
      ['XYZ', [0.3, PI / 2 - 2.1 * DEG, 0.2]],
      ['XYZ', [0.3, PI / 2 - 2.01 * DEG, 0.2]],
      ['ZYZ', [0.3, 2.01 * DEG, 0.2]],
      ['XYZ', [0.3, 0.5, 0.2]],
      ['ZYZ', [0.3, 2.1 * DEG, 0.2]],
      ['ZYZ', [0.3, PI - 3 * DEG, 0.2]],
    ])('%s %j is farther than 2deg: neither', (seq, angles) => {
      const r = lockCase(seq, angles);
      expect(codes(r)).not.toContain('NEAR_GIMBAL_LOCK');
      expect(codes(r)).not.toContain('GIMBAL_LOCK');
    });

    test('the lock depends on the reported sequence, not on the input', () => {
      const quarterY = { matrix: h.Ry(PI / 2) };
      const xyz = rl.analyze(quarterY, { seq: 'XYZ' });
      expect(codes(xyz)).toContain('GIMBAL_LOCK');
      expect(warning(xyz, 'GIMBAL_LOCK').params.seq).toBe('XYZ');
      const zxz = rl.analyze(quarterY, { seq: 'ZXZ' });
      expect(codes(zxz)).not.toContain('GIMBAL_LOCK');
      expect(codes(zxz)).not.toContain('NEAR_GIMBAL_LOCK');
      expect(zxz.euler.gimbalLock).toBe(false);
      const zxy = rl.analyze({ euler: { seq: 'ZXY', angles: [0.3, PI / 2, 0.2] } }, { seq: 'yxz' });
      expect(codes(zxy)).toContain('GIMBAL_LOCK');
      expect(warning(zxy, 'GIMBAL_LOCK').params.seq).toBe('yxz');
    });

    test('every sequence at exact lock: GIMBAL_LOCK names it, third angle 0, rotation reproduced', () => {
      for (const seq of ALL_SEQS) {
        for (const b of h.isProper(seq) ? [0, PI] : [PI / 2, -PI / 2]) {
          const angles = [0.7, b, -0.4];
          const r = lockCase(seq, angles);
          expectWellFormedWarnings(r);
          const p = warning(r, 'GIMBAL_LOCK').params;
          expect([seq, b, p.seq, p.exact, r.euler.angles[2] === 0]).toEqual([seq, b, seq, true, true]);
          expect(h.eulerMatrix(seq, r.euler.angles)).toBeNear(h.eulerMatrix(seq, angles), 1e-15);
        }
      }
    });
  });

  describe('AXIS_UNDEFINED (angle <= 1e-7)', () => {
    test.each([
      ['the identity matrix', { matrix: I3() }],
      ['the identity quaternion', { quat: Q(1, 0, 0, 0) }],
      ['the zero rotation vector', { rotvec: [0, 0, 0] }],
      ['Euler zeros', { euler: { seq: 'XYZ', angles: [0, 0, 0] } }],
      ['angle 0', { axisAngle: { axis: [1, 2, 3], angle: 0 } }],
      ['angle 1e-8', { axisAngle: { axis: [1, 2, 3], angle: 1e-8 } }],
      ['angle 2 pi', { axisAngle: { axis: [1, 2, 3], angle: 2 * PI } }],
      ['rotvec of length 5e-8', { rotvec: [3e-8, 0, 4e-8] }],
    ])('%s: {angle, tolerance}', (name, input) => {
      const r = rl.analyze(input);
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('AXIS_UNDEFINED');
      expect(codes(r)).not.toContain('AXIS_SIGN_AMBIGUOUS');
      expect(h.norm(r.axisAngle.axis)).toBeNear(1, TIGHT);
      const p = warning(r, 'AXIS_UNDEFINED').params;
      expect(p).toEqual({ angle: r.axisAngle.angle, tolerance: AXIS_TOLERANCE });
    });

    test('the message tells no rotation at all from a tiny one', () => {
      const none = warning(rl.analyze({ quat: Q(1, 0, 0, 0) }), 'AXIS_UNDEFINED');
      const tiny = warning(rl.analyze({ axisAngle: { axis: [1, 2, 3], angle: 1e-8 } }), 'AXIS_UNDEFINED');
      expect(none.params.angle).toBe(0);
      expect(tiny.params.angle).toBeNear(1e-8, 1e-22);
      expect(none.message).not.toBe(tiny.message);
      expect(tiny.message).toContain('1e-08');
    });

    test.each([
      ['axisAngle', (t) => ({ axisAngle: { axis: [1, 2, 3], angle: t } })],
      ['quat', (t) => ({ quat: h.qAxisAngle([1, 2, 3], t) })],
      ['matrix', (t) => ({ matrix: h.axisAngleMatrix([1, 2, 3], t) })],
    ])('at the threshold, as %s: 0.99e-7 is undefined, 1.01e-7 is not', (name, make) => {
      expect(codes(rl.analyze(make(0.99e-7)))).toContain('AXIS_UNDEFINED');
      expect(codes(rl.analyze(make(1.01e-7)))).not.toContain('AXIS_UNDEFINED');
    });

    test('not for angle 1e-6', () => {
      const r = rl.analyze({ axisAngle: { axis: [1, 2, 3], angle: 1e-6 } });
      expect(codes(r)).not.toContain('AXIS_UNDEFINED');
      expect(r.axisAngle.angle).toBeNear(1e-6, 1e-20);
      expect(r.axisAngle.axis).toBeNear(h.unit([1, 2, 3]), 1e-9);
    });
  });

  describe('AXIS_SIGN_AMBIGUOUS (angle >= pi - 1e-7)', () => {
    test.each([
      ['angle pi', { axisAngle: { axis: [1, 2, 3], angle: PI } }],
      ['angle pi - 1e-8', { axisAngle: { axis: [1, 2, 3], angle: PI - 1e-8 } }],
      ['angle -pi', { axisAngle: { axis: [1, 2, 3], angle: -PI } }],
      ['a half-turn quaternion', { quat: Q(0, 0.6, 0, 0.8) }],
      ['a half-turn matrix', { matrix: h.halfTurnMatrix([2, 3, 6]) }],
      ['a rotation vector of length pi', { rotvec: [0, 0, PI] }],
    ])('%s: {angle, tolerance}', (name, input) => {
      const r = rl.analyze(input);
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('AXIS_SIGN_AMBIGUOUS');
      expect(codes(r)).not.toContain('AXIS_UNDEFINED');
      expect(r.axisAngle.angle).toBeLessThanOrEqual(PI);
      expect(warning(r, 'AXIS_SIGN_AMBIGUOUS').params).toEqual({ angle: r.axisAngle.angle, tolerance: AXIS_TOLERANCE });
    });

    test.each([
      ['axisAngle', (t) => ({ axisAngle: { axis: [1, 2, 3], angle: t } })],
      ['quat', (t) => ({ quat: h.qAxisAngle([1, 2, 3], t) })],
      ['matrix', (t) => ({ matrix: h.axisAngleMatrix([1, 2, 3], t) })],
    ])('at the threshold, as %s: pi - 0.99e-7 is ambiguous, pi - 1.01e-7 is not', (name, make) => {
      expect(codes(rl.analyze(make(PI - 0.99e-7)))).toContain('AXIS_SIGN_AMBIGUOUS');
      expect(codes(rl.analyze(make(PI - 1.01e-7)))).not.toContain('AXIS_SIGN_AMBIGUOUS');
    });

    test('not for angle pi - 1e-6', () => {
      const r = rl.analyze({ axisAngle: { axis: [1, 2, 3], angle: PI - 1e-6 } });
      expect(codes(r)).not.toContain('AXIS_SIGN_AMBIGUOUS');
      expect(r.axisAngle.axis).toBeNear(h.unit([1, 2, 3]), 1e-12);
    });
  });

  describe('matrices that are not rotations are analysed as their nearest rotation', () => {
    const U = h.axisAngleMatrix([1, -2, 3], 0.9);
    const V = h.axisAngleMatrix([-2, 0.5, 1], 2.3);
    const UVt = h.mul(U, h.transpose(V));
    const says = (r) => r.warnings.some((w) => /nearest/i.test(w.message));
    // NOT_ORTHOGONAL's and REFLECTION's params are checkMatrix's numbers.
    function expectMatrixParams(r, m) {
      const c = rl.checkMatrix(m);
      const no = warning(r, 'NOT_ORTHOGONAL');
      if (no) expect(no.params).toEqual({ error: c.orthogonalityError, tolerance: ROTATION_TOLERANCE });
      const re = warning(r, 'REFLECTION');
      if (re) expect(re.params).toEqual({ determinant: c.determinant });
    }

    test('1.1 R: NOT_ORTHOGONAL {error, tolerance}, analysed as R, and a message that says so', () => {
      const m = h.mscale(U, 1.1);
      const r = rl.analyze({ matrix: m });
      expectWellFormedWarnings(r);
      expect(codes(r)).toEqual(['NOT_ORTHOGONAL']);
      expectMatrixParams(r, m);
      expect(warning(r, 'NOT_ORTHOGONAL').params.error).toBeNear(h.orthogonalityError(m), 1e-13);
      expect(says(r)).toBe(true);
      expectRepresents(r, rl.quatFromMatrix(U));
      expect(r.matrix).toBeNear(U, 1e-13);
    });

    test('U diag(3, 2, 0.5) V^T: NOT_ORTHOGONAL, analysed as U V^T', () => {
      const m = h.mulAll(U, h.diag(3, 2, 0.5), h.transpose(V));
      const r = rl.analyze({ matrix: m });
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expectMatrixParams(r, m);
      expect(r.matrix).toBeNear(UVt, 1e-13);
      expectRepresents(r, rl.quatFromMatrix(UVt));
    });

    test('orthogonality error 2e-6: NOT_ORTHOGONAL; 5e-7: no warning', () => {
      const err = (e) => h.mul(U, h.diag(Math.sqrt(1 + e), 1, 1));
      const r = rl.analyze({ matrix: err(2e-6) });
      expect(codes(r)).toEqual(['NOT_ORTHOGONAL']);
      expect(warning(r, 'NOT_ORTHOGONAL').params.error).toBeNear(2e-6, 1e-12);
      // The sentence tells the error apart from the tolerance it exceeds.
      expect(warning(rl.analyze({ matrix: err(1.0000001e-6) }), 'NOT_ORTHOGONAL').message).not.toMatch(/= 1e-06,/);
      expect(rl.analyze({ matrix: err(5e-7) }).warnings).toEqual([]);
    });

    test('det < 0 and not orthogonal, U diag(3, 2, -0.5) V^T: REFLECTION and NOT_ORTHOGONAL, analysed as U V^T', () => {
      const m = h.mulAll(U, h.diag(3, 2, -0.5), h.transpose(V));
      const r = rl.analyze({ matrix: m });
      expectWellFormedWarnings(r);
      expect(codes(r).sort()).toEqual(['NOT_ORTHOGONAL', 'REFLECTION']);
      expectMatrixParams(r, m);
      expect(warning(r, 'REFLECTION').params.determinant).toBeNear(-3, 1e-13);
      expect(says(r)).toBe(true);
      expect(r.matrix).toBeNear(UVt, 1e-13);
      expectRepresents(r, rl.quatFromMatrix(UVt));
    });

    test('an orthogonal reflection U diag(1, 1, -1): REFLECTION only, analysed as a nearest rotation', () => {
      const m = h.mul(U, h.diag(1, 1, -1));
      const r = rl.analyze({ matrix: m });
      expectWellFormedWarnings(r);
      expect(codes(r)).toEqual(['REFLECTION']);
      expectMatrixParams(r, m);
      expect(warning(r, 'REFLECTION').params.determinant).toBeNear(-1, 1e-15);
      expect(says(r)).toBe(true);
      expect(h.orthogonalityError(r.matrix)).toBeLessThan(1e-13);
      expect(h.det(r.matrix)).toBeNear(1, TIGHT);
      expect(h.frobenius(h.mdiff(m, r.matrix))).toBeNear(2, 1e-13);
      expectRepresents(r, rl.quatFromMatrix(r.matrix));
    });

    test.each([1e-200, 1e-100, 1e100, 1e160, 1e200])('%p R: NOT_ORTHOGONAL, analysed as R; the message never says Infinity', (scale) => {
      const m = h.mscale(U, scale);
      const r = rl.analyze({ matrix: m });
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expect(r.matrix).toBeNear(U, 1e-13);
      // ‖mᵀm − I‖ may be beyond the double range; params.error is then what
      // checkMatrix says, and the sentence has words for it.
      const w = warning(r, 'NOT_ORTHOGONAL');
      expect(w.params.error).toBe(rl.checkMatrix(m).orthogonalityError);
      expect(w.message).toBe(render(w.code, w.params, 'en'));
      expect(w.message).not.toMatch(/NaN|Infinity/);
    });

    test('-I: REFLECTION {determinant: -1}, analysed as a half turn', () => {
      const r = rl.analyze({ matrix: h.diag(-1, -1, -1) });
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('REFLECTION');
      expect(warning(r, 'REFLECTION').params).toEqual({ determinant: -1 });
      expect(r.axisAngle.angle).toBeNear(PI, 1e-13);
      expect(codes(r)).toContain('AXIS_SIGN_AMBIGUOUS');
    });
  });

  describe('NOT_UNIT (|‖q‖ - 1| > 1e-9): the quaternion was normalised', () => {
    test.each([
      ['2 q', 2],
      ['0.5 q', 0.5],
      ['(1 + 1e-8) q', 1 + 1e-8],
      ['(1 - 1e-8) q', 1 - 1e-8],
      ['(1 + 1.1e-9) q', 1 + 1.1e-9],
      ['(1 - 1.1e-9) q', 1 - 1.1e-9],
    ])('%s: {norm, tolerance}', (name, s) => {
      const q = h.qscale(QE, s);
      const r = rl.analyze({ quat: q });
      expectWellFormedWarnings(r);
      expect(codes(r)).toEqual(['NOT_UNIT']);
      const p = warning(r, 'NOT_UNIT').params;
      expect(p.tolerance).toBe(UNIT_TOLERANCE);
      expect(Math.abs(p.norm - h.qnorm(q))).toBeLessThanOrEqual(4e-16 * s);
      expectRepresents(r, QE);
    });

    test('the length in the message is told apart from 1', () => {
      const w = warning(rl.analyze({ quat: h.qscale(QE, 1 + 1.1e-9) }), 'NOT_UNIT');
      expect(w.message).not.toMatch(/This quaternion has length 1,/);
      expect(w.message).toMatch(/length 1\.000000001/);
    });

    test.each([
      ['q', 1],
      ['(1 + 1e-10) q', 1 + 1e-10],
      ['(1 - 5e-10) q', 1 - 5e-10],
      ['(1 + 0.9e-9) q', 1 + 0.9e-9],
      ['(1 - 0.9e-9) q', 1 - 0.9e-9],
    ])('not for %s', (name, s) => {
      expect(rl.analyze({ quat: h.qscale(QE, s) }).warnings).toEqual([]);
    });

    test('together with AXIS_UNDEFINED for 3 times the identity', () => {
      const r = rl.analyze({ quat: Q(3, 0, 0, 0) });
      expectWellFormedWarnings(r);
      expect(codes(r).sort()).toEqual(['AXIS_UNDEFINED', 'NOT_UNIT']);
      expect(warning(r, 'NOT_UNIT').params).toEqual({ norm: 3, tolerance: UNIT_TOLERANCE });
    });

    test('huge and tiny quaternions: finite params, no NaN or Infinity in the message', () => {
      for (const q of [Q(1e300, 1e300, 1e300, 1e300), Q(1e-300, 0, 0, 1e-300), Q(5e-324, 0, 0, 0)]) {
        const r = rl.analyze({ quat: q });
        expectWellFormedWarnings(r);
        expect(codes(r)).toContain('NOT_UNIT');
      }
    });
  });
});

// Contract v1.2, "Typed digits".
describe('options.digits: ROUNDED_ROTATION instead of NOT_ORTHOGONAL for a matrix rounded as typed', () => {
  const roundTo = (x, d) => Number(x.toPrecision(d));
  const roundMatrix = (m, d) => m.map((row) => row.map((x) => roundTo(x, d)));
  // A rotation retyped with 6 significant digits (entries such as 0.0686593),
  // whose rounding alone makes ‖mᵀm − I‖ = 1.07e-6 > 1e-6.
  const TYPED6 = roundMatrix(h.eulerMatrix('ZYX', [2.1258498064101987, -0.9783103105773057, -2.290768816423211]), 6);
  // The slides' 30° about z, typed as 0.866 and 0.5.
  const SLIDES = [
    [0.866, -0.5, 0],
    [0.5, 0.866, 0],
    [0, 0, 1],
  ];

  test('the 6-digit matrix: ROUNDED_ROTATION {error, digits, tolerance} with digits 6, analysed as its nearest rotation', () => {
    expect(TYPED6[1][2]).toBe(0.0686593);
    const error = h.orthogonalityError(TYPED6);
    expect(error).toBeGreaterThan(ROTATION_TOLERANCE);
    const r = rl.analyze({ matrix: TYPED6 }, { digits: 6 });
    expectWellFormedWarnings(r);
    expect(codes(r)).toEqual(['ROUNDED_ROTATION']);
    const p = warning(r, 'ROUNDED_ROTATION').params;
    expect(p.digits).toBe(6);
    expect(p.error).toBe(rl.checkMatrix(TYPED6).orthogonalityError);
    expect(p.error).toBeNear(error, 1e-15);
    expect(p.tolerance).toBeGreaterThanOrEqual(p.error);
    expect(p.tolerance).toBeLessThan(1e-3);
    expect(r.matrix).toEqual(rl.nearestRotation(TYPED6));
    expect(warning(r, 'ROUNDED_ROTATION').message).toMatch(/\b6 significant digits/);
  });

  test('the same matrix without digits: NOT_ORTHOGONAL (v1 rule), the same rotation', () => {
    const r = rl.analyze({ matrix: TYPED6 });
    expect(codes(r)).toEqual(['NOT_ORTHOGONAL']);
    expect(r.matrix).toEqual(rl.analyze({ matrix: TYPED6 }, { digits: 6 }).matrix);
    expect(rl.analyze({ matrix: TYPED6 }, {})).toEqual(r);
    expect(rl.analyze({ matrix: TYPED6 }, { digits: undefined })).toEqual(r);
  });

  test("the slides' 0.866 / 0.5 matrix with digits 3: ROUNDED_ROTATION, a 30° turn about z", () => {
    const r = rl.analyze({ matrix: SLIDES }, { digits: 3 });
    expectWellFormedWarnings(r);
    expect(codes(r)).toEqual(['ROUNDED_ROTATION']);
    expect(warning(r, 'ROUNDED_ROTATION').params.digits).toBe(3);
    expect(r.axisAngle.angle).toBeNear(PI / 6, 1e-4);
    expect(r.axisAngle.axis).toBeNear([0, 0, 1], 1e-12);
    expect(codes(rl.analyze({ matrix: SLIDES }))).toEqual(['NOT_ORTHOGONAL']);
    // More digits than were typed: the rounding cannot explain the error.
    expect(codes(rl.analyze({ matrix: SLIDES }, { digits: 6 }))).toEqual(['NOT_ORTHOGONAL']);
  });

  test('a clearly wrong matrix with digits 6: NOT_ORTHOGONAL with the tolerance of v1', () => {
    const wrong = [
      [0.9, -0.5, 0],
      [0.5, 0.866, 0],
      [0, 0, 1],
    ];
    for (const m of [wrong, h.mscale(h.Rx(0.3), 1.01), h.diag(2, 2, 2)]) {
      const r = rl.analyze({ matrix: m }, { digits: 6 });
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expect(codes(r)).not.toContain('ROUNDED_ROTATION');
      expect(warning(r, 'NOT_ORTHOGONAL').params.tolerance).toBe(ROTATION_TOLERANCE);
    }
  });

  test('a rounded reflection is still a REFLECTION', () => {
    const m = roundMatrix(h.mul(h.Rz(0.4), h.diag(1, 1, -1)), 4);
    const r = rl.analyze({ matrix: m }, { digits: 4 });
    expect(codes(r)).toContain('REFLECTION');
  });

  test('every rotation rounded to d digits (d = 2..10) is ROUNDED_ROTATION or nothing, never NOT_ORTHOGONAL', () => {
    let rounded = 0;
    for (let d = 2; d <= 10; d++) {
      let previous = Infinity;
      for (let i = 0; i < 150; i++) {
        const angles = [Math.sin(7 * i + d) * 3, Math.cos(3 * i) * 1.5, Math.sin(11 * i) * 3];
        const m = roundMatrix(h.eulerMatrix('ZXY', angles), d);
        const r = rl.analyze({ matrix: m }, { digits: d });
        const c = codes(r);
        expect([d, angles, c.filter((x) => x !== 'ROUNDED_ROTATION' && !x.startsWith('AXIS') && !x.includes('GIMBAL'))]).toEqual([
          d,
          angles,
          [],
        ]);
        const w = warning(r, 'ROUNDED_ROTATION');
        if (w) {
          rounded++;
          expect(w.params.digits).toBe(d);
          // The tolerance is the rounding bound of d digits: the same for every matrix.
          if (previous !== Infinity) expect(w.params.tolerance).toBe(previous);
          previous = w.params.tolerance;
        }
      }
    }
    expect(rounded).toBeGreaterThan(100);
  });

  test('the tolerance shrinks with more digits; at 17 digits nothing is forgiven that v1 did not forgive', () => {
    // ‖mᵀm − I‖ = 1.5e-6: rounding to 7 or fewer digits can explain it, to 8 or more cannot.
    const m15 = h.mul(h.Rx(0.3), h.diag(Math.sqrt(1 + 1.5e-6), 1, 1));
    const tol = (d) => {
      const w = warning(rl.analyze({ matrix: m15 }, { digits: d }), 'ROUNDED_ROTATION');
      return w && w.params.tolerance;
    };
    const ts = [1, 2, 3, 4, 5, 6, 7].map(tol);
    for (const t of ts) expect(t).toBeGreaterThanOrEqual(1.5e-6);
    for (const d of [8, 10, 12]) expect(codes(rl.analyze({ matrix: m15 }, { digits: d }))).toEqual(['NOT_ORTHOGONAL']);
    for (let i = 1; i < ts.length; i++) expect(ts[i]).toBeLessThan(ts[i - 1]);
    // An error of 2e-6 is more than 17 (or 15) digits can explain.
    const m = h.mul(h.Rx(0.3), h.diag(Math.sqrt(1 + 2e-6), 1, 1));
    for (const d of [15, 16, 17]) expect(codes(rl.analyze({ matrix: m }, { digits: d }))).toEqual(['NOT_ORTHOGONAL']);
  });

  test('a quaternion whose length is 1 to the digits typed gets no NOT_UNIT; without digits it does', () => {
    const q = rl.quatFromEuler('XYZ', [0.3, 0.2, 0.1]);
    const typed = { w: roundTo(q.w, 4), x: roundTo(q.x, 4), y: roundTo(q.y, 4), z: roundTo(q.z, 4) };
    expect(typed).toEqual(Q(0.9819, 0.1534, 0.09116, 0.06407));
    expect(Math.abs(h.qnorm(typed) - 1)).toBeGreaterThan(1e-5);
    expect(rl.analyze({ quat: typed }, { digits: 4 }).warnings).toEqual([]);
    const v1 = rl.analyze({ quat: typed });
    expect(codes(v1)).toEqual(['NOT_UNIT']);
    expect(warning(v1, 'NOT_UNIT').params.tolerance).toBe(UNIT_TOLERANCE);
    expect(rl.analyze({ quat: typed }, { digits: 4 }).quat).toEqual(v1.quat);
  });

  test('a quaternion that is not of length 1 even to the digits typed: NOT_UNIT with the tolerance of those digits', () => {
    const r = rl.analyze({ quat: h.qscale(QE, 1.1) }, { digits: 4 });
    expectWellFormedWarnings(r);
    expect(codes(r)).toEqual(['NOT_UNIT']);
    const p = warning(r, 'NOT_UNIT').params;
    expect(p.tolerance).toBeGreaterThanOrEqual(UNIT_TOLERANCE);
    expect(p.tolerance).toBeLessThan(0.01);
    expect(p.norm).toBeNear(1.1, 1e-15);
    // Many digits: never less forgiving than v1.
    expect(warning(rl.analyze({ quat: h.qscale(QE, 1 + 2e-9) }, { digits: 17 }), 'NOT_UNIT').params.tolerance).toBe(UNIT_TOLERANCE);
    expect(rl.analyze({ quat: h.qscale(QE, 1 + 0.9e-9) }, { digits: 17 }).warnings).toEqual([]);
  });

  const caught = (fn) => {
    try {
      fn();
    } catch (e) {
      return e;
    }
    return undefined;
  };

  test.each([0, 18, 2.5, -1, 1e6, 0.999])(
    'digits %p: OUT_OF_RANGE {function, argument: options.digits, value, min: 1, max: 17}',
    (digits) => {
      const e = caught(() => rl.analyze({ matrix: SLIDES }, { digits }));
      expect(e).toBeInstanceOf(Error);
      expect(e.code).toBe('OUT_OF_RANGE');
      expect(e.params).toEqual({ function: 'analyze', argument: 'options.digits', value: digits, min: 1, max: 17 });
      expect(e.message).toBe(render(e.code, e.params, 'en'));
      expect(e.message).toMatch(/options\.digits/);
    },
  );

  test('digits 1 and 17 are allowed', () => {
    expect(() => rl.analyze({ matrix: SLIDES }, { digits: 1 })).not.toThrow();
    expect(() => rl.analyze({ matrix: SLIDES }, { digits: 17 })).not.toThrow();
  });

  test.each([NaN, Infinity, -Infinity])(
    'digits %p: NOT_FINITE, as every other number argument (not "a value too large to show")',
    (digits) => {
      const e = caught(() => rl.analyze({ matrix: SLIDES }, { digits }));
      expect(e).toBeInstanceOf(Error);
      expect(e.code).toBe('NOT_FINITE');
      expect(e.params).toEqual({ function: 'analyze', argument: 'options.digits' });
    },
  );

  test.each([
    ['a string', '6', 'string'],
    ['null', null, 'null'],
    ['a boolean', true, 'boolean'],
    ['an array', [6], 'array'],
  ])('digits %s: WRONG_TYPE', (what, digits, received) => {
    const e = caught(() => rl.analyze({ matrix: SLIDES }, { digits }));
    expect(e.code).toBe('WRONG_TYPE');
    expect(e.params).toMatchObject({ function: 'analyze', argument: 'options.digits', expected: 'number', received });
  });
});

describe('input errors', () => {
  test.each([
    ['no key', {}, 'INPUT_KEY_COUNT'],
    ['two keys', { matrix: I3(), quat: Q(1, 0, 0, 0) }, 'INPUT_KEY_COUNT'],
    [
      'all keys',
      Object.fromEntries(FORMS.filter(([n]) => !n.includes(',') && !n.includes('<')).map(([, f]) => Object.entries(f)[0])),
      'INPUT_KEY_COUNT',
    ],
    ['an unknown key', { rotation: I3() }, 'INPUT_UNKNOWN_KEY'],
    ['null', null, 'WRONG_TYPE'],
    ['undefined', undefined, 'WRONG_TYPE'],
    ['a matrix itself', I3(), 'WRONG_TYPE'],
    ['a string', 'matrix', 'WRONG_TYPE'],
  ])('%s is an Error {code, params} that names input', (name, input, code) => {
    let error;
    try {
      rl.analyze(input);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(Error);
    expect(error.code).toBe(code);
    expect(error.params).toMatchObject({ function: 'analyze', argument: 'input' });
    expect(error.message).toBe(render(error.code, error.params, 'en'));
    expect(error.message).toMatch(/\binput\b/);
    expect(rl.analyze({ quat: QE }).warnings).toEqual([]);
  });
});
