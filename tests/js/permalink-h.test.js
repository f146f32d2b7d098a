'use strict';
// web/lib/permalink.js: a rotation written as a setting's text
// (writeRotation) reads back as the same rotation (readRotation), in both
// quaternion orders of the host and both angle units.
const { loadRotLab } = require('../..');
const { loadWebModule } = require('./web-module.cjs');
const h = require('./helpers');

const { readRotation, writeRotation } = loadWebModule('web/lib/permalink.js');

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// The same rotation as q, either sign, to the 12 digits a setting keeps.
function expectSameRotation(q, p) {
  const s = Math.sign(q.w * p.w + q.x * p.x + q.y * p.y + q.z * p.z) || 1;
  for (const k of ['w', 'x', 'y', 'z']) expect(Math.abs(s * p[k] - q[k])).toBeLessThan(1e-11);
}

const ROTATIONS = [
  ['a general rotation', h.qAxisAngle([1, -2, 3], 0.9)],
  ['the identity', { w: 1, x: 0, y: 0, z: 0 }],
  ['a half turn', h.qAxisAngle([0, 1, 1], Math.PI)],
  ['w < 0', { w: -0.5, x: 0.5, y: -0.5, z: 0.5 }],
  ['gimbal lock in XYZ (made by the core once it is loaded)', (core) => core.quatFromEuler('XYZ', [0.3, Math.PI / 2, 0])],
];

describe.each(['wxyz', 'xyzw'])('quat form, order %s', (order) => {
  test.each(ROTATIONS)('%s: write then read gives it back, quaternion components in place', (what, given) => {
    const q = typeof given === 'function' ? given(rl) : given;
    const text = writeRotation(rl.analyze({ quat: q }), { form: 'quat', order });
    expect(text).toMatch(/^quat:/);
    const input = readRotation(text, rl, { order });
    // Not just the same rotation: the same four numbers (no sign flip, no
    // components swapped), since the written text is the quaternion itself.
    for (const k of ['w', 'x', 'y', 'z']) expect(input.quat[k]).toBeCloseTo(rl.analyze({ quat: q }).quat[k], 11);
    expectSameRotation(rl.analyze({ quat: q }).quat, rl.analyze(input).quat);
  });

  test('the numbers are written in that order', () => {
    const q = { w: 0.5, x: 0.5, y: -0.5, z: 0.5 };
    expect(writeRotation(rl.analyze({ quat: q }), { form: 'quat', order })).toBe(
      order === 'xyzw' ? 'quat:0.5,-0.5,0.5,0.5' : 'quat:0.5,0.5,-0.5,0.5',
    );
  });

  test('Euler angles do not depend on the order, in degrees and in radians', () => {
    const q = h.qAxisAngle([1, -2, 3], 0.9);
    for (const degrees of [true, false]) {
      const text = writeRotation(rl.analyze({ quat: q }, { seq: 'zyx' }), { seq: 'zyx', degrees, order });
      expect(text).toMatch(/^zyx:/);
      expectSameRotation(rl.analyze({ quat: q }).quat, rl.analyze(readRotation(text, rl, { degrees, order })).quat);
    }
  });
});

test('the default order is w,x,y,z, as readRotation reads by default', () => {
  const q = h.qAxisAngle([0, 0, 1], 1);
  const text = writeRotation(rl.analyze({ quat: q }), { form: 'quat' });
  expect(text).toBe(writeRotation(rl.analyze({ quat: q }), { form: 'quat', order: 'wxyz' }));
  expectSameRotation(rl.analyze({ quat: q }).quat, rl.analyze(readRotation(text, rl)).quat);
});

test('before the order option, an x,y,z,w host read the w,x,y,z text as another rotation', () => {
  // What the option fixes: the default text read with order xyzw.
  const q = h.qAxisAngle([0, 0, 1], 1);
  const text = writeRotation(rl.analyze({ quat: q }), { form: 'quat' });
  const misread = rl.analyze(readRotation(text, rl, { order: 'xyzw' })).quat;
  expect(Math.abs(misread.w * q.w + misread.x * q.x + misread.y * q.y + misread.z * q.z)).toBeLessThan(0.99);
});
