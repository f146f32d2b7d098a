'use strict';
// One catalogue of sentences (js/messages/*.cjs) for every message code of
// wire/codes/*.cjs (contract v1.2, issue 10 §3):
// (a) statically: every code has an English and a Chinese template; each
//     template uses every param of its code (in its text, in the phrases of
//     its {x|phrase} placeholders, or, for a param that only picks the case,
//     in a case's condition) and no param the code lacks; every phrase list
//     covers every value of its token list or bool; formats fit param types.
// (b) dynamically: every message the core produces — from calling rl with
//     every kind of bad input and every warning-producing input — renders in
//     Chinese with no {placeholder} left, no NaN or Infinity, and no English
//     words but identifiers; its English is the Error's or warning's message.
// (c) the codes the core produced cover every code of wire/codes except
//     those listed below with the reason.

const fs = require('fs');
const path = require('path');
const { loadRotLab } = require('../..');
const { render, CATALOGUE, LANGUAGES } = require('../../js/messages/index.cjs');
const { placeholders } = require('../../js/messages/format.cjs');
const schema = require('../../wire/schema.cjs');
const { ROOT, loadPage } = require('./i18n-check.cjs');

// Every subject of wire/codes (one file each).
const SUBJECTS = require('fs')
  .readdirSync(require('path').join(__dirname, '../../wire/codes'))
  .filter((f) => f.endsWith('.cjs'))
  .map((f) => f.replace(/\.cjs$/, ''));
const SPECS = Object.fromEntries(SUBJECTS.map((s) => [s, require(`../../wire/codes/${s}.cjs`)]));
const CODES = Object.assign({}, ...Object.values(SPECS).map((s) => s.codes));
const TOKENS = Object.assign({}, ...Object.values(SPECS).map((s) => s.tokens || {}));

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// ------------------------------------------------------------ (a) the catalogue

// The cases of a template: [condition or null, text].
const casesOf = (t) => (typeof t === 'string' ? [[null, t]] : t);

// The params a condition reads: `p.name` for its first parameter `p`, as
// the conditions are written ((p) => p.angle === 0, (p) => p.a && p.b).
function conditionParams(fn) {
  // A combined condition (format.cjs allOf) says which params it reads.
  if (fn.params) return new Set(fn.params);
  const src = String(fn);
  const m = /^\s*(?:function\s*\w*\s*)?\(?\s*(\w+)/.exec(src);
  expect(m).not.toBeNull();
  const used = new Set();
  for (const x of src.matchAll(new RegExp(`\\b${m[1]}\\s*\\.\\s*(\\w+)|\\b${m[1]}\\[['"](\\w+)['"]\\]`, 'g'))) used.add(x[1] || x[2]);
  // A condition that hands its params on whole cannot be read.
  expect(new RegExp(`\\(\\s*${m[1]}\\s*\\)\\s*[^=]`).test(src.replace(/^[^=]*=>/, ''))).toBe(false);
  return used;
}

const PLACEHOLDER = /\{(\w+)(?:\|([\w:.]+))?\}/g;

// name → format, over every case of a template.
function formatsOf(template) {
  const out = [];
  for (const [, text] of casesOf(template)) for (const m of text.matchAll(PLACEHOLDER)) out.push([m[1], m[2] || '']);
  return out;
}

// Every param a template uses, in one language.
function usedParams(code, lang) {
  const entry = CATALOGUE[code];
  const template = entry.template[lang];
  const used = placeholders(template);
  for (const [when] of casesOf(template)) if (when) for (const p of conditionParams(when)) used.add(p);
  // The phrases of {x|phrase} may hold placeholders ({length} in "an array of length {length}").
  for (const [name, format] of formatsOf(template))
    if (format === 'phrase')
      for (const phrase of Object.values(entry.phrases[name] || {})) for (const p of placeholders(phrase[lang])) used.add(p);
  return used;
}

// Params a template may leave out, with the reason.
const UNUSED_OK = {
  // The parser's sentences (parseNumber, parseVector, parseMatrix,
  // parseAngle) are about their one text argument, and name the function and
  // the place, as they always have; the argument is in params for code.
  ...Object.fromEntries(Object.keys(require('../../wire/codes/text.cjs').codes).map((c) => [c, ['argument']])),
};

describe('(a) the catalogue has every code of wire/codes, in English and Chinese', () => {
  const all = Object.keys(CODES);

  test('the catalogue and wire/codes have the same codes', () => {
    expect(Object.keys(CATALOGUE).sort()).toEqual([...all].sort());
    expect(LANGUAGES).toEqual(['en', 'zh']);
  });

  test.each(all)('%s: a template in each language, using every param of the code and no other', (code) => {
    const params = Object.keys(CODES[code].params);
    for (const lang of LANGUAGES) {
      const template = CATALOGUE[code].template[lang];
      expect([lang, typeof template === 'string' || Array.isArray(template)]).toEqual([lang, true]);
      const used = usedParams(code, lang);
      const missing = params.filter((p) => !used.has(p) && !(UNUSED_OK[code] || []).includes(p));
      const unknown = [...used].filter((p) => !params.includes(p));
      expect({ code, lang, missing, unknown }).toEqual({ code, lang, missing: [], unknown: [] });
      // A list of cases ends with one that always applies.
      if (Array.isArray(template)) expect(template[template.length - 1][0]).toBeNull();
      // An Error's sentence starts with the function (the page leaves it out).
      if ('function' in CODES[code].params) expect(casesOf(template).every(([, t]) => /^\{function\}(: |：)/.test(t))).toBe(true);
    }
  });

  test.each(all)('%s: each language has the same cases, in the same order', (code) => {
    const [en, zh] = LANGUAGES.map((l) => casesOf(CATALOGUE[code].template[l]));
    expect(zh.length).toBe(en.length);
    en.forEach(([when], i) => expect(String(zh[i][0])).toBe(String(when)));
  });

  test.each(all)('%s: every {x|phrase} has a phrase, in each language, for every value x can take', (code) => {
    const entry = CATALOGUE[code];
    for (const lang of LANGUAGES)
      for (const [name, format] of formatsOf(entry.template[lang])) {
        if (format !== 'phrase') continue;
        const type = CODES[code].params[name];
        const values = type === 'bool' ? ['true', 'false'] : type.startsWith('token:') ? TOKENS[type.slice(6)] : null;
        expect({ code, name, type, values: values !== null }).toEqual({ code, name, type, values: true });
        const phrases = entry.phrases[name] || {};
        for (const v of values)
          for (const l of LANGUAGES) expect([code, name, v, l, typeof (phrases[v] || {})[l]]).toEqual([code, name, v, l, 'string']);
        // and nothing that no token list or bool has (a subject's phrases of
        // one name serve its codes whose params of that name take different lists)
        const known = new Set(['true', 'false', ...Object.values(TOKENS).flat()]);
        expect(Object.keys(phrases).filter((k) => !known.has(k))).toEqual([]);
      }
  });

  test.each(all)('%s: each format fits the type of its param', (code) => {
    const FITS = {
      '': ['text', 'num', 'int', 'angle', 'seq'],
      e: ['num', 'angle'],
      quoted: ['text'],
      phrase: ['bool', 'token'],
      axis1: ['seq'],
      axis3: ['seq'],
    };
    for (const lang of LANGUAGES)
      for (const [name, format] of formatsOf(CATALOGUE[code].template[lang])) {
        const type = CODES[code].params[name].split(':')[0];
        let fits;
        if (/^g\d+$/.test(format) || format.startsWith('vs:')) fits = ['num', 'angle', 'int'];
        else if (/^deg\d+$/.test(format)) fits = ['angle'];
        else if (/^degs\d+$/.test(format)) fits = ['vec3'];
        else fits = FITS[format];
        expect({ code, lang, name, format, fits: (fits || []).includes(type) }).toEqual({ code, lang, name, format, fits: true });
        // vs:X compares with a param of the code or a number.
        if (format.startsWith('vs:')) {
          const ref = format.slice(3);
          expect(ref in CODES[code].params || Number.isFinite(Number(ref))).toBe(true);
        }
      }
  });

  test('the web page renders through the same catalogue (web/lib/messages.js is a thin wrapper)', () => {
    const page = loadPage([], "export * from './web/lib/messages.js';");
    const zh = page.translator('zh');
    const e = new Error('x');
    e.code = 'NOT_A_ROTATION';
    e.params = { function: 'quatFromMatrix', argument: 'm', error: 0, tolerance: 1e-6, determinant: -1 };
    expect(page.translateMessage(e, zh)).toBe(render(e.code, e.params, 'zh', { withFunction: false }));
    expect(page.translateMessage(e, zh)).toBe('m 不是旋转矩阵：它的行列式为 -1，所以它是一个反射（旋转矩阵的行列式为 +1）');
    const w = { code: 'NOT_UNIT', params: { norm: 2, tolerance: 1e-9 }, message: '' };
    expect(page.translateWarning(w, zh)).toBe(render(w.code, w.params, 'zh'));
    // An Error the page made itself is shown as it is.
    expect(page.translateMessage(new Error('something new'), zh)).toBe('something new');
    const source = fs.readFileSync(path.join(ROOT, 'web', 'lib', 'messages.js'), 'utf8');
    expect(source.split('\n').length).toBeLessThan(60);
    expect(source).not.toMatch(/new RegExp|matchMessage/);
  });
});

// ------------------------------------------------------------ (b) what the core produces

const Q = (w, x, y, z) => ({ w, x, y, z });
const I3 = () => [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
const diag = (a, b, c) => [
  [a, 0, 0],
  [0, b, 0],
  [0, 0, c],
];
const Rx = (a) => [
  [1, 0, 0],
  [0, Math.cos(a), -Math.sin(a)],
  [0, Math.sin(a), Math.cos(a)],
];
const R45 = [
  [Math.SQRT1_2, -Math.SQRT1_2, 0],
  [Math.SQRT1_2, Math.SQRT1_2, 0],
  [0, 0, 1],
];

const NOT_A_NUMBER = [undefined, null, '1', true, 1n, Symbol('s'), () => 1, [1], {}, new Float64Array(1), NaN, Infinity, -Infinity];
const BAD_VECTOR = [
  undefined,
  null,
  5,
  '1 2 3',
  { x: 1, y: 2, z: 3 },
  [1, 2],
  [1, 2, 3, 4],
  new Float64Array(2),
  [[1], [2], [3]],
  ['1', 0, 0],
  [null, 0, 0],
  [NaN, 0, 0],
  [0, Infinity, 0],
  [0, 0, -Infinity],
];
const BAD_QUAT = [
  undefined,
  null,
  1,
  '1',
  [1, 0, 0, 0],
  new Float64Array(4),
  Q(1, 0, 0),
  { w: '1', x: 0, y: 0, z: 0 },
  Q(NaN, 0, 0, 0),
  Q(0, Infinity, 0, 0),
  Q(1, 0, 0, -Infinity),
];
const ZERO_QUAT = [Q(0, 0, 0, 0), Q(-0, -0, -0, -0)];
const BAD_MATRIX = [
  undefined,
  null,
  7,
  '1 0 0; 0 1 0; 0 0 1',
  I3().slice(0, 2),
  [...I3(), [0, 0, 0]],
  [
    [1, 0],
    [0, 1],
    [0, 0],
  ],
  [1, 0, 0, 0, 1, 0, 0, 0, 1],
  [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, '1'],
  ],
  [
    [NaN, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ],
  [
    [1, 0, 0],
    [0, 1, Infinity],
    [0, 0, 1],
  ],
];
const NOT_A_ROTATION = [
  diag(2, 2, 2),
  diag(0, 0, 0),
  diag(1, 1, -1),
  diag(-1, -1, -1),
  R45.map((r) => r.map((x) => x * 1e200)),
  [
    [1, 2, 3],
    [0, 4, 5],
    [1, 0, 6],
  ],
  Rx(0.3).map((r) => r.map((x) => x * (1 + 1e-6))),
];
// Quoted as typed: long, with quotes or control characters, markup,
// placeholders, cut inside a multi-byte character.
const BAD_SEQ = [
  undefined,
  null,
  123,
  ['X', 'Y', 'Z'],
  'xYz',
  'XYZX',
  'XY',
  '',
  'XXY',
  'ABC',
  "it's",
  'X\u0007Z',
  'é'.repeat(30),
  'Z'.repeat(60),
  '\uD800XY',
  '<b>x</b>',
  '{seq}',
  '😀'.repeat(25),
];
const BAD_METHOD = [undefined, null, 42, 'lerp', 'SLERP', '', '\uDC00', '{method|phrase}'];
const BAD_TEXT = [undefined, null, 42, ['1'], {}, '1\uD800'];
const BAD_UNIT = [undefined, null, 1, 'degrees', '', '\uD800'];

const KINDS = {
  num: [0.5, NOT_A_NUMBER],
  vec: [[1, 2, 3], BAD_VECTOR],
  dir: [
    [0, 0, 1],
    [...BAD_VECTOR, [0, 0, 0]],
  ],
  quatAlgebra: [Q(1, 0, 0, 0), BAD_QUAT],
  quat: [Q(1, 0, 0, 0), [...BAD_QUAT, ...ZERO_QUAT]],
  mat: [I3(), BAD_MATRIX],
  rot: [I3(), [...BAD_MATRIX, ...NOT_A_ROTATION]],
  seq: ['XYZ', BAD_SEQ],
  method: ['slerp', BAD_METHOD],
  text: ['1', BAD_TEXT],
  unit: ['rad', BAD_UNIT],
  parseOptions: [{}, [null, 'deg', { unit: 'grad' }, { unit: 5 }]],
  rotationOptions: [{}, [null, 'deg', { unit: 'grad' }, { order: 'wzyx' }, { order: 5 }]],
  pathOptions: [{}, [5, { samples: 1 }, { samples: 1.5 }, { samples: NaN }, { samples: 1e6 }, { samples: 'many' }]],
  interpolateOptions: [{}, [null, 5, { arc: 'long' }, { arc: 1 }, { arc: '\uD800' }]],
  curveOptions: [
    {},
    [
      5,
      { samples: 1 },
      { samples: 1.5 },
      { samples: NaN },
      { samples: 'many' },
      { longerArc: 'yes' },
      { point: [NaN, 0, 0] },
      { point: 3 },
      { seq: 'abc' },
      { seq: 7 },
    ],
  ],
  analyzeOptions: [
    {},
    [
      null,
      5,
      { seq: 'abc' },
      { seq: 7 },
      { seq: '\uD800' },
      { digits: 0 },
      { digits: 2.5 },
      { digits: 18 },
      { digits: NaN },
      { digits: '3' },
    ],
  ],
  rotvec: [
    [0.1, 0.2, 0.3],
    [...BAD_VECTOR, [1.7e308, 1.7e308, 0]],
  ],
  dt: [0.1, [...NOT_A_NUMBER, 0, -0.5]],
};

// Every function of rl and rl.playground (wire/schema.cjs): its arguments' kinds.
const FUNCTIONS = {
  matrixFromQuat: ['quat'],
  quatFromMatrix: ['rot'],
  matrixFromEuler: ['seq', 'vec'],
  eulerFromMatrix: ['rot', 'seq'],
  quatFromEuler: ['seq', 'vec'],
  eulerFromQuat: ['quat', 'seq'],
  matrixFromAxisAngle: ['dir', 'num'],
  axisAngleFromMatrix: ['rot'],
  quatFromAxisAngle: ['dir', 'num'],
  axisAngleFromQuat: ['quat'],
  quatFromRotvec: ['vec'],
  rotvecFromQuat: ['quat'],
  matrixFromRotvec: ['vec'],
  rotvecFromMatrix: ['rot'],
  rotateVector: ['quat', 'vec'],
  quatMultiply: ['quatAlgebra', 'quatAlgebra'],
  quatConjugate: ['quatAlgebra'],
  quatInverse: ['quat'],
  quatNormalize: ['quat'],
  rotationBetween: ['dir', 'dir'],
  rodrigues: ['dir', 'num', 'vec'],
  checkMatrix: ['mat'],
  nearestRotation: ['mat'],
  slerp: ['quat', 'quat', 'num'],
  nlerp: ['quat', 'quat', 'num'],
  interpolate: ['method', 'quat', 'quat', 'num', 'seq', 'interpolateOptions'],
  parseNumber: ['text', 'parseOptions'],
  parseVector: ['text', 'parseOptions'],
  parseMatrix: ['text', 'parseOptions'],
  parseAngle: ['text', 'unit'],
  parseRotation: ['text', 'rotationOptions'],
  'playground.interpolationCurve': ['method', 'quat', 'quat', 'curveOptions'],
  'playground.rodriguesSteps': ['dir', 'num', 'vec'],
  'playground.rotvecPaths': ['rotvec', 'rotvec', 'pathOptions'],
  'playground.eulerSequences': [],
  'playground.objectToWorld': ['quat', 'vec', 'vec'],
  'playground.worldToObject': ['quat', 'vec', 'vec'],
  'playground.vectorInfo': ['vec', 'vec'],
  'playground.skewAxis': ['mat'],
  'playground.quatExp': ['rotvec'],
  'playground.quatLog': ['quat'],
  'playground.so3Exp': ['rotvec'],
  'playground.so3Log': ['rot'],
  'playground.angularVelocity': ['quat', 'quat', 'dt'],
  'playground.swingTwist': ['quat', 'dir'],
  'playground.rotvecLerp': ['rotvec', 'rotvec', 'num'],
};

// Text typed by a person: a case for every kind of parser message.
const NESTED = '('.repeat(210) + '1' + ')'.repeat(210);
const TEXTS = {
  parseNumber: [
    '',
    '   ',
    '\n',
    '1 +',
    '1 2',
    '(1',
    '(1]',
    '1)',
    ']',
    ')',
    'foo',
    'foo(1)',
    'nan',
    'inf',
    'Infinity',
    '∞',
    'nanx',
    'infinite',
    'abcdefghijklmnopqrstuvwxyzabc',
    'sqrt',
    'sqrt 2',
    'sqrt(1, 2)',
    'atan2(1)',
    'atan2(1, 2, 3)',
    'sqrt(-1)',
    'asin(2)',
    'acos(-3)',
    '1/0',
    '1e400',
    '1e300 * 1e300',
    '1e200^2',
    '0^-1',
    '(-8)^(1/3)',
    '90 deg deg',
    '90° rad',
    'deg',
    '°',
    '2 * rad',
    'asin(1)deg',
    '2^(30deg)',
    '(30deg)^2',
    '30deg*30deg',
    '1/(30deg)',
    'sqrt(30deg)',
    NESTED,
    '-'.repeat(250) + '1',
    '1 @',
    '1 \u0007',
    '1 \u200b',
    '1 \u0301',
    '1 \ue000',
    '1 +\n2 +\n',
    '1 ;',
    '1, 2',
    '[1]',
    '1 2 3',
  ],
  parseAngle: [
    '',
    '90 deg deg',
    'pi/2 rad rad',
    'x',
    '1/0 deg',
    'asin(1)deg',
    '2^(30deg)',
    '(30deg)^2',
    '30deg*30deg',
    '1/(30deg)',
    'sqrt(30deg)',
  ],
  parseRotation: [
    '',
    'ZYX:1,2',
    'ZyX:1,2,3',
    'foo:1,2,3',
    'quat:0,0,0,0',
    'axis:0,0,0:90',
    'ZYX:1,,3',
    'ZYX:(1,2,3',
    "R.from_euler('zyx', [1, 2])",
    'R.from_mrp([1, 2, 3])',
    'hello world',
    'ZYX:1,2,foo',
    'x = 1\ny = ZYX:1,2',
  ],
  parseVector: [
    '1\n2;3',
    '1\n2 3 4',
    '1\n2',
    '[1\n2 3',
    '',
    '1, 2',
    '1 2 3 4',
    '1; 2; 3',
    '1 0 0; 0 1 0',
    '[1 2 3',
    '(1 2 3]',
    'np.array([1, 2, 3)',
    '1,, 2, 3',
    '1 2 x',
    '1\n2\n3\n4',
  ],
  parseMatrix: [
    '',
    '1 0 0; 0 1 0',
    '1 0 0; 0 1 0; 0 0 1; 1 1 1',
    '1 0; 0 1 0; 0 0 1',
    '[[1,0,0],[0,1,0],[0,0,1]',
    '[[1,0,0],[0,1,0],[0,0,1]]]',
    '1 0 0\n0 1\n0 0 1',
    '1 0 0; 0 1 0; 0 0 x',
    '1 0 0 0; 0 1 0; 0 0 1',
    '1 0 0 0\n0 1 0\n0 0 1',
    '1 0 0\n0 1 0 0\n0 0 1',
    '1 0 0\n0 1\n0 0 1\n',
    '1 0 0\n0 1 0\n0 0',
    '1 0\n0 1 0\n0 0 1',
    '[[1,0,0],\n[0,1,0],[0,0,1]',
  ],
};

// Inputs behind every warning of analyze and of the lecture functions, and
// each variant (case) of their sentences.
const deg = Math.PI / 180;
const PI = Math.PI;
const WARNING_INPUTS = [
  [{ euler: { seq: 'XYZ', angles: [0.3, PI / 2, 0] } }],
  [{ euler: { seq: 'XYZ', angles: [0.3, -PI / 2, 0.2] } }],
  [{ euler: { seq: 'XYZ', angles: [0.3, PI / 2 - 5e-8, 0.2] } }],
  [{ euler: { seq: 'XYZ', angles: [0.3, -PI / 2 + 5e-8, 0.2] } }],
  [{ euler: { seq: 'ZXZ', angles: [0.3, 0, 0.2] } }, { seq: 'ZXZ' }],
  [{ euler: { seq: 'ZXZ', angles: [0.3, PI, 0.2] } }, { seq: 'ZXZ' }],
  [{ euler: { seq: 'zyx', angles: [0.3, PI / 2, 0.2] } }, { seq: 'zyx' }],
  [{ euler: { seq: 'XYZ', angles: [0.3, 89.9 * deg, 0] } }],
  [{ euler: { seq: 'XYZ', angles: [0.3, -89.99 * deg, 0] } }],
  [{ euler: { seq: 'XZX', angles: [0.3, 0.05 * deg, 0] } }, { seq: 'XZX' }],
  [{ quat: Q(1, 0, 0, 0) }],
  [{ axisAngle: { axis: [0, 0, 1], angle: 1e-9 } }],
  [{ axisAngle: { axis: [0, 0, 1], angle: PI } }],
  [{ axisAngle: { axis: [0, 1, 1], angle: PI - 1e-9 } }],
  [{ matrix: diag(1, 1, -1) }],
  [{ matrix: diag(2, 2, 2) }],
  [{ matrix: diag(-2, 1, 1) }],
  [{ matrix: diag(1e300, 1e300, -1e300) }],
  [{ matrix: Rx(0.3).map((r) => r.map((x) => x * (1 + 1e-6))) }],
  [
    {
      matrix: [
        [0.866, -0.5, 0],
        [0.5, 0.866, 0],
        [0, 0, 1],
      ],
    },
    { digits: 3 },
  ],
  [{ quat: Q(2, 0, 0, 0) }],
  [{ quat: Q(1e-3, 0, 0, 1e-3) }],
  [{ quat: Q(1 + 2e-9, 0, 0, 0) }],
  [{ quat: Q(1e300, 1e300, 1e300, 1e300) }],
  [{ quat: Q(1.1, 0.2, 0, 0) }, { digits: 4 }],
];
const LECTURE_CALLS = [
  ['vectorInfo', [0, 0, 0], [1, 0, 0]],
  ['vectorInfo', [1, 0, 0], [0, 0, 0]],
  ['vectorInfo', [0, 0, 0], [0, 0, 0]],
  ['vectorInfo', [1, 2, 3], [2, 4, 6]],
  ['vectorInfo', [1, 2, 3], [-1, -2, -3]],
  ['skewAxis', diag(2, 2, 2)],
  ['skewAxis', diag(1e300, 1, 1)],
  ['skewAxis', Rx(0.3).map((r) => r.map((x) => x * 1e300))],
  ['skewAxis', I3()],
  ['skewAxis', diag(1, -1, -1)],
  ['skewAxis', Rx(PI - 1e-9)],
  ['so3Log', diag(1, -1, -1)],
  ['so3Log', Rx(PI - 1e-9)],
  ['angularVelocity', Q(1, 0, 0, 0), Q(0, 0, 0, 1), 1],
  ['angularVelocity', Q(1, 0, 0, 0), Q(1e-9, 0, 1, 0), 0.5],
  ['swingTwist', Q(0, 1, 0, 0), [0, 0, 1]],
  ['swingTwist', Q(1e-9, 1, 0, 1e-9), [0, 0, 1]],
];

// Every Error and warning the core produced: [how, {code, params, message}].
function collect() {
  const out = [];
  const errorsWithoutCode = [];
  const record = (how, fn) => {
    try {
      fn();
    } catch (e) {
      if (!(e instanceof Error)) throw new Error(`${how} threw ${String(e)}, not an Error`, { cause: e });
      if (typeof e.code === 'string') out.push([how, { code: e.code, params: e.params, message: e.message }]);
      else errorsWithoutCode.push(`${how}: ${e.message}`);
    }
  };
  const target = (name) => (name.startsWith('playground.') ? [rl.playground, name.slice(11)] : [rl, name]);
  for (const [name, kinds] of Object.entries(FUNCTIONS)) {
    const [obj, fn] = target(name);
    const valid = kinds.map((k) => KINDS[k][0]);
    kinds.forEach((kind, i) => {
      for (const bad of KINDS[kind][1]) {
        const args = [...valid];
        args[i] = bad;
        record(`${name} argument ${i}`, () => obj[fn](...args));
      }
    });
    record(`${name}()`, () => obj[fn]());
  }
  for (const [fn, texts] of Object.entries(TEXTS))
    for (const text of texts)
      record(`${fn}(${JSON.stringify(text).slice(0, 40)})`, () => (fn === 'parseAngle' ? rl.parseAngle(text, 'deg') : rl[fn](text)));
  // The same mistakes on a second line, where a place names the line too.
  for (const text of TEXTS.parseNumber.filter((t) => t.trim() && !t.includes('\n')))
    record(`parseNumber on line 2 (${JSON.stringify(text).slice(0, 40)})`, () => rl.parseNumber(`0 +\n${text}`));
  for (const text of TEXTS.parseMatrix.filter((t) => t.trim() && !t.includes('\n')))
    record(`parseMatrix on lines (${JSON.stringify(text).slice(0, 40)})`, () => rl.parseMatrix(text.replaceAll('; ', '\n')));
  // Results too large to represent.
  record('quatMultiply overflow', () => rl.quatMultiply(Q(1e200, 1e200, 0, 0), Q(1e200, 0, 1e200, 0)));
  record('quatInverse subnormal', () => rl.quatInverse(Q(5e-324, 0, 0, 0)));
  record('rodrigues overflow', () => rl.rodrigues([0, 0, 1], 1, [1.7e308, 1.7e308, 0]));
  record('vectorInfo overflow', () => rl.playground.vectorInfo([1e200, 0, 0], [1e200, 0, 0]));
  // analyze: the input object itself.
  const analyzeCalls = [
    [null],
    [5],
    [[]],
    ['quat'],
    [{}],
    [{ foo: 1 }],
    [{ '<b>x</b>': 1 }],
    [{ '{key}': 1 }],
    [{ quat: Q(1, 0, 0, 0), matrix: I3() }],
    [{ euler: null }],
    [{ euler: 5 }],
    [{ axisAngle: null }],
    [{ euler: { seq: 'XYZ', angles: [NaN, 0, 0] } }],
    [{ euler: { seq: 'AB', angles: [0, 0, 0] } }],
    [{ euler: { seq: 5, angles: [0, 0, 0] } }],
    [{ euler: { seq: 'XYZ' } }],
    [{ axisAngle: { axis: [0, 0, 0], angle: 1 } }],
    [{ axisAngle: { axis: [1, 0, 0], angle: NaN } }],
    [{ axisAngle: { axis: [1, 0, 0] } }],
    [{ rotvec: [NaN, 0, 0] }],
    [{ rotvec: 1 }],
    [
      {
        matrix: [
          [NaN, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ],
      },
    ],
    [{ matrix: 'I' }],
    [{ quat: Q(0, 0, 0, 0) }],
    [{ quat: [1, 0, 0, 0] }],
    ...KINDS.analyzeOptions[1].map((o) => [{ quat: Q(1, 0, 0, 0) }, o]),
  ];
  for (const args of analyzeCalls) record(`analyze(${JSON.stringify(args[0])}, ${JSON.stringify(args[1])})`, () => rl.analyze(...args));
  // rl.batch: the core's item errors (and whatever the JavaScript side says).
  const b = rl.batch;
  const F = (n) => new Float64Array(n);
  const one = () => new Float64Array([1, 0, 0, 0]);
  const batchCalls = {
    'plain array': () => b.matrixFromQuat([1, 0, 0, 0]),
    'length 3 quats': () => b.matrixFromQuat(F(3)),
    'seq number': () => b.quatFromEuler(5, F(3)),
    'seq bad': () => b.quatFromEuler('ABC', F(3)),
    'angles NaN': () => b.quatFromEuler('XYZ', new Float64Array([NaN, 0, 0])),
    'quats zero': () => b.matrixFromQuat(F(4)),
    'quats NaN': () => b.eulerFromQuat(new Float64Array([NaN, 0, 0, 0]), 'XYZ'),
    'matrices not rotation': () => b.quatFromMatrix(F(9)),
    'matrices reflection': () => b.quatFromMatrix(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, -1])),
    'matrices NaN': () => b.quatFromMatrix(new Float64Array([NaN, 0, 0, 0, 1, 0, 0, 0, 1])),
    'slerp t NaN': () => b.slerp(one(), one(), NaN),
    'slerp ts NaN': () => b.slerp(one(), one(), new Float64Array([NaN])),
    'slerp q1 zero': () => b.slerp(one(), F(4), 0.5),
    'rotate NaN': () => b.rotateVectors(one(), new Float64Array([NaN, 0, 0])),
    'rotate zero': () => b.rotateVectors(F(4), F(3)),
    'alloc -1': () => b.alloc(-1),
    'buffer freed': () => {
      const buf = b.alloc(4);
      buf.free();
      return b.matrixFromQuat(buf);
    },
    'freed twice': () => {
      const buf = b.alloc(4);
      buf.free();
      buf.free();
    },
    'counts differ': () => b.slerp(F(8), one(), 0.5),
    'out length': () => b.matrixFromQuat(one(), F(4)),
    'out view': () => {
      const buf = b.alloc(9);
      return b.matrixFromQuat(one(), buf.array);
    },
    'out of memory': () => b.alloc(2 ** 29),
  };
  for (const [how, fn] of Object.entries(batchCalls)) record(`batch ${how}`, fn);
  record('a text too long', () => rl.parseNumber('1'.repeat(2 ** 26 + 1)));
  // Warnings.
  for (const [input, options] of WARNING_INPUTS)
    for (const w of rl.analyze(input, options).warnings) out.push([`analyze(${JSON.stringify(input)}, ${JSON.stringify(options)})`, w]);
  for (const [fn, ...args] of LECTURE_CALLS)
    for (const w of rl.playground[fn](...args).warnings) out.push([`${fn}(${JSON.stringify(args)})`, w]);
  return { messages: out, errorsWithoutCode };
}

// Words that may stay in Latin letters inside a Chinese sentence: the names
// of functions, arguments, options, keys, sequences, units and the page's
// product; and what the person typed (quoted, or a key as typed).
function identifiers() {
  const words = new Set(['RotLab', 'UTF', 'Float64Array', 'null', 'undefined', 'rl', 'rad', 'deg', 'np', 'numpy', 'pi']);
  for (const obj of [rl, rl.playground, rl.batch]) for (const k of Object.keys(obj)) words.add(k);
  const addArgs = (fns) => {
    for (const f of Object.values(fns))
      for (const [name, kind] of f.args) {
        words.add(name);
        if (kind && typeof kind === 'object') for (const option of Object.keys(kind)) words.add(option);
      }
  };
  addArgs(schema.functions);
  addArgs(schema.playground);
  for (const s of schema.sequences) words.add(s);
  for (const w of 'input matrix quat euler axisAngle rotvec seq angles axis angle quats matrices vectors q0s q1s length index batch exp log sin cos tan sqrt asin acos atan atan2 abs pi buffer out array items scratch scipy from euler from_euler from_quat from_matrix from_rotvec from_mrp new THREE Quaternion glm angleAxis Eigen AngleAxisd wxyz xyzw quat matrix rotvec mrp'.split(
    ' ',
  ))
    words.add(w);
  return words;
}

// What is left of a Chinese sentence after the parts that are code:
// quoted text, argument paths (input.euler.angles[0]), numbers.
function englishWords(text, ids) {
  const stripped = text
    .replace(/'[^']*(?:'|\.\.\.)/g, ' ')
    .replace(/[A-Za-z_]\w*(?:\.[A-Za-z_]\w*)*(?:\[\d+\])*(?:\.\w+)?/g, (w) =>
      w.split(/[.[\]]/).every((p) => !p || ids.has(p) || /^\d+$/.test(p) || /^[a-zA-Z]$/.test(p)) ? ' ' : w,
    )
    .replace(/\d(?:[\d.]*)(?:e[-+]?\d+)?/g, ' ');
  return stripped.match(/[A-Za-z]{2,}/g) || [];
}

// Text a person typed is kept as typed: the params that hold it.
function withoutTyped(text, m) {
  let out = text;
  for (const k of ['key', 'value', 'detail']) if (typeof m.params[k] === 'string' && m.params[k]) out = out.split(m.params[k]).join(' ');
  return out;
}

// English words in the Chinese rendering that are allowed, with the reason.
const ENGLISH_OK = {
  // Transitional: params.detail is the parser's own English sentence, until
  // the parser's errors are codes with params (wire/codes/text.cjs).
  PARSE_FAILED: 'the parser still writes its sentence in English',
};

let collected;
beforeAll(() => {
  collected = collect();
});

describe('(b) every message the core produced renders in each language', () => {
  test('the inputs produce a wide set of messages', () => {
    expect(collected.messages.length).toBeGreaterThan(500);
  });

  test('each Error and warning: message is the English rendering of its code and params', () => {
    const bad = [];
    for (const [how, m] of collected.messages) {
      if (!CATALOGUE[m.code]) bad.push(`${how}: unknown code ${m.code}`);
      else if (render(m.code, m.params, 'en') !== m.message) bad.push(`${how}: ${m.message} ≠ ${render(m.code, m.params, 'en')}`);
    }
    expect(bad).toEqual([]);
  });

  test('each renders in English and Chinese with no {placeholder} left and no NaN or Infinity', () => {
    const bad = [];
    for (const [how, m] of collected.messages)
      for (const lang of LANGUAGES)
        for (const withFunction of [true, false]) {
          const text = render(m.code, m.params, lang, { withFunction });
          const typed = withoutTyped(text, m);
          if (/\{\w+(\|[\w:.]+)?\}/.test(typed) || /NaN|Infinity/.test(typed)) bad.push(`${how} [${lang}]: ${text}`);
          if (!withFunction && typeof m.params.function === 'string' && text.startsWith(`${m.params.function}:`))
            bad.push(`${how}: the function is still there`);
        }
    expect(bad).toEqual([]);
  });

  test('each Chinese sentence is Chinese, with no English words but identifiers and what was typed', () => {
    const ids = identifiers();
    const bad = [];
    const seen = new Set();
    for (const [how, m] of collected.messages) {
      const text = render(m.code, m.params, 'zh');
      if (seen.has(text)) continue;
      seen.add(text);
      if (ENGLISH_OK[m.code]) continue;
      if (!/[\u4e00-\u9fff]/.test(text)) bad.push(`${how}: no Chinese: ${text}`);
      const words = englishWords(withoutTyped(text, m), ids);
      if (words.length) bad.push(`${how}: ${text}\n  English left: ${words.join(', ')}`);
    }
    expect(bad).toEqual([]);
  });

  test('the numbers of a warning are the same in English and Chinese', () => {
    for (const [, m] of collected.messages) {
      if (!CODES[m.code] || !CODES[m.code].warning) continue;
      const zh = render(m.code, m.params, 'zh');
      for (const n of m.message.match(/-?\d+(?:\.\d+)?(?:e[-+]\d+)?°?/g) || []) expect([m.code, zh.includes(n)]).toEqual([m.code, true]);
    }
  });

  test('the variants of each sentence are all reached (every case of every template met)', () => {
    const met = new Set();
    for (const [, m] of collected.messages) {
      const template = CATALOGUE[m.code] && CATALOGUE[m.code].template.en;
      if (!template) continue;
      const cases = casesOf(template);
      const i = cases.findIndex(([when]) => !when || when(m.params));
      met.add(`${m.code}#${i}`);
    }
    const produced = new Set(collected.messages.map(([, m]) => m.code));
    const unmet = [];
    // parseRotation's cases: tests/js/rotation-text-messages.test.js.
    for (const code of [...produced].filter((c) => !c.startsWith('ROTATION_'))) {
      const n = casesOf(CATALOGUE[code].template.en).length;
      for (let i = 0; i < n; i++) if (!met.has(`${code}#${i}`)) unmet.push(`${code} case ${i}`);
    }
    expect(unmet).toEqual([]);
  });
});

// ------------------------------------------------------------ (c) coverage

// Codes of wire/codes that no call above can produce yet, with the reason.
const NOT_PRODUCED = {
  // parseRotation's codes and every case of their sentences are produced
  // and rendered by tests/js/rotation-text-messages.test.js, from the
  // native tests' inputs; the ones the few inputs above do not reach:
  ...Object.fromEntries(
    Object.keys(require('../../wire/codes/rotation-text.cjs').codes).map((c) => [c, 'see rotation-text-messages.test.js']),
  ),
};

describe('(c) the core produces every code of wire/codes', () => {
  test('every code not raised by JavaScript itself was produced, except those listed with a reason', () => {
    const produced = new Set(collected.messages.map(([, m]) => m.code));
    const core = Object.entries(CODES)
      .filter(([, c]) => c.from !== 'js')
      .map(([name]) => name);
    const missing = core.filter((c) => !produced.has(c) && !(c in NOT_PRODUCED));
    expect(missing).toEqual([]);
    // A listed code that is produced after all should leave the list.
    expect(Object.keys(NOT_PRODUCED).filter((c) => produced.has(c) && !c.startsWith('ROTATION_'))).toEqual([]);
    for (const c of Object.keys(NOT_PRODUCED)) expect(Object.keys(CODES)).toContain(c);
  });

  test("the codes JavaScript raises itself (from: 'js') were produced too", () => {
    const produced = new Set(collected.messages.map(([, m]) => m.code));
    const js = Object.entries(CODES)
      .filter(([, c]) => c.from === 'js')
      .map(([name]) => name);
    // BATCH_INTERNAL guards against a part of a batch failing alone but not
    // with the rest, which the core's determinism rules out.
    const cannot = ['BATCH_INTERNAL'];
    expect(js.filter((c) => !produced.has(c) && !cannot.includes(c))).toEqual([]);
  });

  test('FUNCTIONS covers every function of wire/schema.cjs', () => {
    expect(Object.keys(FUNCTIONS).sort()).toEqual(
      [
        ...Object.keys(schema.functions).filter((f) => f !== 'analyze'),
        ...Object.keys(schema.playground).map((f) => `playground.${f}`),
      ].sort(),
    );
  });
});
