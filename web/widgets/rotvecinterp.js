// Interpolating rotation vectors, the lecture's two ways: component-wise,
// r_t = (1 − t) r0 + t r1, which is a rotation at every t but does not
// follow the rotations (near 180° it can go the long way round), and through
// the offset rotation, R_t = exp(t log(R1 R0ᵀ)) R0, which turns along the
// shorter arc at a constant rate. Every number comes from the core
// (rl.playground.rotvecLerp at t, rl.playground.rotvecPaths for the whole
// path); the page prints and draws them.
import { RAD_TO_DEG, componentRow, errorText, fmt, h, readFields } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { readRotationAs, typedEntries } from '../lib/permalink.js';
import { angleText, angleVecText, card, groupLabel, lectureWidget, note, num, onEdit, outputs, pair, results, retypeOnToggle, rotationText, setup, sketch, sketchCard, unitToggle, vectorFields } from '../lib/lecture.js';
import { XYZ, joinList, ownError } from '../lib/settings.js';

registerZh({
  'Rotvec interpolation r0 {c}': '旋转向量插值 r0 {c}',
  'Rotvec interpolation r1 {c}': '旋转向量插值 r1 {c}',
  'Rotvec interpolation t': '旋转向量插值 t',
  'Rotvec interpolation angles in deg': '旋转向量插值 角度用角度制',
  'Play': '播放',
  'Pause': '暂停',
  'Two rotation vectors': '两个旋转向量',
  'r = θ u: the axis u scaled by the angle θ, in the unit of the toggle. r0 = (0, 0, 170°) and r1 = (0, 0, −170°) are 20° apart, across 180°.':
    'r = θ u：转轴 u 乘以转角 θ，单位随上方开关。r0 = (0, 0, 170°) 与 r1 = (0, 0, −170°) 相差 20°，跨过 180°。',
  'At t': '在 t 处',
  'component-wise r_t = (1 − t) r0 + t r1': '分量插值 r_t = (1 − t) r0 + t r1',
  'as a rotation': '作为旋转',
  'offset: R_t = exp(t log(R1 R0ᵀ)) R0, as a rotation vector': '偏移插值：R_t = exp(t log(R1 R0ᵀ)) R0，写成旋转向量',
  'angle between the two results': '两种结果之间的夹角',
  'The whole path, t from 0 to 1': '整条路径，t 从 0 到 1',
  'component-wise: turned in total': '分量插值：总共转过',
  'offset: turned in total': '偏移插值：总共转过',
  'component-wise: angular speed': '分量插值：角速度',
  'offset: angular speed': '偏移插值：角速度',
  '{lo} to {hi} per unit of t': '每单位 t {lo} 到 {hi}',
  '{v} per unit of t, constant': '每单位 t {v}，恒定',
  'The two methods agree here: r0 and r1 are close enough (and on the same side of 180°) that the straight line between the vectors follows the rotation.':
    '这里两种方法一致：r0 和 r1 足够接近（且在 180° 的同一侧），向量间的直线恰好跟随旋转。',
  'Component-wise interpolation takes the long way: it turns through {cw} where the shorter arc is {off}. The vectors r0 and r1 lie near opposite ends of the ball of radius 180°, and the straight line between them passes near 0, the identity, instead of across 180°.':
    '分量插值走了远路：它转过 {cw}，而较短的弧只有 {off}。向量 r0 和 r1 位于半径 180° 的球的两端附近，它们之间的直线经过 0（单位旋转）附近，而不是跨过 180°。',
  'The two methods differ: component-wise turns through {cw} at a varying speed, the offset path turns through {off} at a constant speed.':
    '两种方法不同：分量插值以变化的速度转过 {cw}，偏移插值以恒定速度转过 {off}。',
  'The path of a point': '一个点的路径',
  'Where R_t takes a unit vector p (perpendicular to the axis of R1 R0ᵀ) as t goes from 0 to 1: component-wise in orange, offset in blue; the large dots are the current t.':
    't 从 0 到 1 时 R_t 把单位向量 p（垂直于 R1 R0ᵀ 的转轴）带到哪里：分量插值为橙色，偏移插值为蓝色；大圆点是当前的 t。',
  't must be a number from 0 to 1': 't 必须是 0 到 1 之间的数',
});

const PRESET = { from: ['0', '0', '170'], to: ['0', '0', '-170'], t: 0.5 };
const SAMPLES = 128;

export function mountRotvecInterp(root, rl, opts = {}) {
  const { t, degrees: startDegrees, order, ignored, read, notify } = setup(opts);
  const toDisplay = (x) => num(startDegrees ? x * RAD_TO_DEG : x);
  // A rotation setting as three field texts: rotvec:x,y,z as typed, any
  // other text the core reads (lib/permalink.js readRotation, three bare
  // components too) as its rotation vector from the core.
  const readEnd = (text) => {
    const { input, text: read } = readRotationAs('rotvec', text, rl, { degrees: startDegrees, order });
    const parts = input.rotvec && typedEntries(read, ['rotvec'], 3);
    return parts || rl.analyze(input).rotvec.map(toDisplay);
  };
  const readT = (text) => {
    const v = rl.parseNumber(text);
    if (!(v >= 0 && v <= 1)) throw ownError(t('t must be a number from 0 to 1'));
    return v;
  };
  const start = { from: read('from', readEnd) || PRESET.from, to: read('to', readEnd) || PRESET.to, t: read('t', readT) };
  const state = { degrees: startDegrees, t: start.t === undefined ? PRESET.t : start.t, path: null, texts: { from: start.from, to: start.to }, playing: false, frame: 0 };
  const unit = () => (state.degrees ? 'deg' : 'rad');

  const r0 = vectorFields((c) => t('Rotvec interpolation r0 {c}', { c }), start.from);
  const r1 = vectorFields((c) => t('Rotvec interpolation r1 {c}', { c }), start.to);
  const toggle = unitToggle(t, t('Rotvec interpolation angles in deg'), state.degrees);
  const slider = h('input', { type: 'range', min: '0', max: '1', step: '0.01', value: String(state.t), 'aria-label': t('Rotvec interpolation t') });
  const tText = h('output', { class: 't-value' });
  const play = h('button', { type: 'button', class: 'play', text: t('Play') });
  const out = outputs('cw', 'cwRot', 'off', 'offRot', 'apart', 'cwTotal', 'offTotal', 'cwSpeed', 'offSpeed');
  const verdict = h('p', { class: 'case', role: 'status' });
  const drawing = sketch(rl, t, t('The path of a point'), ['h', 'c']);

  const el = lectureWidget('rotvecinterp', [toggle.el, h('label', { class: 't-control' }, 't ', slider, tText), play], [
    card(
      t('Two rotation vectors'),
      groupLabel('r0'),
      componentRow(r0, XYZ),
      groupLabel('r1'),
      componentRow(r1, XYZ),
      note(t('r = θ u: the axis u scaled by the angle θ, in the unit of the toggle. r0 = (0, 0, 170°) and r1 = (0, 0, −170°) are 20° apart, across 180°.')),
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
      h('p', { class: 'formula', text: 'R(δ) = R1 R0ᵀ,  δ = log(R1 R0ᵀ)\nR_t = exp(t δ) R0' }),
    ),
    card(
      t('The whole path, t from 0 to 1'),
      results(
        pair(t('component-wise: turned in total'), out.cwTotal),
        pair(t('offset: turned in total'), out.offTotal),
        pair(t('component-wise: angular speed'), out.cwSpeed),
        pair(t('offset: angular speed'), out.offSpeed),
      ),
      verdict,
    ),
    sketchCard(drawing, t('Where R_t takes a unit vector p (perpendicular to the axis of R1 R0ᵀ) as t goes from 0 to 1: component-wise in orange, offset in blue; the large dots are the current t.')),
  ]);
  root.append(el);

  // Both methods over t, from the core: the angle each turns, its speed
  // and the path of the probe R_t p.
  const samplePath = (v0, v1) => ({ v0, v1, ...rl.playground.rotvecPaths(v0, v1, { samples: SAMPLES + 1 }) });

  const speedText = ({ speedMin, speedMax }) => {
    // The same speed to the printed digits: constant.
    const a = angleText(speedMin, state.degrees);
    const b = angleText(speedMax, state.degrees);
    return a === b ? t('{v} per unit of t, constant', { v: a }) : t('{lo} to {hi} per unit of t', { lo: a, hi: b });
  };

  function renderPath() {
    const { componentWise: cwPath, offset: offPath } = state.path;
    out.cwTotal.textContent = `≈ ${angleText(cwPath.turned, state.degrees)}`;
    out.offTotal.textContent = `≈ ${angleText(offPath.turned, state.degrees)}`;
    out.cwSpeed.textContent = speedText(cwPath);
    out.offSpeed.textContent = speedText(offPath);
    const cw = angleText(cwPath.turned, state.degrees);
    const off = angleText(offPath.turned, state.degrees);
    let kind = 'same';
    // The long way: component-wise turns more than a quarter turn further.
    if (cw !== off) kind = cwPath.turned > offPath.turned + Math.PI / 2 ? 'long-way' : 'differ';
    verdict.dataset.case = kind;
    el.dataset.case = kind;
    verdict.textContent = {
      same: t('The two methods agree here: r0 and r1 are close enough (and on the same side of 180°) that the straight line between the vectors follows the rotation.'),
      'long-way': t('Component-wise interpolation takes the long way: it turns through {cw} where the shorter arc is {off}. The vectors r0 and r1 lie near opposite ends of the ball of radius 180°, and the straight line between them passes near 0, the identity, instead of across 180°.', { cw, off }),
      differ: t('The two methods differ: component-wise turns through {cw} at a varying speed, the offset path turns through {off} at a constant speed.', { cw, off }),
    }[kind];
  }

  function renderT() {
    const p = state.path;
    const s = rl.playground.rotvecLerp(p.v0, p.v1, state.t);
    const q = { cw: rl.quatFromRotvec(s.componentWise), off: rl.quatFromRotvec(s.offset) };
    tText.textContent = fmt(state.t, 2);
    el.dataset.t = String(state.t);
    out.cw.textContent = angleVecText(s.componentWise, state.degrees);
    out.cwRot.textContent = rotationText(t, rl, q.cw, state.degrees);
    out.off.textContent = angleVecText(s.offset, state.degrees);
    out.offRot.textContent = rotationText(t, rl, q.off, state.degrees);
    out.apart.textContent = angleText(s.apart, state.degrees);
    const items = [];
    for (const [k, path, cls] of [['cw', p.componentWise, 'h'], ['off', p.offset, 'c']]) {
      items.push({ kind: 'path', points: path.points, cls });
      items.push({ kind: 'dot', at: rl.rotateVector(q[k], p.probe), cls });
    }
    items.push({ kind: 'dot', at: p.offset.points[0], cls: 'd', r: 2.5, label: 'R0 p' });
    items.push({ kind: 'dot', at: p.offset.points[SAMPLES], cls: 'd', r: 2.5, label: 'R1 p' });
    drawing.draw(items, { extent: 1.15 });
  }

  function update() {
    const v0 = readFields(r0, (x) => rl.parseAngle(x, unit()), t);
    const v1 = readFields(r1, (x) => rl.parseAngle(x, unit()), t);
    if (!v0 || !v1) return false; // the fields say what is wrong; the last result stays
    try {
      state.path = samplePath(v0, v1);
      state.texts = { from: r0.map((f) => f.value), to: r1.map((f) => f.value) };
    } catch (e) {
      r0[0].setError(errorText(e, t));
      return false;
    }
    renderPath();
    renderT();
    return true;
  }

  function tick(now) {
    if (!state.playing) return;
    if (!el.isConnected) {
      state.playing = false;
      return;
    }
    const dt = state.lastTime ? (now - state.lastTime) / 4000 : 0; // 4 s from 0 to 1
    state.lastTime = now;
    state.t = state.t + dt > 1 ? 0 : state.t + dt;
    slider.value = String(state.t);
    if (state.path) renderT();
    state.frame = requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    state.playing = on;
    play.textContent = on ? t('Pause') : t('Play');
    play.setAttribute('aria-pressed', String(on));
    if (on) {
      state.lastTime = null;
      state.frame = requestAnimationFrame(tick);
    } else {
      cancelAnimationFrame(state.frame);
      notify();
    }
  }

  onEdit([...r0, ...r1], update, notify);
  slider.addEventListener('input', () => {
    state.t = Number(slider.value);
    if (state.path) renderT();
    notify();
  });
  play.addEventListener('click', () => setPlaying(!state.playing));
  toggle.input.addEventListener('change', () => {
    retypeOnToggle(rl, t, toggle, state, [r0, r1]);
    if (!update() && state.path) {
      renderPath();
      renderT();
    }
    notify();
  });
  update();

  return {
    el,
    ignored,
    getState() {
      const s = [];
      const preset = (k) => (state.degrees ? joinList(PRESET[k]) : null);
      for (const k of ['from', 'to']) {
        const text = joinList(state.texts[k]);
        if (text !== preset(k)) s.push([k, `rotvec:${text}`]);
      }
      if (state.t !== PRESET.t) s.push(['t', num(state.t)]);
      if (!state.degrees) s.push(['rad', '']);
      return s;
    },
    destroy() {
      state.playing = false;
      cancelAnimationFrame(state.frame);
      el.remove();
    },
  };
}
