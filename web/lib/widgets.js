// Every widget of the playground, in page order: the page (main.js) mounts
// them all, the embed page (embed.js) one of them.
import { mountConverter } from '../widgets/converter.js';
import { mountViewer } from '../widgets/viewer.js';
import { mountGimbal } from '../widgets/gimbal.js';
import { mountInterpolation } from '../widgets/interpolation.js';
import { mountBetween } from '../widgets/between.js';
import { mountRodrigues } from '../widgets/rodrigues.js';
import { mountQuatCalc } from '../widgets/quatcalc.js';
import { mountTransform } from '../widgets/transform.js';

export const WIDGETS = [
  { name: 'converter', mount: mountConverter, title: 'Converter', blurb: 'Edit any form; the others follow. Fields take expressions: pi/2, 90°, sqrt(2)/2, 45 deg.' },
  { name: 'view3d', mount: mountViewer, title: '3D view', blurb: 'Drag to orbit. The object turns by the rotation; the arrow is its axis and the arc its angle.' },
  { name: 'gimbal', mount: mountGimbal, title: 'Gimbal', blurb: 'Three nested rings for the current Euler sequence. When two line up, one degree of freedom is lost: gimbal lock.' },
  { name: 'interpolation', mount: mountInterpolation, title: 'Interpolation', blurb: 'Every method from the same start to the same end, in sync.' },
  { name: 'between', mount: mountBetween, title: 'Rotation between two vectors' },
  { name: 'rodrigues', mount: mountRodrigues, title: "Rodrigues' formula, step by step" },
  { name: 'quatcalc', mount: mountQuatCalc, title: 'Quaternion calculator' },
  { name: 'transform', mount: mountTransform, title: 'Object ↔ world coordinates' },
];
