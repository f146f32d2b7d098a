'use strict';
// The sentences of wire/codes/arguments.cjs: an argument of a function that
// is not what the function needs. English is the `message` of the Error.

const FINITE = { en: 'is not a finite number', zh: '不是有限的数' };

module.exports = {
  templates: {
    WRONG_TYPE: {
      en: '{function}: {argument} must be {expected|phrase}, got {received|phrase}',
      zh: '{function}：{argument} 必须是{expected|phrase}，实际得到的是{received|phrase}',
    },
    BROKEN_TEXT: {
      en: '{function}: {argument} contains a broken character (a lone UTF-16 surrogate)',
      zh: '{function}：{argument} 含有一个损坏的字符（单独的 UTF-16 代理项）',
    },
    TEXT_TOO_LONG: {
      en: '{function}: {argument} is too long ({length} characters; at most {max})',
      zh: '{function}：{argument} 太长（{length} 个字符；最多 {max} 个）',
    },
    INPUT_UNKNOWN_KEY: {
      en: '{function}: {argument} has an unknown key {key|quoted}; use one of matrix, quat, euler, axisAngle, rotvec',
      zh: '{function}：{argument} 含有未知的键 {key|quoted}；请使用以下键之一：matrix、quat、euler、axisAngle、rotvec',
    },
    INPUT_KEY_COUNT: {
      en: '{function}: {argument} must have exactly one of the keys matrix, quat, euler, axisAngle, rotvec, it has {count}',
      zh: '{function}：{argument} 必须恰好含有 matrix、quat、euler、axisAngle、rotvec 中的一个键，而它有 {count} 个',
    },
    NOT_FINITE: { en: `{function}: {argument} ${FINITE.en}`, zh: `{function}：{argument} ${FINITE.zh}` },
    ZERO_QUATERNION: {
      en: '{function}: {argument} is the zero quaternion, which is not a rotation (use a non-zero one, e.g. {w: 1, x: 0, y: 0, z: 0})',
      zh: '{function}：{argument} 是零四元数，不表示任何旋转（请用非零的四元数，例如 {w: 1, x: 0, y: 0, z: 0}）',
    },
    ZERO_DIRECTION: {
      en: '{function}: {argument} is the zero vector, which has no direction',
      zh: '{function}：{argument} 是零向量，没有方向',
    },
    NOT_A_ROTATION: {
      en: [
        [
          (p) => !(p.error <= p.tolerance),
          '{function}: {argument} is not a rotation matrix: ‖mᵀm − I‖ = {error|g6}, but a rotation has at most {tolerance|e} (use nearestRotation to repair it)',
        ],
        [
          null,
          '{function}: {argument} is not a rotation matrix: its determinant is {determinant|g3}, so it is a reflection (a rotation has determinant +1)',
        ],
      ],
      zh: [
        [
          (p) => !(p.error <= p.tolerance),
          '{function}：{argument} 不是旋转矩阵：‖mᵀm − I‖ = {error|g6}，而旋转矩阵的这个值最多为 {tolerance|e}（可以用 nearestRotation 修复）',
        ],
        [null, '{function}：{argument} 不是旋转矩阵：它的行列式为 {determinant|g3}，所以它是一个反射（旋转矩阵的行列式为 +1）'],
      ],
    },
    VECTOR_TOO_LONG: {
      en: '{function}: {argument} is too long: its length is beyond the range of double precision (about 1.8e308)',
      zh: '{function}：{argument} 太长：它的长度超出了双精度浮点数的范围（约 1.8e308）',
    },
    UNKNOWN_SEQUENCE: {
      en: "{function}: {argument} {value|quoted} is not an Euler sequence: use three axis letters, all upper case (intrinsic) or all lower case (extrinsic), with no axis twice in a row, such as 'XYZ', 'zyx' or 'ZXZ'",
      zh: "{function}：{argument} {value|quoted} 不是欧拉角顺序：请用三个轴字母，全部大写（内旋）或全部小写（外旋），相邻两个轴不能相同，例如 'XYZ'、'zyx' 或 'ZXZ'",
    },
    UNKNOWN_METHOD: {
      en: "{function}: {argument} {value|quoted} is not an interpolation method: use one of 'matrix-lerp', 'euler-lerp', 'rotvec-lerp', 'rotvec-offset', 'quat-lerp', 'nlerp', 'slerp'",
      zh: "{function}：{argument} {value|quoted} 不是插值方法：请从 'matrix-lerp'、'euler-lerp'、'rotvec-lerp'、'rotvec-offset'、'quat-lerp'、'nlerp'、'slerp' 中选一个",
    },
    UNKNOWN_UNIT: {
      en: "{function}: {argument} must be 'deg' or 'rad', not {value|quoted}",
      zh: "{function}：{argument} 必须是 'deg' 或 'rad'，而不是 {value|quoted}",
    },
    UNKNOWN_ORDER: {
      en: "{function}: {argument} must be 'wxyz' or 'xyzw', not {value|quoted}",
      zh: "{function}：{argument} 必须是 'wxyz' 或 'xyzw'，而不是 {value|quoted}",
    },
    UNKNOWN_ARC: {
      en: "{function}: {argument} must be 'shorter' or 'longer', not {value|quoted}",
      zh: "{function}：{argument} 必须是 'shorter' 或 'longer'，而不是 {value|quoted}",
    },
    OUT_OF_RANGE: {
      en: '{function}: {argument} must be an integer from {min} to {max}, got {value|g6}',
      zh: '{function}：{argument} 必须是 {min} 到 {max} 之间的整数，实际得到的是 {value|g6}',
    },
    NOT_POSITIVE: {
      en: '{function}: {argument} must be greater than 0 (a time step), got {value|g3}',
      zh: '{function}：{argument} 必须大于 0（它是时间步长），实际得到的是 {value|g3}',
    },
    RESULT_OVERFLOW: { en: '{function}: the result is too large to represent', zh: '{function}：结果太大，无法表示' },
    BATCH_ITEM_NOT_FINITE: {
      en: '{function}: {argument} item {index} has a value that is not a finite number',
      zh: '{function}：{argument} 的第 {index} 项含有不是有限数的值',
    },
    BATCH_ITEM_ZERO_QUATERNION: {
      en: '{function}: {argument} item {index} is the zero quaternion, which is not a rotation',
      zh: '{function}：{argument} 的第 {index} 项是零四元数，不表示任何旋转',
    },
    BATCH_ITEM_NOT_A_ROTATION: {
      en: '{function}: {argument} item {index} is not a rotation matrix (it needs ‖mᵀm − I‖ ≤ {tolerance|e} and det > 0; it has {error|g3} and {determinant|g3})',
      zh: '{function}：{argument} 的第 {index} 项不是旋转矩阵（需要 ‖mᵀm − I‖ ≤ {tolerance|e} 且行列式 > 0；它的值为 {error|g3} 和 {determinant|g3}）',
    },
  },
  phrases: {
    expected: {
      number: { en: 'a number', zh: '一个数' },
      vector: { en: 'a vector [x, y, z]', zh: '一个向量 [x, y, z]' },
      quaternion: { en: 'a quaternion {w, x, y, z}', zh: '一个四元数 {w, x, y, z}' },
      matrix: {
        en: 'a 3x3 matrix [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]',
        zh: '一个 3×3 矩阵 [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]',
      },
      row: { en: 'a row of 3 numbers', zh: '由 3 个数组成的一行' },
      string: { en: 'a string', zh: '一个字符串' },
      object: { en: 'an object', zh: '一个对象' },
      options: { en: 'an object', zh: '一个对象' },
      boolean: { en: 'a boolean', zh: '一个布尔值' },
      input: {
        en: 'an object with one of the keys matrix, quat, euler, axisAngle, rotvec',
        zh: '一个含有以下键之一的对象：matrix、quat、euler、axisAngle、rotvec',
      },
      float64array: { en: 'a Float64Array or a buffer from rl.batch.alloc', zh: 'Float64Array 或 rl.batch.alloc 分配的缓冲区' },
      'number-or-float64array': {
        en: 'a number, a Float64Array or a buffer from rl.batch.alloc',
        zh: '数、Float64Array 或 rl.batch.alloc 分配的缓冲区',
      },
    },
    received: {
      null: { en: 'null', zh: 'null' },
      undefined: { en: 'nothing (undefined)', zh: '空值（undefined）' },
      array: { en: 'an array of length {length}', zh: '长度为 {length} 的数组' },
      'typed-array': { en: 'a typed array of length {length}', zh: '长度为 {length} 的类型化数组' },
      object: { en: 'an object', zh: '一个对象' },
      string: { en: 'a string', zh: '一个字符串' },
      number: { en: 'a number', zh: '一个数' },
      boolean: { en: 'a boolean', zh: '一个布尔值' },
      function: { en: 'a function', zh: '一个函数' },
      other: { en: 'a value of another kind', zh: '其他类型的值' },
    },
  },
};
