// The Chinese of the vectors widget (lib/i18n.js registerZh): every string
// its view passes to t().
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Vectors: dot, cross, angle, projection': '向量：点积、叉积、夹角、投影',
  'Two vectors a and b: their dot and cross products, the angle between them, and a split into the part along b and the part perpendicular to it.':
    '两个向量 a 和 b：它们的点积与叉积、夹角，以及 a 沿 b 的分量与垂直于 b 的分量。',
  'Vectors a {c}': '向量 a {c}',
  'Vectors b {c}': '向量 b {c}',
  'Vectors angles in deg': '向量 角度用角度制',
  'Two vectors': '两个向量',
  'Fields take expressions: sqrt(2), 1/3, cos(30°).': '输入框接受表达式：sqrt(2)、1/3、cos(30°)。',
  'Products and the angle': '乘积与夹角',
  'a · b (dot product)': 'a · b（点积）',
  'a × b (cross product)': 'a × b（叉积）',
  'angle θ = atan2(‖a × b‖, a · b)': '夹角 θ = atan2(‖a × b‖, a · b)',
  'projection of a onto b: (a · b / ‖b‖²) b': 'a 在 b 上的投影：(a · b / ‖b‖²) b',
  'rejection: a − projection (perpendicular to b)': '垂直分量：a − 投影（垂直于 b）',
  'Why atan2 and not arccos': '为什么用 atan2 而不是 arccos',
  'The lecture writes θ = arccos(a · b / (‖a‖ ‖b‖)). Near 0° and 180° the cosine is flat: a rounding error of 1e-16 in the quotient moves arccos by about 1e-8, and rounding can even push the quotient past ±1, where arccos is undefined. atan2 takes the sine part ‖a × b‖ and the cosine part a · b together and keeps full precision at every angle.':
    '课件写作 θ = arccos(a · b / (‖a‖ ‖b‖))。在 0° 和 180° 附近余弦很平：商里 1e-16 的舍入误差会让 arccos 偏移约 1e-8，舍入甚至可能让商超出 ±1，此时 arccos 没有定义。atan2 同时使用正弦部分 ‖a × b‖ 和余弦部分 a · b，在任何角度都保持完整精度。',
  'a × b is perpendicular to both a and b, with length ‖a‖ ‖b‖ sin θ: the area of the parallelogram they span. Two unit vectors need not have a unit cross product: normalise after crossing.':
    'a × b 同时垂直于 a 和 b，长度为 ‖a‖ ‖b‖ sin θ，即它们张成的平行四边形的面积。两个单位向量的叉积不一定是单位向量：先叉乘再单位化。',
  'The vectors in 3D': '三维中的向量',
  'a (red), b (green), a × b (blue), the projection of a onto b (dark) and the rejection (dashed, from the projection to the tip of a); the arc is θ.':
    'a（红）、b（绿）、a × b（蓝）、a 在 b 上的投影（深色）和垂直分量（虚线，从投影指向 a 的端点）；圆弧为 θ。',
  'a and b point the same way: a × b = 0 and θ = 0. The projection of a onto b is a itself and the rejection is zero.':
    'a 和 b 方向相同：a × b = 0，θ = 0。a 在 b 上的投影就是 a 本身，垂直分量为零。',
  'a and b point in opposite directions: a × b = 0 and θ = 180°. The projection of a onto b is a itself and the rejection is zero.':
    'a 和 b 方向相反：a × b = 0，θ = 180°。a 在 b 上的投影就是 a 本身，垂直分量为零。',
  'a and b are perpendicular: a · b = 0, so the projection is zero and the rejection is a itself.':
    'a 和 b 互相垂直：a · b = 0，所以投影为零，垂直分量就是 a 本身。',
  'a = projection + rejection: the part along b and the part perpendicular to b.': 'a = 投影 + 垂直分量：沿 b 的部分与垂直于 b 的部分。',
  'b is the zero vector: it has no direction, so there is nothing to project onto and no angle.':
    'b 是零向量：没有方向，因此无从投影，也没有夹角。',
  'a is the zero vector: its projection and rejection are zero, and the angle is undefined.':
    'a 是零向量：投影和垂直分量都为零，夹角没有定义。',
  'undefined': '未定义',
});
