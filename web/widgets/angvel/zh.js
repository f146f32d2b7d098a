// The Chinese of the angular-velocity widget (lib/i18n.js registerZh): every
// string its view and model pass to t(), and its registry title and blurb.
import { registerZh } from '../../lib/i18n.js';

registerZh({
  'Angular velocity from two orientations': '由两个朝向求角速度',
  'The constant angular velocity that turns q0 into q1 in a time step dt, in world axes and in the object’s own axes.':
    '在时间步长 dt 内把 q0 转到 q1 的恒定角速度，分别用世界坐标轴和物体自身的坐标轴表示。',
  'Angular velocity q0 {c}': '角速度 q0 {c}',
  'Angular velocity q1 {c}': '角速度 q1 {c}',
  'Angular velocity dt': '角速度 dt',
  'Angular velocity angles in deg': '角速度 角度用角度制',
  'Two orientations and a time step': '两个朝向与一个时间步长',
  'q0 (at time 0)': 'q0（时刻 0）',
  'q1 (at time dt)': 'q1（时刻 dt）',
  'dt (seconds)': 'dt（秒）',
  'Quaternions need not be unit: they are normalised. Fields take expressions: sqrt(1/2), cos(pi/8).':
    '四元数不必是单位四元数：会先单位化。输入框接受表达式：sqrt(1/2)、cos(pi/8)。',
  'In world axes': '世界坐标系下',
  'In the object’s axes': '物体坐标系下',
  'Δq = q1 q0* (the turn, in world axes)': 'Δq = q1 q0*（这次转动，世界坐标轴）',
  'ω = 2 log(q1 q0*) / dt': 'ω = 2 log(q1 q0*) / dt',
  'Δq = q0* q1 (the turn, in the object’s axes)': 'Δq = q0* q1（这次转动，物体坐标轴）',
  'ω_b = 2 log(q0* q1) / dt': 'ω_b = 2 log(q0* q1) / dt',
  'check: R0ᵀ ω': '验算：R0ᵀ ω',
  'angle turned θ': '转过的角度 θ',
  'speed ‖ω‖ = θ / dt': '角速率 ‖ω‖ = θ / dt',
  'The same turn, two descriptions: ω is the axis in fixed world axes, ω_b the same axis seen from the object at q0, so ω_b = R0ᵀ ω. They are equal only when R0 leaves ω where it is.':
    '同一次转动，两种描述：ω 是固定世界坐标轴中的转轴，ω_b 是在 q0 处从物体看到的同一个转轴，所以 ω_b = R0ᵀ ω。只有当 R0 不改变 ω 时两者才相等。',
  'q0 · q1 < 0: q1 lies on the far side of the 4D sphere. −q1 is the same orientation, and the shorter arc goes to it, so ω is the smaller turn.':
    'q0 · q1 < 0：q1 在四维球面的另一侧。−q1 是同一个朝向，较短的弧通向它，所以 ω 对应较小的转动。',
  'θ = 180°: both ways round are equally short, so the direction of ω is decided by rounding; a smaller dt (more frames) avoids it.':
    'θ = 180°：两个方向一样短，所以 ω 的方向由舍入决定；更小的 dt（更多帧）可以避免。',
  'q0 and q1 are the same orientation: ω = 0.': 'q0 和 q1 是同一个朝向：ω = 0。',
  'The frames and ω': '坐标架与 ω',
  'The object’s axes at q0 (left) and at q1 (right): x red, y green, z blue; between them ω in world axes (purple), the axis the object turns about.':
    '物体在 q0（左）和 q1（右）时的坐标轴：x 红、y 绿、z 蓝；中间是世界坐标系下的 ω（紫色），即物体绕着转动的轴。',
  'dt must be a positive number of seconds': 'dt 必须是正的秒数',
});
