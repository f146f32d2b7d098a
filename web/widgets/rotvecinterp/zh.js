// The Chinese of the rotation-vector interpolation widget (lib/i18n.js
// registerZh): every string its view and model pass to t().
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Interpolating rotation vectors': '旋转向量的插值',
  'Two ways from r0 to r1: interpolate the three components, or interpolate the offset rotation from R0 to R1. Near 180° they part ways.':
    '从 r0 到 r1 的两种方法：对三个分量插值，或对从 R0 到 R1 的偏移旋转插值。在 180° 附近两者分道扬镳。',
  'Rotvec interpolation r0 {c}': '旋转向量插值 r0 {c}',
  'Rotvec interpolation r1 {c}': '旋转向量插值 r1 {c}',
  'Rotvec interpolation t': '旋转向量插值 t',
  'Rotvec interpolation angles in deg': '旋转向量插值 角度用角度制',
  'Two rotation vectors': '两个旋转向量',
  'r = θ u: the axis u scaled by the angle θ, in the unit of the toggle. r0 = (0, 0, 170°) and r1 = (0, 0, −170°) are 20° apart, across 180°.':
    'r = θ u：转轴 u 乘以转角 θ，单位随上方开关。r0 = (0, 0, 170°) 与 r1 = (0, 0, −170°) 相差 20°，跨过 180°。',
  'At t': '在 t 处',
  'component-wise r_t = (1 − t) r0 + t r1': '分量插值 r_t = (1 − t) r0 + t r1',
  'as a rotation': '作为旋转',
  'offset: R_t = exp(t log(R1 R0ᵀ)) R0, as a rotation vector': '偏移插值：R_t = exp(t log(R1 R0ᵀ)) R0，写成旋转向量',
  'angle between the two results': '两种结果之间的夹角',
  'The whole path, t from 0 to 1': '整条路径，t 从 0 到 1',
  'component-wise: turned in total': '分量插值：总共转过',
  'offset: turned in total': '偏移插值：总共转过',
  'component-wise: angular speed': '分量插值：角速度',
  'offset: angular speed': '偏移插值：角速度',
  '{lo} to {hi} per unit of t': '每单位 t {lo} 到 {hi}',
  '{v} per unit of t, constant': '每单位 t {v}，恒定',
  'The two methods agree here: r0 and r1 are close enough (and on the same side of 180°) that the straight line between the vectors follows the rotation.':
    '这里两种方法一致：r0 和 r1 足够接近（且在 180° 的同一侧），向量间的直线恰好跟随旋转。',
  'Component-wise interpolation takes the long way: it turns through {cw} where the shorter arc is {off}. The vectors r0 and r1 lie near opposite ends of the ball of radius 180°, and the straight line between them passes near 0, the identity, instead of across 180°.':
    '分量插值走了远路：它转过 {cw}，而较短的弧只有 {off}。向量 r0 和 r1 位于半径 180° 的球的两端附近，它们之间的直线经过 0（单位旋转）附近，而不是跨过 180°。',
  'The two methods differ: component-wise turns through {cw} at a varying speed, the offset path turns through {off} at a constant speed.':
    '两种方法不同：分量插值以变化的速度转过 {cw}，偏移插值以恒定速度转过 {off}。',
  'The path of a point': '一个点的路径',
  'Where R_t takes a unit vector p (perpendicular to the axis of R1 R0ᵀ) as t goes from 0 to 1: component-wise in orange, offset in blue; the large dots are the current t.':
    't 从 0 到 1 时 R_t 把单位向量 p（垂直于 R1 R0ᵀ 的转轴）带到哪里：分量插值为橙色，偏移插值为蓝色；大圆点是当前的 t。',
  't must be a number from 0 to 1': 't 必须是 0 到 1 之间的数',
});
