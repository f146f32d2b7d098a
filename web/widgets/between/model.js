// Rotation between two vectors: the minimal rotation taking direction a to
// direction b, built as in the lecture (axis along a × b, the angle between
// a and b). The model: state in, numbers from the core out (rl.rotationBetween,
// rl.analyze, rl.rotateVector); no DOM. The parallel and opposite cases are
// the core's AXIS_UNDEFINED and AXIS_SIGN_AMBIGUOUS warnings, not a
// threshold of ours.
import { joinList } from '../../kit/list.js';
import { readVector } from '../../kit/state.js';

export const PRESET = { a: ['1', '0', '0'], b: ['0', '1', '0'] };

// The settings (kit/state.js readSettings) → the field texts {a, b} it
// starts with: as typed, the preset where a key does not read, or reads as
// the zero vector, which has no direction (the core says so, named).
export function startState(rl, { read, refuse, t }) {
  const vector = (text) => readVector(text, rl, t);
  const start = { a: read('a', vector) || PRESET.a, b: read('b', vector) || PRESET.b };
  for (const key of ['a', 'b']) {
    const v = start[key].map((x) => rl.parseNumber(x));
    try {
      if (key === 'a') rl.rotationBetween(v, [1, 2, 3]);
      else rl.rotationBetween([1, 2, 3], v);
    } catch (e) {
      refuse(key, e);
      start[key] = PRESET[key];
    }
  }
  return start;
}

// What getState() writes: the keys that differ from the preset.
export function stateOf({ a, b }, degrees) {
  const pairs = [];
  for (const [key, texts] of [
    ['a', a],
    ['b', b],
  ])
    if (joinList(texts) !== joinList(PRESET[key])) pairs.push([key, joinList(texts)]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// The vectors a and b (numbers) → {ok: true, q, axisAngle, turned (q a q*),
// kind: parallel | opposite | general, halfTurnAxis} or, when the core
// refuses, {ok: false, error, input}: the vector it names (a zero b), else a
// (a result too large to represent comes from the lengths typed into a).
export function compute(rl, a, b) {
  let q;
  try {
    q = rl.rotationBetween(a, b);
  } catch (error) {
    return { ok: false, error, input: error.params && error.params.argument === 'b' ? 'b' : 'a' };
  }
  const codes = new Set(rl.analyze({ quat: q }).warnings.map((w) => w.code));
  const kind = codes.has('AXIS_UNDEFINED') ? 'parallel' : codes.has('AXIS_SIGN_AMBIGUOUS') ? 'opposite' : 'general';
  // A half turn is q = (0, u): the axis rotationBetween chose is its vector
  // part, with the sign it chose (axisAngleFromQuat may report −u, the same
  // rotation).
  return { ok: true, q, axisAngle: rl.axisAngleFromQuat(q), turned: rl.rotateVector(q, a), kind, halfTurnAxis: [q.x, q.y, q.z] };
}
