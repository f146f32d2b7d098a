'use strict';
// Euler angles as typed next to RotLab's (web/lib/typedeuler.js): nothing to
// say where they are RotLab's (to rounding, also next to the lock band);
// 'range' outside RotLab's ranges, for every sequence; 'split' at lock.
const { loadRotLab } = require('../..');
const { loadWebModule } = require('./web-module.cjs');

let rl;
let lib;
beforeAll(async () => {
  rl = await loadRotLab();
  lib = loadWebModule('web/lib/typedeuler.js');
});

const DEG = Math.PI / 180;
const kind = (seq, degrees) => {
  const angles = degrees.map((d) => d * DEG);
  return lib.typedEulerCase({ seq, angles }, rl.analyze({ euler: { seq, angles } }, { seq }));
};

test('in RotLab’s ranges nothing is said, for every sequence, also 2e-7 rad beside the lock', () => {
  for (const k of rl.playground.eulerSequences()) {
    const mid = (k.secondMin + k.secondMax) / 2 / DEG;
    expect([k.seq, kind(k.seq, [72, mid + 20, -60])]).toEqual([k.seq, null]);
    expect([k.seq, kind(k.seq, [179.9, k.secondMax / DEG - 1, -179.9])]).toEqual([k.seq, null]);
    const beside = (k.lockAngle === 0 ? 2e-7 : k.lockAngle - 2e-7) / DEG;
    expect([k.seq, kind(k.seq, [72, beside, 60])]).toEqual([k.seq, null]);
  }
});

test('outside the ranges: θ2 beyond its range, θ1 or θ3 beyond 180°', () => {
  for (const k of rl.playground.eulerSequences()) {
    expect([k.seq, kind(k.seq, [72, k.secondMax / DEG + 10, 60])]).toEqual([k.seq, 'range']);
    expect([k.seq, kind(k.seq, [72 + 360, k.secondMax / DEG - 10, 60])]).toEqual([k.seq, 'range']);
    expect([k.seq, kind(k.seq, [72, k.secondMax / DEG - 10, -190])]).toEqual([k.seq, 'range']);
  }
});

test('at lock another split; none when the typed split is RotLab’s (θ3 = 0)', () => {
  expect(kind('ZYX', [72, 90, 60])).toBe('split');
  expect(kind('zxz', [10, 180, 30])).toBe('split');
  expect(kind('ZYX', [72, 90, 0])).toBeNull();
});

test('no typed angles, or another sequence: nothing to compare', () => {
  const a = rl.analyze({ euler: { seq: 'ZYX', angles: [1, 2, 3] } }, { seq: 'ZYX' });
  expect(lib.typedEulerCase(null, a)).toBeNull();
  expect(lib.typedEulerCase({ seq: 'XYZ', angles: [1, 2, 3] }, a)).toBeNull();
  expect(lib.secondRange(rl, 'ZYX')).toEqual([-Math.PI / 2, Math.PI / 2]);
  expect(lib.secondRange(rl, 'zxz')).toEqual([0, Math.PI]);
});
