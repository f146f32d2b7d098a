'use strict';
// The exp-log model (web/widgets/explog/model.js) against the wasm core:
// exp and log at the lecture's 90°, at and next to the two singular places
// of the log (θ = 0 and the two-valued θ = 180°), beyond 180°, and the
// settings.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/explog/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const DEG = Math.PI / 180;
const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const close = (v, w, digits = 14) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));
const quat = (q) => [q.w, q.x, q.y, q.z];

test('the lecture example: 90° about z, exp and the log back, the half angle', () => {
  const r = model.compute(rl, [0, 0, 90 * DEG]);
  expect(r.kind).toBe('same');
  close(r.R.flat(), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  expect(r.hat).toEqual([
    [0, -90 * DEG, 0],
    [90 * DEG, 0, -0],
    [-0, 0, 0],
  ]);
  close(r.log.rotvec, [0, 0, 90 * DEG]);
  close(quat(r.q), [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
  close(r.twoLog, [0, 0, 90 * DEG]);
  close(r.twoLogMinus, [0, 0, -270 * DEG]);
  expect(r.theta).toBeCloseTo(90 * DEG, 15);
});

test('θ = 180°: the log is two-valued, 2 log q and 2 log(−q) are the two values; next to it, one value', () => {
  const at = model.compute(rl, [0, 0, Math.PI]);
  expect(at.kind).toBe('half-turn');
  expect(Math.abs(at.log.rotvec[2])).toBeCloseTo(Math.PI, 14);
  close(at.twoLog, [0, 0, Math.PI]);
  close(at.twoLogMinus, [0, 0, -Math.PI]);
  close(quat(at.q), [0, 0, 0, 1]);
  // 1e-6 rad short of the half turn: the log gives r back, not −r.
  const before = model.compute(rl, [0, 0, Math.PI - 1e-6]);
  expect(before.kind).toBe('same');
  expect(before.log.rotvec[2]).toBeCloseTo(Math.PI - 1e-6, 9);
  // 1e-6 rad past it: the log wraps to the shorter vector, pointing the other way.
  const after = model.compute(rl, [0, 0, Math.PI + 1e-6]);
  expect(after.kind).toBe('wrapped');
  expect(after.log.rotvec[2]).toBeCloseTo(-(Math.PI - 1e-6), 9);
  close(
    after.R.flat(),
    before.R.flat().map((x, i) => (i === 1 || i === 3 ? -x : x)),
    12,
  );
});

test('θ = 0: R = I and log R = 0; next to 0 the log still gives the tiny r back', () => {
  const zero = model.compute(rl, [0, 0, 0]);
  expect(zero.kind).toBe('identity');
  expect(zero.R).toEqual([
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ]);
  expect(zero.log.rotvec.map(Math.abs)).toEqual([0, 0, 0]);
  expect(quat(zero.q).map(Math.abs)).toEqual([1, 0, 0, 0]);
  const tiny = model.compute(rl, [1e-9, -2e-9, 3e-9]);
  expect(tiny.kind).toBe('identity'); // θ shows as 0 at 6 digits
  tiny.log.rotvec.forEach((x, i) => expect(x / [1e-9, -2e-9, 3e-9][i]).toBeCloseTo(1, 12));
  tiny.twoLog.forEach((x, i) => expect(x / [1e-9, -2e-9, 3e-9][i]).toBeCloseTo(1, 12));
  expect(model.compute(rl, [0, 0, 1e-3]).kind).toBe('same');
});

test('beyond 180°: 270° about z logs to −90°, the same rotation', () => {
  const r = model.compute(rl, [0, 0, 270 * DEG]);
  expect(r.kind).toBe('wrapped');
  close(r.log.rotvec, [0, 0, -90 * DEG]);
  expect(r.theta).toBeCloseTo(270 * DEG, 14);
});

test('a vector the core refuses gives its error', () => {
  const r = model.compute(rl, [NaN, 0, 0]);
  expect(r.ok).toBe(false);
  expect(r.error).toBeInstanceOf(Error);
});

test("settings: r as typed in the link's unit, the preset where it does not read; getState", () => {
  expect(model.startState(rl, settings('r=pi/4,0,pi/4&rad'))).toEqual(['pi/4', '0', 'pi/4']);
  expect(model.startState(rl, settings('r=0,0,180'))).toEqual(['0', '0', '180']);
  const bad = settings('r=1,2');
  expect(model.startState(rl, bad)).toEqual(model.PRESET);
  expect(bad.ignored[0]).toMatch(/^r: /);
  expect(model.stateOf(model.PRESET, true)).toEqual([]);
  expect(model.stateOf(['0', '0', '180'], true)).toEqual([['r', '0,0,180']]);
  expect(model.stateOf(['0', '0', 'pi/2'], false)).toEqual([
    ['r', '0,0,pi/2'],
    ['rad', ''],
  ]);
});
