'use strict';
// rl.playground.rotvecPaths and rotvecLerp's apart: the two ways of
// interpolating rotation vectors over the whole path (what the rotvecinterp
// widget prints and draws), against rotvecLerp itself and the helpers'
// independent quaternions.

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { DEG } = h;
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const qOf = (r) => {
  const t = h.norm(r);
  return t === 0 ? h.Q(1, 0, 0, 0) : h.qAxisAngle(r, t);
};

test('the lecture example: component-wise turns 340° the long way, the offset 20°, both at constant speed', () => {
  const p = rl.playground.rotvecPaths([0, 0, 170 * DEG], [0, 0, -170 * DEG]);
  expect(p.componentWise.turned).toBeCloseTo(340 * DEG, 12);
  expect(p.offset.turned).toBeCloseTo(20 * DEG, 12);
  for (const path of [p.componentWise, p.offset]) {
    expect(path.speedMin).toBeCloseTo(path.turned, 9);
    expect(path.speedMax).toBeCloseTo(path.turned, 9);
    expect(path.points).toHaveLength(129);
  }
});

test('the offset path turns the angle between R0 and R1 at one speed; component-wise does not keep its speed', () => {
  const r0 = [2.5, 0.3, 0];
  const r1 = [-0.4, 0.2, 2.6];
  const p = rl.playground.rotvecPaths(r0, r1, { samples: 65 });
  expect(p.offset.turned).toBeCloseTo(h.quatAngleBetween(qOf(r0), qOf(r1)), 12);
  expect(p.offset.speedMax - p.offset.speedMin).toBeLessThan(1e-12);
  expect(p.componentWise.speedMax - p.componentWise.speedMin).toBeGreaterThan(0.01);
  expect(p.componentWise.speedMin).toBeLessThanOrEqual(p.componentWise.turned);
  expect(p.componentWise.speedMax).toBeGreaterThanOrEqual(p.componentWise.turned);
});

test('the points are the probe carried by rotvecLerp’s rotations; the probe is a unit vector perpendicular to the axis of R1 R0ᵀ', () => {
  const r0 = [0.2, -1.1, 0.4];
  const r1 = [1.5, 0.9, -0.7];
  const n = 9;
  const p = rl.playground.rotvecPaths(r0, r1, { samples: n });
  const rel = h.qmul(qOf(r1), h.qconj(qOf(r0)));
  expect(h.norm(p.probe)).toBeCloseTo(1, 15);
  expect(h.dot(p.probe, h.qvec(rel))).toBeCloseTo(0, 14);
  for (let i = 0; i < n; i++) {
    const s = rl.playground.rotvecLerp(r0, r1, i / (n - 1));
    expect(h.maxDiff(p.componentWise.points[i], h.qrotate(qOf(s.componentWise), p.probe))).toBeLessThan(1e-14);
    expect(h.maxDiff(p.offset.points[i], h.qrotate(qOf(s.offset), p.probe))).toBeLessThan(1e-14);
  }
});

test('rotvecLerp’s apart is the angle between the two rotations at t', () => {
  const r0 = [0, 0, 170 * DEG];
  const r1 = [0, 0, -170 * DEG];
  for (const t of [0, 0.25, 0.5, 1]) {
    const s = rl.playground.rotvecLerp(r0, r1, t);
    expect(s.apart).toBeCloseTo(h.quatAngleBetween(qOf(s.componentWise), qOf(s.offset)), 12);
  }
  expect(rl.playground.rotvecLerp(r0, r1, 0.5).apart).toBeCloseTo(Math.PI, 12);
});

test('bad arguments throw an Error with code and params, and the module keeps working', () => {
  const bad = (f, code, argument) => {
    let e = null;
    try {
      f();
    } catch (x) {
      e = x;
    }
    expect(e).toBeInstanceOf(Error);
    expect(e.code).toBe(code);
    expect(e.params.argument).toBe(argument);
  };
  bad(() => rl.playground.rotvecPaths([NaN, 0, 0], [0, 0, 1]), 'NOT_FINITE', 'r0[0]');
  bad(() => rl.playground.rotvecPaths([0, 0, 0], [0, 0, 1], { samples: 1 }), 'OUT_OF_RANGE', 'options.samples');
  bad(() => rl.playground.rotvecPaths([0, 0, 0], [0, 0, 1], { samples: 2.5 }), 'OUT_OF_RANGE', 'options.samples');
  bad(() => rl.playground.rotvecPaths([0, 0, 0], [0, 0, 1], { samples: NaN }), 'NOT_FINITE', 'options.samples');
  bad(() => rl.playground.rotvecPaths([0, 0], [0, 0, 1]), 'WRONG_TYPE', 'r0');
  expect(rl.playground.rotvecPaths([0, 0, 0], [0, 0, 1], { samples: 2 }).offset.points).toHaveLength(2);
});

test('each function with a list in its result reads its own list (interpolationCurve next to rotvecPaths)', () => {
  const p = rl.playground.rotvecPaths([0, 0, 0], [0, 0, 1], { samples: 5 });
  const curve = rl.playground.interpolationCurve('slerp', { w: 1, x: 0, y: 0, z: 0 }, { w: 0, x: 0, y: 0, z: 1 }, { samples: 7 });
  expect(curve).toHaveLength(7);
  expect(curve[6].t).toBe(1);
  expect(p.offset.points[4][0]).toBeCloseTo(Math.cos(1), 15);
});
