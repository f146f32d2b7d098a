'use strict';
// Errors of parseRotation (cpp/rotlab/rotation_text.cpp): a rotation's text
// that cannot be read. Sentences: js/messages/rotation-text.cjs. Param types
// as in wire/codes/arguments.cjs. function and argument come first (the api
// layer fills them in); line and column (from 1, in code points) say where
// reading stopped in the whole text. `found` is the text found there as
// typed when it can be shown (short, printable), and `seen` what kind of
// thing it was.

const AT = { function: 'text', argument: 'text', line: 'int', column: 'int' };

module.exports = {
  tokens: {
    rotationSeen: ['end', 'text', 'other'],
    rotationExpected: ['number', 'list', 'string', 'flag', 'rotation', 'axis', 'axis-angle', 'matrix', 'statement-end', 'argument-end'],
    rotationItems: ['angles', 'numbers', 'entries'],
    rotationUnterminated: ['string', 'comment'],
  },
  codes: {
    // Nothing to read, or only comments.
    ROTATION_EMPTY: { params: { ...AT, comments: 'bool' } },
    // Text, or code, that makes no rotation at all.
    ROTATION_UNRECOGNISED: { params: { ...AT, seen: 'token:rotationSeen', found: 'text' } },
    // A word before ':' that is no form of the link notation (euler:1,2,3).
    ROTATION_BAD_HEAD: { params: { ...AT, head: 'text' } },
    // xYz: upper case is intrinsic, lower case extrinsic.
    ROTATION_MIXED_CASE: { params: { ...AT, sequence: 'text' } },
    // XXY: two axes in a row are the same.
    ROTATION_NOT_A_SEQUENCE: { params: { ...AT, sequence: 'text' } },
    // scipy's sequence: 1 to 3 axes, all lower or all upper case.
    ROTATION_SCIPY_AXES: { params: { ...AT, seen: 'token:rotationSeen', found: 'text' } },
    // A list with too few or too many entries (expected = most for one
    // count): at the end of the list, or where the entry one too many starts.
    ROTATION_COUNT: {
      params: { ...AT, expected: 'int', most: 'int', count: 'int', items: 'token:rotationItems' },
    },
    // Something else than what the form needs there.
    ROTATION_EXPECTED: {
      params: { ...AT, expected: 'token:rotationExpected', seen: 'token:rotationSeen', found: 'text' },
    },
    // A '(' or '[' that is not closed.
    ROTATION_UNCLOSED: {
      params: { ...AT, bracket: 'text', openLine: 'int', openColumn: 'int', seen: 'token:rotationSeen', found: 'text' },
    },
    // A string or block comment that does not end; closer is what would end it.
    ROTATION_UNTERMINATED: { params: { ...AT, what: 'token:rotationUnterminated', closer: 'text' } },
    ROTATION_ZERO_QUATERNION: { params: { ...AT } },
    ROTATION_ZERO_AXIS: { params: { ...AT } },
    // A matrix in a product of rotations that is not a rotation.
    ROTATION_FACTOR_NOT_ROTATION: { params: { ...AT } },
    // Parentheses, calls or variables nested deeper than the limit.
    ROTATION_TOO_DEEP: { params: { ...AT, limit: 'int' } },
    // A call with the wrong number of arguments; signature as the library writes it.
    ROTATION_ARGUMENTS: {
      params: { ...AT, name: 'text', least: 'int', most: 'int', count: 'int', signature: 'text' },
    },
    // R.from_mrp(..) and the like: scipy forms RotLab does not read.
    ROTATION_SCIPY_FORM: { params: { ...AT, name: 'text' } },
    // THREE.Euler's order is one of its six (intrinsic Tait-Bryan) strings.
    ROTATION_THREE_ORDER: { params: { ...AT, seen: 'token:rotationSeen', found: 'text' } },
    // A number the parser could not read (transitional, until the parser's
    // errors are codes): line and column are where the parser stopped, and
    // detail is the parser's sentence without that position (any other it
    // names, such as where a '(' was opened, moved to the whole text).
    ROTATION_NUMBER: { params: { ...AT, detail: 'text' } },
  },
};
