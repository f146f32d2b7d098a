'use strict';
// The matrix-check model (web/widgets/matrixcheck/model.js) against the
// wasm core: the three verdicts, the nearest rotation, and the axis read
// off R − Rᵀ with its singular cases at 0° and 180°, at and next to the
// core's half-turn band.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { model, state } = loadWebModules({ model: 'web/widgets/matrixcheck/model.js', state: 'web/kit/state.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const settings = (fragment) => state.readSettings({ state: new URLSearchParams(fragment) });
const numbers = (rows) => rows.map((r) => r.map(Number));
const close = (v, w, digits = 12) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], digits));
const rz = (a) => rl.matrixFromAxisAngle([0, 0, 1], a);

test('the preset: a rotation by 120° about (1, 1, 1)/√3, read off R − Rᵀ', () => {
  const r = model.compute(rl, numbers(model.PRESET));
  expect(r.kind).toBe('rotation');
  expect(r.r).toEqual(numbers(model.PRESET));
  expect(r.skew.angle).toBeCloseTo((2 * Math.PI) / 3, 14);
  expect(r.axis.kind).toBe('general');
  close(
    r.axis.axis,
    [1, 1, 1].map((x) => x / Math.sqrt(3)),
    14,
  );
  // The axis as a grey line, then M's three columns (no dashed R: M is one).
  expect(r.sketch.map((it) => it.cls)).toEqual(['g', 'a', 'b', 'c']);
  close(r.sketch[1].to, [0, 1, 0], 15);
});

test('a reflection: orthogonal with det −1; its nearest rotation is drawn dashed', () => {
  const r = model.compute(rl, [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, -1],
  ]);
  expect(r.kind).toBe('reflection');
  expect(r.check.determinant).toBe(-1);
  expect(r.sketch.filter((it) => it.dashed)).toHaveLength(3);
});

test('not orthogonal: diag(2, 1, 1) has error 3 and the identity as nearest rotation', () => {
  const r = model.compute(rl, [
    [2, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ]);
  expect(r.kind).toBe('not-orthogonal');
  expect(r.check.orthogonalityError).toBeCloseTo(3, 12);
  r.r.forEach((row, i) =>
    close(
      row,
      [0, 1, 2].map((j) => (i === j ? 1 : 0)),
      14,
    ),
  );
  expect(r.axis).toEqual({ kind: 'identity', axis: null });
});

test('180° exactly: R − Rᵀ = 0, the axis comes from the quaternion route', () => {
  const r = model.compute(rl, [
    [-1, 0, 0],
    [0, -1, 0],
    [0, 0, 1],
  ]);
  expect(r.skew.axis).toBeNull();
  expect(r.axis.kind).toBe('half-turn');
  expect(Math.abs(r.axis.axis[2])).toBe(1);
});

test('next to 180°: within the band the axis is the quaternion route, outside it R − Rᵀ', () => {
  const near = model.compute(rl, rz(Math.PI - 1e-9));
  expect(near.axis.kind).toBe('near-half-turn');
  expect(near.axis.tolerance).toBeGreaterThan(1e-9);
  close(near.axis.axis, [0, 0, 1], 12);
  expect(model.compute(rl, rz(Math.PI - 1e-3)).axis.kind).toBe('general');
});

test('0°: the identity needs no axis; a small turn has one', () => {
  expect(model.compute(rl, rz(0)).axis.kind).toBe('identity');
  const small = model.compute(rl, rz(1e-6));
  expect(small.axis.kind).toBe('general');
  close(small.axis.axis, [0, 0, 1], 9);
});

test('a matrix far from every rotation (zero, or entries near the largest double) still gets a nearest rotation', () => {
  for (const m of [
    [
      [0, 0, 0],
      [0, 0, 0],
      [0, 0, 0],
    ],
    [
      [1.7e308, 1.7e308, 1.7e308],
      [1.7e308, 1.7e308, 1.7e308],
      [1.7e308, 1.7e308, -1.7e308],
    ],
  ]) {
    const r = model.compute(rl, m);
    expect(r.kind).toBe('not-orthogonal');
    expect(rl.checkMatrix(r.r).isRotation).toBe(true);
    expect(r.skew.angle).toBeGreaterThanOrEqual(0);
  }
});

test('settings: rows of entries as typed; anything else named, with the preset', () => {
  let s = settings('matrix=cos(30°),-sin(30°),0;sin(30°),cos(30°),0;0,0,1');
  expect(model.startState(rl, s)[0]).toEqual(['cos(30°)', '-sin(30°)', '0']);
  s = settings('matrix=<svg onload=alert(1)>');
  expect(model.startState(rl, s)).toBe(model.PRESET);
  expect(s.ignored).toEqual(['matrix: write a matrix as three rows of three numbers: r;r;r']);
  s = settings('matrix=1,0,0;0,1,0;0,0,1e400');
  model.startState(rl, s);
  expect(s.ignored[0]).toMatch(/^matrix: /);
  expect(model.stateOf(model.PRESET, false)).toEqual([['rad', '']]);
});
