// The quaternion calculator: q1 q2 next to q2 q1, what conjugate, inverse
// and norm are, and what a product means as rotations (q2 q1: q1 first, then
// q2). Every number comes from the core; the page only compares what it
// prints.
import { RAD_TO_DEG, componentRow, errorText, field, fmt, fmtVec, h, readFields } from '../lib/dom.js';

const WXYZ = ['w', 'x', 'y', 'z'];
const XYZW = ['x', 'y', 'z', 'w'];
const XYZ = ['x', 'y', 'z'];
const HALF = 'sqrt(2)/2';



// Two results are "the same" when they print the same to 6 decimals.
const samePrinted = (a, b) => a.length === b.length && a.every((x, i) => fmt(x) === fmt(b[i]));

export function mountQuatCalc(root, rl) {
  const state = { degrees: true, scipy: false, last: null };
  const comps = () => (state.scipy ? XYZW : WXYZ);
  const list = (q) => comps().map((c) => q[c]);
  const quat = (q) => `(${list(q).map((x) => fmt(x, 4)).join(', ')})`;
  const showAngle = (r) => (state.degrees ? `${fmt(r * RAD_TO_DEG, 4)}°` : `${fmt(r, 6)} rad`);

  const quatFields = (n, values) => Object.fromEntries(WXYZ.map((c, i) => [c, field(`Quaternion ${n} ${c}`, { value: values[i] })]));
  const q1 = quatFields(1, [HALF, HALF, '0', '0']);
  const q2 = quatFields(2, [HALF, '0', HALF, '0']);
  const v = XYZ.map((c, i) => field(`Quaternion v ${c}`, { value: ['0', '1', '0'][i] }));
  const q1Row = h('div');
  const q2Row = h('div');

  const degrees = h('input', { type: 'checkbox', checked: true, 'aria-label': 'Quaternion calculator angles in deg' });
  const order = h(
    'select',
    { 'aria-label': 'Quaternion calculator order' },
    h('option', { value: 'wxyz', text: 'w, x, y, z' }),
    h('option', { value: 'xyzw', text: 'x, y, z, w (scipy)' }),
  );

  const code = () => h('code');
  const line = (term, value) => h('div', { class: 'pair' }, h('dt', {}, term), h('dd', {}, value));
  const product = (title) => {
    const body = h('div', { class: 'comps' });
    return { el: h('div', { class: 'product' }, h('h4', { text: title }), body), body };
  };
  const p12 = product('q1 q2');
  const p21 = product('q2 q1');
  const verdict = h('p', { class: 'verdict', role: 'status' });

  const comp = { q1v: code(), then: code(), q21v: code(), q12v: code() };
  const compVerdict = h('p', { class: 'verdict' });

  const single = (n) => {
    const out = { rotation: code(), conj: code(), norm2: code(), inv: code(), qinv: code(), unit: code() };
    const note = h('p', { class: 'note' });
    const el = h(
      'section',
      { class: 'card' },
      h('h3', { text: `q${n} on its own` }),
      h(
        'dl',
        { class: 'results' },
        line('as a rotation', out.rotation),
        line(`q${n}* (conjugate: negate x, y, z)`, out.conj),
        line(`‖q${n}‖² = q${n} q${n}*`, out.norm2),
        line(`q${n}⁻¹ = q${n}* / ‖q${n}‖²`, out.inv),
        line(`q${n} q${n}⁻¹`, out.qinv),
        line(`q${n} / ‖q${n}‖ (normalised)`, out.unit),
      ),
      note,
    );
    return { el, out, note };
  };
  const s1 = single(1);
  const s2 = single(2);

  const el = h(
    'div',
    { class: 'widget tool tool-quatcalc' },
    h('div', { class: 'controls' }, h('label', {}, degrees, ' Degrees'), h('label', {}, 'Order ', order)),
    h(
      'div',
      { class: 'cards' },
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'q1, q2 and a vector v' }),
        h('p', { class: 'group-label', text: 'q1' }),
        q1Row,
        h('p', { class: 'group-label', text: 'q2' }),
        q2Row,
        h('p', { class: 'group-label', text: 'v' }),
        componentRow(v, XYZ),
        h('p', { class: 'note', text: 'q = w + xi + yj + zk; fields take expressions such as sqrt(2)/2 or cos(pi/8).' }),
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'The order matters' }),
        h('div', { class: 'side-by-side' }, p12.el, p21.el),
        verdict,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: 'Products as rotations' }),
        h('p', { class: 'formula', text: 'q2 q1 means q1 first, then q2' }),
        h(
          'dl',
          { class: 'results' },
          line('q1 v q1* (v turned by q1)', comp.q1v),
          line('q2 (q1 v q1*) q2* (then by q2)', comp.then),
          line('(q2 q1) v (q2 q1)*', comp.q21v),
          line('(q1 q2) v (q1 q2)* (q2 first)', comp.q12v),
        ),
        compVerdict,
        h('p', { class: 'note', text: 'As with matrices, (q2 q1) v (q2 q1)* = q2 (q1 v q1*) q2*: the factor next to v acts first.' }),
      ),
      s1.el,
      s2.el,
    ),
  );
  root.append(el);

  function layoutRows() {
    const c = comps();
    q1Row.replaceChildren(componentRow(c.map((k) => q1[k]), c));
    q2Row.replaceChildren(componentRow(c.map((k) => q2[k]), c));
  }

  // Everything shown for one quaternion; throws (from the core) for a zero one.
  function alone(q) {
    const conj = rl.quatConjugate(q);
    const inv = rl.quatInverse(q);
    const codes = rl.analyze({ quat: q }).warnings;
    return {
      axisAngle: rl.axisAngleFromQuat(q),
      identity: codes.some((w) => w.code === 'AXIS_UNDEFINED'),
      notUnit: codes.find((w) => w.code === 'NOT_UNIT'),
      conj,
      norm2: rl.quatMultiply(q, conj).w,
      inv,
      qinv: rl.quatMultiply(q, inv),
      unit: rl.quatNormalize(q),
    };
  }

  // fn's result, or null after showing the core's message on f.
  function attempt(fn, f) {
    try {
      return fn();
    } catch (e) {
      f.setError(errorText(e));
      return null;
    }
  }

  function showAlone(s, a) {
    s.out.rotation.textContent = a.identity ? 'the identity (no axis)' : `${showAngle(a.axisAngle.angle)} about ${fmtVec(a.axisAngle.axis)}`;
    s.out.conj.textContent = quat(a.conj);
    s.out.norm2.textContent = fmt(a.norm2);
    s.out.inv.textContent = quat(a.inv);
    s.out.qinv.textContent = quat(a.qinv);
    s.out.unit.textContent = quat(a.unit);
    s.note.textContent = a.notUnit
      ? `${a.notUnit.message} Its inverse is not its conjugate; as a rotation (q v q*) it acts as q / ‖q‖.`
      : 'A unit quaternion: ‖q‖ = 1, so q⁻¹ = q*: the conjugate is the rotation that undoes q.';
  }

  function showProduct(p, q, other) {
    p.body.replaceChildren(
      ...comps().map((c) =>
        h('div', { class: fmt(q[c]) === fmt(other[c]) ? 'comp-row' : 'comp-row differs' }, h('span', { class: 'comp', text: c }), h('code', { text: fmt(q[c]) })),
      ),
    );
  }

  function explainOrder(r) {
    if (samePrinted(list(r.p12), list(r.p21)))
      return (
        'q1 q2 = q2 q1 here: q1 and q2 turn about the same axis (their vector parts are parallel, or one of them has none). ' +
        'Rotations about one axis commute: their angles just add.'
      );
    if (samePrinted(rl.matrixFromQuat(r.p12).flat(), rl.matrixFromQuat(r.p21).flat()))
      return (
        'q1 q2 = −q2 q1: different quaternions, yet the same rotation, since q and −q rotate alike. ' +
        'This happens for two half turns about perpendicular axes.'
      );
    return (
      'q1 q2 ≠ q2 q1: quaternion multiplication is not commutative. Only the vector part can differ: ' +
      'q1 q2 − q2 q1 = 2 (v1 × v2), which is zero only when the vector parts v1 and v2 are parallel.'
    );
  }

  function render() {
    const r = state.last;
    showProduct(p12, r.p12, r.p21);
    showProduct(p21, r.p21, r.p12);
    verdict.textContent = explainOrder(r);
    verdict.dataset.commute = String(samePrinted(list(r.p12), list(r.p21)));
    comp.q1v.textContent = fmtVec(r.q1v);
    comp.then.textContent = fmtVec(r.then);
    comp.q21v.textContent = fmtVec(r.q21v);
    comp.q12v.textContent = fmtVec(r.q12v);
    const same = samePrinted(r.then, r.q21v);
    compVerdict.textContent = same ? '✓ q2 (q1 v q1*) q2* = (q2 q1) v (q2 q1)*' : '✗ the two routes differ';
    compVerdict.classList.toggle('bad', !same);
    showAlone(s1, r.a1);
    showAlone(s2, r.a2);
  }

  function update() {
    const toQuat = (vals) => vals && Object.fromEntries(WXYZ.map((c, i) => [c, vals[i]]));
    const a = toQuat(readFields(WXYZ.map((c) => q1[c]), rl.parseNumber));
    const b = toQuat(readFields(WXYZ.map((c) => q2[c]), rl.parseNumber));
    const p = readFields(v, rl.parseNumber);
    if (!a || !b || !p) return; // the fields say what is wrong; the last result stays
    // Each step's error goes to the input it comes from: a zero quaternion,
    // or a result too large to represent.
    const a1 = attempt(() => alone(a), q1[comps()[0]]);
    const a2 = attempt(() => alone(b), q2[comps()[0]]);
    const products = a1 && a2 && attempt(() => ({ p12: rl.quatMultiply(a, b), p21: rl.quatMultiply(b, a) }), q1[comps()[0]]);
    const turned =
      products &&
      attempt(() => {
        const q1v = rl.rotateVector(a, p);
        return { q1v, then: rl.rotateVector(b, q1v), q21v: rl.rotateVector(products.p21, p), q12v: rl.rotateVector(products.p12, p) };
      }, v[0]);
    if (!turned) return;
    state.last = { ...products, ...turned, a1, a2 };
    render();
  }

  for (const f of [...Object.values(q1), ...Object.values(q2), ...v]) f.input.addEventListener('input', update);
  degrees.addEventListener('change', () => {
    state.degrees = degrees.checked;
    if (state.last) render();
  });
  order.addEventListener('change', () => {
    state.scipy = order.value === 'xyzw';
    layoutRows();
    if (state.last) render();
  });
  layoutRows();
  update();

  return {
    el,
    destroy() {
      el.remove();
    },
  };
}
