// The Chinese of the swing–twist widget (lib/i18n.js registerZh): every
// string its view and model pass to t(), and its registry title and blurb.
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Swing–twist decomposition': '摆动–扭转分解',
  'Split a rotation into a twist about an axis and a swing that moves the axis: q = swing · twist.':
    '把一个旋转拆成绕某轴的扭转和移动该轴的摆动：q = swing · twist。',
  'Swing-twist q {c}': '摆动扭转 q {c}',
  'Swing-twist axis {c}': '摆动扭转 轴 {c}',
  'Swing-twist angles in deg': '摆动扭转 角度用角度制',
  'A rotation and an axis': '一个旋转和一个轴',
  'q (normalised first)': 'q（先单位化）',
  'twist axis d (any non-zero length)': '扭转轴 d（任意非零长度）',
  'q = (½, ½, −½, ½) is a turn by 90° about z followed by 90° about x; with d = z the split finds those two again.':
    'q = (½, ½, −½, ½) 是先绕 z 转 90°、再绕 x 转 90°；取 d = z 时分解会重新找出这两步。',
  'The split': '分解结果',
  'twist = (w, (v · d) d) / ‖(w, v · d)‖': 'twist = (w, (v · d) d) / ‖(w, v · d)‖',
  'twist angle about d': '绕 d 的扭转角',
  'swing = q twist*': 'swing = q twist*',
  'swing angle': '摆动角',
  'swing as a rotation': '摆动作为旋转',
  'check: swing · twist': '验算：swing · twist',
  'The twist keeps the part of q that turns about d: the component of v along d. What is left, q twist*, turns about an axis perpendicular to d: it moves d to q d without spinning about it.':
    '扭转保留 q 中绕 d 转动的部分：v 沿 d 的分量。剩下的 q twist* 绕一根垂直于 d 的轴转动：它把 d 移到 q d，而不绕 d 自旋。',
  'The swing is a half turn: q has no part that turns about d (w = 0 and v · d = 0), so every twist fits and the split is not unique. RotLab returns the identity as the twist and q as the swing.':
    '摆动是半圈旋转：q 没有绕 d 转动的部分（w = 0 且 v · d = 0），所以任何扭转都符合，分解不唯一。RotLab 返回单位旋转作为扭转、q 作为摆动。',
  'The swing is within 1e-7 rad of a half turn: the twist is still determined, but by numbers as small as the distance to the singularity, so it changes fast as q changes.':
    '摆动与半圈旋转相差不到 1e-7 rad：扭转仍然确定，但由与奇异点距离同样小的数决定，所以 q 稍有变化它就变化很快。',
  'q turns about d only: the swing is the identity.': 'q 只绕 d 转动：摆动为单位旋转。',
  'q has no twist about d: it is all swing.': 'q 没有绕 d 的扭转：它完全是摆动。',
  'The axis and where q takes it': '轴以及 q 把它带到哪里',
  'd (grey) and q d (purple): the swing alone takes d there (purple arc). A vector e perpendicular to d, turned by the swing alone (dashed red) and by all of q (solid red): the red arc between them, about q d, is the twist.':
    'd（灰）和 q d（紫）：仅靠摆动就把 d 带到那里（紫色圆弧）。垂直于 d 的向量 e，仅被摆动转动（红色虚线）和被整个 q 转动（红色实线）：两者之间绕 q d 的红色圆弧就是扭转。',
});
