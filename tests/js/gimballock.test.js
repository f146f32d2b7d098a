'use strict';
// What the page says about gimbal lock and how it shows it (web/lib/gimballock.js):
// the direction of the axes follows the core's params.sum, and the lock demo
// turns θ1 and then θ3 by amounts that give the same rotation at every moment
// of the two turns, for all 24 sequences at both locks, and comes back to
// where it started.
const { loadRotLab } = require('../..');
const { loadWebModule } = require('./web-module.cjs');

let rl;
let lib;
beforeAll(async () => {
  rl = await loadRotLab();
  lib = loadWebModule('web/lib/gimballock.js');
});

const gap = (a, b) => Math.max(...a.flat().map((x, i) => Math.abs(x - b.flat()[i])));
const lockOf = (seq, angles) => lib.lockWarning(rl.analyze({ euler: { seq, angles } }, { seq }));

test('the demo at the same moment of each turn is the same rotation, for every sequence at both locks; the other sign is not', () => {
  const amount = (40 * Math.PI) / 180;
  for (const k of rl.playground.eulerSequences())
    for (const second of [k.lockAngle, k.otherLock]) {
      const angles = [0.4, second, -0.7];
      const lock = lockOf(k.seq, angles);
      expect(lock).not.toBeNull();
      const demo = lib.lockDemo(angles, lib.sameWay(lock), amount);
      const [first, third] = demo.phases;
      for (const f of [0.1, 0.3, 0.5, 0.8]) {
        const a = lib.demoAt(demo, first.start + f * first.duration);
        const b = lib.demoAt(demo, third.start + f * third.duration);
        expect([a.phase, b.phase]).toEqual([0, 1]);
        expect(gap(rl.matrixFromEuler(k.seq, a.angles), rl.matrixFromEuler(k.seq, b.angles))).toBeLessThan(1e-12);
      }
      // With the other sign for θ3 the two turns differ: the test can fail.
      const wrong = lib.lockDemo(angles, !lib.sameWay(lock), amount);
      const mid = (p) => lib.demoAt(wrong, p.start + p.duration / 2).angles;
      expect(gap(rl.matrixFromEuler(k.seq, mid(wrong.phases[0])), rl.matrixFromEuler(k.seq, mid(wrong.phases[1])))).toBeGreaterThan(0.1);
    }
});

test('the demo starts and ends at its angles, pauses between the turns, and says which phase runs', () => {
  const demo = lib.lockDemo([0.1, Math.PI / 2, 0.2], true, 0.5, { turn: 1000, pause: 200 });
  expect(lib.demoAt(demo, 0)).toEqual({ angles: [0.1, Math.PI / 2, 0.2], phase: 0, done: false });
  expect(lib.demoAt(demo, 500).angles[0]).toBeCloseTo(0.6, 15); // the middle of the first turn: +amount
  expect(lib.demoAt(demo, 1100)).toEqual({ angles: [0.1, Math.PI / 2, 0.2], phase: null, done: false });
  expect(lib.demoAt(demo, 1700).angles[2]).toBeCloseTo(0.7, 15);
  expect(lib.demoAt(demo, 2200)).toEqual({ angles: [0.1, Math.PI / 2, 0.2], phase: null, done: true });
});

test('sameWay and formula follow params.sum: intrinsic XYZ at +90° and ZYX at −90° the same way, the others opposite', () => {
  const way = (seq, second) => lib.sameWay(lockOf(seq, [0.3, second, 0.2]));
  expect([way('XYZ', Math.PI / 2), way('XYZ', -Math.PI / 2), way('ZYX', Math.PI / 2), way('ZYX', -Math.PI / 2)]).toEqual([
    true,
    false,
    false,
    true,
  ]);
  expect([way('ZXZ', 0), way('ZXZ', Math.PI)]).toEqual([true, false]);
  expect(lib.formula(lockOf('ZYX', [0.3, Math.PI / 2, 0.2]))).toBe('θ1 − θ3');
  expect(lib.formula(lockOf('zxz', [0.3, 0, 0.2]))).toBe('θ1 + θ3');
});
