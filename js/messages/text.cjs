'use strict';
// The sentences of the text parser's errors (wire/codes/text.cjs), English
// and Chinese. English is the `message` of the Error and reads as the
// parser's sentences did before they became codes.
//
// {at} in a template below stands for the place: "at column 7", or "at line
// 2, column 3" when the text has content on several lines (params.multiline);
// placed() writes the two cases.

const { allOf } = require('./format.cjs');

const AT = {
  en: { one: 'at column {column}', many: 'at line {line}, column {column}' },
  zh: { one: '第 {column} 列', many: '第 {line} 行第 {column} 列' },
};
const OPEN_AT = {
  en: { one: 'at column {openColumn}', many: 'at line {openLine}, column {openColumn}' },
  zh: { one: '第 {openColumn} 列', many: '第 {openLine} 行第 {openColumn} 列' },
};

function placed(en, zh) {
  const both = (text, lang) => {
    const put = (which) => text.replaceAll('{at}', AT[lang][which]).replaceAll('{openAt}', OPEN_AT[lang][which]);
    return [
      [(p) => Boolean(p.multiline), put('many')],
      [null, put('one')],
    ];
  };
  return { en: both(en, 'en'), zh: both(zh, 'zh') };
}

// Sentences that differ by their params: [when, en, zh] (when null: the
// rest), each written for both places.
function cases(list) {
  const out = { en: [], zh: [] };
  for (const [when, en, zh] of list)
    for (const lang of ['en', 'zh']) for (const [where, text] of placed(en, zh)[lang]) out[lang].push([allOf(when, where), text]);
  return out;
}

const KNOWN = {
  en: 'the known names are pi, e, deg, rad, sqrt, sin, cos, tan, asin, acos, atan, atan2 and abs',
  zh: '已知的名字有 pi、e、deg、rad、sqrt、sin、cos、tan、asin、acos、atan、atan2 和 abs',
};
const UNIT_DEPENDS = {
  en: "would depend on the angle's unit",
  zh: '会取决于角的单位',
};

module.exports = {
  templates: {
    PARSE_EMPTY: {
      en: '{function}: expected {expected|phrase}, but the text is empty',
      zh: '{function}：应为{expected|phrase}，但文本是空的',
    },
    PARSE_UNEXPECTED: placed(
      '{function}: expected {expected|phrase} {at}, found {found|phrase}',
      '{function}：{at}应为{expected|phrase}，实际是{found|phrase}',
    ),
    PARSE_CALL_WITHOUT_PAREN: placed(
      "{function}: expected '(' after {name} {at}, found {found|phrase}",
      "{function}：{at}的 {name} 之后应为 '('，实际是{found|phrase}",
    ),
    PARSE_UNCLOSED: cases([
      [
        (p) => p.expected === 'close-paren',
        "{function}: expected ')' {at} to close the '(' {openAt}, found {found|phrase}",
        "{function}：{at}应为 ')'，以闭合{openAt}的 '('，实际是{found|phrase}",
      ],
      [
        null,
        "{function}: expected ']' {at} to close the '[' {openAt}, found {found|phrase}",
        "{function}：{at}应为 ']'，以闭合{openAt}的 '['，实际是{found|phrase}",
      ],
    ]),
    PARSE_CLOSES_NOTHING: placed(
      '{function}: found {text|quoted} {at}, which closes nothing that was opened',
      '{function}：{at}的 {text|quoted} 没有可以闭合的括号',
    ),
    PARSE_NUMBER_TOO_LARGE: placed(
      '{function}: the number {at} is too large (not a finite number)',
      '{function}：{at}的数太大（不是有限的数）',
    ),
    PARSE_RESULT_TOO_LARGE: placed(
      '{function}: the result {at} is too large (not a finite number)',
      '{function}：{at}的结果太大（不是有限的数）',
    ),
    PARSE_NOT_FINITE_NAME: placed(
      '{function}: not a finite number {at}: only finite values can be used',
      '{function}：{at}不是有限的数：只能使用有限的值',
    ),
    PARSE_DIVISION_BY_ZERO: placed('{function}: division by zero {at}', '{function}：{at}除以零'),
    PARSE_ZERO_TO_NEGATIVE_POWER: placed(
      '{function}: 0 raised to a negative power {at} is a division by zero',
      '{function}：{at}的 0 的负数次幂相当于除以零',
    ),
    PARSE_NEGATIVE_TO_FRACTIONAL_POWER: placed(
      '{function}: a negative number raised to a fractional power {at} has no real value',
      '{function}：{at}的负数的分数次幂没有实数值',
    ),
    PARSE_TOO_DEEP: placed(
      '{function}: too many nested parentheses, signs or powers {at} (at most {limit})',
      '{function}：{at}嵌套的括号、正负号或乘方太多（最多 {limit} 层）',
    ),
    PARSE_UNKNOWN_NAME: cases([
      [
        (p) => p.text !== '',
        `{function}: unknown name {text|quoted} {at}; ${KNOWN.en}`,
        `{function}：{at}的名字 {text|quoted} 未知；${KNOWN.zh}`,
      ],
      [null, `{function}: unknown name {at}; ${KNOWN.en}`, `{function}：{at}的名字未知；${KNOWN.zh}`],
    ]),
    PARSE_ARITY: cases([
      [
        (p) => p.arity === 1,
        '{function}: {name} {at} takes 1 value, found {count}',
        '{function}：{at}的 {name} 需要 1 个值，实际有 {count} 个',
      ],
      [
        null,
        '{function}: {name} {at} takes {arity} values (y, x), found {count}',
        '{function}：{at}的 {name} 需要 {arity} 个值 (y, x)，实际有 {count} 个',
      ],
    ]),
    PARSE_SQRT_OF_NEGATIVE: placed(
      '{function}: sqrt of a negative number {at} (found {value|g10})',
      '{function}：{at}对负数开平方（实际是 {value|g10}）',
    ),
    PARSE_OUTSIDE_UNIT_RANGE: placed(
      '{function}: {name} needs a value between -1 and 1 {at} (found {value|g10})',
      '{function}：{at}的 {name} 需要 -1 到 1 之间的值（实际是 {value|g10}）',
    ),
    PARSE_UNIT_FIRST: placed(
      "{function}: the unit {text|quoted} {at} must follow a number or a ')'",
      "{function}：{at}的单位 {text|quoted} 必须跟在数或 ')' 之后",
    ),
    PARSE_SECOND_UNIT: placed(
      '{function}: found a second unit {text|quoted} {at}: one unit may follow a value',
      '{function}：{at}出现了第二个单位 {text|quoted}：一个值后面只能跟一个单位',
    ),
    PARSE_UNIT_ON_ANGLE: placed(
      '{function}: the unit {text|quoted} {at} follows a value that is already an angle: a unit may only follow a plain number',
      '{function}：{at}的单位 {text|quoted} 跟在一个已经是角的值之后：单位只能跟在普通的数之后',
    ),
    PARSE_ANGLE_EXPONENT: placed(
      '{function}: the exponent {at} is an angle: an exponent must be a plain number',
      '{function}：{at}的指数是一个角：指数必须是普通的数',
    ),
    PARSE_ANGLE_POWER: placed(
      `{function}: an angle raised to a power {at}: the result ${UNIT_DEPENDS.en}; raise a plain number instead`,
      `{function}：{at}对角求乘方：结果${UNIT_DEPENDS.zh}；请对普通的数求乘方`,
    ),
    PARSE_ANGLE_PRODUCT: placed(
      `{function}: an angle times an angle {at}: the product ${UNIT_DEPENDS.en}; write one of them as a plain number`,
      `{function}：{at}是角乘以角：乘积${UNIT_DEPENDS.zh}；请把其中一个写成普通的数`,
    ),
    PARSE_DIVIDE_BY_ANGLE: placed(
      `{function}: a plain number divided by an angle {at}: the result ${UNIT_DEPENDS.en}; to divide an angle, put the unit after the quotient, as in (1/2)deg`,
      `{function}：{at}是普通的数除以角：结果${UNIT_DEPENDS.zh}；要得到角的几分之几，请把单位写在商的后面，例如 (1/2)deg`,
    ),
    PARSE_ANGLE_ARGUMENT: placed(
      `{function}: {name} {at} takes a plain number, not an angle: its value ${UNIT_DEPENDS.en}`,
      `{function}：{at}的 {name} 需要普通的数，而不是角：它的值${UNIT_DEPENDS.zh}`,
    ),
    PARSE_ENTRY_COUNT: cases([
      [
        (p) => p.row > 0 && p.count > 3,
        "{function}: expected 3 entries in row {row}, found {count} (entry 4 starts {at}; separate rows with ';' or a new line)",
        "{function}：第 {row} 行应有 3 个元素，实际有 {count} 个（第 4 个元素从{at}开始；请用 ';' 或换行分隔各行）",
      ],
      [
        (p) => p.row > 0,
        '{function}: expected 3 entries in row {row}, found {count} (the row ends {at})',
        '{function}：第 {row} 行应有 3 个元素，实际有 {count} 个（该行在{at}结束）',
      ],
      [
        (p) => p.count > 3,
        '{function}: expected 3 entries, found {count} (entry 4 starts {at})',
        '{function}：应有 3 个元素，实际有 {count} 个（第 4 个元素从{at}开始）',
      ],
      [
        null,
        '{function}: expected 3 entries, found {count} (the vector ends {at})',
        '{function}：应有 3 个元素，实际有 {count} 个（向量在{at}结束）',
      ],
    ]),
    PARSE_ROW_COUNT: cases([
      [
        (p) => p.count > 3,
        '{function}: expected 3 rows, found {count} (row 4 starts {at})',
        '{function}：应有 3 行，实际有 {count} 行（第 4 行从{at}开始）',
      ],
      [
        null,
        '{function}: expected 3 rows, found {count} (the matrix ends {at})',
        '{function}：应有 3 行，实际有 {count} 行（矩阵在{at}结束）',
      ],
    ]),
    PARSE_SEMICOLON_IN_VECTOR: placed(
      "{function}: found ';' {at}, but a vector is one row: separate its 3 entries with commas or spaces",
      "{function}：{at}出现了 ';'，但向量只有一行：请用逗号或空格分隔它的 3 个元素",
    ),
  },
  phrases: {
    expected: {
      // An empty text (tokens.reading).
      number: { en: 'a number', zh: '一个数' },
      vector: { en: 'a vector of 3 numbers such as 1, 0, 0', zh: '一个由 3 个数组成的向量，例如 1, 0, 0' },
      matrix: {
        en: 'a matrix of 3 rows of 3 numbers such as 1 0 0; 0 1 0; 0 0 1',
        zh: '一个 3 行、每行 3 个数的矩阵，例如 1 0 0; 0 1 0; 0 0 1',
      },
      // Where the parser stopped (tokens.expected).
      end: { en: 'the end of the text', zh: '文本结束' },
      'operator-or-end': { en: 'an operator or the end of the text', zh: '运算符或文本结束' },
      operand: { en: "a number, a name or '('", zh: "数、名字或 '('" },
      separator: { en: "an operator, ',' or a space", zh: "运算符、',' 或空格" },
      'open-bracket': { en: "'['", zh: "'['" },
    },
    found: {
      end: { en: 'the end of the text', zh: '文本的结尾' },
      'line-end': { en: 'the end of line {line}', zh: '第 {line} 行的行尾' },
      text: { en: '{text|quoted}', zh: '{text|quoted}' },
      'hidden-name': { en: 'a name', zh: '一个名字' },
      byte: { en: 'a byte that is not UTF-8 text (0x{text})', zh: '一个不是 UTF-8 文本的字节（0x{text}）' },
      control: { en: 'a control character (U+{text})', zh: '一个控制字符（U+{text}）' },
      invisible: { en: 'the character U+{text}', zh: '字符 U+{text}' },
    },
  },
};
