// Vectors, as the lecture's review of linear algebra starts: the dot and
// cross products, the angle between a and b, and a split of a into its
// projection onto b and the rest (the rejection). The model: state in,
// numbers from the core (rl.playground.vectorInfo) out; no DOM.
import { shownAsZero } from '../../kit/format.js';
import { joinList } from '../../kit/list.js';
import { readVector } from '../../kit/state.js';

// a and b in the xy-plane, 45° apart; a × b along z.
export const PRESET = { a: ['2', '1', '0'], b: ['1', '3', '0'] };

// The settings (kit/state.js readSettings) → the field texts it starts
// with: {a, b} as typed, the preset where a key does not read.
export function startState(rl, { read, t }) {
  const vector = (text) => readVector(text, rl, t);
  return { a: read('a', vector) || PRESET.a, b: read('b', vector) || PRESET.b };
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

// The vectors a and b (numbers) → {ok: true, info (vectorInfo), kind,
// sketch} or, when the core refuses, {ok: false, error, input: 'a' | 'b'}
// (the argument the core names).
export function compute(rl, a, b) {
  let info;
  try {
    info = rl.playground.vectorInfo(a, b);
  } catch (error) {
    return { ok: false, error, input: error.params && error.params.argument === 'b' ? 'b' : 'a' };
  }
  return { ok: true, info, kind: kindOf(info), sketch: sketchItems(rl, info, a, b) };
}

// The case the result is in, from the core's warnings: zero-a, zero-b,
// parallel, opposite; perpendicular where a · b shows as 0; else general.
export function kindOf(info) {
  const codes = new Set(info.warnings.map((w) => w.code));
  if (codes.has('ZERO_VECTOR')) return info.normA === 0 ? 'zero-a' : 'zero-b';
  if (codes.has('PARALLEL')) return 'parallel';
  if (codes.has('OPPOSITE')) return 'opposite';
  if (shownAsZero(info.dot)) return 'perpendicular';
  return 'general';
}

// The sketch (kit/sketch.js items): a × b drawn at the length of the longer
// of a and b (it has another unit: a length squared), the arc θ from a
// towards b (turned by the core's rodrigues), b, the split of a, and a.
export function sketchItems(rl, info, a, b) {
  const items = [];
  const longest = Math.max(info.normA, info.normB);
  if (info.crossNorm > 0) {
    items.push({ kind: 'arrow', to: info.cross.map((x) => (x * longest) / info.crossNorm), cls: 'c', label: 'a × b' });
    const steps = 24;
    const r = 0.3 * Math.min(info.normA, info.normB);
    const arc = Array.from({ length: steps + 1 }, (_, i) =>
      rl.rodrigues(info.cross, (info.angle * i) / steps, a).map((x) => (x * r) / info.normA),
    );
    items.push({ kind: 'path', points: arc, cls: 'f' });
  }
  items.push({ kind: 'arrow', to: b, cls: 'b', label: 'b' });
  items.push({ kind: 'arrow', to: info.projection, cls: 'd' });
  items.push({ kind: 'line', from: info.projection, to: a, cls: 'e', dashed: true });
  items.push({ kind: 'arrow', to: a, cls: 'a', label: 'a' });
  return items;
}
