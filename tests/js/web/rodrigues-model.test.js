'use strict';
// The Rodrigues model (web/widgets/rodrigues/model.js) against the wasm
// core: the steps of the formula, the quaternion check, the plane diagram's
// points, and its settings.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/rodrigues/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const close = (v, w, digits = 12) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));

test('the preset: (1, 0, 1) turned by 60° about z keeps its z and turns its x', () => {
  const r = model.compute(rl, [0, 0, 1], Math.PI / 3, [1, 0, 1]);
  close(r.steps.parallel, [0, 0, 1], 15);
  close(r.steps.perpendicular, [1, 0, 0], 15);
  close(r.steps.kCrossV, [0, 1, 0], 15);
  close(r.steps.result, [0.5, Math.sqrt(3) / 2, 1], 15);
  expect(r.same).toBe(true);
  expect(r.turns).toBe(true);
  close(r.plane.end, [0.5, Math.sqrt(3) / 2], 15);
  close(r.plane.mid, [Math.sqrt(3) / 2, 0.5], 15);
});

test('the check is the quaternion route, and agrees for a tilted axis of any length', () => {
  const r = model.compute(rl, [1, 2, 2], 2.5, [0.3, -4, 7]);
  expect(r.same).toBe(true);
  close(r.check, r.steps.result, 12);
  expect(Math.hypot(...r.steps.axis)).toBeCloseTo(1, 15);
});

test('v along the axis has no perpendicular part: nothing turns and there is no plane to draw', () => {
  const r = model.compute(rl, [0, 0, 2], 1, [0, 0, 3]);
  expect(r.turns).toBe(false);
  expect(r.plane).toBeNull();
  close(r.steps.result, [0, 0, 3], 15);
});

test('the arc has a point every 2° at most, at least 2 steps, at most 720', () => {
  expect(model.planeDrawing(rl, 0).arc).toHaveLength(3);
  expect(model.planeDrawing(rl, Math.PI).arc).toHaveLength(91);
  expect(model.planeDrawing(rl, -2 * Math.PI).arc).toHaveLength(181);
  expect(model.planeDrawing(rl, 1e6).arc).toHaveLength(721);
  const { arc } = model.planeDrawing(rl, -Math.PI / 2);
  close(arc[arc.length - 1], [0, -1], 15);
});

test('a zero axis and a huge v are refused, each named on its own fields', () => {
  const zero = model.compute(rl, [0, 0, 0], 1, [1, 0, 0]);
  expect(zero).toMatchObject({ ok: false, input: 'axis' });
  expect(zero.error.code).toBe('ZERO_DIRECTION');
  expect(model.compute(rl, [1, 0, 0], 2, [1.7e308, 1.7e308, 1.7e308])).toMatchObject({ ok: false, input: 'v' });
});

test('settings: the angle as typed in the widget unit, a zero axis and a bad angle named', () => {
  let s = settings('rad&angle=pi/4');
  expect(model.startState(rl, s).angle).toBe('pi/4');
  s = settings('axis=0,0,0&angle=zzz');
  expect(model.startState(rl, s)).toEqual({ axis: model.PRESET.axis, angle: null, v: model.PRESET.v });
  expect(s.ignored).toHaveLength(2);
  expect(s.ignored[0]).toMatch(/^angle: unknown name 'zzz'/);
  expect(s.ignored[1]).toBe('axis: axis is the zero vector, which has no direction');
});

test('getState leaves out the preset angle as each unit shows it', () => {
  expect(model.presetAngleText(true)).toBe('60');
  expect(model.presetAngleText(false)).toBe('1.047198');
  const preset = { axis: model.PRESET.axis, v: model.PRESET.v };
  expect(model.stateOf({ ...preset, angle: '60' }, true)).toEqual([]);
  expect(model.stateOf({ ...preset, angle: '1.047198' }, false)).toEqual([['rad', '']]);
  expect(model.stateOf({ ...preset, angle: '60' }, false)).toEqual([
    ['angle', '60'],
    ['rad', ''],
  ]);
});
