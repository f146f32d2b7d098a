// The Rodrigues widget's view: axis, angle and v typed as fields, the
// model's steps (./model.js) with their check, and the plane perpendicular
// to k, where v⊥ turns by θ.
import './zh.js';
import { h } from '../../lib/dom.js';
import { card, groupLabel, mounted, outputs, verdictNote, widgetLayout } from '../../kit/cards.js';
import { XYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, field, readFields, showError, vectorFields } from '../../kit/fields.js';
import { angleNumber, formatVector } from '../../kit/format.js';
import { formula, math } from '../../kit/math.js';
import { widgetState } from '../../kit/state.js';
import { compute, PRESET, startState, stateOf } from './model.js';
import { drawPlane, planeDiagram } from './plane.js';

export function mountRodrigues(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t } = cfg;
  const start = startState(rl, cfg);
  // texts: the field texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: null };
  const number = { parse: (x) => rl.parseNumber(x) };
  const angle = field(t('Rodrigues angle'), {
    parse: (x) => rl.parseAngle(x, state.degrees ? 'deg' : 'rad'),
    show: (x) => angleNumber(x, state.degrees),
    text: start.angle || '',
  });
  if (!start.angle) angle.value = PRESET.angle; // the preset, exactly, shown in the unit
  const fields = {
    axis: vectorFields((c) => t('Rodrigues axis {c}', { c }), start.axis, number),
    angle,
    v: vectorFields((c) => t('Rodrigues v {c}', { c }), start.v, number),
  };
  const unit = unitToggle(t, t('Rodrigues angles in deg'), state.degrees);
  const view = layout(t, fields, unit);
  root.append(view.el);
  const show = () => render(view, state.last, state.degrees, t);
  const getState = () => (state.texts ? stateOf(state.texts, state.degrees) : []);

  const update = () => {
    const k = readFields(fields.axis, t);
    const theta = readFields([angle], t);
    const v = readFields(fields.v, t);
    if (!k || !theta || !v) return false; // the fields say what is wrong; the last result stays
    const result = compute(rl, k, theta[0], v);
    if (!result.ok) return (showError(fields[result.input][0], result.error, t), false);
    state.last = result;
    state.texts = { axis: fields.axis.map((f) => f.text.trim()), angle: angle.text.trim(), v: fields.v.map((f) => f.text.trim()) };
    show();
    return true;
  };
  const redraw = () => {
    view.unit.textContent = state.degrees ? '°' : 'rad';
    if (!update() && state.last) show(); // the last result, in the new unit
  };
  view.unit.textContent = state.degrees ? '°' : 'rad';
  follow(cfg, { fields: [...fields.axis, angle, ...fields.v], unit, angleFields: [angle], state, update, redraw, getState });
  return mounted(view.el, cfg, getState);
}

// A term of the steps with the colour key its part has in the diagram.
const swatch = (kind) => h('span', { class: `swatch ${kind}`, 'aria-hidden': 'true' });
const step = (term, value, kind) => h('div', { class: 'pair' }, h('dt', {}, kind ? swatch(kind) : null, term), h('dd', {}, value));

// The widget's element and the places its results go.
function layout(t, fields, unit) {
  const out = { ...outputs('axis', 'parallel', 'perpendicular', 'kCrossV', 'turned', 'result', 'check'), verdict: verdictNote() };
  const angleUnit = h('span', { class: 'unit' });
  const plane = planeDiagram();
  const el = widgetLayout('rodrigues', unit.el, [
    card(
      t('Axis, angle and vector'),
      groupLabel(t('axis (any non-zero length)')),
      componentRow(fields.axis, XYZ),
      h('div', { class: 'row' }, h('label', { class: 'labelled' }, h('span', { class: 'comp', text: 'θ' }), fields.angle.el), angleUnit),
      groupLabel('v'),
      componentRow(fields.v, XYZ),
      formula`v′ = v_∥ + v_⊥ cos θ + (k × v) sin θ`,
      h('p', {
        class: 'note',
        text: t(
          'The part of v along the axis stays; the part perpendicular to it turns by θ in its plane, where k × v is v⊥ turned by 90°.',
        ),
      }),
    ),
    card(
      t('Step by step'),
      h(
        'dl',
        { class: 'results' },
        step(t('k = axis / ‖axis‖'), out.axis),
        step(math`v_∥ = (k · v) k`, out.parallel),
        step(math`v_⊥ = v − v_∥`, out.perpendicular, 'perp'),
        step(math`k × v`, out.kCrossV, 'kxv'),
        step(math`v_⊥ cos θ + (k × v) sin θ`, out.turned, 'turned'),
        step(math`v′ = v_∥ + v_⊥ cos θ + (k × v) sin θ`, out.result),
        step(t('check: q v q*, q from axis and θ'), out.check),
      ),
      out.verdict,
    ),
    h('section', { class: 'card' }, h('h3', { id: plane.titleId, text: t('The plane perpendicular to k') }), plane.svg, plane.caption),
  ]);
  return { el, out, plane, unit: angleUnit };
}

function render({ out, plane }, result, degrees, t) {
  for (const k of ['axis', 'parallel', 'perpendicular', 'kCrossV', 'turned', 'result']) out[k].textContent = formatVector(result.steps[k]);
  out.check.textContent = formatVector(result.check);
  out.verdict.textContent = result.same
    ? t('✓ The same as v′: Rodrigues’ formula and the quaternion q v q* agree.')
    : t('✗ Not the same as v′.');
  out.verdict.classList.toggle('bad', !result.same);
  drawPlane(plane, result, degrees, t);
}
