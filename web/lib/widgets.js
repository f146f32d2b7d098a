// Every widget of the playground, as names, titles and a load() (the page
// shows them in the lecture's order, lib/toc.js pageOrder), with a
// load() that imports the widget's module only when a host shows it: the
// page (main.js) mounts each when it comes near the viewport, the embed page
// (embed.js) and <rotlab-widget> (component.js) the one they show. So an
// embedded 2D widget never downloads the others, nor three.js (only the
// modules that draw 3D import it: kit/stage.js and its users).
//
// The widget contract (every widget follows it):
//   entry: { name, load, title, blurb, keys: [...], aliases?: [...], height: [wide, narrow] }
//     load()  → Promise of the module's mount function (below); one module
//             path per entry.
//     keys: the settings the widget reads from its state (below); a host
//     reports any other key as ignored. Widgets that follow the page's one
//     rotation (show(analysis)) also take the converter's keys: euler, quat,
//     matrix, rotvec, axis, angle, deg, rad, order (lib/permalink.js).
//     title/blurb are English, their Chinese is registered here (a host
//     shows them before the module is loaded).
//     height: about how tall the widget is (px) in a wide and in a narrow
//     (400 px) window, for the place the page keeps for it until it mounts.
//   mount(root, rl, opts) → { el, destroy(), show?(analysis, typedEuler?), getState?(), ignored? }
//     show's typedEuler: the Euler angles as the person gave them, {seq,
//     angles} or null (lib/typedeuler.js); analysis.euler holds RotLab's.
//   opts.lang   'en' | 'zh': the language of every string the widget shows
//               (const t = translator(opts.lang), lib/i18n.js).
//   opts.order  'wxyz' | 'xyzw': how quaternions are shown and typed.
//               Hosts remount the widgets (mount again with their getState())
//               when the language or the order changes.
//   opts.state  URLSearchParams: the widget's settings, from a link fragment
//               (embed.html#widget=between&a=1,0,0) or from the attributes of
//               <rotlab-widget name="between" a="1,0,0">, same keys, same text.
//               Rotations as values: lib/permalink.js readRotation.
//               Bad values fall back to the preset (the lecture's example)
//               and are named in `ignored` (translated strings).
//   opts.onState()  called whenever getState() would change (the host
//               rewrites the link).
//   opts.converter  on the full page: the converter widget.
//   getState()  [[key, value], ...] of the settings that differ from the
//               preset, as text readRotation/the widget reads back: mounting
//               with them restores what the user sees.

import { registerZh } from './i18n.js';

registerZh({
  Converter: '旋转表示转换',
  'Edit any form; the others follow. Fields take expressions: pi/2, 90°, sqrt(2)/2, 45 deg.':
    '编辑任意一种表示，其余表示随之更新。输入框可以写表达式：pi/2、90°、sqrt(2)/2、45 deg。',
  'Copy as code': '复制为代码',
  'The current rotation as scipy, three.js, GLM and Eigen code. Every snippet is run by RotLab’s tests and gives this rotation to 1e-12.':
    '把当前旋转写成 scipy、three.js、GLM 和 Eigen 代码。每段代码都由 RotLab 的测试实际运行过，得到的旋转与这里相差不超过 1e-12。',
  'BVH channels': 'BVH 通道',
  'Paste a joint’s CHANNELS line and one frame’s values for it: the joint’s rotation, built in the channel order given.':
    '粘贴一个关节的 CHANNELS 行和它在某一帧的数值：按给定的通道顺序构造该关节的旋转。',
  '3D view': '三维视图',
  'Drag to orbit. The object turns by the rotation; the arrow is its axis and the arc its angle.':
    '拖动可绕着观察。物体按这个旋转转动；箭头是旋转轴，圆弧是转角。',
  Gimbal: '万向节',
  'Three nested rings for the current Euler sequence. When two line up, one degree of freedom is lost: gimbal lock.':
    '按当前欧拉角顺序嵌套的三个环。当两个环转到同一平面时，就失去一个自由度：万向节死锁。',
  Interpolation: '插值',
  'Every method from the same start to the same end, in sync.': '每种方法从同一个起点到同一个终点，同步播放。',
  'Rotation between two vectors': '两个向量之间的旋转',
  'The minimal rotation that takes direction a to direction b, and what happens when they are parallel or opposite.':
    '把方向 a 转到方向 b 的最小旋转，以及 a 和 b 平行或相反时会怎样。',
  "Rodrigues' formula, step by step": '罗德里格斯公式，逐步计算',
  'v splits into a part along the axis, which stays, and a part perpendicular to it, which turns by θ; the quaternion q v q* checks the result.':
    'v 分成沿转轴的部分（保持不变）和垂直于转轴的部分（转过 θ）；用四元数 q v q* 验证结果。',
  'Quaternion calculator': '四元数计算器',
  'q1 q2 next to q2 q1, conjugate, inverse and norm, and what a product means as rotations: q2 q1 is q1 first, then q2.':
    'q1 q2 与 q2 q1 并排对比，共轭、逆和模，以及乘积作为旋转的含义：q2 q1 是先 q1、后 q2。',
  'Object ↔ world coordinates': '物体坐标 ↔ 世界坐标',
  'An object placed by a rotation R and a translation t, and one point written in both frames: type either one.':
    '物体由旋转 R 和平移 t 放进世界，同一个点在两个坐标系中的坐标：输入哪一个都可以。',
  'Vectors: dot, cross, angle, projection': '向量：点积、叉积、夹角、投影',
  'Two vectors a and b: their dot and cross products, the angle between them, and a split into the part along b and the part perpendicular to it.':
    '两个向量 a 和 b：它们的点积与叉积、夹角，以及 a 沿 b 的分量与垂直于 b 的分量。',
  'Rotation matrix check': '旋转矩阵检验',
  'Type any 3 × 3 matrix: is it orthogonal, is its determinant +1, which rotation is nearest, and what axis does R − Rᵀ give?':
    '输入任意 3 × 3 矩阵：它是否正交、行列式是否为 +1、最接近的旋转矩阵是哪个，以及 R − Rᵀ 给出的转轴。',
  'Interpolating rotation vectors': '旋转向量的插值',
  'Two ways from r0 to r1: interpolate the three components, or interpolate the offset rotation from R0 to R1. Near 180° they part ways.':
    '从 r0 到 r1 的两种方法：对三个分量插值，或对从 R0 到 R1 的偏移旋转插值。在 180° 附近两者分道扬镳。',
  'Exp and log maps': '指数映射与对数映射',
  'From a rotation vector r to the rotation matrix exp([r]×) and the quaternion exp(r/2), and back by log; at 180° the log has two answers.':
    '从旋转向量 r 到旋转矩阵 exp([r]×) 和四元数 exp(r/2)，再用 log 回来；在 180° 处 log 有两个解。',
  'Angular velocity from two orientations': '由两个朝向求角速度',
  'The constant angular velocity that turns q0 into q1 in a time step dt, in world axes and in the object’s own axes.':
    '在时间步长 dt 内把 q0 转到 q1 的恒定角速度，分别用世界坐标轴和物体自身的坐标轴表示。',
  'Swing–twist decomposition': '摆动–扭转分解',
  'Split a rotation into a twist about an axis and a swing that moves the axis: q = swing · twist.':
    '把一个旋转拆成绕某轴的扭转和移动该轴的摆动：q = swing · twist。',
});

export const WIDGETS = [
  {
    name: 'converter',
    load: () => import('../widgets/converter.js').then((m) => m.mountConverter),
    title: 'Converter',
    blurb: 'Edit any form; the others follow. Fields take expressions: pi/2, 90°, sqrt(2)/2, 45 deg.',
    keys: ['euler', 'quat', 'matrix', 'rotvec', 'axis', 'angle', 'deg', 'rad'],
    height: [580, 1280],
  },
  {
    name: 'code',
    load: () => import('../widgets/code.js').then((m) => m.mountCode),
    title: 'Copy as code',
    blurb:
      'The current rotation as scipy, three.js, GLM and Eigen code. Every snippet is run by RotLab’s tests and gives this rotation to 1e-12.',
    keys: ['seq', 'unit'],
    height: [1380, 1800],
  },
  {
    name: 'bvh',
    load: () => import('../widgets/bvh.js').then((m) => m.mountBvh),
    title: 'BVH channels',
    blurb: 'Paste a joint’s CHANNELS line and one frame’s values for it: the joint’s rotation, built in the channel order given.',
    keys: ['channels', 'values'],
    height: [640, 1190],
  },
  {
    name: 'view3d',
    load: () => import('../widgets/viewer.js').then((m) => m.mountViewer),
    title: '3D view',
    blurb: 'Drag to orbit. The object turns by the rotation; the arrow is its axis and the arc its angle.',
    keys: [],
    height: [540, 370],
  },
  {
    name: 'gimbal',
    load: () => import('../widgets/gimbal.js').then((m) => m.mountGimbal),
    title: 'Gimbal',
    blurb: 'Three nested rings for the current Euler sequence. When two line up, one degree of freedom is lost: gimbal lock.',
    keys: ['euler', 'deg', 'rad'],
    height: [520, 330],
  },
  {
    name: 'interpolation',
    load: () => import('../widgets/interpolation.js').then((m) => m.mountInterpolation),
    title: 'Interpolation',
    blurb: 'Every method from the same start to the same end, in sync.',
    keys: ['from', 'to', 't', 'arc', 'seq', 'example'],
    aliases: ['slerp'],
    height: [1160, 2520],
  },
  {
    name: 'between',
    load: () => import('../widgets/between/index.js').then((m) => m.mountBetween),
    title: 'Rotation between two vectors',
    blurb: 'The minimal rotation that takes direction a to direction b, and what happens when they are parallel or opposite.',
    keys: ['a', 'b', 'rad'],
    height: [420, 980],
  },
  {
    name: 'rodrigues',
    load: () => import('../widgets/rodrigues/index.js').then((m) => m.mountRodrigues),
    title: "Rodrigues' formula, step by step",
    blurb:
      'v splits into a part along the axis, which stays, and a part perpendicular to it, which turns by θ; the quaternion q v q* checks the result.',
    keys: ['axis', 'angle', 'v', 'rad'],
    height: [440, 1160],
  },
  {
    name: 'quatcalc',
    load: () => import('../widgets/quatcalc.js').then((m) => m.mountQuatCalc),
    title: 'Quaternion calculator',
    blurb: 'q1 q2 next to q2 q1, conjugate, inverse and norm, and what a product means as rotations: q2 q1 is q1 first, then q2.',
    keys: ['q1', 'q2', 'v', 'rad'],
    height: [800, 1720],
  },
  {
    name: 'transform',
    load: () => import('../widgets/transform.js').then((m) => m.mountTransform),
    title: 'Object ↔ world coordinates',
    blurb: 'An object placed by a rotation R and a translation t, and one point written in both frames: type either one.',
    keys: ['rotation', 'translation', 'point', 'world'],
    height: [400, 1000],
  },
  {
    name: 'vectors',
    load: () => import('../widgets/vectors/index.js').then((m) => m.mountVectors),
    title: 'Vectors: dot, cross, angle, projection',
    blurb:
      'Two vectors a and b: their dot and cross products, the angle between them, and a split into the part along b and the part perpendicular to it.',
    keys: ['a', 'b', 'rad'],
    height: [940, 1550],
  },
  {
    name: 'matrixcheck',
    load: () => import('../widgets/matrixcheck/index.js').then((m) => m.mountMatrixCheck),
    title: 'Rotation matrix check',
    blurb: 'Type any 3 × 3 matrix: is it orthogonal, is its determinant +1, which rotation is nearest, and what axis does R − Rᵀ give?',
    keys: ['matrix', 'rad'],
    height: [1040, 1600],
  },
  {
    name: 'rotvecinterp',
    load: () => import('../widgets/rotvecinterp/index.js').then((m) => m.mountRotvecInterp),
    title: 'Interpolating rotation vectors',
    blurb:
      'Two ways from r0 to r1: interpolate the three components, or interpolate the offset rotation from R0 to R1. Near 180° they part ways.',
    keys: ['from', 'to', 't', 'rad'],
    height: [940, 1560],
  },
  {
    name: 'explog',
    load: () => import('../widgets/explog/index.js').then((m) => m.mountExpLog),
    title: 'Exp and log maps',
    blurb:
      'From a rotation vector r to the rotation matrix exp([r]×) and the quaternion exp(r/2), and back by log; at 180° the log has two answers.',
    keys: ['r', 'rad'],
    height: [720, 1200],
  },
  {
    name: 'angvel',
    load: () => import('../widgets/angvel/index.js').then((m) => m.mountAngVel),
    title: 'Angular velocity from two orientations',
    blurb: 'The constant angular velocity that turns q0 into q1 in a time step dt, in world axes and in the object’s own axes.',
    keys: ['from', 'to', 'dt', 'rad'],
    height: [640, 1300],
  },
  {
    name: 'swingtwist',
    load: () => import('../widgets/swingtwist/index.js').then((m) => m.mountSwingTwist),
    title: 'Swing–twist decomposition',
    blurb: 'Split a rotation into a twist about an axis and a swing that moves the axis: q = swing · twist.',
    keys: ['q', 'axis', 'rad'],
    height: [590, 1170],
  },
];
