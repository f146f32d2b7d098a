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
// At lock the two axes are drawn from the centre: pointing the same way or
// opposite ways, as the core's warning says (lib/gimballock.js), and "Turn
// θ1, then θ3" turns one ring and then the other to show that both move the
// airplane alike.
//
// The rings turn by the Euler angles as the person gave them (typed, set with
// the sliders, or in a link) when there are such angles, else by RotLab's;
// when the two differ (outside RotLab's ranges, or another split at the
// lock: lib/typedeuler.js) the gimbal says what RotLab's are.
//
// On the page the gimbal follows the converter, and its sliders and Gimbal
// lock button set the converter's Euler angles (setEuler), so that the page
// keeps one rotation: the 3D view, the code and the link follow. Alone
// (embed.html, <rotlab-widget name="gimbal">) it has its own sequence and
// angles, the lecture's example as preset, state keys euler=ZYX:72,45,60 and
// deg/rad. The lock demo is the gimbal's own in both: it returns to where it
// started, and changes no state.
import * as THREE from 'three';
import { errorText, h } from '../lib/dom.js';
import { textField as field } from '../kit/fields.js';
import { formatNumber as fmt, RAD_TO_DEG } from '../kit/format.js';
import { registerZh, translator } from '../lib/i18n.js';
import { demoAt, formula, lockDemo, lockWarning, sameWay } from '../lib/gimballock.js';
import { secondRange, typedEulerCase } from '../lib/typedeuler.js';
import { readRotation, typedEntries } from '../lib/permalink.js';
import { readSettings } from '../kit/state.js';
import { airplane, airplaneMaterials, arrow, axes, createStage, label, setOrientation, turning } from '../kit/stage.js';

const RADII = [1.2, 1.0, 0.8];
const TUBE = 0.03;
const STAND = 0.2; // how far the outer ring's pivots reach out to the fixed frame
const LETTERS = ['X', 'Y', 'Z'];
const UNIT = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
// The outer and inner axes at lock, from the centre: the outer one long and
// thin, the inner one short and thick, so that both show where they overlap.
const LOCK_AXES = [
  { length: 1.12, radius: 0.014, head: 0.1, headRadius: 0.036 },
  null,
  { length: 0.66, radius: 0.03, head: 0.15, headRadius: 0.07 },
];
const DEMO_TURN = '40'; // degrees, read by the core
const SLIDER = { min: -180, max: 180 }; // degrees: every angle a gimbal can be set to

registerZh({
  'Reset view (gimbal)': '重置视角（万向节）',
  'A gimbal: three nested rings for the Euler angles, the airplane in the inner ring': '万向节：三个欧拉角对应三个嵌套的环，飞机在最内环里',
  'Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the same way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the sum θ1 + θ3 is determined; how it is split between θ1 and θ3 is not unique.':
    '万向节死锁：外环 {outer} 和中环 {middle} 处在同一平面内，内环的 {inner} 轴与外环的 {outer} 轴落在同一条直线上，方向相同。转动这两个环中的任何一个，飞机都绕这同一条直线转动：失去了一个自由度。只有 θ1 + θ3 是确定的，它在 θ1 和 θ3 之间怎样分配并不唯一。',
  'Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the opposite way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the difference θ1 − θ3 is determined; how it is split between θ1 and θ3 is not unique.':
    '万向节死锁：外环 {outer} 和中环 {middle} 处在同一平面内，内环的 {inner} 轴与外环的 {outer} 轴落在同一条直线上，方向相反。转动这两个环中的任何一个，飞机都绕这同一条直线转动：失去了一个自由度。只有 θ1 − θ3 是确定的，它在 θ1 和 θ3 之间怎样分配并不唯一。',
  'Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis, pointing the same way. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 + θ3 hardly changes.':
    '万向节死锁（相差不到 {tolerance} rad）：外环 {outer} 和中环 {middle} 几乎处在同一平面内，内环的 {inner} 轴几乎与外环的 {outer} 轴落在同一条直线上，方向相同。只有这组角能给出这个旋转，但它们是病态的：旋转稍有变化，θ1 和 θ3 就会变化很大，而 θ1 + θ3 几乎不变。',
  'Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis, pointing the opposite way. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 − θ3 hardly changes.':
    '万向节死锁（相差不到 {tolerance} rad）：外环 {outer} 和中环 {middle} 几乎处在同一平面内，内环的 {inner} 轴几乎与外环的 {outer} 轴落在同一条直线上，方向相反。只有这组角能给出这个旋转，但它们是病态的：旋转稍有变化，θ1 和 θ3 就会变化很大，而 θ1 − θ3 几乎不变。',
  'Close to gimbal lock: the outer {outer} ring and the middle {middle} ring are nearly in one plane (θ2 = {angle}).':
    '接近万向节死锁：外环 {outer} 和中环 {middle} 几乎处在同一平面内（θ2 = {angle}）。',
  'Intrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.':
    '内旋 {seq}：外环 {outer}，中环 {middle}，内环 {inner}。',
  'Extrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.':
    '外旋 {seq}：外环 {outer}，中环 {middle}，内环 {inner}。',
  'The rings show the angles you entered ({typed}). RotLab’s angles for the same rotation are ({shown}): RotLab keeps θ1 and θ3 in (−180°, 180°] and θ2 in [{min}, {max}].':
    '各环转过的是你输入的角（{typed}）。同一个旋转用 RotLab 的角表示是（{shown}）：RotLab 把 θ1 和 θ3 限定在 (−180°, 180°]，把 θ2 限定在 [{min}, {max}]。',
  'The rings show the angles you entered ({typed}). RotLab’s angles for the same rotation are ({shown}), another split of θ1 and θ3: at gimbal lock only {formula} is determined, and RotLab sets θ3 to 0.':
    '各环转过的是你输入的角（{typed}）。同一个旋转用 RotLab 的角表示是（{shown}），这是 θ1 和 θ3 的另一种分配：在万向节死锁时只有 {formula} 是确定的，RotLab 把 θ3 设为 0。',
  'The rings show the angles you entered ({typed}). RotLab’s angles for the same rotation are ({shown}), another split of θ1 and θ3: this close to gimbal lock only {formula} is well determined.':
    '各环转过的是你输入的角（{typed}）。同一个旋转用 RotLab 的角表示是（{shown}），这是 θ1 和 θ3 的另一种分配：离万向节死锁这么近时，只有 {formula} 能准确确定。',
  'Gimbal Euler sequence': '万向节欧拉角顺序',
  'Gimbal intrinsic or extrinsic': '万向节内旋或外旋',
  Intrinsic: '内旋',
  Extrinsic: '外旋',
  'Gimbal angle {n}': '万向节角 {n}',
  'Gimbal angle {n} slider': '万向节角 {n} 滑块',
  'Gimbal angles': '万向节的角',
  'Gimbal angles in degrees': '万向节角度用度',
  'Gimbal lock': '万向节死锁',
  'Set the middle angle to where the outer and inner axes line up; press again for the other lock':
    '把中间的角设为外环轴与内环轴重合的值；再按一次换到另一个死锁位置',
  'Turn θ1, then θ3': '先转 θ1，再转 θ3',
  'At gimbal lock: turn the ring of θ1, then the ring of θ3, and compare how the airplane moves':
    '在万向节死锁时：先转 θ1 的环，再转 θ3 的环，比较飞机怎样转动',
  'First the {first} ring turns θ1 by +{amount} and back, then the {third} ring turns θ3 by +{amount} and back: the airplane makes the same turn both times, because the {first} and {third} axes point the same way. Only θ1 + θ3 counts.':
    '先是 {first} 环把 θ1 转 +{amount} 再转回，然后 {third} 环把 θ3 转 +{amount} 再转回：两次飞机的转动完全相同，因为 {first} 轴和 {third} 轴方向相同。只有 θ1 + θ3 起作用。',
  'First the {first} ring turns θ1 by +{amount} and back, then the {third} ring turns θ3 by −{amount} and back: the airplane makes the same turn both times, because the {first} and {third} axes point opposite ways. Only θ1 − θ3 counts.':
    '先是 {first} 环把 θ1 转 +{amount} 再转回，然后 {third} 环把 θ3 转 −{amount} 再转回：两次飞机的转动完全相同，因为 {first} 轴和 {third} 轴方向相反。只有 θ1 − θ3 起作用。',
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
const degreeList = (angles) => angles.map(degrees).join(', ');

// ---- What the gimbal shows (no DOM, no three.js) ----

// One rotation as the gimbal shows it: the angles the rings turn by (as
// given when they were, else RotLab's), the lock and what to say about the
// angles. typed: {seq, angles} or null.
export function gimbalPicture(a, typed) {
  const given = Boolean(typed && typed.seq === a.euler.seq);
  return {
    analysis: a,
    seq: a.euler.seq,
    angles: given ? [...typed.angles] : [...a.euler.angles],
    state: lockState(a),
    lock: lockWarning(a),
    typedCase: given ? typedEulerCase(typed, a) : null,
  };
}

// At exact lock the split of θ1 and θ3 is not unique; inside the band it is
// unique but ill-conditioned (lib/gimballock.js). The core says which, and
// whether the axes point the same way (the sum stays) or opposite ways.
function lockText(t, plan, pic) {
  const [outer, middle, inner] = plan.map((ring) => ring.axis);
  const { lock } = pic;
  if (pic.state === 'free') return '';
  if (!lock)
    return t('Close to gimbal lock: the outer {outer} ring and the middle {middle} ring are nearly in one plane (θ2 = {angle}).', {
      outer,
      middle,
      angle: degrees(pic.angles[1]),
    });
  const rings = { outer, middle, inner, tolerance: lock.params.tolerance.toExponential(0) };
  const same = sameWay(lock);
  if (!lock.params.exact)
    return same
      ? t(
          'Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis, pointing the same way. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 + θ3 hardly changes.',
          rings,
        )
      : t(
          'Gimbal lock, within {tolerance} rad: the outer {outer} ring and the middle {middle} ring are almost in one plane, and the inner {inner} axis almost lies along the outer {outer} axis, pointing the opposite way. These angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves θ1 and θ3 a lot while θ1 − θ3 hardly changes.',
          rings,
        );
  return same
    ? t(
        'Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the same way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the sum θ1 + θ3 is determined; how it is split between θ1 and θ3 is not unique.',
        rings,
      )
    : t(
        'Gimbal lock: the outer {outer} ring and the middle {middle} ring are in one plane, and the inner {inner} axis lies along the same line as the outer {outer} axis, pointing the opposite way. Turning either ring turns the airplane about that one line: one degree of freedom is lost. Only the difference θ1 − θ3 is determined; how it is split between θ1 and θ3 is not unique.',
        rings,
      );
}

// The angles given next to RotLab's, when they differ (lib/typedeuler.js).
function typedText(t, rl, pic) {
  if (!pic.typedCase) return '';
  const p = { typed: degreeList(pic.angles), shown: degreeList(pic.analysis.euler.angles) };
  if (pic.typedCase === 'range') {
    const [min, max] = secondRange(rl, pic.seq);
    return t(
      'The rings show the angles you entered ({typed}). RotLab’s angles for the same rotation are ({shown}): RotLab keeps θ1 and θ3 in (−180°, 180°] and θ2 in [{min}, {max}].',
      { ...p, min: degrees(min), max: degrees(max) },
    );
  }
  const f = { ...p, formula: formula(pic.lock) };
  return pic.lock.params.exact
    ? t(
        'The rings show the angles you entered ({typed}). RotLab’s angles for the same rotation are ({shown}), another split of θ1 and θ3: at gimbal lock only {formula} is determined, and RotLab sets θ3 to 0.',
        f,
      )
    : t(
        'The rings show the angles you entered ({typed}). RotLab’s angles for the same rotation are ({shown}), another split of θ1 and θ3: this close to gimbal lock only {formula} is well determined.',
        f,
      );
}

function statusText(t, plan, pic) {
  const [outer, middle, inner] = plan.map((ring) => `${ring.axis} θ${ring.index + 1} = ${degrees(pic.angles[ring.index])}`);
  const rings = { seq: pic.seq, outer, middle, inner };
  return pic.seq === pic.seq.toUpperCase()
    ? t('Intrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.', rings)
    : t('Extrinsic {seq}: outer ring {outer}, middle ring {middle}, inner ring {inner}.', rings);
}

// What the lock demo does, said while it runs.
function demoText(t, plan, lock, amount) {
  const first = plan.find((r) => r.index === 0).axis;
  const third = plan.find((r) => r.index === 2).axis;
  const p = { first, third, amount: degrees(amount) };
  return sameWay(lock)
    ? t(
        'First the {first} ring turns θ1 by +{amount} and back, then the {third} ring turns θ3 by +{amount} and back: the airplane makes the same turn both times, because the {first} and {third} axes point the same way. Only θ1 + θ3 counts.',
        p,
      )
    : t(
        'First the {first} ring turns θ1 by +{amount} and back, then the {third} ring turns θ3 by −{amount} and back: the airplane makes the same turn both times, because the {first} and {third} axes point opposite ways. Only θ1 − θ3 counts.',
        p,
      );
}

// The middle angle the Gimbal lock button sets: the sequence's lock (90° or
// 0°, where the core's list of sequences says), or its other lock (−90° or
// 180°) when θ2 is at the first already.
function lockTarget(kind, second) {
  return Math.abs(second - kind.lockAngle) < 1e-12 ? kind.otherLock : kind.lockAngle;
}

// ---- The 3D scene ----

// A ring, its two pivots (reaching out to the ring around it, or to the
// fixed frame for the outer ring), its label and, for the outer and inner
// rings, its axis as drawn at lock; in its own frame.
function buildRing(rl, ring, k, parts) {
  const group = new THREE.Group();
  const r = RADII[k];
  const torus = new THREE.TorusGeometry(r, TUBE, 16, 96).applyMatrix4(turning(rl, [0, 0, 1], UNIT[ring.normal]));
  group.add(new THREE.Mesh(torus, parts.ringMaterials[k]));
  const reach = (k === 0 ? r + STAND : RADII[k - 1]) - r + TUBE;
  for (const sign of [1, -1]) {
    const dir = UNIT[ring.axis].map((d) => sign * d);
    const pin = arrow(rl, dir, { length: reach, radius: 0.019, head: 0, material: parts.pinMaterial });
    pin.matrix.setPosition(...dir.map((d) => d * (r - TUBE)));
    group.add(pin);
  }
  if (LOCK_AXES[k]) {
    const axis = arrow(rl, UNIT[ring.axis], { ...LOCK_AXES[k], material: parts.lockAxisMaterials[k] });
    axis.name = 'lock-axis';
    axis.visible = false;
    group.add(axis);
  }
  // The label sits by the ring's pivot on the + side of its axis, in the gap
  // to the ring outside it; in gimbal lock the inner label lines up with the
  // outer one.
  parts.tags[k].position.set(...UNIT[ring.axis].map((d) => d * (r + 0.12)));
  parts.tags[k].element.className = `label3d ring axis-${ring.axis.toLowerCase()}`;
  group.add(parts.tags[k]);
  return group;
}

// The rings, the airplane and the world axes on a stage; pose(angles)
// turns the rings by the core's matrices.
function gimbalScene(el, rl, t) {
  const parts = {
    ringMaterials: RADII.map(() => new THREE.MeshStandardMaterial({ roughness: 0.4, metalness: 0.15 })),
    lockAxisMaterials: RADII.map(() => new THREE.MeshBasicMaterial()),
    pinMaterial: new THREE.MeshStandardMaterial({ roughness: 0.5, metalness: 0.3 }),
    tags: RADII.map(() => label('', 'ring')),
  };
  const worldMaterials = Object.fromEntries(
    ['x', 'y', 'z'].map((c) => [c, new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.6 })]),
  );
  const look = { colors: null, lit: [false, false, false], plan: null };
  const paint = () => {
    if (!look.colors) return;
    parts.ringMaterials.forEach((m, k) => {
      const axisColor = look.plan ? look.colors[look.plan[k].axis.toLowerCase()] : look.colors.muted;
      m.color.set(look.lit[k] ? look.colors.lock : axisColor);
      m.emissive.set(look.lit[k] ? look.colors.lock : 0x000000);
      m.emissiveIntensity = look.lit[k] ? 0.45 : 0;
      parts.lockAxisMaterials[k].color.set(axisColor);
    });
  };
  const stage = createStage(el, {
    ariaLabel: t('A gimbal: three nested rings for the Euler angles, the airplane in the inner ring'),
    resetLabel: t('Reset view (gimbal)'),
    t,
    colors: ['lock'],
    onTheme(c) {
      look.colors = c;
      parts.pinMaterial.color.set(c.muted);
      for (const k of ['x', 'y', 'z']) worldMaterials[k].color.set(c[k]);
      paint();
    },
  });
  stage.scene.add(axes(rl, worldMaterials, { length: 1.6, radius: 0.005, head: 0.07, headRadius: 0.02, className: 'world' }));
  // One frame per ring, each with the absolute orientation from the core.
  const frames = RADII.map(() => {
    const f = new THREE.Group();
    f.matrixAutoUpdate = false;
    stage.scene.add(f);
    return f;
  });
  const object = airplane(airplaneMaterials());
  object.scale.setScalar(0.6);
  frames[2].add(object);
  const rings = ringSet(rl, frames, parts, look, paint);
  return { stage, rings, look, paint, frames, tags: parts.tags };
}

// The rings of the current sequence, built again when it changes.
function ringSet(rl, frames, parts, look, paint) {
  let built = '';
  const rings = [null, null, null];
  return {
    rebuild(seq) {
      if (seq === built) return;
      built = seq;
      look.plan = ringPlan(seq);
      look.plan.forEach((ring, k) => {
        if (rings[k]) {
          frames[k].remove(rings[k]);
          rings[k].traverse((o) => o.geometry && o.geometry.dispose());
        }
        rings[k] = buildRing(rl, ring, k, parts);
        frames[k].add(rings[k]);
      });
      paint();
    },
    showLockAxes(on) {
      for (const ring of rings) if (ring) ring.traverse((o) => o.name === 'lock-axis' && (o.visible = on));
    },
  };
}

// The rings turned by `angles` (seq's), with their labels.
function pose(rl, scene, seq, angles) {
  scene.look.plan.forEach((ring, k) => {
    const turned = [0, 1, 2].map((i) => (ring.applied.includes(i) ? angles[i] : 0));
    setOrientation(scene.frames[k], rl.matrixFromEuler(seq, turned));
    scene.tags[k].element.textContent = `${ring.axis} ${degrees(angles[ring.index])}`;
  });
}

// ---- Controls ----

// Three sliders θ1, θ2, θ3 in whole degrees; onInput(index, radians, text)
// (the core reads the degrees). set(angles) moves them without firing.
function angleSliders(rl, t, onInput) {
  const outputs = [];
  const sliders = [1, 2, 3].map((n, i) => {
    const input = h('input', {
      type: 'range',
      min: SLIDER.min,
      max: SLIDER.max,
      step: 1,
      value: 0,
      'aria-label': t('Gimbal angle {n} slider', { n }),
    });
    outputs.push(h('output', { class: 'gimbal-slider-value' }));
    input.addEventListener('input', () => onInput(i, rl.parseAngle(input.value, 'deg'), input.value));
    return input;
  });
  const el = h(
    'div',
    { class: 'gimbal-sliders', role: 'group', 'aria-label': t('Gimbal angles') },
    sliders.map((s, i) => h('label', { class: 'gimbal-slider' }, h('span', { class: 'comp', text: `θ${i + 1}` }), s, outputs[i])),
  );
  return {
    el,
    set(angles) {
      angles.forEach((x, i) => {
        sliders[i].value = String(Math.round(x * RAD_TO_DEG));
        outputs[i].textContent = degrees(x);
      });
    },
  };
}

// The demo's runner: each frame, draw(angles, phase) with the demo's angles
// at that time (lib/gimballock.js demoAt), until it ends or stop().
function demoRunner(draw) {
  let frame = 0;
  let started = null;
  let demo = null;
  const tick = (now) => {
    if (started === null) started = now;
    const at = demoAt(demo, now - started);
    draw(at.angles, at.done ? null : at.phase);
    frame = at.done ? 0 : requestAnimationFrame(tick);
  };
  return {
    play(d) {
      this.stop();
      demo = d;
      started = null;
      frame = requestAnimationFrame(tick);
    },
    stop() {
      if (frame) cancelAnimationFrame(frame);
      frame = 0;
    },
    get demo() {
      return demo;
    },
  };
}

// "Turn θ1, then θ3" and what runs it: the demo draws the rings only (the
// rotation, the state and the texts stay), lighting the ring that turns.
function lockDemoControl(rl, t, el, scene, caption, picture) {
  const amount = rl.parseAngle(DEMO_TURN, 'deg');
  const runner = demoRunner((angles, phase) => {
    const pic = picture();
    pose(rl, scene, pic.seq, angles);
    const ring = phase === null ? -1 : scene.look.plan.findIndex((r) => r.index === (phase === 0 ? 0 : 2));
    scene.look.lit = scene.look.plan.map((r, k) => (ring >= 0 ? k === ring : pic.state !== 'free' && k < 2));
    scene.paint();
    el.dataset.demo = phase === null ? '' : ['first', 'third'][phase];
    scene.stage.render();
  });
  const demoButton = h('button', {
    type: 'button',
    class: 'gimbal-demo-button',
    text: t('Turn θ1, then θ3'),
    title: t('At gimbal lock: turn the ring of θ1, then the ring of θ3, and compare how the airplane moves'),
  });
  demoButton.addEventListener('click', () => {
    const pic = picture();
    if (!pic || !pic.lock) return;
    caption.textContent = demoText(t, scene.look.plan, pic.lock, amount);
    caption.hidden = false;
    runner.play(lockDemo(pic.angles, sameWay(pic.lock), amount));
  });
  return { runner, demoButton };
}

export function mountGimbal(root, rl, opts = {}) {
  const t = translator(opts.lang);
  const kinds = rl.playground.eulerSequences();
  const kindOf = (s) => kinds.find((k) => k.seq === s);
  const el = h('div', { class: 'widget gimbal', 'data-lock': 'free', 'data-demo': '' });
  root.append(el);
  const scene = gimbalScene(el, rl, t);
  const { stage, rings } = scene;
  const texts = {
    lock: h('p', { class: 'gimbal-lock', hidden: true }),
    typed: h('p', { class: 'gimbal-typed note', hidden: true }),
    demo: h('p', { class: 'gimbal-demo note', role: 'status', hidden: true }),
    status: h('p', { class: 'gimbal-status', role: 'status', 'aria-live': 'polite' }),
  };
  el.append(texts.lock, texts.typed, texts.demo, texts.status);
  let pic = null;
  const { runner, demoButton } = lockDemoControl(rl, t, el, scene, texts.demo, () => pic);

  const listeners = [];
  // a: an analysis; typed: the Euler angles as given ({seq, angles}) or null.
  function show(a, typed = null) {
    if (!a) return;
    runner.stop();
    el.dataset.demo = '';
    pic = gimbalPicture(a, typed);
    rings.rebuild(pic.seq);
    pose(rl, scene, pic.seq, pic.angles);
    el.dataset.lock = pic.state;
    scene.look.lit = pic.state === 'free' ? [false, false, false] : [true, true, false];
    scene.paint();
    rings.showLockAxes(pic.state !== 'free');
    const lock = lockText(t, scene.look.plan, pic);
    texts.lock.hidden = !lock;
    texts.lock.textContent = lock;
    const typedNote = typedText(t, rl, pic);
    texts.typed.hidden = !typedNote;
    texts.typed.textContent = typedNote;
    texts.demo.hidden = true;
    demoButton.disabled = pic.state !== 'locked' || !pic.lock;
    texts.status.textContent = statusText(t, scene.look.plan, pic);
    for (const f of listeners) f(pic);
    stage.render();
  }

  stage.start();
  const ctx = { el, rl, t, opts, kindOf, demoButton, picture: () => pic, onShow: (f) => listeners.push(f) };
  const common = {
    el,
    destroy() {
      runner.stop();
      stage.destroy();
      el.remove();
    },
    // For the tests: the last demo (its angles and phases) and the angles drawn.
    get lockDemo() {
      return runner.demo;
    },
    get drawn() {
      return pic && { seq: pic.seq, angles: [...pic.angles] };
    },
  };
  if (opts.converter) {
    pageControls(ctx);
    const ignored = [...new Set(opts.state ? [...opts.state.keys()] : [])].map((key) =>
      t('{key} (on this page the gimbal follows the converter)', { key }),
    );
    return Object.assign(common, { show, ignored });
  }
  const own = ownControls(ctx, show);
  return Object.assign(common, { show: own.show, getState: own.getState, ignored: own.ignored });
}

// On the page: sliders and the Gimbal lock button set the converter's Euler
// angles, in its sequence, as if typed there (converter.setEuler), so the
// whole page stays one rotation; the converter's change comes back through
// show().
function pageControls({ el, rl, t, opts, kindOf, demoButton, picture, onShow }) {
  // The drawn angles with angle i (or θ2, for the lock) changed.
  const set = (change) => {
    const pic = picture();
    if (!pic) return;
    const angles = [...pic.angles];
    change(angles, pic);
    opts.converter.setEuler(pic.seq, angles);
  };
  const sliders = angleSliders(rl, t, (i, x) => set((angles) => (angles[i] = x)));
  const lockButton = h('button', {
    type: 'button',
    class: 'gimbal-lock-button',
    title: t('Set the middle angle to where the outer and inner axes line up; press again for the other lock'),
    text: t('Gimbal lock'),
  });
  lockButton.addEventListener('click', () => set((angles, pic) => (angles[1] = lockTarget(kindOf(pic.seq), angles[1]))));
  onShow((pic) => sliders.set(pic.angles));
  el.prepend(h('div', { class: 'gimbal-controls' }, sliders.el, lockButton, demoButton));
}

// The gimbal's own controls when it is alone: the sequence, intrinsic or
// extrinsic, three angles (through the core's parseAngle) as fields and as
// sliders, the unit, and a button that moves the middle angle to the lock
// (the core's list of sequences says where: 90° for Tait-Bryan sequences, 0°
// for proper Euler ones, where the outer and inner axes are the same letter).
function ownControls({ el, rl, t, opts, kindOf, demoButton, onShow }, draw) {
  const cfg = readSettings(opts);
  const intrinsicAxes = rl.playground
    .eulerSequences()
    .filter((k) => k.intrinsic)
    .map((k) => k.seq);
  const { onState = () => {} } = opts;
  const state = { degrees: cfg.degrees, seq: PRESET.seq, texts: null, mounted: false };
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const inUnit = (deg) => (state.degrees ? String(deg) : fmt(rl.parseAngle(String(deg), 'deg'), 6));
  const presetTexts = () => PRESET.angles.map(inUnit);
  const start = readStart(cfg, rl, state);
  state.seq = start ? start.seq : PRESET.seq;

  const c = ownWidgets(t, intrinsicAxes, state, start ? start.texts : presetTexts());
  const sliders = angleSliders(rl, t, (i, x, text) => {
    // The slider's whole degrees as typed; with their unit in radian mode,
    // so that 90° stays exact (1.570796 would be 3e-7 rad off the lock).
    c.fields[i].value = state.degrees ? text : `${text}°`;
    update();
  });
  onShow((pic) => sliders.set(pic.angles));
  el.prepend(c.controls, h('div', { class: 'gimbal-controls' }, sliders.el, demoButton));
  const seq = () => (c.kind.value === 'intrinsic' ? c.seqSelect.value : c.seqSelect.value.toLowerCase());
  const setSeq = (s) => {
    c.seqSelect.value = s.toUpperCase();
    c.kind.value = s === s.toUpperCase() ? 'intrinsic' : 'extrinsic';
  };
  setSeq(state.seq);

  function getState() {
    const pairs = [];
    if (state.texts && (state.seq !== PRESET.seq || state.texts.join(',') !== presetTexts().join(',')))
      pairs.push(['euler', `${state.seq}:${state.texts.join(',')}`]);
    if (!state.degrees) pairs.push(['rad', '']);
    return pairs;
  }

  function update() {
    const angles = readAngles(rl, t, c.fields, unit());
    if (!angles) return; // the field says what is wrong; the last drawing stays
    state.seq = seq();
    state.texts = c.fields.map((f) => f.value.trim());
    // The rings turn by the angles as typed: at the lock or out of range the
    // core's own angles for this rotation differ, and the gimbal says so.
    draw(rl.analyze({ euler: { seq: state.seq, angles } }, { seq: state.seq }), { seq: state.seq, angles });
    if (state.mounted) onState();
  }

  // A rotation from the host (the converter's keys): its angles in the
  // sequence the host analysed it in.
  function show(a) {
    if (!a) return;
    setSeq(a.euler.seq);
    a.euler.angles.forEach((x, i) => (c.fields[i].value = fmt(state.degrees ? x * RAD_TO_DEG : x, state.degrees ? 4 : 6)));
    update();
  }

  ownEvents(rl, c, state, { update, unit, seq, kindOf });
  update();
  state.mounted = true; // onState() only for changes after mount
  return { show, getState, ignored: cfg.ignored };
}

// euler=: any rotation the core reads (lib/permalink.js readRotation);
// ZYX:a,b,c keeps its angles as typed, other Euler angles (code) their
// values, any other form its Euler angles from the core in the preset's
// sequence. Undefined without the key (or when it does not read).
function readStart(cfg, rl, state) {
  return cfg.read('euler', (v) => {
    const input = readRotation(v, rl, { degrees: state.degrees, order: cfg.order });
    const texts = input.euler && typedEntries(v, [input.euler.seq], 3);
    if (texts) return { seq: input.euler.seq, texts };
    const e = input.euler || rl.analyze(input, { seq: PRESET.seq }).euler;
    return { seq: e.seq, texts: e.angles.map((x) => (state.degrees ? fmt(x * RAD_TO_DEG, 10) : String(x))) };
  });
}

// The alone gimbal's form: sequence, kind, three angle fields, unit, lock.
function ownWidgets(t, intrinsicAxes, state, texts) {
  const seqSelect = h(
    'select',
    { 'aria-label': t('Gimbal Euler sequence') },
    intrinsicAxes.map((s) => h('option', { value: s, text: s })),
  );
  const kind = h('select', { 'aria-label': t('Gimbal intrinsic or extrinsic') }, [
    h('option', { value: 'intrinsic', text: t('Intrinsic') }),
    h('option', { value: 'extrinsic', text: t('Extrinsic') }),
  ]);
  const fields = [1, 2, 3].map((n, i) => field(t('Gimbal angle {n}', { n }), { value: texts[i], size: 7 }));
  const unitLabels = fields.map(() => h('span', { class: 'gimbal-unit', text: state.degrees ? '°' : 'rad' }));
  const degreesBox = h('input', { type: 'checkbox', checked: state.degrees, 'aria-label': t('Gimbal angles in degrees') });
  const lockButton = h('button', {
    type: 'button',
    class: 'gimbal-lock-button',
    title: t('Set the middle angle to where the outer and inner axes line up; press again for the other lock'),
    text: t('Gimbal lock'),
  });
  const controls = h(
    'div',
    { class: 'gimbal-controls' },
    h('label', { class: 'gimbal-setting' }, h('span', { text: t('Sequence') }), seqSelect),
    kind,
    h(
      'span',
      { class: 'gimbal-angles' },
      fields.map((f, i) => h('label', { class: 'gimbal-angle' }, h('span', { class: 'comp', text: `θ${i + 1}` }), f.el, unitLabels[i])),
    ),
    h('label', { class: 'gimbal-setting' }, degreesBox, h('span', { text: t('Degrees') })),
    lockButton,
  );
  return { seqSelect, kind, fields, unitLabels, degrees: degreesBox, lockButton, controls };
}

// The angles of the fields through the core, or null after marking the
// fields that do not read.
function readAngles(rl, t, fields, unit) {
  const angles = [];
  let ok = true;
  for (const f of fields) {
    try {
      angles.push(rl.parseAngle(f.value, unit));
      f.setError('');
    } catch (e) {
      f.setError(errorText(e, t));
      ok = false;
    }
  }
  return ok ? angles : null;
}

function ownEvents(rl, c, state, { update, unit, seq, kindOf }) {
  for (const f of c.fields) f.input.addEventListener('input', update);
  c.seqSelect.addEventListener('change', update);
  c.kind.addEventListener('change', update);
  c.degrees.addEventListener('change', () => {
    let angles;
    try {
      angles = c.fields.map((f) => rl.parseAngle(f.value, unit()));
    } catch {
      c.degrees.checked = state.degrees; // a field says what is wrong; fix it first
      return;
    }
    state.degrees = c.degrees.checked;
    c.unitLabels.forEach((l) => (l.textContent = state.degrees ? '°' : 'rad'));
    angles.forEach((x, i) => (c.fields[i].value = fmt(state.degrees ? x * RAD_TO_DEG : x, state.degrees ? 4 : 6)));
    update();
  });
  c.lockButton.addEventListener('click', () => {
    // The lock angle as a text that reads back exactly (1.5707963267948966,
    // not 1.570796, which is 3e-7 rad off: outside the lock band).
    let second = NaN;
    try {
      second = rl.parseAngle(c.fields[1].value, unit());
    } catch {
      // a field that does not read: the sequence's first lock
    }
    const lock = lockTarget(kindOf(seq()), second);
    c.fields[1].value = state.degrees ? fmt(lock * RAD_TO_DEG, 10) : String(lock);
    update();
  });
}
