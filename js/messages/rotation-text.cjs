'use strict';
// The sentences of parseRotation's errors (wire/codes/rotation-text.cjs):
// what could not be read, where (line and column), and what was expected
// there. A place is "at column C" on the first line and "at line L, column
// C" below it; what was found is the text as typed, the end of the text, or
// a character that a message cannot show.

const { allOf } = require('./format.cjs');

const PLACE = {
  en: { line: 'at line {line}, column {column}', column: 'at column {column}' },
  zh: { line: '在第 {line} 行第 {column} 列', column: '在第 {column} 列' },
};
const FOUND = { en: '{found|quoted}', zh: '{found|quoted}' };
const SEEN = { en: '{seen|phrase}', zh: '{seen|phrase}' };

// A template's cases for every place and every kind of found: {place} and
// {found} in `text` become the words above.
function placed(lang, text, when = null) {
  const cases = [];
  const places = [
    [(p) => p.line > 1, PLACE[lang].line],
    [null, PLACE[lang].column],
  ];
  const founds = text.includes('{found}')
    ? [
        [(p) => p.seen === 'text', FOUND[lang]],
        [null, SEEN[lang]],
      ]
    : [[null, '']];
  for (const [atLine, place] of places)
    for (const [shown, found] of founds) cases.push([allOf(when, atLine, shown), text.replace('{place}', place).replace('{found}', found)]);
  return cases;
}

const both = (en, zh, when) => ({ en: placed('en', en, when), zh: placed('zh', zh, when) });

// Two sentences chosen by `when`, each placed.
const either = (when, [en1, zh1], [en2, zh2]) => ({
  en: [...placed('en', en1, when), ...placed('en', en2)],
  zh: [...placed('zh', zh1, when), ...placed('zh', zh2)],
});

const FORMS_EN =
  "ZYX:72,45,60, quat:w,x,y,z, rotvec:x,y,z, axis:x,y,z:angle, matrix:r;r;r, a 3×3 matrix, or code that makes one (scipy's R.from_euler, new THREE.Quaternion, glm::angleAxis, Eigen::AngleAxisd, ...)";
const FORMS_ZH =
  'ZYX:72,45,60、quat:w,x,y,z、rotvec:x,y,z、axis:x,y,z:角度、matrix:r;r;r、一个 3×3 矩阵，或者生成旋转的代码（scipy 的 R.from_euler、new THREE.Quaternion、glm::angleAxis、Eigen::AngleAxisd 等）';

module.exports = {
  templates: {
    ROTATION_EMPTY: both(
      `{function}: {argument} {comments|phrase} {place}: write a rotation, such as ${FORMS_EN}`,
      `{function}：{argument} {place}{comments|phrase}：请写一个旋转，例如 ${FORMS_ZH}`,
    ),
    ROTATION_UNRECOGNISED: both(
      `{function}: {argument} makes no rotation: expected ${FORMS_EN} {place}, found {found}`,
      `{function}：{argument} 没有给出旋转：{place}应当是 ${FORMS_ZH}，遇到的是 {found}`,
    ),
    ROTATION_BAD_HEAD: either(
      (p) => p.head !== '',
      [
        "{function}: {argument} {place}: {head|quoted} is not a form of rotation; before ':' write an Euler sequence such as ZYX or zyx, or quat, wxyz, xyzw, rotvec, axis or matrix",
        "{function}：{argument} {place}：{head|quoted} 不是旋转的写法；':' 前面应当是欧拉角顺序（例如 ZYX 或 zyx），或者 quat、wxyz、xyzw、rotvec、axis、matrix",
      ],
      [
        "{function}: {argument} {place}: the word before ':' is not a form of rotation; write an Euler sequence such as ZYX or zyx, or quat, wxyz, xyzw, rotvec, axis or matrix",
        "{function}：{argument} {place}：':' 前面的词不是旋转的写法；应当是欧拉角顺序（例如 ZYX 或 zyx），或者 quat、wxyz、xyzw、rotvec、axis、matrix",
      ],
    ),
    ROTATION_MIXED_CASE: both(
      '{function}: {argument} {place}: the sequence {sequence|quoted} mixes upper and lower case; write it in upper case for intrinsic rotations (ZYX: the axes move with the object) or in lower case for extrinsic ones (zyx: fixed world axes)',
      '{function}：{argument} {place}：顺序 {sequence|quoted} 混用了大小写；内旋（ZYX：坐标轴随物体转动）用大写，外旋（zyx：世界坐标轴固定）用小写',
    ),
    ROTATION_NOT_A_SEQUENCE: both(
      '{function}: {argument} {place}: {sequence|quoted} is not an Euler sequence: two axes in a row must differ, as in ZYX or ZXZ',
      '{function}：{argument} {place}：{sequence|quoted} 不是欧拉角顺序：相邻两个轴必须不同，例如 ZYX 或 ZXZ',
    ),
    ROTATION_SCIPY_AXES: both(
      "{function}: {argument} {place}: scipy's sequence is 1 to 3 of the axes x, y, z, all in lower case (extrinsic) or all in upper case (intrinsic), found {found}",
      '{function}：{argument} {place}：scipy 的顺序是 1 到 3 个轴字母 x、y、z，全部小写（外旋）或全部大写（内旋），遇到的是 {found}',
    ),
    ROTATION_COUNT: {
      en: [
        ...placed(
          'en',
          '{function}: {argument}: expected {expected} {items|phrase}, found {count}: the list ends {place}',
          (p) => p.expected === p.most && p.count < p.expected,
        ),
        ...placed(
          'en',
          '{function}: {argument}: expected {expected} {items|phrase}, found {count}: one too many starts {place}',
          (p) => p.expected === p.most,
        ),
        ...placed('en', '{function}: {argument} {place}: expected {expected} to {most} {items|phrase}, found {count}'),
      ],
      zh: [
        ...placed(
          'zh',
          '{function}：{argument}：应当有 {expected} 个{items|phrase}，实际有 {count} 个：列表{place}结束',
          (p) => p.expected === p.most && p.count < p.expected,
        ),
        ...placed(
          'zh',
          '{function}：{argument}：应当有 {expected} 个{items|phrase}，实际有 {count} 个：多出的一项{place}开始',
          (p) => p.expected === p.most,
        ),
        ...placed('zh', '{function}：{argument} {place}：应当有 {expected} 到 {most} 个{items|phrase}，实际有 {count} 个'),
      ],
    },
    ROTATION_EXPECTED: both(
      '{function}: {argument}: expected {expected|phrase} {place}, found {found}',
      '{function}：{argument}：{place}应当是{expected|phrase}，遇到的是 {found}',
    ),
    ROTATION_UNCLOSED: either(
      (p) => p.line > 1 || p.openLine > 1,
      [
        '{function}: {argument}: expected {bracket|quoted} {place} to close the bracket opened at line {openLine}, column {openColumn}, found {found}',
        '{function}：{argument}：{place}应当有 {bracket|quoted}，与第 {openLine} 行第 {openColumn} 列的括号配对，遇到的是 {found}',
      ],
      [
        '{function}: {argument}: expected {bracket|quoted} {place} to close the bracket opened at column {openColumn}, found {found}',
        '{function}：{argument}：{place}应当有 {bracket|quoted}，与第 {openColumn} 列的括号配对，遇到的是 {found}',
      ],
    ),
    ROTATION_UNTERMINATED: both(
      '{function}: {argument}: the {what|phrase} that starts {place} does not end: expected {closer|quoted}',
      '{function}：{argument}：{place}开始的{what|phrase}没有结束：缺少 {closer|quoted}',
    ),
    ROTATION_ZERO_QUATERNION: both(
      '{function}: {argument}: the quaternion {place} is zero, which is not a rotation (use a non-zero one, such as 1,0,0,0)',
      '{function}：{argument}：{place}的四元数是零，不表示任何旋转（请用非零的四元数，例如 1,0,0,0）',
    ),
    ROTATION_ZERO_AXIS: both(
      '{function}: {argument}: the axis {place} is the zero vector, which has no direction',
      '{function}：{argument}：{place}的转轴是零向量，没有方向',
    ),
    ROTATION_FACTOR_NOT_ROTATION: both(
      '{function}: {argument}: the matrix {place} is not a rotation, so it cannot be multiplied as one',
      '{function}：{argument}：{place}的矩阵不是旋转矩阵，不能作为旋转相乘',
    ),
    ROTATION_TOO_DEEP: both(
      '{function}: {argument}: too many nested parentheses, calls or variables {place} (at most {limit})',
      '{function}：{argument}：{place}嵌套的括号、调用或变量太多（最多 {limit} 层）',
    ),
    ROTATION_ARGUMENTS: either(
      (p) => p.least === p.most,
      [
        '{function}: {argument}: {name|quoted} {place} takes {least} arguments {signature}, found {count}',
        '{function}：{argument}：{place}的 {name|quoted} 需要 {least} 个参数 {signature}，实际有 {count} 个',
      ],
      [
        '{function}: {argument}: {name|quoted} {place} takes {least} to {most} arguments {signature}, found {count}',
        '{function}：{argument}：{place}的 {name|quoted} 需要 {least} 到 {most} 个参数 {signature}，实际有 {count} 个',
      ],
    ),
    ROTATION_SCIPY_FORM: both(
      "{function}: {argument}: RotLab reads scipy's from_euler, from_quat, from_matrix and from_rotvec; {name|quoted} {place} is not one of them",
      '{function}：{argument}：RotLab 能读 scipy 的 from_euler、from_quat、from_matrix 和 from_rotvec；{place}的 {name|quoted} 不在其中',
    ),
    ROTATION_THREE_ORDER: both(
      "{function}: {argument}: expected one of three.js's Euler orders XYZ, YXZ, ZXY, ZYX, YZX, XZY (all intrinsic) {place}, found {found}",
      '{function}：{argument}：{place}应当是 three.js 的欧拉角顺序 XYZ、YXZ、ZXY、ZYX、YZX、XZY 之一（都是内旋），遇到的是 {found}',
    ),
    // Transitional: the parser's sentence is English until its errors are codes.
    ROTATION_NUMBER: both('{function}: {argument} {place}: {detail}', '{function}：{argument} {place}：{detail}'),
  },
  phrases: {
    comments: {
      true: { en: 'holds only comments', zh: '只有注释' },
      false: { en: 'is empty', zh: '是空的' },
    },
    seen: {
      end: { en: 'the end of the text', zh: '文本末尾' },
      text: { en: '{found|quoted}', zh: '{found|quoted}' },
      other: { en: 'a character that cannot be shown here', zh: '一个无法在此显示的字符' },
    },
    expected: {
      number: { en: 'a number', zh: '一个数' },
      list: { en: 'a list of numbers such as [1, 2, 3]', zh: '一列数，例如 [1, 2, 3]' },
      string: { en: "a string such as 'zyx'", zh: "一个字符串，例如 'zyx'" },
      flag: { en: 'True or False', zh: 'True 或 False' },
      rotation: { en: 'a rotation', zh: '一个旋转' },
      axis: { en: 'an axis of 3 numbers such as 0,0,1', zh: '由 3 个数组成的转轴，例如 0,0,1' },
      'axis-angle': { en: "':' and the angle after the axis, as in axis:0,0,1:90", zh: "转轴后面的 ':' 和角度，例如 axis:0,0,1:90" },
      matrix: { en: 'a matrix of 3 rows of 3 numbers', zh: '一个 3 行、每行 3 个数的矩阵' },
      'statement-end': { en: 'the end of the statement', zh: '语句结束' },
      'argument-end': { en: "')' or ','", zh: "')' 或 ','" },
    },
    items: {
      angles: { en: 'angles', zh: '角' },
      numbers: { en: 'numbers', zh: '数' },
      entries: { en: 'matrix entries', zh: '矩阵元素' },
    },
    what: {
      string: { en: 'string', zh: '字符串' },
      comment: { en: 'comment', zh: '注释' },
    },
  },
};
