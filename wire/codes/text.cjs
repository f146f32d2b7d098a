'use strict';
// Errors of the text parser (cpp/rotlab/parse.cpp). Sentences:
// js/messages/text.cjs. Param types as in wire/codes/arguments.cjs.
// function and argument come first: the api layer fills them in.

module.exports = {
  codes: {
    // Transitional: the parser's own sentence, until its errors are codes.
    PARSE_FAILED: { params: { function: 'text', argument: 'text', detail: 'text' } },
  },
};
