// Settings of the lecture's tool widgets (between, rodrigues, quatcalc,
// transform): read from opts.state with the preset as fallback, written
// back as the text the fields hold, so that a link reopens what the user
// sees. Values are data: each goes through the core's parsers, and what
// does not read is named (translated) in `ignored`.
//
//   vectors      1,0,0           (each entry as typed: sqrt(2)/2 stays)
//   quaternions  wxyz:1,0,0,0  or  xyzw:0,0,0,1   (the order named: a link
//                stays right when the host's order changes), or
//                1,0,0,0 / quat:1,0,0,0 in the host's order, or any
//                rotation of lib/permalink.js readRotation (ZYX:90,0,0,
//                R.from_quat([...]), ...)
import { readRotationAs, typedEntries } from './permalink.js';
import { quatComps, readSettings, splitList } from './settings.js';

// The texts of entries that each parse; throws the first problem.
function entries(parts, parse) {
  for (const p of parts) parse(p);
  return parts;
}

// A vector setting → its three entries as texts. Other notations the core
// reads ([1 0 0], 1 0 0) give the numbers.
export function readVector(text, rl) {
  const parts = splitList(text);
  if (parts.length === 3 && parts.every((p) => p !== '')) return entries(parts, rl.parseNumber);
  return rl.parseVector(String(text)).map((x) => String(x));
}

// A quaternion setting → its entries as texts {w, x, y, z}: any text
// lib/permalink.js readRotation reads, or four bare numbers in the host's
// order. A quaternion written as wxyz:…, xyzw:… or quat:… keeps its entries
// as typed; any other quaternion (code) gives its components as read, not
// normalised; any other form its unit quaternion.
export function readQuat(text, rl, order, degrees = true) {
  const { input, text: read } = readRotationAs('quat', text, rl, { order, degrees });
  const head = read.slice(0, read.indexOf(':'));
  const parts = typedEntries(read, ['quat', 'wxyz', 'xyzw'], 4);
  if (input.quat && parts) return Object.fromEntries(quatComps(head === 'quat' ? order : head).map((c, i) => [c, parts[i]]));
  const q = input.quat || rl.analyze(input).quat;
  return Object.fromEntries(['w', 'x', 'y', 'z'].map((c) => [c, String(q[c])]));
}

export const writeQuat = (texts, order) => `${order}:${quatComps(order).map((c) => String(texts[c]).trim()).join(',')}`;

// The settings a widget starts from (lib/settings.js readSettings), and
// changed(pairs): opts.onState(), only when the state really changed.
export function settings(opts = {}) {
  let last = null;
  const changed = (pairs) => {
    const text = JSON.stringify(pairs);
    if (last !== null && text !== last && typeof opts.onState === 'function') opts.onState();
    last = text;
  };
  return { ...readSettings(opts), changed };
}
