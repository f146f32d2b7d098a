// The quaternion calculator: q1 q2 next to q2 q1, what conjugate, inverse
// and norm are, and what a product means as rotations (q2 q1: q1 first, then
// q2). Every number comes from the core; the page only compares what it
// prints.
//
// A quaternion that is not of length 1 still turns v by q v q⁻¹, as q / ‖q‖
// does, but q v q* = ‖q‖² q v q⁻¹ also scales v by ‖q‖²: each quaternion's
// card shows both, from the core's products (rl.quatMultiply with
// rl.quatConjugate and rl.quatInverse), and the rows of "Products as
// rotations" (rl.rotateVector, which turns by q / ‖q‖) are labelled with q⁻¹
// when q1 or q2 is not a unit quaternion.
// Settings (kit/state.js): q1, q2 (quaternions), v (a vector), rad.
import { errorText, h } from '../lib/dom.js';
import { WXYZ, XYZ } from '../kit/constants.js';
import { componentRow, readTextFields as readFields, textField as field } from '../kit/fields.js';
import { formatNumber as fmt, formatVector as fmtVec, RAD_TO_DEG } from '../kit/format.js';
import { joinList as writeVector } from '../kit/list.js';
import { readQuat, readVector, widgetState as settings, writeQuat } from '../kit/state.js';
import { registerZh } from '../lib/i18n.js';
import { translateWarning } from '../lib/messages.js';

const HALF = 'sqrt(2)/2';
const PRESET = { q1: { w: HALF, x: HALF, y: '0', z: '0' }, q2: { w: HALF, x: '0', y: HALF, z: '0' }, v: ['0', '1', '0'] };

registerZh({
  'Quaternion {n} {c}': '四元数 {n} {c}',
  'Quaternion v {c}': '四元数 v {c}',
  'Quaternion calculator angles in deg': '四元数计算器：角度制',
  'Quaternion calculator order': '四元数计算器：分量顺序',
  Degrees: '角度制',
  'Order': '顺序',
  'q1, q2 and a vector v': 'q1、q2 和向量 v',
  'q = w + xi + yj + zk; fields take expressions such as sqrt(2)/2 or cos(pi/8).':
    'q = w + xi + yj + zk；输入框可以写表达式，例如 sqrt(2)/2 或 cos(pi/8)。',
  'The order matters': '顺序很重要',
  'Products as rotations': '乘积作为旋转',
  'q2 q1 means q1 first, then q2': 'q2 q1 表示先 q1、后 q2',
  'q1 v q1* (v turned by q1)': 'q1 v q1*（v 被 q1 转动）',
  'q2 (q1 v q1*) q2* (then by q2)': 'q2 (q1 v q1*) q2*（再被 q2 转动）',
  '(q1 q2) v (q1 q2)* (q2 first)': '(q1 q2) v (q1 q2)*（先 q2）',
  'q1 v q1⁻¹ (v turned by q1)': 'q1 v q1⁻¹（v 被 q1 转动）',
  'q2 (q1 v q1⁻¹) q2⁻¹ (then by q2)': 'q2 (q1 v q1⁻¹) q2⁻¹（再被 q2 转动）',
  '(q1 q2) v (q1 q2)⁻¹ (q2 first)': '(q1 q2) v (q1 q2)⁻¹（先 q2）',
  'q1 or q2 is not a unit quaternion, so these rows use q⁻¹: q v q⁻¹ turns v as q / ‖q‖ does, while q v q* would also scale it by ‖q‖².':
    'q1 或 q2 不是单位四元数，所以这几行用 q⁻¹：q v q⁻¹ 转动 v 的效果和 q / ‖q‖ 相同，而 q v q* 还会把 v 的长度乘以 ‖q‖²。',
  'As with matrices, (q2 q1) v (q2 q1)* = q2 (q1 v q1*) q2*: the factor next to v acts first.':
    '和矩阵一样，(q2 q1) v (q2 q1)* = q2 (q1 v q1*) q2*：紧挨着 v 的因子先起作用。',
  'q{n} on its own': '单独看 q{n}',
  'as a rotation': '作为旋转',
  'q{n}* (conjugate: negate x, y, z)': 'q{n}*（共轭：x、y、z 取相反数）',
  'q{n} / ‖q{n}‖ (normalised)': 'q{n} / ‖q{n}‖（归一化）',
  'the identity (no axis)': '单位旋转（没有转轴）',
  '{angle} about {axis}': '绕 {axis} 转 {angle}',
  '{warning} Its inverse is not its conjugate: q{n} v q{n}* turns v and multiplies its length by ‖q{n}‖² = {norm2}, while q{n} v q{n}⁻¹ only turns it, as q{n} / ‖q{n}‖ does.':
    '{warning}它的逆不等于它的共轭：q{n} v q{n}* 既转动 v，又把 v 的长度乘以 ‖q{n}‖² = {norm2}；q{n} v q{n}⁻¹ 只转动 v，作用和 q{n} / ‖q{n}‖ 相同。',
  'A unit quaternion: ‖q‖ = 1, so q⁻¹ = q*: the conjugate is the rotation that undoes q.':
    '单位四元数：‖q‖ = 1，所以 q⁻¹ = q*：共轭就是撤销 q 的旋转。',
  'q1 q2 = q2 q1 here: q1 and q2 turn about the same axis (their vector parts are parallel, or one of them has none). Rotations about one axis commute: their angles just add.':
    '这里 q1 q2 = q2 q1：q1 和 q2 绕同一个轴转动（它们的向量部分平行，或其中一个没有向量部分）。绕同一个轴的旋转可以交换：转角直接相加。',
  'q1 q2 = −q2 q1: different quaternions, yet the same rotation, since q and −q rotate alike. This happens for two half turns about perpendicular axes.':
    'q1 q2 = −q2 q1：四元数不同，旋转却相同，因为 q 和 −q 表示同一个旋转。绕互相垂直的两个轴各转半圈时就会这样。',
  'q1 q2 ≠ q2 q1: quaternion multiplication is not commutative. Only the vector part can differ: q1 q2 − q2 q1 = 2 (v1 × v2), which is zero only when the vector parts v1 and v2 are parallel.':
    'q1 q2 ≠ q2 q1：四元数乘法不满足交换律。只有向量部分可能不同：q1 q2 − q2 q1 = 2 (v1 × v2)，只有当向量部分 v1 和 v2 平行时它才为零。',
  '✗ the two routes differ': '✗ 两种算法结果不同',
});

// Two results are "the same" when they print the same to 6 decimals.
const samePrinted = (a, b) => a.length === b.length && a.every((x, i) => fmt(x) === fmt(b[i]));

export function mountQuatCalc(root, rl, opts = {}) {
  const cfg = settings(opts);
  const { t } = cfg;
  const state = { degrees: cfg.degrees, last: null, texts: null };
  const comps = () => cfg.comps;
  const list = (q) => comps().map((c) => q[c]);
  const quat = (q) =>
    `(${list(q)
      .map((x) => fmt(x, 4))
      .join(', ')})`;
  const showAngle = (r) => (state.degrees ? `${fmt(r * RAD_TO_DEG, 4)}°` : `${fmt(r, 6)} rad`);

  // Settings: each as typed, the preset where it does not read. A zero
  // quaternion reads, but has no inverse and is no rotation: the core says so.
  const start = {
    q1: cfg.read('q1', (x) => readQuat(x, rl, cfg.order, cfg.degrees)) || PRESET.q1,
    q2: cfg.read('q2', (x) => readQuat(x, rl, cfg.order, cfg.degrees)) || PRESET.q2,
    v: cfg.read('v', (x) => readVector(x, rl)) || PRESET.v,
  };
  for (const key of ['q1', 'q2']) {
    try {
      rl.quatInverse(Object.fromEntries(WXYZ.map((c) => [c, rl.parseNumber(start[key][c])])));
    } catch (e) {
      cfg.refuse(key, e);
      start[key] = PRESET[key];
    }
  }

  const quatFields = (n, values) =>
    Object.fromEntries(WXYZ.map((c) => [c, field(t('Quaternion {n} {c}', { n, c }), { value: values[c] })]));
  const q1 = quatFields(1, start.q1);
  const q2 = quatFields(2, start.q2);
  const v = XYZ.map((c, i) => field(t('Quaternion v {c}', { c }), { value: start.v[i] }));
  const q1Row = h('div');
  const q2Row = h('div');

  const degrees = h('input', { type: 'checkbox', checked: state.degrees, 'aria-label': t('Quaternion calculator angles in deg') });
  // The order is the host's: this switch asks the host to change it.
  const order =
    typeof opts.onOrder === 'function'
      ? h(
          'select',
          { 'aria-label': t('Quaternion calculator order') },
          h('option', { value: 'wxyz', text: 'w, x, y, z', selected: cfg.order === 'wxyz' }),
          h('option', { value: 'xyzw', text: 'x, y, z, w (scipy)', selected: cfg.order === 'xyzw' }),
        )
      : null;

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
  const compLabels = { q1v: h('span'), then: h('span'), q21v: h('span'), q12v: h('span') };
  const compVerdict = h('p', { class: 'verdict' });
  const compInverse = h('p', { class: 'note comp-inverse', hidden: true });

  const single = (n) => {
    const out = { rotation: code(), conj: code(), norm2: code(), inv: code(), qinv: code(), unit: code(), vStar: code(), vInv: code() };
    const note = h('p', { class: 'note' });
    const el = h(
      'section',
      { class: 'card' },
      h('h3', { text: t('q{n} on its own', { n }) }),
      h(
        'dl',
        { class: 'results' },
        line(t('as a rotation'), out.rotation),
        line(t('q{n}* (conjugate: negate x, y, z)', { n }), out.conj),
        line(`‖q${n}‖² = q${n} q${n}*`, out.norm2),
        line(`q${n}⁻¹ = q${n}* / ‖q${n}‖²`, out.inv),
        line(`q${n} q${n}⁻¹`, out.qinv),
        line(t('q{n} / ‖q{n}‖ (normalised)', { n }), out.unit),
        line(`q${n} v q${n}*`, out.vStar),
        line(`q${n} v q${n}⁻¹`, out.vInv),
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
    h('div', { class: 'controls' }, h('label', {}, degrees, ' ', t('Degrees')), order ? h('label', {}, t('Order'), ' ', order) : null),
    h(
      'div',
      { class: 'cards' },
      h(
        'section',
        { class: 'card' },
        h('h3', { text: t('q1, q2 and a vector v') }),
        h('p', { class: 'group-label', text: 'q1' }),
        q1Row,
        h('p', { class: 'group-label', text: 'q2' }),
        q2Row,
        h('p', { class: 'group-label', text: 'v' }),
        componentRow(v, XYZ),
        h('p', { class: 'note', text: t('q = w + xi + yj + zk; fields take expressions such as sqrt(2)/2 or cos(pi/8).') }),
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: t('The order matters') }),
        h('div', { class: 'side-by-side' }, p12.el, p21.el),
        verdict,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: t('Products as rotations') }),
        h('p', { class: 'formula', text: t('q2 q1 means q1 first, then q2') }),
        h(
          'dl',
          { class: 'results' },
          line(compLabels.q1v, comp.q1v),
          line(compLabels.then, comp.then),
          line(compLabels.q21v, comp.q21v),
          line(compLabels.q12v, comp.q12v),
        ),
        compVerdict,
        compInverse,
        h('p', { class: 'note', text: t('As with matrices, (q2 q1) v (q2 q1)* = q2 (q1 v q1*) q2*: the factor next to v acts first.') }),
      ),
      s1.el,
      s2.el,
    ),
  );
  root.append(el);

  function layoutRows() {
    const c = comps();
    q1Row.replaceChildren(
      componentRow(
        c.map((k) => q1[k]),
        c,
      ),
    );
    q2Row.replaceChildren(
      componentRow(
        c.map((k) => q2[k]),
        c,
      ),
    );
  }

  // v as the pure quaternion (0, v), and the vector part of one.
  const pure = (p) => ({ w: 0, x: p[0], y: p[1], z: p[2] });
  const vectorPart = (q) => [q.x, q.y, q.z];
  // q v r, r the conjugate or the inverse of q: the core's products.
  const sandwich = (q, p, r) => vectorPart(rl.quatMultiply(rl.quatMultiply(q, pure(p)), r));

  // Everything shown for one quaternion and v; throws (from the core) for a
  // zero one.
  function alone(q, p) {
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
      vStar: sandwich(q, p, conj),
      vInv: sandwich(q, p, inv),
    };
  }

  // fn's result, or null after showing the core's message on f.
  function attempt(fn, f) {
    try {
      return fn();
    } catch (e) {
      f.setError(errorText(e, t));
      return null;
    }
  }

  function showAlone(s, a, n) {
    s.out.rotation.textContent = a.identity
      ? t('the identity (no axis)')
      : t('{angle} about {axis}', { angle: showAngle(a.axisAngle.angle), axis: fmtVec(a.axisAngle.axis) });
    s.out.conj.textContent = quat(a.conj);
    s.out.norm2.textContent = fmt(a.norm2);
    s.out.inv.textContent = quat(a.inv);
    s.out.qinv.textContent = quat(a.qinv);
    s.out.unit.textContent = quat(a.unit);
    s.out.vStar.textContent = fmtVec(a.vStar);
    s.out.vInv.textContent = fmtVec(a.vInv);
    s.note.textContent = a.notUnit
      ? t(
          '{warning} Its inverse is not its conjugate: q{n} v q{n}* turns v and multiplies its length by ‖q{n}‖² = {norm2}, while q{n} v q{n}⁻¹ only turns it, as q{n} / ‖q{n}‖ does.',
          { warning: translateWarning(a.notUnit, t), n, norm2: fmt(a.norm2) },
        )
      : t('A unit quaternion: ‖q‖ = 1, so q⁻¹ = q*: the conjugate is the rotation that undoes q.');
  }

  function showProduct(p, q, other) {
    p.body.replaceChildren(
      ...comps().map((c) =>
        h(
          'div',
          { class: fmt(q[c]) === fmt(other[c]) ? 'comp-row' : 'comp-row differs' },
          h('span', { class: 'comp', text: c }),
          h('code', { text: fmt(q[c]) }),
        ),
      ),
    );
  }

  function explainOrder(r) {
    if (samePrinted(list(r.p12), list(r.p21)))
      return t(
        'q1 q2 = q2 q1 here: q1 and q2 turn about the same axis (their vector parts are parallel, or one of them has none). Rotations about one axis commute: their angles just add.',
      );
    if (samePrinted(rl.matrixFromQuat(r.p12).flat(), rl.matrixFromQuat(r.p21).flat()))
      return t(
        'q1 q2 = −q2 q1: different quaternions, yet the same rotation, since q and −q rotate alike. This happens for two half turns about perpendicular axes.',
      );
    return t(
      'q1 q2 ≠ q2 q1: quaternion multiplication is not commutative. Only the vector part can differ: q1 q2 − q2 q1 = 2 (v1 × v2), which is zero only when the vector parts v1 and v2 are parallel.',
    );
  }

  // The rows of "Products as rotations" turn v by q / ‖q‖ (rl.rotateVector):
  // that is q v q* for unit quaternions, q v q⁻¹ for any.
  function labelProducts(unit) {
    compLabels.q1v.textContent = unit ? t('q1 v q1* (v turned by q1)') : t('q1 v q1⁻¹ (v turned by q1)');
    compLabels.then.textContent = unit ? t('q2 (q1 v q1*) q2* (then by q2)') : t('q2 (q1 v q1⁻¹) q2⁻¹ (then by q2)');
    compLabels.q21v.textContent = unit ? '(q2 q1) v (q2 q1)*' : '(q2 q1) v (q2 q1)⁻¹';
    compLabels.q12v.textContent = unit ? t('(q1 q2) v (q1 q2)* (q2 first)') : t('(q1 q2) v (q1 q2)⁻¹ (q2 first)');
    compInverse.hidden = unit;
    compInverse.textContent = unit
      ? ''
      : t(
          'q1 or q2 is not a unit quaternion, so these rows use q⁻¹: q v q⁻¹ turns v as q / ‖q‖ does, while q v q* would also scale it by ‖q‖².',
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
    const unit = !r.a1.notUnit && !r.a2.notUnit;
    labelProducts(unit);
    const same = samePrinted(r.then, r.q21v);
    const route = unit ? '✓ q2 (q1 v q1*) q2* = (q2 q1) v (q2 q1)*' : '✓ q2 (q1 v q1⁻¹) q2⁻¹ = (q2 q1) v (q2 q1)⁻¹';
    compVerdict.textContent = same ? route : t('✗ the two routes differ');
    compVerdict.classList.toggle('bad', !same);
    showAlone(s1, r.a1, 1);
    showAlone(s2, r.a2, 2);
  }

  function update() {
    const toQuat = (vals) => vals && Object.fromEntries(WXYZ.map((c, i) => [c, vals[i]]));
    const a = toQuat(
      readFields(
        WXYZ.map((c) => q1[c]),
        rl.parseNumber,
        t,
      ),
    );
    const b = toQuat(
      readFields(
        WXYZ.map((c) => q2[c]),
        rl.parseNumber,
        t,
      ),
    );
    const p = readFields(v, rl.parseNumber, t);
    if (!a || !b || !p) return; // the fields say what is wrong; the last result stays
    // Each step's error goes to the input it comes from: a zero quaternion,
    // or a result too large to represent.
    const a1 = attempt(() => alone(a, p), q1[comps()[0]]);
    const a2 = attempt(() => alone(b, p), q2[comps()[0]]);
    const products = a1 && a2 && attempt(() => ({ p12: rl.quatMultiply(a, b), p21: rl.quatMultiply(b, a) }), q1[comps()[0]]);
    const turned =
      products &&
      attempt(() => {
        const q1v = rl.rotateVector(a, p);
        return { q1v, then: rl.rotateVector(b, q1v), q21v: rl.rotateVector(products.p21, p), q12v: rl.rotateVector(products.p12, p) };
      }, v[0]);
    if (!turned) return;
    state.last = { ...products, ...turned, a1, a2 };
    const texts = (fields) => Object.fromEntries(WXYZ.map((c) => [c, fields[c].value.trim()]));
    state.texts = { q1: texts(q1), q2: texts(q2), v: v.map((f) => f.value.trim()) };
    render();
    cfg.changed(getState());
  }

  function getState() {
    const pairs = [];
    const same = (x, y) => WXYZ.every((c) => x[c] === y[c]);
    if (state.texts) {
      for (const key of ['q1', 'q2']) if (!same(state.texts[key], PRESET[key])) pairs.push([key, writeQuat(state.texts[key], cfg.order)]);
      if (state.texts.v.join() !== PRESET.v.join()) pairs.push(['v', writeVector(state.texts.v)]);
    }
    if (!state.degrees) pairs.push(['rad', '']);
    return pairs;
  }

  for (const f of [...Object.values(q1), ...Object.values(q2), ...v]) f.input.addEventListener('input', update);
  degrees.addEventListener('change', () => {
    state.degrees = degrees.checked;
    if (state.last) render();
    cfg.changed(getState());
  });
  if (order) order.addEventListener('change', () => opts.onOrder(order.value));
  layoutRows();
  update();

  return {
    el,
    ignored: cfg.ignored,
    getState,
    destroy() {
      el.remove();
    },
  };
}
