'use strict';
// The rotation-vector interpolation model (web/widgets/rotvecinterp/model.js)
// against the wasm core: the two ways from r0 to r1, the lecture's example
// across 180°, and the settings.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/rotvecinterp/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const DEG = Math.PI / 180;
const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const close = (v, w, digits = 12) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));

test('the lecture example: 170° to −170° about z, component-wise turns 340° the long way, the offset 20°', () => {
  const path = model.paths(rl, [0, 0, 170 * DEG], [0, 0, -170 * DEG]);
  expect(path.componentWise.turned).toBeCloseTo(340 * DEG, 12);
  expect(path.offset.turned).toBeCloseTo(20 * DEG, 12);
  expect(model.pathKind(path, true)).toBe('long-way');
  const half = model.at(rl, path, 0.5);
  close(half.lerp.componentWise, [0, 0, 0], 15);
  expect(Math.abs(half.lerp.offset[2])).toBeCloseTo(Math.PI, 12);
  expect(half.lerp.apart).toBeCloseTo(Math.PI, 12);
});

test('close rotations agree; a general pair differs, and each way is drawn with its dot at t', () => {
  const near = model.paths(rl, [0, 0, 10 * DEG], [0, 0, 40 * DEG]);
  expect(model.pathKind(near, true)).toBe('same');
  close(model.at(rl, near, 0.25).lerp.componentWise, [0, 0, 17.5 * DEG], 14);
  const general = model.paths(rl, [150 * DEG, 0, 0], [0, 150 * DEG, 0]);
  expect(model.pathKind(general, true)).toBe('differ');
  const { sketch } = model.at(rl, general, 0.3);
  expect(sketch.map((it) => `${it.kind}:${it.cls}`)).toEqual(['path:h', 'dot:h', 'path:c', 'dot:c', 'dot:d', 'dot:d']);
  expect(sketch[0].points).toHaveLength(model.SAMPLES + 1);
});

test('at t = 0 and t = 1 both ways are at the ends', () => {
  const path = model.paths(rl, [0.3, -0.2, 1], [-1, 0.5, 0.4]);
  for (const [t, end] of [
    [0, path.v0],
    [1, path.v1],
  ]) {
    const { lerp, quats } = model.at(rl, path, t);
    close(lerp.componentWise, end, 14);
    close(rl.rotvecFromQuat(quats.off), end, 12);
  }
});

test("settings: ends as rotation vectors as typed, other rotations as the core's vector, t in [0, 1]", () => {
  let s = settings('from=rotvec:90,0,0&to=ZYX:0,0,120&t=0.3');
  expect(model.startState(rl, s)).toEqual({ from: ['90', '0', '0'], to: ['120', '0', '0'], t: 0.3 });
  s = settings('from=<img>&t=2');
  expect(model.startState(rl, s)).toEqual({ from: model.PRESET.from, to: model.PRESET.to, t: 0.5 });
  expect(s.ignored[0]).toMatch(/^from: /);
  expect(s.ignored[1]).toBe('t: t must be a number from 0 to 1');
  expect(model.stateOf(model.PRESET, 0.5, true)).toEqual([]);
  expect(model.stateOf(model.PRESET, 0, false)).toEqual([
    ['from', 'rotvec:0,0,170'],
    ['to', 'rotvec:0,0,-170'],
    ['t', '0'],
    ['rad', ''],
  ]);
});
