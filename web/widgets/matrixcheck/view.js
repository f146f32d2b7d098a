// The matrix-check widget's view: nine fields for M, the model's verdict
// (./model.js), the nearest rotation, the axis from R − Rᵀ, and a sketch of
// where M takes the basis vectors.
import './zh.js';
import { h } from '../../lib/dom.js';
import { card, matBlock, mounted, note, outputs, pair, results, showCase, verdictNote, widgetLayout } from '../../kit/cards.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { field, readFields, showError } from '../../kit/fields.js';
import { formatAngle, formatNumber, formatPower, formatVector, PRECISION } from '../../kit/format.js';
import { displayMath } from '../../kit/math.js';
import { sketch, sketchCard } from '../../kit/sketch.js';
import { widgetState } from '../../kit/state.js';
import { compute, startState, stateOf } from './model.js';

const IJ = [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => [i, j]));

export function mountMatrixCheck(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t } = cfg;
  const start = startState(rl, cfg);
  // texts: the entry texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: start };
  const cells = IJ.map(([i, j]) =>
    field(t('Matrix check row {i} column {j}', { i: i + 1, j: j + 1 }), { parse: (x) => rl.parseNumber(x), text: start[i][j] }),
  );
  const unit = unitToggle(t, t('Matrix check angles in deg'), state.degrees);
  const view = layout(rl, t, cells, unit);
  root.append(view.el);
  const getState = () => stateOf(state.texts, state.degrees);

  const update = () => {
    const values = readFields(cells, t);
    if (!values) return; // the fields say what is wrong; the last result stays
    const result = compute(rl, [values.slice(0, 3), values.slice(3, 6), values.slice(6, 9)]);
    if (!result.ok) return showError(cells[0], result.error, t);
    state.last = result;
    state.texts = [0, 1, 2].map((i) => cells.slice(3 * i, 3 * i + 3).map((c) => c.text));
    render(view, result, state.degrees, t);
  };
  const redraw = () => state.last && render(view, state.last, state.degrees, t);
  follow(cfg, { fields: cells, unit, state, update, redraw, getState });
  return mounted(view.el, cfg, getState);
}

// The widget's element and the places its results go.
function layout(rl, t, cells, unit) {
  const out = outputs('error', 'det', 'vector', 'sin', 'cos', 'angle', 'axis');
  const parts = {
    nearest: h('div'),
    skew: h('div'),
    verdict: verdictNote(),
    nearestNote: h('p', { class: 'note' }),
    axisNote: h('p', { class: 'case' }),
  };
  const drawing = sketch(rl, t, t('Where M takes the basis vectors'), ['a', 'b', 'c', 'g']);
  const el = widgetLayout('matrixcheck', unit.el, [
    card(
      t('The matrix M'),
      h(
        'div',
        { class: 'matrix-grid' },
        cells.map((c) => c.el),
      ),
      note(
        t(
          'One row per line, as M is written: column j is where M takes the basis vector e_j. Fields take expressions: sqrt(3)/2, cos(30°).',
        ),
      ),
    ),
    card(
      t('Is it a rotation?'),
      results(pair(t('orthogonality error ‖MᵀM − I‖'), out.error), pair(t('determinant det M'), out.det)),
      parts.verdict,
      h('h4', { class: 'spaced', text: t('nearest rotation R') }),
      parts.nearest,
      parts.nearestNote,
    ),
    card(
      t('The axis from R − Rᵀ'),
      h('h4', {}, displayMath`frac{R − Rᵀ}{2} = sin θ [u]_×`),
      parts.skew,
      results(
        pair(t('its vector ½ (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) = sin θ u'), out.vector),
        pair(t('sin θ = the length of that vector'), out.sin),
        pair(t('cos θ = (tr R − 1) / 2'), out.cos),
        pair(t('angle θ = atan2(sin θ, cos θ)'), out.angle),
        pair(t('axis u = (sin θ u) / sin θ'), out.axis),
      ),
      parts.axisNote,
      note(
        t(
          'Ru = u, so (R − Rᵀ)u = 0: R − Rᵀ is the cross-product matrix [u′]× of a vector u′ = (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) along the axis, and by Rodrigues’ formula R − Rᵀ = 2 sin θ [u]×, so u′ = 2 sin θ u.',
        ),
      ),
    ),
    sketchCard(
      drawing,
      t(
        'The columns of M: M e_x (red), M e_y (green), M e_z (blue); dashed, those of the nearest rotation R when M is not one; the grey line is the axis.',
      ),
    ),
  ]);
  return { el, out, drawing, ...parts };
}

// The sentences for the verdict and for the axis case of the model.
function verdictText(t, kind) {
  return {
    rotation: t('M is a rotation: MᵀM = I within 1e-6 and det M = +1.'),
    reflection: t('M is orthogonal but det M = −1: a reflection (a mirror turns right-handed axes into left-handed ones), not a rotation.'),
    'not-orthogonal': t(
      'M is not orthogonal: its columns are not unit length or not perpendicular to each other, so it changes lengths or angles.',
    ),
  }[kind];
}

function axisText(t, { kind, axis, tolerance }) {
  if (kind === 'near-half-turn')
    return t(
      'θ is within {tolerance} rad of 180°: R − Rᵀ is nearly zero, so the axis read off it is mostly rounding. The quaternion route (RotLab’s axisAngleFromMatrix) gives u = {axis}.',
      { axis: formatVector(axis), tolerance: formatPower(tolerance) },
    );
  if (kind === 'general') return t('sin θ ≠ 0, so R ≠ Rᵀ and its vector points along the axis.');
  if (kind === 'half-turn')
    return t(
      'θ = 180°: R is symmetric, so R − Rᵀ = 0 and gives no axis, yet the axis is defined (up to its sign). It has to be found another way: from R + I = 2uuᵀ, whose non-zero columns lie along u, or through the quaternion. RotLab’s axisAngleFromMatrix gives u = {axis} (−u is the same half turn).',
      { axis: formatVector(axis) },
    );
  return t('θ = 0: R = I and R − Rᵀ = 0. No axis is needed: a turn by 0 is the same about every axis.');
}

function render(view, { check, kind, r, skew, axis, sketch: items }, degrees, t) {
  const { out, el } = view;
  out.error.textContent = formatNumber(check.orthogonalityError, PRECISION.deviation);
  out.det.textContent = formatNumber(check.determinant);
  view.verdict.dataset.verdict = kind;
  view.verdict.classList.toggle('bad', kind !== 'rotation');
  view.verdict.textContent = verdictText(t, kind);
  view.nearest.replaceChildren(matBlock(r));
  view.nearestNote.textContent =
    kind === 'rotation' ? t('R is M itself.') : t('R is the rotation closest to M (Frobenius norm): what the axis below is computed from.');
  view.skew.replaceChildren(matBlock(skew.skew));
  out.vector.textContent = formatVector(skew.vector);
  out.sin.textContent = formatNumber(skew.sinAngle);
  out.cos.textContent = formatNumber(skew.cosAngle);
  out.angle.textContent = formatAngle(skew.angle, degrees);
  out.axis.textContent = skew.axis ? formatVector(skew.axis) : t('none: R − Rᵀ = 0');
  showCase(view.axisNote, [axis.kind, axisText(t, axis)]);
  el.dataset.verdict = kind;
  el.dataset.axis = axis.kind;
  view.drawing.draw(items, { extent: 1 });
}
