// The swing–twist split of a rotation about an axis d: q = swing · twist,
// where the twist turns about d and the swing about an axis perpendicular
// to d (how a joint limit treats the bone's own roll apart from where the
// bone points). Singular when the swing is a half turn: then every twist
// fits. The model: state in, numbers from the core (rl.playground.swingTwist,
// rl.quatMultiply, rl.rotateVector) out; no DOM.
import { WXYZ } from '../../kit/constants.js';
import { shownAsZero } from '../../kit/format.js';
import { joinList } from '../../kit/list.js';
import { quatSetting, rotvecText, vectorSetting } from '../../kit/state.js';

// 90° about z, then 90° about x; split about z.
export const PRESET = { q: { w: '0.5', x: '0.5', y: '-0.5', z: '0.5' }, axis: ['0', '0', '1'] };

// The settings (kit/state.js readSettings) → {q, axis}: q as entry texts
// {w, x, y, z} (any rotation rl.parseRotation reads), the axis as three
// texts as typed (not zero); the preset where a key does not read.
export function startState(rl, settings) {
  const { read, t } = settings;
  const axis = (text) => {
    const parts = vectorSetting(t, (p) => rl.parseNumber(p))(text);
    rl.quatFromAxisAngle(
      parts.map((p) => rl.parseNumber(p)),
      0,
    ); // a zero axis throws the core's message
    return parts;
  };
  return { q: read('q', quatSetting(rl, settings)) || PRESET.q, axis: read('axis', axis) || PRESET.axis };
}

// What getState() writes: q when it differs from the preset, as a rotation
// vector in the unit shown (independent of the host's quaternion order),
// the axis as typed, rad.
export function stateOf(rl, { q, axis }, degrees) {
  const pairs = [];
  if (!WXYZ.every((c) => String(q[c]).trim() === PRESET.q[c])) pairs.push(['q', rotvecText(rl, q, degrees)]);
  if (joinList(axis) !== joinList(PRESET.axis)) pairs.push(['axis', joinList(axis)]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// q ({w, x, y, z}, need not be unit) and d → {ok: true, s (swingTwist:
// swing, twist, swingAngle, twistAngle, warnings), d, qn (q normalised),
// check (swing · twist), kind, sketch} or {ok: false, error, input: 'q' |
// 'axis'} (the argument the core names).
export function compute(rl, q, d) {
  let s;
  try {
    s = rl.playground.swingTwist(q, d);
  } catch (error) {
    return { ok: false, error, input: error.params && error.params.argument === 'axis' ? 'axis' : 'q' };
  }
  const qn = rl.quatNormalize(q);
  const kind = kindOf(s);
  return { ok: true, s, d, qn, check: rl.quatMultiply(s.swing, s.twist), kind, sketch: sketchItems(rl, s, d, qn, kind) };
}

// The case, from the core's warnings and the digits shown: half-swing (the
// twist is undefined), near-half-swing, twist-only, swing-only, general.
export function kindOf(s) {
  const codes = new Set(s.warnings.map((w) => w.code));
  if (codes.has('TWIST_UNDEFINED')) return 'half-swing';
  if (codes.has('TWIST_NEAR_UNDEFINED')) return 'near-half-swing';
  if (shownAsZero(s.swingAngle)) return 'twist-only';
  if (shownAsZero(s.twistAngle)) return 'swing-only';
  return 'general';
}

// The sketch (kit/sketch.js items), at unit length: d, and e, the part of
// (1, 1, 0) (or of (0, 1, 1), when that lies close to d) perpendicular to
// d; where q takes them, and the arcs of the swing (d to q d) and of the
// twist (swing e to q e, about q d).
export function sketchItems(rl, s, d, qn, kind) {
  const length = (v) => rl.playground.vectorInfo(v, v).normA;
  const unit = (v) => v.map((x) => x / length(v));
  const ud = unit(d);
  let e = rl.playground.vectorInfo([1, 1, 0], ud).rejection;
  if (length(e) < 0.3) e = rl.playground.vectorInfo([0, 1, 1], ud).rejection;
  const ue = unit(e);
  const qd = rl.rotateVector(qn, ud);
  const se = rl.rotateVector(s.swing, ue);
  const arc = (about, angle, from, r) =>
    Array.from({ length: 25 }, (_, i) => rl.rodrigues(about, (angle * i) / 24, from).map((x) => x * r));
  const items = [
    { kind: 'arrow', to: ud, cls: 'g', label: 'd' },
    { kind: 'arrow', to: qd, cls: 'i', label: 'q d' },
    { kind: 'arrow', to: se, cls: 'a', dashed: true },
    { kind: 'arrow', to: rl.rotateVector(qn, ue), cls: 'a', label: 'q e' },
  ];
  const swingAxis = rl.axisAngleFromQuat(s.swing);
  if (kind !== 'twist-only') items.push({ kind: 'path', points: arc(swingAxis.axis, swingAxis.angle, ud, 0.4), cls: 'i' });
  if (kind !== 'swing-only' && kind !== 'half-swing') items.push({ kind: 'path', points: arc(qd, s.twistAngle, se, 0.55), cls: 'a' });
  return items;
}
