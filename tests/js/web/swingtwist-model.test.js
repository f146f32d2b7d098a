'use strict';
// The swing–twist model (web/widgets/swingtwist/model.js) against the wasm
// core: the lecture's example, the half-turn swing where the twist is
// undefined and next to it (where the twist is determined but jumps), a
// pure twist and a pure swing, and the settings.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/swingtwist/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const DEG = Math.PI / 180;
const H = Math.SQRT1_2;
const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const quat = (q) => [q.w, q.x, q.y, q.z];
const close = (v, w, digits = 14) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));
const Z = [0, 0, 1];

test('the lecture example: 90° about z, then 90° about x, split about z into those two', () => {
  const r = model.compute(rl, { w: 0.5, x: 0.5, y: -0.5, z: 0.5 }, Z);
  expect(r.kind).toBe('general');
  close(quat(r.s.twist), [H, 0, 0, H]);
  close(quat(r.s.swing), [H, H, 0, 0]);
  expect(r.s.twistAngle).toBeCloseTo(90 * DEG, 14);
  expect(r.s.swingAngle).toBeCloseTo(90 * DEG, 14);
  close(quat(r.check), [0.5, 0.5, -0.5, 0.5]);
  // The axis need not be unit.
  close(quat(model.compute(rl, { w: 0.5, x: 0.5, y: -0.5, z: 0.5 }, [0, 0, 5]).s.twist), [H, 0, 0, H]);
  expect(r.sketch.filter((it) => it.kind === 'path')).toHaveLength(2);
});

test('the swing a half turn: the twist is undefined, the core gives the identity and q as the swing', () => {
  const r = model.compute(rl, { w: 0, x: 1, y: 0, z: 0 }, Z);
  expect(r.kind).toBe('half-swing');
  expect(quat(r.s.twist)).toEqual([1, 0, 0, 0]);
  expect(quat(r.s.swing)).toEqual([0, 1, 0, 0]);
  expect(r.s.swingAngle).toBe(Math.PI);
  close(quat(r.check), [0, 1, 0, 0], 15);
  // No twist arc: there is no twist to draw.
  expect(r.sketch.filter((it) => it.kind === 'path')).toHaveLength(1);
});

test('next to the half-turn swing: the twist is determined but jumps with q', () => {
  // 1e-9 of w: within 1e-7 rad of the singularity, twist 0.
  const w = model.compute(rl, { w: 1e-9, x: 1, y: 0, z: 0 }, Z);
  expect(w.kind).toBe('near-half-swing');
  expect(w.s.twistAngle).toBe(0);
  // 1e-9 along d instead: as close, and the twist is a half turn.
  const z = model.compute(rl, { w: 0, x: 1, y: 0, z: 1e-9 }, Z);
  expect(z.kind).toBe('near-half-swing');
  expect(z.s.twistAngle).toBeCloseTo(Math.PI, 14);
  close(quat(z.check), quat(rl.quatNormalize({ w: 0, x: 1, y: 0, z: 1e-9 })), 15);
  // 1e-6 of both: no longer near, and the twist is 90°.
  const both = model.compute(rl, { w: 1e-6, x: 1, y: 0, z: 1e-6 }, Z);
  expect(both.kind).toBe('general');
  expect(both.s.twistAngle).toBeCloseTo(90 * DEG, 14);
  close(quat(both.check), quat(rl.quatNormalize({ w: 1e-6, x: 1, y: 0, z: 1e-6 })), 15);
});

test('a pure twist and a pure swing', () => {
  const twist = model.compute(rl, rl.quatFromAxisAngle(Z, 50 * DEG), Z);
  expect(twist.kind).toBe('twist-only');
  expect(twist.s.twistAngle).toBeCloseTo(50 * DEG, 14);
  expect(twist.sketch.filter((it) => it.kind === 'path')).toHaveLength(1);
  const swing = model.compute(rl, rl.quatFromAxisAngle([H, H, 0], 50 * DEG), Z);
  expect(swing.kind).toBe('swing-only');
  expect(swing.s.swingAngle).toBeCloseTo(50 * DEG, 14);
});

test('the core names the argument it refuses: q or axis', () => {
  expect(model.compute(rl, { w: 1, x: 0, y: 0, z: 0 }, [0, 0, 0])).toMatchObject({ ok: false, input: 'axis' });
  expect(model.compute(rl, { w: 0, x: 0, y: 0, z: 0 }, Z)).toMatchObject({ ok: false, input: 'q' });
});

test('settings: q as any rotation, the axis as typed and not zero; getState', () => {
  expect(model.startState(rl, settings('q=quat:0,1,0,0&axis=1,1,0'))).toEqual({
    q: { w: '0', x: '1', y: '0', z: '0' },
    axis: ['1', '1', '0'],
  });
  const bad = settings('q=<b>&axis=0,0,0');
  expect(model.startState(rl, bad)).toEqual(model.PRESET);
  expect(bad.ignored).toHaveLength(2);
  expect(bad.ignored[0]).toMatch(/^q: /);
  expect(bad.ignored[1]).toMatch(/^axis: /);
  expect(model.stateOf(rl, model.PRESET, true)).toEqual([]);
  expect(model.stateOf(rl, { q: { w: '0', x: '1', y: '0', z: '0' }, axis: ['1', '1', '0'] }, false)).toEqual([
    ['q', 'rotvec:3.14159265359,0,0'],
    ['axis', '1,1,0'],
    ['rad', ''],
  ]);
});
