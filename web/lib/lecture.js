// What the lecture widgets (vectors, matrixcheck, rotvecinterp, explog,
// angvel, swingtwist) share: reading their settings from opts.state with
// the preset as fallback, the unit toggle, quaternions in the host's order,
// matrices as 3 × 3 blocks, and a small SVG sketch of 3D vectors.
// Nothing here computes a rotation: numbers come from the core, and the
// sketch only projects them onto the page.
import { RAD_TO_DEG, componentRow, field, fmt, h, readFields, uniqueId } from './dom.js';
import { registerZh } from './i18n.js';
import { readQuat } from './toolstate.js';
import { WXYZ, XYZ, readSettings, splitList } from './settings.js';

registerZh({
  Degrees: '角度制',
  'write a vector as three numbers x,y,z': '向量写成三个数 x,y,z',
  'write a matrix as three rows of three numbers: r;r;r': '矩阵写成三行、每行三个数：r;r;r',
  'the identity (no axis)': '单位旋转（没有转轴）',
  '{angle} about {axis}': '绕 {axis} 转 {angle}',
});

// The settings a widget starts from (lib/settings.js readSettings), and
// notify(): opts.onState(), after every change the person makes.
export function setup(opts = {}) {
  const notify = () => {
    if (typeof opts.onState === 'function') opts.onState();
  };
  return { ...readSettings(opts), notify };
}

// A number for a setting or a field: 12 significant digits, no trailing zeros.
export const num = (x) => String(Number(x.toPrecision(12)));

// A vector setting → its three entries as texts, each read by parse (which
// throws the core's message).
export function vectorSetting(t, parse) {
  return (text) => {
    const parts = splitList(text, 3, t('write a vector as three numbers x,y,z'));
    parts.forEach((p) => parse(p));
    return parts;
  };
}

// A rotation setting as four field texts {w, x, y, z}: lib/toolstate.js
// readQuat in the widget's unit and the host's order.
export const quatSetting = (rl, { degrees, order }) => (text) => readQuat(text, rl, order, degrees);

// Quaternion field texts {w, x, y, z} as a setting that does not depend on
// the quaternion order (the host may remount with another): the rotation
// vector, in the unit shown.
export function rotvecText(rl, texts, degrees) {
  const r = rl.rotvecFromQuat(Object.fromEntries(WXYZ.map((c) => [c, rl.parseNumber(texts[c])])));
  return `rotvec:${r.map((x) => num(degrees ? x * RAD_TO_DEG : x)).join(',')}`;
}

// Three component fields; labelOf(c) is the accessible name of component c.
export function vectorFields(labelOf, values) {
  return XYZ.map((c, i) => field(labelOf(c), { value: values[i] }));
}

// Four quaternion fields keyed by component; values {w, x, y, z} as texts.
export function quatFields(labelOf, values) {
  return Object.fromEntries(WXYZ.map((c) => [c, field(labelOf(c), { value: values[c] })]));
}

// The row of quaternion fields in the host's order.
export const quatRow = (fields, comps) => componentRow(comps.map((c) => fields[c]), comps);

// A quaternion as text in the host's order.
export const quatText = (q, comps, digits = 4) => `(${comps.map((c) => fmt(q[c], digits)).join(', ')})`;

// Angles for display, in the widget's unit.
export function angleText(r, degrees) {
  return degrees ? `${fmt(r * RAD_TO_DEG, 4)}°` : `${fmt(r, 6)} rad`;
}
export function angleVecText(v, degrees) {
  const k = degrees ? RAD_TO_DEG : 1;
  return `(${v.map((x) => fmt(x * k, degrees ? 4 : 6)).join(', ')})${degrees ? '°' : ' rad'}`;
}

// The unit toggle: a checkbox "Degrees" with a name unique on the page.
export function unitToggle(t, ariaLabel, degrees) {
  const input = h('input', { type: 'checkbox', checked: degrees, 'aria-label': ariaLabel });
  return { input, el: h('label', {}, input, ' ', t('Degrees')) };
}

// Toggling the unit: state.degrees follows, the last result is shown again.
export function redrawOnToggle(toggle, state, render, notify) {
  toggle.input.addEventListener('change', () => {
    state.degrees = toggle.input.checked;
    if (state.last) render();
    notify();
  });
}

// Toggling the unit of angle fields: each set of fields that reads keeps
// its angles, written again in the new unit (state.degrees follows).
export function retypeOnToggle(rl, t, toggle, state, fieldSets) {
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const typed = fieldSets.map((fs) => readFields(fs, (x) => rl.parseAngle(x, unit()), t));
  state.degrees = toggle.input.checked;
  fieldSets.forEach((fs, i) => {
    if (typed[i]) fs.forEach((f, j) => (f.value = num(state.degrees ? typed[i][j] * RAD_TO_DEG : typed[i][j])));
  });
}

// Every edit of a field: update, then tell the host.
export function onEdit(fields, update, notify) {
  for (const f of fields)
    f.input.addEventListener('input', () => {
      update();
      notify();
    });
}

// The layout every lecture widget shares: its controls above, its cards.
export const lectureWidget = (name, controls, cards) => h('div', { class: `widget tool tool-${name}` }, h('div', { class: 'controls' }, controls), h('div', { class: 'cards' }, cards));
export const card = (title, ...children) => h('section', { class: 'card' }, h('h3', { text: title }), ...children);
export const note = (text) => h('p', { class: 'note', text });
export const groupLabel = (text) => h('p', { class: 'group-label', text });
export const results = (...pairs) => h('dl', { class: 'results' }, ...pairs);
// Empty <code> outputs by name.
export const outputs = (...keys) => Object.fromEntries(keys.map((k) => [k, h('code')]));

// A 3 × 3 matrix as a block of numbers, row by row (css/tools.css .mat).
export function matBlock(m, digits = 4) {
  return h('div', { class: 'mat' }, m.flat().map((x) => h('code', { text: fmt(x, digits) })));
}

// A term and its value in a results list.
export const pair = (term, value) => h('div', { class: 'pair' }, h('dt', {}, term), h('dd', {}, value));

// A rotation as "θ about axis" (or the identity).
export function rotationText(t, rl, q, degrees) {
  const aa = rl.axisAngleFromQuat(q);
  const codes = rl.analyze({ quat: q }).warnings.map((w) => w.code);
  if (codes.includes('AXIS_UNDEFINED')) return t('the identity (no axis)');
  return t('{angle} about {axis}', { angle: angleText(aa.angle, degrees), axis: `(${aa.axis.map((x) => fmt(x, 4)).join(', ')})` });
}

// ---- A sketch of 3D vectors in SVG ----
// An orthographic view, turned by dragging (or by the arrow keys): the view
// rotation is the core's (rl.quatFromEuler, rl.rotateVector); the page
// drops the depth and scales. It starts with x to the right, y up and z
// towards the viewer, seen a little from the right and from above.
const SVG = 'http://www.w3.org/2000/svg';
const R = 110; // the drawing's radius in SVG units
const DEG = Math.PI / 180;
const START_VIEW = { tilt: 20, turn: -35 }; // degrees
const VIEWBOX = `${-R - 52} ${-R - 20} ${2 * R + 104} ${2 * R + 96}`;

registerZh({ 'Drag the drawing, or use the arrow keys on it, to turn the view.': '拖动图形（或在图上用方向键）可以转动视角。' });

export function svg(tag, attrs = {}, text) {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) el.setAttribute(k, String(v));
  if (text !== undefined) el.textContent = text;
  return el;
}

// sketch(rl, t, title, kinds) → {el, draw(items, options)} where items are
//   {kind: 'arrow', to, from?, cls, label?}   a vector drawn from `from` (default 0)
//   {kind: 'line', from, to, cls}             a plain segment
//   {kind: 'path', points, cls}               a polyline through 3D points
//   {kind: 'dot', at, cls, label?, below?}    a marked point (below: its label
//                                             under the whole drawing)
// any of them {dashed: true}; cls is one of the sketch's colour classes
// (css/lecture.css .c-a … .c-i), kinds those that draw arrows. options:
// {extent} the smallest radius the scale fits, {axes: false} no axes.
export function sketch(rl, t, title, kinds = ['a', 'b', 'c', 'd', 'e', 'f']) {
  const titleId = uniqueId('sk-title');
  const el = svg('svg', { viewBox: VIEWBOX, class: 'sketch', role: 'img', 'aria-labelledby': titleId, tabindex: '0' });
  const wrap = h('div', { class: 'sketch-wrap' }, el, h('p', { class: 'note sketch-hint', text: t('Drag the drawing, or use the arrow keys on it, to turn the view.') }));
  const markers = Object.fromEntries(kinds.map((k) => [k, uniqueId('sk-arrow')]));
  const view = { ...START_VIEW };
  let shown = null; // [items, options] last drawn

  const defs = () => {
    const d = svg('defs');
    for (const k of kinds) {
      const m = svg('marker', { id: markers[k], viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 5, markerHeight: 5, orient: 'auto-start-reverse' });
      m.append(svg('path', { d: 'M0,0 L10,5 L0,10 z', class: `head c-${k}` }));
      d.append(m);
    }
    return d;
  };

  function render() {
    const [items, { extent, axes: withAxes = true } = {}] = shown;
    const q = rl.quatFromEuler('XYZ', [view.tilt * DEG, view.turn * DEG, 0]);
    // One scale for every view: the farthest point from the origin sits at R.
    let far = extent || 0;
    for (const it of items) for (const p of [it.to, it.from, it.at, ...(it.points || [])]) if (p) far = Math.max(far, Math.hypot(...p));
    const s = far > 0 && Number.isFinite(far) ? R / far : 1;
    let lowest = -R; // the lowest point drawn, for the labels under the drawing
    const at = (p) => {
      const v = rl.rotateVector(q, p);
      lowest = Math.max(lowest, -v[1] * s);
      return [v[0] * s, -v[1] * s];
    };
    // Faint axes through the origin, and a small labelled triad in the
    // corner (labels at the axes' ends would collide with vectors along them).
    const axes = withAxes
      ? [0, 1, 2].map((i) => {
          const e = [0, 0, 0];
          e[i] = far > 0 ? far * 1.1 : 1;
          const [x, y] = at(e);
          return svg('line', { x1: 0, y1: 0, x2: x, y2: y, class: 'axis' });
        })
      : [];
    const parts = [];
    const below = []; // labels under the whole drawing, at their point's x
    for (const it of items) {
      const cls = `c-${it.cls}`;
      const dashed = it.dashed ? ' dashed' : '';
      if (it.kind === 'arrow' || it.kind === 'line') {
        const [x1, y1] = at(it.from || [0, 0, 0]);
        const [x2, y2] = at(it.to);
        if (Math.hypot(x2 - x1, y2 - y1) < 0.5) continue; // a zero (or end-on) vector draws nothing
        const arrow = it.kind === 'arrow';
        parts.push(svg('line', { x1, y1, x2, y2, class: `${arrow ? 'vec' : 'seg'} ${cls}${dashed}`, 'marker-end': arrow ? `url(#${markers[it.cls]})` : null }));
        if (it.label) parts.push(label(it.label, [x2, y2], cls));
      } else if (it.kind === 'path') {
        parts.push(svg('polyline', { points: it.points.map((p) => at(p).join(',')).join(' '), class: `path ${cls}${dashed}` }));
      } else if (it.kind === 'dot') {
        const [x, y] = at(it.at);
        parts.push(svg('circle', { cx: x, cy: y, r: it.r || 4, class: `dot ${cls}` }));
        if (it.label && it.below) below.push([it.label, x, cls]);
        else if (it.label) parts.push(label(it.label, [x, y], cls));
      }
    }
    for (const [text, x, cls] of below) parts.push(svg('text', { x, y: Math.min(lowest, R) + 22, class: `label ${cls}`, 'text-anchor': 'middle' }, text));
    const ox = -R - 24;
    const oy = R + 52;
    const triad = ['x', 'y', 'z'].map((c, i) => {
      const e = [0, 0, 0];
      e[i] = 1;
      const v = rl.rotateVector(q, e);
      const [x, y] = [v[0] * 18, -v[1] * 18];
      return [
        svg('line', { x1: ox, y1: oy, x2: ox + x, y2: oy + y, class: 'triad' }),
        svg('text', { x: ox + x * 1.45, y: oy + y * 1.45 + 4, class: 'axis-label', 'text-anchor': 'middle' }, c),
      ];
    });
    el.replaceChildren(svg('title', { id: titleId }, title), defs(), ...axes, ...triad.flat(), ...parts);
  }

  function draw(items, options) {
    shown = [items, options];
    render();
  }

  // A label just beyond the point, on the side away from the centre.
  function label(text, [x, y], cls) {
    const d = Math.hypot(x, y) || 1;
    const lx = x + (10 * x) / d;
    const ly = y + (10 * y) / d + 4;
    return svg('text', { x: lx, y: ly, class: `label ${cls}`, 'text-anchor': x < -2 ? 'end' : x > 2 ? 'start' : 'middle' }, text);
  }

  // Turning the view: half a degree per pixel dragged, 5° per arrow key.
  const turnBy = (dTurn, dTilt) => {
    view.turn = (view.turn + dTurn) % 360;
    view.tilt = Math.max(-85, Math.min(85, view.tilt + dTilt));
    if (shown) render();
  };
  let drag = null;
  el.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    el.setPointerCapture(e.pointerId);
  });
  el.addEventListener('pointermove', (e) => {
    if (!drag) return;
    turnBy((e.clientX - drag.x) / 2, (e.clientY - drag.y) / 2);
    drag = { x: e.clientX, y: e.clientY };
  });
  const stop = () => {
    drag = null;
  };
  el.addEventListener('pointerup', stop);
  el.addEventListener('pointercancel', stop);
  el.addEventListener('keydown', (e) => {
    const step = { ArrowLeft: [-5, 0], ArrowRight: [5, 0], ArrowUp: [0, -5], ArrowDown: [0, 5] }[e.key];
    if (!step) return;
    e.preventDefault();
    turnBy(...step);
  });

  return { el: wrap, draw, title };
}

// The card of a sketch: its title, the drawing and the notes under it.
export const sketchCard = (drawing, ...notes) => card(drawing.title, drawing.el, ...notes.map(note));
