'use strict';
// Contract v1.2, "Functions" and "structured messages": every function
// validates its arguments. Bad input throws a JavaScript Error that carries
// `code` (a stable UPPER_SNAKE name from wire/codes) and `params` (a plain
// object: at least the function and the argument, and the numbers of the
// problem), and whose message is the catalogue's English sentence for them
// (js/messages: render(code, params) === message), naming the argument. The
// next valid call works. Here: every kind of bad input for every argument of
// every function of rl and rl.playground, each followed by a valid call, and
// rl.batch's errors.

const { loadRotLab } = require('../..');
const { render } = require('../../js/messages/index.cjs');
const h = require('./helpers');

const { Q, I3 } = h;
const ROTATION_TOLERANCE = 1e-6; // matrix.hpp kRotationTolerance
const TEXT_CODES = Object.keys(require('../../wire/codes/text.cjs').codes);
const ALL_CODES = Object.assign(
  {},
  ...require('fs')
    .readdirSync(require('path').join(__dirname, '../../wire/codes'))
    .filter((f) => f.endsWith('.cjs'))
    .map((f) => require(`../../wire/codes/${f}`).codes),
);

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const R = h.axisAngleMatrix([1, -2, 3], 0.9);
const QR = h.qAxisAngle([1, -2, 3], 0.9);
const Q2 = h.qAxisAngle([0, 1, 1], 0.4);

// Bad values by argument kind: [description, value, code, params beyond
// {function, argument}; `at` is appended to the argument's name (an entry or
// a component)]. A function of the value gives params that depend on it.
const wrong = (expected, received, length = 0, at = '') => ['WRONG_TYPE', { expected, received, length }, at];
const notFinite = (at) => ['NOT_FINITE', {}, at];

const NOT_A_NUMBER = [
  ['missing (undefined)', undefined, ...wrong('number', 'undefined')],
  ['null', null, ...wrong('number', 'null')],
  ["the string '1'", '1', ...wrong('number', 'string')],
  ['true', true, ...wrong('number', 'boolean')],
  ['a BigInt', 1n, ...wrong('number', 'other')],
  ['a Symbol', Symbol('s'), ...wrong('number', 'other')],
  ['a function', () => 1, ...wrong('number', 'function')],
  ['an array [1]', [1], ...wrong('number', 'array', 1)],
  ['an object', {}, ...wrong('number', 'object')],
  ['a Float64Array', new Float64Array(1), ...wrong('number', 'typed-array', 1)],
  ['NaN', NaN, ...notFinite('')],
  ['Infinity', Infinity, ...notFinite('')],
  ['-Infinity', -Infinity, ...notFinite('')],
];
const BAD_VECTOR = [
  ['missing (undefined)', undefined, ...wrong('vector', 'undefined')],
  ['null', null, ...wrong('vector', 'null')],
  ['a number', 5, ...wrong('vector', 'number')],
  ["the string '1 2 3'", '1 2 3', ...wrong('vector', 'string')],
  ['an object {x, y, z}', { x: 1, y: 2, z: 3 }, ...wrong('vector', 'object')],
  ['too short [1, 2]', [1, 2], ...wrong('vector', 'array', 2)],
  ['too long [1, 2, 3, 4]', [1, 2, 3, 4], ...wrong('vector', 'array', 4)],
  ['empty []', [], ...wrong('vector', 'array', 0)],
  ['a Float64Array of 2', new Float64Array(2), ...wrong('vector', 'typed-array', 2)],
  ['nested [[1], [2], [3]]', [[1], [2], [3]], ...wrong('number', 'array', 1, '[0]')],
  ["a string entry ['1', 0, 0]", ['1', 0, 0], ...wrong('number', 'string', 0, '[0]')],
  ['a null entry', [0, null, 0], ...wrong('number', 'null', 0, '[1]')],
  ['an undefined entry', [1, 2, undefined], ...wrong('number', 'undefined', 0, '[2]')],
  ['a NaN entry', [NaN, 0, 0], ...notFinite('[0]')],
  ['an Infinity entry', [0, Infinity, 0], ...notFinite('[1]')],
  ['a -Infinity entry', [0, 0, -Infinity], ...notFinite('[2]')],
  ['a NaN entry of a Float64Array', new Float64Array([0, NaN, 0]), ...notFinite('[1]')],
];
const ZERO_DIRECTION = [
  ['the zero vector', [0, 0, 0], 'ZERO_DIRECTION', {}, ''],
  ['the negative zero vector', [-0, 0, -0], 'ZERO_DIRECTION', {}, ''],
];
const BAD_QUAT_SHAPE = [
  ['missing (undefined)', undefined, ...wrong('quaternion', 'undefined')],
  ['null', null, ...wrong('quaternion', 'null')],
  ['a number', 1, ...wrong('quaternion', 'number')],
  ["the string '1'", '1', ...wrong('quaternion', 'string')],
  ['an array [w, x, y, z]', [1, 0, 0, 0], ...wrong('quaternion', 'array', 4)],
  ['a Float64Array of 4', new Float64Array(4), ...wrong('quaternion', 'typed-array', 4)],
  ['a missing z', { w: 1, x: 0, y: 0 }, ...wrong('number', 'undefined', 0, '.z')],
  ["a string w '1'", { w: '1', x: 0, y: 0, z: 0 }, ...wrong('number', 'string', 0, '.w')],
  ['a null x', { w: 1, x: null, y: 0, z: 0 }, ...wrong('number', 'null', 0, '.x')],
  ['a NaN w', { w: NaN, x: 0, y: 0, z: 0 }, ...notFinite('.w')],
  ['an Infinity x', { w: 0, x: Infinity, y: 0, z: 0 }, ...notFinite('.x')],
  ['a -Infinity z', { w: 1, x: 0, y: 0, z: -Infinity }, ...notFinite('.z')],
];
const ZERO_QUAT = [
  ['the zero quaternion', Q(0, 0, 0, 0), 'ZERO_QUATERNION', {}, ''],
  ['the negative zero quaternion', Q(-0, -0, -0, -0), 'ZERO_QUATERNION', {}, ''],
];
const BAD_MATRIX_SHAPE = [
  ['missing (undefined)', undefined, ...wrong('matrix', 'undefined')],
  ['null', null, ...wrong('matrix', 'null')],
  ['a number', 7, ...wrong('matrix', 'number')],
  ['a string', '1 0 0; 0 1 0; 0 0 1', ...wrong('matrix', 'string')],
  ['2 rows', I3().slice(0, 2), ...wrong('matrix', 'array', 2)],
  ['4 rows', [...I3(), [0, 0, 0]], ...wrong('matrix', 'array', 4)],
  [
    'rows of 2',
    [
      [1, 0],
      [0, 1],
      [0, 0],
    ],
    ...wrong('row', 'array', 2, '[0]'),
  ],
  [
    'a row of 4',
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1, 0],
    ],
    ...wrong('row', 'array', 4, '[2]'),
  ],
  ['a row that is a number', [[1, 0, 0], 5, [0, 0, 1]], ...wrong('row', 'number', 0, '[1]')],
  ['flat, 9 numbers', [1, 0, 0, 0, 1, 0, 0, 0, 1], ...wrong('matrix', 'array', 9)],
  [
    "a string entry '1'",
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, '1'],
    ],
    ...wrong('number', 'string', 0, '[2][2]'),
  ],
  [
    'a null entry',
    [
      [1, 0, 0],
      [0, null, 0],
      [0, 0, 1],
    ],
    ...wrong('number', 'null', 0, '[1][1]'),
  ],
  [
    'a NaN entry',
    [
      [NaN, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ],
    ...notFinite('[0][0]'),
  ],
  [
    'an Infinity entry',
    [
      [1, 0, 0],
      [0, 1, Infinity],
      [0, 0, 1],
    ],
    ...notFinite('[1][2]'),
  ],
  [
    'a -Infinity entry',
    [
      [1, 0, 0],
      [0, 1, 0],
      [-Infinity, 0, 1],
    ],
    ...notFinite('[2][0]'),
  ],
];
// NOT_A_ROTATION carries checkMatrix's numbers and the tolerance.
const notRotation = (m) => () => {
  const c = rl.checkMatrix(m);
  return { error: c.orthogonalityError, tolerance: ROTATION_TOLERANCE, determinant: c.determinant };
};
const NOT_A_ROTATION = [
  ['2 I', h.diag(2, 2, 2)],
  ['the zero matrix', h.diag(0, 0, 0)],
  ['a reflection diag(1, 1, -1)', h.diag(1, 1, -1)],
  ['an orthogonal reflection R diag(1, 1, -1)', h.mul(R, h.diag(1, 1, -1))],
  ['-I', h.diag(-1, -1, -1)],
  ['orthogonality error 2e-6', h.mul(R, h.diag(Math.sqrt(1 + 2e-6), 1, 1))],
  ['1e200 R (error and determinant overflow)', h.mscale(R, 1e200)],
  ['1e-200 R', h.mscale(R, 1e-200)],
  [
    'a general non-symmetric matrix',
    [
      [1, 2, 3],
      [0, 4, 5],
      [1, 0, 6],
    ],
  ],
].map(([what, m]) => [what, m, 'NOT_A_ROTATION', notRotation(m), '']);
const unknown = (code) => (s) => [`'${s}'`, s, code, { value: s }, ''];
const BAD_SEQ = [
  ['null', null, ...wrong('string', 'null')],
  ['a number', 123, ...wrong('string', 'number')],
  ['an array', ['X', 'Y', 'Z'], ...wrong('string', 'array', 3)],
  ['a lone surrogate', '\uD800XY', 'BROKEN_TEXT', {}, ''],
  ...['xYz', 'XyZ', 'Zyx', 'XYZX', 'XY', '', 'XXY', 'zzx', 'ABC', 'XYZ ', ' xyz', "it's", 'X\u0007Z', 'é'.repeat(30)].map(
    unknown('UNKNOWN_SEQUENCE'),
  ),
];
const MISSING_SEQ = [['missing (undefined)', undefined, ...wrong('string', 'undefined')]];
const BAD_METHOD = [
  ['missing (undefined)', undefined, ...wrong('string', 'undefined')],
  ['null', null, ...wrong('string', 'null')],
  ['a number', 42, ...wrong('string', 'number')],
  ['a lone surrogate', '\uDC00', 'BROKEN_TEXT', {}, ''],
  ...['lerp', 'Slerp', 'SLERP', 'matrix_lerp', 'quat-slerp', ''].map(unknown('UNKNOWN_METHOD')),
];
const BAD_TEXT = [
  ['missing (undefined)', undefined, ...wrong('string', 'undefined')],
  ['null', null, ...wrong('string', 'null')],
  ['a number', 42, ...wrong('string', 'number')],
  ['an array', ['1'], ...wrong('string', 'array', 1)],
  ['an object', {}, ...wrong('string', 'object')],
  ['a lone surrogate', '1\uD800', 'BROKEN_TEXT', {}, ''],
];
const BAD_UNIT = [
  ['missing (undefined)', undefined, ...wrong('string', 'undefined')],
  ['null', null, ...wrong('string', 'null')],
  ['a number', 1, ...wrong('string', 'number')],
  ...['degrees', 'radians', 'grad', 'DEG', ''].map(unknown('UNKNOWN_UNIT')),
];
const BAD_PARSE_OPTIONS = [
  ['null', null, ...wrong('options', 'null')],
  ["the string 'deg'", 'deg', ...wrong('options', 'string')],
  ['an array', ['deg'], ...wrong('options', 'array', 1)],
  ['unit a number', { unit: 1 }, ...wrong('string', 'number', 0, '.unit')],
  ["unit 'degrees'", { unit: 'degrees' }, 'UNKNOWN_UNIT', { value: 'degrees' }, '.unit'],
];
const BAD_ROTATION_OPTIONS = [
  ...BAD_PARSE_OPTIONS,
  ['order a number', { order: 1 }, ...wrong('string', 'number', 0, '.order')],
  ["order 'wxzy'", { order: 'wxzy' }, 'UNKNOWN_ORDER', { value: 'wxzy' }, '.order'],
];
const BAD_INTERPOLATE_OPTIONS = [
  ['null', null, ...wrong('options', 'null')],
  ["the string 'longer'", 'longer', ...wrong('options', 'string')],
  ['arc a number', { arc: 1 }, ...wrong('string', 'number', 0, '.arc')],
  ["arc 'long'", { arc: 'long' }, 'UNKNOWN_ARC', { value: 'long' }, '.arc'],
];
// A rotation vector whose length is beyond the double range.
const TOO_LONG = [['of length beyond the double range', [1.7e308, 1.7e308, 0], 'VECTOR_TOO_LONG', {}, '']];
const BAD_DT = [...NOT_A_NUMBER, ['0', 0, 'NOT_POSITIVE', { value: 0 }, ''], ['-0.5', -0.5, 'NOT_POSITIVE', { value: -0.5 }, '']];

const KINDS = {
  num: NOT_A_NUMBER,
  vec: BAD_VECTOR,
  dir: [...BAD_VECTOR, ...ZERO_DIRECTION],
  rotvec: [...BAD_VECTOR, ...TOO_LONG],
  quatAlgebra: BAD_QUAT_SHAPE,
  quat: [...BAD_QUAT_SHAPE, ...ZERO_QUAT],
  mat: BAD_MATRIX_SHAPE,
  rot: [...BAD_MATRIX_SHAPE, ...NOT_A_ROTATION],
  seq: [...MISSING_SEQ, ...BAD_SEQ],
  seqWithDefault: BAD_SEQ,
  method: BAD_METHOD,
  text: BAD_TEXT,
  unit: BAD_UNIT,
  parseOptions: BAD_PARSE_OPTIONS,
  rotationOptions: BAD_ROTATION_OPTIONS,
  interpolateOptions: BAD_INTERPOLATE_OPTIONS,
  dt: BAD_DT,
};
const OPTIONAL = new Set(['seqWithDefault', 'parseOptions', 'rotationOptions', 'interpolateOptions']);

// name: [[argument, kind, valid value]...]. Kinds follow the contract: a
// quaternion used as a rotation (and quatInverse, quatNormalize) rejects
// zero; multiply and conjugate only need four finite numbers.
const FUNCTIONS = {
  matrixFromQuat: [['q', 'quat', QR]],
  quatFromMatrix: [['m', 'rot', R]],
  matrixFromEuler: [
    ['seq', 'seq', 'XYZ'],
    ['angles', 'vec', [0.1, 0.2, 0.3]],
  ],
  eulerFromMatrix: [
    ['m', 'rot', R],
    ['seq', 'seq', 'zyx'],
  ],
  quatFromEuler: [
    ['seq', 'seq', 'ZXZ'],
    ['angles', 'vec', [0.1, 0.2, 0.3]],
  ],
  eulerFromQuat: [
    ['q', 'quat', QR],
    ['seq', 'seq', 'yzy'],
  ],
  matrixFromAxisAngle: [
    ['axis', 'dir', [1, 2, 3]],
    ['angle', 'num', 0.7],
  ],
  axisAngleFromMatrix: [['m', 'rot', R]],
  quatFromAxisAngle: [
    ['axis', 'dir', [1, 2, 3]],
    ['angle', 'num', 0.7],
  ],
  axisAngleFromQuat: [['q', 'quat', QR]],
  quatFromRotvec: [['v', 'vec', [0.1, 0.2, 0.3]]],
  rotvecFromQuat: [['q', 'quat', QR]],
  matrixFromRotvec: [['v', 'vec', [0.1, 0.2, 0.3]]],
  rotvecFromMatrix: [['m', 'rot', R]],
  rotateVector: [
    ['q', 'quat', QR],
    ['v', 'vec', [1, 2, 3]],
  ],
  quatMultiply: [
    ['a', 'quatAlgebra', QR],
    ['b', 'quatAlgebra', Q2],
  ],
  quatConjugate: [['q', 'quatAlgebra', QR]],
  quatInverse: [['q', 'quat', Q(1, 2, 3, 4)]],
  quatNormalize: [['q', 'quat', Q(1, 2, 3, 4)]],
  rotationBetween: [
    ['a', 'dir', [1, 0, 0]],
    ['b', 'dir', [0, 1, 1]],
  ],
  rodrigues: [
    ['axis', 'dir', [0, 0, 1]],
    ['angle', 'num', 0.5],
    ['v', 'vec', [1, 2, 3]],
  ],
  checkMatrix: [['m', 'mat', R]],
  nearestRotation: [['m', 'mat', h.mscale(R, 2)]],
  slerp: [
    ['q0', 'quat', QR],
    ['q1', 'quat', Q2],
    ['t', 'num', 0.3],
  ],
  nlerp: [
    ['q0', 'quat', QR],
    ['q1', 'quat', Q2],
    ['t', 'num', 0.3],
  ],
  interpolate: [
    ['method', 'method', 'slerp'],
    ['q0', 'quat', QR],
    ['q1', 'quat', Q2],
    ['t', 'num', 0.3],
    ['seq', 'seqWithDefault', 'XYZ'],
    ['options', 'interpolateOptions', { arc: 'longer' }],
  ],
  parseNumber: [
    ['text', 'text', '1 + 2'],
    ['options', 'parseOptions', { unit: 'rad' }],
  ],
  parseVector: [
    ['text', 'text', '1 2 3'],
    ['options', 'parseOptions', { unit: 'deg' }],
  ],
  parseMatrix: [
    ['text', 'text', '1 0 0; 0 1 0; 0 0 1'],
    ['options', 'parseOptions', {}],
  ],
  parseAngle: [
    ['text', 'text', '90'],
    ['unit', 'unit', 'deg'],
  ],
  parseRotation: [
    ['text', 'text', 'ZYX:72,45,60'],
    ['options', 'rotationOptions', { unit: 'deg', order: 'wxyz' }],
  ],
  'playground.rodriguesSteps': [
    ['axis', 'dir', [0, 0, 1]],
    ['angle', 'num', 0.5],
    ['v', 'vec', [1, 2, 3]],
  ],
  'playground.objectToWorld': [
    ['r', 'quat', QR],
    ['t', 'vec', [1, 2, 3]],
    ['p', 'vec', [0, 1, 0]],
  ],
  'playground.worldToObject': [
    ['r', 'quat', QR],
    ['t', 'vec', [1, 2, 3]],
    ['p', 'vec', [0, 1, 0]],
  ],
  'playground.vectorInfo': [
    ['a', 'vec', [1, 2, 3]],
    ['b', 'vec', [0, 1, 0]],
  ],
  'playground.skewAxis': [['m', 'mat', R]],
  'playground.quatExp': [['v', 'rotvec', [0.1, 0.2, 0.3]]],
  'playground.quatLog': [['q', 'quat', QR]],
  'playground.so3Exp': [['r', 'rotvec', [0.1, 0.2, 0.3]]],
  'playground.so3Log': [['m', 'rot', R]],
  'playground.angularVelocity': [
    ['q0', 'quat', QR],
    ['q1', 'quat', Q2],
    ['dt', 'dt', 0.1],
  ],
  'playground.swingTwist': [
    ['q', 'quat', QR],
    ['axis', 'dir', [0, 0, 1]],
  ],
  'playground.rotvecLerp': [
    ['r0', 'rotvec', [0.1, 0.2, 0.3]],
    ['r1', 'rotvec', [0, 2, 1]],
    ['t', 'num', 0.3],
  ],
  'playground.rotvecPaths': [
    ['r0', 'rotvec', [0.1, 0.2, 0.3]],
    ['r1', 'rotvec', [0, 2, 1]],
  ],
};

const call = (name, args) => (name.startsWith('playground.') ? rl.playground[name.slice(11)](...args) : rl[name](...args));
const fnName = (name) => name.replace(/^playground\./, '');
const names = (arg) => new RegExp(`(^|[^A-Za-z0-9_])${arg.replace(/[.[\]]/g, '\\$&')}([^A-Za-z0-9_]|$)`);

function caught(fn) {
  try {
    fn();
  } catch (e) {
    return e;
  }
  return undefined;
}

// What every Error of rl is: code, params, and the catalogue's English.
function expectRotLabError(e, fn, argument) {
  expect(e).toBeInstanceOf(Error);
  expect(e).not.toBeInstanceOf(TypeError);
  expect(typeof e.code).toBe('string');
  expect(e.code).toMatch(/^[A-Z][A-Z0-9]*(_[A-Z0-9]+)*$/);
  expect(Object.keys(ALL_CODES)).toContain(e.code);
  expect(e.params !== null && typeof e.params === 'object').toBe(true);
  expect(Object.getPrototypeOf(e.params)).toBe(Object.prototype);
  expect(Object.keys(e.params).sort()).toEqual(Object.keys(ALL_CODES[e.code].params).sort());
  expect(e.params.function).toBe(fn);
  if (argument !== undefined) expect(e.params.argument).toBe(argument);
  expect(e.message).toBe(render(e.code, e.params, 'en'));
  expect(e.message.startsWith(`${fn}: `)).toBe(true);
  // The parser's sentences say what was expected at which column; the text is the only argument.
  if (e.params.argument !== undefined && !TEXT_CODES.includes(e.code)) expect(e.message).toMatch(names(e.params.argument));
  expect(e.message).not.toMatch(/NaN|Infinity|\{\w+(\|[\w:.]+)?\}/);
}

// The cases of one function: each bad value in each argument position.
function cases(name) {
  const params = FUNCTIONS[name];
  const out = [];
  params.forEach(([arg, kind], i) => {
    for (const [what, bad, code, extra, at] of KINDS[kind]) {
      const args = params.map(([, , valid]) => valid);
      args[i] = bad;
      out.push([`${arg}: ${what}`, arg, args, code, extra, at]);
    }
  });
  return out;
}

describe.each(Object.keys(FUNCTIONS))('%s', (name) => {
  const valid = () => FUNCTIONS[name].map(([, , v]) => v);
  let expected;
  beforeAll(() => {
    expected = call(name, valid());
  });

  test.each(cases(name))(
    '%s → its code and params; message = render(code, params); the next valid call works',
    (what, arg, args, code, extra, at) => {
      const e = caught(() => call(name, args));
      expectRotLabError(e, fnName(name), `${arg}${at}`);
      expect(e.code).toBe(code);
      const more = typeof extra === 'function' ? extra() : extra;
      expect(e.params).toEqual({ function: fnName(name), argument: `${arg}${at}`, ...more });
      expect(call(name, valid())).toEqual(expected);
    },
  );

  test('too few arguments throw WRONG_TYPE {received: undefined} naming the first missing one', () => {
    const params = FUNCTIONS[name];
    const required = params.filter(([, kind]) => !OPTIONAL.has(kind)).length;
    for (let n = 0; n < required; n++) {
      const e = caught(() => call(name, valid().slice(0, n)));
      expectRotLabError(e, fnName(name), params[n][0]);
      expect(e.code).toBe('WRONG_TYPE');
      expect(e.params.received).toBe('undefined');
    }
    expect(call(name, valid())).toEqual(expected);
  });
});

describe('NOT_A_ROTATION says why: the error beyond the tolerance, or the reflection', () => {
  test('an error beyond the tolerance quotes it and the tolerance; a reflection quotes its determinant', () => {
    const scaled = caught(() => rl.quatFromMatrix(h.diag(2, 2, 2)));
    expect(scaled.params.error).toBeNear(Math.sqrt(27), 1e-15);
    expect(scaled.params.determinant).toBe(8);
    expect(scaled.message).toMatch(/5\.19615/);
    expect(scaled.message).toMatch(/1e-6/);
    const mirror = caught(() => rl.quatFromMatrix(h.diag(1, 1, -1)));
    expect(mirror.params).toEqual({ function: 'quatFromMatrix', argument: 'm', error: 0, tolerance: ROTATION_TOLERANCE, determinant: -1 });
    expect(mirror.message).toMatch(/determinant is -1/);
    expect(mirror.message).not.toMatch(/‖/);
  });

  test('errors and determinants beyond the double range are Infinity in params, words in the message', () => {
    const e = caught(() => rl.quatFromMatrix(h.mscale(R, 1e200)));
    expect(e.params.error).toBe(Infinity);
    expect(e.params.determinant).toBe(Infinity);
    expect(e.message).toMatch(/too large to show/);
  });
});

describe('errors of the text parser', () => {
  // PARSE_FAILED today (the parser's sentence in params.detail); the codes
  // that replace it come from wire/codes/text.cjs and carry the column.
  test.each([
    ['parseNumber', '1 +'],
    ['parseNumber', ''],
    ['parseNumber', 'foo(1)'],
    ['parseNumber', '1/0'],
    ['parseNumber', '1e400'],
    ['parseNumber', '(1'],
    ['parseVector', '1 2'],
    ['parseVector', '[1 2 3'],
    ['parseMatrix', '1 0 0; 0 1 0'],
    ['parseMatrix', '1 0 0\n0 1\n0 0 1'],
    ['parseAngle', '90 deg deg'],
  ])('%s(%j): a text code with function and argument text; the next valid call works', (fn, text) => {
    const e = caught(() => (fn === 'parseAngle' ? rl.parseAngle(text, 'deg') : rl[fn](text)));
    expectRotLabError(e, fn, 'text');
    expect(TEXT_CODES).toContain(e.code);
    if (e.code === 'PARSE_FAILED') expect(typeof e.params.detail).toBe('string');
    // An empty text has no place to point at (PARSE_EMPTY); every other error has one.
    else if (e.code !== 'PARSE_EMPTY') expect(Number.isInteger(e.params.column)).toBe(true);
    expect(rl.parseNumber('1 + 2')).toBe(3);
  });

  test('the column of the problem is in the message', () => {
    expect(caught(() => rl.parseNumber('1 +')).message).toMatch(/column 4/);
    expect(caught(() => rl.parseNumber('12 + foo')).message).toMatch(/column 6/);
  });
});

describe('results beyond the double range: RESULT_OVERFLOW {function}', () => {
  // The only code without an argument: no one argument is at fault.
  test.each([
    ['quatMultiply', () => rl.quatMultiply(Q(1e200, 1e200, 0, 0), Q(1e200, 0, 1e200, 0))],
    ['quatInverse', () => rl.quatInverse(Q(5e-324, 0, 0, 0))],
    ['rodrigues', () => rl.rodrigues([0, 0, 1], 1, [1.7e308, 1.7e308, 0])],
    ['rotateVector', () => rl.rotateVector(QR, [1.7e308, -1.7e308, 1.7e308])],
    ['vectorInfo', () => rl.playground.vectorInfo([1e200, 0, 0], [1e200, 0, 0])],
    ['angularVelocity', () => rl.playground.angularVelocity(QR, Q2, 1e-320)],
    ['rotvecLerp', () => rl.playground.rotvecLerp([1e300, 0, 0], [-1e300, 0, 0], 1e10)],
  ])('%s', (fn, f) => {
    const e = caught(f);
    expectRotLabError(e, fn);
    expect(e.code).toBe('RESULT_OVERFLOW');
    expect(e.params).toEqual({ function: fn });
    expect(rl.quatMultiply(QR, Q2)).toEqual(rl.quatMultiply(QR, Q2));
  });
});

describe('the valid side of each boundary does not throw', () => {
  test('a zero vector is fine where it is not a direction', () => {
    expect(rl.quatFromRotvec([0, 0, 0])).toEqual(Q(1, 0, 0, 0));
    expect(rl.matrixFromRotvec([0, 0, 0])).toEqual(I3());
    expect(rl.rotateVector(QR, [0, 0, 0])).toBeNear([0, 0, 0], 0);
    expect(rl.rodrigues([0, 0, 1], 1, [0, 0, 0])).toBeNear([0, 0, 0], 0);
  });

  test('checkMatrix and nearestRotation accept any finite 3x3', () => {
    for (const [, m] of NOT_A_ROTATION) {
      expect(() => rl.checkMatrix(m)).not.toThrow();
      expect(() => rl.nearestRotation(m)).not.toThrow();
    }
  });

  test('quatMultiply and quatConjugate work on raw quaternions, non-unit included', () => {
    expect(rl.quatMultiply(Q(2, 0, 0, 0), Q(0, 3, 0, 0))).toEqual(Q(0, 6, 0, 0));
    // Results never carry -0 (Jest and Object.is tell it from 0).
    expect(rl.quatConjugate(Q(5, 1, 0, 0))).toEqual(Q(5, -1, 0, 0));
  });

  test.each([
    ['quatFromMatrix', (m) => rl.quatFromMatrix(m)],
    ['eulerFromMatrix', (m) => rl.eulerFromMatrix(m, 'XYZ')],
    ['axisAngleFromMatrix', (m) => rl.axisAngleFromMatrix(m)],
    ['rotvecFromMatrix', (m) => rl.rotvecFromMatrix(m)],
  ])('%s: ||m^T m - I||_F = 0.99e-6 is accepted, 1.01e-6 is not', (name, f) => {
    // R diag(sqrt(1 + e), 1, 1) has orthogonality error e.
    const within = h.mul(R, h.diag(Math.sqrt(1 + 0.99e-6), 1, 1));
    const beyond = h.mul(R, h.diag(Math.sqrt(1 + 1.01e-6), 1, 1));
    expect(() => f(within)).not.toThrow();
    const e = caught(() => f(beyond));
    expectRotLabError(e, name, 'm');
    expect(e.code).toBe('NOT_A_ROTATION');
    expect(e.params.error).toBeNear(1.01e-6, 1e-12);
    // The sentence tells the error apart from the tolerance.
    expect(e.message).toMatch(/1\.01e-06/);
  });

  test('interpolate takes every method name of the contract, and seq may be left out', () => {
    for (const method of ['matrix-lerp', 'euler-lerp', 'rotvec-lerp', 'rotvec-offset', 'quat-lerp', 'nlerp', 'slerp']) {
      expect(() => rl.interpolate(method, QR, Q2, 0.5)).not.toThrow();
      expect(() => rl.interpolate(method, QR, Q2, 0.5, 'zxz')).not.toThrow();
    }
  });

  test('t outside [0, 1] and any finite angle are allowed', () => {
    expect(() => rl.slerp(QR, Q2, -3)).not.toThrow();
    expect(() => rl.nlerp(QR, Q2, 4)).not.toThrow();
    expect(() => rl.matrixFromAxisAngle([1, 0, 0], 1e6)).not.toThrow();
  });
});

describe('analyze', () => {
  const good = { quat: QR };
  let expected;
  beforeAll(() => {
    expected = rl.analyze(good);
  });

  // [what, input, options, code, argument]
  const bad = [];
  const add = (kind, prefix, wrap, options) => {
    for (const [what, v, code, extra, at] of KINDS[kind]) bad.push([`${prefix} ${what}`, wrap(v), options, code, `${prefix}${at}`, extra]);
  };
  add('quat', 'input.quat', (v) => ({ quat: v }));
  add('mat', 'input.matrix', (v) => ({ matrix: v }));
  add('vec', 'input.rotvec', (v) => ({ rotvec: v }));
  add('vec', 'input.euler.angles', (v) => ({ euler: { seq: 'XYZ', angles: v } }));
  add('seq', 'input.euler.seq', (v) => ({ euler: { seq: v, angles: [0, 0, 0] } }));
  add('dir', 'input.axisAngle.axis', (v) => ({ axisAngle: { axis: v, angle: 1 } }));
  add('num', 'input.axisAngle.angle', (v) => ({ axisAngle: { axis: [1, 0, 0], angle: v } }));
  for (const [what, v, code, extra, at] of BAD_SEQ) bad.push([`options.seq ${what}`, good, { seq: v }, code, `options.seq${at}`, extra]);
  bad.push([
    'input.euler null',
    { euler: null },
    undefined,
    'WRONG_TYPE',
    'input.euler',
    { expected: 'object', received: 'null', length: 0 },
  ]);
  bad.push([
    'input.axisAngle a number',
    { axisAngle: 3 },
    undefined,
    'WRONG_TYPE',
    'input.axisAngle',
    { expected: 'object', received: 'number', length: 0 },
  ]);
  bad.push(['options a string', good, 'XYZ', 'WRONG_TYPE', 'options', { expected: 'options', received: 'string', length: 0 }]);
  bad.push(['options null', good, null, 'WRONG_TYPE', 'options', { expected: 'options', received: 'null', length: 0 }]);
  bad.push(['an unknown key', { rotation: R }, undefined, 'INPUT_UNKNOWN_KEY', 'input', { key: 'rotation' }]);
  bad.push(['two keys', { quat: QR, rotvec: [0, 0, 1] }, undefined, 'INPUT_KEY_COUNT', 'input', { count: 2 }]);
  bad.push(['no key', {}, undefined, 'INPUT_KEY_COUNT', 'input', { count: 0 }]);
  bad.push(['digits 0', good, { digits: 0 }, 'OUT_OF_RANGE', 'options.digits', { value: 0, min: 1, max: 17 }]);
  bad.push(['digits 2.5', good, { digits: 2.5 }, 'OUT_OF_RANGE', 'options.digits', { value: 2.5, min: 1, max: 17 }]);
  bad.push(['digits 18', good, { digits: 18 }, 'OUT_OF_RANGE', 'options.digits', { value: 18, min: 1, max: 17 }]);
  bad.push(["digits '6'", good, { digits: '6' }, 'WRONG_TYPE', 'options.digits', { expected: 'number', received: 'string', length: 0 }]);

  test.each(bad)('%s → its code and params; the next valid call works', (what, input, options, code, argument, extra) => {
    const e = caught(() => rl.analyze(input, options));
    expectRotLabError(e, 'analyze', argument);
    expect(e.code).toBe(code);
    expect(e.params).toEqual({ function: 'analyze', argument, ...(typeof extra === 'function' ? {} : extra) });
    expect(rl.analyze(good)).toEqual(expected);
  });

  test('a matrix that is not a rotation is a warning in analyze, not an error', () => {
    expect(() => rl.analyze({ matrix: h.diag(2, 2, 2) })).not.toThrow();
  });
});

describe('playground.interpolationCurve options', () => {
  const curve = (options) => rl.playground.interpolationCurve('slerp', QR, Q2, options);
  const valid = { samples: 5, seq: 'ZYX', longerArc: true, point: [0, 1, 0] };
  let expected;
  beforeAll(() => {
    expected = curve(valid);
  });
  const range = (value) => ({ code: 'OUT_OF_RANGE', argument: 'options.samples', value, min: 2, max: 100000 });

  // [what, options, the message (after "interpolationCurve: "), code, params]
  const bad = [
    ['null', null, 'options must be an object, got null', null],
    ['a number', 5, 'options must be an object, got a number', null],
    ['a string', 'x', 'options must be an object, got a string', null],
    ['an array', [], 'options must be an object, got an array of length 0', null],
    ['a typed array', new Float64Array(4), 'options must be an object, got a typed array of length 4', null],
    ['a boolean', true, 'options must be an object, got a boolean', null],
    ['a function', () => valid, 'options must be an object, got a function', null],
    // samples is validated in C++ now: its range by the core, its type by the wire.
    ['samples a string', { samples: 'many' }, 'options.samples must be a number, got a string', null],
    ['samples null', { samples: null }, 'options.samples must be a number, got null', null],
    ['samples 1', { samples: 1 }, 'options.samples must be an integer from 2 to 100000, got 1', range(1)],
    ['samples 2.5', { samples: 2.5 }, 'options.samples must be an integer from 2 to 100000, got 2.5', range(2.5)],
    ['samples 0', { samples: 0 }, 'options.samples must be an integer from 2 to 100000, got 0', range(0)],
    ['samples -5', { samples: -5 }, 'options.samples must be an integer from 2 to 100000, got -5', range(-5)],
    ['samples 100001', { samples: 100001 }, 'options.samples must be an integer from 2 to 100000, got 100001', range(100001)],
    ['seq a number', { seq: 7 }, 'options.seq must be a string, got a number', null],
    ['seq null', { seq: null }, 'options.seq must be a string, got null', null],
    ['longerArc a string', { longerArc: 'yes' }, 'options.longerArc must be a boolean, got a string', null],
    ['longerArc 1', { longerArc: 1 }, 'options.longerArc must be a boolean, got a number', null],
    ['point a number', { point: 3 }, 'options.point must be a vector [x, y, z], got a number', null],
    ['point an object', { point: { x: 1, y: 0, z: 0 } }, 'options.point must be a vector [x, y, z], got an object', null],
    ['point too short', { point: [1, 0] }, 'options.point must be a vector [x, y, z], got an array of length 2', null],
    ['point a string entry', { point: ['1', 0, 0] }, 'options.point[0] must be a number, got a string', null],
  ];

  test.each(bad)(
    '%s throws an Error with the shape message, code and params; the next valid call works',
    (what, options, message, more) => {
      const e = caught(() => curve(options));
      expectRotLabError(e, 'interpolationCurve');
      expect(e.message).toBe(`interpolationCurve: ${message}`);
      if (more) {
        const { code, ...params } = more;
        expect(e.code).toBe(code);
        expect(e.params).toEqual({ function: 'interpolationCurve', ...params });
      } else expect(e.code).toBe('WRONG_TYPE');
      expect(curve(valid)).toEqual(expected);
    },
  );

  // What a user expects of a number option that is not a number at all:
  // NOT_FINITE, as for every other number argument (today OUT_OF_RANGE,
  // whose sentence calls NaN "a value too large to show").
  test.each([NaN, Infinity, -Infinity])('samples %p: NOT_FINITE naming options.samples', (samples) => {
    const e = caught(() => curve({ samples }));
    expectRotLabError(e, 'interpolationCurve', 'options.samples');
    expect(e.code).toBe('NOT_FINITE');
    expect(e.message).not.toMatch(/too large/);
  });

  test('values the core refuses name the option', () => {
    for (const [options, code, argument] of [
      [{ seq: 'abc' }, 'UNKNOWN_SEQUENCE', 'options.seq'],
      [{ point: [NaN, 0, 0] }, 'NOT_FINITE', 'options.point[0]'],
    ]) {
      const e = caught(() => curve(options));
      expectRotLabError(e, 'interpolationCurve', argument);
      expect(e.code).toBe(code);
    }
  });

  test('samples 2 and 100000 are allowed; undefined, {} and each option alone take the defaults for the rest', () => {
    expect(curve(undefined)).toEqual(curve({}));
    expect(rl.playground.interpolationCurve('slerp', QR, Q2)).toEqual(curve({}));
    expect(curve({})).toHaveLength(121);
    expect(curve({ samples: 2 })).toHaveLength(2);
    expect(curve({ samples: 100000 })).toHaveLength(100000);
    expect(curve({ samples: undefined })).toHaveLength(121);
    expect(expected).toHaveLength(5);
  });
});

// Contract v1.2: every Error that rl throws carries code and params, rl.batch included.
describe('rl.batch errors carry code and params too', () => {
  const F = (n) => new Float64Array(n);
  const ONE = () => new Float64Array([1, 0, 0, 0]);
  const CALLS = [
    ['batch.alloc', 'alloc(-1)', (b) => b.alloc(-1)],
    ['batch.alloc', 'alloc(1.5)', (b) => b.alloc(1.5)],
    ['batch.matrixFromQuat', 'a plain array', (b) => b.matrixFromQuat([1, 0, 0, 0])],
    ['batch.matrixFromQuat', 'a length that is not a multiple of 4', (b) => b.matrixFromQuat(F(3))],
    [
      'batch.matrixFromQuat',
      'a freed buffer',
      (b) => {
        const x = b.alloc(4);
        x.free();
        return b.matrixFromQuat(x);
      },
    ],
    ['batch.matrixFromQuat', 'out of the wrong length', (b) => b.matrixFromQuat(ONE(), F(4))],
    ['batch.quatFromEuler', 'seq a number', (b) => b.quatFromEuler(5, F(3))],
    ['batch.quatFromEuler', "seq 'ABC'", (b) => b.quatFromEuler('ABC', F(3))],
    ['batch.slerp', "t 'half'", (b) => b.slerp(ONE(), ONE(), 'half')],
    ['batch.slerp', 't NaN', (b) => b.slerp(ONE(), ONE(), NaN)],
    ['batch.slerp', 'counts that differ', (b) => b.slerp(ONE(), F(8), 0.5)],
    ['batch.matrixFromQuat', 'a zero quaternion', (b) => b.matrixFromQuat(F(4))],
    ['batch.eulerFromQuat', 'a NaN item', (b) => b.eulerFromQuat(new Float64Array([NaN, 0, 0, 0]), 'XYZ')],
    ['batch.quatFromMatrix', 'a matrix that is not a rotation', (b) => b.quatFromMatrix(F(9))],
  ];
  test.each(CALLS)('%s: %s', (fn, what, f) => {
    const e = caught(() => f(rl.batch));
    expectRotLabError(e, fn);
    expect(typeof e.params.argument).toBe('string');
    expect(rl.batch.matrixFromQuat(ONE())).toEqual(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]));
  });

  test('a freed buffer: the Error of .array and of a second free() carry a code', () => {
    const x = rl.batch.alloc(4);
    x.free();
    for (const f of [() => x.array, () => x.free()]) {
      const e = caught(f);
      expect(e).toBeInstanceOf(Error);
      expect(typeof e.code).toBe('string');
    }
  });
});

describe('every Error of every function: one code set, params always a plain object', () => {
  test('no Error without code and params, over all the cases above', () => {
    const missing = [];
    for (const name of Object.keys(FUNCTIONS))
      for (const [what, , args] of cases(name)) {
        const e = caught(() => call(name, args));
        if (!e || typeof e.code !== 'string' || !e.params || typeof e.params.function !== 'string') missing.push(`${name} ${what}`);
        else if (e.code !== 'RESULT_OVERFLOW' && typeof e.params.argument !== 'string') missing.push(`${name} ${what}: no argument`);
      }
    expect(missing).toEqual([]);
  });
});

test('the table above covers every function of rl and rl.playground (analyze and interpolationCurve have their own)', () => {
  const schema = require('../../wire/schema.cjs');
  const covered = new Set([...Object.keys(FUNCTIONS), 'analyze', 'playground.interpolationCurve', 'playground.eulerSequences']);
  const all = [...Object.keys(schema.functions), ...Object.keys(schema.playground).map((f) => `playground.${f}`)];
  expect(all.filter((f) => !covered.has(f))).toEqual([]);
  expect(Object.keys(rl).filter((k) => typeof rl[k] === 'function' && !covered.has(k))).toEqual([]);
});
