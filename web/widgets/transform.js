// Object ↔ world coordinates: an object placed in the world by a rotation R
// and a translation t, and one point written in both frames. Typing either
// form of the point updates the other, p_w = R p_o + t one way and
// p_o = Rᵀ (p_w − t) the other; every number comes from the core.
import { componentRow, errorText, field, fmt, fmtVec, h, readFields } from '../lib/dom.js';

const WXYZ = ['w', 'x', 'y', 'z'];
const XYZ = ['x', 'y', 'z'];
const HALF = 'sqrt(2)/2';




export function mountTransform(root, rl, { converter } = {}) {
  // The point form the person typed last; changing R or t keeps it and moves the other.
  const state = { anchor: 'object' };

  const rot = WXYZ.map((c, i) => field(`Transform rotation ${c}`, { value: [HALF, '0', '0', HALF][i] }));
  const t = XYZ.map((c, i) => field(`Transform t ${c}`, { value: ['1', '2', '0'][i] }));
  const objectPoint = XYZ.map((c, i) => field(`Transform point ${c}`, { value: ['1', '0', '0'][i] }));
  const worldPoint = XYZ.map((c) => field(`Transform world point ${c}`));

  const useConverter = converter
    ? h('button', { type: 'button', text: 'Use the converter’s rotation', title: 'Copy the converter’s current quaternion into q' })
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
        h('h3', { text: 'The object in the world' }),
        h('p', { class: 'group-label', text: 'rotation q (w, x, y, z)' }),
        componentRow(rot, WXYZ),
        h('p', { class: 'group-label', text: 'translation t' }),
        componentRow(t, XYZ),
        h('p', { class: 'group-label', text: 'R = matrix of q' }),
        matrix,
        rotNote,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'One point, two frames' }),
        h('p', { class: 'group-label', text: 'p_o, in object coordinates' }),
        componentRow(objectPoint, XYZ),
        h('p', { class: 'group-label', text: 'p_w, in world coordinates' }),
        componentRow(worldPoint, XYZ),
        anchorNote,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'The formulas' }),
        h('p', { class: 'formula', text: 'p_w = R p_o + t\np_o = Rᵀ (p_w − t)' }),
        h(
          'dl',
          { class: 'results' },
          line('R p_o', out.rotated),
          line('p_w = R p_o + t (object → world)', out.toWorld),
          line('p_o = Rᵀ (p_w − t) (world → object)', out.toObject),
          line('check: world → object of p_w', out.roundTrip),
        ),
        h('p', {
          class: 'note',
          text: 'The columns of R are the object’s x, y, z axes written in world coordinates, and t is where the object’s origin is. Rᵀ undoes R because R is orthogonal.',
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
    const q = readFields(rot, rl.parseNumber);
    const tv = readFields(t, rl.parseNumber);
    const [typedFields, otherFields] = state.anchor === 'object' ? [objectPoint, worldPoint] : [worldPoint, objectPoint];
    const typed = readFields(typedFields, rl.parseNumber);
    if (!q || !tv || !typed) return; // the fields say what is wrong; the last result stays
    const r = { w: q[0], x: q[1], y: q[2], z: q[3] };
    let res;
    try {
      res = compute(r, tv, typed);
    } catch (e) {
      // A zero quaternion ("q is the zero quaternion", named q or r by the
      // function that refused it), or a result too large to represent.
      const text = errorText(e);
      (/^[qr] /.test(text) ? rot : typedFields)[0].setError(text);
      return;
    }
    write(otherFields, state.anchor === 'object' ? res.pw : res.po);
    matrix.replaceChildren(...res.m.flat().map((x) => h('code', { text: fmt(x, 4) })));
    rotNote.textContent = res.notUnit ? res.notUnit.message : 'q is a unit quaternion; R is its rotation matrix.';
    anchorNote.textContent =
      state.anchor === 'object'
        ? 'You typed p_o: p_w follows, and changing R or t moves the point with the object.'
        : 'You typed p_w: p_o follows, and changing R or t keeps the point where it is in the world.';
    out.rotated.textContent = fmtVec(res.rotated);
    out.toWorld.textContent = fmtVec(res.toWorld);
    out.toObject.textContent = fmtVec(res.toObject);
    out.roundTrip.textContent = `${fmtVec(res.roundTrip)} = p_o`;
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

  for (const f of [...rot, ...t]) f.input.addEventListener('input', () => update('pose'));
  for (const f of objectPoint) f.input.addEventListener('input', () => update('object'));
  for (const f of worldPoint) f.input.addEventListener('input', () => update('world'));
  if (useConverter)
    useConverter.addEventListener('click', () => {
      const q = converter.analysis && converter.analysis.quat;
      if (!q) return;
      // 15 decimals: the quaternion as the converter has it, without 1e-17 noise.
      WXYZ.forEach((c, i) => (rot[i].value = fmt(q[c], 15)));
      update('pose');
    });
  update('object');

  return {
    el,
    destroy() {
      el.remove();
    },
  };
}
