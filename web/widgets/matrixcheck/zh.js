// The Chinese of the matrix-check widget (lib/i18n.js registerZh): every
// string its view passes to t().
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Rotation matrix check': '旋转矩阵检验',
  'Type any 3 × 3 matrix: is it orthogonal, is its determinant +1, which rotation is nearest, and what axis does R − Rᵀ give?':
    '输入任意 3 × 3 矩阵：它是否正交、行列式是否为 +1、最接近的旋转矩阵是哪个，以及 R − Rᵀ 给出的转轴。',
  'Matrix check row {i} column {j}': '矩阵检验 第 {i} 行第 {j} 列',
  'Matrix check angles in deg': '矩阵检验 角度用角度制',
  'The matrix M': '矩阵 M',
  'One row per line, as M is written: column j is where M takes the basis vector e_j. Fields take expressions: sqrt(3)/2, cos(30°).':
    '按书写方式每行一行：第 j 列是 M 把基向量 e_j 变换到的位置。输入框接受表达式：sqrt(3)/2、cos(30°)。',
  'Is it a rotation?': '它是旋转矩阵吗？',
  'orthogonality error ‖MᵀM − I‖': '正交误差 ‖MᵀM − I‖',
  'determinant det M': '行列式 det M',
  'nearest rotation R': '最接近的旋转矩阵 R',
  'M is a rotation: MᵀM = I within 1e-6 and det M = +1.': 'M 是旋转矩阵：MᵀM 在 1e-6 内等于 I，且 det M = +1。',
  'M is orthogonal but det M = −1: a reflection (a mirror turns right-handed axes into left-handed ones), not a rotation.':
    'M 是正交矩阵，但 det M = −1：这是反射（镜像把右手坐标系变成左手坐标系），不是旋转。',
  'M is not orthogonal: its columns are not unit length or not perpendicular to each other, so it changes lengths or angles.':
    'M 不是正交矩阵：它的列不是单位长度或互不垂直，所以它会改变长度或角度。',
  'R is M itself.': 'R 就是 M 本身。',
  'R is the rotation closest to M (Frobenius norm): what the axis below is computed from.':
    'R 是（Frobenius 范数下）最接近 M 的旋转矩阵：下面的转轴由它计算。',
  'The axis from R − Rᵀ': '由 R − Rᵀ 求转轴',
  'its vector ½ (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) = sin θ u': '它的向量 ½ (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) = sin θ u',
  'sin θ = the length of that vector': 'sin θ = 该向量的长度',
  'cos θ = (tr R − 1) / 2': 'cos θ = (tr R − 1) / 2',
  'angle θ = atan2(sin θ, cos θ)': '转角 θ = atan2(sin θ, cos θ)',
  'axis u = (sin θ u) / sin θ': '转轴 u = (sin θ u) / sin θ',
  'Ru = u, so (R − Rᵀ)u = 0: R − Rᵀ is the cross-product matrix [u′]× of a vector u′ = (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) along the axis, and by Rodrigues’ formula R − Rᵀ = 2 sin θ [u]×, so u′ = 2 sin θ u.':
    'Ru = u，所以 (R − Rᵀ)u = 0：R − Rᵀ 是沿转轴的向量 u′ = (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) 的叉乘矩阵 [u′]×，由罗德里格斯公式 R − Rᵀ = 2 sin θ [u]×，所以 u′ = 2 sin θ u。',
  'none: R − Rᵀ = 0': '无：R − Rᵀ = 0',
  'θ = 0: R = I and R − Rᵀ = 0. No axis is needed: a turn by 0 is the same about every axis.':
    'θ = 0：R = I 且 R − Rᵀ = 0。不需要转轴：转 0 度绕任何轴都一样。',
  'θ = 180°: R is symmetric, so R − Rᵀ = 0 and gives no axis, yet the axis is defined (up to its sign). It has to be found another way: from R + I = 2uuᵀ, whose non-zero columns lie along u, or through the quaternion. RotLab’s axisAngleFromMatrix gives u = {axis} (−u is the same half turn).':
    'θ = 180°：R 是对称矩阵，所以 R − Rᵀ = 0，给不出转轴，但转轴是确定的（只差一个符号）。必须换一种方法求：由 R + I = 2uuᵀ，它的非零列沿 u 方向；或者通过四元数。RotLab 的 axisAngleFromMatrix 给出 u = {axis}（−u 是同一个半圈旋转）。',
  'sin θ ≠ 0, so R ≠ Rᵀ and its vector points along the axis.': 'sin θ ≠ 0，所以 R ≠ Rᵀ，它的向量沿转轴方向。',
  'θ is within {tolerance} rad of 180°: R − Rᵀ is nearly zero, so the axis read off it is mostly rounding. The quaternion route (RotLab’s axisAngleFromMatrix) gives u = {axis}.':
    'θ 与 180° 相差不到 {tolerance} rad：R − Rᵀ 几乎为零，由它读出的转轴大部分是舍入误差。四元数的方法（RotLab 的 axisAngleFromMatrix）给出 u = {axis}。',
  'Where M takes the basis vectors': 'M 把基向量变到哪里',
  'The columns of M: M e_x (red), M e_y (green), M e_z (blue); dashed, those of the nearest rotation R when M is not one; the grey line is the axis.':
    'M 的各列：M e_x（红）、M e_y（绿）、M e_z（蓝）；虚线是 M 不是旋转矩阵时最接近的旋转矩阵 R 的各列；灰线是转轴。',
});
