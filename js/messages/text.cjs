'use strict';
// The sentences of the text parser's errors (wire/codes/text.cjs).

module.exports = {
  templates: {
    PARSE_FAILED: { en: '{function}: {detail}', zh: '{function}：{detail}' },
  },
};
