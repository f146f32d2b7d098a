// Every number the page shows is written by formatNumber, with one rule for
// its digits: a fixed number of decimals chosen by what the number is
// (PRECISION), trailing zeros dropped. What is zero to those decimals shows
// as 0 — never 6.4e-15, never "-0" — and what is not finite as "—". The
// value behind a field keeps its full precision (kit/fields.js); only the
// text is rounded. Nothing here computes: the numbers come from the core.
import { registerZh } from '../lib/i18n.js';

export const RAD_TO_DEG = 180 / Math.PI;

// Decimals by kind. Radians at 6 decimals and degrees at 4 are the same
// precision (1e-4° ≈ 1.7e-6 rad); entries of a vector, quaternion or matrix
// get 4 so that three or four of them fit one line at 400 px.
export const PRECISION = {
  value: 6, // a scalar result: a length, a product, sin θ, a determinant
  component: 4, // an entry of a vector, a quaternion or a matrix
  degrees: 4,
  radians: 6,
  deviation: 9, // how far from a rule (‖MᵀM − I‖), next to tolerances of 1e-6
  setting: 12, // a number written into a link or a setting, to be read back
};

// The one function: x with `decimals` decimals (PRECISION.value by default).
// What rounds to zero at those decimals is 0, with no sign.
export function formatNumber(x, decimals = PRECISION.value) {
  if (typeof x !== 'number' || !Number.isFinite(x)) return '—';
  let s = x.toFixed(decimals);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  return /^-?0$/.test(s) ? '0' : s;
}

// True when x shows as 0 with `decimals` decimals.
export const shownAsZero = (x, decimals = PRECISION.value) => formatNumber(x, decimals) === '0';

// (x, y, z): the entries of a vector.
export const formatVector = (v, decimals = PRECISION.component) => `(${v.map((x) => formatNumber(x, decimals)).join(', ')})`;

// A quaternion in the host's component order (comps: ['w','x','y','z'] or
// ['x','y','z','w'], kit/constants.js quatComps).
export const formatQuat = (q, comps, decimals = PRECISION.component) =>
  formatVector(
    comps.map((c) => q[c]),
    decimals,
  );

// An angle (radians from the core) as a number in the widget's unit, as an
// angle field shows it: 45 or 0.785398.
export const angleNumber = (radians, degrees) =>
  degrees ? formatNumber(radians * RAD_TO_DEG, PRECISION.degrees) : formatNumber(radians, PRECISION.radians);

// The same with its unit: 45° or 0.785398 rad.
export const formatAngle = (radians, degrees) => `${angleNumber(radians, degrees)}${degrees ? '°' : ' rad'}`;

// A vector of angles (a rotation vector, an angular velocity): (0, 0, 90)°.
export function formatAngles(v, degrees) {
  return degrees
    ? `${formatVector(
        v.map((x) => x * RAD_TO_DEG),
        PRECISION.degrees,
      )}°`
    : `${formatVector(v, PRECISION.radians)} rad`;
}

// A tolerance or a bound as its power of ten: 1e-7.
export const formatPower = (x) => x.toExponential(0);

// A number as the text of a setting or a field that is read back: enough
// decimals to carry the value, none of the noise of the last bits.
export const settingText = (x) => formatNumber(x, PRECISION.setting);

// An angle in radians as such a text, in the widget's unit.
export const angleSettingText = (radians, degrees) => settingText(degrees ? radians * RAD_TO_DEG : radians);

registerZh({
  'the identity (no axis)': '单位旋转（没有转轴）',
  '{angle} about {axis}': '绕 {axis} 转 {angle}',
});

// A rotation as "θ about axis" (or the identity), from the core's axis and
// angle and its AXIS_UNDEFINED warning. t: the widget's translator.
export function rotationText(t, rl, q, degrees) {
  const aa = rl.axisAngleFromQuat(q);
  const codes = rl.analyze({ quat: q }).warnings.map((w) => w.code);
  if (codes.includes('AXIS_UNDEFINED')) return t('the identity (no axis)');
  return t('{angle} about {axis}', { angle: formatAngle(aa.angle, degrees), axis: formatVector(aa.axis) });
}
