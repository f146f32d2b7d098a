// The Chinese of the Rodrigues widget (lib/i18n.js registerZh): every
// string its view passes to t().
import { registerZh } from '../../lib/i18n.js';

registerZh({
  "Rodrigues' formula, step by step": '罗德里格斯公式，逐步计算',
  'v splits into a part along the axis, which stays, and a part perpendicular to it, which turns by θ; the quaternion q v q* checks the result.':
    'v 分成沿转轴的部分（保持不变）和垂直于转轴的部分（转过 θ）；用四元数 q v q* 验证结果。',
  'Rodrigues axis {c}': '罗德里格斯 转轴 {c}',
  'Rodrigues angle': '罗德里格斯 转角',
  'Rodrigues v {c}': '罗德里格斯 v {c}',
  'Rodrigues angles in deg': '罗德里格斯：角度制',
  'Axis, angle and vector': '转轴、转角和向量',
  'axis (any non-zero length)': '转轴（任意非零长度）',
  'The part of v along the axis stays; the part perpendicular to it turns by θ in its plane, where k × v is v⊥ turned by 90°.':
    'v 沿转轴的部分保持不变；垂直于转轴的部分在它所在的平面内转过 θ，其中 k × v 就是 v⊥ 转过 90°。',
  'Step by step': '逐步计算',
  'k = axis / ‖axis‖': 'k = 转轴 / ‖转轴‖',
  'check: q v q*, q from axis and θ': '验证：q v q*，q 由转轴和 θ 得到',
  'The plane perpendicular to k': '垂直于 k 的平面',
  'The plane perpendicular to k: v⊥, k × v and the turned part': '垂直于 k 的平面：v⊥、k × v 和转过的部分',
  '⊙ k points at you': '⊙ k 指向你',
  'v⊥ = 0: nothing turns': 'v⊥ = 0：没有要转的部分',
  'v lies along the axis: it has no perpendicular part, so v′ = v for every angle.':
    'v 沿着转轴：它没有垂直部分，所以对任何转角都有 v′ = v。',
  'v⊥ turned': 'v⊥ 转后',
  'Seen from the tip of k: v⊥ {perp} turns by θ = {angle} towards k × v {kxv}. v⊥ turned = v⊥ cos θ + (k × v) sin θ; the dashed lines are its two parts.':
    '从 k 的箭头一端看过去：v⊥ {perp} 朝 k × v {kxv} 转过 θ = {angle}。v⊥ 转后 = v⊥ cos θ + (k × v) sin θ；虚线是它的两个分量。',
  '✓ The same as v′: Rodrigues’ formula and the quaternion q v q* agree.': '✓ 与 v′ 相同：罗德里格斯公式和四元数 q v q* 结果一致。',
  '✗ Not the same as v′.': '✗ 与 v′ 不同。',
});
