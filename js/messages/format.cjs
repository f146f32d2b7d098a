'use strict';
// Sentences from templates: one renderer for every message of RotLab, in
// Node (an Error's and a warning's `message`, English) and in the page (any
// language). A template is a string with placeholders {param} or
// {param|format}, or a list of [condition, string] pairs, the first whose
// condition holds on the params (null: always). Formats:
//   (none)   a text as it is, a number by C's %.3g, an int as is
//   gN       a number by C's %.Ng (1e-06, 0.0707107)
//   e        a number as JavaScript writes it exponentially (1e-7)
//   degN     an angle (radians) in degrees by %.Ng, with °
//   degsN    three angles as [a°, b°, c°]
//   axis1, axis3   the first or third axis letter of a sequence
//   vs:X     a number with the fewest digits (3 or more) that tell it
//            apart from X, a param or a literal number: a length of
//            0.9999995 is not written "1" beside "not 1"
//   quoted   a text as typed, in quotes, cut at 40 characters
//   phrase   a token (or a bool) through the catalogue's phrases
// Numbers that are not finite are written as words ("a value too large to
// show"), so that no message says NaN or Infinity.

const WORDS = {
  huge: { en: 'a value too large to show', zh: '一个大到无法显示的值' },
  nan: { en: 'a value that is not a number', zh: '一个不是数的值' },
};
const word = (x, lang) => {
  const w = Number.isNaN(x) ? WORDS.nan : WORDS.huge;
  return w[lang] || w.en;
};

// C's %.<p>g, which the sentences used when the core wrote them.
function formatG(x, p, lang) {
  if (!Number.isFinite(x)) return word(x, lang);
  if (x === 0) return '0';
  const [mantissa, exp] = x.toExponential(p - 1).split('e');
  const e = Number(exp);
  const strip = (s) => (s.includes('.') ? s.replace(/0+$/, '').replace(/\.$/, '') : s);
  if (e < -4 || e >= p) return `${strip(mantissa)}e${e < 0 ? '-' : '+'}${String(Math.abs(e)).padStart(2, '0')}`;
  return strip(x.toFixed(Math.max(0, p - 1 - e)));
}

const degrees = (r) => (r * 180) / Math.PI;
const AXES = 'XYZ';

function quoted(s) {
  let n = Math.min(s.length, 40);
  // Not inside a surrogate pair.
  if (n < s.length && /[\uDC00-\uDFFF]/.test(s[n])) n--;
  // eslint-disable-next-line no-control-regex
  const shown = s.slice(0, n).replace(/[\u0000-\u001f]/g, '?');
  return `'${shown}${s.length > n ? '...' : ''}'`;
}

function apart(x, other, lang) {
  for (let p = 3; p < 17; p++) {
    const s = formatG(x, p, lang);
    if (Number(s) !== other) return s;
  }
  return formatG(x, 17, lang);
}

function formatValue(value, format, lang, phrases, name, params) {
  if (format && format.startsWith('vs:')) {
    const ref = format.slice(3);
    return apart(value, ref in params ? params[ref] : Number(ref), lang);
  }
  const digits = format && Number(format.replace(/^\D+/, ''));
  if (!format) {
    if (typeof value === 'number') return Number.isInteger(value) ? String(value) : formatG(value, 3, lang);
    return String(value);
  }
  if (/^g\d+$/.test(format)) return formatG(value, digits, lang);
  if (format === 'e') return Number.isFinite(value) ? value.toExponential() : word(value, lang);
  if (/^deg\d+$/.test(format)) return `${formatG(degrees(value), digits, lang)}°`;
  if (/^degs\d+$/.test(format)) return `[${value.map((a) => `${formatG(degrees(a), digits, lang)}°`).join(', ')}]`;
  if (format === 'axis1') return seqAxis(value, 0);
  if (format === 'axis3') return seqAxis(value, 2);
  if (format === 'quoted') return quoted(String(value));
  if (format === 'phrase') {
    const entry = phrases[name] && phrases[name][String(value)];
    if (!entry) throw new Error(`messages: no phrase for ${name} = ${value}`);
    return entry[lang] || entry.en;
  }
  throw new Error(`messages: unknown format ${format}`);
}

function seqAxis(seq, i) {
  return AXES[seq.toUpperCase().charCodeAt(i) - 88] === undefined ? '?' : seq[i];
}

const PLACEHOLDER = /\{(\w+)(?:\|([\w:.]+))?\}/g;

// The template's text for these params (a list of cases picks one).
function pick(template, params) {
  if (typeof template === 'string') return template;
  for (const [when, text] of template) if (!when || when(params)) return text;
  throw new Error('messages: no case of the template applies');
}

// Chinese needs no space between two Chinese characters (or Chinese
// punctuation); the templates keep spaces around their placeholders.
const CJK = '\\u3000-\\u303f\\u4e00-\\u9fff\\uff00-\\uffef';
const tidy = (s) => s.replace(new RegExp(`(?<=[${CJK}]) +(?=[${CJK}])`, 'g'), '');

function fill(text, params, lang, phrases) {
  const out = text.replace(PLACEHOLDER, (whole, name, format) => {
    if (!(name in params)) return whole;
    // A phrase may itself hold placeholders ({length} in "an array of length {length}").
    const value = formatValue(params[name], format, lang, phrases, name, params);
    return format === 'phrase' ? fill(value, params, lang, phrases) : value;
  });
  return lang === 'zh' ? tidy(out) : out;
}

// Every placeholder name a template uses, over all its cases (tests).
function placeholders(template) {
  const texts = typeof template === 'string' ? [template] : template.map(([, t]) => t);
  const names = new Set();
  for (const t of texts) for (const m of t.matchAll(PLACEHOLDER)) names.add(m[1]);
  return names;
}

module.exports = { fill, pick, placeholders, formatG };
