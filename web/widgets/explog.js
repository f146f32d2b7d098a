// The exponential and logarithm maps between rotation vectors and
// rotations, both ways the lecture writes them: r → [r]× → R = exp([r]×)
// (Rodrigues' formula) and back by log, and q = exp(r/2) for unit
// quaternions with the half angle, back by 2 log q. At 180° the log is
// two-valued: r and −r are the same half turn. Every exp and log comes from
// the core (rl.playground.so3Exp, so3Log, quatExp, quatLog); the page lays
// out [r]×, halves r and prints.
import { componentRow, errorText, fmt, fmtVec, h, readFields } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { angleText, angleVecText, card, lectureWidget, matBlock, note, onEdit, outputs, pair, quatText, results, retypeOnToggle, setup, unitToggle, vectorFields, vectorSetting } from '../lib/lecture.js';
import { XYZ, joinList } from '../lib/settings.js';

registerZh({
  'Exp-log r {c}': '指数对数 r {c}',
  'Exp-log angles in deg': '指数对数 角度用角度制',
  'A rotation vector r': '旋转向量 r',
  'r = θ u, in the unit of the toggle: its length is the angle, its direction the axis. Try (0, 0, 180) for the half turn and (0, 0, 270) for a vector longer than 180°.':
    'r = θ u，单位随上方开关：长度是转角，方向是转轴。试试 (0, 0, 180) 看半圈旋转，(0, 0, 270) 看长于 180° 的向量。',
  'exp: r → [r]× → R': 'exp：r → [r]× → R',
  '[r]× (radians: exp needs them)': '[r]×（弧度：exp 需要弧度）',
  'R = exp([r]×)': 'R = exp([r]×)',
  'log: R → r': 'log：R → r',
  'log R, as a rotation vector': 'log R，写成旋转向量',
  'as a matrix: [log R]×': '写成矩阵：[log R]×',
  'log R gives r back.': 'log R 还原出 r。',
  'log R is not r: log returns the rotation vector of length at most 180°, and r is longer. Both are the same rotation: they differ by a whole turn, 360°, about the axis.':
    'log R 不等于 r：log 返回长度不超过 180° 的旋转向量，而 r 更长。两者是同一个旋转：它们绕转轴相差整整一圈 360°。',
  'θ = 180°: log is two-valued. r and −r are the same half turn, so log R could return either; RotLab returns {r}, and R alone cannot say which one was typed.':
    'θ = 180°：log 有两个值。r 和 −r 是同一个半圈旋转，所以 log R 返回哪一个都对；RotLab 返回 {r}，单凭 R 无法知道输入的是哪一个。',
  'θ = 0: R = I and log R = 0.': 'θ = 0：R = I，log R = 0。',
  'Quaternions: the half angle': '四元数：半角',
  'v = r / 2 (radians)': 'v = r / 2（弧度）',
  'q = exp(v) = (cos ‖v‖, sin ‖v‖ v/‖v‖)': 'q = exp(v) = (cos ‖v‖, sin ‖v‖ v/‖v‖)',
  '2 log q': '2 log q',
  '−q (the same rotation)': '−q（同一个旋转）',
  '2 log(−q)': '2 log(−q)',
  'q = exp(r/2) turns by θ = ‖r‖: a unit quaternion holds the half angle, q = (cos θ/2, u sin θ/2). q and −q are the same rotation; their logs differ by 180° along the axis, so 2 log q and 2 log(−q) differ by a whole turn.':
    'q = exp(r/2) 转过 θ = ‖r‖：单位四元数存的是半角，q = (cos θ/2, u sin θ/2)。q 和 −q 是同一个旋转；它们的对数沿转轴相差 180°，所以 2 log q 与 2 log(−q) 相差整整一圈。',
  'At 180° q = (0, u) and −q = (0, −u): 2 log q = θ u and 2 log(−q) = −θ u, the two values of the log.':
    '在 180° 处 q = (0, u)，−q = (0, −u)：2 log q = θ u，2 log(−q) = −θ u，正是 log 的两个值。',
});

const PRESET = ['0', '0', '90'];

// [r]×, the cross-product matrix of r: notation, the components of r put
// where [r]× w = r × w needs them.
const hat = ([x, y, z]) => [
  [0, -z, y],
  [z, 0, -x],
  [-y, x, 0],
];

export function mountExpLog(root, rl, opts = {}) {
  const { t, degrees: startDegrees, comps, ignored, read, notify } = setup(opts);
  const start = read('r', vectorSetting(t, (p) => rl.parseAngle(p, startDegrees ? 'deg' : 'rad'))) || PRESET;
  const state = { degrees: startDegrees, last: null, texts: start };
  const unit = () => (state.degrees ? 'deg' : 'rad');

  const r = vectorFields((c) => t('Exp-log r {c}', { c }), start);
  const toggle = unitToggle(t, t('Exp-log angles in deg'), state.degrees);
  const out = outputs('theta', 'logR', 'v', 'q', 'twoLog', 'minusQ', 'twoLogMinus');
  const boxes = { hat: h('div'), R: h('div'), logHat: h('div') };
  const logNote = h('p', { class: 'case', role: 'status' });
  const quatNote = h('p', { class: 'note' });

  const el = lectureWidget('explog', toggle.el, [
    card(
      t('A rotation vector r'),
      componentRow(r, XYZ),
      results(pair('θ = ‖r‖', out.theta)),
      note(t('r = θ u, in the unit of the toggle: its length is the angle, its direction the axis. Try (0, 0, 180) for the half turn and (0, 0, 270) for a vector longer than 180°.')),
    ),
    card(
      t('exp: r → [r]× → R'),
      h('h4', { text: t('[r]× (radians: exp needs them)') }),
      boxes.hat,
      h('h4', { class: 'spaced', text: t('R = exp([r]×)') }),
      boxes.R,
      h('p', { class: 'formula', text: 'exp([r]×) = I + [r]× + ½ [r]×² + …\n= I + sin θ [u]× + (1 − cos θ) [u]×²' }),
    ),
    card(t('log: R → r'), results(pair(t('log R, as a rotation vector'), out.logR)), h('h4', { class: 'spaced', text: t('as a matrix: [log R]×') }), boxes.logHat, logNote),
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
  root.append(el);

  // Two vectors are "the same" when they print the same.
  const samePrinted = (a, b) => a.every((x, i) => fmt(x) === fmt(b[i]));

  function render() {
    const { v, R, log, q, twoLog, twoLogMinus, minusQ, theta } = state.last;
    const codes = new Set(log.warnings.map((w) => w.code));
    out.theta.textContent = angleText(theta, state.degrees);
    boxes.hat.replaceChildren(matBlock(hat(v)));
    boxes.R.replaceChildren(matBlock(R));
    out.logR.textContent = angleVecText(log.rotvec, state.degrees);
    boxes.logHat.replaceChildren(matBlock(log.hat));
    let kind = 'same';
    if (codes.has('LOG_HALF_TURN')) kind = 'half-turn';
    else if (fmt(theta) === '0') kind = 'identity';
    else if (!samePrinted(log.rotvec, v)) kind = 'wrapped';
    logNote.dataset.case = kind;
    el.dataset.case = kind;
    logNote.textContent = {
      same: t('log R gives r back.'),
      identity: t('θ = 0: R = I and log R = 0.'),
      wrapped: t('log R is not r: log returns the rotation vector of length at most 180°, and r is longer. Both are the same rotation: they differ by a whole turn, 360°, about the axis.'),
      'half-turn': t('θ = 180°: log is two-valued. r and −r are the same half turn, so log R could return either; RotLab returns {r}, and R alone cannot say which one was typed.', { r: angleVecText(log.rotvec, state.degrees) }),
    }[kind];
    out.v.textContent = fmtVec(state.last.half);
    out.q.textContent = quatText(q, comps);
    out.twoLog.textContent = angleVecText(twoLog, state.degrees);
    out.minusQ.textContent = quatText(minusQ, comps);
    out.twoLogMinus.textContent = angleVecText(twoLogMinus, state.degrees);
    quatNote.textContent =
      t('q = exp(r/2) turns by θ = ‖r‖: a unit quaternion holds the half angle, q = (cos θ/2, u sin θ/2). q and −q are the same rotation; their logs differ by 180° along the axis, so 2 log q and 2 log(−q) differ by a whole turn.') +
      (kind === 'half-turn' ? ` ${t('At 180° q = (0, u) and −q = (0, −u): 2 log q = θ u and 2 log(−q) = −θ u, the two values of the log.')}` : '');
  }

  function update() {
    const v = readFields(r, (x) => rl.parseAngle(x, unit()), t);
    if (!v) return false; // the fields say what is wrong; the last result stays
    try {
      const R = rl.playground.so3Exp(v);
      // The half angle: q = exp(r/2), as the lecture writes it.
      const half = v.map((x) => x / 2);
      const q = rl.playground.quatExp(half);
      const minusQ = { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
      const double = (w) => w.map((x) => 2 * x);
      state.last = {
        v,
        R,
        half,
        q,
        minusQ,
        log: rl.playground.so3Log(R),
        twoLog: double(rl.playground.quatLog(q)),
        twoLogMinus: double(rl.playground.quatLog(minusQ)),
        theta: rl.playground.vectorInfo(v, v).normA,
      };
      state.texts = r.map((f) => f.value);
    } catch (e) {
      r[0].setError(errorText(e, t));
      return false;
    }
    render();
    return true;
  }

  onEdit(r, update, notify);
  toggle.input.addEventListener('change', () => {
    retypeOnToggle(rl, t, toggle, state, [r]);
    if (!update() && state.last) render();
    notify();
  });
  update();

  return {
    el,
    ignored,
    getState() {
      const s = [];
      const text = joinList(state.texts);
      if (!state.degrees || text !== joinList(PRESET)) s.push(['r', text]);
      if (!state.degrees) s.push(['rad', '']);
      return s;
    },
    destroy() {
      el.remove();
    },
  };
}
