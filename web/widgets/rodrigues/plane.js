// The Rodrigues widget's diagram: the plane perpendicular to k, seen from
// the tip of k, with v⊥, k × v and v⊥ turned by θ. The points come from the
// model (./model.js planeDrawing, the core's numbers); this only scales
// them onto the page.
import { h, uniqueId } from '../../lib/dom.js';
import { angleNumber, formatVector } from '../../kit/format.js';
import { svg } from '../../kit/sketch.js';

const R = 80; // the radius of the diagram's unit circle, in SVG units
const KINDS = ['perp', 'kxv', 'turned'];

// The empty diagram: {svg, caption, titleId (of the card's heading), markers}.
export function planeDiagram() {
  const titleId = uniqueId('rod-title');
  const el = svg('svg', {
    viewBox: `${-R - 70} ${-R - 30} ${2 * R + 140} ${2 * R + 60}`,
    class: 'plane',
    role: 'img',
    'aria-labelledby': titleId,
  });
  const markers = Object.fromEntries(KINDS.map((k) => [k, uniqueId('rod-arrow')]));
  return { svg: el, caption: h('p', { class: 'note' }), titleId, markers };
}

// A point of the plane's basis (v⊥ right, k × v up) on the page.
const onPage = ([x, y], scale = 1) => [x * R * scale, -y * R * scale];

function heads(markers) {
  const defs = svg('defs');
  for (const [kind, id] of Object.entries(markers)) {
    const marker = svg('marker', {
      id,
      viewBox: '0 0 10 10',
      refX: 9,
      refY: 5,
      markerWidth: 7,
      markerHeight: 7,
      orient: 'auto-start-reverse',
    });
    marker.append(svg('path', { d: 'M0,0 L10,5 L0,10 z', class: `head ${kind}` }));
    defs.append(marker);
  }
  return defs;
}

function arrow(markers, kind, [x, y], label, [lx, ly], anchor = 'start') {
  return [
    svg('line', { x1: 0, y1: 0, x2: x, y2: y, class: `vecline ${kind}`, 'marker-end': `url(#${markers[kind]})` }),
    svg('text', { x: lx, y: ly, class: `label ${kind}`, 'text-anchor': anchor, 'dominant-baseline': 'middle' }, label),
  ];
}

// The circle, the frame and k pointing at the viewer.
function frame(t) {
  return [
    svg('circle', { cx: 0, cy: 0, r: R, class: 'circle' }),
    svg('line', { x1: -R - 10, y1: 0, x2: R + 10, y2: 0, class: 'frame' }),
    svg('line', { x1: 0, y1: -R - 10, x2: 0, y2: R + 10, class: 'frame' }),
    svg('circle', { cx: 0, cy: 0, r: 3, class: 'k-dot' }),
    svg('text', { x: -R - 60, y: R + 20, class: 'label' }, t('⊙ k points at you')),
  ];
}

// The turned part, its two components (dashed), the arc θ, and the arrows.
function turning(markers, { end: endPoint, arc, mid: midPoint }, t) {
  const end = onPage(endPoint);
  const mid = onPage(midPoint, 0.45);
  return [
    svg('line', { x1: end[0], y1: end[1], x2: end[0], y2: 0, class: 'proj' }),
    svg('line', { x1: end[0], y1: end[1], x2: 0, y2: end[1], class: 'proj' }),
    svg('polyline', { points: arc.map((p) => onPage(p, 0.3).join(',')).join(' '), class: 'arc' }),
    svg('text', { x: mid[0], y: mid[1], class: 'label theta', 'text-anchor': 'middle', 'dominant-baseline': 'middle' }, 'θ'),
    ...arrow(markers, 'perp', [R, 0], 'v⊥', [R + 4, 12]),
    ...arrow(markers, 'kxv', [0, -R], 'k × v', [-6, -R - 8], 'end'),
    // The label sits beyond the tip, on the side away from the centre.
    ...arrow(markers, 'turned', end, t('v⊥ turned'), [end[0] * 1.15, end[1] * 1.15], end[0] < 0 ? 'end' : 'start'),
  ];
}

// The diagram and its caption for a result of the model.
export function drawPlane({ svg: el, caption, markers }, { steps, theta, plane }, degrees, t) {
  const title = svg('title', {}, t('The plane perpendicular to k: v⊥, k × v and the turned part'));
  if (!plane) {
    el.replaceChildren(
      title,
      heads(markers),
      ...frame(t),
      svg('text', { x: 0, y: -R / 2, class: 'label', 'text-anchor': 'middle' }, t('v⊥ = 0: nothing turns')),
    );
    caption.textContent = t('v lies along the axis: it has no perpendicular part, so v′ = v for every angle.');
    return;
  }
  el.replaceChildren(title, heads(markers), ...frame(t), ...turning(markers, plane, t));
  caption.textContent = t(
    'Seen from the tip of k: v⊥ {perp} turns by θ = {angle} towards k × v {kxv}. v⊥ turned = v⊥ cos θ + (k × v) sin θ; the dashed lines are its two parts.',
    {
      perp: formatVector(steps.perpendicular),
      angle: `${angleNumber(theta, degrees)}${degrees ? '°' : ' rad'}`,
      kxv: formatVector(steps.kCrossV),
    },
  );
}
