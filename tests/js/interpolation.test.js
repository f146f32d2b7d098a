'use strict';
// Contract v1, "Interpolation": slerp, nlerp and interpolate with all seven
// methods. q0, q1 are rotations (normalised first); interpolation returns the
// algebraic result, unchanged (no flip to w >= 0).

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, Q, I3 } = h;
const S = Math.SQRT1_2;
const EXACT = 1e-15;
const TIGHT = 1e-14;
const METHODS = ['matrix-lerp', 'euler-lerp', 'rotvec-lerp', 'rotvec-offset', 'quat-lerp', 'nlerp', 'slerp'];

const lerp = (a, b, t) => a.map((x, i) => (1 - t) * x + t * b[i]);
const qlerp = (a, b, t) => Q((1 - t) * a.w + t * b.w, (1 - t) * a.x + t * b.x, (1 - t) * a.y + t * b.y, (1 - t) * a.z + t * b.z);
// Reference slerp of unit quaternions on the shorter arc.
function refSlerp(q0, q1, t) {
  const b = h.qdot(q0, q1) < 0 ? h.qneg(q1) : q1;
  const theta = Math.acos(Math.min(1, h.qdot(q0, b)));
  const s = Math.sin(theta);
  const a0 = Math.sin((1 - t) * theta) / s,
    a1 = Math.sin(t * theta) / s;
  return Q(a0 * q0.w + a1 * b.w, a0 * q0.x + a1 * b.x, a0 * q0.y + a1 * b.y, a0 * q0.z + a1 * b.z);
}

const QZ90 = Q(S, 0, 0, S);
const QZ45 = Q(Math.cos(PI / 8), 0, 0, Math.sin(PI / 8));
const Q0 = h.qAxisAngle([1, -2, 3], 0.9);
const Q1 = h.qAxisAngle([-2, 0.5, 1], 2.0);

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

describe('slerp', () => {
  test('halfway from the identity to a quarter turn about z is an eighth turn about z', () => {
    expect(rl.slerp(Q(1, 0, 0, 0), QZ90, 0.5)).toBeNear(QZ45, EXACT);
  });

  test('matches the reference formula inside and outside [0, 1]', () => {
    for (const t of [0.1, 0.25, 0.5, 0.9, -0.5, 1.5, 2]) {
      expect(rl.slerp(Q0, Q1, t)).toBeNear(refSlerp(Q0, Q1, t), TIGHT);
    }
  });

  test('is exact at both ends', () => {
    expect(rl.slerp(Q0, Q1, 0)).toBeNear(Q0, EXACT);
    expect(rl.slerp(Q0, Q1, 1)).toBeNear(Q1, EXACT);
  });

  test('constant angular speed: the angle travelled is t times the whole angle', () => {
    const whole = h.quatAngleBetween(Q0, Q1);
    for (let k = 0; k <= 10; k++) {
      const t = k / 10;
      const s = rl.slerp(Q0, Q1, t);
      expect(h.quatAngleBetween(Q0, s)).toBeNear(t * whole, TIGHT);
      expect(h.quatAngleBetween(s, Q1)).toBeNear((1 - t) * whole, TIGHT);
    }
  });

  test('the shorter arc: q1 is negated when q0 . q1 < 0, so t = 1 gives -q1', () => {
    const far = h.qneg(Q1);
    expect(h.qdot(Q0, far)).toBeLessThan(0);
    for (const t of [0.25, 0.5, 0.75]) expect(rl.slerp(Q0, far, t)).toBeNear(rl.slerp(Q0, Q1, t), TIGHT);
    expect(rl.slerp(Q0, far, 1)).toBeNear(Q1, EXACT);
    const mid = rl.slerp(Q0, far, 0.5);
    expect(h.quatAngleBetween(Q0, mid)).toBeNear(h.quatAngleBetween(Q0, Q1) / 2, TIGHT);
  });

  test('the algebraic result: no flip to w >= 0', () => {
    const q0 = Q(-1, 0, 0, 0);
    const q1 = h.qneg(h.qAxisAngle([0, 0, 1], 0.2));
    const r = rl.slerp(q0, q1, 0.5);
    expect(r.w).toBeLessThan(0);
    expect(r).toBeNear(h.qneg(h.qAxisAngle([0, 0, 1], 0.1)), EXACT);
  });

  test('normalises both quaternions first', () => {
    expect(rl.slerp(h.qscale(Q0, 3), h.qscale(Q1, 0.25), 0.3)).toBeNear(refSlerp(Q0, Q1, 0.3), TIGHT);
  });

  test('stable when q0 = q1 and when q0 is within 1e-12 of q1', () => {
    for (const t of [0, 0.5, 1, 2]) expect(rl.slerp(Q0, Q0, t)).toBeNear(Q0, EXACT);
    const q1 = h.qmul(Q0, h.qAxisAngle([0, 1, 0], 1e-12));
    const mid = rl.slerp(Q0, q1, 0.5);
    expect(mid).toBeNear(h.qmul(Q0, h.qAxisAngle([0, 1, 0], 5e-13)), EXACT);
    expect(h.qnorm(mid)).toBeNear(1, EXACT);
  });

  test('q1 = -q0 is the same rotation: the shorter arc has length 0', () => {
    for (const t of [0, 0.5, 1]) expect(rl.slerp(Q0, h.qneg(Q0), t)).toBeNear(Q0, EXACT);
    const q1 = h.qneg(h.qmul(Q0, h.qAxisAngle([0, 1, 0], 1e-12)));
    expect(rl.slerp(Q0, q1, 0.5)).toBeNear(h.qmul(Q0, h.qAxisAngle([0, 1, 0], 5e-13)), EXACT);
  });

  test('when q0 . q1 = 0 exactly, either arc is right', () => {
    const r = rl.slerp(Q(1, 0, 0, 0), Q(0, 0, 0, 1), 0.5);
    expect(h.qnorm(r)).toBeNear(1, EXACT);
    const { axis, angle } = rl.axisAngleFromQuat(r);
    expect(angle).toBeNear(PI / 2, TIGHT);
    expect(Math.abs(axis[2])).toBeNear(1, TIGHT);
  });
});

describe('nlerp', () => {
  test('at t = 0.5 it meets slerp; elsewhere it is the normalised chord', () => {
    expect(rl.nlerp(Q(1, 0, 0, 0), QZ90, 0.5)).toBeNear(QZ45, EXACT);
    for (const t of [0.25, 0.8, -0.5, 1.5]) {
      expect(rl.nlerp(Q0, Q1, t)).toBeNear(h.qunit(qlerp(Q0, Q1, t)), TIGHT);
    }
  });

  test('normalises both quaternions first (the weights are not the input lengths)', () => {
    expect(rl.nlerp(Q(10, 0, 0, 0), QZ90, 0.5)).toBeNear(QZ45, EXACT);
  });

  test('takes the shorter arc', () => {
    expect(rl.nlerp(Q0, h.qneg(Q1), 0.3)).toBeNear(h.qunit(qlerp(Q0, Q1, 0.3)), TIGHT);
  });

  test('the algebraic result: no flip to w >= 0', () => {
    const r = rl.nlerp(Q(-1, 0, 0, 0), h.qneg(h.qAxisAngle([0, 0, 1], 0.2)), 0.5);
    expect(r.w).toBeLessThan(0);
    expect(r).toBeNear(h.qneg(h.qAxisAngle([0, 0, 1], 0.1)), EXACT);
  });

  test('ends and unit length', () => {
    expect(rl.nlerp(Q0, Q1, 0)).toBeNear(Q0, EXACT);
    expect(rl.nlerp(Q0, Q1, 1)).toBeNear(Q1, EXACT);
    expect(h.qnorm(rl.nlerp(Q0, Q1, 0.37))).toBeNear(1, EXACT);
  });
});

describe('interpolate', () => {
  const R0 = h.quatMatrix(Q0);
  const R1 = h.quatMatrix(Q1);

  test('matrix-lerp: (1 - t) R0 + t R1, not re-orthonormalised', () => {
    const r = rl.interpolate('matrix-lerp', Q0, Q1, 0.3);
    expect(r.matrix).toBeNear(h.madd(h.mscale(R0, 0.7), h.mscale(R1, 0.3)), TIGHT);
    expect(r.isRotation).toBe(false);
    expect(rl.interpolate('matrix-lerp', Q0, Q1, 0).isRotation).toBe(true);
    expect(rl.interpolate('matrix-lerp', Q0, Q1, 0).matrix).toBeNear(R0, TIGHT);
    expect(rl.interpolate('matrix-lerp', Q0, Q1, 1).matrix).toBeNear(R1, TIGHT);
  });

  describe.each([
    ['XYZ', [0.1, 0.2, 0.3], [0.5, -0.4, 1.0]],
    ['zyx', [0.1, 0.2, 0.3], [0.5, -0.4, 1.0]],
    ['ZXZ', [0.1, 0.5, 0.3], [2.5, 1.4, -1.0]],
  ])('euler-lerp in %s', (seq, e0, e1) => {
    const q0 = h.eulerQuat(seq, e0),
      q1 = h.eulerQuat(seq, e1);
    test('interpolates the Euler angles of seq component-wise', () => {
      for (const t of [0, 0.3, 0.5, 1]) {
        const r = rl.interpolate('euler-lerp', q0, q1, t, seq);
        expect(r.matrix).toBeNear(h.eulerMatrix(seq, lerp(e0, e1, t)), 1e-13);
        expect(r.isRotation).toBe(true);
      }
    });
    test('the quaternion signs do not matter', () => {
      const r = rl.interpolate('euler-lerp', h.qneg(q0), h.qscale(q1, -2), 0.3, seq);
      expect(r.matrix).toBeNear(h.eulerMatrix(seq, lerp(e0, e1, 0.3)), 1e-13);
    });
  });

  test("euler-lerp: seq defaults to 'XYZ' and changes the result", () => {
    const q0 = h.eulerQuat('XYZ', [0.1, 0.2, 0.3]),
      q1 = h.eulerQuat('XYZ', [0.5, -0.4, 1.0]);
    const byDefault = rl.interpolate('euler-lerp', q0, q1, 0.5);
    expect(byDefault.matrix).toBeNear(rl.interpolate('euler-lerp', q0, q1, 0.5, 'XYZ').matrix, 0);
    expect(byDefault.matrix).not.toBeNear(rl.interpolate('euler-lerp', q0, q1, 0.5, 'ZYX').matrix, 1e-6);
  });

  test('rotvec-lerp: interpolates the rotation vectors component-wise', () => {
    const v0 = [0.3, -0.2, 0.1],
      v1 = [-1, 0.5, 2];
    const q0 = h.qAxisAngle(v0, h.norm(v0)),
      q1 = h.qAxisAngle(v1, h.norm(v1));
    for (const t of [0, 0.3, 0.5, 1]) {
      const r = rl.interpolate('rotvec-lerp', q0, h.qneg(q1), t);
      expect(r.matrix).toBeNear(h.rotvecMatrix(lerp(v0, v1, t)), 1e-13);
      expect(r.isRotation).toBe(true);
    }
  });

  test('rotvec-offset: R0 exp(t log(R0^T R1)), the geodesic', () => {
    const w = [0.4, -1.1, 0.7];
    const q1 = h.qmul(Q0, h.qAxisAngle(w, h.norm(w)));
    for (const t of [0, 0.3, 0.5, 1, 1.5]) {
      const r = rl.interpolate('rotvec-offset', Q0, q1, t);
      expect(r.matrix).toBeNear(h.mul(R0, h.rotvecMatrix(h.vscale(w, t))), 1e-13);
      expect(r.matrix).toBeNear(h.quatMatrix(refSlerp(Q0, q1, t)), 1e-13);
      expect(r.isRotation).toBe(true);
    }
  });

  test('quat-lerp: the matrix of the normalised chord, and the chord length as norm', () => {
    for (const t of [0, 0.3, 0.5, 1]) {
      const p = qlerp(Q0, Q1, t);
      const r = rl.interpolate('quat-lerp', Q0, Q1, t);
      expect(r.matrix).toBeNear(h.quatMatrix(p), 1e-13);
      expect(r.isRotation).toBe(true);
      expect(r.norm).toBeNear(h.qnorm(p), TIGHT);
    }
  });

  test('quat-lerp: identity to a quarter turn about z has norm cos(22.5deg) halfway', () => {
    const r = rl.interpolate('quat-lerp', Q(1, 0, 0, 0), QZ90, 0.5);
    expect(r.norm).toBeNear(Math.cos(PI / 8), EXACT);
    expect(r.matrix).toBeNear(h.Rz(PI / 4), EXACT);
  });

  test('quat-lerp: on the shorter arc, and the inputs are normalised first', () => {
    const r = rl.interpolate('quat-lerp', Q(1, 0, 0, 0), h.qneg(QZ90), 0.5);
    expect(r.norm).toBeNear(Math.cos(PI / 8), EXACT);
    expect(r.matrix).toBeNear(h.Rz(PI / 4), EXACT);
    const s = rl.interpolate('quat-lerp', Q(4, 0, 0, 0), h.qscale(QZ90, 0.5), 0.5);
    expect(s.norm).toBeNear(Math.cos(PI / 8), EXACT);
  });

  test('nlerp and slerp: the matrices of rl.nlerp and rl.slerp', () => {
    for (const t of [0, 0.3, 0.5, 1]) {
      const n = rl.interpolate('nlerp', Q0, Q1, t);
      expect(n.matrix).toBeNear(h.quatMatrix(h.qunit(qlerp(Q0, Q1, t))), 1e-13);
      expect(n.isRotation).toBe(true);
      const s = rl.interpolate('slerp', Q0, h.qneg(Q1), t);
      expect(s.matrix).toBeNear(h.quatMatrix(refSlerp(Q0, Q1, t)), 1e-13);
      expect(s.isRotation).toBe(true);
    }
  });

  test('every method normalises q0 and q1 first', () => {
    for (const method of METHODS) {
      for (const t of [0, 0.4, 1]) {
        const unitResult = rl.interpolate(method, Q0, Q1, t);
        const scaled = rl.interpolate(method, h.qscale(Q0, 5), h.qscale(Q1, 0.02), t);
        expect(scaled.matrix).toBeNear(unitResult.matrix, 1e-13);
        expect(scaled.isRotation).toBe(unitResult.isRotation);
        if (method === 'quat-lerp') expect(scaled.norm).toBeNear(unitResult.norm, 1e-14);
      }
    }
  });

  test('every method is exact at both ends', () => {
    for (const method of METHODS) {
      expect(rl.interpolate(method, Q0, Q1, 0).matrix).toBeNear(R0, 1e-13);
      expect(rl.interpolate(method, Q0, Q1, 1).matrix).toBeNear(R1, 1e-13);
    }
  });

  test('every method has isRotation by the checkMatrix rule', () => {
    for (const method of METHODS) {
      for (const t of [0.2, 0.5, 0.8]) {
        const r = rl.interpolate(method, Q0, Q1, t);
        expect(r.isRotation).toBe(rl.checkMatrix(r.matrix).isRotation);
        expect(r.isRotation).toBe(method !== 'matrix-lerp');
      }
    }
  });

  describe("the lecture's example: R_y(-90deg) to R_y(+90deg), halfway", () => {
    const qa = Q(S, 0, -S, 0),
      qb = Q(S, 0, S, 0);
    const ry180 = h.diag(-1, 1, -1);
    const identityOrHalfTurn = (m) => Math.min(h.maxDiff(m, I3()), h.maxDiff(m, ry180));

    test('matrix-lerp gives diag(0, 1, 0), which is not a rotation', () => {
      const r = rl.interpolate('matrix-lerp', qa, qb, 0.5);
      expect(r.matrix).toBeNear(h.diag(0, 1, 0), EXACT);
      expect(r.isRotation).toBe(false);
      expect(rl.checkMatrix(r.matrix).determinant).toBeNear(0, EXACT);
    });

    test('euler-lerp (XYZ, both ends gimbal-locked) and rotvec-lerp give the identity', () => {
      for (const method of ['euler-lerp', 'rotvec-lerp']) {
        const r = rl.interpolate(method, qa, qb, 0.5);
        expect(r.matrix).toBeNear(I3(), 1e-12);
        expect(r.isRotation).toBe(true);
      }
    });

    test('the half-turn-apart methods give one of the two equally short answers', () => {
      // q0 . q1 = 0 exactly and R0^T R1 is a half turn: either arc is right.
      for (const method of ['rotvec-offset', 'quat-lerp', 'nlerp', 'slerp']) {
        const r = rl.interpolate(method, qa, qb, 0.5);
        expect(identityOrHalfTurn(r.matrix)).toBeLessThanOrEqual(1e-12);
        expect(r.isRotation).toBe(true);
      }
      expect(rl.interpolate('quat-lerp', qa, qb, 0.5).norm).toBeNear(S, EXACT);
    });
  });
});
