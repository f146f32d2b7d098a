'use strict';
// Contract v1, "Vectors and quaternion algebra": rotateVector, quatMultiply,
// quatConjugate, quatInverse, quatNormalize, rotationBetween, rodrigues.
// Algebra works on the raw quaternions and returns the algebraic result,
// unchanged (no normalising, no sign flip to w >= 0).

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, Q } = h;
const S = Math.SQRT1_2;
const EXACT = 1e-15;
const TIGHT = 1e-14;

const N = h.unit([1, -2, 3]);
const Q_GEN = h.qAxisAngle(N, 0.9);

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

describe('rotateVector', () => {
  test('a quarter turn about z takes x to y and y to -x', () => {
    const q = Q(S, 0, 0, S);
    expect(rl.rotateVector(q, [1, 0, 0])).toBeNear([0, 1, 0], EXACT);
    expect(rl.rotateVector(q, [0, 1, 0])).toBeNear([-1, 0, 0], EXACT);
    expect(rl.rotateVector(q, [0, 0, 1])).toBeNear([0, 0, 1], EXACT);
  });

  test('a general rotation equals q p q* and the matrix times the vector', () => {
    const v = [0.5, -1.5, 2.25];
    expect(rl.rotateVector(Q_GEN, v)).toBeNear(h.qrotate(Q_GEN, v), TIGHT);
    expect(rl.rotateVector(Q_GEN, v)).toBeNear(h.mulv(h.axisAngleMatrix(N, 0.9), v), TIGHT);
  });

  test('the quaternion is normalised first: the vector is rotated, not scaled', () => {
    expect(rl.rotateVector(Q(2, 0, 0, 2), [1, 0, 0])).toBeNear([0, 1, 0], EXACT);
    expect(rl.rotateVector(h.qscale(Q_GEN, -7), [0.5, -1.5, 2.25])).toBeNear(h.qrotate(Q_GEN, [0.5, -1.5, 2.25]), TIGHT);
  });

  test('the vector keeps its length; the zero vector stays zero', () => {
    expect(h.norm(rl.rotateVector(Q_GEN, [30, -40, 0]))).toBeNear(50, 1e-13);
    expect(rl.rotateVector(Q_GEN, [0, 0, 0])).toBeNear([0, 0, 0], 0);
  });
});

describe('quatMultiply', () => {
  test('Hamilton units: i j = k, j i = -k, i i = -1', () => {
    const i = Q(0, 1, 0, 0),
      j = Q(0, 0, 1, 0),
      k = Q(0, 0, 0, 1);
    expect(rl.quatMultiply(i, j)).toBeNear(k, 0);
    expect(rl.quatMultiply(j, i)).toBeNear(Q(0, 0, 0, -1), 0);
    expect(rl.quatMultiply(j, k)).toBeNear(i, 0);
    expect(rl.quatMultiply(k, i)).toBeNear(j, 0);
    expect(rl.quatMultiply(i, i)).toBeNear(Q(-1, 0, 0, 0), 0);
  });

  test('raw quaternions, result unchanged: (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = -60 + 12i + 30j + 24k', () => {
    const r = rl.quatMultiply(Q(1, 2, 3, 4), Q(5, 6, 7, 8));
    expect(r).toBeNear(Q(-60, 12, 30, 24), 0);
  });

  test('a w < 0 product is not flipped to w >= 0', () => {
    const a = h.qAxisAngle([0, 0, 1], 3),
      b = h.qAxisAngle([0, 0, 1], 1);
    const r = rl.quatMultiply(a, b);
    expect(r.w).toBeLessThan(0);
    expect(r).toBeNear(h.qmul(a, b), EXACT);
  });

  test('a b is b applied first, then a', () => {
    const a = Q(S, 0, 0, S); // quarter turn about z
    const b = Q(S, S, 0, 0); // quarter turn about x
    const ab = rl.quatMultiply(a, b);
    const v = [0, 1, 0];
    expect(rl.rotateVector(ab, v)).toBeNear(rl.rotateVector(a, rl.rotateVector(b, v)), TIGHT);
    // b takes y to z, a leaves z alone.
    expect(rl.rotateVector(ab, v)).toBeNear([0, 0, 1], TIGHT);
  });

  test('general quaternions match the reference product', () => {
    const a = Q(0.3, -1.2, 0.7, 2.1),
      b = Q(-0.4, 0.5, 1.5, -0.6);
    expect(rl.quatMultiply(a, b)).toBeNear(h.qmul(a, b), TIGHT);
  });
});

describe('quatConjugate', () => {
  test('negates the vector part of the raw quaternion, nothing else', () => {
    expect(rl.quatConjugate(Q(1, 2, 3, 4))).toBeNear(Q(1, -2, -3, -4), 0);
    expect(rl.quatConjugate(Q(-1, 2, -3, 4))).toBeNear(Q(-1, -2, 3, -4), 0);
  });
});

describe('quatInverse', () => {
  test('is q*/|q|^2 for a non-unit q, not normalised first', () => {
    expect(rl.quatInverse(Q(1, 2, 3, 4))).toBeNear(Q(1 / 30, -2 / 30, -3 / 30, -4 / 30), EXACT);
    expect(rl.quatInverse(Q(0, 0, 0, 2))).toBeNear(Q(0, 0, 0, -0.5), 0);
    expect(rl.quatInverse(Q(-2, 0, 0, 0))).toBeNear(Q(-0.5, 0, 0, 0), 0);
  });

  test('q q^-1 = q^-1 q = 1', () => {
    const q = Q(0.3, -1.2, 0.7, 2.1);
    const inv = rl.quatInverse(q);
    expect(rl.quatMultiply(q, inv)).toBeNear(Q(1, 0, 0, 0), EXACT);
    expect(rl.quatMultiply(inv, q)).toBeNear(Q(1, 0, 0, 0), EXACT);
  });

  test('of a unit quaternion is its conjugate', () => {
    expect(rl.quatInverse(Q_GEN)).toBeNear(h.qconj(Q_GEN), EXACT);
  });

  test('works for very small and very large quaternions', () => {
    expect(rl.quatInverse(Q(1e-5, 0, 0, 0))).toBeNear(Q(1e5, 0, 0, 0), 1e-10);
    expect(rl.quatInverse(Q(0, 1e5, 0, 0))).toBeNear(Q(0, -1e-5, 0, 0), 1e-20);
  });
});

describe('quatNormalize', () => {
  test('q/|q|', () => {
    const r = rl.quatNormalize(Q(1, 2, 3, 4));
    const s = Math.sqrt(30);
    expect(r).toBeNear(Q(1 / s, 2 / s, 3 / s, 4 / s), EXACT);
  });

  test('a unit quaternion is unchanged', () => {
    expect(rl.quatNormalize(Q_GEN)).toBeNear(Q_GEN, EXACT);
  });

  test('a quaternion with w < 0 keeps its sign: q/|q| is algebra, not a conversion', () => {
    const r = rl.quatNormalize(Q(-1, 2, 3, 4));
    const s = Math.sqrt(30);
    expect(r).toBeNear(Q(-1 / s, 2 / s, 3 / s, 4 / s), EXACT);
  });

  test('tiny and huge quaternions', () => {
    expect(rl.quatNormalize(Q(0, 3e-200, 0, 4e-200))).toBeNear(Q(0, 0.6, 0, 0.8), EXACT);
    expect(rl.quatNormalize(Q(0, 3e200, 0, 4e200))).toBeNear(Q(0, 0.6, 0, 0.8), EXACT);
  });
});

describe('rotationBetween', () => {
  const expectTakes = (q, a, b) => expect(rl.rotateVector(q, h.unit(a))).toBeNear(h.unit(b), TIGHT);

  test('x to y is a quarter turn about z', () => {
    const q = rl.rotationBetween([1, 0, 0], [0, 1, 0]);
    expect(q).toBeQuatUpToSign(Q(S, 0, 0, S), EXACT);
  });

  test('general directions, not unit: takes a to b about a x b by the angle between them', () => {
    const a = [1, 2, -0.5],
      b = [-3, 0.5, 4];
    const q = rl.rotationBetween(a, b);
    expectTakes(q, a, b);
    const { axis, angle } = rl.axisAngleFromQuat(q);
    expect(angle).toBeNear(Math.acos(h.dot(h.unit(a), h.unit(b))), TIGHT);
    expect(axis).toBeNear(h.unit(h.cross(a, b)), TIGHT);
  });

  test('equal directions give the identity', () => {
    expect(rl.rotationBetween([1, 2, 3], [2, 4, 6])).toBeQuatUpToSign(Q(1, 0, 0, 0), EXACT);
  });

  test('nearly equal directions (1e-10 apart)', () => {
    const a = [0, 0, 1],
      b = [1e-10, 0, 1];
    const q = rl.rotationBetween(a, b);
    expectTakes(q, a, b);
    expect(rl.axisAngleFromQuat(q).angle).toBeNear(1e-10, 1e-22);
  });

  test.each([[[1, 0, 0]], [[0, 1, 0]], [[0, 0, 1]], [[1, -2, 3]], [[1e-3, 1e-3, 1]]])(
    'opposite directions (%j): a half turn about an axis perpendicular to a',
    (a) => {
      const b = h.vscale(a, -2.5);
      const q = rl.rotationBetween(a, b);
      expect(q.w).toBeNear(0, TIGHT);
      expect(h.qnorm(q)).toBeNear(1, TIGHT);
      expect(h.dot(h.qvec(q), h.unit(a))).toBeNear(0, TIGHT);
      expectTakes(q, a, b);
    },
  );

  test('nearly opposite directions (1e-10 off) are still accurate', () => {
    const a = [0, 0, 1],
      b = [1e-10, 0, -1];
    const q = rl.rotationBetween(a, b);
    expectTakes(q, a, b);
    expect(rl.axisAngleFromQuat(q).angle).toBeNear(PI - 1e-10, TIGHT);
  });
});

describe('rodrigues', () => {
  test('a quarter turn about z takes [2, 0, 0] to [0, 2, 0] (the vector is not normalised)', () => {
    expect(rl.rodrigues([0, 0, 1], PI / 2, [2, 0, 0])).toBeNear([0, 2, 0], EXACT * 2);
  });

  test('the axis is normalised first', () => {
    expect(rl.rodrigues([0, 0, 10], PI / 2, [1, 0, 0])).toBeNear([0, 1, 0], EXACT);
  });

  test("a general case matches Rodrigues' matrix times v", () => {
    const v = [0.5, -1.5, 2.25];
    for (const angle of [0.9, -0.9, 4, 100]) {
      expect(rl.rodrigues([1, -2, 3], angle, v)).toBeNear(h.mulv(h.axisAngleMatrix(N, angle), v), 1e-13);
    }
  });

  test('a vector along the axis is unchanged; the zero vector stays zero', () => {
    expect(rl.rodrigues([1, -2, 3], 1.3, [2, -4, 6])).toBeNear([2, -4, 6], TIGHT);
    expect(rl.rodrigues([1, -2, 3], 1.3, [0, 0, 0])).toBeNear([0, 0, 0], 0);
  });

  test('angle 0 and a tiny angle', () => {
    const v = [0.5, -1.5, 2.25];
    expect(rl.rodrigues([1, -2, 3], 0, v)).toBeNear(v, 0);
    const tiny = rl.rodrigues([0, 0, 1], 1e-12, [1, 0, 0]);
    expect(tiny).toBeNear([1, 1e-12, 0], 1e-24);
  });
});
