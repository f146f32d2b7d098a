'use strict';
// The sentences of the text parser's errors (wire/codes/text.cjs).

module.exports = {
  templates: {
    // Transitional: the parser's sentence (detail) is English until its
    // errors are codes with a column (wire/codes/text.cjs), so the Chinese
    // one says only what is expected.
    PARSE_FAILED: {
      en: '{function}: {detail}',
      zh: '{function}：读不出这段文字：每一项应当是数或表达式（例如 1、-0.5、pi/2、sqrt(2)/2、90°），向量写三项，矩阵写三行、每行三项',
    },
  },
};
