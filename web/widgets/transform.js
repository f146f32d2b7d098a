// Object ↔ world coordinates: an object placed in the world by a rotation R
// and a translation t, and one point written in both frames. Typing either
// form of the point updates the other, p_w = R p_o + t one way and
// p_o = Rᵀ (p_w − t) the other; every number comes from the core.
// Settings (kit/state.js): rotation (a quaternion, or any rotation
// readRotation reads), translation, and the point typed: point (object
// coordinates) or world (world coordinates).
import { errorText, h } from '../lib/dom.js';
import { WXYZ, XYZ } from '../kit/constants.js';
import { componentRow, readTextFields as readFields, textField as field } from '../kit/fields.js';
import { formatNumber as fmt, formatVector as fmtVec } from '../kit/format.js';
import { joinList as writeVector } from '../kit/list.js';
import { readQuat, readVector, widgetState as settings, writeQuat } from '../kit/state.js';
import { registerZh } from '../lib/i18n.js';
import { translateWarning } from '../lib/messages.js';

const HALF = 'sqrt(2)/2';
const PRESET = { rotation: { w: HALF, x: '0', y: '0', z: HALF }, translation: ['1', '2', '0'], point: ['1', '0', '0'] };

registerZh({
  'Transform rotation {c}': '坐标变换 旋转 {c}',
  'Transform t {c}': '坐标变换 t {c}',
  'Transform point {c}': '坐标变换 点 {c}',
  'Transform world point {c}': '坐标变换 世界坐标点 {c}',
  'Use the converter’s rotation': '使用转换器的旋转',
  'Copy the converter’s current quaternion into q': '把转换器当前的四元数复制到 q',
  'The object in the world': '世界中的物体',
  'rotation q ({comps})': '旋转 q（{comps}）',
  'translation t': '平移 t',
  'R = matrix of q': 'R = q 的旋转矩阵',
  'One point, two frames': '一个点，两个坐标系',
  'p_o, in object coordinates': 'p_o，物体坐标',
  'p_w, in world coordinates': 'p_w，世界坐标',
  'The formulas': '公式',
  'p_w = R p_o + t (object → world)': 'p_w = R p_o + t（物体 → 世界）',
  'p_o = Rᵀ (p_w − t) (world → object)': 'p_o = Rᵀ (p_w − t)（世界 → 物体）',
  'check: world → object of p_w': '验证：p_w 从世界变回物体坐标',
  'The columns of R are the object’s x, y, z axes written in world coordinates, and t is where the object’s origin is. Rᵀ undoes R because R is orthogonal.':
    'R 的三列是物体的 x、y、z 轴在世界坐标中的表示，t 是物体原点所在的位置。因为 R 是正交矩阵，Rᵀ 可以撤销 R。',
  'q is a unit quaternion; R is its rotation matrix.': 'q 是单位四元数；R 是它的旋转矩阵。',
  'You typed p_o: p_w follows, and changing R or t moves the point with the object.':
    '你输入的是 p_o：p_w 随之变化，改变 R 或 t 时这个点跟着物体移动。',
  'You typed p_w: p_o follows, and changing R or t keeps the point where it is in the world.':
    '你输入的是 p_w：p_o 随之变化，改变 R 或 t 时这个点在世界中保持不动。',
  '{v} = p_o': '{v} = p_o',
  'only one of point and world can be typed': '点只能给出 point 或 world 中的一个',
});

export function mountTransform(root, rl, opts = {}) {
  const { converter } = opts;
  const cfg = settings(opts);
  const { t: tr, comps } = cfg;
  // Settings: each as typed, the preset where it does not read. A zero
  // quaternion reads, but is no rotation: the core says so.
  const start = {
    rotation: cfg.read('rotation', (x) => readQuat(x, rl, cfg.order, cfg.degrees)) || PRESET.rotation,
    translation: cfg.read('translation', (x) => readVector(x, rl)) || PRESET.translation,
    point: cfg.read('point', (x) => readVector(x, rl)),
    world: cfg.read('world', (x) => readVector(x, rl)),
  };
  try {
    rl.matrixFromQuat(Object.fromEntries(WXYZ.map((c) => [c, rl.parseNumber(start.rotation[c])])));
  } catch (e) {
    cfg.refuse('rotation', e);
    start.rotation = PRESET.rotation;
  }
  if (start.point && start.world) {
    cfg.refuse('world', Object.assign(new Error(tr('only one of point and world can be typed')), { own: true }));
    start.world = null;
  }

  // The point form the person typed last; changing R or t keeps it and moves the other.
  const state = { anchor: start.world ? 'world' : 'object', texts: null };

  const rot = Object.fromEntries(WXYZ.map((c) => [c, field(tr('Transform rotation {c}', { c }), { value: start.rotation[c] })]));
  const t = XYZ.map((c, i) => field(tr('Transform t {c}', { c }), { value: start.translation[i] }));
  const objectPoint = XYZ.map((c, i) => field(tr('Transform point {c}', { c }), { value: (start.point || PRESET.point)[i] }));
  const worldPoint = XYZ.map((c, i) => field(tr('Transform world point {c}', { c }), { value: start.world ? start.world[i] : '' }));

  const useConverter = converter
    ? h('button', { type: 'button', text: tr('Use the converter’s rotation'), title: tr('Copy the converter’s current quaternion into q') })
    : null;
  const matrix = h('div', { class: 'mat', 'aria-label': 'R' });
  const rotNote = h('p', { class: 'note' });
  const anchorNote = h('p', { class: 'note', role: 'status' });
  const out = { toWorld: h('code'), rotated: h('code'), toObject: h('code'), roundTrip: h('code') };
  const line = (term, value) => h('div', { class: 'pair' }, h('dt', {}, term), h('dd', {}, value));

  const el = h(
    'div',
    { class: 'widget tool tool-transform' },
    useConverter ? h('div', { class: 'controls' }, useConverter) : null,
    h(
      'div',
      { class: 'cards' },
      h(
        'section',
        { class: 'card' },
        h('h3', { text: tr('The object in the world') }),
        h('p', { class: 'group-label', text: tr('rotation q ({comps})', { comps: comps.join(', ') }) }),
        componentRow(
          comps.map((c) => rot[c]),
          comps,
        ),
        h('p', { class: 'group-label', text: tr('translation t') }),
        componentRow(t, XYZ),
        h('p', { class: 'group-label', text: tr('R = matrix of q') }),
        matrix,
        rotNote,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: tr('One point, two frames') }),
        h('p', { class: 'group-label', text: tr('p_o, in object coordinates') }),
        componentRow(objectPoint, XYZ),
        h('p', { class: 'group-label', text: tr('p_w, in world coordinates') }),
        componentRow(worldPoint, XYZ),
        anchorNote,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: tr('The formulas') }),
        h('p', { class: 'formula', text: 'p_w = R p_o + t\np_o = Rᵀ (p_w − t)' }),
        h(
          'dl',
          { class: 'results' },
          line('R p_o', out.rotated),
          line(tr('p_w = R p_o + t (object → world)'), out.toWorld),
          line(tr('p_o = Rᵀ (p_w − t) (world → object)'), out.toObject),
          line(tr('check: world → object of p_w'), out.roundTrip),
        ),
        h('p', {
          class: 'note',
          text: tr(
            'The columns of R are the object’s x, y, z axes written in world coordinates, and t is where the object’s origin is. Rᵀ undoes R because R is orthogonal.',
          ),
        }),
      ),
    ),
  );
  root.append(el);

  const write = (fields, values) =>
    fields.forEach((f, i) => {
      f.value = fmt(values[i]);
      f.setError('');
    });

  function update(source) {
    if (source !== 'pose') state.anchor = source;
    const q = readFields(
      WXYZ.map((c) => rot[c]),
      rl.parseNumber,
      tr,
    );
    const tv = readFields(t, rl.parseNumber, tr);
    const [typedFields, otherFields] = state.anchor === 'object' ? [objectPoint, worldPoint] : [worldPoint, objectPoint];
    const typed = readFields(typedFields, rl.parseNumber, tr);
    if (!q || !tv || !typed) return; // the fields say what is wrong; the last result stays
    const r = { w: q[0], x: q[1], y: q[2], z: q[3] };
    let res;
    try {
      res = compute(r, tv, typed);
    } catch (e) {
      // A zero quaternion ("q is the zero quaternion", named q or r by the
      // function that refused it), or a result too large to represent.
      (/^\w+: [qr] /.test(String(e.message)) ? rot[comps[0]] : typedFields[0]).setError(errorText(e, tr));
      return;
    }
    write(otherFields, state.anchor === 'object' ? res.pw : res.po);
    matrix.replaceChildren(...res.m.flat().map((x) => h('code', { text: fmt(x, 4) })));
    rotNote.textContent = res.notUnit ? translateWarning(res.notUnit, tr) : tr('q is a unit quaternion; R is its rotation matrix.');
    anchorNote.textContent =
      state.anchor === 'object'
        ? tr('You typed p_o: p_w follows, and changing R or t moves the point with the object.')
        : tr('You typed p_w: p_o follows, and changing R or t keeps the point where it is in the world.');
    out.rotated.textContent = fmtVec(res.rotated);
    out.toWorld.textContent = fmtVec(res.toWorld);
    out.toObject.textContent = fmtVec(res.toObject);
    out.roundTrip.textContent = tr('{v} = p_o', { v: fmtVec(res.roundTrip) });
    const texts = (fields) => fields.map((f) => f.value.trim());
    state.texts = {
      rotation: Object.fromEntries(WXYZ.map((c) => [c, rot[c].value.trim()])),
      translation: texts(t),
      point: texts(typedFields),
    };
    cfg.changed(getState());
  }

  function getState() {
    const pairs = [];
    if (!state.texts) return pairs;
    const { rotation, translation, point } = state.texts;
    if (WXYZ.some((c) => rotation[c] !== PRESET.rotation[c])) pairs.push(['rotation', writeQuat(rotation, cfg.order)]);
    if (translation.join() !== PRESET.translation.join()) pairs.push(['translation', writeVector(translation)]);
    if (state.anchor === 'world') pairs.push(['world', writeVector(point)]);
    else if (point.join() !== PRESET.point.join()) pairs.push(['point', writeVector(point)]);
    return pairs;
  }

  // Everything shown, from the core; throws what the core throws.
  function compute(r, tv, typed) {
    const { objectToWorld, worldToObject } = rl.playground;
    const m = rl.matrixFromQuat(r);
    const po = state.anchor === 'object' ? typed : worldToObject(r, tv, typed);
    const pw = state.anchor === 'object' ? objectToWorld(r, tv, typed) : typed;
    const toWorld = objectToWorld(r, tv, po);
    return {
      m,
      po,
      pw,
      notUnit: rl.analyze({ quat: r }).warnings.find((w) => w.code === 'NOT_UNIT'),
      rotated: rl.rotateVector(r, po),
      toWorld,
      toObject: worldToObject(r, tv, pw),
      roundTrip: worldToObject(r, tv, toWorld),
    };
  }

  for (const f of [...Object.values(rot), ...t]) f.input.addEventListener('input', () => update('pose'));
  for (const f of objectPoint) f.input.addEventListener('input', () => update('object'));
  for (const f of worldPoint) f.input.addEventListener('input', () => update('world'));
  if (useConverter)
    useConverter.addEventListener('click', () => {
      const q = converter.analysis && converter.analysis.quat;
      if (!q) return;
      // 15 decimals: the quaternion as the converter has it, without 1e-17 noise.
      WXYZ.forEach((c) => (rot[c].value = fmt(q[c], 15)));
      update('pose');
    });
  update(state.anchor);

  return {
    el,
    ignored: cfg.ignored,
    getState,
    destroy() {
      el.remove();
    },
  };
}
