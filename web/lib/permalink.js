// The converter's state in the URL fragment, readable by a person:
//   #euler=ZYX:72,45,60&deg          (upper case intrinsic, lower case extrinsic)
//   #quat=1,0,0,0  #rotvec=0,0,90&deg  #axis=0,0,1&angle=90&deg
//   #matrix=1,0,0;0,1,0;0,0,1  (kept as typed, even when it is not a rotation)
//   &rad  &order=xyzw
// A fragment is data, never markup: every value goes through the core's
// parsers, and what cannot be read is ignored and named.

import { errorText } from './dom.js';
import { registerZh } from './i18n.js';
import { settingText as num } from '../kit/format.js';
import { splitList } from '../kit/list.js';

registerZh({
  '{key}: only one rotation per link': '{key}：一个链接只能有一个旋转',
  '{key} (not a setting RotLab knows)': '{key}（不是 RotLab 的设置）',
  '{key}: {why}': '{key}：{why}',
});

// A key's value in the notation of rl.parseRotation: euler= holds it whole
// (ZYX:72,45,60), the other keys name the form (quat=1,0,0,0 is
// quat:1,0,0,0; axis=0,0,1&angle=90 is axis:0,0,1:90).
function rotationText(key, value, params) {
  if (key === 'euler') return value;
  if (key === 'axis') return `axis:${value}:${params.get('angle') || ''}`;
  return `${key}:${value}`;
}

// {input, seq, degrees, order, ignored[]} where input is an analyze() input
// (or null: keep the default rotation) and each entry of ignored is
// {key, why: 'one-rotation' | 'unknown' | 'error', error} (ignoredText
// says it in a language).
export function readLink(hash, rl) {
  const params = new URLSearchParams(String(hash || '').replace(/^#/, ''));
  const degrees = !params.has('rad');
  const order = params.get('order') === 'xyzw' ? 'xyzw' : 'wxyz';
  const out = { input: null, seq: null, degrees, order, ignored: [] };
  for (const [key, value] of params) {
    if (FORMS.includes(key)) {
      if (out.input) {
        out.ignored.push({ key, why: 'one-rotation' });
        continue;
      }
      try {
        out.input = readRotation(rotationText(key, value, params), rl, { degrees, order });
        if (out.input.euler) out.seq = out.input.euler.seq;
      } catch (error) {
        out.input = null;
        out.ignored.push({ key, why: 'error', error });
      }
    } else if (!['deg', 'rad', 'order', 'angle'].includes(key)) {
      out.ignored.push({ key, why: 'unknown' });
    }
  }
  return out;
}
const FORMS = ['euler', 'quat', 'matrix', 'rotvec', 'axis'];

// An entry of readLink's ignored list, in the language of t.
export function ignoredText({ key, why, error }, t) {
  if (why === 'one-rotation') return t('{key}: only one rotation per link', { key });
  if (why === 'unknown') return t('{key} (not a setting RotLab knows)', { key });
  return t('{key}: {why}', { key, why: errorText(error, t) });
}

// The fragment for the converter's current state.
export function writeLink({ seq, angles, matrix, degrees, order }) {
  const parts = [];
  if (matrix) parts.push(`matrix=${matrix.map((r) => r.map(num).join(',')).join(';')}`);
  else parts.push(`euler=${seq}:${angles.map((a) => num(degrees ? (a * 180) / Math.PI : a)).join(',')}`);
  parts.push(degrees ? 'deg' : 'rad');
  if (order === 'xyzw') parts.push('order=xyzw');
  return `#${parts.join('&')}`;
}

// One rotation as the value of a widget's setting (a link key or an element
// attribute such as from="…") or a field: any text rl.parseRotation reads,
// in the same notations as the converter's keys
//   ZYX:72,45,60          Euler angles (upper case intrinsic, lower extrinsic)
//   quat:1,0,0,0          a quaternion, w,x,y,z (x,y,z,w with order xyzw;
//                         wxyz:… and xyzw:… name the order)
//   rotvec:0,0,90         a rotation vector (its components are angles)
//   axis:0,0,1:90         an axis and an angle
//   matrix:1,0,0;0,1,0;0,0,1
// every number an expression, or code pasted from scipy, three.js, GLM or
// Eigen. Angles in degrees unless `degrees` is false. Returns an analyze()
// input; throws the core's Error (code and params) when the text is not a
// rotation.
export function readRotation(text, rl, { degrees = true, order = 'wxyz' } = {}) {
  return rl.parseRotation(String(text), { unit: degrees ? 'deg' : 'rad', order });
}

// The setting's text for a rotation: its Euler angles in `seq` (readable),
// or the quaternion when asked for, in the host's `order` (w,x,y,z, or
// x,y,z,w with 'xyzw'): readRotation with the same order and degrees reads
// it back.
export function writeRotation(analysis, { degrees = true, seq = null, form = 'euler', order = 'wxyz' } = {}) {
  if (form === 'quat') {
    const q = analysis.quat;
    const parts = order === 'xyzw' ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z];
    return `quat:${parts.map(num).join(',')}`;
  }
  const e = analysis.euler;
  if (seq && e.seq !== seq) throw new Error('writeRotation: analyze the rotation with the sequence to write');
  return `${e.seq}:${e.angles.map((a) => num(degrees ? (a * 180) / Math.PI : a)).join(',')}`;
}

// readRotation of the text as typed or, when that does not read, of
// `${head}:${text}`: a bare list in a field that expects one form (three
// Euler angles in the field's sequence, four quaternion components in the
// host's order). When neither reads, the error is the bare list's (0,0,0,0:
// a zero quaternion, with its column in the text as typed), unless that
// reading could not start (the text is no list of that form: code, or
// another form), where the text's error as typed says why.
// Returns {input, text}: the text that read.
export function readRotationAs(head, typed, rl, opts) {
  const text = String(typed).trim();
  try {
    return { input: readRotation(text, rl, opts), text };
  } catch (asTyped) {
    try {
      return { input: readRotation(`${head}:${text}`, rl, opts), text: `${head}:${text}` };
    } catch (asList) {
      const inTyped = withoutHead(asList, head.length + 1);
      const noList = !inTyped || (NOT_READ.includes(asList.code) && inTyped.params.line === 1 && inTyped.params.column === 1);
      throw noList ? asTyped : inTyped;
    }
  }
}

// Codes of a reading that could not go on where it stopped.
const NOT_READ = ['ROTATION_NUMBER', 'ROTATION_EXPECTED', 'ROTATION_UNRECOGNISED'];

// An error of the core about `${head}:${text}` with its columns on the
// first line moved onto the text (shift: the head and its colon); null for
// an error without a place.
function withoutHead(e, shift) {
  const p = e && e.params;
  if (!p || typeof p.line !== 'number' || typeof p.column !== 'number') return null;
  const move = (line, column) => (line === 1 ? Math.max(1, column - shift) : column);
  const params = { ...p, column: move(p.line, p.column) };
  if (typeof p.openColumn === 'number') params.openColumn = move(p.openLine, p.openColumn);
  return Object.assign(new Error(e.message), { code: e.code, params });
}

// The entries of a link-notation text `head:a,b,c` as typed (sqrt(2)/2
// stays sqrt(2)/2), when its head is one of `heads` and it has n of them;
// otherwise null (the caller takes the core's numbers). Only where the
// entries are cut: what they mean is the core's (readRotation).
export function typedEntries(text, heads, n) {
  const s = String(text).trim();
  const colon = s.indexOf(':');
  if (colon < 0 || !heads.includes(s.slice(0, colon))) return null;
  const parts = splitList(s.slice(colon + 1));
  return parts.length === n && parts.every((p) => p !== '') ? parts : null;
}
