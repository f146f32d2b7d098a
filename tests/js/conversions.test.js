'use strict';
// Contract v1, "Conversions": quaternion <-> matrix, axis-angle and rotation
// vectors, with known values, result ranges and the cases at and beside 0 and
// pi. (Euler angles are in euler.test.js.)

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, Q, I3 } = h;
const S = Math.SQRT1_2;
const EXACT = 1e-15;
const TIGHT = 1e-14;

// A non-symmetric test rotation: 0.9 rad about (1, -2, 3)/sqrt(14).
const N = h.unit([1, -2, 3]);
const THETA = 0.9;
const R_GEN = h.axisAngleMatrix(N, THETA);
const Q_GEN = h.qAxisAngle(N, THETA);

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

describe('matrixFromQuat', () => {
  test('a quarter turn about z maps x to y: column 0 is the image of basis vector x', () => {
    const m = rl.matrixFromQuat(Q(S, 0, 0, S));
    expect(m).toBeNear(
      [
        [0, -1, 0],
        [1, 0, 0],
        [0, 0, 1],
      ],
      EXACT,
    );
    expect(m[1][0]).toBeCloseTo(1, 15);
    expect(m[0][1]).toBeCloseTo(-1, 15);
  });

  test('the identity quaternion gives the identity matrix', () => {
    expect(rl.matrixFromQuat(Q(1, 0, 0, 0))).toBeNear(I3(), 0);
  });

  test('a general rotation is the row-major matrix whose column j is q e_j q*', () => {
    const m = rl.matrixFromQuat(Q_GEN);
    expect(m).toBeNear(R_GEN, TIGHT);
    expect(m).toBeNear(h.quatMatrix(Q_GEN), TIGHT);
    for (let j = 0; j < 3; j++) {
      const e = [0, 0, 0];
      e[j] = 1;
      expect(h.column(m, j)).toBeNear(h.qrotate(Q_GEN, e), TIGHT);
    }
  });

  test('a non-unit quaternion is normalised first', () => {
    expect(rl.matrixFromQuat(h.qscale(Q_GEN, 3.7))).toBeNear(R_GEN, TIGHT);
    expect(rl.matrixFromQuat(h.qscale(Q_GEN, 1e-3))).toBeNear(R_GEN, TIGHT);
    expect(rl.matrixFromQuat(Q(2, 0, 0, 2))).toBeNear(h.Rz(PI / 2), EXACT);
  });

  test('q and -q give one matrix', () => {
    expect(rl.matrixFromQuat(h.qneg(Q_GEN))).toBeNear(rl.matrixFromQuat(Q_GEN), EXACT);
  });

  test.each([
    ['x', Q(0, 1, 0, 0), h.diag(1, -1, -1)],
    ['y', Q(0, 0, 1, 0), h.diag(-1, 1, -1)],
    ['z', Q(0, 0, 0, 1), h.diag(-1, -1, 1)],
    ['(0.6, 0, 0.8)', Q(0, 0.6, 0, 0.8), h.halfTurnMatrix([0.6, 0, 0.8])],
  ])('a half turn about %s', (name, q, want) => {
    expect(rl.matrixFromQuat(q)).toBeNear(want, EXACT);
  });
});

describe('quatFromMatrix', () => {
  test('the quarter turn about z gives {w: cos 45deg, z: +sin 45deg} (not the transpose)', () => {
    const q = rl.quatFromMatrix([
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ]);
    expect(q).toBeNear(Q(S, 0, 0, S), EXACT);
  });

  test('the identity gives {w: 1}', () => {
    expect(rl.quatFromMatrix(I3())).toBeNear(Q(1, 0, 0, 0), EXACT);
  });

  test('a general rotation gives its quaternion with w >= 0', () => {
    const q = rl.quatFromMatrix(R_GEN);
    expect(q).toBeNear(Q_GEN, TIGHT);
    expect(q.w).toBeGreaterThanOrEqual(0);
  });

  test('the representative with w >= 0 for rotations by more than a half turn', () => {
    for (const angle of [3.5, 5, 2 * PI - 0.1, -0.9, -3]) {
      const q = rl.quatFromMatrix(h.axisAngleMatrix(N, angle));
      expect(q.w).toBeGreaterThanOrEqual(0);
      expect(q).toBeNear(h.canonical(h.qAxisAngle(N, angle)), TIGHT);
      expect(h.qnorm(q)).toBeNear(1, TIGHT);
    }
  });

  test.each([
    ['x', h.diag(1, -1, -1), Q(0, 1, 0, 0)],
    ['y', h.diag(-1, 1, -1), Q(0, 0, 1, 0)],
    ['z', h.diag(-1, -1, 1), Q(0, 0, 0, 1)],
    ['(2, 3, 6)/7', h.halfTurnMatrix([2, 3, 6]), Q(0, 2 / 7, 3 / 7, 6 / 7)],
  ])('an exact half turn about %s gives w = 0 and the axis up to sign', (name, m, want) => {
    const q = rl.quatFromMatrix(m);
    expect(q.w).toBeGreaterThanOrEqual(0);
    expect(q).toBeQuatUpToSign(want, TIGHT);
  });

  test('beside a half turn (pi - 1e-8) w is small, positive and accurate', () => {
    const q = rl.quatFromMatrix(h.axisAngleMatrix(N, PI - 1e-8));
    expect(q.w).toBeGreaterThan(0);
    expect(q).toBeNear(h.qAxisAngle(N, PI - 1e-8), TIGHT);
  });

  test('beside the identity (1e-12 rad) the vector part keeps its digits', () => {
    const q = rl.quatFromMatrix(h.axisAngleMatrix(N, 1e-12));
    expect(q.w).toBeNear(1, EXACT);
    expect(h.qvec(q)).toBeNear(h.vscale(N, 5e-13), 5e-13 * 1e-9);
  });

  test('a matrix within the 1e-6 orthogonality tolerance is accepted and used as given', () => {
    // R diag(1 + d, 1, 1) has ||m^T m - I||_F = 2d + d^2.
    const m = h.mul(R_GEN, h.diag(1 + 2.5e-7, 1, 1));
    expect(h.orthogonalityError(m)).toBeLessThan(1e-6);
    const q = rl.quatFromMatrix(m);
    expect(q).toBeNear(Q_GEN, 1e-6);
  });
});

describe('matrixFromAxisAngle', () => {
  test('a quarter turn about z, with a non-unit axis', () => {
    const want = [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ];
    expect(rl.matrixFromAxisAngle([0, 0, 1], PI / 2)).toBeNear(want, EXACT);
    expect(rl.matrixFromAxisAngle([0, 0, 5], PI / 2)).toBeNear(want, EXACT);
  });

  test("a general axis and angle give Rodrigues' matrix (not its transpose)", () => {
    expect(rl.matrixFromAxisAngle([1, -2, 3], THETA)).toBeNear(R_GEN, TIGHT);
    expect(rl.matrixFromAxisAngle([0.001, -0.002, 0.003], THETA)).toBeNear(R_GEN, TIGHT);
  });

  test('any finite angle: negative, beyond pi, beyond 2 pi', () => {
    expect(rl.matrixFromAxisAngle([1, -2, 3], -THETA)).toBeNear(h.transpose(R_GEN), TIGHT);
    expect(rl.matrixFromAxisAngle([-1, 2, -3], -THETA)).toBeNear(R_GEN, TIGHT);
    expect(rl.matrixFromAxisAngle([1, -2, 3], THETA + 2 * PI)).toBeNear(R_GEN, 1e-13);
    expect(rl.matrixFromAxisAngle([1, -2, 3], 4)).toBeNear(h.axisAngleMatrix(N, 4), TIGHT);
    expect(rl.matrixFromAxisAngle([1, -2, 3], 100)).toBeNear(h.axisAngleMatrix(N, 100), 1e-13);
  });

  test('angle 0 gives the identity for any axis', () => {
    expect(rl.matrixFromAxisAngle([1, -2, 3], 0)).toBeNear(I3(), EXACT);
  });
});

describe('axisAngleFromMatrix', () => {
  test('a general rotation gives its unit axis and angle', () => {
    const { axis, angle } = rl.axisAngleFromMatrix(R_GEN);
    expect(angle).toBeNear(THETA, TIGHT);
    expect(axis).toBeNear(N, TIGHT);
  });

  test('the quarter turn about z has axis +z (not the transpose, -z)', () => {
    const { axis, angle } = rl.axisAngleFromMatrix([
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ]);
    expect(angle).toBeNear(PI / 2, EXACT);
    expect(axis).toBeNear([0, 0, 1], EXACT);
  });

  test('angles outside [0, pi] come back in [0, pi] with the axis flipped as needed', () => {
    let r = rl.axisAngleFromMatrix(h.axisAngleMatrix(N, -THETA));
    expect(r.angle).toBeNear(THETA, TIGHT);
    expect(r.axis).toBeNear(h.vscale(N, -1), TIGHT);
    r = rl.axisAngleFromMatrix(h.axisAngleMatrix(N, 4));
    expect(r.angle).toBeNear(2 * PI - 4, TIGHT);
    expect(r.axis).toBeNear(h.vscale(N, -1), TIGHT);
  });

  test('the identity: angle 0 and still a unit axis', () => {
    const { axis, angle } = rl.axisAngleFromMatrix(I3());
    expect(angle).toBe(0);
    expect(h.norm(axis)).toBeNear(1, EXACT);
  });

  test('beside the identity (1e-12 rad): angle and axis keep their digits', () => {
    const { axis, angle } = rl.axisAngleFromMatrix(h.axisAngleMatrix(N, 1e-12));
    expect(angle).toBeNear(1e-12, 1e-12 * 1e-12);
    expect(axis).toBeNear(N, 1e-12);
  });

  test('beside a half turn (pi - 1e-8): angle and axis are accurate', () => {
    const { axis, angle } = rl.axisAngleFromMatrix(h.axisAngleMatrix(N, PI - 1e-8));
    expect(angle).toBeNear(PI - 1e-8, TIGHT);
    expect(angle).toBeLessThanOrEqual(PI);
    expect(axis).toBeNear(N, 1e-12);
  });

  test.each([
    ['x', h.diag(1, -1, -1), [1, 0, 0]],
    ['y', h.diag(-1, 1, -1), [0, 1, 0]],
    ['z', h.diag(-1, -1, 1), [0, 0, 1]],
    ['(2, 3, 6)/7', h.halfTurnMatrix([2, 3, 6]), [2 / 7, 3 / 7, 6 / 7]],
  ])('an exact half turn about %s: angle pi, axis up to sign', (name, m, n) => {
    const { axis, angle } = rl.axisAngleFromMatrix(m);
    expect(angle).toBeNear(PI, EXACT);
    expect(angle).toBeLessThanOrEqual(PI);
    expect(Math.min(h.maxDiff(axis, n), h.maxDiff(axis, h.vscale(n, -1)))).toBeLessThanOrEqual(TIGHT);
  });
});

describe('quatFromAxisAngle', () => {
  test('a quarter turn about z, with a non-unit axis', () => {
    expect(rl.quatFromAxisAngle([0, 0, 1], PI / 2)).toBeNear(Q(S, 0, 0, S), EXACT);
    expect(rl.quatFromAxisAngle([0, 0, 7], PI / 2)).toBeNear(Q(S, 0, 0, S), EXACT);
  });

  test('a general axis and angle: (cos t/2, sin t/2 n)', () => {
    expect(rl.quatFromAxisAngle([1, -2, 3], THETA)).toBeNear(Q_GEN, TIGHT);
  });

  test('the representative with w >= 0 for any finite angle', () => {
    for (const angle of [(3 * PI) / 2, 4, 2 * PI + 0.5, -0.5, -4, 2 * PI]) {
      const q = rl.quatFromAxisAngle([1, -2, 3], angle);
      expect(q.w).toBeGreaterThanOrEqual(0);
      expect(q).toBeNear(h.canonical(h.qAxisAngle(N, angle)), 1e-13);
    }
  });

  test('a quarter turn written as 3 pi / 2 the other way round', () => {
    expect(rl.quatFromAxisAngle([0, 0, -1], (3 * PI) / 2)).toBeNear(Q(S, 0, 0, S), EXACT);
  });

  test('a tiny angle keeps its digits', () => {
    const q = rl.quatFromAxisAngle([1, -2, 3], 1e-12);
    expect(q.w).toBe(1);
    expect(h.qvec(q)).toBeNear(h.vscale(N, 5e-13), 5e-13 * 1e-12);
  });
});

describe('axisAngleFromQuat', () => {
  test('a general quaternion, also non-unit and with w < 0', () => {
    for (const q of [Q_GEN, h.qscale(Q_GEN, 4), h.qneg(Q_GEN), h.qscale(Q_GEN, -0.01)]) {
      const { axis, angle } = rl.axisAngleFromQuat(q);
      expect(angle).toBeNear(THETA, TIGHT);
      expect(axis).toBeNear(N, TIGHT);
    }
  });

  test('the identity: angle 0 and still a unit axis', () => {
    for (const q of [Q(1, 0, 0, 0), Q(-1, 0, 0, 0), Q(3, 0, 0, 0)]) {
      const { axis, angle } = rl.axisAngleFromQuat(q);
      expect(angle).toBe(0);
      expect(h.norm(axis)).toBeNear(1, EXACT);
    }
  });

  test('beside the identity (1e-12 rad) the angle is not lost to acos', () => {
    const { axis, angle } = rl.axisAngleFromQuat(h.qAxisAngle(N, 1e-12));
    expect(angle).toBeNear(1e-12, 1e-12 * 1e-12);
    expect(axis).toBeNear(N, TIGHT);
  });

  test('beside a half turn (pi - 1e-8)', () => {
    const { axis, angle } = rl.axisAngleFromQuat(h.qAxisAngle(N, PI - 1e-8));
    expect(angle).toBeNear(PI - 1e-8, TIGHT);
    expect(axis).toBeNear(N, TIGHT);
  });

  test('an exact half turn: angle pi (not more), axis up to sign', () => {
    for (const q of [Q(0, 0.6, 0, 0.8), Q(-0, -0.6, 0, -0.8)]) {
      const { axis, angle } = rl.axisAngleFromQuat(q);
      expect(angle).toBeNear(PI, EXACT);
      expect(angle).toBeLessThanOrEqual(PI);
      expect(Math.min(h.maxDiff(axis, [0.6, 0, 0.8]), h.maxDiff(axis, [-0.6, 0, -0.8]))).toBeLessThanOrEqual(EXACT);
    }
  });

  test('beyond a half turn (w < 0 of a unit quaternion for 3 pi/2) comes back in [0, pi]', () => {
    const { axis, angle } = rl.axisAngleFromQuat(h.qAxisAngle([0, 0, 1], (3 * PI) / 2));
    expect(angle).toBeNear(PI / 2, TIGHT);
    expect(axis).toBeNear([0, 0, -1], TIGHT);
  });
});

describe('rotation vectors', () => {
  const V = [0.3, -0.4, 1.2];

  test('quatFromRotvec: a quarter turn about z', () => {
    expect(rl.quatFromRotvec([0, 0, PI / 2])).toBeNear(Q(S, 0, 0, S), EXACT);
  });

  test('quatFromRotvec: the zero vector is the identity (not a direction)', () => {
    expect(rl.quatFromRotvec([0, 0, 0])).toBeNear(Q(1, 0, 0, 0), 0);
  });

  test('quatFromRotvec: a general vector is (cos |v|/2, sin(|v|/2) v/|v|)', () => {
    expect(rl.quatFromRotvec(V)).toBeNear(h.qAxisAngle(V, h.norm(V)), TIGHT);
  });

  test('quatFromRotvec: a tiny vector keeps its digits', () => {
    const v = [1e-12, -2e-12, 3e-12];
    const q = rl.quatFromRotvec(v);
    expect(q.w).toBe(1);
    expect(h.qvec(q)).toBeNear(h.vscale(v, 0.5), 1e-12 * 1e-12);
  });

  test('quatFromRotvec: longer than pi still gives w >= 0', () => {
    for (const len of [4, 2 * PI, 7, 10]) {
      const v = h.vscale(N, len);
      const q = rl.quatFromRotvec(v);
      expect(q.w).toBeGreaterThanOrEqual(0);
      expect(q).toBeNear(h.canonical(h.qAxisAngle(N, len)), 1e-13);
    }
  });

  test('rotvecFromQuat: general, non-unit, and w < 0', () => {
    const q = h.qAxisAngle(V, h.norm(V));
    expect(rl.rotvecFromQuat(q)).toBeNear(V, TIGHT);
    expect(rl.rotvecFromQuat(h.qscale(q, 2.5))).toBeNear(V, TIGHT);
    expect(rl.rotvecFromQuat(h.qneg(q))).toBeNear(V, TIGHT);
  });

  test('rotvecFromQuat at exact half turns: length at most pi by Math.hypot, and next to the exact vector', () => {
    let s = 7;
    const rand = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
    for (let n = 0; n < 2000; n++) {
      const k = [rand(), rand(), rand()];
      const len = Math.hypot(...k);
      const u = k.map((c) => c / len);
      const r = rl.rotvecFromQuat(Q(0, k[0], k[1], k[2]));
      expect(Math.hypot(...r)).toBeLessThanOrEqual(Math.PI);
      expect(Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])).toBeLessThanOrEqual(Math.PI);
      const off = Math.min(h.maxDiff(r, h.vscale(u, PI)), h.maxDiff(r, h.vscale(u, -PI)));
      expect(off).toBeLessThanOrEqual(2e-15);
    }
  });

  test('rotvecFromQuat: the identity is the zero vector', () => {
    expect(rl.rotvecFromQuat(Q(1, 0, 0, 0))).toBeNear([0, 0, 0], 0);
    expect(rl.rotvecFromQuat(Q(-2, 0, 0, 0))).toBeNear([0, 0, 0], 0);
  });

  test('rotvecFromQuat: tiny, beside pi, exact pi and beyond pi', () => {
    expect(rl.rotvecFromQuat(h.qAxisAngle(N, 1e-12))).toBeNear(h.vscale(N, 1e-12), 1e-12 * 1e-12);
    expect(rl.rotvecFromQuat(h.qAxisAngle(N, PI - 1e-8))).toBeNear(h.vscale(N, PI - 1e-8), TIGHT);
    const half = rl.rotvecFromQuat(Q(0, 0.6, 0, 0.8));
    expect(Math.min(h.maxDiff(half, [0.6 * PI, 0, 0.8 * PI]), h.maxDiff(half, [-0.6 * PI, 0, -0.8 * PI]))).toBeLessThanOrEqual(EXACT * 4);
    expect(h.norm(half)).toBeLessThanOrEqual(PI + 1e-15);
    const beyond = rl.rotvecFromQuat(h.qAxisAngle(N, 4));
    expect(beyond).toBeNear(h.vscale(N, 4 - 2 * PI), TIGHT);
  });

  test('matrixFromRotvec: known, general, zero, tiny, long', () => {
    expect(rl.matrixFromRotvec([0, 0, PI / 2])).toBeNear(h.Rz(PI / 2), EXACT);
    expect(rl.matrixFromRotvec(V)).toBeNear(h.rotvecMatrix(V), TIGHT);
    expect(rl.matrixFromRotvec([0, 0, 0])).toBeNear(I3(), 0);
    const tiny = [1e-12, -2e-12, 3e-12];
    expect(rl.matrixFromRotvec(tiny)).toBeNear(h.rotvecMatrix(tiny), 1e-24);
    expect(rl.matrixFromRotvec(h.vscale(N, 10))).toBeNear(h.axisAngleMatrix(N, 10), 1e-13);
  });

  test('rotvecFromMatrix: known, general, identity, tiny', () => {
    expect(rl.rotvecFromMatrix(h.Rz(PI / 2))).toBeNear([0, 0, PI / 2], EXACT);
    expect(rl.rotvecFromMatrix(h.rotvecMatrix(V))).toBeNear(V, TIGHT);
    expect(rl.rotvecFromMatrix(I3())).toBeNear([0, 0, 0], 0);
    const tiny = [1e-12, -2e-12, 3e-12];
    expect(rl.rotvecFromMatrix(h.rotvecMatrix(tiny))).toBeNear(tiny, 1e-24);
  });

  test('rotvecFromMatrix: longer than pi comes back with length 2 pi - |v|, reversed', () => {
    expect(rl.rotvecFromMatrix(h.axisAngleMatrix(N, 4))).toBeNear(h.vscale(N, 4 - 2 * PI), TIGHT);
  });

  test('rotvecFromMatrix: beside pi and at exact pi, length <= pi', () => {
    const near = rl.rotvecFromMatrix(h.axisAngleMatrix(N, PI - 1e-8));
    expect(near).toBeNear(h.vscale(N, PI - 1e-8), 1e-12);
    for (const [m, n] of [
      [h.diag(1, -1, -1), [1, 0, 0]],
      [h.halfTurnMatrix([2, 3, 6]), [2 / 7, 3 / 7, 6 / 7]],
    ]) {
      const v = rl.rotvecFromMatrix(m);
      expect(Math.min(h.maxDiff(v, h.vscale(n, PI)), h.maxDiff(v, h.vscale(n, -PI)))).toBeLessThanOrEqual(TIGHT);
      expect(h.norm(v)).toBeLessThanOrEqual(PI + 1e-15);
    }
  });
});

describe("the lecture's numbers", () => {
  test('intrinsic ZYX [72deg, 45deg, 60deg] is a rotation of 81.11deg about (0.275, 0.830, 0.485)', () => {
    const d = h.DEG;
    const m = rl.matrixFromEuler('ZYX', [72 * d, 45 * d, 60 * d]);
    for (const { axis, angle } of [rl.axisAngleFromMatrix(m), rl.axisAngleFromQuat(rl.quatFromEuler('ZYX', [72 * d, 45 * d, 60 * d]))]) {
      expect(angle / d).toBeNear(81.11, 0.005);
      expect(axis).toBeNear([0.275, 0.83, 0.485], 0.0005);
    }
  });
});
