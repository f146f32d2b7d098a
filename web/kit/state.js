// A widget's settings: opts.state (URLSearchParams from a link fragment,
// embed.html#widget=between&a=1,0,0, or from the attributes of
// <rotlab-widget name="between" a="1,0,0">, same keys, same text) read key
// by key, the preset where a key is absent or its text does not read, and
// what did not read named (translated) in `ignored`. Values are data: each
// goes through the core's parsers (rl.parseNumber, rl.parseVector,
// rl.parseRotation), never run, and is kept as typed where it can be, so
// that a link reopens what the person sees.
import { translateMessage } from '../lib/messages.js';
import { registerZh, translator } from '../lib/i18n.js';
import { readRotationAs, typedEntries } from '../lib/permalink.js';
import { quatComps, WXYZ } from './constants.js';
import { angleSettingText } from './format.js';
import { ownError, splitList } from './list.js';

registerZh({
  '{key}: {why}': '{key}：{why}',
  'write a vector as three numbers x,y,z': '向量写成三个数 x,y,z',
  'write a matrix as three rows of three numbers: r;r;r': '矩阵写成三行、每行三个数：r;r;r',
});

// The settings a widget starts from. read(key, parse) → parse(text) of the
// key's text, or undefined when the key is absent or its text does not read
// (the reason is then in `ignored`); refuse(key, e) names a value that read
// but is refused as a whole (a zero axis).
export function readSettings(opts = {}) {
  const t = translator(opts.lang);
  const order = opts.order === 'xyzw' ? 'xyzw' : 'wxyz';
  const state = opts.state instanceof URLSearchParams ? opts.state : new URLSearchParams(opts.state || '');
  const ignored = [];
  const refuse = (key, e) => ignored.push(t('{key}: {why}', { key, why: e && e.own ? e.message : translateMessage(e, t) }));
  const read = (key, parse) => {
    if (!state.has(key)) return undefined;
    try {
      return parse(state.get(key));
    } catch (e) {
      refuse(key, e);
      return undefined;
    }
  };
  return { t, order, comps: quatComps(order), state, degrees: !state.has('rad'), ignored, read, refuse };
}

// readSettings, and how a widget tells its host that its settings changed:
// changed(pairs) calls opts.onState() when the pairs getState() gives differ
// from the last ones reported (the first call only records them); notify()
// calls it unconditionally.
export function widgetState(opts = {}) {
  const onState = typeof opts.onState === 'function' ? opts.onState : () => {};
  let last = null;
  const changed = (pairs) => {
    const text = JSON.stringify(pairs);
    if (last !== null && text !== last) onState();
    last = text;
  };
  return { ...readSettings(opts), changed, notify: () => onState() };
}

// A vector setting → its three entries as texts, as typed (sqrt(2)/2
// stays). parse: how one entry reads (rl.parseNumber when left out, or an
// angle in the widget's unit); it throws the core's message. Plain numbers
// may also be written in the core's other notations ([1 0 0], 1 0 0), which
// give the numbers. t: the widget's translator, for a list of entries that
// read but are not three; without it (the widgets not yet split into model
// and view) the core says what is wrong.
export function readVector(text, rl, t, parse) {
  const one = parse || ((p) => rl.parseNumber(p));
  const parts = splitList(text);
  const filled = parts.every((p) => p !== '');
  if (parts.length === 3 && filled) return parts.map((p) => (one(p), p));
  const wrongCount = filled && parts.every((p) => reads(one, p));
  if (parse || (t && wrongCount)) throw ownError(t('write a vector as three numbers x,y,z'));
  return rl.parseVector(String(text)).map((x) => String(x));
}

function reads(parse, text) {
  try {
    parse(text);
    return true;
  } catch {
    return false;
  }
}

// A 3 × 3 matrix setting "r;r;r" → its rows of entry texts, as typed.
export function readMatrix(text, rl, t) {
  const why = t('write a matrix as three rows of three numbers: r;r;r');
  const rows = String(text).split(';');
  if (rows.length !== 3) throw ownError(why);
  const m = rows.map((r) => splitList(r, 3, why));
  m.flat().forEach((x) => rl.parseNumber(x)); // throws the core's message
  return m;
}

// The setting's text for matrix entry texts: rows joined by ';'.
export const writeMatrix = (rows) => rows.map((r) => r.map((x) => String(x).trim()).join(',')).join(';');

// A quaternion setting → its entries as texts {w, x, y, z}: any text
// rl.parseRotation reads (lib/permalink.js readRotationAs), or four bare
// numbers in the host's order. A quaternion written as wxyz:…, xyzw:… or
// quat:… keeps its entries as typed; any other quaternion (code) gives its
// components as read, not normalised; any other form its unit quaternion.
export function readQuat(text, rl, order, degrees = true) {
  const { input, text: read } = readRotationAs('quat', text, rl, { order, degrees });
  const head = read.slice(0, read.indexOf(':'));
  const parts = typedEntries(read, ['quat', 'wxyz', 'xyzw'], 4);
  if (input.quat && parts) return Object.fromEntries(quatComps(head === 'quat' ? order : head).map((c, i) => [c, parts[i]]));
  const q = input.quat || rl.analyze(input).quat;
  return Object.fromEntries(WXYZ.map((c) => [c, String(q[c])]));
}

// Quaternion entry texts {w, x, y, z} as a setting in the host's order,
// the order named: a link stays right when the host's order changes.
export const writeQuat = (texts, order) =>
  `${order}:${quatComps(order)
    .map((c) => String(texts[c]).trim())
    .join(',')}`;

// Quaternion entry texts {w, x, y, z} as a setting that does not depend on
// the quaternion order at all: the rotation vector, in the unit shown.
export function rotvecText(rl, texts, degrees) {
  const r = rl.rotvecFromQuat(Object.fromEntries(WXYZ.map((c) => [c, rl.parseNumber(texts[c])])));
  return `rotvec:${r.map((x) => angleSettingText(x, degrees)).join(',')}`;
}

// Readers for read(key, …): vectorSetting(t, parse) is readVector with its
// entries read by parse; quatSetting(rl, {degrees, order}) is readQuat.
export const vectorSetting = (t, parse) => (text) => readVector(text, null, t, parse);
export const quatSetting =
  (rl, { degrees, order }) =>
  (text) =>
    readQuat(text, rl, order, degrees);
