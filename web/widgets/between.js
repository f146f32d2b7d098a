// Rotation between two vectors: the minimal rotation taking direction a to
// direction b, built as in the lecture (axis along a × b, angle between a and
// b), with what is special when they are parallel or opposite. Every number
// comes from the core; the parallel and opposite cases are the core's
// AXIS_UNDEFINED and AXIS_SIGN_AMBIGUOUS warnings, not a threshold of ours.
import { RAD_TO_DEG, componentRow, errorText, field, fmt, fmtVec, h, readFields } from '../lib/dom.js';

const XYZ = ['x', 'y', 'z'];



const quat = (q) => fmtVec([q.w, q.x, q.y, q.z]);
// A half turn is q = (0, u): the axis rotationBetween chose is its vector part,
// with the sign it chose (axisAngleFromQuat may report −u, the same rotation).
const halfTurnAxis = (q) => fmtVec([q.x, q.y, q.z]);

export function mountBetween(root, rl) {
  const state = { degrees: true, last: null };
  const a = XYZ.map((c, i) => field(`Between a ${c}`, { value: ['1', '0', '0'][i] }));
  const b = XYZ.map((c, i) => field(`Between b ${c}`, { value: ['0', '1', '0'][i] }));
  const degrees = h('input', { type: 'checkbox', checked: true, 'aria-label': 'Between angles in deg' });

  const out = {
    quat: h('code'),
    axis: h('code'),
    angle: h('code'),
    check: h('code'),
  };
  const caseNote = h('p', { class: 'case', role: 'status' });
  const line = (term, value) => h('div', { class: 'pair' }, h('dt', {}, term), h('dd', {}, value));

  const el = h(
    'div',
    { class: 'widget tool tool-between' },
    h('div', { class: 'controls' }, h('label', {}, degrees, ' Degrees')),
    h(
      'div',
      { class: 'cards' },
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'Two directions' }),
        h('p', { class: 'group-label', text: 'a (from)' }),
        componentRow(a, XYZ),
        h('p', { class: 'group-label', text: 'b (to)' }),
        componentRow(b, XYZ),
        h('p', { class: 'note', text: 'Only directions matter: a rotation keeps lengths, so a and b may have any non-zero length.' }),
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'The rotation taking a to b' }),
        h(
          'dl',
          { class: 'results' },
          line('q = rotationBetween(a, b), (w, x, y, z)', out.quat),
          line('axis u = (a × b) / ‖a × b‖', out.axis),
          line('angle θ', out.angle),
          line('check: q a q*', out.check),
        ),
        caseNote,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'Why this rotation' }),
        h('p', { class: 'formula', text: 'u = (a × b) / ‖a × b‖\nθ = atan2(‖a × b‖, a · b)\nq = (cos θ/2, u sin θ/2)' }),
        h('p', {
          class: 'note',
          text:
            'The axis has to be perpendicular to both a and b, so it lies along a × b; the angle is the angle between them. ' +
            'The lecture writes θ = arccos(a·b / ‖a‖‖b‖); RotLab uses atan2, which keeps full precision near 0° and 180° where arccos loses digits.',
        }),
        h('p', {
          class: 'note',
          text:
            'Many rotations take a to b: a half turn about the bisector of a and b does too, and so does any axis that makes equal angles with them. ' +
            'The one about a × b has the smallest angle: it is the minimal rotation.',
        }),
      ),
    ),
  );
  root.append(el);

  const showAngle = (r) => (state.degrees ? `${fmt(r * RAD_TO_DEG, 4)}°` : `${fmt(r, 6)} rad`);

  function explain({ q, aa, codes }) {
    if (codes.has('AXIS_UNDEFINED'))
      return (
        `a and b point the same way: the angle is ${showAngle(aa.angle)} and q is the identity (1, 0, 0, 0). ` +
        'a × b ≈ 0 gives no axis, and none is needed: a turn by 0 is the same about every axis, so the axis is undefined.'
      );
    if (codes.has('AXIS_SIGN_AMBIGUOUS')) {
      return (
        `a and b point in opposite directions: the angle is ${showAngle(aa.angle)}. a × b ≈ 0 gives no axis, and a half turn about any axis perpendicular to a takes a to b: ` +
        'a whole circle of axes, all with the same angle, so the answer is not unique. ' +
        `RotLab chose q = ${quat(q)}, a half turn about ${halfTurnAxis(q)}: when b = −a exactly it takes a × e normalised, with e the coordinate axis least aligned with a, ` +
        'so that cross product never cancels.'
      );
    }
    return 'a and b are neither parallel nor opposite: the axis a × b / ‖a × b‖ is defined and this rotation is unique.';
  }

  function update() {
    const va = readFields(a, rl.parseNumber);
    const vb = readFields(b, rl.parseNumber);
    if (!va || !vb) return; // the fields say what is wrong; the last result stays
    try {
      const q = rl.rotationBetween(va, vb);
      const codes = new Set(rl.analyze({ quat: q }).warnings.map((w) => w.code));
      state.last = { q, aa: rl.axisAngleFromQuat(q), codes, turned: rl.rotateVector(q, va) };
    } catch (e) {
      // The core names the vector ("b is the zero vector, ..."); a result too
      // large to represent comes from the lengths typed into a.
      const text = errorText(e);
      (text.startsWith('b ') ? b : a)[0].setError(text);
      return;
    }
    render();
  }

  function axisText({ q, aa, codes }) {
    if (codes.has('AXIS_UNDEFINED')) return 'undefined (a × b ≈ 0)';
    if (codes.has('AXIS_SIGN_AMBIGUOUS')) return `${halfTurnAxis(q)}, chosen`;
    return fmtVec(aa.axis);
  }

  function render() {
    const { q, aa, turned, codes } = state.last;
    out.quat.textContent = quat(q);
    out.axis.textContent = axisText(state.last);
    out.angle.textContent = showAngle(aa.angle);
    out.check.textContent = `${fmtVec(turned)}, along b`;
    caseNote.textContent = explain(state.last);
    caseNote.dataset.case = codes.has('AXIS_UNDEFINED') ? 'parallel' : codes.has('AXIS_SIGN_AMBIGUOUS') ? 'opposite' : 'general';
  }

  for (const f of [...a, ...b]) f.input.addEventListener('input', update);
  degrees.addEventListener('change', () => {
    state.degrees = degrees.checked;
    if (state.last) render();
  });
  update();

  return {
    el,
    destroy() {
      el.remove();
    },
  };
}
