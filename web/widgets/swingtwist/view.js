// The swing–twist widget's view: q and the axis d typed as fields, the
// split from the model (./model.js), the case it is in, and d, q d and the
// arcs of the swing and the twist in a sketch.
import './zh.js';
import { card, caseNote, groupLabel, mounted, note, outputs, pair, results, showCase, widgetLayout } from '../../kit/cards.js';
import { WXYZ, XYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, field, readFields, showError, vectorFields } from '../../kit/fields.js';
import { formatAngle, formatQuat, rotationText } from '../../kit/format.js';
import { sketch, sketchCard } from '../../kit/sketch.js';
import { widgetState } from '../../kit/state.js';
import { compute, startState, stateOf } from './model.js';

export function mountSwingTwist(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t, comps } = cfg;
  const start = startState(rl, cfg);
  // texts: the field texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: start };
  const number = { parse: (x) => rl.parseNumber(x) };
  const fields = {
    q: Object.fromEntries(WXYZ.map((c) => [c, field(t('Swing-twist q {c}', { c }), { ...number, text: start.q[c] })])),
    axis: vectorFields((c) => t('Swing-twist axis {c}', { c }), start.axis, number),
  };
  const unit = unitToggle(t, t('Swing-twist angles in deg'), state.degrees);
  const view = layout(rl, t, fields, comps, unit);
  root.append(view.el);
  const getState = () => stateOf(rl, state.texts, state.degrees);

  const update = () => {
    const v = readFields(
      WXYZ.map((c) => fields.q[c]),
      t,
    );
    const d = readFields(fields.axis, t);
    if (!v || !d) return; // the fields say what is wrong; the last result stays
    const result = compute(rl, Object.fromEntries(WXYZ.map((c, i) => [c, v[i]])), d);
    if (!result.ok) return showError(result.input === 'axis' ? fields.axis[0] : fields.q[comps[0]], result.error, t); // the core names the argument
    state.last = result;
    state.texts = { q: Object.fromEntries(WXYZ.map((c) => [c, fields.q[c].text])), axis: fields.axis.map((f) => f.text) };
    render(view, result, state.degrees, comps, t, rl);
  };
  const redraw = () => state.last && render(view, state.last, state.degrees, comps, t, rl);
  follow(cfg, { fields: [...Object.values(fields.q), ...fields.axis], unit, state, update, redraw, getState });
  return mounted(view.el, cfg, getState);
}

// The widget's element and the places its results go.
function layout(rl, t, fields, comps, unit) {
  const out = outputs('twist', 'twistAngle', 'swing', 'swingAngle', 'swingRot', 'check');
  const kind = caseNote();
  const drawing = sketch(rl, t, t('The axis and where q takes it'), ['a', 'g', 'i']);
  const el = widgetLayout('swingtwist', unit.el, [
    card(
      t('A rotation and an axis'),
      groupLabel(t('q (normalised first)')),
      componentRow(
        comps.map((c) => fields.q[c]),
        comps,
      ),
      groupLabel(t('twist axis d (any non-zero length)')),
      componentRow(fields.axis, XYZ),
      note(t('q = (½, ½, −½, ½) is a turn by 90° about z followed by 90° about x; with d = z the split finds those two again.')),
    ),
    card(
      t('The split'),
      results(
        pair(t('twist = (w, (v · d) d) / ‖(w, v · d)‖'), out.twist),
        pair(t('twist angle about d'), out.twistAngle),
        pair(t('swing = q twist*'), out.swing),
        pair(t('swing angle'), out.swingAngle),
        pair(t('swing as a rotation'), out.swingRot),
        pair(t('check: swing · twist'), out.check),
      ),
      kind,
      note(
        t(
          'The twist keeps the part of q that turns about d: the component of v along d. What is left, q twist*, turns about an axis perpendicular to d: it moves d to q d without spinning about it.',
        ),
      ),
    ),
    sketchCard(
      drawing,
      t(
        'd (grey) and q d (purple): the swing alone takes d there (purple arc). A vector e perpendicular to d, turned by the swing alone (dashed red) and by all of q (solid red): the red arc between them, about q d, is the twist.',
      ),
    ),
  ]);
  return { el, out, kind, drawing };
}

// The sentence for each case of the model (./model.js kindOf); none for
// the general case.
function explain(t, kind) {
  return {
    general: '',
    'half-swing': t(
      'The swing is a half turn: q has no part that turns about d (w = 0 and v · d = 0), so every twist fits and the split is not unique. RotLab returns the identity as the twist and q as the swing.',
    ),
    'near-half-swing': t(
      'The swing is within 1e-7 rad of a half turn: the twist is still determined, but by numbers as small as the distance to the singularity, so it changes fast as q changes.',
    ),
    'twist-only': t('q turns about d only: the swing is the identity.'),
    'swing-only': t('q has no twist about d: it is all swing.'),
  }[kind];
}

function render({ el, out, kind, drawing }, { s, check, kind: k, sketch: items }, degrees, comps, t, rl) {
  out.twist.textContent = formatQuat(s.twist, comps);
  out.twistAngle.textContent = formatAngle(s.twistAngle, degrees);
  out.swing.textContent = formatQuat(s.swing, comps);
  out.swingAngle.textContent = formatAngle(s.swingAngle, degrees);
  out.swingRot.textContent = rotationText(t, rl, s.swing, degrees);
  out.check.textContent = formatQuat(check, comps);
  showCase(kind, [k, explain(t, k)]);
  kind.hidden = k === 'general';
  el.dataset.case = k;
  drawing.draw(items, { extent: 1.1 });
}
