'use strict';
// The sentences of analyze's warnings (wire/codes/analysis.cjs), for a
// student: what happened and why.

module.exports = {
  templates: {
    // At lock the second rotation brings the first and third axes onto one
    // line (in world axes: the third carried by the first two rotations for
    // an intrinsic sequence, the first carried by the last two for an
    // extrinsic one). Pointing the same way, a turn by the first angle is a
    // turn by the third, so only the sum is determined; pointing opposite
    // ways, only the difference. params.sum says which.
    GIMBAL_LOCK: {
      en: [
        [
          (p) => p.exact && p.sum,
          'Gimbal lock: the second angle is {second|deg4}, so the second rotation brings the first axis ({seq|axis1}) and the third axis ({seq|axis3}) onto one line, pointing the same way: the first and the third angle turn the object about that line in the same sense. Only the {sum|phrase} of the first and third angles is determined; how it is split between them is not unique (the second angle is {distance|g3} rad from the lock), so RotLab sets the third angle to 0. For example {angles|degs4} and {other|degs4} are the same rotation.',
        ],
        [
          (p) => p.exact,
          'Gimbal lock: the second angle is {second|deg4}, so the second rotation brings the first axis ({seq|axis1}) and the third axis ({seq|axis3}) onto one line, pointing opposite ways: the first and the third angle turn the object about that line in opposite senses. Only the {sum|phrase} of the first and third angles is determined; how it is split between them is not unique (the second angle is {distance|g3} rad from the lock), so RotLab sets the third angle to 0. For example {angles|degs4} and {other|degs4} are the same rotation.',
        ],
        [
          (p) => p.sum,
          'Gimbal lock: the second angle is {second|deg4}, within {tolerance|e} rad of the lock ({distance|g3} rad from it), so the second rotation brings the first axis ({seq|axis1}) and the third axis ({seq|axis3}) almost onto one line, pointing the same way. The angles shown reproduce the rotation, and they are the only ones that do, but they are ill-conditioned: a tiny change of the rotation moves the first and the third angle a lot, while their {sum|phrase} hardly changes. For example {angles|degs4} and {other|degs4} are almost the same rotation.',
        ],
        [
          null,
          'Gimbal lock: the second angle is {second|deg4}, within {tolerance|e} rad of the lock ({distance|g3} rad from it), so the second rotation brings the first axis ({seq|axis1}) and the third axis ({seq|axis3}) almost onto one line, pointing opposite ways. The angles shown reproduce the rotation, and they are the only ones that do, but they are ill-conditioned: a tiny change of the rotation moves the first and the third angle a lot, while their {sum|phrase} hardly changes. For example {angles|degs4} and {other|degs4} are almost the same rotation.',
        ],
      ],
      zh: [
        [
          (p) => p.exact && p.sum,
          '万向节死锁：第二个角为 {second|deg4}，所以第二次转动使第一个轴（{seq|axis1}）和第三个轴（{seq|axis3}）落在同一条直线上，而且方向相同：第一个角和第三个角绕这条直线朝同一方向转动物体。只有第一个角与第三个角之{sum|phrase}是确定的，它在两个角之间怎样分配并不唯一（第二个角离死锁位置 {distance|g3} rad），所以 RotLab 把第三个角设为 0。例如 {angles|degs4} 和 {other|degs4} 是同一个旋转。',
        ],
        [
          (p) => p.exact,
          '万向节死锁：第二个角为 {second|deg4}，所以第二次转动使第一个轴（{seq|axis1}）和第三个轴（{seq|axis3}）落在同一条直线上，而且方向相反：第一个角和第三个角绕这条直线朝相反方向转动物体。只有第一个角与第三个角之{sum|phrase}是确定的，它在两个角之间怎样分配并不唯一（第二个角离死锁位置 {distance|g3} rad），所以 RotLab 把第三个角设为 0。例如 {angles|degs4} 和 {other|degs4} 是同一个旋转。',
        ],
        [
          (p) => p.sum,
          '万向节死锁：第二个角为 {second|deg4}，离死锁位置不到 {tolerance|e} rad（相差 {distance|g3} rad），所以第二次转动使第一个轴（{seq|axis1}）和第三个轴（{seq|axis3}）几乎落在同一条直线上，方向相同。显示的角能准确还原这个旋转，而且只有它们能做到，但它们是病态的：旋转稍有变化，第一个角和第三个角就会变化很大，而它们的{sum|phrase}几乎不变。例如 {angles|degs4} 和 {other|degs4} 几乎是同一个旋转。',
        ],
        [
          null,
          '万向节死锁：第二个角为 {second|deg4}，离死锁位置不到 {tolerance|e} rad（相差 {distance|g3} rad），所以第二次转动使第一个轴（{seq|axis1}）和第三个轴（{seq|axis3}）几乎落在同一条直线上，方向相反。显示的角能准确还原这个旋转，而且只有它们能做到，但它们是病态的：旋转稍有变化，第一个角和第三个角就会变化很大，而它们的{sum|phrase}几乎不变。例如 {angles|degs4} 和 {other|degs4} 几乎是同一个旋转。',
        ],
      ],
    },
    NEAR_GIMBAL_LOCK: {
      en: 'Close to gimbal lock of {seq}: the second angle is {second|deg4}, only {distance|deg4} from {singular|deg4} (a warning within {margin|deg4}). Near there the first and third angles change very fast for a small change of the rotation, and small errors in them matter little.',
      zh: '接近 {seq} 的万向节死锁：第二个角为 {second|deg4}，离 {singular|deg4} 只差 {distance|deg4}（相差不到 {margin|deg4} 时提示）。在那附近，旋转稍有变化，第一个角和第三个角就变化很快，而它们的小误差对旋转影响很小。',
    },
    AXIS_UNDEFINED: {
      en: [
        [
          (p) => p.angle === 0,
          'The rotation angle is 0° (no rotation at all): every axis describes it, so the axis is undefined and the one shown is only a placeholder (below {tolerance|e} rad the axis means nothing, here the angle is {angle|g3}). The rotation vector is zero.',
        ],
        [
          null,
          'The rotation angle is only {angle|g3} rad (below {tolerance|e} rad), practically no rotation: its axis is then decided by rounding errors and means almost nothing.',
        ],
      ],
      zh: [
        [
          (p) => p.angle === 0,
          '旋转角为 0°（完全没有旋转）：任何轴都能描述它，所以轴是未定义的，显示的轴只是占位（转角小于 {tolerance|e} rad 时轴没有意义，这里转角为 {angle|g3}）。旋转向量为零。',
        ],
        [null, '旋转角只有 {angle|g3} rad（小于 {tolerance|e} rad），几乎没有旋转：这时它的轴由舍入误差决定，几乎没有意义。'],
      ],
    },
    AXIS_SIGN_AMBIGUOUS: {
      en: [
        [
          (p) => p.angle === Math.PI,
          'The rotation angle is 180° ({angle|g6} rad, within {tolerance|e} rad of π): a half turn about the axis u and a half turn about −u are the same rotation, so the sign of the axis (and of the rotation vector) is a free choice.',
        ],
        [
          null,
          'The rotation angle is within {tolerance|e} rad of 180° ({angle|g17} rad): a half turn about the axis u and a half turn about −u are the same rotation, so the sign of the axis (and of the rotation vector) is a free choice.',
        ],
      ],
      zh: [
        [
          (p) => p.angle === Math.PI,
          '旋转角为 180°（{angle|g6} rad，与 π 相差不到 {tolerance|e} rad）：绕轴 u 转半圈和绕 −u 转半圈是同一个旋转，所以轴（以及旋转向量）的正负号可以任意选择。',
        ],
        [
          null,
          '旋转角与 180° 相差不到 {tolerance|e} rad（{angle|g17} rad）：绕轴 u 转半圈和绕 −u 转半圈是同一个旋转，所以轴（以及旋转向量）的正负号可以任意选择。',
        ],
      ],
    },
    NOT_ORTHOGONAL: {
      en: 'This matrix is not a rotation: its columns are not perpendicular unit vectors (‖RᵀR − I‖ = {error|vs:tolerance}, a rotation has at most {tolerance|e}). The other forms show the nearest rotation instead.',
      zh: '这个矩阵不是旋转矩阵：它的列不是互相垂直的单位向量（‖RᵀR − I‖ = {error|vs:tolerance}，旋转矩阵最多为 {tolerance|e}）。其他形式显示的是离它最近的旋转。',
    },
    ROUNDED_ROTATION: {
      en: 'A rotation, rounded: with {digits} significant digits per entry, rounding alone can make ‖RᵀR − I‖ as large as {tolerance|g2}, and here it is {error|g2}. The other forms show the nearest exact rotation.',
      zh: '这是一个经过舍入的旋转矩阵：每个元素保留 {digits} 位有效数字时，仅舍入就可能让 ‖RᵀR − I‖ 达到 {tolerance|g2}，这里是 {error|g2}。其他形式显示的是离它最近的精确旋转。',
    },
    REFLECTION: {
      en: 'The determinant is {determinant|g3}, negative: this matrix mirrors space (a reflection), which no rotation does. The other forms show the nearest rotation instead.',
      zh: '行列式为 {determinant|g3}，是负数：这个矩阵把空间镜像翻转（反射），旋转做不到这一点。其他形式显示的是离它最近的旋转。',
    },
    NOT_UNIT: {
      en: 'This quaternion has length {norm|vs:1}, not 1 (more than {tolerance|e} away). A rotation quaternion has length 1, so RotLab divided it by its length; every non-zero multiple of q is the same rotation.',
      zh: '这个四元数的长度为 {norm|vs:1}，不是 1（相差超过 {tolerance|e}）。旋转四元数的长度为 1，所以 RotLab 把它除以了自身的长度；q 的任何非零倍数都表示同一个旋转。',
    },
  },
  phrases: {
    sum: { true: { en: 'sum', zh: '和' }, false: { en: 'difference', zh: '差' } },
  },
};
