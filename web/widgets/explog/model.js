// The exponential and logarithm maps between rotation vectors and
// rotations, both ways the lecture writes them: r → [r]× → R = exp([r]×)
// (Rodrigues' formula) and back by log, and q = exp(r/2) for unit
// quaternions with the half angle, back by 2 log q. At 180° the log is
// two-valued: r and −r are the same half turn. The model: state in, numbers
// from the core (rl.playground.so3Exp, so3Log, quatExp, quatLog) out; it
// lays out [r]× and halves r; no DOM.
import { formatNumber, shownAsZero } from '../../kit/format.js';
import { joinList } from '../../kit/list.js';
import { vectorSetting } from '../../kit/state.js';

// 90° about z, in degrees (the unit the widget starts in).
export const PRESET = ['0', '0', '90'];

// The settings (kit/state.js readSettings) → the texts of the fields of r,
// as typed, read as angles in the unit of the link; the preset where r does
// not read.
export function startState(rl, { read, t, degrees }) {
  return (
    read(
      'r',
      vectorSetting(t, (p) => rl.parseAngle(p, degrees ? 'deg' : 'rad')),
    ) || PRESET
  );
}

// What getState() writes: r when it differs from the preset (always in
// radians: the preset is in degrees), rad.
export function stateOf(texts, degrees) {
  const pairs = [];
  const text = joinList(texts);
  if (!degrees || text !== joinList(PRESET)) pairs.push(['r', text]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// [r]×, the cross-product matrix of r: notation, the components of r put
// where [r]× w = r × w needs them.
export const hat = ([x, y, z]) => [
  [0, -z, y],
  [z, 0, -x],
  [-y, x, 0],
];

// r (radians) → {ok: true, v, hat, R, log (so3Log), half, q, minusQ,
// twoLog, twoLogMinus, theta, kind} or {ok: false, error}.
export function compute(rl, v) {
  try {
    const R = rl.playground.so3Exp(v);
    // The half angle: q = exp(r/2), as the lecture writes it.
    const half = v.map((x) => x / 2);
    const q = rl.playground.quatExp(half);
    const minusQ = { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
    const double = (w) => w.map((x) => 2 * x);
    const log = rl.playground.so3Log(R);
    const theta = rl.playground.vectorInfo(v, v).normA;
    const twoLog = double(rl.playground.quatLog(q));
    const twoLogMinus = double(rl.playground.quatLog(minusQ));
    return { ok: true, v, hat: hat(v), R, log, half, q, minusQ, twoLog, twoLogMinus, theta, kind: kindOf(log, v, theta) };
  } catch (error) {
    return { ok: false, error };
  }
}

// Two vectors are "the same" when they print the same.
const samePrinted = (a, b) => a.every((x, i) => formatNumber(x) === formatNumber(b[i]));

// The case, from the core's warnings and the digits shown: half-turn (the
// log is two-valued), identity (θ shows as 0), wrapped (log R is not r: r
// is longer than 180°), same.
export function kindOf(log, v, theta) {
  if (log.warnings.some((w) => w.code === 'LOG_HALF_TURN')) return 'half-turn';
  if (shownAsZero(theta)) return 'identity';
  return samePrinted(log.rotvec, v) ? 'same' : 'wrapped';
}
