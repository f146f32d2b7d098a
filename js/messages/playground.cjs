'use strict';
// The sentences of rl.playground's warnings (wire/codes/playground.cjs):
// the lecture widgets' special cases.

const ZERO_B =
  'the zero vector, which has no direction: the angle between a and b is undefined and shown as 0, and there is no direction to project a onto, so the projection is shown as 0 and the rejection is a.';
const ZERO_B_ZH = '零向量，没有方向：a 与 b 的夹角没有定义，显示为 0；也没有可以把 a 投影上去的方向，所以投影显示为 0，垂直分量就是 a。';

module.exports = {
  templates: {
    ZERO_VECTOR: {
      en: [
        [(p) => p.a && p.b, `a and b are ${ZERO_B}`],
        [(p) => p.b, `b is ${ZERO_B}`],
        [
          null,
          'a is the zero vector, which has no direction: the angle between a and b is undefined and shown as 0 (the projection and the rejection of a are 0 too).',
        ],
      ],
      zh: [
        [(p) => p.a && p.b, `a 和 b 都是${ZERO_B_ZH}`],
        [(p) => p.b, `b 是${ZERO_B_ZH}`],
        [null, 'a 是零向量，没有方向：a 与 b 的夹角没有定义，显示为 0（a 的投影和垂直分量也都是 0）。'],
      ],
    },
    PARALLEL: {
      en: 'a and b point exactly the same way: a × b = 0 and the angle is 0. The rejection is 0, and the rotation from a to b is the identity, which needs no axis.',
      zh: 'a 和 b 方向完全相同：a × b = 0，夹角为 0。垂直分量为 0，从 a 到 b 的旋转是单位旋转，不需要转轴。',
    },
    OPPOSITE: {
      en: 'a and b point exactly opposite ways: a × b = 0 and the angle is 180°. The cross product gives no axis for the rotation from a to b: every axis perpendicular to a turns it onto b by a half turn, so rotationBetween picks one.',
      zh: 'a 和 b 方向完全相反：a × b = 0，夹角为 180°。叉积给不出从 a 到 b 的旋转的转轴：绕任何垂直于 a 的轴转半圈都能把 a 转到 b，所以 rotationBetween 从中挑了一个。',
    },
    MATRIX_NOT_ROTATION: {
      en: 'This matrix is not a rotation (‖RᵀR − I‖ = {error|g6}, determinant {determinant|g3}), so the sine and cosine read from it need not belong to one angle: here sin²θ + cos²θ = {sumOfSquares|vs:1} instead of 1. RotLab uses the matrix as given, so that you can see what happens.',
      zh: '这个矩阵不是旋转矩阵（‖RᵀR − I‖ = {error|g6}，行列式为 {determinant|g3}），所以从中读出的正弦和余弦不一定属于同一个角：这里 sin²θ + cos²θ = {sumOfSquares|vs:1}，而不是 1。RotLab 按原样使用这个矩阵，好让你看到会发生什么。',
    },
    SKEW_ZERO: {
      en: [
        [(p) => !p.halfTurn, 'R − Rᵀ = 0 and the angle is 0: no rotation at all, every axis describes it, so there is no axis to read.'],
        [
          null,
          "R − Rᵀ = 0 although the angle is 180°: a half turn is its own inverse (R = Rᵀ), so R − Rᵀ vanishes and cannot show the axis. The axis is still there (up to its sign): every non-zero column of R + I points along it, which is how RotLab's axisAngleFromMatrix finds it (through the largest diagonal entry).",
        ],
      ],
      zh: [
        [(p) => !p.halfTurn, 'R − Rᵀ = 0 且转角为 0：完全没有旋转，任何轴都能描述它，所以读不出转轴。'],
        [
          null,
          'R − Rᵀ = 0，尽管转角是 180°：转半圈的逆就是它自己（R = Rᵀ），所以 R − Rᵀ 为零，显示不出转轴。转轴仍然存在（只差一个正负号）：R + I 的每个非零列都沿着它，RotLab 的 axisAngleFromMatrix 正是这样找到它的（通过最大的对角元）。',
        ],
      ],
    },
    NEAR_HALF_TURN: {
      en: 'The angle is within {tolerance|e} rad of 180°, so sin θ is only {sinAngle|g3}: R − Rᵀ is tiny, and the rounding errors of the entries (about 1e-16 each) turn the axis read from it by up to about 1e-16 / sin θ rad. axisAngleFromMatrix reads the axis from the largest diagonal entry of R instead, which stays accurate.',
      zh: '转角与 180° 相差不到 {tolerance|e} rad，所以 sin θ 只有 {sinAngle|g3}：R − Rᵀ 非常小，各元素的舍入误差（每个约 1e-16）会让从中读出的转轴偏转最多约 1e-16 / sin θ rad。axisAngleFromMatrix 改为从 R 最大的对角元读出转轴，结果保持准确。',
    },
    LOG_HALF_TURN: {
      en: 'The rotation is a half turn (within {tolerance|e} rad of 180°), where log R is two-valued: r and −r, both of length π, give the same rotation (exp of either is R). Beside the half turn the other one, of length 2π − |r|, is almost as short, so a tiny change of R can flip the sign of r.',
      zh: '这个旋转是半圈（与 180° 相差不到 {tolerance|e} rad），此处 log R 有两个值：长度都为 π 的 r 和 −r 给出同一个旋转（两者的 exp 都是 R）。在半圈附近，另一个长度为 2π − |r| 的解几乎一样短，所以 R 的微小变化就可能让 r 变号。',
    },
    VELOCITY_HALF_TURN: {
      en: 'q0 and q1 are a half turn apart (within {tolerance|e} rad of 180°): turning one way round or the other is (almost) equally short, so ω and −ω both fit, and which one is shown is decided by rounding. Two samples this far apart cannot tell the direction of turning: sample more often.',
      zh: 'q0 和 q1 相差半圈（与 180° 相差不到 {tolerance|e} rad）：朝这边转和朝那边转（几乎）一样近，所以 ω 和 −ω 都符合，显示哪一个由舍入决定。相隔这么远的两个采样分辨不出转动的方向：请更密地采样。',
    },
    TWIST_UNDEFINED: {
      en: "The swing is a half turn about an axis perpendicular to the twist axis: then q's w and its part along the twist axis are both 0, and every twist fits (a half turn about a perpendicular axis, followed by any turn about the twist axis, is again such a half turn). RotLab returns twist = identity and swing = q.",
      zh: '摆动是绕一个垂直于扭转轴的轴转半圈：这时 q 的 w 和它沿扭转轴的分量都为 0，任何扭转都符合（绕垂直轴转半圈之后再绕扭转轴转任意角度，仍然是这样的半圈）。RotLab 返回扭转 = 单位旋转，摆动 = q。',
    },
    TWIST_NEAR_UNDEFINED: {
      en: "The swing is within {tolerance|e} rad of a half turn, where the twist is undefined. The twist is still determined here, but by two numbers (q's w and its part along the twist axis) of the size of the distance to that singularity, so it changes fast: a change of q by 1e-16 can change the twist angle by about {sensitivity|g3} rad.",
      zh: '摆动与半圈相差不到 {tolerance|e} rad，而在半圈处扭转没有定义。这里扭转仍然是确定的，但它由两个数（q 的 w 和它沿扭转轴的分量）决定，而这两个数的大小与到奇点的距离相当，所以扭转变化很快：q 改变 1e-16，扭转角就可能改变约 {sensitivity|g3} rad。',
    },
  },
};
