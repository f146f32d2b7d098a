'use strict';
// The page's one number format (web/kit/format.js): decimals by kind, what
// is zero to them shows as 0, never -0, NaN or Infinity.
const { loadWebModule } = require('../web-module.cjs');

const f = loadWebModule('web/kit/format.js');

test.each([
  [5, 6, '5'],
  [2.23606797749979, 6, '2.236068'],
  [0.5773502691896258, 4, '0.5774'],
  [-0.5, 6, '-0.5'],
  [1e-9, 6, '0'],
  [-1e-9, 6, '0'],
  [-0, 6, '0'],
  [6.361e-15, 4, '0'],
  [-3.416e-5, 4, '0'],
  [-5.1e-5, 4, '-0.0001'],
  [4.9e-7, 6, '0'],
  [5.000001e-7, 6, '0.000001'],
  [1234.5, 0, '1235'],
  [100, 1, '100'],
  [1.0000000000000002, 12, '1'],
  [NaN, 6, '—'],
  [Infinity, 6, '—'],
  ['1', 6, '—'],
])('formatNumber(%p, %p) is %p', (x, decimals, text) => {
  expect(f.formatNumber(x, decimals)).toBe(text);
});

test('the default is PRECISION.value, and shownAsZero says what formatNumber prints as 0', () => {
  expect(f.formatNumber(Math.PI)).toBe('3.141593');
  for (const x of [4.99e-7, -4.99e-7, 5e-7, 5.000001e-7, 1e-6]) expect(f.shownAsZero(x)).toBe(f.formatNumber(x) === '0');
});

test('vectors, quaternions and angles use the precision of their kind', () => {
  expect(f.formatVector([1 / 3, -2 / 3, 1e-12])).toBe('(0.3333, -0.6667, 0)');
  expect(f.formatQuat({ w: 1, x: 0, y: 0.5, z: -0.25 }, ['x', 'y', 'z', 'w'])).toBe('(0, 0.5, -0.25, 1)');
  expect(f.formatAngle(Math.PI / 4, true)).toBe('45°');
  expect(f.formatAngle(Math.PI / 4, false)).toBe('0.785398 rad');
  expect(f.angleNumber(Math.PI / 3, false)).toBe('1.047198');
  expect(f.formatAngles([0, 0, Math.PI / 2], true)).toBe('(0, 0, 90)°');
  expect(f.formatAngles([0, 0, Math.PI / 2], false)).toBe('(0, 0, 1.570796) rad');
  expect(f.formatPower(1e-7)).toBe('1e-7');
});

test('a setting text carries 12 decimals and none of the noise of the last bits', () => {
  expect(f.settingText(72.00000000000001)).toBe('72');
  expect(f.angleSettingText(Math.PI / 2, true)).toBe('90');
  expect(f.angleSettingText(Math.PI / 2, false)).toBe('1.570796326795');
  expect(Number(f.settingText(0.1 + 0.2))).toBe(0.3);
});
