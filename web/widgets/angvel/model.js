// Angular velocity from two orientations a time step apart: the constant
// ω that turns q0 into q1 in dt, in world axes (q1 = exp(ω dt / 2) q0) and
// in the object's own axes (q1 = q0 exp(ω_b dt / 2), ω_b = R0ᵀ ω). The
// model: state in, numbers from the core (rl.playground.angularVelocity,
// rl.quatMultiply, rl.rotateVector) out; no DOM.
import { WXYZ } from '../../kit/constants.js';
import { shownAsZero } from '../../kit/format.js';
import { ownError } from '../../kit/list.js';
import { quatSetting, rotvecText } from '../../kit/state.js';

const HALF = 'sqrt(1/2)';
// 90° about x, then (0.5, 0.5, 0.5, 0.5): a turn by 90° about z in world axes.
export const PRESET = { from: { w: HALF, x: HALF, y: '0', z: '0' }, to: { w: '0.5', x: '0.5', y: '0.5', z: '0.5' }, dt: '0.5' };

// The settings (kit/state.js readSettings) → {from, to, dt}: the ends as
// quaternion entry texts {w, x, y, z} (any rotation rl.parseRotation
// reads), dt as typed (a positive number of seconds); the preset where a
// key does not read.
export function startState(rl, settings) {
  const { read, t } = settings;
  const end = quatSetting(rl, settings);
  const dt = (text) => {
    if (!(rl.parseNumber(text) > 0)) throw ownError(t('dt must be a positive number of seconds'));
    return String(text).trim();
  };
  return { from: read('from', end) || PRESET.from, to: read('to', end) || PRESET.to, dt: read('dt', dt) || PRESET.dt };
}

const samePreset = (texts, preset) => WXYZ.every((c) => String(texts[c]).trim() === preset[c]);

// What getState() writes: the ends that differ from the preset as rotation
// vectors in the unit shown (a link that does not depend on the host's
// quaternion order), dt, rad.
export function stateOf(rl, { from, to, dt }, degrees) {
  const pairs = [];
  for (const [key, texts] of [
    ['from', from],
    ['to', to],
  ])
    if (!samePreset(texts, PRESET[key])) pairs.push([key, rotvecText(rl, texts, degrees)]);
  if (String(dt).trim() !== PRESET.dt) pairs.push(['dt', String(dt).trim()]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// q0, q1 ({w, x, y, z}, need not be unit) and dt → {ok: true, a, b (the
// unit ends), w (angularVelocity: world, body, angle, warnings), dqWorld,
// dqBody, check (R0ᵀ ω), speed, kind, sketch} or {ok: false, error, input:
// 'q0' | 'q1' | 'dt'} (the argument the core names).
export function compute(rl, q0, q1, dt) {
  let w;
  try {
    w = rl.playground.angularVelocity(q0, q1, dt);
  } catch (error) {
    const named = error.params && error.params.argument;
    return { ok: false, error, input: ['q1', 'dt'].includes(named) ? named : 'q0' };
  }
  const a = rl.quatNormalize(q0);
  const b = rl.quatNormalize(q1);
  const dqWorld = rl.quatMultiply(b, rl.quatConjugate(a));
  const speed = rl.playground.vectorInfo(w.world, w.world).normA;
  const result = {
    ok: true,
    a,
    b,
    w,
    dqWorld,
    dqBody: rl.quatMultiply(rl.quatConjugate(a), b),
    check: rl.rotateVector(rl.quatConjugate(a), w.world),
    speed,
  };
  return { ...result, kind: kindOf(w, dqWorld), sketch: sketchItems(rl, result) };
}

// The case, from the core's warnings and the digits shown: half-turn (ω's
// direction is decided by rounding), still (θ shows as 0), far-side
// (q0 · q1 < 0: the core went to −q1), general.
export function kindOf(w, dqWorld) {
  if (w.warnings.some((x) => x.code === 'VELOCITY_HALF_TURN')) return 'half-turn';
  if (shownAsZero(w.angle)) return 'still';
  return dqWorld.w < 0 ? 'far-side' : 'general';
}

const column = (m, j) => [m[0][j], m[1][j], m[2][j]];

// The sketch (kit/sketch.js items): the two frames side by side (their
// places are only for the drawing: both turn about the same point), ω
// between them at unit length (its size is printed).
export function sketchItems(rl, { a, b, w, speed }) {
  const items = [];
  for (const [q, x, label] of [
    [a, -1.3, 'R0'],
    [b, 1.3, 'R1'],
  ]) {
    const R = rl.matrixFromQuat(q);
    const o = [x, 0, 0];
    ['a', 'b', 'c'].forEach((cls, j) => items.push({ kind: 'arrow', from: o, to: column(R, j).map((v, i) => v + o[i]), cls }));
    items.push({ kind: 'dot', at: o, cls: 'd', r: 2.5, label, below: true });
  }
  if (speed > 0) items.push({ kind: 'arrow', to: w.world.map((x) => x / speed), cls: 'i', label: 'ω' });
  return items;
}
