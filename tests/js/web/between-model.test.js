'use strict';
// The rotation-between-vectors model (web/widgets/between/model.js) against
// the wasm core: the minimal rotation, its parallel and opposite cases right
// at and next to the core's 1e-7 band, zero vectors refused and named.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/between/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const close = (v, w, digits = 12) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));

test('the preset, x to y: a quarter turn about z, and q a q* lies along b', () => {
  const r = model.compute(rl, [1, 0, 0], [0, 1, 0]);
  expect(r.kind).toBe('general');
  expect(r.axisAngle.angle).toBeCloseTo(Math.PI / 2, 15);
  close(r.axisAngle.axis, [0, 0, 1], 15);
  close([r.q.w, r.q.x, r.q.y, r.q.z], [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 15);
  close(r.turned, [0, 1, 0], 15);
});

test('only directions matter: lengths of a and b change nothing', () => {
  const r = model.compute(rl, [5, 0, 0], [0, 0.01, 0]);
  close([r.q.w, r.q.z], [Math.SQRT1_2, Math.SQRT1_2], 15);
  close(r.turned, [0, 5, 0], 13);
});

test('parallel: the identity, with no axis', () => {
  const r = model.compute(rl, [1, 2, 3], [2, 4, 6]);
  expect(r.kind).toBe('parallel');
  expect(r.q).toEqual({ w: 1, x: 0, y: 0, z: 0 });
});

test('opposite exactly: a half turn about an axis perpendicular to a, the one the core chose', () => {
  const r = model.compute(rl, [1, 2, 3], [-1, -2, -3]);
  expect(r.kind).toBe('opposite');
  expect(r.q.w).toBe(0);
  expect(r.halfTurnAxis).toEqual([r.q.x, r.q.y, r.q.z]);
  expect(Math.hypot(...r.halfTurnAxis)).toBeCloseTo(1, 15);
  expect(r.halfTurnAxis[0] + 2 * r.halfTurnAxis[1] + 3 * r.halfTurnAxis[2]).toBeCloseTo(0, 14);
  close(r.turned, [-1, -2, -3], 14);
});

test('next to opposite: 1e-8 rad from 180° is in the band of the sign-ambiguous axis, 1e-6 rad is not', () => {
  expect(model.compute(rl, [1, 0, 0], [-1, 1e-8, 0]).kind).toBe('opposite');
  expect(model.compute(rl, [1, 0, 0], [-1, 1e-6, 0]).kind).toBe('general');
});

test('next to parallel: 1e-8 rad is the identity band, 1e-6 rad has an axis', () => {
  expect(model.compute(rl, [1, 0, 0], [1, 1e-8, 0]).kind).toBe('parallel');
  const r = model.compute(rl, [1, 0, 0], [1, 1e-6, 0]);
  expect(r.kind).toBe('general');
  close(r.axisAngle.axis, [0, 0, 1], 12);
});

test('a zero vector is refused, and the vector the core names is the one marked', () => {
  expect(model.compute(rl, [0, 0, 0], [1, 0, 0])).toMatchObject({ ok: false, input: 'a' });
  expect(model.compute(rl, [1, 0, 0], [0, 0, 0])).toMatchObject({ ok: false, input: 'b' });
  expect(model.compute(rl, [1, 0, 0], [0, 0, 0]).error.code).toBe('ZERO_DIRECTION');
});

test('settings: a zero vector reads, but is named and the preset used', () => {
  const s = settings('a=0,0,0&b=0,2,0');
  expect(model.startState(rl, s)).toEqual({ a: ['1', '0', '0'], b: ['0', '2', '0'] });
  expect(s.ignored).toEqual(['a: a is the zero vector, which has no direction']);
  expect(model.stateOf({ a: ['1', '0', '0'], b: ['0', '2', '0'] }, true)).toEqual([['b', '0,2,0']]);
});
