'use strict';
// Errors of the text parser (cpp/rotlab/parse.cpp): what parseNumber,
// parseVector, parseMatrix and parseAngle (and parseRotation, for the
// expressions inside a rotation) throw as `code` and `params`. Sentences:
// js/messages/text.cjs. Param types as in wire/codes/arguments.cjs.
//
// Every code starts with function and argument (the api layer fills them
// in) and, but for PARSE_EMPTY (an empty text has no character to point
// at), with where: line and column (from 1; columns in Unicode code points)
// and multiline (the text has content on more than one line, so the
// sentence names the line too). `text` is what was found there as typed,
// cut at 41 characters ('' where showing it could read as NaN or Infinity,
// or at the end of the text).

const WHERE = { function: 'text', argument: 'text', line: 'int', column: 'int', multiline: 'bool' };

module.exports = {
  tokens: {
    // What an empty text should have held.
    reading: ['number', 'vector', 'matrix'],
    // What the parser expected where it stopped.
    expected: ['end', 'operator-or-end', 'operand', 'separator', 'open-bracket'],
    closer: ['close-paren', 'close-bracket'],
    // What it found there: the end of the text or of a line, text shown as
    // typed, a name not shown (it reads as NaN or Infinity), a byte that is
    // not UTF-8 (text: its hex), a control or invisible character (text:
    // its code point in hex).
    found: ['end', 'line-end', 'text', 'hidden-name', 'byte', 'control', 'invisible'],
  },
  codes: {
    PARSE_EMPTY: { params: { function: 'text', argument: 'text', expected: 'token:reading' } },
    PARSE_UNEXPECTED: { params: { ...WHERE, expected: 'token:expected', found: 'token:found', text: 'text' } },
    PARSE_CALL_WITHOUT_PAREN: { params: { ...WHERE, name: 'text', found: 'token:found', text: 'text' } },
    PARSE_UNCLOSED: {
      params: { ...WHERE, expected: 'token:closer', openLine: 'int', openColumn: 'int', found: 'token:found', text: 'text' },
    },
    PARSE_CLOSES_NOTHING: { params: { ...WHERE, text: 'text' } },
    PARSE_NUMBER_TOO_LARGE: { params: { ...WHERE } },
    PARSE_RESULT_TOO_LARGE: { params: { ...WHERE } },
    PARSE_NOT_FINITE_NAME: { params: { ...WHERE } },
    PARSE_DIVISION_BY_ZERO: { params: { ...WHERE } },
    PARSE_ZERO_TO_NEGATIVE_POWER: { params: { ...WHERE } },
    PARSE_NEGATIVE_TO_FRACTIONAL_POWER: { params: { ...WHERE } },
    PARSE_TOO_DEEP: { params: { ...WHERE, limit: 'int' } },
    PARSE_UNKNOWN_NAME: { params: { ...WHERE, text: 'text' } },
    PARSE_ARITY: { params: { ...WHERE, name: 'text', arity: 'int', count: 'int' } },
    PARSE_SQRT_OF_NEGATIVE: { params: { ...WHERE, value: 'num' } },
    PARSE_OUTSIDE_UNIT_RANGE: { params: { ...WHERE, name: 'text', value: 'num' } },
    PARSE_UNIT_FIRST: { params: { ...WHERE, text: 'text' } },
    PARSE_SECOND_UNIT: { params: { ...WHERE, text: 'text' } },
    // v1.2's units: what would depend on the unit of an angle.
    PARSE_UNIT_ON_ANGLE: { params: { ...WHERE, text: 'text' } },
    PARSE_ANGLE_EXPONENT: { params: { ...WHERE } },
    PARSE_ANGLE_POWER: { params: { ...WHERE } },
    PARSE_ANGLE_PRODUCT: { params: { ...WHERE } },
    PARSE_DIVIDE_BY_ANGLE: { params: { ...WHERE } },
    PARSE_ANGLE_ARGUMENT: { params: { ...WHERE, name: 'text' } },
    // Rows: a vector's (row 0) or a matrix row's entries, a matrix's rows.
    PARSE_ENTRY_COUNT: { params: { ...WHERE, count: 'int', row: 'int' } },
    PARSE_ROW_COUNT: { params: { ...WHERE, count: 'int' } },
    PARSE_SEMICOLON_IN_VECTOR: { params: { ...WHERE } },
  },
};
