// The swing–twist split of a rotation about an axis d: q = swing · twist,
// where the twist turns about d and the swing about an axis perpendicular
// to d (how a joint limit treats the bone's own roll apart from where the
// bone points). Singular when the swing is a half turn: then every twist
// fits. Every number comes from the core (rl.playground.swingTwist,
// rl.quatMultiply, rl.rotateVector); the page prints and sketches them.
import { componentRow, errorText, fmt, h, readFields } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { angleText, card, groupLabel, lectureWidget, note, onEdit, outputs, pair, quatFields, quatRow, quatSetting, quatText, redrawOnToggle, results, rotationText, rotvecText, setup, sketch, sketchCard, unitToggle, vectorFields, vectorSetting } from '../lib/lecture.js';
import { WXYZ, XYZ, joinList } from '../lib/settings.js';

registerZh({
  'Swing-twist q {c}': '摆动扭转 q {c}',
  'Swing-twist axis {c}': '摆动扭转 轴 {c}',
  'Swing-twist angles in deg': '摆动扭转 角度用角度制',
  'A rotation and an axis': '一个旋转和一个轴',
  'q (normalised first)': 'q（先单位化）',
  'twist axis d (any non-zero length)': '扭转轴 d（任意非零长度）',
  'q = (½, ½, −½, ½) is a turn by 90° about z followed by 90° about x; with d = z the split finds those two again.':
    'q = (½, ½, −½, ½) 是先绕 z 转 90°、再绕 x 转 90°；取 d = z 时分解会重新找出这两步。',
  'The split': '分解结果',
  'twist = (w, (v · d) d) / ‖(w, v · d)‖': 'twist = (w, (v · d) d) / ‖(w, v · d)‖',
  'twist angle about d': '绕 d 的扭转角',
  'swing = q twist*': 'swing = q twist*',
  'swing angle': '摆动角',
  'swing as a rotation': '摆动作为旋转',
  'check: swing · twist': '验算：swing · twist',
  'The twist keeps the part of q that turns about d: the component of v along d. What is left, q twist*, turns about an axis perpendicular to d: it moves d to q d without spinning about it.':
    '扭转保留 q 中绕 d 转动的部分：v 沿 d 的分量。剩下的 q twist* 绕一根垂直于 d 的轴转动：它把 d 移到 q d，而不绕 d 自旋。',
  'The swing is a half turn: q has no part that turns about d (w = 0 and v · d = 0), so every twist fits and the split is not unique. RotLab returns the identity as the twist and q as the swing.':
    '摆动是半圈旋转：q 没有绕 d 转动的部分（w = 0 且 v · d = 0），所以任何扭转都符合，分解不唯一。RotLab 返回单位旋转作为扭转、q 作为摆动。',
  'The swing is within 1e-7 rad of a half turn: the twist is still determined, but by numbers as small as the distance to the singularity, so it changes fast as q changes.':
    '摆动与半圈旋转相差不到 1e-7 rad：扭转仍然确定，但由与奇异点距离同样小的数决定，所以 q 稍有变化它就变化很快。',
  'q turns about d only: the swing is the identity.': 'q 只绕 d 转动：摆动为单位旋转。',
  'q has no twist about d: it is all swing.': 'q 没有绕 d 的扭转：它完全是摆动。',
  'The axis and where q takes it': '轴以及 q 把它带到哪里',
  'd (grey) and q d (purple): the swing alone takes d there (purple arc). A vector e perpendicular to d, turned by the swing alone (dashed red) and by all of q (solid red): the red arc between them, about q d, is the twist.':
    'd（灰）和 q d（紫）：仅靠摆动就把 d 带到那里（紫色圆弧）。垂直于 d 的向量 e，仅被摆动转动（红色虚线）和被整个 q 转动（红色实线）：两者之间绕 q d 的红色圆弧就是扭转。',
});

const PRESET = { q: { w: '0.5', x: '0.5', y: '-0.5', z: '0.5' }, axis: ['0', '0', '1'] };

export function mountSwingTwist(root, rl, opts = {}) {
  const cfg = setup(opts);
  const { t, degrees: startDegrees, comps, ignored, read, notify } = cfg;
  const readAxis = (text) => {
    const parts = vectorSetting(t, rl.parseNumber)(text);
    rl.quatFromAxisAngle(parts.map((p) => rl.parseNumber(p)), 0); // a zero axis throws the core's message
    return parts;
  };
  const start = { q: read('q', quatSetting(rl, cfg)) || PRESET.q, axis: read('axis', readAxis) || PRESET.axis };
  const state = { degrees: startDegrees, last: null, texts: start };

  const q = quatFields((c) => t('Swing-twist q {c}', { c }), start.q);
  const axis = vectorFields((c) => t('Swing-twist axis {c}', { c }), start.axis);
  const toggle = unitToggle(t, t('Swing-twist angles in deg'), state.degrees);
  const out = outputs('twist', 'twistAngle', 'swing', 'swingAngle', 'swingRot', 'check');
  const caseNote = h('p', { class: 'case', role: 'status' });
  const drawing = sketch(rl, t, t('The axis and where q takes it'), ['a', 'g', 'i']);

  const el = lectureWidget('swingtwist', toggle.el, [
    card(
      t('A rotation and an axis'),
      groupLabel(t('q (normalised first)')),
      quatRow(q, comps),
      groupLabel(t('twist axis d (any non-zero length)')),
      componentRow(axis, XYZ),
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
      caseNote,
      note(t('The twist keeps the part of q that turns about d: the component of v along d. What is left, q twist*, turns about an axis perpendicular to d: it moves d to q d without spinning about it.')),
    ),
    sketchCard(
      drawing,
      t('d (grey) and q d (purple): the swing alone takes d there (purple arc). A vector e perpendicular to d, turned by the swing alone (dashed red) and by all of q (solid red): the red arc between them, about q d, is the twist.'),
    ),
  ]);
  root.append(el);

  function render() {
    const { s, d, qn, check } = state.last;
    const codes = new Set(s.warnings.map((w) => w.code));
    out.twist.textContent = quatText(s.twist, comps);
    out.twistAngle.textContent = angleText(s.twistAngle, state.degrees);
    out.swing.textContent = quatText(s.swing, comps);
    out.swingAngle.textContent = angleText(s.swingAngle, state.degrees);
    out.swingRot.textContent = rotationText(t, rl, s.swing, state.degrees);
    out.check.textContent = quatText(check, comps);
    let kind = 'general';
    if (codes.has('TWIST_UNDEFINED')) kind = 'half-swing';
    else if (codes.has('TWIST_NEAR_UNDEFINED')) kind = 'near-half-swing';
    else if (fmt(s.swingAngle) === '0') kind = 'twist-only';
    else if (fmt(s.twistAngle) === '0') kind = 'swing-only';
    caseNote.dataset.case = kind;
    el.dataset.case = kind;
    caseNote.hidden = kind === 'general';
    caseNote.textContent = {
      general: '',
      'half-swing': t('The swing is a half turn: q has no part that turns about d (w = 0 and v · d = 0), so every twist fits and the split is not unique. RotLab returns the identity as the twist and q as the swing.'),
      'near-half-swing': t('The swing is within 1e-7 rad of a half turn: the twist is still determined, but by numbers as small as the distance to the singularity, so it changes fast as q changes.'),
      'twist-only': t('q turns about d only: the swing is the identity.'),
      'swing-only': t('q has no twist about d: it is all swing.'),
    }[kind];

    // Drawn at unit length: d, and e, the part of (1, 1, 0) (or of (0, 1, 1),
    // when that lies close to d) perpendicular to d; the arcs of the swing
    // (d to q d) and of the twist (swing e to q e, about q d).
    const length = (v) => rl.playground.vectorInfo(v, v).normA;
    const unit = (v) => v.map((x) => x / length(v));
    const ud = unit(d);
    let e = rl.playground.vectorInfo([1, 1, 0], ud).rejection;
    if (length(e) < 0.3) e = rl.playground.vectorInfo([0, 1, 1], ud).rejection;
    const ue = unit(e);
    const qd = rl.rotateVector(qn, ud);
    const se = rl.rotateVector(s.swing, ue);
    const arc = (axis, angle, from, r) => Array.from({ length: 25 }, (_, i) => rl.rodrigues(axis, (angle * i) / 24, from).map((x) => x * r));
    const items = [
      { kind: 'arrow', to: ud, cls: 'g', label: 'd' },
      { kind: 'arrow', to: qd, cls: 'i', label: 'q d' },
      { kind: 'arrow', to: se, cls: 'a', dashed: true },
      { kind: 'arrow', to: rl.rotateVector(qn, ue), cls: 'a', label: 'q e' },
    ];
    const swingAxis = rl.axisAngleFromQuat(s.swing);
    if (kind !== 'twist-only') items.push({ kind: 'path', points: arc(swingAxis.axis, swingAxis.angle, ud, 0.4), cls: 'i' });
    if (kind !== 'swing-only' && kind !== 'half-swing') items.push({ kind: 'path', points: arc(qd, s.twistAngle, se, 0.55), cls: 'a' });
    drawing.draw(items, { extent: 1.1 });
  }

  function update() {
    const v = readFields(WXYZ.map((c) => q[c]), rl.parseNumber, t);
    const d = readFields(axis, rl.parseNumber, t);
    if (!v || !d) return false; // the fields say what is wrong; the last result stays
    const qv = Object.fromEntries(WXYZ.map((c, i) => [c, v[i]]));
    try {
      const s = rl.playground.swingTwist(qv, d);
      state.last = { s, d, qn: rl.quatNormalize(qv), check: rl.quatMultiply(s.swing, s.twist) };
      state.texts = { q: Object.fromEntries(WXYZ.map((c) => [c, q[c].value])), axis: axis.map((f) => f.value) };
    } catch (e) {
      const text = errorText(e, t);
      (/^axis\b/.test(text) ? axis[0] : q[comps[0]]).setError(text);
      return false;
    }
    render();
    return true;
  }

  onEdit([...Object.values(q), ...axis], update, notify);
  redrawOnToggle(toggle, state, render, notify);
  update();

  return {
    el,
    ignored,
    getState() {
      const s = [];
      if (!WXYZ.every((c) => String(state.texts.q[c]).trim() === PRESET.q[c])) s.push(['q', rotvecText(rl, state.texts.q, state.degrees)]);
      const a = joinList(state.texts.axis);
      if (a !== joinList(PRESET.axis)) s.push(['axis', a]);
      if (!state.degrees) s.push(['rad', '']);
      return s;
    },
    destroy() {
      el.remove();
    },
  };
}
