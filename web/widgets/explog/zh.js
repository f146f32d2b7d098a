// The Chinese of the exp-log widget (lib/i18n.js registerZh): every
// string its view and model pass to t(), and its registry title and blurb.
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Exp and log maps': '指数映射与对数映射',
  'From a rotation vector r to the rotation matrix exp([r]×) and the quaternion exp(r/2), and back by log; at 180° the log has two answers.':
    '从旋转向量 r 到旋转矩阵 exp([r]×) 和四元数 exp(r/2)，再用 log 回来；在 180° 处 log 有两个解。',
  'Exp-log r {c}': '指数对数 r {c}',
  'Exp-log angles in deg': '指数对数 角度用角度制',
  'A rotation vector r': '旋转向量 r',
  'r = θ u, in the unit of the toggle: its length is the angle, its direction the axis. Try (0, 0, 180) for the half turn and (0, 0, 270) for a vector longer than 180°.':
    'r = θ u，单位随上方开关：长度是转角，方向是转轴。试试 (0, 0, 180) 看半圈旋转，(0, 0, 270) 看长于 180° 的向量。',
  'exp: r → [r]× → R': 'exp：r → [r]× → R',
  '[r]× (radians: exp needs them)': '[r]×（弧度：exp 需要弧度）',
  'R = exp([r]×)': 'R = exp([r]×)',
  'log: R → r': 'log：R → r',
  'log R, as a rotation vector': 'log R，写成旋转向量',
  'as a matrix: [log R]×': '写成矩阵：[log R]×',
  'log R gives r back.': 'log R 还原出 r。',
  'log R is not r: log returns the rotation vector of length at most 180°, and r is longer. Both are the same rotation: they differ by a whole turn, 360°, about the axis.':
    'log R 不等于 r：log 返回长度不超过 180° 的旋转向量，而 r 更长。两者是同一个旋转：它们绕转轴相差整整一圈 360°。',
  'θ = 180°: log is two-valued. r and −r are the same half turn, so log R could return either; RotLab returns {r}, and R alone cannot say which one was typed.':
    'θ = 180°：log 有两个值。r 和 −r 是同一个半圈旋转，所以 log R 返回哪一个都对；RotLab 返回 {r}，单凭 R 无法知道输入的是哪一个。',
  'θ = 0: R = I and log R = 0.': 'θ = 0：R = I，log R = 0。',
  'Quaternions: the half angle': '四元数：半角',
  'v = r / 2 (radians)': 'v = r / 2（弧度）',
  'q = exp(v) = (cos ‖v‖, sin ‖v‖ v/‖v‖)': 'q = exp(v) = (cos ‖v‖, sin ‖v‖ v/‖v‖)',
  '2 log q': '2 log q',
  '−q (the same rotation)': '−q（同一个旋转）',
  '2 log(−q)': '2 log(−q)',
  'q = exp(r/2) turns by θ = ‖r‖: a unit quaternion holds the half angle, q = (cos θ/2, u sin θ/2). q and −q are the same rotation; their logs differ by 180° along the axis, so 2 log q and 2 log(−q) differ by a whole turn.':
    'q = exp(r/2) 转过 θ = ‖r‖：单位四元数存的是半角，q = (cos θ/2, u sin θ/2)。q 和 −q 是同一个旋转；它们的对数沿转轴相差 180°，所以 2 log q 与 2 log(−q) 相差整整一圈。',
  'At 180° q = (0, u) and −q = (0, −u): 2 log q = θ u and 2 log(−q) = −θ u, the two values of the log.':
    '在 180° 处 q = (0, u)，−q = (0, −u)：2 log q = θ u，2 log(−q) = −θ u，正是 log 的两个值。',
});
