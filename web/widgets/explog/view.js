// The exp-log widget's view: r typed as three angle fields, exp([r]×) and
// the log back, the half angle of the quaternion, from the model
// (./model.js), with the case the log is in.
import './zh.js';
import { h } from '../../lib/dom.js';
import { card, caseNote, matBlock, mounted, note, outputs, pair, results, showCase, widgetLayout } from '../../kit/cards.js';
import { XYZ } from '../../kit/constants.js';
import { follow, unitToggle } from '../../kit/controls.js';
import { componentRow, readFields, showError, vectorFields } from '../../kit/fields.js';
import { angleSettingText, formatAngle, formatAngles, formatQuat, formatVector } from '../../kit/format.js';
import { formula } from '../../kit/math.js';
import { widgetState } from '../../kit/state.js';
import { compute, startState, stateOf } from './model.js';

export function mountExpLog(root, rl, opts = {}) {
  const cfg = widgetState(opts);
  const { t } = cfg;
  // texts: the field texts of the last result shown (what getState writes).
  const state = { degrees: cfg.degrees, last: null, texts: startState(rl, cfg) };
  // Angles read in the unit shown; written again with all their digits.
  const angle = { parse: (x) => rl.parseAngle(x, state.degrees ? 'deg' : 'rad'), show: (x) => angleSettingText(x, state.degrees) };
  const r = vectorFields((c) => t('Exp-log r {c}', { c }), state.texts, angle);
  const unit = unitToggle(t, t('Exp-log angles in deg'), state.degrees);
  const view = layout(t, r, unit);
  root.append(view.el);
  const getState = () => stateOf(state.texts, state.degrees);

  const update = () => {
    const v = readFields(r, t);
    if (!v) return false; // the fields say what is wrong; the last result stays
    const result = compute(rl, v);
    if (!result.ok) return (showError(r[0], result.error, t), false);
    state.last = result;
    state.texts = r.map((f) => f.text);
    render(view, result, state.degrees, cfg.comps, t);
    return true;
  };
  const redraw = () => !update() && state.last && render(view, state.last, state.degrees, cfg.comps, t); // the last result, in the new unit
  follow(cfg, { fields: r, unit, angleFields: r, state, update, redraw, getState });
  return mounted(view.el, cfg, getState);
}

// The widget's element and the places its results go.
function layout(t, r, unit) {
  const out = outputs('theta', 'logR', 'v', 'q', 'twoLog', 'minusQ', 'twoLogMinus');
  const boxes = { hat: h('div'), R: h('div'), logHat: h('div') };
  const logNote = caseNote();
  const quatNote = note('');
  const el = widgetLayout('explog', unit.el, [
    card(
      t('A rotation vector r'),
      componentRow(r, XYZ),
      results(pair('θ = ‖r‖', out.theta)),
      note(
        t(
          'r = θ u, in the unit of the toggle: its length is the angle, its direction the axis. Try (0, 0, 180) for the half turn and (0, 0, 270) for a vector longer than 180°.',
        ),
      ),
    ),
    card(
      t('exp: r → [r]× → R'),
      h('h4', { text: t('[r]× (radians: exp needs them)') }),
      boxes.hat,
      h('h4', { class: 'spaced', text: t('R = exp([r]×)') }),
      boxes.R,
      formula`exp([r]_×) = I + [r]_× + frac{1}{2} [r]_×^2 + …
              = I + sin θ [u]_× + (1 − cos θ) [u]_×^2`,
    ),
    card(
      t('log: R → r'),
      results(pair(t('log R, as a rotation vector'), out.logR)),
      h('h4', { class: 'spaced', text: t('as a matrix: [log R]×') }),
      boxes.logHat,
      logNote,
    ),
    card(
      t('Quaternions: the half angle'),
      results(
        pair(t('v = r / 2 (radians)'), out.v),
        pair(t('q = exp(v) = (cos ‖v‖, sin ‖v‖ v/‖v‖)'), out.q),
        pair(t('2 log q'), out.twoLog),
        pair(t('−q (the same rotation)'), out.minusQ),
        pair(t('2 log(−q)'), out.twoLogMinus),
      ),
      quatNote,
    ),
  ]);
  return { el, out, boxes, logNote, quatNote };
}

// The sentence for each case of the model (./model.js kindOf).
function explain(t, kind, log, degrees) {
  return {
    same: t('log R gives r back.'),
    identity: t('θ = 0: R = I and log R = 0.'),
    wrapped: t(
      'log R is not r: log returns the rotation vector of length at most 180°, and r is longer. Both are the same rotation: they differ by a whole turn, 360°, about the axis.',
    ),
    'half-turn': t(
      'θ = 180°: log is two-valued. r and −r are the same half turn, so log R could return either; RotLab returns {r}, and R alone cannot say which one was typed.',
      { r: formatAngles(log.rotvec, degrees) },
    ),
  }[kind];
}

function render({ el, out, boxes, logNote, quatNote }, last, degrees, comps, t) {
  out.theta.textContent = formatAngle(last.theta, degrees);
  boxes.hat.replaceChildren(matBlock(last.hat));
  boxes.R.replaceChildren(matBlock(last.R));
  out.logR.textContent = formatAngles(last.log.rotvec, degrees);
  boxes.logHat.replaceChildren(matBlock(last.log.hat));
  showCase(logNote, [last.kind, explain(t, last.kind, last.log, degrees)]);
  el.dataset.case = last.kind;
  out.v.textContent = formatVector(last.half);
  out.q.textContent = formatQuat(last.q, comps);
  out.twoLog.textContent = formatAngles(last.twoLog, degrees);
  out.minusQ.textContent = formatQuat(last.minusQ, comps);
  out.twoLogMinus.textContent = formatAngles(last.twoLogMinus, degrees);
  const halfTurn =
    last.kind === 'half-turn'
      ? ` ${t('At 180° q = (0, u) and −q = (0, −u): 2 log q = θ u and 2 log(−q) = −θ u, the two values of the log.')}`
      : '';
  quatNote.textContent =
    t(
      'q = exp(r/2) turns by θ = ‖r‖: a unit quaternion holds the half angle, q = (cos θ/2, u sin θ/2). q and −q are the same rotation; their logs differ by 180° along the axis, so 2 log q and 2 log(−q) differ by a whole turn.',
    ) + halfTurn;
}
