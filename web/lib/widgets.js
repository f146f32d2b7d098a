// Every widget of the playground: the page (main.js) mounts them all, in
// the lecture's order (lib/toc.js), the embed page (embed.js) and
// <rotlab-widget> one of them.
//
// The widget contract (every widget follows it):
//   entry: { name, mount, title, blurb, keys: [...], aliases?: [...] }
//     keys: the settings the widget reads from its state (below); a host
//     reports any other key as ignored. Widgets that follow the page's one
//     rotation (show(analysis)) also take the converter's keys: euler, quat,
//     matrix, rotvec, axis, angle, deg, rad, order (lib/permalink.js).
//     title/blurb are English; hosts translate them with the widget module's
//     registerZh entries (lib/i18n.js).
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
import { mountConverter } from '../widgets/converter.js';
import { mountViewer } from '../widgets/viewer.js';
import { mountGimbal } from '../widgets/gimbal.js';
import { mountInterpolation } from '../widgets/interpolation.js';
import { mountBetween } from '../widgets/between/index.js';
import { mountRodrigues } from '../widgets/rodrigues/index.js';
import { mountQuatCalc } from '../widgets/quatcalc.js';
import { mountTransform } from '../widgets/transform.js';
import { mountCode } from '../widgets/code.js';
import { mountBvh } from '../widgets/bvh.js';
import { mountVectors } from '../widgets/vectors/index.js';
import { mountMatrixCheck } from '../widgets/matrixcheck/index.js';
import { mountRotvecInterp } from '../widgets/rotvecinterp/index.js';
import { mountExpLog } from '../widgets/explog/index.js';
import { mountAngVel } from '../widgets/angvel/index.js';
import { mountSwingTwist } from '../widgets/swingtwist/index.js';

export const WIDGETS = [
  { name: 'converter', mount: mountConverter, title: 'Converter', blurb: 'Edit any form; the others follow. Fields take expressions: pi/2, 90°, sqrt(2)/2, 45 deg.', keys: ['euler', 'quat', 'matrix', 'rotvec', 'axis', 'angle', 'deg', 'rad'] },
  { name: 'code', mount: mountCode, title: 'Copy as code', blurb: 'The current rotation as scipy, three.js, GLM and Eigen code. Every snippet is run by RotLab’s tests and gives this rotation to 1e-12.', keys: ['seq', 'unit'] },
  { name: 'bvh', mount: mountBvh, title: 'BVH channels', blurb: 'Paste a joint’s CHANNELS line and one frame’s values for it: the joint’s rotation, built in the channel order given.', keys: ['channels', 'values'] },
  { name: 'view3d', mount: mountViewer, title: '3D view', blurb: 'Drag to orbit. The object turns by the rotation; the arrow is its axis and the arc its angle.', keys: [] },
  { name: 'gimbal', mount: mountGimbal, title: 'Gimbal', blurb: 'Three nested rings for the current Euler sequence. When two line up, one degree of freedom is lost: gimbal lock.', keys: ['euler', 'deg', 'rad'] },
  { name: 'interpolation', mount: mountInterpolation, title: 'Interpolation', blurb: 'Every method from the same start to the same end, in sync.', keys: ['from', 'to', 't', 'arc', 'seq', 'example'], aliases: ['slerp'] },
  { name: 'between', mount: mountBetween, title: 'Rotation between two vectors', blurb: 'The minimal rotation that takes direction a to direction b, and what happens when they are parallel or opposite.', keys: ['a', 'b', 'rad'] },
  { name: 'rodrigues', mount: mountRodrigues, title: "Rodrigues' formula, step by step", blurb: 'v splits into a part along the axis, which stays, and a part perpendicular to it, which turns by θ; the quaternion q v q* checks the result.', keys: ['axis', 'angle', 'v', 'rad'] },
  { name: 'quatcalc', mount: mountQuatCalc, title: 'Quaternion calculator', blurb: 'q1 q2 next to q2 q1, conjugate, inverse and norm, and what a product means as rotations: q2 q1 is q1 first, then q2.', keys: ['q1', 'q2', 'v', 'rad'] },
  { name: 'transform', mount: mountTransform, title: 'Object ↔ world coordinates', blurb: 'An object placed by a rotation R and a translation t, and one point written in both frames: type either one.', keys: ['rotation', 'translation', 'point', 'world'] },
  { name: 'vectors', mount: mountVectors, title: 'Vectors: dot, cross, angle, projection', blurb: 'Two vectors a and b: their dot and cross products, the angle between them, and a split into the part along b and the part perpendicular to it.', keys: ['a', 'b', 'rad'] },
  { name: 'matrixcheck', mount: mountMatrixCheck, title: 'Rotation matrix check', blurb: 'Type any 3 × 3 matrix: is it orthogonal, is its determinant +1, which rotation is nearest, and what axis does R − Rᵀ give?', keys: ['matrix', 'rad'] },
  { name: 'rotvecinterp', mount: mountRotvecInterp, title: 'Interpolating rotation vectors', blurb: 'Two ways from r0 to r1: interpolate the three components, or interpolate the offset rotation from R0 to R1. Near 180° they part ways.', keys: ['from', 'to', 't', 'rad'] },
  { name: 'explog', mount: mountExpLog, title: 'Exp and log maps', blurb: 'From a rotation vector r to the rotation matrix exp([r]×) and the quaternion exp(r/2), and back by log; at 180° the log has two answers.', keys: ['r', 'rad'] },
  { name: 'angvel', mount: mountAngVel, title: 'Angular velocity from two orientations', blurb: 'The constant angular velocity that turns q0 into q1 in a time step dt, in world axes and in the object’s own axes.', keys: ['from', 'to', 'dt', 'rad'] },
  { name: 'swingtwist', mount: mountSwingTwist, title: 'Swing–twist decomposition', blurb: 'Split a rotation into a twist about an axis and a swing that moves the axis: q = swing · twist.', keys: ['q', 'axis', 'rad'] },
];
