// The gimbal: three nested rings for the converter's Euler sequence, the
// airplane in the inner one. Each ring's orientation is the core's matrix for
// the Euler angles applied so far (rl.matrixFromEuler), so the rings show how
// the sequence builds the rotation, and the lock the core reports.
//
// A ring is pivoted on its own axis, on the ring outside it: its plane holds its
// own axis and the axis of the next ring in (the pivots of that ring), as in a
// real gimbal. When the outer and inner axes line up (second angle ±90° for
// Tait-Bryan, 0 or 180° for proper Euler sequences), the middle ring's plane
// holds both, so it lies in the outer ring's plane: two rings in one plane, and
// one degree of freedom lost. At rest the rings of a Tait-Bryan sequence are
// perpendicular; a proper Euler sequence is locked at rest (second angle 0).
//
// On the page the gimbal follows the converter. Alone (embed.html,
// <rotlab-widget name="gimbal">) it has its own sequence and angles, the
// lecture's example as preset, state keys euler=ZYX:72,45,60 and deg/rad.
import * as THREE from 'three';
import { errorText, field, fmt, h, RAD_TO_DEG } from '../lib/dom.js';
import { registerZh, translator } from '../lib/i18n.js';
import { lockWarning } from '../lib/gimballock.js';
import { readRotation, typedEntries } from '../lib/permalink.js';
import { readSettings } from '../lib/settings.js';
import { airplane, airplaneMaterials, arrow, axes, createStage, label, setOrientation, turning } from '../lib/scene.js';

const RADII = [1.2, 1.0, 0.8];
const TUBE = 0.03;
const STAND = 0.2; // how far the outer ring's pivots reach out to the fixed frame
const LETTERS = ['X', 'Y', 'Z'];
const UNIT = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

registerZh({
  'Reset view (gimbal)': '重置视角（万向节）',
  'A gimbal: three nested rings for the Euler angles, the airplane in the inner ring': '万向节：三个欧拉角对应三个嵌套的环，飞机在最内环里',
  'Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the same way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the sum θ1 + θ3 is determined; how it is split between θ1 and θ3 is not unique.':
    '万向节死锁：外环 {outer} 和中环 {middle} 处在同一平面内，内环的 {inner} 轴与外环的 {outer} 轴落在同一条直线上，方向相同。转动这两个环中的任何一个，飞机都绕这同一条直线转动：失去了一个自由度。只有 θ1 + θ3 是确定的，它在 θ1 和 θ3 之间怎样分配并不唯一。',
  'Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the opposite way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the difference θ1 − θ3 is determined; how it is split between θ1 and θ3 is not unique.':
    '万向节死锁：外环 {outer} 和中环 {middle} 处在同一平面内，内环的 {inner} 轴与外环的 {outer} 轴落在同一条直线上，方向相反。转动这两个环中的任何一个，飞机都绕这同一条直线转动：失去了一个自由度。只有 θ1 − θ3 是确定的，它在 θ1 和 θ3 之间怎样分配并不唯一。',
  'Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 + θ3 hardly changes.':
    '万向节死锁（相差不到 {tolerance} rad）：外环 {outer} 和中环 {middle} 几乎处在同一平面内，内环的 {inner} 轴几乎与外环的 {outer} 轴落在同一条直线上。只有这组角能给出这个旋转，但它们是病态的：旋转稍有变化，θ1 和 θ3 就会变化很大，而 θ1 + θ3 几乎不变。',
  'Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 − θ3 hardly changes.':
    '万向节死锁（相差不到 {tolerance} rad）：外环 {outer} 和中环 {middle} 几乎处在同一平面内，内环的 {inner} 轴几乎与外环的 {outer} 轴落在同一条直线上。只有这组角能给出这个旋转，但它们是病态的：旋转稍有变化，θ1 和 θ3 就会变化很大，而 θ1 − θ3 几乎不变。',
  'Close to gimbal lock: the outer {outer} ring and the middle {middle} ring are nearly in one plane (θ2 = {angle}).':
    '接近万向节死锁：外环 {outer} 和中环 {middle} 几乎处在同一平面内（θ2 = {angle}）。',
  'Intrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.': '内旋 {seq}：外环 {outer}，中环 {middle}，内环 {inner}。',
  'Extrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.': '外旋 {seq}：外环 {outer}，中环 {middle}，内环 {inner}。',
  'Gimbal Euler sequence': '万向节欧拉角顺序',
  'Gimbal intrinsic or extrinsic': '万向节内旋或外旋',
  Intrinsic: '内旋',
  Extrinsic: '外旋',
  'Gimbal angle {n}': '万向节角 {n}',
  'Gimbal angles in degrees': '万向节角度用度',
  'Gimbal lock': '万向节死锁',
  'Set the middle angle to where the outer and inner axes line up': '把中间的角设为外环轴与内环轴重合的值',
  Sequence: '顺序',
  Degrees: '角度制',
  '{key} (on this page the gimbal follows the converter)': '{key}（在本页上万向节跟随转换器）',
});

// Alone, the lecture's example: intrinsic ZYX (72°, 45°, 60°).
const PRESET = { seq: 'ZYX', angles: ['72', '45', '60'] };

const other = (p, q) => LETTERS.find((l) => l !== p && l !== q);

// The rings of one sequence, outer to inner: each ring's axis letter, the
// index of its angle, the Euler angles that turn it (those applied so far, the
// others 0) and the normal of its plane. Intrinsic 'XYZ' [a, b, c] =
// Rx(a) Ry(b) Rz(c): the outer ring turns by a about X. Extrinsic 'xyz'
// [a, b, c] = Rz(c) Ry(b) Rx(a): the outer ring turns by c about the world's Z.
export function ringPlan(seq) {
  const intrinsic = seq === seq.toUpperCase();
  const order = intrinsic ? [0, 1, 2] : [2, 1, 0];
  const letters = order.map((i) => seq[i].toUpperCase());
  return order.map((index, k) => ({
    axis: letters[k],
    index,
    applied: order.slice(0, k + 1),
    // Outer and middle: the plane of this axis and the next ring's. Inner:
    // the plane of its axis perpendicular to the middle ring's plane, which
    // holds the middle axis.
    normal: k < 2 ? other(letters[k], letters[k + 1]) : letters[1],
  }));
}

const lockState = (a) => {
  if (a.euler.gimbalLock || a.warnings.some((w) => w.code === 'GIMBAL_LOCK')) return 'locked';
  if (a.warnings.some((w) => w.code === 'NEAR_GIMBAL_LOCK')) return 'near';
  return 'free';
};

const degrees = (x) => `${fmt(x * RAD_TO_DEG, 1)}°`;

export function mountGimbal(root, rl, opts = {}) {
  const t = translator(opts.lang);
  const status = h('p', { class: 'gimbal-status', role: 'status', 'aria-live': 'polite' });
  const lockNote = h('p', { class: 'gimbal-lock', hidden: true });
  const el = h('div', { class: 'widget gimbal', 'data-lock': 'free' });
  root.append(el);

  const ringMaterials = RADII.map(() => new THREE.MeshStandardMaterial({ roughness: 0.4, metalness: 0.15 }));
  const pinMaterial = new THREE.MeshStandardMaterial({ roughness: 0.5, metalness: 0.3 });
  const worldMaterials = Object.fromEntries(['x', 'y', 'z'].map((c) => [c, new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.6 })]));
  const objectMaterials = airplaneMaterials();
  let colors = null;
  let lit = [false, false, false];
  let plan = null;

  const paint = () => {
    if (!colors) return;
    ringMaterials.forEach((m, k) => {
      const axisColor = plan ? colors[plan[k].axis.toLowerCase()] : colors.muted;
      m.color.set(lit[k] ? colors.lock : axisColor);
      m.emissive.set(lit[k] ? colors.lock : 0x000000);
      m.emissiveIntensity = lit[k] ? 0.45 : 0;
    });
  };

  const stage = createStage(el, {
    ariaLabel: t('A gimbal: three nested rings for the Euler angles, the airplane in the inner ring'),
    resetLabel: t('Reset view (gimbal)'),
    t,
    colors: ['lock'],
    onTheme(c) {
      colors = c;
      pinMaterial.color.set(c.muted);
      for (const k of ['x', 'y', 'z']) worldMaterials[k].color.set(c[k]);
      paint();
    },
  });
  el.append(lockNote, status);

  stage.scene.add(axes(rl, worldMaterials, { length: 1.6, radius: 0.005, head: 0.07, headRadius: 0.02, className: 'world' }));

  // One frame per ring, each with the absolute orientation from the core.
  const frames = RADII.map(() => {
    const f = new THREE.Group();
    f.matrixAutoUpdate = false;
    stage.scene.add(f);
    return f;
  });
  const object = airplane(rl, objectMaterials);
  object.scale.setScalar(0.6);
  frames[2].add(object);
  const tags = RADII.map(() => label('', 'ring'));

  // A ring, its two pivots (reaching out to the ring around it, or to the
  // fixed frame for the outer ring) and its label, in its own frame.
  function buildRing(ring, k) {
    const group = new THREE.Group();
    const r = RADII[k];
    const torus = new THREE.TorusGeometry(r, TUBE, 16, 96).applyMatrix4(turning(rl, [0, 0, 1], UNIT[ring.normal]));
    group.add(new THREE.Mesh(torus, ringMaterials[k]));
    const reach = (k === 0 ? r + STAND : RADII[k - 1]) - r + TUBE;
    for (const sign of [1, -1]) {
      const dir = UNIT[ring.axis].map((d) => sign * d);
      const pin = arrow(rl, dir, { length: reach, radius: 0.019, head: 0, material: pinMaterial });
      const at = dir.map((d) => d * (r - TUBE));
      pin.matrix.setPosition(...at);
      group.add(pin);
    }
    // The label sits by the ring's pivot on the + side of its axis, in the gap
    // to the ring outside it; in gimbal lock the inner label lines up with the
    // outer one.
    tags[k].position.set(...UNIT[ring.axis].map((d) => d * (r + 0.12)));
    tags[k].element.className = `label3d ring axis-${ring.axis.toLowerCase()}`;
    group.add(tags[k]);
    return group;
  }

  let built = '';
  const rings = [null, null, null];
  function rebuild(seq) {
    if (seq === built) return;
    built = seq;
    plan = ringPlan(seq);
    plan.forEach((ring, k) => {
      if (rings[k]) {
        frames[k].remove(rings[k]);
        rings[k].traverse((o) => o.geometry && o.geometry.dispose());
      }
      rings[k] = buildRing(ring, k);
      frames[k].add(rings[k]);
    });
    paint();
  }

  // At exact lock the split of θ1 and θ3 is not unique; inside the band it is
  // unique but ill-conditioned (lib/gimballock.js). The core says which, and
  // whether the sum or the difference is what stays.
  function describeLock(state, angles, a) {
    const [outer, middle, inner] = plan.map((ring) => ring.axis);
    const lock = lockWarning(a);
    if (state === 'locked') {
      const sum = !lock || lock.params.sum;
      const rings = { outer, middle, inner, tolerance: lock ? lock.params.tolerance.toExponential(0) : '' };
      if (lock && !lock.params.exact)
        return sum
          ? t('Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 + θ3 hardly changes.', rings)
          : t('Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 − θ3 hardly changes.', rings);
      return sum
        ? t('Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the same way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the sum θ1 + θ3 is determined; how it is split between θ1 and θ3 is not unique.', rings)
        : t('Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the opposite way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the difference θ1 − θ3 is determined; how it is split between θ1 and θ3 is not unique.', rings);
    }
    return t('Close to gimbal lock: the outer {outer} ring and the middle {middle} ring are nearly in one plane (θ2 = {angle}).', {
      outer,
      middle,
      angle: degrees(angles[1]),
    });
  }

  function show(a) {
    if (!a) return;
    const seq = a.euler.seq;
    rebuild(seq);
    const angles = a.euler.angles;
    plan.forEach((ring, k) => {
      const turned = [0, 1, 2].map((i) => (ring.applied.includes(i) ? angles[i] : 0));
      setOrientation(frames[k], rl.matrixFromEuler(seq, turned));
      tags[k].element.textContent = `${ring.axis} ${degrees(angles[ring.index])}`;
    });
    const state = lockState(a);
    el.dataset.lock = state;
    lit = state === 'free' ? [false, false, false] : [true, true, false];
    paint();
    lockNote.hidden = state === 'free';
    lockNote.textContent = state === 'free' ? '' : describeLock(state, angles, a);
    const [outer, middle, inner] = plan.map((ring) => `${ring.axis} θ${ring.index + 1} = ${degrees(angles[ring.index])}`);
    const rings = { seq, outer, middle, inner };
    status.textContent =
      seq === seq.toUpperCase()
        ? t('Intrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.', rings)
        : t('Extrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.', rings);
    stage.render();
  }

  stage.start();
  if (opts.converter) {
    const ignored = [...new Set(opts.state ? [...opts.state.keys()] : [])].map((key) => t('{key} (on this page the gimbal follows the converter)', { key }));
    return { el, show, ignored, destroy: () => (stage.destroy(), el.remove()) };
  }
  const own = ownControls(el, rl, opts, t, show);
  return {
    el,
    show: own.show,
    getState: own.getState,
    ignored: own.ignored,
    destroy() {
      stage.destroy();
      el.remove();
    },
  };
}

// The gimbal's own controls when it is alone: the sequence, intrinsic or
// extrinsic, three angles (through the core's parseAngle), the unit, and a
// button that moves the middle angle to the lock (the core's list of
// sequences says where: 90° for Tait-Bryan sequences, 0° for proper Euler
// ones, where the outer and inner axes are the same letter).
function ownControls(el, rl, opts, t, draw) {
  const cfg = readSettings(opts);
  const kinds = rl.playground.eulerSequences();
  const kindOf = (s) => kinds.find((k) => k.seq === s);
  const intrinsicAxes = kinds.filter((k) => k.intrinsic).map((k) => k.seq);
  const { onState = () => {} } = opts;
  const state = { degrees: cfg.degrees, seq: PRESET.seq, texts: null };
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const inUnit = (deg) => (state.degrees ? String(deg) : fmt(rl.parseAngle(String(deg), 'deg'), 6));
  const presetTexts = () => PRESET.angles.map(inUnit);
  // euler=: any rotation the core reads (lib/permalink.js readRotation);
  // ZYX:a,b,c keeps its angles as typed, other Euler angles (code) their
  // values, any other form its Euler angles from the core in the preset's
  // sequence.
  const start = cfg.read('euler', (v) => {
    const input = readRotation(v, rl, { degrees: state.degrees, order: cfg.order });
    const texts = input.euler && typedEntries(v, [input.euler.seq], 3);
    if (texts) return { seq: input.euler.seq, texts };
    const e = input.euler || rl.analyze(input, { seq: PRESET.seq }).euler;
    return { seq: e.seq, texts: e.angles.map((x) => (state.degrees ? fmt(x * RAD_TO_DEG, 10) : String(x))) };
  });
  state.seq = start ? start.seq : PRESET.seq;

  const seqSelect = h('select', { 'aria-label': t('Gimbal Euler sequence') }, intrinsicAxes.map((s) => h('option', { value: s, text: s })));
  const kind = h('select', { 'aria-label': t('Gimbal intrinsic or extrinsic') }, [h('option', { value: 'intrinsic', text: t('Intrinsic') }), h('option', { value: 'extrinsic', text: t('Extrinsic') })]);
  const fields = [1, 2, 3].map((n, i) => field(t('Gimbal angle {n}', { n }), { value: (start ? start.texts : presetTexts())[i], size: 7 }));
  const unitLabels = fields.map(() => h('span', { class: 'gimbal-unit', text: state.degrees ? '°' : 'rad' }));
  const degrees = h('input', { type: 'checkbox', checked: state.degrees, 'aria-label': t('Gimbal angles in degrees') });
  const lockButton = h('button', { type: 'button', class: 'gimbal-lock-button', title: t('Set the middle angle to where the outer and inner axes line up'), text: t('Gimbal lock') });
  const controls = h(
    'div',
    { class: 'gimbal-controls' },
    h('label', { class: 'gimbal-setting' }, h('span', { text: t('Sequence') }), seqSelect),
    kind,
    h('span', { class: 'gimbal-angles' }, fields.map((f, i) => h('label', { class: 'gimbal-angle' }, h('span', { class: 'comp', text: `θ${i + 1}` }), f.el, unitLabels[i]))),
    h('label', { class: 'gimbal-setting' }, degrees, h('span', { text: t('Degrees') })),
    lockButton,
  );
  el.prepend(controls);

  const seq = () => (kind.value === 'intrinsic' ? seqSelect.value : seqSelect.value.toLowerCase());
  const setSeq = (s) => {
    seqSelect.value = s.toUpperCase();
    kind.value = s === s.toUpperCase() ? 'intrinsic' : 'extrinsic';
  };
  setSeq(state.seq);

  function getState() {
    const pairs = [];
    if (state.texts && (state.seq !== PRESET.seq || state.texts.join(',') !== presetTexts().join(','))) pairs.push(['euler', `${state.seq}:${state.texts.join(',')}`]);
    if (!state.degrees) pairs.push(['rad', '']);
    return pairs;
  }

  function update() {
    const angles = [];
    let ok = true;
    for (const f of fields) {
      try {
        angles.push(rl.parseAngle(f.value, unit()));
        f.setError('');
      } catch (e) {
        f.setError(errorText(e, t));
        ok = false;
      }
    }
    if (!ok) return; // the field says what is wrong; the last drawing stays
    state.seq = seq();
    state.texts = fields.map((f) => f.value.trim());
    // The rings turn by the angles as typed: at the lock the core's own
    // angles for this rotation differ (third 0), but these are the rings set.
    const a = rl.analyze({ euler: { seq: state.seq, angles } }, { seq: state.seq });
    draw({ ...a, euler: { ...a.euler, angles } });
    if (mounted) onState();
  }

  // A rotation from the host (the converter's keys): its angles in the
  // sequence the host analysed it in.
  function show(a) {
    if (!a) return;
    setSeq(a.euler.seq);
    a.euler.angles.forEach((x, i) => (fields[i].value = fmt(state.degrees ? x * RAD_TO_DEG : x, state.degrees ? 4 : 6)));
    update();
  }

  for (const f of fields) f.input.addEventListener('input', update);
  seqSelect.addEventListener('change', update);
  kind.addEventListener('change', update);
  degrees.addEventListener('change', () => {
    let angles = null;
    try {
      angles = fields.map((f) => rl.parseAngle(f.value, unit()));
    } catch {
      degrees.checked = state.degrees; // a field says what is wrong; fix it first
      return;
    }
    state.degrees = degrees.checked;
    unitLabels.forEach((l) => (l.textContent = state.degrees ? '°' : 'rad'));
    angles.forEach((x, i) => (fields[i].value = fmt(state.degrees ? x * RAD_TO_DEG : x, state.degrees ? 4 : 6)));
    update();
  });
  lockButton.addEventListener('click', () => {
    // The lock angle as a text that reads back exactly (1.5707963267948966,
    // not 1.570796, which is 3e-7 rad off: outside the lock band).
    const lock = kindOf(seq()).lockAngle;
    fields[1].value = state.degrees ? fmt(lock * RAD_TO_DEG, 10) : String(lock);
    update();
  });
  let mounted = false; // onState() only for changes after mount
  update();
  mounted = true;
  return { show, getState, ignored: cfg.ignored };
}
