'use strict';
// The angular-velocity model (web/widgets/angvel/model.js) against the wasm
// core: the lecture's example, q1 = −q0 (the same orientation, ω = 0) and
// next to it, the far side of the sphere, the half turn and next to it, and
// the settings.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/angvel/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const DEG = Math.PI / 180;
const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const close = (v, w, digits = 14) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));
const H = Math.SQRT1_2;
const q0 = { w: H, x: H, y: 0, z: 0 };
const neg = (q) => ({ w: -q.w, x: -q.x, y: -q.y, z: -q.z });
// q0 turned about z in world axes, by exp(angle z / 2) as written (w < 0 past 180°).
const aboutZ = (angle) => rl.quatMultiply({ w: Math.cos(angle / 2), x: 0, y: 0, z: Math.sin(angle / 2) }, q0);

test('the lecture example: 90° about z in 0.5 s, ω = (0, 0, 180°/s), ω_b = R0ᵀ ω = (0, 180°/s, 0)', () => {
  const r = model.compute(rl, q0, { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }, 0.5);
  expect(r.kind).toBe('general');
  close(r.w.world, [0, 0, Math.PI]);
  close(r.w.body, [0, Math.PI, 0]);
  close(r.check, r.w.body);
  expect(r.w.angle).toBeCloseTo(90 * DEG, 14);
  expect(r.speed).toBeCloseTo(Math.PI, 14);
  expect(r.sketch.map((it) => `${it.kind}:${it.cls}`)).toEqual([
    'arrow:a',
    'arrow:b',
    'arrow:c',
    'dot:d',
    'arrow:a',
    'arrow:b',
    'arrow:c',
    'dot:d',
    'arrow:i',
  ]);
});

test('q1 = −q0: the same orientation, ω = 0 exactly, and no ω arrow; next to it, a tiny ω on the short arc', () => {
  const r = model.compute(rl, q0, neg(q0), 1);
  expect(r.kind).toBe('still');
  expect(r.w.world.map(Math.abs)).toEqual([0, 0, 0]);
  expect(r.w.angle).toBe(0);
  expect(r.sketch.some((it) => it.cls === 'i')).toBe(false);
  // −q0 turned by 1e-7 rad more about z: q0 · q1 < 0, the core goes to −q1;
  // θ = 1e-7 shows as 0 at 6 digits, 1e-6 does not.
  const near = model.compute(rl, q0, neg(aboutZ(1e-7)), 2);
  expect(near.kind).toBe('still');
  close(near.w.world, [0, 0, 0.5e-7], 16);
  expect(near.w.world[2] / 0.5e-7).toBeCloseTo(1, 7);
  expect(model.compute(rl, q0, neg(aboutZ(1e-6)), 2).kind).toBe('far-side');
  const far = model.compute(rl, q0, neg(aboutZ(0.3)), 2);
  expect(far.kind).toBe('far-side');
  close(far.w.world, [0, 0, 0.15], 14);
});

test("a half turn apart: ω has its length, its sign is rounding's; next to it, ω follows the shorter way", () => {
  const r = model.compute(rl, q0, aboutZ(Math.PI), 1);
  expect(r.kind).toBe('half-turn');
  expect(Math.abs(r.w.world[2])).toBeCloseTo(Math.PI, 14);
  const before = model.compute(rl, q0, aboutZ(Math.PI - 1e-3), 1);
  expect(before.kind).toBe('general');
  close(before.w.world, [0, 0, Math.PI - 1e-3], 12);
  const after = model.compute(rl, q0, aboutZ(Math.PI + 1e-3), 1);
  expect(after.kind).toBe('far-side');
  close(after.w.world, [0, 0, -(Math.PI - 1e-3)], 12);
});

test('the core names the argument it refuses: q0, q1, dt', () => {
  const one = { w: 1, x: 0, y: 0, z: 0 };
  const zero = { w: 0, x: 0, y: 0, z: 0 };
  expect(model.compute(rl, zero, one, 1)).toMatchObject({ ok: false, input: 'q0' });
  expect(model.compute(rl, one, zero, 1)).toMatchObject({ ok: false, input: 'q1' });
  expect(model.compute(rl, one, one, 0)).toMatchObject({ ok: false, input: 'dt' });
});

test('settings: ends as any rotation, dt positive; getState writes rotation vectors', () => {
  const s = settings('from=quat:0,0,0,1&to=rotvec:0,90,0&dt=0.1');
  const start = model.startState(rl, s);
  expect(start.from).toEqual({ w: '0', x: '0', y: '0', z: '1' });
  expect(start.dt).toBe('0.1');
  close(
    ['w', 'x', 'y', 'z'].map((c) => Number(start.to[c])),
    [H, 0, H, 0],
    15,
  );
  const bad = settings('from=<b>&dt=-1');
  expect(model.startState(rl, bad)).toEqual(model.PRESET);
  expect(bad.ignored[0]).toMatch(/^from: /);
  expect(bad.ignored[1]).toBe('dt: dt must be a positive number of seconds');
  expect(model.stateOf(rl, model.PRESET, true)).toEqual([]);
  expect(model.stateOf(rl, { ...model.PRESET, from: { w: '0', x: '0', y: '0', z: '1' }, dt: '1' }, true)).toEqual([
    ['from', 'rotvec:0,0,180'],
    ['dt', '1'],
  ]);
});
