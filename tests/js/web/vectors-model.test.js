'use strict';
// The vectors widget's model (web/widgets/vectors/model.js) against the
// wasm core: its numbers are the core's vectorInfo, its cases follow the
// core's warnings (and a · b that shows as 0), its settings read as typed.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/vectors/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const close = (v, w) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], 12));

test('the lecture example: a = (2, 1, 0), b = (1, 3, 0) are 45° apart, split into projection and rejection', () => {
  const r = model.compute(rl, [2, 1, 0], [1, 3, 0]);
  expect(r.ok).toBe(true);
  expect(r.info.dot).toBe(5);
  expect(r.info.cross).toEqual([0, 0, 5]);
  expect(r.info.angle).toBeCloseTo(Math.PI / 4, 15);
  close(r.info.projection, [0.5, 1.5, 0]);
  close(r.info.rejection, [1.5, -0.5, 0]);
  expect(r.kind).toBe('general');
});

test('the sketch draws a × b at the length of the longer vector, and the arc θ from a at 0.3 of the shorter', () => {
  const { sketch, info } = model.compute(rl, [2, 1, 0], [1, 3, 0]);
  expect(sketch.map((it) => it.kind)).toEqual(['arrow', 'path', 'arrow', 'arrow', 'line', 'arrow']);
  close(sketch[0].to, [0, 0, Math.hypot(1, 3)]);
  const arc = sketch[1].points;
  expect(arc).toHaveLength(25);
  const r = 0.3 * Math.hypot(2, 1);
  close(arc[0], [(2 * r) / info.normA, (1 * r) / info.normA, 0]);
  // The arc ends on the direction of b, at the same radius.
  const end = arc[24];
  expect(Math.hypot(...end)).toBeCloseTo(r, 12);
  expect(end[0] * 3 - end[1] * 1).toBeCloseTo(0, 12);
});

test.each([
  ['parallel', [1, 2, 3], [2, 4, 6]],
  ['opposite', [1, 2, 3], [-1e-3, -2e-3, -3e-3]],
  ['perpendicular', [1, 2, 3], [3, 0, -1]],
  ['zero-a', [0, 0, 0], [1, 0, 0]],
  ['zero-b', [1, 0, 0], [0, 0, 0]],
  // atan2 keeps an angle of 1e-9 rad: not parallel.
  ['general', [1, 0, 0], [1, 1e-9, 0]],
])('%s: a = %j, b = %j', (kind, a, b) => {
  const r = model.compute(rl, a, b);
  expect(r.kind).toBe(kind);
  if (kind !== 'zero-a' && kind !== 'zero-b') expect(r.sketch.some((it) => it.label === 'a')).toBe(true);
});

test('perpendicular means a · b shows as 0 at the display precision: 4e-7 is, 6e-7 is not', () => {
  expect(model.compute(rl, [1, 0, 0], [4e-7, 1, 0]).kind).toBe('perpendicular');
  expect(model.compute(rl, [1, 0, 0], [6e-7, 1, 0]).kind).toBe('general');
});

test('a result too large to represent is refused, named on a', () => {
  const r = model.compute(rl, [1e300, 1e300, 0], [1e300, 0, 0]);
  expect(r.ok).toBe(false);
  expect(r.error.code).toBe('RESULT_OVERFLOW');
  expect(r.input).toBe('a');
});

test('settings: texts as typed, the core notations, bad values named and replaced by the preset', () => {
  let s = settings('a=1,1,0&b=sqrt(2),0,0');
  expect(model.startState(rl, s)).toEqual({ a: ['1', '1', '0'], b: ['sqrt(2)', '0', '0'] });
  expect(s.ignored).toEqual([]);
  s = settings('a=[1 2 3]');
  expect(model.startState(rl, s).a).toEqual(['1', '2', '3']);
  s = settings('a=<img src=x>&b=1,2');
  expect(model.startState(rl, s)).toEqual(model.PRESET);
  expect(s.ignored).toHaveLength(2);
  expect(s.ignored[0]).toMatch(/^a: /);
  expect(s.ignored[1]).toBe('b: write a vector as three numbers x,y,z');
});

test('getState writes only what differs from the preset, the texts as typed', () => {
  expect(model.stateOf(model.PRESET, true)).toEqual([]);
  expect(model.stateOf({ a: [' 2', '1 ', '0'], b: ['1', 'sqrt(9)', '0'] }, false)).toEqual([
    ['b', '1,sqrt(9),0'],
    ['rad', ''],
  ]);
});
