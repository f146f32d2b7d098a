// Angular velocity from two orientations a time step apart: the constant
// ω that turns q0 into q1 in dt, in world axes (q1 = exp(ω dt / 2) q0) and
// in the object's own axes (q1 = q0 exp(ω_b dt / 2), ω_b = R0ᵀ ω). Every
// number comes from the core (rl.playground.angularVelocity, rl.quatMultiply,
// rl.rotateVector); the page prints and sketches them.
import { RAD_TO_DEG, errorText, field, fmt, fmtVec, h, readFields } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { angleText, card, groupLabel, lectureWidget, note, onEdit, outputs, pair, quatFields, quatRow, quatSetting, quatText, redrawOnToggle, results, rotvecText, setup, sketch, sketchCard, unitToggle } from '../lib/lecture.js';
import { WXYZ, ownError } from '../lib/settings.js';

registerZh({
  'Angular velocity q0 {c}': '角速度 q0 {c}',
  'Angular velocity q1 {c}': '角速度 q1 {c}',
  'Angular velocity dt': '角速度 dt',
  'Angular velocity angles in deg': '角速度 角度用角度制',
  'Two orientations and a time step': '两个朝向与一个时间步长',
  'q0 (at time 0)': 'q0（时刻 0）',
  'q1 (at time dt)': 'q1（时刻 dt）',
  'dt (seconds)': 'dt（秒）',
  'Quaternions need not be unit: they are normalised. Fields take expressions: sqrt(1/2), cos(pi/8).':
    '四元数不必是单位四元数：会先单位化。输入框接受表达式：sqrt(1/2)、cos(pi/8)。',
  'In world axes': '世界坐标系下',
  'In the object’s axes': '物体坐标系下',
  'Δq = q1 q0* (the turn, in world axes)': 'Δq = q1 q0*（这次转动，世界坐标轴）',
  'ω = 2 log(q1 q0*) / dt': 'ω = 2 log(q1 q0*) / dt',
  'Δq = q0* q1 (the turn, in the object’s axes)': 'Δq = q0* q1（这次转动，物体坐标轴）',
  'ω_b = 2 log(q0* q1) / dt': 'ω_b = 2 log(q0* q1) / dt',
  'check: R0ᵀ ω': '验算：R0ᵀ ω',
  'angle turned θ': '转过的角度 θ',
  'speed ‖ω‖ = θ / dt': '角速率 ‖ω‖ = θ / dt',
  'The same turn, two descriptions: ω is the axis in fixed world axes, ω_b the same axis seen from the object at q0, so ω_b = R0ᵀ ω. They are equal only when R0 leaves ω where it is.':
    '同一次转动，两种描述：ω 是固定世界坐标轴中的转轴，ω_b 是在 q0 处从物体看到的同一个转轴，所以 ω_b = R0ᵀ ω。只有当 R0 不改变 ω 时两者才相等。',
  'q0 · q1 < 0: q1 lies on the far side of the 4D sphere. −q1 is the same orientation, and the shorter arc goes to it, so ω is the smaller turn.':
    'q0 · q1 < 0：q1 在四维球面的另一侧。−q1 是同一个朝向，较短的弧通向它，所以 ω 对应较小的转动。',
  'θ = 180°: both ways round are equally short, so the direction of ω is decided by rounding; a smaller dt (more frames) avoids it.':
    'θ = 180°：两个方向一样短，所以 ω 的方向由舍入决定；更小的 dt（更多帧）可以避免。',
  'q0 and q1 are the same orientation: ω = 0.': 'q0 和 q1 是同一个朝向：ω = 0。',
  'The frames and ω': '坐标架与 ω',
  'The object’s axes at q0 (left) and at q1 (right): x red, y green, z blue; between them ω in world axes (purple), the axis the object turns about.':
    '物体在 q0（左）和 q1（右）时的坐标轴：x 红、y 绿、z 蓝；中间是世界坐标系下的 ω（紫色），即物体绕着转动的轴。',
  'dt must be a positive number of seconds': 'dt 必须是正的秒数',
});

const HALF = 'sqrt(1/2)';
const PRESET = { from: { w: HALF, x: HALF, y: '0', z: '0' }, to: { w: '0.5', x: '0.5', y: '0.5', z: '0.5' }, dt: '0.5' };
const column = (m, j) => [m[0][j], m[1][j], m[2][j]];

export function mountAngVel(root, rl, opts = {}) {
  const cfg = setup(opts);
  const { t, degrees: startDegrees, comps, ignored, read, notify } = cfg;
  const readEnd = quatSetting(rl, cfg);
  const readDt = (text) => {
    if (!(rl.parseNumber(text) > 0)) throw ownError(t('dt must be a positive number of seconds'));
    return String(text).trim();
  };
  const start = { from: read('from', readEnd) || PRESET.from, to: read('to', readEnd) || PRESET.to, dt: read('dt', readDt) || PRESET.dt };
  const state = { degrees: startDegrees, last: null, texts: start };

  const q0 = quatFields((c) => t('Angular velocity q0 {c}', { c }), start.from);
  const q1 = quatFields((c) => t('Angular velocity q1 {c}', { c }), start.to);
  const dt = field(t('Angular velocity dt'), { value: start.dt });
  const toggle = unitToggle(t, t('Angular velocity angles in deg'), state.degrees);
  const out = outputs('dqWorld', 'world', 'dqBody', 'body', 'check', 'angle', 'speed');
  const caseNote = h('p', { class: 'case', role: 'status' });
  const drawing = sketch(rl, t, t('The frames and ω'), ['a', 'b', 'c', 'i']);

  const el = lectureWidget('angvel', toggle.el, [
    card(
      t('Two orientations and a time step'),
      groupLabel(t('q0 (at time 0)')),
      quatRow(q0, comps),
      groupLabel(t('q1 (at time dt)')),
      quatRow(q1, comps),
      groupLabel(t('dt (seconds)')),
      dt.el,
      note(t('Quaternions need not be unit: they are normalised. Fields take expressions: sqrt(1/2), cos(pi/8).')),
    ),
    card(
      t('In world axes'),
      results(pair(t('Δq = q1 q0* (the turn, in world axes)'), out.dqWorld), pair(t('ω = 2 log(q1 q0*) / dt'), out.world), pair(t('angle turned θ'), out.angle), pair(t('speed ‖ω‖ = θ / dt'), out.speed)),
      h('h3', { class: 'spaced', text: t('In the object’s axes') }),
      results(pair(t('Δq = q0* q1 (the turn, in the object’s axes)'), out.dqBody), pair(t('ω_b = 2 log(q0* q1) / dt'), out.body), pair(t('check: R0ᵀ ω'), out.check)),
      caseNote,
    ),
    sketchCard(
      drawing,
      t('The object’s axes at q0 (left) and at q1 (right): x red, y green, z blue; between them ω in world axes (purple), the axis the object turns about.'),
      t('The same turn, two descriptions: ω is the axis in fixed world axes, ω_b the same axis seen from the object at q0, so ω_b = R0ᵀ ω. They are equal only when R0 leaves ω where it is.'),
    ),
  ]);
  root.append(el);

  const rate = (v) => `${state.degrees ? `(${v.map((x) => fmt(x * RAD_TO_DEG, 4)).join(', ')})°/s` : `${fmtVec(v)} rad/s`}`;

  function render() {
    const { a, b, w, dqWorld, dqBody, check, speed } = state.last;
    out.dqWorld.textContent = quatText(dqWorld, comps);
    out.world.textContent = rate(w.world);
    out.angle.textContent = angleText(w.angle, state.degrees);
    out.speed.textContent = state.degrees ? `${fmt(speed * RAD_TO_DEG, 4)}°/s` : `${fmt(speed, 6)} rad/s`;
    out.dqBody.textContent = quatText(dqBody, comps);
    out.body.textContent = rate(w.body);
    out.check.textContent = rate(check);
    const codes = new Set(w.warnings.map((x) => x.code));
    let kind = 'general';
    if (codes.has('VELOCITY_HALF_TURN')) kind = 'half-turn';
    else if (fmt(w.angle) === '0') kind = 'still';
    else if (dqWorld.w < 0) kind = 'far-side';
    caseNote.dataset.case = kind;
    el.dataset.case = kind;
    caseNote.textContent = {
      general: '',
      still: t('q0 and q1 are the same orientation: ω = 0.'),
      'far-side': t('q0 · q1 < 0: q1 lies on the far side of the 4D sphere. −q1 is the same orientation, and the shorter arc goes to it, so ω is the smaller turn.'),
      'half-turn': t('θ = 180°: both ways round are equally short, so the direction of ω is decided by rounding; a smaller dt (more frames) avoids it.'),
    }[kind];
    caseNote.hidden = kind === 'general';
    // The two frames side by side (their places are only for the drawing:
    // both turn about the same point), ω between them.
    const R0 = rl.matrixFromQuat(a);
    const R1 = rl.matrixFromQuat(b);
    const items = [];
    for (const [R, x, label] of [[R0, -1.3, 'R0'], [R1, 1.3, 'R1']]) {
      const o = [x, 0, 0];
      ['a', 'b', 'c'].forEach((cls, j) => items.push({ kind: 'arrow', from: o, to: column(R, j).map((v, i) => v + o[i]), cls }));
      items.push({ kind: 'dot', at: o, cls: 'd', r: 2.5, label, below: true });
    }
    // ω at unit length: the sketch shows its direction; its size is printed.
    if (speed > 0) items.push({ kind: 'arrow', to: w.world.map((x) => x / speed), cls: 'i', label: 'ω' });
    drawing.draw(items, { axes: false });
  }

  function update() {
    const toQuat = (vals) => vals && Object.fromEntries(WXYZ.map((c, i) => [c, vals[i]]));
    const a = toQuat(readFields(WXYZ.map((c) => q0[c]), rl.parseNumber, t));
    const b = toQuat(readFields(WXYZ.map((c) => q1[c]), rl.parseNumber, t));
    const step = readFields([dt], rl.parseNumber, t);
    if (!a || !b || !step) return false; // the fields say what is wrong; the last result stays
    let w;
    try {
      w = rl.playground.angularVelocity(a, b, step[0]);
    } catch (e) {
      const text = errorText(e, t);
      // The core names the argument: q0, q1 or dt.
      (/^dt\b/.test(text) ? dt : /^q1\b/.test(text) ? q1[comps[0]] : q0[comps[0]]).setError(text);
      return false;
    }
    const qa = rl.quatNormalize(a);
    const qb = rl.quatNormalize(b);
    state.last = {
      a: qa,
      b: qb,
      w,
      dqWorld: rl.quatMultiply(qb, rl.quatConjugate(qa)),
      dqBody: rl.quatMultiply(rl.quatConjugate(qa), qb),
      check: rl.rotateVector(rl.quatConjugate(qa), w.world),
      speed: rl.playground.vectorInfo(w.world, w.world).normA,
    };
    state.texts = { from: Object.fromEntries(WXYZ.map((c) => [c, q0[c].value])), to: Object.fromEntries(WXYZ.map((c) => [c, q1[c].value])), dt: dt.value };
    render();
    return true;
  }

  onEdit([...Object.values(q0), ...Object.values(q1), dt], update, notify);
  redrawOnToggle(toggle, state, render, notify);
  update();

  const samePreset = (texts, preset) => WXYZ.every((c) => String(texts[c]).trim() === preset[c]);

  return {
    el,
    ignored,
    getState() {
      const s = [];
      for (const k of ['from', 'to']) if (!samePreset(state.texts[k], PRESET[k])) s.push([k, rotvecText(rl, state.texts[k], state.degrees)]);
      if (String(state.texts.dt).trim() !== PRESET.dt) s.push(['dt', String(state.texts.dt).trim()]);
      if (!state.degrees) s.push(['rad', '']);
      return s;
    },
    destroy() {
      el.remove();
    },
  };
}
