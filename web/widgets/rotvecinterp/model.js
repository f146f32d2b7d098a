// Interpolating rotation vectors, the lecture's two ways: component-wise,
// r_t = (1 − t) r0 + t r1, which is a rotation at every t but does not
// follow the rotations (near 180° it can go the long way round), and through
// the offset rotation, R_t = exp(t log(R1 R0ᵀ)) R0, which turns along the
// shorter arc at a constant rate. The model: state in, numbers from the
// core out (rl.playground.rotvecPaths for the whole paths,
// rl.playground.rotvecLerp at t); no DOM.
import { angleSettingText, formatAngle, settingText } from '../../kit/format.js';
import { joinList, ownError } from '../../kit/list.js';
import { readRotationAs, typedEntries } from '../../lib/permalink.js';

// 170° and −170° about z: 20° apart across 180°, where the two ways part.
export const PRESET = { from: ['0', '0', '170'], to: ['0', '0', '-170'], t: 0.5 };
export const SAMPLES = 128;

// The settings (kit/state.js readSettings) → {from, to, t}: each end as
// three field texts (rotvec:x,y,z as typed; any other rotation the core
// reads as its rotation vector, in the unit of the widget), t in [0, 1].
export function startState(rl, { read, t, degrees, order }) {
  const end = (text) => {
    const { input, text: typed } = readRotationAs('rotvec', text, rl, { degrees, order });
    const parts = input.rotvec && typedEntries(typed, ['rotvec'], 3);
    return parts || rl.analyze(input).rotvec.map((x) => angleSettingText(x, degrees));
  };
  const param = (text) => {
    const v = rl.parseNumber(text);
    if (!(v >= 0 && v <= 1)) throw ownError(t('t must be a number from 0 to 1'));
    return v;
  };
  const start = { from: read('from', end) || PRESET.from, to: read('to', end) || PRESET.to, t: read('t', param) };
  if (start.t === undefined) start.t = PRESET.t;
  return start;
}

// What getState() writes: the ends (always in radians: the preset is in
// degrees), t, rad.
export function stateOf({ from, to }, t, degrees) {
  const pairs = [];
  for (const [key, texts] of [
    ['from', from],
    ['to', to],
  ])
    if (!degrees || joinList(texts) !== joinList(PRESET[key])) pairs.push([key, `rotvec:${joinList(texts)}`]);
  if (t !== PRESET.t) pairs.push(['t', settingText(t)]);
  if (!degrees) pairs.push(['rad', '']);
  return pairs;
}

// Both ways over t from r0 to r1 (radians) → {ok: true, v0, v1, probe,
// componentWise, offset} (each path {turned, speedMin, speedMax, points})
// or {ok: false, error}.
export function paths(rl, v0, v1) {
  try {
    return { ok: true, v0, v1, ...rl.playground.rotvecPaths(v0, v1, { samples: SAMPLES + 1 }) };
  } catch (error) {
    return { ok: false, error };
  }
}

// How the two ways compare, to the digits shown in the unit: same (they
// turn alike), long-way (component-wise turns more than a quarter turn
// further: across the ball through 0), differ.
export function pathKind({ componentWise: cw, offset: off }, degrees) {
  if (formatAngle(cw.turned, degrees) === formatAngle(off.turned, degrees)) return 'same';
  return cw.turned > off.turned + Math.PI / 2 ? 'long-way' : 'differ';
}

// The two ways at t → {lerp (rotvecLerp: componentWise, offset, apart),
// quats {cw, off}, sketch}: the sketch (kit/sketch.js items) has both paths
// of the probe p, where each takes p at t, and R0 p and R1 p.
export function at(rl, path, t) {
  const lerp = rl.playground.rotvecLerp(path.v0, path.v1, t);
  const quats = { cw: rl.quatFromRotvec(lerp.componentWise), off: rl.quatFromRotvec(lerp.offset) };
  const sketch = [];
  for (const [k, p, cls] of [
    ['cw', path.componentWise, 'h'],
    ['off', path.offset, 'c'],
  ]) {
    sketch.push({ kind: 'path', points: p.points, cls });
    sketch.push({ kind: 'dot', at: rl.rotateVector(quats[k], path.probe), cls });
  }
  sketch.push({ kind: 'dot', at: path.offset.points[0], cls: 'd', r: 2.5, label: 'R0 p' });
  sketch.push({ kind: 'dot', at: path.offset.points[SAMPLES], cls: 'd', r: 2.5, label: 'R1 p' });
  return { lerp, quats, sketch };
}
