// The converter: five editable forms of one rotation, kept in sync as you
// type, with the warnings of analyze(). Every number comes from the core;
// this module only reads fields, calls rl, and writes fields.
//
// Its state is the page's rotation (lib/permalink.js readLink/writeLink):
// euler, quat, matrix, rotvec, axis + angle, deg | rad. The quaternion order
// is the host's setting (opts.order, opts.onOrder).
//
// Euler angles as given (typed into the Euler fields, set by setEuler — the
// gimbal's sliders —, pasted or in a link) stay as given, in the fields, in
// the link and in `typedEuler`, which the widgets that follow receive with
// the analysis (onChange(analysis, typedEuler)): RotLab's own angles for the
// rotation (analysis.euler) differ from them outside RotLab's ranges or at
// gimbal lock (lib/typedeuler.js), and those widgets say so.
import { errorText, h, uniqueId } from '../lib/dom.js';
import { SEQUENCES } from '../kit/constants.js';
import { readTextFields as readFields, textField as field } from '../kit/fields.js';
import { formatNumber as fmt, RAD_TO_DEG } from '../kit/format.js';
import { registerZh, translator } from '../lib/i18n.js';
import { translateWarning } from '../lib/messages.js';
import { ignoredText, readLink, writeLink } from '../lib/permalink.js';
import { pasteField } from './paste-rotation.js';

// The link keys of the page's one rotation (the WIDGETS entry's keys).
const KEYS = ['euler', 'quat', 'matrix', 'rotvec', 'axis', 'angle', 'deg', 'rad'];
const FORM_KEYS = ['euler', 'quat', 'matrix', 'rotvec', 'axis'];
// The preset's link and the host's order, left out of getState().
const PRESET = new Set(['euler=ZYX:72,45,60', 'deg', 'order=xyzw']);

registerZh({
  Degrees: '角度制',
  ' Degrees': ' 角度制',
  'Euler sequence': '欧拉角顺序',
  'Euler sequence ': '欧拉角顺序 ',
  Intrinsic: '内旋',
  ' Intrinsic': ' 内旋',
  Extrinsic: '外旋',
  ' Extrinsic': ' 外旋',
  'Quaternion order': '四元数分量顺序',
  'Quaternion order ': '四元数分量顺序 ',
  'Matrix row {i} column {j}': '矩阵第 {i} 行第 {j} 列',
  'Euler angle {n}': '欧拉角 {n}',
  'Axis {c}': '旋转轴 {c}',
  Angle: '转角',
  'Rotation vector {c}': '旋转向量 {c}',
  'Quaternion {c}': '四元数 {c}',
  'Use the nearest rotation': '改用最接近的旋转矩阵',
  'Rotation matrix R': '旋转矩阵 R',
  'Euler angles': '欧拉角',
  'Axis-angle': '轴角',
  'Rotation vector θu': '旋转向量 θu',
  'Quaternion q': '四元数 q',
  'axis {c}': '轴 {c}',
  'angle θ': '转角 θ',
  '✓ a rotation': '✓ 是旋转矩阵',
  '✗ not a rotation': '✗ 不是旋转矩阵',
  'Before (as typed)': '之前（输入的矩阵）',
  'After (nearest rotation)': '之后（最接近的旋转矩阵）',
  'q = ({q}) and −q = ({neg}) are the same rotation: q p q* does not change when q changes sign. RotLab shows the one with w ≥ 0.':
    'q = ({q}) 和 −q = ({neg}) 是同一个旋转：q 变号时 q p q* 不变。RotLab 显示 w ≥ 0 的那一个。',
  "Intrinsic {axes}: rotate about the object's own {a}, then its new {b}, then its new {c}. R = {product}.":
    '内旋 {axes}：先绕物体自身的 {a} 轴转，再绕转动后的新 {b} 轴，最后绕新的 {c} 轴。R = {product}。',
  "Extrinsic {axes}: rotate about the world's {a}, then the world's {b}, then the world's {c}. R = {product}.":
    '外旋 {axes}：先绕世界坐标系的 {a} 轴转，再绕世界的 {b} 轴，最后绕世界的 {c} 轴。R = {product}。',
});

function card(title, ...children) {
  return h('section', { class: 'card' }, h('h3', { text: title }), ...children);
}
// The quaternion's card, which css/converter.css widens.
function quatCard(title, ...children) {
  const el = card(title, ...children);
  el.classList.add('quat-card');
  return el;
}

// The rotation keys of `params` as readLink reads them, quaternions in the
// host's order, and what could not be read, translated. Other keys are the
// host's to report.
function readState(params, rl, order, t) {
  const mine = new URLSearchParams();
  const ignored = [];
  let form = null;
  for (const [key, value] of params || []) {
    if (!KEYS.includes(key)) continue;
    if (FORM_KEYS.includes(key)) {
      if (form) {
        ignored.push(t('{key}: only one rotation per link', { key }));
        continue;
      }
      form = key;
    }
    mine.append(key, value);
  }
  const linkOrder = order === 'xyzw' ? 'xyzw' : 'wxyz';
  if (linkOrder === 'xyzw') mine.set('order', 'xyzw');
  const link = readLink(mine.toString(), rl);
  ignored.push(...link.ignored.map((x) => ignoredText(x, t)));
  return { link: { ...link, order: linkOrder }, ignored };
}

export function mountConverter(root, rl, opts = {}) {
  const { onChange = () => {} } = opts;
  const t = translator(opts.lang);
  const state = {
    degrees: true,
    seqAxes: 'ZYX',
    intrinsic: true,
    scipyOrder: opts.order === 'xyzw',
    analysis: null,
    typed: null,
    typedEuler: null,
  };
  let mounted = false; // onState() only for changes after mount()
  const seq = () => (state.intrinsic ? state.seqAxes : state.seqAxes.toLowerCase());
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const showAngle = (r) => fmt(state.degrees ? r * RAD_TO_DEG : r, state.degrees ? 4 : 6);

  // Controls.
  const degrees = h('input', { type: 'checkbox', checked: true, 'aria-label': t('Degrees') });
  const seqSelect = h(
    'select',
    { 'aria-label': t('Euler sequence') },
    SEQUENCES.map((s) => h('option', { value: s, text: s })),
  );
  const radioName = uniqueId('conv');
  const intrinsic = h('input', { type: 'radio', name: radioName, value: 'intrinsic', checked: true, 'aria-label': t('Intrinsic') });
  const extrinsic = h('input', { type: 'radio', name: radioName, value: 'extrinsic', 'aria-label': t('Extrinsic') });
  const scipy = h('code', { class: 'scipy' });
  const order = h(
    'select',
    { 'aria-label': t('Quaternion order') },
    h('option', { value: 'wxyz', text: 'w, x, y, z' }),
    h('option', { value: 'xyzw', text: 'x, y, z, w (scipy)' }),
  );

  // Fields.
  const matrix = [0, 1, 2].map((i) =>
    [0, 1, 2].map((j) => field(t('Matrix row {i} column {j}', { i: i + 1, j: j + 1 }), { size: 9, className: 'field cell' })),
  );
  const euler = [1, 2, 3].map((n) => field(t('Euler angle {n}', { n })));
  const axis = ['x', 'y', 'z'].map((c) => field(t('Axis {c}', { c })));
  const angle = field(t('Angle'));
  const rotvec = ['x', 'y', 'z'].map((c) => field(t('Rotation vector {c}', { c })));
  const quat = Object.fromEntries(['w', 'x', 'y', 'z'].map((c) => [c, field(t('Quaternion {c}', { c }))]));

  const matrixCheck = h('p', { class: 'check' });
  const nearestButton = h('button', { type: 'button', text: t('Use the nearest rotation'), hidden: true });
  const beforeAfter = h('div', { class: 'before-after', hidden: true });
  const quatRow = h('div', { class: 'quat-row' });
  const quatNote = h('p', { class: 'note' });
  const eulerNote = h('p', { class: 'note' });
  const angleUnitLabels = [];
  const unitLabel = () => {
    const l = h('span', { class: 'unit' });
    angleUnitLabels.push(l);
    return l;
  };
  const warnings = h('div', { class: 'warnings', role: 'status', 'aria-live': 'polite' });

  const labelled = (text, f) => h('label', { class: 'labelled' }, h('span', { class: 'comp', text }), f.el);
  // Pasted text in the converter's unit and quaternion order; Euler angles
  // bring their sequence.
  const paste = pasteField(rl, t, {
    read: () => ({ unit: unit(), order: state.scipyOrder ? 'xyzw' : 'wxyz' }),
    onRotation: (input) => {
      if (input.euler) setSequence(input.euler.seq);
      showInput(input);
    },
  });

  const el = h(
    'div',
    { class: 'widget converter' },
    h(
      'div',
      { class: 'controls' },
      h('label', {}, degrees, t(' Degrees')),
      h('label', {}, t('Euler sequence '), seqSelect),
      h('span', { class: 'radio-group' }, h('label', {}, intrinsic, t(' Intrinsic')), h('label', {}, extrinsic, t(' Extrinsic'))),
      h('span', { class: 'scipy-label' }, 'scipy: ', scipy),
      h('label', {}, t('Quaternion order '), order),
    ),
    paste.el,
    h(
      'div',
      { class: 'cards' },
      card(
        t('Rotation matrix R'),
        h(
          'div',
          { class: 'matrix-grid' },
          matrix.flat().map((f) => f.el),
        ),
        matrixCheck,
        nearestButton,
        beforeAfter,
      ),
      card(
        t('Euler angles'),
        h(
          'div',
          { class: 'grid3' },
          euler.map((f, i) => labelled(`θ${i + 1}`, f)),
          unitLabel(),
        ),
        eulerNote,
      ),
      card(
        t('Axis-angle'),
        h(
          'div',
          { class: 'grid3' },
          axis.map((f, i) => labelled(t('axis {c}', { c: 'xyz'[i] }), f)),
          h('span'),
        ),
        h('div', { class: 'grid3' }, labelled(t('angle θ'), angle), unitLabel()),
      ),
      card(
        t('Rotation vector θu'),
        h(
          'div',
          { class: 'grid3' },
          rotvec.map((f, i) => labelled('xyz'[i], f)),
          unitLabel(),
        ),
      ),
      quatCard(t('Quaternion q'), quatRow, quatNote),
    ),
    warnings,
  );
  root.append(el);

  const read = (fields, parse) => readFields(fields, parse, t);
  const number = (text) => rl.parseNumber(text);
  const angleOf = (text) => rl.parseAngle(text, unit());

  const inputs = {
    matrix: () => {
      const v = read(matrix.flat(), number);
      return v && { matrix: [v.slice(0, 3), v.slice(3, 6), v.slice(6, 9)] };
    },
    euler: () => {
      const v = read(euler, angleOf);
      return v && { euler: { seq: seq(), angles: v } };
    },
    axisAngle: () => {
      const a = read(axis, number);
      const theta = read([angle], angleOf);
      return a && theta && { axisAngle: { axis: a, angle: theta[0] } };
    },
    rotvec: () => {
      const v = read(rotvec, angleOf);
      return v && { rotvec: v };
    },
    quat: () => {
      const v = read([quat.w, quat.x, quat.y, quat.z], number);
      return v && { quat: { w: v[0], x: v[1], y: v[2], z: v[3] } };
    },
  };
  const formFields = {
    matrix: matrix.flat(),
    euler,
    axisAngle: [...axis, angle],
    rotvec,
    quat: Object.values(quat),
  };

  // Writing fields from an analysis, except the form being typed.
  function write(a, except) {
    if (except !== 'matrix') a.matrix.forEach((row, i) => row.forEach((x, j) => (matrix[i][j].value = fmt(x))));
    if (except !== 'euler') a.euler.angles.forEach((x, i) => (euler[i].value = showAngle(x)));
    if (except !== 'axisAngle') {
      a.axisAngle.axis.forEach((x, i) => (axis[i].value = fmt(x)));
      angle.value = showAngle(a.axisAngle.angle);
    }
    if (except !== 'rotvec') a.rotvec.forEach((x, i) => (rotvec[i].value = showAngle(x)));
    if (except !== 'quat') for (const c of ['w', 'x', 'y', 'z']) quat[c].value = fmt(a.quat[c]);
    for (const [form, fields] of Object.entries(formFields)) if (form !== except) fields.forEach((f) => f.setError(''));
  }

  function showMatrixCheck(typedMatrix, a) {
    const m = typedMatrix || a.matrix;
    let c;
    try {
      c = rl.checkMatrix(m);
    } catch (e) {
      matrixCheck.textContent = errorText(e, t);
      return;
    }
    matrixCheck.textContent = `‖RᵀR − I‖ = ${fmt(c.orthogonalityError, 8)}   det R = ${fmt(c.determinant, 8)}   ${c.isRotation ? t('✓ a rotation') : t('✗ not a rotation')}`;
    matrixCheck.classList.toggle('bad', !c.isRotation);
    nearestButton.hidden = c.isRotation;
    beforeAfter.hidden = c.isRotation;
    beforeAfter.replaceChildren();
    if (!c.isRotation) {
      const after = rl.checkMatrix(a.matrix);
      const table = (title, mm, cc) =>
        h(
          'div',
          { class: 'mini' },
          h('h4', { text: title }),
          h('pre', { text: mm.map((r) => r.map((x) => fmt(x, 4).padStart(8)).join(' ')).join('\n') }),
          h('p', { text: `‖RᵀR − I‖ = ${fmt(cc.orthogonalityError, 6)}, det = ${fmt(cc.determinant, 6)}` }),
        );
      beforeAfter.append(table(t('Before (as typed)'), m, c), table(t('After (nearest rotation)'), a.matrix, after));
    }
  }

  function showWarnings(a) {
    warnings.replaceChildren(
      ...a.warnings.map((w) =>
        h(
          'p',
          { class: `warning w-${w.code.toLowerCase()}`, 'data-warning': w.code },
          h('span', { class: 'warning-icon', 'aria-hidden': 'true', text: '⚠ ' }),
          translateWarning(w, t),
        ),
      ),
    );
  }

  function showNotes(a) {
    const q = a.quat;
    const neg = { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
    const list = (p) => (state.scipyOrder ? [p.x, p.y, p.z, p.w] : [p.w, p.x, p.y, p.z]).map((x) => fmt(x, 4)).join(', ');
    quatNote.textContent = t(
      'q = ({q}) and −q = ({neg}) are the same rotation: q p q* does not change when q changes sign. RotLab shows the one with w ≥ 0.',
      { q: list(q), neg: list(neg) },
    );
    const axes = a.euler.seq;
    const [a1, a2, a3] = axes;
    eulerNote.textContent = state.intrinsic
      ? t("Intrinsic {axes}: rotate about the object's own {a}, then its new {b}, then its new {c}. R = {product}.", {
          axes,
          a: a1,
          b: a2,
          c: a3,
          product: `R${a1.toLowerCase()}(θ1) R${a2.toLowerCase()}(θ2) R${a3.toLowerCase()}(θ3)`,
        })
      : t("Extrinsic {axes}: rotate about the world's {a}, then the world's {b}, then the world's {c}. R = {product}.", {
          axes,
          a: a1.toUpperCase(),
          b: a2.toUpperCase(),
          c: a3.toUpperCase(),
          product: `R${a3}(θ3) R${a2}(θ2) R${a1}(θ1)`,
        });
  }

  // typedEuler: {seq, angles} when the Euler fields hold angles as given
  // (except is then 'euler'), else null.
  function show(a, except, typedMatrix = null, typedEuler = null) {
    state.analysis = a;
    state.typed = typedMatrix;
    state.typedEuler = typedEuler;
    write(a, except);
    showMatrixCheck(typedMatrix, a);
    showWarnings(a);
    showNotes(a);
    onChange(a, typedEuler);
    if (mounted && opts.onState) opts.onState();
  }

  // Euler angles as given, kept in the Euler fields; the other forms follow.
  function showEuler(s, angles) {
    euler.forEach((f, i) => {
      f.value = showAngle(angles[i]);
      f.setError('');
    });
    show(rl.analyze({ euler: { seq: s, angles } }, { seq: s }), 'euler', null, { seq: s, angles: [...angles] });
  }

  function update(form) {
    const input = inputs[form]();
    if (!input) return; // the fields say what is wrong; the last valid rotation stays
    let a;
    try {
      a = rl.analyze(input, { seq: seq() });
    } catch (e) {
      formFields[form][0].setError(errorText(e, t));
      return;
    }
    show(a, form, form === 'matrix' ? input.matrix : null, form === 'euler' ? input.euler : null);
  }

  function refresh() {
    scipy.textContent = `'${seq()}'`;
    for (const l of angleUnitLabels) l.textContent = state.degrees ? '°' : 'rad';
    const keys = state.scipyOrder ? ['x', 'y', 'z', 'w'] : ['w', 'x', 'y', 'z'];
    quatRow.replaceChildren(...keys.map((c) => labelled(c, quat[c])));
    if (state.typedEuler && state.typedEuler.seq === seq()) {
      // Angles as given stay (in the new unit).
      showEuler(seq(), state.typedEuler.angles);
    } else if (state.analysis) {
      // Keep the rotation; show it in the new convention. A matrix typed as a
      // non-rotation stays as typed.
      const a = rl.analyze({ quat: state.analysis.quat }, { seq: seq() });
      show(a, state.typed ? 'matrix' : null, state.typed);
    }
  }

  for (const [form, fields] of Object.entries(formFields)) for (const f of fields) f.input.addEventListener('input', () => update(form));

  // A block pasted into any matrix cell fills the whole matrix.
  for (const f of matrix.flat())
    f.input.addEventListener('paste', (ev) => {
      const text = ev.clipboardData ? ev.clipboardData.getData('text') : '';
      if (!/[\s,;[\]]/.test(text.trim())) return; // one number: an ordinary paste
      ev.preventDefault();
      try {
        const m = rl.parseMatrix(text);
        m.forEach((row, i) => row.forEach((x, j) => (matrix[i][j].value = String(x))));
        update('matrix');
      } catch (e) {
        f.setError(errorText(e, t));
      }
    });

  nearestButton.addEventListener('click', () => {
    if (!state.analysis) return;
    const a = rl.analyze({ matrix: state.analysis.matrix }, { seq: seq() });
    show(a, null, null);
  });
  degrees.addEventListener('change', () => {
    state.degrees = degrees.checked;
    refresh();
  });
  seqSelect.addEventListener('change', () => {
    state.seqAxes = seqSelect.value;
    refresh();
  });
  for (const r of [intrinsic, extrinsic])
    r.addEventListener('change', () => {
      state.intrinsic = intrinsic.checked;
      refresh();
    });
  // The order is the host's setting: the converter shows the choice at once
  // and tells the host, which remounts the other widgets with it.
  order.addEventListener('change', () => {
    state.scipyOrder = order.value === 'xyzw';
    refresh();
    if (opts.onOrder) opts.onOrder(order.value);
  });

  function setQuat(q) {
    show(rl.analyze({ quat: q }, { seq: seq() }), null, null);
  }
  function setSequence(s) {
    state.seqAxes = s.toUpperCase();
    state.intrinsic = s === s.toUpperCase();
    seqSelect.value = state.seqAxes;
    intrinsic.checked = state.intrinsic;
    extrinsic.checked = !state.intrinsic;
    scipy.textContent = `'${seq()}'`;
  }
  // As if typed into the Euler fields: the angles stay as given.
  function setEuler(s, angles) {
    setSequence(s);
    showEuler(s, angles);
  }

  // A link's state (lib/permalink.js readLink): units, order, sequence and
  // the rotation; a matrix stays as typed.
  function applyLink(link) {
    state.degrees = link.degrees;
    degrees.checked = link.degrees;
    state.scipyOrder = link.order === 'xyzw';
    order.value = link.order;
    if (link.seq) setSequence(link.seq);
    refresh();
    if (link.input) showInput(link.input);
  }

  // A rotation read from text (a link or the paste field); a matrix stays
  // as given, even when it is not a rotation, and so do Euler angles.
  function showInput(input) {
    if (input.euler && input.euler.seq === seq()) {
      showEuler(seq(), input.euler.angles);
      return;
    }
    const a = rl.analyze(input, { seq: seq() });
    if (input.matrix) {
      input.matrix.forEach((row, i) => row.forEach((x, j) => (matrix[i][j].value = fmt(x, 12))));
      show(a, 'matrix', input.matrix);
    } else {
      show(a, null, null);
    }
  }

  // What lib/permalink.js writeLink needs.
  const linkState = () => ({
    seq: seq(),
    angles: state.typedEuler ? state.typedEuler.angles : state.analysis.euler.angles,
    matrix: state.typed,
    degrees: state.degrees,
    order: state.scipyOrder ? 'xyzw' : 'wxyz',
  });

  order.value = state.scipyOrder ? 'xyzw' : 'wxyz';
  // The preset: the lecture's example, intrinsic ZYX (72°, 45°, 60°).
  setSequence('ZYX');
  refresh();
  setEuler(
    'ZYX',
    [72, 45, 60].map((d) => rl.parseAngle(String(d), 'deg')),
  );
  let ignored = [];
  if (opts.state) {
    const fromLink = readState(opts.state, rl, opts.order, t);
    ignored = fromLink.ignored;
    applyLink(fromLink.link);
  }
  mounted = true;
  return {
    el,
    ignored,
    // The settings that differ from the preset (the lecture's example ZYX 72°, 45°, 60°, degrees), as
    // link keys: a matrix as typed, otherwise the Euler angles.
    getState() {
      return [...new URLSearchParams(writeLink(linkState()).slice(1))].filter(([k, v]) => !PRESET.has(v ? `${k}=${v}` : k));
    },
    // For the other widgets on the page, the console and the tests.
    setQuat,
    setEuler,
    get analysis() {
      return state.analysis;
    },
    // The Euler angles as given, {seq, angles}, or null.
    get typedEuler() {
      return state.typedEuler;
    },
    destroy() {
      el.remove();
    },
  };
}
