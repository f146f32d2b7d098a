// Rodrigues' formula step by step, as the lecture derives it: v splits into
// the part along the unit axis k, which the rotation keeps, and the part
// perpendicular to k, which turns in the plane spanned by v⊥ and k × v. The
// model: state in, numbers from the core out (rl.playground.rodriguesSteps,
// and the quaternion route rl.rotateVector as the check); no DOM.
import { angleNumber, formatNumber, RAD_TO_DEG } from '../../kit/format.js';
import { joinList } from '../../kit/list.js';
import { readVector } from '../../kit/state.js';

// 60° about z, applied to (1, 0, 1).
export const PRESET = { axis: ['0', '0', '1'], angle: Math.PI / 3, v: ['1', '0', '1'] };

// The text the angle field shows for the preset, in the widget's unit.
export const presetAngleText = (degrees) => angleNumber(PRESET.angle, degrees);

// The settings (kit/state.js readSettings) → {axis, angle, v}: the vectors'
// texts and the angle's as typed (angle null: the preset), the preset
// where a key does not read; a zero axis reads but has no direction (the
// core says so, named).
export function startState(rl, { read, refuse, t, degrees }) {
  const vector = (text) => readVector(text, rl, t);
  const angle = (text) => (rl.parseAngle(text, degrees ? 'deg' : 'rad'), String(text).trim());
  const start = { axis: read('axis', vector) || PRESET.axis, angle: read('angle', angle) || null, v: read('v', vector) || PRESET.v };
  try {
    rl.playground.rodriguesSteps(
      start.axis.map((x) => rl.parseNumber(x)),
      0,
      [1, 0, 0],
    );
  } catch (e) {
    refuse('axis', e);
    start.axis = PRESET.axis;
  }
  return start;
}

// What getState() writes: the keys whose texts differ from the preset.
export function stateOf({ axis, angle, v }, degrees) {
  const pairs = [];
  if (joinList(axis) !== joinList(PRESET.axis)) pairs.push(['axis', joinList(axis)]);
  if (angle !== presetAngleText(degrees)) pairs.push(['angle', angle]);
  if (joinList(v) !== joinList(PRESET.v)) pairs.push(['v', joinList(v)]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// The axis, the angle θ (radians) and v → {ok: true, steps, theta, check,
// same, turns, plane} or {ok: false, error, input: 'axis' | 'v'}: a zero
// axis, or a result too large to represent (from a huge v).
//   steps: rodriguesSteps (axis k, parallel, perpendicular, kCrossV, turned, result)
//   check: q v q* with q from the axis and θ; same: the two routes print alike
//   turns: whether v has a part perpendicular to k (else nothing turns)
export function compute(rl, axis, theta, v) {
  let steps;
  let check;
  try {
    steps = rl.playground.rodriguesSteps(axis, theta, v);
    check = rl.rotateVector(rl.quatFromAxisAngle(axis, theta), v);
  } catch (error) {
    return { ok: false, error, input: error.params && error.params.argument === 'axis' ? 'axis' : 'v' };
  }
  // The two routes agree when they print the same to 6 decimals.
  const same = check.every((x, i) => formatNumber(x) === formatNumber(steps.result[i]));
  const turns = !steps.perpendicular.every((x) => formatNumber(x) === '0');
  return { ok: true, steps, theta, check, same, turns, plane: turns ? planeDrawing(rl, theta) : null };
}

// The plane perpendicular to k in its own basis: v⊥ along x, k × v along
// y, both of length 1 (they always have the same length). The turned part
// is then (cos θ, sin θ): the core computes those points, as Rodrigues'
// formula for k = z and v = x, so the page draws without trigonometry of
// its own. → {end, arc (points every 2° or less), mid (θ/2)}.
export function planeDrawing(rl, theta) {
  const point = (a) => rl.playground.rodriguesSteps([0, 0, 1], a, [1, 0, 0]).turned.slice(0, 2);
  const samples = Math.min(720, Math.max(2, Math.ceil((Math.abs(theta) * RAD_TO_DEG) / 2)));
  return { end: point(theta), arc: Array.from({ length: samples + 1 }, (_, i) => point((theta * i) / samples)), mid: point(theta / 2) };
}
