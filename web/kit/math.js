// Formulas as real mathematics: MathML, which Chromium, Firefox and Safari
// draw natively. A formula is written in a small notation, close to how it
// reads, as a tagged template:
//
//   math`θ = atan2(‖a × b‖, a · b)`       one formula (an inline <math>;
//                                         displayMath: on a line of its own)
//   formula`u = frac{a × b}{‖a × b‖}       a block of them, one per line
//           q = (cos frac{θ}{2}, u sin frac{θ}{2})`
//
// Notation: a letter is a variable (italic); a word of letters or digits
// is upright (sin, atan2, rotationBetween), and a known function name is
// followed by the invisible function application; a number is a number;
// x_i and x^2 are scripts, {…} groups, frac{a}{b} and sqrt{x} are what they
// say, "text" is upright text, (…), […], ‖…‖ and |…| are fenced groups,
// a prime ′ or a transpose ᵀ follows what it marks (Rᵀ, R_0ᵀ, v′); anything else (= + − × ·
// ( ) ‖ [ ] ,) is an operator. Values put in with ${…} are data, never
// notation: a number becomes <mn> (kit/format.js), a string <mtext>.
import { formatNumber } from './format.js';

const MATHML = 'http://www.w3.org/1998/Math/MathML';
const FUNCTIONS = new Set(['sin', 'cos', 'tan', 'atan2', 'arccos', 'arcsin', 'exp', 'log', 'det', 'tr']);
// FUNCTION APPLICATION after a function name, with the thin space of sin θ
// (not every engine gives it one).
const APPLY = '\u2061';
const TIGHT = { lspace: '0', rspace: '0' };
// Marks that follow what they mark, raised already by the font: the prime
// and the transpose ᵀ (the modifier letter sits where a superscript T
// should, also in the fonts of systems without a math font, where an
// <msup> goes too high).
const RAISED = ['′', 'ᵀ'];

// The tokens of a template: its strings cut into {kind, text}, its values
// as {kind: 'value', value}.
export function tokens(strings, values = []) {
  const out = [];
  strings.forEach((s, i) => {
    const re = /(\s+)|"([^"]*)"|(\d+(?:\.\d+)?)|([^\P{L}ᵀ](?:[^\P{L}ᵀ]|\p{N})*)|(.)/gsu;
    for (const m of s.matchAll(re)) {
      if (m[1] !== undefined) out.push({ kind: 'space' });
      else if (m[2] !== undefined) out.push({ kind: 'text', text: m[2] });
      else if (m[3] !== undefined) out.push({ kind: 'number', text: m[3] });
      else if (m[4] !== undefined) out.push({ kind: 'word', text: m[4] });
      else if (m[5] !== undefined) out.push({ kind: 'op', text: m[5] });
    }
    if (i < values.length) out.push({ kind: 'value', value: values[i] });
  });
  return out;
}

// Fences and the operator that closes each: a fenced part is grouped, so
// that its fences stretch around it and space as fences.
const FENCES = { '(': ')', '[': ']', '‖': '‖', '|': '|' };
const CLOSING = new Set(Object.values(FENCES));

// The tree of a formula's tokens: {tag, text, attrs?} leaves and {tag, children}.
export function parse(list) {
  let i = 0;
  const peek = (text) => i < list.length && list[i].kind === 'op' && list[i].text === text;
  const skipSpace = () => {
    while (i < list.length && list[i].kind === 'space') i += 1;
  };
  // A space typed between two operands (‖a‖ ‖b‖, u sin θ) is a thin space;
  // around operators MathML spaces by itself.
  const operand = (tok) => tok && tok.kind !== 'space' && !(tok.kind === 'op' && !FENCES[tok.text]);
  const row = (close) => {
    const items = [];
    const more = () => i < list.length && !peek('}') && !(close && peek(close));
    while (more()) {
      if (list[i].kind === 'space') {
        i += 1;
        const last = items[items.length - 1];
        if (last && last.tag !== 'mo' && operand(list[i])) items.push({ tag: 'mspace', attrs: { width: '0.1667em' } });
      } else items.push(...scripted());
    }
    return items;
  };
  const group = (children) => (children.length === 1 ? children[0] : { tag: 'mrow', children });
  const base = () => {
    skipSpace();
    const tok = list[i++];
    if (!tok) return group([]); // frac{a} with no {b}: an empty place
    if (tok.kind === 'op' && tok.text === '{') {
      const inner = row();
      if (peek('}')) i += 1;
      return group(inner);
    }
    if (tok.kind === 'op' && FENCES[tok.text]) {
      const inner = row(FENCES[tok.text]);
      const close = i < list.length && !peek('}') ? [leaf(list[i++])] : [];
      return group([leaf(tok), ...inner, ...close]);
    }
    if (tok.kind === 'word' && tok.text === 'frac') return { tag: 'mfrac', children: [base(), base()] };
    if (tok.kind === 'word' && tok.text === 'sqrt') return { tag: 'msqrt', children: [base()] };
    return leaf(tok);
  };
  const scripted = () => {
    let b = base();
    let sub = null;
    let sup = null;
    const attach = () => {
      if (sub && sup) b = { tag: 'msubsup', children: [b, sub, sup] };
      else if (sub || sup) b = { tag: sub ? 'msub' : 'msup', children: [b, sub || sup] };
      sub = sup = null;
    };
    for (;;) {
      const mark = ['_', '^', ...RAISED].find(peek);
      if (!mark) break;
      i += 1;
      if (mark === '_') sub = base();
      else if (mark === '^') sup = base();
      else {
        attach(); // R_0ᵀ: the transpose of R_0
        b = { tag: 'mrow', children: [b, { tag: 'mo', text: mark, attrs: TIGHT }] };
      }
    }
    attach();
    const applies = b.tag === 'mi' && FUNCTIONS.has(b.text);
    return applies ? [b, { tag: 'mo', text: APPLY, attrs: { lspace: '0', rspace: '0.1667em' } }] : [b];
  };
  return group(row());
}

function leaf(tok) {
  if (tok.kind === 'value') {
    if (typeof tok.value === 'number') return { tag: 'mn', text: formatNumber(tok.value) };
    return { tag: 'mtext', text: String(tok.value) };
  }
  const tag = { text: 'mtext', number: 'mn', word: 'mi', op: 'mo' }[tok.kind];
  // Fences keep their size: the formulas here are one line high, and
  // without a math font a stretched fence grows too far.
  const attrs = tag === 'mo' && (FENCES[tok.text] || CLOSING.has(tok.text)) ? { stretchy: 'false' } : undefined;
  return { tag, text: tok.text, attrs };
}

// A tree as MathML elements (text set as text).
function build(node) {
  const el = document.createElementNS(MATHML, node.tag);
  for (const [k, v] of Object.entries(node.attrs || {})) el.setAttribute(k, v);
  if (node.children) el.append(...node.children.map(build));
  else if (node.text !== undefined) el.textContent = node.text;
  return el;
}

// One formula: an inline <math>.
export function math(strings, ...values) {
  const el = document.createElementNS(MATHML, 'math');
  el.append(build(parse(tokens(strings, values))));
  return el;
}

// One formula on a line of its own: a display <math>.
export function displayMath(strings, ...values) {
  const el = math(strings, ...values);
  el.setAttribute('display', 'block');
  return el;
}

// A block of formulas, one per line of the template, each a display <math>
// (css/kit.css .formula).
export function formula(strings, ...values) {
  const lines = [[[], []]];
  strings.forEach((s, i) => {
    s.split('\n').forEach((part, k) => {
      if (k > 0) lines.push([[], []]);
      lines[lines.length - 1][0].push(part);
    });
    if (i < values.length) lines[lines.length - 1][1].push(values[i]);
  });
  const blocks = lines.filter(([ss]) => ss.join('').trim() !== '').map(([ss, vs]) => displayMath(ss, ...vs));
  const box = document.createElement('div');
  box.className = 'formula';
  box.append(...blocks);
  return box;
}
