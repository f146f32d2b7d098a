// The converter: five editable forms of one rotation, kept in sync as you
// type, with the warnings of analyze(). Every number comes from the core;
// this module only reads fields, calls rl, and writes fields.
import { errorText, field, fmt, h, RAD_TO_DEG, readFields, uniqueId } from '../lib/dom.js';

export const SEQUENCES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const IDENTITY = { w: 1, x: 0, y: 0, z: 0 };

function card(title, ...children) {
  return h('section', { class: 'card' }, h('h3', { text: title }), ...children);
}

export function mountConverter(root, rl, { onChange = () => {}, initial = IDENTITY } = {}) {
  const state = { degrees: true, seqAxes: 'XYZ', intrinsic: true, scipyOrder: false, analysis: null, typed: null };
  const seq = () => (state.intrinsic ? state.seqAxes : state.seqAxes.toLowerCase());
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const showAngle = (r) => fmt(state.degrees ? r * RAD_TO_DEG : r, state.degrees ? 4 : 6);

  // Controls.
  const degrees = h('input', { type: 'checkbox', checked: true, 'aria-label': 'Degrees' });
  const seqSelect = h('select', { 'aria-label': 'Euler sequence' }, SEQUENCES.map((s) => h('option', { value: s, text: s })));
  const radioName = uniqueId('conv');
  const intrinsic = h('input', { type: 'radio', name: radioName, value: 'intrinsic', checked: true, 'aria-label': 'Intrinsic' });
  const extrinsic = h('input', { type: 'radio', name: radioName, value: 'extrinsic', 'aria-label': 'Extrinsic' });
  const scipy = h('code', { class: 'scipy' });
  const order = h(
    'select',
    { 'aria-label': 'Quaternion order' },
    h('option', { value: 'wxyz', text: 'w, x, y, z' }),
    h('option', { value: 'xyzw', text: 'x, y, z, w (scipy)' }),
  );

  // Fields.
  const matrix = [0, 1, 2].map((i) => [0, 1, 2].map((j) => field(`Matrix row ${i + 1} column ${j + 1}`, { size: 9, className: 'field cell' })));
  const euler = [1, 2, 3].map((n) => field(`Euler angle ${n}`));
  const axis = ['x', 'y', 'z'].map((c) => field(`Axis ${c}`));
  const angle = field('Angle');
  const rotvec = ['x', 'y', 'z'].map((c) => field(`Rotation vector ${c}`));
  const quat = Object.fromEntries(['w', 'x', 'y', 'z'].map((c) => [c, field(`Quaternion ${c}`)]));

  const matrixCheck = h('p', { class: 'check' });
  const nearestButton = h('button', { type: 'button', text: 'Use the nearest rotation', hidden: true });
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

  const el = h(
    'div',
    { class: 'widget converter' },
    h(
      'div',
      { class: 'controls' },
      h('label', {}, degrees, ' Degrees'),
      h('label', {}, 'Euler sequence ', seqSelect),
      h('span', { class: 'radio-group' }, h('label', {}, intrinsic, ' Intrinsic'), h('label', {}, extrinsic, ' Extrinsic')),
      h('span', { class: 'scipy-label' }, 'scipy: ', scipy),
      h('label', {}, 'Quaternion order ', order),
    ),
    h(
      'div',
      { class: 'cards' },
      card(
        'Rotation matrix R',
        h('div', { class: 'matrix-grid' }, matrix.flat().map((f) => f.el)),
        matrixCheck,
        nearestButton,
        beforeAfter,
      ),
      card('Euler angles', h('div', { class: 'grid3' }, euler.map((f, i) => labelled(`θ${i + 1}`, f)), unitLabel()), eulerNote),
      card(
        'Axis-angle',
        h('div', { class: 'grid3' }, axis.map((f, i) => labelled(`axis ${'xyz'[i]}`, f)), h('span')),
        h('div', { class: 'grid3' }, labelled('angle θ', angle), unitLabel()),
      ),
      card('Rotation vector θu', h('div', { class: 'grid3' }, rotvec.map((f, i) => labelled('xyz'[i], f)), unitLabel())),
      card('Quaternion q', quatRow, quatNote),
    ),
    warnings,
  );
  root.append(el);

  const read = readFields;
  const number = (t) => rl.parseNumber(t);
  const angleOf = (t) => rl.parseAngle(t, unit());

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
      const t = read([angle], angleOf);
      return a && t && { axisAngle: { axis: a, angle: t[0] } };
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
      matrixCheck.textContent = errorText(e);
      return;
    }
    matrixCheck.textContent = `‖RᵀR − I‖ = ${fmt(c.orthogonalityError, 8)}   det R = ${fmt(c.determinant, 8)}   ${c.isRotation ? '✓ a rotation' : '✗ not a rotation'}`;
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
      beforeAfter.append(table('Before (as typed)', m, c), table('After (nearest rotation)', a.matrix, after));
    }
  }

  function showWarnings(a) {
    warnings.replaceChildren(
      ...a.warnings.map((w) => h('p', { class: `warning w-${w.code.toLowerCase()}`, 'data-warning': w.code }, h('span', { class: 'warning-icon', 'aria-hidden': 'true', text: '⚠ ' }), w.message)),
    );
  }

  function showNotes(a) {
    const q = a.quat;
    const neg = { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
    const list = (p) => (state.scipyOrder ? [p.x, p.y, p.z, p.w] : [p.w, p.x, p.y, p.z]).map((x) => fmt(x, 4)).join(', ');
    quatNote.textContent = `q = (${list(q)}) and −q = (${list(neg)}) are the same rotation: q p q* does not change when q changes sign. RotLab shows the one with w ≥ 0.`;
    const axes = a.euler.seq;
    eulerNote.textContent = state.intrinsic
      ? `Intrinsic ${axes}: rotate about the object's own ${axes[0]}, then its new ${axes[1]}, then its new ${axes[2]}. R = R${axes[0].toLowerCase()}(θ1) R${axes[1].toLowerCase()}(θ2) R${axes[2].toLowerCase()}(θ3).`
      : `Extrinsic ${axes}: rotate about the world's ${axes[0].toUpperCase()}, then the world's ${axes[1].toUpperCase()}, then the world's ${axes[2].toUpperCase()}. R = R${axes[2]}(θ3) R${axes[1]}(θ2) R${axes[0]}(θ1).`;
  }

  function show(a, except, typedMatrix = null) {
    state.analysis = a;
    state.typed = typedMatrix;
    write(a, except);
    showMatrixCheck(typedMatrix, a);
    showWarnings(a);
    showNotes(a);
    onChange(a);
  }

  function update(form) {
    const input = inputs[form]();
    if (!input) return; // the fields say what is wrong; the last valid rotation stays
    let a;
    try {
      a = rl.analyze(input, { seq: seq() });
    } catch (e) {
      formFields[form][0].setError(errorText(e));
      return;
    }
    show(a, form, form === 'matrix' ? input.matrix : null);
  }

  function refresh() {
    scipy.textContent = `'${seq()}'`;
    for (const l of angleUnitLabels) l.textContent = state.degrees ? '°' : 'rad';
    const keys = state.scipyOrder ? ['x', 'y', 'z', 'w'] : ['w', 'x', 'y', 'z'];
    quatRow.replaceChildren(...keys.map((c) => labelled(c, quat[c])));
    if (state.analysis) {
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
        f.setError(errorText(e));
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
  order.addEventListener('change', () => {
    state.scipyOrder = order.value === 'xyzw';
    refresh();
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
  function setEuler(s, angles) {
    setSequence(s);
    show(rl.analyze({ euler: { seq: s, angles } }, { seq: s }), null, null);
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
    if (!link.input) return;
    const a = rl.analyze(link.input, { seq: seq() });
    if (link.input.matrix) {
      link.input.matrix.forEach((row, i) => row.forEach((x, j) => (matrix[i][j].value = fmt(x, 12))));
      show(a, 'matrix', link.input.matrix);
    } else {
      show(a, null, null);
    }
  }

  refresh();
  setQuat(initial);
  return {
    el,
    setQuat,
    setEuler,
    applyLink,
    // What lib/permalink.js writeLink needs.
    get linkState() {
      return { seq: seq(), angles: state.analysis.euler.angles, matrix: state.typed, degrees: state.degrees, order: state.scipyOrder ? 'xyzw' : 'wxyz' };
    },
    get analysis() {
      return state.analysis;
    },
    get seq() {
      return seq();
    },
    get degrees() {
      return state.degrees;
    },
  };
}
