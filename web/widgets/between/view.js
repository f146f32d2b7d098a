// The rotation-between-vectors widget's view: a and b typed as fields, the
// rotation the model (./model.js) finds, its check q a q*, and why.
import './zh.js';
import { card, caseNote, groupLabel, mounted, note, outputs, pair, results, showCase, widgetLayout } from '../../kit/cards.js';
import { XYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, readFields, showError, vectorFields } from '../../kit/fields.js';
import { formatAngle, formatQuat, formatVector } from '../../kit/format.js';
import { formula } from '../../kit/math.js';
import { widgetState } from '../../kit/state.js';
import { compute, startState, stateOf } from './model.js';

export function mountBetween(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t } = cfg;
  const start = startState(rl, cfg);
  // texts: the field texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: start };
  const number = { parse: (x) => rl.parseNumber(x) };
  const fields = {
    a: vectorFields((c) => t('Between a {c}', { c }), start.a, number),
    b: vectorFields((c) => t('Between b {c}', { c }), start.b, number),
  };
  const unit = unitToggle(t, t('Between angles in deg'), state.degrees);
  const view = layout(t, cfg.comps, fields, unit);
  root.append(view.el);
  const show = () => render(view, state.last, { t, comps: cfg.comps, degrees: state.degrees });
  const getState = () => stateOf(state.texts, state.degrees);

  const update = () => {
    const a = readFields(fields.a, t);
    const b = readFields(fields.b, t);
    if (!a || !b) return; // the fields say what is wrong; the last result stays
    const result = compute(rl, a, b);
    if (!result.ok) return showError(fields[result.input][0], result.error, t);
    state.last = result;
    state.texts = { a: fields.a.map((f) => f.text.trim()), b: fields.b.map((f) => f.text.trim()) };
    show();
  };
  follow(cfg, { fields: [...fields.a, ...fields.b], unit, state, update, redraw: () => state.last && show(), getState });
  return mounted(view.el, cfg, getState);
}

// The widget's element and the places its results go.
function layout(t, comps, fields, unit) {
  const out = outputs('quat', 'axis', 'angle', 'check');
  const kind = caseNote();
  const el = widgetLayout('between', unit.el, [
    card(
      t('Two directions'),
      groupLabel(t('a (from)')),
      componentRow(fields.a, XYZ),
      groupLabel(t('b (to)')),
      componentRow(fields.b, XYZ),
      note(t('Only directions matter: a rotation keeps lengths, so a and b may have any non-zero length.')),
    ),
    card(
      t('The rotation taking a to b'),
      results(
        pair(`q = rotationBetween(a, b), (${comps.join(', ')})`, out.quat),
        pair(t('axis u = (a × b) / ‖a × b‖'), out.axis),
        pair(t('angle θ'), out.angle),
        pair(t('check: q a q*'), out.check),
      ),
      kind,
    ),
    card(
      t('Why this rotation'),
      formula`u = frac{a × b}{‖a × b‖}
              θ = atan2(‖a × b‖, a · b)
              q = (cos frac{θ}{2}, u sin frac{θ}{2})`,
      note(
        t(
          'The axis has to be perpendicular to both a and b, so it lies along a × b; the angle is the angle between them. The lecture writes θ = arccos(a·b / ‖a‖‖b‖); RotLab uses atan2, which keeps full precision near 0° and 180° where arccos loses digits.',
        ),
      ),
      note(
        t(
          'Many rotations take a to b: a half turn about the bisector of a and b does too, and so does any axis that makes equal angles with them. The one about a × b has the smallest angle: it is the minimal rotation.',
        ),
      ),
    ),
  ]);
  return { el, out, kind };
}

// The sentence for each case of the model (./model.js compute).
function explain({ q, axisAngle, kind, halfTurnAxis }, { t, comps, degrees }) {
  const angle = formatAngle(axisAngle.angle, degrees);
  if (kind === 'parallel')
    return t(
      'a and b point the same way: the angle is {angle} and q is the identity (1, 0, 0, 0). a × b ≈ 0 gives no axis, and none is needed: a turn by 0 is the same about every axis, so the axis is undefined.',
      { angle },
    );
  if (kind === 'opposite')
    return t(
      'a and b point in opposite directions: the angle is {angle}. a × b ≈ 0 gives no axis, and a half turn about any axis perpendicular to a takes a to b: a whole circle of axes, all with the same angle, so the answer is not unique. RotLab chose q = {q}, a half turn about {axis}: when b = −a exactly it takes a × e normalised, with e the coordinate axis least aligned with a, so that cross product never cancels.',
      { angle, q: formatQuat(q, comps), axis: formatVector(halfTurnAxis) },
    );
  return t('a and b are neither parallel nor opposite: the axis a × b / ‖a × b‖ is defined and this rotation is unique.');
}

function render({ out, kind }, result, shown) {
  const { t, comps, degrees } = shown;
  out.quat.textContent = formatQuat(result.q, comps);
  if (result.kind === 'parallel') out.axis.textContent = t('undefined (a × b ≈ 0)');
  else if (result.kind === 'opposite') out.axis.textContent = t('{axis}, chosen', { axis: formatVector(result.halfTurnAxis) });
  else out.axis.textContent = formatVector(result.axisAngle.axis);
  out.angle.textContent = formatAngle(result.axisAngle.angle, degrees);
  out.check.textContent = t('{v}, along b', { v: formatVector(result.turned) });
  showCase(kind, [result.kind, explain(result, shown)]);
}
