'use strict';
// Contract v1, "Analysis": analyze(input, options) for every input form,
// options.seq, and every warning code in the situations the contract names.

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, DEG, Q, I3, ALL_SEQS } = h;
const TIGHT = 1e-14;
const CODES = ['GIMBAL_LOCK', 'NEAR_GIMBAL_LOCK', 'AXIS_UNDEFINED', 'AXIS_SIGN_AMBIGUOUS', 'NOT_ORTHOGONAL', 'REFLECTION', 'NOT_UNIT'];

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const codes = (result) => result.warnings.map((w) => w.code);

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

function expectWellFormedWarnings(result) {
  expect(Array.isArray(result.warnings)).toBe(true);
  for (const w of result.warnings) {
    expect(Object.keys(w).sort()).toEqual(['code', 'message']);
    expect(CODES).toContain(w.code);
    expect(typeof w.message).toBe('string');
    expect(w.message.length).toBeGreaterThan(20);
    expect(w.message).not.toMatch(/NaN|Infinity/);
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

describe('warnings', () => {
  test('a generic rotation has none', () => {
    expect(rl.analyze({ quat: QE }).warnings).toEqual([]);
  });

  describe('GIMBAL_LOCK and NEAR_GIMBAL_LOCK, for the reported sequence', () => {
    const lockCase = (seq, angles) => rl.analyze({ euler: { seq, angles } }, { seq });
    test.each([
      ['XYZ', [0.3, PI / 2, 0.2]],
      ['XYZ', [0.3, -PI / 2, 0.2]],
      ['XYZ', [0.3, PI / 2 - 5e-8, 0.2]],
      ['zyx', [0.3, PI / 2, 0.2]],
      ['ZYZ', [0.3, 0, 0.2]],
      ['ZYZ', [0.3, PI, 0.2]],
      ['xzx', [0.3, 5e-8, 0.2]],
      ['xzx', [0.3, PI - 5e-8, 0.2]],
      ['XYZ', [0.3, PI / 2 - 0.99e-7, 0.2]],
    ])('%s %j is locked: GIMBAL_LOCK, third angle 0', (seq, angles) => {
      const r = lockCase(seq, angles);
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('GIMBAL_LOCK');
      expect(codes(r)).not.toContain('NEAR_GIMBAL_LOCK');
      expect(r.euler.gimbalLock).toBe(true);
      expect(r.euler.angles[2] === 0).toBe(true);
      expect(h.eulerMatrix(seq, r.euler.angles)).toBeNear(h.eulerMatrix(seq, angles), 1e-6);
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
    ])('%s %j is within 2deg: NEAR_GIMBAL_LOCK only', (seq, angles) => {
      const r = lockCase(seq, angles);
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('NEAR_GIMBAL_LOCK');
      expect(codes(r)).not.toContain('GIMBAL_LOCK');
      expect(r.euler.gimbalLock).toBe(false);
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
      expect(codes(rl.analyze(quarterY, { seq: 'XYZ' }))).toContain('GIMBAL_LOCK');
      const zxz = rl.analyze(quarterY, { seq: 'ZXZ' });
      expect(codes(zxz)).not.toContain('GIMBAL_LOCK');
      expect(codes(zxz)).not.toContain('NEAR_GIMBAL_LOCK');
      expect(zxz.euler.gimbalLock).toBe(false);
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
    ])('%s', (name, input) => {
      const r = rl.analyze(input);
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('AXIS_UNDEFINED');
      expect(codes(r)).not.toContain('AXIS_SIGN_AMBIGUOUS');
      expect(h.norm(r.axisAngle.axis)).toBeNear(1, TIGHT);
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
    ])('%s', (name, input) => {
      const r = rl.analyze(input);
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('AXIS_SIGN_AMBIGUOUS');
      expect(codes(r)).not.toContain('AXIS_UNDEFINED');
      expect(r.axisAngle.angle).toBeLessThanOrEqual(PI);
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

    test('1.1 R: NOT_ORTHOGONAL, analysed as R, and a message that says so', () => {
      const r = rl.analyze({ matrix: h.mscale(U, 1.1) });
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expect(codes(r)).not.toContain('REFLECTION');
      expect(says(r)).toBe(true);
      expectRepresents(r, rl.quatFromMatrix(U));
      expect(r.matrix).toBeNear(U, 1e-13);
    });

    test('U diag(3, 2, 0.5) V^T: NOT_ORTHOGONAL, analysed as U V^T', () => {
      const r = rl.analyze({ matrix: h.mulAll(U, h.diag(3, 2, 0.5), h.transpose(V)) });
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expect(r.matrix).toBeNear(UVt, 1e-13);
      expectRepresents(r, rl.quatFromMatrix(UVt));
    });

    test('orthogonality error 2e-6: NOT_ORTHOGONAL; 5e-7: no warning', () => {
      const err = (e) => h.mul(U, h.diag(Math.sqrt(1 + e), 1, 1));
      expect(codes(rl.analyze({ matrix: err(2e-6) }))).toContain('NOT_ORTHOGONAL');
      expect(rl.analyze({ matrix: err(5e-7) }).warnings).toEqual([]);
    });

    test('det < 0 and not orthogonal, U diag(3, 2, -0.5) V^T: REFLECTION and NOT_ORTHOGONAL, analysed as U V^T', () => {
      const r = rl.analyze({ matrix: h.mulAll(U, h.diag(3, 2, -0.5), h.transpose(V)) });
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('REFLECTION');
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expect(says(r)).toBe(true);
      expect(r.matrix).toBeNear(UVt, 1e-13);
      expectRepresents(r, rl.quatFromMatrix(UVt));
    });

    test('an orthogonal reflection U diag(1, 1, -1): REFLECTION, analysed as a nearest rotation', () => {
      const m = h.mul(U, h.diag(1, 1, -1));
      const r = rl.analyze({ matrix: m });
      expectWellFormedWarnings(r);
      expect(codes(r)).toContain('REFLECTION');
      expect(says(r)).toBe(true);
      expect(h.orthogonalityError(r.matrix)).toBeLessThan(1e-13);
      expect(h.det(r.matrix)).toBeNear(1, TIGHT);
      expect(h.frobenius(h.mdiff(m, r.matrix))).toBeNear(2, 1e-13);
      expectRepresents(r, rl.quatFromMatrix(r.matrix));
    });

    test.each([1e-200, 1e-100, 1e100, 1e160, 1e200])('%p R: NOT_ORTHOGONAL, analysed as R', (scale) => {
      const r = rl.analyze({ matrix: h.mscale(U, scale) });
      expect(codes(r)).toContain('NOT_ORTHOGONAL');
      expect(r.matrix).toBeNear(U, 1e-13);
    });

    test('-I: REFLECTION, analysed as a half turn', () => {
      const r = rl.analyze({ matrix: h.diag(-1, -1, -1) });
      expect(codes(r)).toContain('REFLECTION');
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
    ])('%s', (name, s) => {
      const r = rl.analyze({ quat: h.qscale(QE, s) });
      expectWellFormedWarnings(r);
      expect(codes(r)).toEqual(['NOT_UNIT']);
      expectRepresents(r, QE);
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
      expect(codes(r).sort()).toEqual(['AXIS_UNDEFINED', 'NOT_UNIT']);
    });
  });
});

describe('input errors', () => {
  test.each([
    ['no key', {}],
    ['two keys', { matrix: I3(), quat: Q(1, 0, 0, 0) }],
    ['all keys', Object.fromEntries(FORMS.filter(([n]) => !n.includes(',') && !n.includes('<')).map(([, f]) => Object.entries(f)[0]))],
    ['an unknown key', { rotation: I3() }],
    ['null', null],
    ['undefined', undefined],
    ['a matrix itself', I3()],
    ['a string', 'matrix'],
  ])('%s is an Error that names input', (name, input) => {
    let error;
    try {
      rl.analyze(input);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(Error);
    expect(error.message).toMatch(/\binput\b/);
    expect(rl.analyze({ quat: QE }).warnings).toEqual([]);
  });
});
