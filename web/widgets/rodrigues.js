// Rodrigues' formula step by step, as the lecture derives it: v splits into
// the part along the unit axis k, which the rotation keeps, and the part
// perpendicular to k, which turns in the plane spanned by v⊥ and k × v.
// Every vector comes from rl.playground.rodriguesSteps; the check is the
// quaternion route, rl.rotateVector.
import { RAD_TO_DEG, componentRow, errorText, field, fmt, fmtVec, h, readFields, uniqueId } from '../lib/dom.js';

const XYZ = ['x', 'y', 'z'];
const SVG = 'http://www.w3.org/2000/svg';
const R = 80; // the radius of the diagram's unit circle, in SVG units




function svg(tag, attrs = {}, text) {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text) el.textContent = text;
  return el;
}

export function mountRodrigues(root, rl) {
  const state = { degrees: true, last: null };
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const showAngle = (r) => fmt(state.degrees ? r * RAD_TO_DEG : r, state.degrees ? 4 : 6);

  const axis = XYZ.map((c, i) => field(`Rodrigues axis ${c}`, { value: ['0', '0', '1'][i] }));
  const angle = field('Rodrigues angle', { value: '60' });
  const v = XYZ.map((c, i) => field(`Rodrigues v ${c}`, { value: ['1', '0', '1'][i] }));
  const degrees = h('input', { type: 'checkbox', checked: true, 'aria-label': 'Rodrigues angles in deg' });
  const angleUnit = h('span', { class: 'unit' });

  const out = Object.fromEntries(['axis', 'parallel', 'perpendicular', 'kCrossV', 'turned', 'result', 'check'].map((k) => [k, h('code')]));
  const verdict = h('p', { class: 'verdict', role: 'status' });
  const swatch = (kind) => h('span', { class: `swatch ${kind}`, 'aria-hidden': 'true' });
  const line = (term, value, kind) => h('div', { class: 'pair' }, h('dt', {}, kind ? swatch(kind) : null, term), h('dd', {}, value));

  const markerIds = { perp: uniqueId('rod-arrow'), kxv: uniqueId('rod-arrow'), turned: uniqueId('rod-arrow') };
  const titleId = uniqueId('rod-title');
  const diagram = svg('svg', { viewBox: `${-R - 70} ${-R - 30} ${2 * R + 140} ${2 * R + 60}`, class: 'plane', role: 'img', 'aria-labelledby': titleId });
  const caption = h('p', { class: 'note' });

  const el = h(
    'div',
    { class: 'widget tool tool-rodrigues' },
    h('div', { class: 'controls' }, h('label', {}, degrees, ' Degrees')),
    h(
      'div',
      { class: 'cards' },
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'Axis, angle and vector' }),
        h('p', { class: 'group-label', text: 'axis (any non-zero length)' }),
        componentRow(axis, XYZ),
        h('div', { class: 'row' }, h('label', { class: 'labelled' }, h('span', { class: 'comp', text: 'θ' }), angle.el), angleUnit),
        h('p', { class: 'group-label', text: 'v' }),
        componentRow(v, XYZ),
        h('p', { class: 'formula', text: "v′ = v∥ + v⊥ cos θ + (k × v) sin θ" }),
        h('p', {
          class: 'note',
          text: 'The part of v along the axis stays; the part perpendicular to it turns by θ in its plane, where k × v is v⊥ turned by 90°.',
        }),
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'Step by step' }),
        h(
          'dl',
          { class: 'results' },
          line('k = axis / ‖axis‖', out.axis),
          line('v∥ = (k · v) k', out.parallel),
          line('v⊥ = v − v∥', out.perpendicular, 'perp'),
          line('k × v', out.kCrossV, 'kxv'),
          line('v⊥ cos θ + (k × v) sin θ', out.turned, 'turned'),
          line('v′ = v∥ + v⊥ cos θ + (k × v) sin θ', out.result),
          line('check: q v q*, q from axis and θ', out.check),
        ),
        verdict,
      ),
      h('section', { class: 'card' }, h('h3', { id: titleId, text: 'The plane perpendicular to k' }), diagram, caption),
    ),
  );
  root.append(el);

  // The plane in its own basis: v⊥ to the right, k × v up, both drawn with
  // length 1 (they always have the same length). The turned part is then
  // (cos θ, sin θ): the core computes those points as Rodrigues' formula for
  // k = z and v = x, so the page draws without trigonometry of its own.
  const planePoint = (t) => {
    const p = rl.playground.rodriguesSteps([0, 0, 1], t, [1, 0, 0]).turned;
    return [p[0] * R, -p[1] * R];
  };

  function arrow(kind, [x, y], label, [lx, ly], anchor = 'start') {
    return [
      svg('line', { x1: 0, y1: 0, x2: x, y2: y, class: `vecline ${kind}`, 'marker-end': `url(#${markerIds[kind]})` }),
      svg('text', { x: lx, y: ly, class: `label ${kind}`, 'text-anchor': anchor, 'dominant-baseline': 'middle' }, label),
    ];
  }

  function draw(s, theta) {
    const defs = svg(
      'defs',
      {},
      ...Object.entries(markerIds).map(([kind, id]) =>
        svg(
          'marker',
          { id, viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: 'auto-start-reverse' },
          svg('path', { d: 'M0,0 L10,5 L0,10 z', class: `head ${kind}` }),
        ),
      ),
    );
    const title = svg('title', {}, 'The plane perpendicular to k: v⊥, k × v and the turned part');
    const frame = [
      svg('circle', { cx: 0, cy: 0, r: R, class: 'circle' }),
      svg('line', { x1: -R - 10, y1: 0, x2: R + 10, y2: 0, class: 'frame' }),
      svg('line', { x1: 0, y1: -R - 10, x2: 0, y2: R + 10, class: 'frame' }),
      svg('circle', { cx: 0, cy: 0, r: 3, class: 'k-dot' }),
      svg('text', { x: -R - 60, y: R + 20, class: 'label' }, '⊙ k points at you'),
    ];
    if (s.perpendicular.every((x) => fmt(x) === '0')) {
      diagram.replaceChildren(title, defs, ...frame, svg('text', { x: 0, y: -R / 2, class: 'label', 'text-anchor': 'middle' }, 'v⊥ = 0: nothing turns'));
      caption.textContent = 'v lies along the axis: it has no perpendicular part, so v′ = v for every angle.';
      return;
    }
    const end = planePoint(theta);
    const samples = Math.min(720, Math.max(2, Math.ceil((Math.abs(theta) * RAD_TO_DEG) / 2)));
    const arc = Array.from({ length: samples + 1 }, (_, i) => planePoint((theta * i) / samples).map((c) => c * 0.3));
    const mid = planePoint(theta / 2).map((c) => c * 0.45);
    diagram.replaceChildren(
      title,
      defs,
      ...frame,
      svg('line', { x1: end[0], y1: end[1], x2: end[0], y2: 0, class: 'proj' }),
      svg('line', { x1: end[0], y1: end[1], x2: 0, y2: end[1], class: 'proj' }),
      svg('polyline', { points: arc.map((p) => p.join(',')).join(' '), class: 'arc' }),
      svg('text', { x: mid[0], y: mid[1], class: 'label theta', 'text-anchor': 'middle', 'dominant-baseline': 'middle' }, 'θ'),
      ...arrow('perp', [R, 0], 'v⊥', [R + 4, 12]),
      ...arrow('kxv', [0, -R], 'k × v', [-6, -R - 8], 'end'),
      // The label sits beyond the tip, on the side away from the centre.
      ...arrow('turned', end, 'v⊥ turned', [end[0] * 1.15, end[1] * 1.15], end[0] < 0 ? 'end' : 'start'),
    );
    caption.textContent = `Seen from the tip of k: v⊥ ${fmtVec(s.perpendicular)} turns by θ = ${showAngle(theta)}${state.degrees ? '°' : ' rad'} towards k × v ${fmtVec(s.kCrossV)}. v⊥ turned = v⊥ cos θ + (k × v) sin θ; the dashed lines are its two parts.`;
  }

  function render() {
    const { s, check, theta } = state.last;
    for (const k of ['axis', 'parallel', 'perpendicular', 'kCrossV', 'turned', 'result']) out[k].textContent = fmtVec(s[k]);
    out.check.textContent = fmtVec(check);
    // The two routes agree when they print the same to 6 decimals.
    const same = check.every((x, i) => fmt(x) === fmt(s.result[i]));
    verdict.textContent = same ? '✓ The same as v′: Rodrigues’ formula and the quaternion q v q* agree.' : '✗ Not the same as v′.';
    verdict.classList.toggle('bad', !same);
    draw(s, theta);
  }

  function update() {
    const k = readFields(axis, rl.parseNumber);
    const t = readFields([angle], (text) => rl.parseAngle(text, unit()));
    const p = readFields(v, rl.parseNumber);
    if (!k || !t || !p) return false; // the fields say what is wrong; the last result stays
    try {
      const s = rl.playground.rodriguesSteps(k, t[0], p);
      state.last = { s, theta: t[0], check: rl.rotateVector(rl.quatFromAxisAngle(k, t[0]), p) };
    } catch (e) {
      // A zero axis, or a result too large to represent (from a huge v).
      const text = errorText(e);
      (text.startsWith('axis ') ? axis : v)[0].setError(text);
      return false;
    }
    render();
    return true;
  }

  for (const f of [...axis, angle, ...v]) f.input.addEventListener('input', update);
  degrees.addEventListener('change', () => {
    // Keep the typed angle, written in the new unit; text that does not parse stays as it is.
    let typed = null;
    try {
      typed = rl.parseAngle(angle.value, unit());
    } catch {
      // the field already says what is wrong
    }
    state.degrees = degrees.checked;
    angleUnit.textContent = state.degrees ? '°' : 'rad';
    if (typed !== null) angle.value = showAngle(typed);
    if (!update() && state.last) render(); // the last result, in the new unit
  });
  angleUnit.textContent = '°';
  update();

  return {
    el,
    destroy() {
      el.remove();
    },
  };
}
