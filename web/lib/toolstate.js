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
//                rotation of lib/permalink.js readRotation (ZYX:90,0,0, ...)
import { fmt } from './dom.js';
import { registerZh } from './i18n.js';
import { readRotation } from './permalink.js';
import { ownError, quatComps, readSettings, splitList } from './settings.js';

registerZh({
  'write three numbers x,y,z': '请写三个数 x,y,z',
  'write four numbers {comps}, or {order}:{comps}': '请写四个数 {comps}，或 {order}:{comps}',
});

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

// A quaternion setting → its entries as texts {w, x, y, z}.
export function readQuat(text, rl, order, t) {
  const s = String(text).trim();
  const tag = /^(wxyz|xyzw|quat):/.exec(s);
  const listOrder = tag && tag[1] !== 'quat' ? tag[1] : order;
  const body = tag ? s.slice(tag[0].length) : s;
  const parts = splitList(body);
  if (parts.length === 4 && parts.every((p) => p !== '')) {
    entries(parts, rl.parseNumber);
    return Object.fromEntries(quatComps(listOrder).map((c, i) => [c, parts[i]]));
  }
  if (!tag && s.includes(':')) {
    // Another form of rotation: its unit quaternion, to 15 digits.
    const q = rl.analyze(readRotation(s, rl, { order })).quat;
    return Object.fromEntries(['w', 'x', 'y', 'z'].map((c) => [c, fmt(q[c], 15)]));
  }
  const comps = quatComps(listOrder).join(',');
  throw ownError(t('write four numbers {comps}, or {order}:{comps}', { comps, order: listOrder }));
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
