'use strict';
// Errors of the arguments of a function: what every `Error` thrown by rl for
// a bad argument carries as `code` and `params` (contract v1.2). The
// English and Chinese sentences are in js/messages/arguments.cjs.
//
// A code lists its params in the order the core writes them. Param types:
//   text       a string (a function's or an argument's name, a value as typed)
//   num        a number; angle: a number of radians; int: a whole number
//   bool, vec3 (3 numbers), seq (an Euler sequence's name)
//   token:T    one of the names listed under tokens.T
// `from: 'js'` marks the codes that the JavaScript layer raises itself (the
// shape of a JavaScript value is a question only JavaScript can answer).

module.exports = {
  tokens: {
    // What an argument should have been.
    shape: [
      'number',
      'vector',
      'quaternion',
      'matrix',
      'row',
      'string',
      'object',
      'options',
      'boolean',
      'input',
      'float64array',
      'number-or-float64array',
    ],
    // What it was.
    received: ['null', 'undefined', 'array', 'typed-array', 'object', 'string', 'number', 'boolean', 'function', 'other'],
  },
  codes: {
    WRONG_TYPE: {
      from: 'js',
      params: { function: 'text', argument: 'text', expected: 'token:shape', received: 'token:received', length: 'int' },
    },
    BROKEN_TEXT: { from: 'js', params: { function: 'text', argument: 'text' } },
    TEXT_TOO_LONG: { from: 'js', params: { function: 'text', argument: 'text', length: 'int', max: 'int' } },
    INPUT_UNKNOWN_KEY: { from: 'js', params: { function: 'text', argument: 'text', key: 'text' } },
    INPUT_KEY_COUNT: { from: 'js', params: { function: 'text', argument: 'text', count: 'int' } },
    NOT_FINITE: { params: { function: 'text', argument: 'text' } },
    ZERO_QUATERNION: { params: { function: 'text', argument: 'text' } },
    ZERO_DIRECTION: { params: { function: 'text', argument: 'text' } },
    NOT_A_ROTATION: { params: { function: 'text', argument: 'text', error: 'num', tolerance: 'num', determinant: 'num' } },
    VECTOR_TOO_LONG: { params: { function: 'text', argument: 'text' } },
    UNKNOWN_SEQUENCE: { params: { function: 'text', argument: 'text', value: 'text' } },
    UNKNOWN_METHOD: { params: { function: 'text', argument: 'text', value: 'text' } },
    UNKNOWN_UNIT: { params: { function: 'text', argument: 'text', value: 'text' } },
    UNKNOWN_ORDER: { params: { function: 'text', argument: 'text', value: 'text' } },
    UNKNOWN_ARC: { params: { function: 'text', argument: 'text', value: 'text' } },
    OUT_OF_RANGE: { params: { function: 'text', argument: 'text', value: 'num', min: 'num', max: 'num' } },
    NOT_POSITIVE: { params: { function: 'text', argument: 'text', value: 'num' } },
    RESULT_OVERFLOW: { params: { function: 'text' } },
    // rl.batch: the first bad item of a flat array.
    BATCH_ITEM_NOT_FINITE: { params: { function: 'text', argument: 'text', index: 'int' } },
    BATCH_ITEM_ZERO_QUATERNION: { params: { function: 'text', argument: 'text', index: 'int' } },
    BATCH_ITEM_NOT_A_ROTATION: {
      params: { function: 'text', argument: 'text', index: 'int', error: 'num', tolerance: 'num', determinant: 'num' },
    },
  },
};
