'use strict';
// The formula notation of web/kit/math.js: the MathML tree a formula text
// becomes (the DOM part only turns this tree into elements).
const { loadWebModule } = require('../web-module.cjs');

const { tokens, parse } = loadWebModule('web/kit/math.js');
// A tree as compact markup, for reading the expectations.
const show = (n) => {
  const attrs = Object.entries(n.attrs || {})
    .map(([k, v]) => ` ${k}="${v}"`)
    .join('');
  return n.children ? `<${n.tag}${attrs}>${n.children.map(show).join('')}</${n.tag}>` : `<${n.tag}${attrs}>${n.text || ''}</${n.tag}>`;
};
const mathml = (text, values = []) => show(parse(tokens(text.split('$'), values)));
const APPLY = '<mo lspace="0" rspace="0.1667em">\u2061</mo>';
const fence = (c) => `<mo stretchy="false">${c}</mo>`;

test('letters are italic identifiers, words upright, numbers numbers, the rest operators', () => {
  expect(mathml('θ = 2 · rotationBetween')).toBe('<mrow><mi>θ</mi><mo>=</mo><mn>2</mn><mo>·</mo><mi>rotationBetween</mi></mrow>');
});

test('a function name is followed by the function application and its thin space', () => {
  expect(mathml('cos θ')).toBe(`<mrow><mi>cos</mi>${APPLY}<mi>θ</mi></mrow>`);
});

test('fenced parts are grouped, and their fences do not stretch', () => {
  expect(mathml('‖a × b‖')).toBe(`<mrow>${fence('‖')}<mi>a</mi><mo>×</mo><mi>b</mi>${fence('‖')}</mrow>`);
  expect(mathml('[u]_×')).toBe(`<msub><mrow>${fence('[')}<mi>u</mi>${fence(']')}</mrow><mo>×</mo></msub>`);
});

test('scripts, fractions, roots, text and primes', () => {
  expect(mathml('R^"T"')).toBe('<msup><mi>R</mi><mtext>T</mtext></msup>');
  expect(mathml('x_1^2')).toBe('<msubsup><mi>x</mi><mn>1</mn><mn>2</mn></msubsup>');
  expect(mathml('frac{a}{2}')).toBe('<mfrac><mi>a</mi><mn>2</mn></mfrac>');
  expect(mathml('sqrt{2}')).toBe('<msqrt><mn>2</mn></msqrt>');
  expect(mathml('v′')).toBe('<mrow><mi>v</mi><mo lspace="0" rspace="0">′</mo></mrow>');
  expect(mathml('R_0ᵀ')).toBe('<mrow><msub><mi>R</mi><mn>0</mn></msub><mo lspace="0" rspace="0">ᵀ</mo></mrow>');
  expect(mathml('Rᵀ')).toBe('<mrow><mi>R</mi><mo lspace="0" rspace="0">ᵀ</mo></mrow>');
});

test("a space typed between two operands is a thin space; around operators it is MathML's", () => {
  expect(mathml('‖a‖ ‖b‖')).toBe(
    `<mrow><mrow>${fence('‖')}<mi>a</mi>${fence('‖')}</mrow><mspace width="0.1667em"></mspace><mrow>${fence('‖')}<mi>b</mi>${fence('‖')}</mrow></mrow>`,
  );
  expect(mathml('a + b')).toBe(mathml('a+b'));
});

test('values put in are data: numbers in the page format, text as text, never notation', () => {
  expect(mathml('θ = $ rad', [Math.PI])).toBe(
    '<mrow><mi>θ</mi><mo>=</mo><mn>3.141593</mn><mspace width="0.1667em"></mspace><mi>rad</mi></mrow>',
  );
  expect(mathml('x = $', ['frac{<b>}{1}'])).toBe(
    '<mrow><mi>x</mi><mo>=</mo><mtext>frac{&lt;b&gt;}{1}</mtext></mrow>'.replace('&lt;', '<').replace('&gt;', '>'),
  );
});

test('an incomplete formula still gives a tree: a missing place is empty', () => {
  expect(mathml('frac{a}')).toBe('<mfrac><mi>a</mi><mrow></mrow></mfrac>');
  expect(mathml('(a')).toBe(`<mrow>${fence('(')}<mi>a</mi></mrow>`);
});
