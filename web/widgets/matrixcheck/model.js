// Is a typed 3 × 3 matrix a rotation? The lecture's tests: MᵀM = I
// (orthogonal) and det M = +1 (not a reflection); the rotation nearest to a
// matrix that fails them; and the rotation axis read off R − Rᵀ, which is
// 2 sin θ [u]×, so it vanishes at 0° and 180°. The model: state in, numbers
// from the core out (rl.checkMatrix, rl.analyze, rl.nearestRotation,
// rl.playground.skewAxis, rl.axisAngleFromMatrix); no DOM.
import { readMatrix, writeMatrix } from '../../kit/state.js';

// 120° about (1, 1, 1)/√3: u′ = (1, 1, 1), tr R = 0.
export const PRESET = [
  ['0', '0', '1'],
  ['1', '0', '0'],
  ['0', '1', '0'],
];

// The settings (kit/state.js readSettings) → the entry texts, row by row.
export const startState = (rl, { read, t }) => read('matrix', (text) => readMatrix(text, rl, t)) || PRESET;

// What getState() writes: the matrix when it differs from the preset.
export function stateOf(rows, degrees) {
  const pairs = [];
  if (writeMatrix(rows) !== writeMatrix(PRESET)) pairs.push(['matrix', writeMatrix(rows)]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// M (rows of numbers) → {ok: true, m, check, kind, r, skew, axis, sketch}
// or {ok: false, error} should the core refuse it (it reads every finite
// matrix we know of, the zero matrix and entries near 1.7e308 included).
//   kind: rotation | reflection (orthogonal, det −1) | not-orthogonal
//   r: M itself when it is a rotation, else its nearest rotation
//   skew: rl.playground.skewAxis(r): R − Rᵀ, its vector, sin, cos, θ, axis
//   axis: axisCase(rl, skew, r)
export function compute(rl, m) {
  try {
    const check = rl.checkMatrix(m);
    const codes = new Set(rl.analyze({ matrix: m }).warnings.map((w) => w.code));
    const kind = check.isRotation ? 'rotation' : codes.has('REFLECTION') && !codes.has('NOT_ORTHOGONAL') ? 'reflection' : 'not-orthogonal';
    const r = kind === 'rotation' ? m : rl.nearestRotation(m);
    const skew = rl.playground.skewAxis(r);
    const axis = axisCase(rl, skew, r);
    return { ok: true, m, check, kind, r, skew, axis, sketch: sketchItems(m, r, kind, axis) };
  } catch (error) {
    return { ok: false, error };
  }
}

// Where the axis comes from. R − Rᵀ = 2 sin θ [u]× vanishes at θ = 0 and at
// θ = 180°; the core's SKEW_ZERO says which (params.halfTurn),
// NEAR_HALF_TURN its tolerance. → {kind, axis, tolerance?}:
//   general: the axis read off R − Rᵀ
//   near-half-turn, half-turn: the quaternion route's (axisAngleFromMatrix)
//   identity: none
export function axisCase(rl, skew, r) {
  const warning = (code) => skew.warnings.find((w) => w.code === code);
  const viaQuat = () => rl.axisAngleFromMatrix(r).axis;
  const near = warning('NEAR_HALF_TURN');
  if (near && skew.axis) return { kind: 'near-half-turn', axis: viaQuat(), tolerance: near.params.tolerance };
  if (skew.axis) return { kind: 'general', axis: skew.axis };
  const zero = warning('SKEW_ZERO');
  if (zero && zero.params.halfTurn) return { kind: 'half-turn', axis: viaQuat() };
  return { kind: 'identity', axis: null };
}

const column = (m, j) => [m[0][j], m[1][j], m[2][j]];

// The sketch (kit/sketch.js items): the axis as a grey line, the columns of
// M (where it takes the basis vectors) and, dashed, those of R when M is
// not a rotation.
export function sketchItems(m, r, kind, { axis }) {
  const items = [];
  if (axis) items.push({ kind: 'line', from: axis.map((x) => -1.2 * x), to: axis.map((x) => 1.2 * x), cls: 'g' });
  ['a', 'b', 'c'].forEach((cls, j) => {
    if (kind !== 'rotation') items.push({ kind: 'arrow', to: column(r, j), cls, dashed: true });
    items.push({ kind: 'arrow', to: column(m, j), cls, label: ['M e_x', 'M e_y', 'M e_z'][j] });
  });
  return items;
}
