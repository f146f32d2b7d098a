'use strict';
// For state-roundtrip.test.js: one non-default value per widget of
// web/lib/widgets.js, where the widget shows it, and what it shows.
//   key/value: the state key and its text (as a link or an attribute has it);
//   pageKey: the key in the full page's link when it is not "<name>.<key>"
//     (view3d and gimbal follow the page's rotation: the converter's keys);
//   sel: the widget's root element;
//   fields: [accessible name (English), value shown] that the value sets;
//   extra(shown, where): any other check of what is shown.
const SPECS = [
  // The converter, the 3D view and the gimbal share the page's rotation: one value for the three.
  {
    name: 'converter',
    key: 'euler',
    value: 'XYZ:0,90,0',
    pageKey: 'euler',
    sel: '.widget.converter',
    fields: [
      ['Euler sequence', 'XYZ'],
      ['Euler angle 1', '0'],
      ['Euler angle 2', '90'],
      ['Euler angle 3', '0'],
      ['Axis y', '1'],
      ['Angle', '90'],
    ],
  },
  { name: 'code', key: 'seq', value: 'ZYX', sel: '.widget.code-widget', fields: [['Code Euler sequence', 'ZYX']] },
  { name: 'bvh', key: 'values', value: '0 0 0 10 20 30', sel: '.bvh-widget', fields: [['BVH frame values', '0 0 0 10 20 30']] },
  {
    name: 'view3d',
    key: 'euler',
    value: 'XYZ:0,90,0',
    pageKey: 'euler',
    sel: '.widget.viewer',
    fields: [],
    extra: (shown, where) =>
      expect({ where, caption: shown.caption }).toEqual({ where, caption: expect.stringMatching(/\(0, 1, 0\).*90/) }),
  },
  {
    name: 'gimbal',
    key: 'euler',
    value: 'XYZ:0,90,0',
    pageKey: 'euler',
    sel: '.widget.gimbal',
    fields: [],
    extra: (shown, where) => expect({ where, lock: shown.lock }).toEqual({ where, lock: 'locked' }),
  },
  { name: 'interpolation', aliases: ['slerp'], key: 't', value: '0.25', sel: '.widget.interpolation', fields: [['t', '0.25']] },
  {
    name: 'between',
    key: 'a',
    value: '0,0,1',
    sel: '.tool-between',
    fields: [
      ['Between a x', '0'],
      ['Between a y', '0'],
      ['Between a z', '1'],
    ],
  },
  { name: 'rodrigues', key: 'angle', value: '30', sel: '.tool-rodrigues', fields: [['Rodrigues angle', '30']] },
  {
    name: 'quatcalc',
    key: 'v',
    value: '1,0,0',
    sel: '.tool-quatcalc',
    fields: [
      ['Quaternion v x', '1'],
      ['Quaternion v y', '0'],
      ['Quaternion v z', '0'],
    ],
  },
  // The world point is computed from the object point: (0, 1, 0) turned 90° about z, plus t = (1, 2, 0).
  {
    name: 'transform',
    key: 'point',
    value: '0,1,0',
    sel: '.tool-transform',
    fields: [
      ['Transform point x', '0'],
      ['Transform point y', '1'],
      ['Transform point z', '0'],
      ['Transform world point x', '0'],
      ['Transform world point y', '2'],
      ['Transform world point z', '0'],
    ],
  },
  {
    name: 'vectors',
    key: 'a',
    value: '1,2,3',
    sel: '.tool-vectors',
    fields: [
      ['Vectors a x', '1'],
      ['Vectors a y', '2'],
      ['Vectors a z', '3'],
    ],
  },
  {
    name: 'matrixcheck',
    key: 'matrix',
    value: '2,0,0;0,1,0;0,0,1',
    sel: '.tool-matrixcheck',
    fields: [
      ['Matrix check row 1 column 1', '2'],
      ['Matrix check row 2 column 2', '1'],
    ],
  },
  { name: 'rotvecinterp', key: 't', value: '0.25', sel: '.tool-rotvecinterp', fields: [['Rotvec interpolation t', '0.25']] },
  {
    name: 'explog',
    key: 'r',
    value: '0,90,0',
    sel: '.tool-explog',
    fields: [
      ['Exp-log r x', '0'],
      ['Exp-log r y', '90'],
      ['Exp-log r z', '0'],
    ],
  },
  { name: 'angvel', key: 'dt', value: '2', sel: '.tool-angvel', fields: [['Angular velocity dt', '2']] },
  {
    name: 'swingtwist',
    key: 'axis',
    value: '1,0,0',
    sel: '.tool-swingtwist',
    fields: [
      ['Swing-twist axis x', '1'],
      ['Swing-twist axis y', '0'],
      ['Swing-twist axis z', '0'],
    ],
  },
];

// Runs in the page: the widget `sel` (in the shadow root of `host` when
// given): whether it is there, the values of the fields named `labels`, and
// a signature of what it shows (every field, any lock state, the numbers of
// the 3D view's caption), the same in any language.
function readWidget({ sel, host, labels }) {
  const base = host ? document.querySelector(host) && document.querySelector(host).shadowRoot : document;
  const root = base && base.querySelector(sel);
  if (!root) return { found: false, fields: {}, signature: null };
  const controls = [...root.querySelectorAll('input, select, textarea')];
  const fields = {};
  for (const label of labels) {
    const c = controls.find((e) => e.getAttribute('aria-label') === label);
    fields[label] = c ? c.value : null;
  }
  const caption = root.querySelector('.viewer-caption');
  const lockEl = root.matches('[data-lock]') ? root : root.querySelector('[data-lock]');
  const signature = {
    fields: controls.map((c) => (c.type === 'checkbox' || c.type === 'radio' ? c.checked : c.value)),
    lock: lockEl ? lockEl.dataset.lock : null,
    caption: caption ? caption.textContent.match(/-?\d+(\.\d+)?/g) : null,
  };
  return { found: true, fields, signature, caption: caption ? caption.textContent : null, lock: signature.lock };
}

module.exports = { SPECS, readWidget };
