'use strict';
// The sentences of parseRotation's errors (js/messages/rotation-text.cjs):
// every code of wire/codes/rotation-text.cjs has an English and a Chinese
// template that uses all its params, and every case of it renders with no
// placeholder left, on the first line and below it, for every kind of
// thing found.
const { fill, pick, placeholders } = require('../../js/messages/format.cjs');
const sentences = require('../../js/messages/rotation-text.cjs');
const wire = require('../../wire/codes/rotation-text.cjs');

const codes = Object.entries(wire.codes);

function sample(type, name) {
  if (type.startsWith('token:')) return wire.tokens[type.slice(6)][0];
  return { text: name === 'found' ? 'foo' : `<${name}>`, int: 3, bool: true }[type];
}

// Transitional: ROTATION_NUMBER's detail is the parser's English sentence,
// (an empty entry carries none now that the parser's errors are codes).
const LEFT_OUT = {};

test.each(codes)('%s has English and Chinese sentences that use all its params', (code, { params }) => {
  const t = sentences.templates[code];
  expect(t).toBeDefined();
  for (const lang of ['en', 'zh']) {
    const left = (LEFT_OUT[code] || {})[lang] || [];
    expect([...placeholders(t[lang])].sort()).toEqual(
      Object.keys(params)
        .filter((p) => !left.includes(p))
        .sort(),
    );
  }
});

test.each(codes)('%s renders every case without a placeholder left', (code, { params }) => {
  const base = Object.fromEntries(Object.entries(params).map(([name, type]) => [name, sample(type, name)]));
  const variants = [];
  for (const line of [1, 4])
    for (const seen of wire.tokens.rotationSeen)
      for (const flag of [true, false]) variants.push({ ...base, line, openLine: line, seen, comments: flag, head: flag ? 'euler' : '' });
  // tokens of the code's own lists
  for (const [name, type] of Object.entries(params))
    if (type.startsWith('token:')) for (const value of wire.tokens[type.slice(6)]) variants.push({ ...base, [name]: value });
  for (const p of variants)
    for (const lang of ['en', 'zh']) {
      const text = fill(pick(sentences.templates[code][lang], p), p, lang, sentences.phrases);
      expect(text).not.toMatch(/\{\w+(\|[\w:.]+)?\}/);
      expect(text).toContain(String(p.line > 1 ? p.line : p.column)); // the place is named
    }
});

test('a place on the first line names only the column', () => {
  const p = { function: 'parseRotation', argument: 'text', line: 1, column: 10, seen: 'text', found: 'foo', expected: 'number' };
  expect(fill(pick(sentences.templates.ROTATION_EXPECTED.en, p), p, 'en', sentences.phrases)).toBe(
    "parseRotation: text: expected a number at column 10, found 'foo'",
  );
  const below = { ...p, line: 2, seen: 'end' };
  expect(fill(pick(sentences.templates.ROTATION_EXPECTED.zh, below), below, 'zh', sentences.phrases)).toBe(
    'parseRotation：text：在第 2 行第 10 列应当是一个数，遇到的是文本末尾',
  );
});
