// The Chinese of the rotation-between-vectors widget (lib/i18n.js
// registerZh): every string its view passes to t().
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Rotation between two vectors': '两个向量之间的旋转',
  'The minimal rotation that takes direction a to direction b, and what happens when they are parallel or opposite.':
    '把方向 a 转到方向 b 的最小旋转，以及 a 和 b 平行或相反时会怎样。',
  'Between a {c}': '向量间旋转 a {c}',
  'Between b {c}': '向量间旋转 b {c}',
  'Between angles in deg': '向量间旋转：角度制',
  'Two directions': '两个方向',
  'a (from)': 'a（起点）',
  'b (to)': 'b（终点）',
  'Only directions matter: a rotation keeps lengths, so a and b may have any non-zero length.':
    '只有方向有关系：旋转不改变长度，所以 a 和 b 可以是任意非零长度。',
  'The rotation taking a to b': '把 a 转到 b 的旋转',
  'axis u = (a × b) / ‖a × b‖': '转轴 u = (a × b) / ‖a × b‖',
  'angle θ': '转角 θ',
  'check: q a q*': '验证：q a q*',
  'Why this rotation': '为什么是这个旋转',
  'The axis has to be perpendicular to both a and b, so it lies along a × b; the angle is the angle between them. The lecture writes θ = arccos(a·b / ‖a‖‖b‖); RotLab uses atan2, which keeps full precision near 0° and 180° where arccos loses digits.':
    '转轴必须同时垂直于 a 和 b，所以沿 a × b 方向；转角就是 a 与 b 的夹角。课上写作 θ = arccos(a·b / ‖a‖‖b‖)；RotLab 用 atan2，它在 0° 和 180° 附近保持全部精度，而 arccos 在那里会丢失有效数字。',
  'Many rotations take a to b: a half turn about the bisector of a and b does too, and so does any axis that makes equal angles with them. The one about a × b has the smallest angle: it is the minimal rotation.':
    '把 a 转到 b 的旋转有很多：绕 a 与 b 的角平分线转半圈也可以，任何与它们夹角相等的轴都可以。绕 a × b 的那个转角最小：它就是最小旋转。',
  'a and b point the same way: the angle is {angle} and q is the identity (1, 0, 0, 0). a × b ≈ 0 gives no axis, and none is needed: a turn by 0 is the same about every axis, so the axis is undefined.':
    'a 和 b 方向相同：转角为 {angle}，q 是单位四元数 (1, 0, 0, 0)。a × b ≈ 0 给不出转轴，也不需要转轴：转 0 绕哪个轴都一样，所以转轴是未定义的。',
  'a and b point in opposite directions: the angle is {angle}. a × b ≈ 0 gives no axis, and a half turn about any axis perpendicular to a takes a to b: a whole circle of axes, all with the same angle, so the answer is not unique. RotLab chose q = {q}, a half turn about {axis}: when b = −a exactly it takes a × e normalised, with e the coordinate axis least aligned with a, so that cross product never cancels.':
    'a 和 b 方向相反：转角为 {angle}。a × b ≈ 0 给不出转轴，而绕任何垂直于 a 的轴转半圈都能把 a 转到 b：这样的轴有一整圈，转角都相同，所以答案不唯一。RotLab 选了 q = {q}，即绕 {axis} 转半圈：当 b = −a 严格成立时，它取 a × e 并归一化，其中 e 是与 a 最不共线的坐标轴，这样叉积不会相消。',
  'a and b are neither parallel nor opposite: the axis a × b / ‖a × b‖ is defined and this rotation is unique.':
    'a 和 b 既不平行也不相反：转轴 a × b / ‖a × b‖ 有定义，这个最小旋转是唯一的。',
  'undefined (a × b ≈ 0)': '未定义（a × b ≈ 0）',
  '{axis}, chosen': '{axis}（选定的）',
  '{v}, along b': '{v}，沿 b 的方向',
});
