// The converter's "Paste a rotation" field: any text rl.parseRotation reads
// (the link notation ZYX:72,45,60, quat:…, rotvec:…, axis:…:angle, matrix:…,
// and code pasted from a lab: scipy, three.js, GLM, Eigen, a numpy or MATLAB
// block) becomes the converter's rotation, so a student sees every form of
// the line they pasted. The degree/radian mode is the text's unit, the
// quaternion order switch its order; a text that does not read is named at
// the field, in the page's language, with where reading stopped.
import { errorText, h, uniqueId } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';

registerZh({
  'Paste a rotation': '粘贴一个旋转',
  "A line from your lab or any form RotLab writes: R.from_euler('zyx', [72, 45, 60], degrees=True), new THREE.Quaternion(x, y, z, w), glm::angleAxis(…), Eigen::AngleAxisd(…), a numpy or MATLAB matrix, ZYX:72,45,60, quat:w,x,y,z. Plain numbers are read in the degree mode and the quaternion order above; code in its own library’s.":
    "实验代码里的一行，或 RotLab 写出的任何形式：R.from_euler('zyx', [72, 45, 60], degrees=True)、new THREE.Quaternion(x, y, z, w)、glm::angleAxis(…)、Eigen::AngleAxisd(…)、numpy 或 MATLAB 矩阵、ZYX:72,45,60、quat:w,x,y,z。普通数字按上方的角度制开关和四元数分量顺序读取；代码按它所属库的约定读取。",
  'Read as {form}.': '读作{form}。',
  'Euler angles {seq}': '欧拉角 {seq}',
  'a quaternion': '四元数',
  'a rotation matrix': '旋转矩阵',
  'an axis and an angle': '轴角',
  'a rotation vector': '旋转向量',
});

// What the text was read as, in words.
function formName(input, t) {
  if (input.euler) return t('Euler angles {seq}', { seq: input.euler.seq });
  if (input.quat) return t('a quaternion');
  if (input.matrix) return t('a rotation matrix');
  if (input.axisAngle) return t('an axis and an angle');
  return t('a rotation vector');
}

// The line where reading stopped, and a caret under its column (columns
// count code points from 1, as the core's params do).
export function caretLines(text, line, column) {
  const row = String(text).split(/\r?\n/)[line - 1];
  if (row === undefined || !(column >= 1)) return '';
  const chars = [...row];
  const from = Math.max(0, Math.min(column - 1, chars.length) - 40);
  const shown = chars.slice(from, from + 72).join('');
  return `${shown}\n${' '.repeat(Math.min(column - 1, chars.length) - from)}^`;
}

// read(): {unit, order} of the converter now; onRotation(input): show it.
export function pasteField(rl, t, { read, onRotation }) {
  const id = uniqueId('paste');
  const box = h('textarea', {
    id,
    class: 'paste-rotation-text',
    rows: 2,
    spellcheck: 'false',
    autocomplete: 'off',
    'aria-label': t('Paste a rotation'),
    'aria-describedby': `${id}-msg ${id}-hint`,
  });
  const message = h('span', { id: `${id}-msg`, class: 'field-error', role: 'alert' });
  const caret = h('pre', { class: 'paste-rotation-caret', hidden: true, 'aria-hidden': 'true' });
  const status = h('p', { class: 'note paste-rotation-status', role: 'status' });
  const hint = h('p', {
    id: `${id}-hint`,
    class: 'note',
    text: t(
      "A line from your lab or any form RotLab writes: R.from_euler('zyx', [72, 45, 60], degrees=True), new THREE.Quaternion(x, y, z, w), glm::angleAxis(…), Eigen::AngleAxisd(…), a numpy or MATLAB matrix, ZYX:72,45,60, quat:w,x,y,z. Plain numbers are read in the degree mode and the quaternion order above; code in its own library’s.",
    ),
  });

  const setError = (e, text) => {
    box.setAttribute('aria-invalid', e ? 'true' : 'false');
    message.textContent = e ? errorText(e, t) : '';
    const where = e && e.params && caretLines(text, e.params.line, e.params.column);
    caret.textContent = where || '';
    caret.hidden = !where;
  };

  function update() {
    const text = box.value;
    status.textContent = '';
    if (!text.trim()) return setError(null);
    let input;
    try {
      input = rl.parseRotation(text, read());
      onRotation(input);
    } catch (e) {
      return setError(e, text);
    }
    setError(null);
    status.textContent = t('Read as {form}.', { form: formName(input, t) });
  }
  box.addEventListener('input', update);

  const el = h(
    'div',
    { class: 'paste-rotation' },
    h('label', { for: id, class: 'paste-rotation-label', text: t('Paste a rotation') }),
    box,
    message,
    caret,
    status,
    hint,
  );
  return { el };
}
