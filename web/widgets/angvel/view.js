// The angular-velocity widget's view: q0, q1 and dt typed as fields, ω in
// world and in body axes from the model (./model.js), the case it is in,
// and the two frames with ω in a sketch.
import './zh.js';
import { h } from '../../lib/dom.js';
import { card, caseNote, groupLabel, mounted, note, outputs, pair, results, showCase, widgetLayout } from '../../kit/cards.js';
import { WXYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, field, readFields, showError } from '../../kit/fields.js';
import { formatAngle, formatQuat, formatVector, PRECISION, RAD_TO_DEG } from '../../kit/format.js';
import { sketch, sketchCard } from '../../kit/sketch.js';
import { widgetState } from '../../kit/state.js';
import { compute, startState, stateOf } from './model.js';

// Four fields {w, x, y, z} that read numbers.
const quatFields = (rl, labelOf, texts) =>
  Object.fromEntries(WXYZ.map((c) => [c, field(labelOf(c), { parse: (x) => rl.parseNumber(x), text: texts[c] })]));
const quatValue = (values) => values && Object.fromEntries(WXYZ.map((c, i) => [c, values[i]]));

export function mountAngVel(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t, comps } = cfg;
  const start = startState(rl, cfg);
  // texts: the field texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: start };
  const fields = {
    q0: quatFields(rl, (c) => t('Angular velocity q0 {c}', { c }), start.from),
    q1: quatFields(rl, (c) => t('Angular velocity q1 {c}', { c }), start.to),
    dt: field(t('Angular velocity dt'), { parse: (x) => rl.parseNumber(x), text: start.dt }),
  };
  const unit = unitToggle(t, t('Angular velocity angles in deg'), state.degrees);
  const view = layout(rl, t, fields, comps, unit);
  root.append(view.el);
  const getState = () => stateOf(rl, state.texts, state.degrees);
  const texts = (q) => Object.fromEntries(WXYZ.map((c) => [c, q[c].text]));

  const update = () => {
    const a = quatValue(
      readFields(
        WXYZ.map((c) => fields.q0[c]),
        t,
      ),
    );
    const b = quatValue(
      readFields(
        WXYZ.map((c) => fields.q1[c]),
        t,
      ),
    );
    const dt = readFields([fields.dt], t);
    if (!a || !b || !dt) return; // the fields say what is wrong; the last result stays
    const result = compute(rl, a, b, dt[0]);
    if (!result.ok) return showError(result.input === 'dt' ? fields.dt : fields[result.input][comps[0]], result.error, t); // the core names the argument
    state.last = result;
    state.texts = { from: texts(fields.q0), to: texts(fields.q1), dt: fields.dt.text };
    render(view, result, state.degrees, comps, t);
  };
  const redraw = () => state.last && render(view, state.last, state.degrees, comps, t);
  follow(cfg, { fields: [...Object.values(fields.q0), ...Object.values(fields.q1), fields.dt], unit, state, update, redraw, getState });
  return mounted(view.el, cfg, getState);
}

// The widget's element and the places its results go.
function layout(rl, t, fields, comps, unit) {
  const out = outputs('dqWorld', 'world', 'dqBody', 'body', 'check', 'angle', 'speed');
  const kind = caseNote();
  const drawing = sketch(rl, t, t('The frames and ω'), ['a', 'b', 'c', 'i']);
  const quatRow = (q) =>
    componentRow(
      comps.map((c) => q[c]),
      comps,
    );
  const el = widgetLayout('angvel', unit.el, [
    card(
      t('Two orientations and a time step'),
      groupLabel(t('q0 (at time 0)')),
      quatRow(fields.q0),
      groupLabel(t('q1 (at time dt)')),
      quatRow(fields.q1),
      groupLabel(t('dt (seconds)')),
      fields.dt.el,
      note(t('Quaternions need not be unit: they are normalised. Fields take expressions: sqrt(1/2), cos(pi/8).')),
    ),
    card(
      t('In world axes'),
      results(
        pair(t('Δq = q1 q0* (the turn, in world axes)'), out.dqWorld),
        pair(t('ω = 2 log(q1 q0*) / dt'), out.world),
        pair(t('angle turned θ'), out.angle),
        pair(t('speed ‖ω‖ = θ / dt'), out.speed),
      ),
      h('h3', { class: 'spaced', text: t('In the object’s axes') }),
      results(
        pair(t('Δq = q0* q1 (the turn, in the object’s axes)'), out.dqBody),
        pair(t('ω_b = 2 log(q0* q1) / dt'), out.body),
        pair(t('check: R0ᵀ ω'), out.check),
      ),
      kind,
    ),
    sketchCard(
      drawing,
      t(
        'The object’s axes at q0 (left) and at q1 (right): x red, y green, z blue; between them ω in world axes (purple), the axis the object turns about.',
      ),
      t(
        'The same turn, two descriptions: ω is the axis in fixed world axes, ω_b the same axis seen from the object at q0, so ω_b = R0ᵀ ω. They are equal only when R0 leaves ω where it is.',
      ),
    ),
  ]);
  return { el, out, kind, drawing };
}

// An angular velocity (rad/s) in the unit shown, its entries at the digits
// of a vector's.
const rate = (v, degrees) =>
  degrees
    ? `${formatVector(
        v.map((x) => x * RAD_TO_DEG),
        PRECISION.degrees,
      )}°/s`
    : `${formatVector(v)} rad/s`;

// The sentence for each case of the model (./model.js kindOf); none for
// the general case.
function explain(t, kind) {
  return {
    general: '',
    still: t('q0 and q1 are the same orientation: ω = 0.'),
    'far-side': t(
      'q0 · q1 < 0: q1 lies on the far side of the 4D sphere. −q1 is the same orientation, and the shorter arc goes to it, so ω is the smaller turn.',
    ),
    'half-turn': t(
      'θ = 180°: both ways round are equally short, so the direction of ω is decided by rounding; a smaller dt (more frames) avoids it.',
    ),
  }[kind];
}

function render({ el, out, kind, drawing }, last, degrees, comps, t) {
  out.dqWorld.textContent = formatQuat(last.dqWorld, comps);
  out.world.textContent = rate(last.w.world, degrees);
  out.angle.textContent = formatAngle(last.w.angle, degrees);
  out.speed.textContent = `${formatAngle(last.speed, degrees)}/s`;
  out.dqBody.textContent = formatQuat(last.dqBody, comps);
  out.body.textContent = rate(last.w.body, degrees);
  out.check.textContent = rate(last.check, degrees);
  showCase(kind, [last.kind, explain(t, last.kind)]);
  kind.hidden = last.kind === 'general';
  el.dataset.case = last.kind;
  drawing.draw(last.sketch, { axes: false });
}
