// A sketch of 3D vectors in SVG: an orthographic view, turned by dragging
// (or by the arrow keys). The view rotation is the core's (rl.quatFromEuler,
// rl.rotateVector); the page drops the depth and scales. It starts with x to
// the right, y up and z towards the viewer, seen a little from the right and
// from above. Nothing here computes a rotation: the numbers come from the
// core, and the sketch only projects them onto the page.
import { h, uniqueId } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { card, note } from './cards.js';

const SVG = 'http://www.w3.org/2000/svg';
const R = 110; // the drawing's radius in SVG units
const DEG = Math.PI / 180;
const START_VIEW = { tilt: 20, turn: -35 }; // degrees
const VIEWBOX = `${-R - 52} ${-R - 20} ${2 * R + 104} ${2 * R + 96}`;

registerZh({ 'Drag the drawing, or use the arrow keys on it, to turn the view.': '拖动图形（或在图上用方向键）可以转动视角。' });

// An SVG element with attributes (null and undefined left out) and text.
export function svg(tag, attrs = {}, text) {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) el.setAttribute(k, String(v));
  if (text !== undefined) el.textContent = text;
  return el;
}

// sketch(rl, t, title, kinds) → {el, draw(items, options), title} where items are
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
  const hint = h('p', { class: 'note sketch-hint', text: t('Drag the drawing, or use the arrow keys on it, to turn the view.') });
  const markers = Object.fromEntries(kinds.map((k) => [k, uniqueId('sk-arrow')]));
  const view = { ...START_VIEW };
  let shown = null; // [items, options] last drawn
  const render = () => {
    const [items, options = {}] = shown;
    const q = rl.quatFromEuler('XYZ', [view.tilt * DEG, view.turn * DEG, 0]);
    const project = projection(rl, q, items, options.extent);
    const axes = options.axes === false ? [] : axisLines(project);
    el.replaceChildren(
      svg('title', { id: titleId }, title),
      arrowHeads(kinds, markers),
      ...axes,
      ...triad(rl, q),
      ...itemNodes(items, project, markers),
    );
  };
  turnable(el, view, () => shown && render());
  const draw = (items, options) => {
    shown = [items, options];
    render();
  };
  return { el: h('div', { class: 'sketch-wrap' }, el, hint), draw, title };
}

// The card of a sketch: its title, the drawing and the notes under it.
export const sketchCard = (drawing, ...notes) => card(drawing.title, drawing.el, ...notes.map(note));

// The page position of 3D points in the view q, at one scale for every
// view: the farthest point from the origin sits at R. lowest() is the
// lowest y drawn so far, for the labels under the drawing.
function projection(rl, q, items, extent) {
  let far = extent || 0;
  for (const it of items) for (const p of [it.to, it.from, it.at, ...(it.points || [])]) if (p) far = Math.max(far, Math.hypot(...p));
  const s = far > 0 && Number.isFinite(far) ? R / far : 1;
  let lowest = -R;
  const at = (p) => {
    const v = rl.rotateVector(q, p);
    lowest = Math.max(lowest, -v[1] * s);
    return [v[0] * s, -v[1] * s];
  };
  return { at, far, lowest: () => lowest };
}

function arrowHeads(kinds, markers) {
  const d = svg('defs');
  for (const k of kinds) {
    const m = svg('marker', {
      id: markers[k],
      viewBox: '0 0 10 10',
      refX: 9,
      refY: 5,
      markerWidth: 5,
      markerHeight: 5,
      orient: 'auto-start-reverse',
    });
    m.append(svg('path', { d: 'M0,0 L10,5 L0,10 z', class: `head c-${k}` }));
    d.append(m);
  }
  return d;
}

// Faint axes through the origin (their labels are in the corner's triad:
// at the axes' ends they would collide with vectors along them).
function axisLines({ at, far }) {
  return [0, 1, 2].map((i) => {
    const e = [0, 0, 0];
    e[i] = far > 0 ? far * 1.1 : 1;
    const [x, y] = at(e);
    return svg('line', { x1: 0, y1: 0, x2: x, y2: y, class: 'axis' });
  });
}

// A small labelled triad x, y, z in the lower left corner.
function triad(rl, q) {
  const ox = -R - 24;
  const oy = R + 52;
  return ['x', 'y', 'z'].flatMap((c, i) => {
    const e = [0, 0, 0];
    e[i] = 1;
    const v = rl.rotateVector(q, e);
    const [x, y] = [v[0] * 18, -v[1] * 18];
    return [
      svg('line', { x1: ox, y1: oy, x2: ox + x, y2: oy + y, class: 'triad' }),
      svg('text', { x: ox + x * 1.45, y: oy + y * 1.45 + 4, class: 'axis-label', 'text-anchor': 'middle' }, c),
    ];
  });
}

// The items' SVG nodes, then the labels that go under the whole drawing.
function itemNodes(items, project, markers) {
  const parts = [];
  const below = [];
  for (const it of items) {
    const cls = `c-${it.cls}`;
    const dashed = it.dashed ? ' dashed' : '';
    if (it.kind === 'arrow' || it.kind === 'line') parts.push(...segment(it, project.at, cls, dashed, markers));
    else if (it.kind === 'path')
      parts.push(svg('polyline', { points: it.points.map((p) => project.at(p).join(',')).join(' '), class: `path ${cls}${dashed}` }));
    else if (it.kind === 'dot') {
      const [x, y] = project.at(it.at);
      parts.push(svg('circle', { cx: x, cy: y, r: it.r || 4, class: `dot ${cls}` }));
      if (it.label && it.below) below.push([it.label, x, cls]);
      else if (it.label) parts.push(label(it.label, [x, y], cls));
    }
  }
  const y = Math.min(project.lowest(), R) + 22;
  return [...parts, ...below.map(([text, x, cls]) => svg('text', { x, y, class: `label ${cls}`, 'text-anchor': 'middle' }, text))];
}

// An arrow or a plain segment; a zero (or end-on) vector draws nothing.
function segment(it, at, cls, dashed, markers) {
  const [x1, y1] = at(it.from || [0, 0, 0]);
  const [x2, y2] = at(it.to);
  if (Math.hypot(x2 - x1, y2 - y1) < 0.5) return [];
  const arrow = it.kind === 'arrow';
  const line = svg('line', {
    x1,
    y1,
    x2,
    y2,
    class: `${arrow ? 'vec' : 'seg'} ${cls}${dashed}`,
    'marker-end': arrow ? `url(#${markers[it.cls]})` : null,
  });
  return it.label ? [line, label(it.label, [x2, y2], cls)] : [line];
}

// A label just beyond the point, on the side away from the centre.
function label(text, [x, y], cls) {
  const d = Math.hypot(x, y) || 1;
  const lx = x + (10 * x) / d;
  const ly = y + (10 * y) / d + 4;
  return svg('text', { x: lx, y: ly, class: `label ${cls}`, 'text-anchor': x < -2 ? 'end' : x > 2 ? 'start' : 'middle' }, text);
}

// Turning the view: half a degree per pixel dragged, 5° per arrow key.
function turnable(el, view, onTurn) {
  const turnBy = (dTurn, dTilt) => {
    view.turn = (view.turn + dTurn) % 360;
    view.tilt = Math.max(-85, Math.min(85, view.tilt + dTilt));
    onTurn();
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
  const stop = () => (drag = null);
  el.addEventListener('pointerup', stop);
  el.addEventListener('pointercancel', stop);
  el.addEventListener('keydown', (e) => {
    const step = { ArrowLeft: [-5, 0], ArrowRight: [5, 0], ArrowUp: [0, -5], ArrowDown: [0, 5] }[e.key];
    if (!step) return;
    e.preventDefault();
    turnBy(...step);
  });
}
