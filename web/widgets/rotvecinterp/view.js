// The rotation-vector interpolation widget's view: r0 and r1 typed as
// fields, a t control that plays, the two ways at t and over the whole path
// from the model (./model.js), and the path of a point in a sketch.
import './zh.js';
import { card, caseNote, groupLabel, mounted, note, outputs, pair, results, showCase, widgetLayout } from '../../kit/cards.js';
import { XYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, readFields, showError, vectorFields } from '../../kit/fields.js';
import { angleSettingText, formatAngle, formatAngles, rotationText } from '../../kit/format.js';
import { formula } from '../../kit/math.js';
import { playControl } from '../../kit/play.js';
import { sketch, sketchCard } from '../../kit/sketch.js';
import { widgetState } from '../../kit/state.js';
import { at, pathKind, paths, startState, stateOf } from './model.js';

export function mountRotvecInterp(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t } = cfg;
  const start = startState(rl, cfg);
  // texts: the field texts of the last path shown (what getState writes).
  const state = { degrees: cfg.degrees, path: null, texts: { from: start.from, to: start.to } };
  // Angles read in the unit shown; written again with all their digits.
  const angle = { parse: (x) => rl.parseAngle(x, state.degrees ? 'deg' : 'rad'), show: (x) => angleSettingText(x, state.degrees) };
  const fields = {
    r0: vectorFields((c) => t('Rotvec interpolation r0 {c}', { c }), start.from, angle),
    r1: vectorFields((c) => t('Rotvec interpolation r1 {c}', { c }), start.to, angle),
  };
  const unit = unitToggle(t, t('Rotvec interpolation angles in deg'), state.degrees);
  const getState = () => stateOf(state.texts, control.value, state.degrees);
  const showT = (x) => state.path && renderAt(view, at(rl, state.path, x), x, state.degrees, t, rl);
  const control = playControl(t, { label: t('Rotvec interpolation t'), value: start.t, onT: showT, onRest: () => cfg.changed(getState()) });
  const view = layout(rl, t, fields, [unit.el, ...control.el]);
  root.append(view.el);
  const show = () => {
    renderPath(view, state.path, state.degrees, t);
    showT(control.value);
  };

  const update = () => {
    const v0 = readFields(fields.r0, t);
    const v1 = readFields(fields.r1, t);
    if (!v0 || !v1) return false; // the fields say what is wrong; the last result stays
    const path = paths(rl, v0, v1);
    if (!path.ok) return (showError(fields.r0[0], path.error, t), false);
    state.path = path;
    state.texts = { from: fields.r0.map((f) => f.text), to: fields.r1.map((f) => f.text) };
    show();
    return true;
  };
  const redraw = () => !update() && state.path && show(); // the last result, in the new unit
  follow(cfg, { fields: [...fields.r0, ...fields.r1], unit, angleFields: [...fields.r0, ...fields.r1], state, update, redraw, getState });
  const handle = mounted(view.el, cfg, getState);
  return { ...handle, destroy: () => (control.stop(), handle.destroy()) };
}

// The widget's element and the places its results go.
function layout(rl, t, fields, controls) {
  const out = outputs('cw', 'cwRot', 'off', 'offRot', 'apart', 'cwTotal', 'offTotal', 'cwSpeed', 'offSpeed');
  const kind = caseNote();
  const drawing = sketch(rl, t, t('The path of a point'), ['h', 'c']);
  const el = widgetLayout('rotvecinterp', controls, [
    card(
      t('Two rotation vectors'),
      groupLabel('r0'),
      componentRow(fields.r0, XYZ),
      groupLabel('r1'),
      componentRow(fields.r1, XYZ),
      note(
        t(
          'r = θ u: the axis u scaled by the angle θ, in the unit of the toggle. r0 = (0, 0, 170°) and r1 = (0, 0, −170°) are 20° apart, across 180°.',
        ),
      ),
    ),
    card(
      t('At t'),
      results(
        pair(t('component-wise r_t = (1 − t) r0 + t r1'), out.cw),
        pair(t('as a rotation'), out.cwRot),
        pair(t('offset: R_t = exp(t log(R1 R0ᵀ)) R0, as a rotation vector'), out.off),
        pair(t('as a rotation'), out.offRot),
        pair(t('angle between the two results'), out.apart),
      ),
      formula`R(δ) = R_1 R_0ᵀ
              δ = log(R_1 R_0ᵀ)
              R_t = exp(t δ) R_0`,
    ),
    card(
      t('The whole path, t from 0 to 1'),
      results(
        pair(t('component-wise: turned in total'), out.cwTotal),
        pair(t('offset: turned in total'), out.offTotal),
        pair(t('component-wise: angular speed'), out.cwSpeed),
        pair(t('offset: angular speed'), out.offSpeed),
      ),
      kind,
    ),
    sketchCard(
      drawing,
      t(
        'Where R_t takes a unit vector p (perpendicular to the axis of R1 R0ᵀ) as t goes from 0 to 1: component-wise in orange, offset in blue; the large dots are the current t.',
      ),
    ),
  ]);
  return { el, out, kind, drawing };
}

// An angular speed over t: constant when its least and greatest print alike.
function speedText(t, { speedMin, speedMax }, degrees) {
  const [lo, hi] = [formatAngle(speedMin, degrees), formatAngle(speedMax, degrees)];
  return lo === hi ? t('{v} per unit of t, constant', { v: lo }) : t('{lo} to {hi} per unit of t', { lo, hi });
}

function renderPath({ el, out, kind }, path, degrees, t) {
  const [cw, off] = [formatAngle(path.componentWise.turned, degrees), formatAngle(path.offset.turned, degrees)];
  out.cwTotal.textContent = `≈ ${cw}`;
  out.offTotal.textContent = `≈ ${off}`;
  out.cwSpeed.textContent = speedText(t, path.componentWise, degrees);
  out.offSpeed.textContent = speedText(t, path.offset, degrees);
  const k = pathKind(path, degrees);
  const text = {
    same: t(
      'The two methods agree here: r0 and r1 are close enough (and on the same side of 180°) that the straight line between the vectors follows the rotation.',
    ),
    'long-way': t(
      'Component-wise interpolation takes the long way: it turns through {cw} where the shorter arc is {off}. The vectors r0 and r1 lie near opposite ends of the ball of radius 180°, and the straight line between them passes near 0, the identity, instead of across 180°.',
      { cw, off },
    ),
    differ: t(
      'The two methods differ: component-wise turns through {cw} at a varying speed, the offset path turns through {off} at a constant speed.',
      { cw, off },
    ),
  }[k];
  showCase(kind, [k, text]);
  el.dataset.case = k;
}

function renderAt({ el, out, drawing }, { lerp, quats, sketch: items }, x, degrees, t, rl) {
  el.dataset.t = String(x);
  out.cw.textContent = formatAngles(lerp.componentWise, degrees);
  out.cwRot.textContent = rotationText(t, rl, quats.cw, degrees);
  out.off.textContent = formatAngles(lerp.offset, degrees);
  out.offRot.textContent = rotationText(t, rl, quats.off, degrees);
  out.apart.textContent = formatAngle(lerp.apart, degrees);
  drawing.draw(items, { extent: 1.15 });
}
