// The vectors widget's view: two vectors typed as fields, the products, the
// angle and the split of a drawn from the model (./model.js), and a sketch.
import './zh.js';
import { card, caseNote, groupLabel, mounted, note, outputs, pair, results, showCase, widgetLayout } from '../../kit/cards.js';
import { XYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, readFields, showError, vectorFields } from '../../kit/fields.js';
import { formatAngle, formatNumber, formatVector } from '../../kit/format.js';
import { formula } from '../../kit/math.js';
import { sketch, sketchCard } from '../../kit/sketch.js';
import { widgetState } from '../../kit/state.js';
import { compute, startState, stateOf } from './model.js';

export function mountVectors(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t } = cfg;
  const start = startState(rl, cfg);
  // texts: the field texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: start };
  const number = { parse: (x) => rl.parseNumber(x) };
  const fields = {
    a: vectorFields((c) => t('Vectors a {c}', { c }), start.a, number),
    b: vectorFields((c) => t('Vectors b {c}', { c }), start.b, number),
  };
  const unit = unitToggle(t, t('Vectors angles in deg'), state.degrees);
  const view = layout(rl, t, fields, unit);
  root.append(view.el);
  const getState = () => stateOf(state.texts, state.degrees);

  const update = () => {
    const a = readFields(fields.a, t);
    const b = readFields(fields.b, t);
    if (!a || !b) return; // the fields say what is wrong; the last result stays
    const result = compute(rl, a, b);
    if (!result.ok) return showError(fields[result.input][0], result.error, t); // the core names the vector
    state.last = result;
    state.texts = { a: fields.a.map((f) => f.text), b: fields.b.map((f) => f.text) };
    render(view, result, state.degrees, t);
  };
  const redraw = () => state.last && render(view, state.last, state.degrees, t);
  follow(cfg, { fields: [...fields.a, ...fields.b], unit, state, update, redraw, getState });
  return mounted(view.el, cfg, getState);
}

// The widget's element and the places its results go.
function layout(rl, t, fields, unit) {
  const out = outputs('dot', 'cross', 'normA', 'normB', 'angle', 'projection', 'rejection');
  const kind = caseNote();
  const drawing = sketch(rl, t, t('The vectors in 3D'));
  const el = widgetLayout('vectors', unit.el, [
    card(
      t('Two vectors'),
      groupLabel('a'),
      componentRow(fields.a, XYZ),
      groupLabel('b'),
      componentRow(fields.b, XYZ),
      note(t('Fields take expressions: sqrt(2), 1/3, cos(30°).')),
    ),
    card(
      t('Products and the angle'),
      results(
        pair(t('a · b (dot product)'), out.dot),
        pair(t('a × b (cross product)'), out.cross),
        pair('‖a‖', out.normA),
        pair('‖b‖', out.normB),
        pair(t('angle θ = atan2(‖a × b‖, a · b)'), out.angle),
        pair(t('projection of a onto b: (a · b / ‖b‖²) b'), out.projection),
        pair(t('rejection: a − projection (perpendicular to b)'), out.rejection),
      ),
      kind,
    ),
    card(
      t('Why atan2 and not arccos'),
      formula`a · b = ‖a‖ ‖b‖ cos θ
              ‖a × b‖ = ‖a‖ ‖b‖ sin θ
              θ = atan2(‖a × b‖, a · b)`,
      note(
        t(
          'The lecture writes θ = arccos(a · b / (‖a‖ ‖b‖)). Near 0° and 180° the cosine is flat: a rounding error of 1e-16 in the quotient moves arccos by about 1e-8, and rounding can even push the quotient past ±1, where arccos is undefined. atan2 takes the sine part ‖a × b‖ and the cosine part a · b together and keeps full precision at every angle.',
        ),
      ),
      note(
        t(
          'a × b is perpendicular to both a and b, with length ‖a‖ ‖b‖ sin θ: the area of the parallelogram they span. Two unit vectors need not have a unit cross product: normalise after crossing.',
        ),
      ),
    ),
    sketchCard(
      drawing,
      t(
        'a (red), b (green), a × b (blue), the projection of a onto b (dark) and the rejection (dashed, from the projection to the tip of a); the arc is θ.',
      ),
    ),
  ]);
  return { el, out, kind, drawing };
}

// The sentence for each case of the model (./model.js kindOf), and the
// data-case it sets (both zero cases are "zero").
function explain(t, kind) {
  return {
    'zero-a': ['zero', t('a is the zero vector: its projection and rejection are zero, and the angle is undefined.')],
    'zero-b': ['zero', t('b is the zero vector: it has no direction, so there is nothing to project onto and no angle.')],
    parallel: [
      'parallel',
      t('a and b point the same way: a × b = 0 and θ = 0. The projection of a onto b is a itself and the rejection is zero.'),
    ],
    opposite: [
      'opposite',
      t('a and b point in opposite directions: a × b = 0 and θ = 180°. The projection of a onto b is a itself and the rejection is zero.'),
    ],
    perpendicular: ['perpendicular', t('a and b are perpendicular: a · b = 0, so the projection is zero and the rejection is a itself.')],
    general: ['general', t('a = projection + rejection: the part along b and the part perpendicular to b.')],
  }[kind];
}

function render({ el, out, kind, drawing }, { info, kind: k, sketch: items }, degrees, t) {
  out.dot.textContent = formatNumber(info.dot);
  out.cross.textContent = formatVector(info.cross);
  out.normA.textContent = formatNumber(info.normA);
  out.normB.textContent = formatNumber(info.normB);
  out.angle.textContent = k.startsWith('zero') ? t('undefined') : formatAngle(info.angle, degrees);
  out.projection.textContent = formatVector(info.projection);
  out.rejection.textContent = formatVector(info.rejection);
  const shown = explain(t, k);
  showCase(kind, shown);
  el.dataset.case = shown[0];
  drawing.draw(items);
}
