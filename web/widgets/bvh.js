// BVH CHANNELS: paste a joint's channel line and one frame's values for it;
// the joint's rotation is built in the channel order given (lib/bvh.js reads
// the text, the core builds and analyses the rotation), and on the full page
// it can be sent to the converter.
import { BvhError, jointRotation } from '../lib/bvh.js';
import { errorText, h } from '../lib/dom.js';
import { textField as field } from '../kit/fields.js';
import { formatNumber as fmt, RAD_TO_DEG } from '../kit/format.js';
import { degreesText } from '../lib/codegen.js';
import { lockWarning, sameWay } from '../lib/gimballock.js';
import { registerZh, translator } from '../lib/i18n.js';

// A root joint of the lecture's example: intrinsic ZYX 72°, 45°, 60°.
const PRESET = {
  channels: 'CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation',
  values: '0 90 0 72 45 60',
};

registerZh({
  'A joint’s channels': '关节的通道',
  'CHANNELS line': 'CHANNELS 行',
  'BVH CHANNELS line': 'BVH CHANNELS 行',
  'One frame’s values for this joint': '该关节在一帧中的数值',
  'BVH frame values': 'BVH 帧数值',
  'The CHANNELS line is in the joint’s block of the HIERARCHY section. A line of the MOTION section holds one frame: every channel of every joint, in the order the hierarchy declares them; take this joint’s numbers from it. Rotations are in degrees.':
    'CHANNELS 行位于 HIERARCHY 部分中该关节的块里。MOTION 部分的一行是一帧：按层级中声明的顺序列出所有关节的所有通道；从中取出这个关节的数值。旋转以角度制表示。',
  'The joint’s rotation': '关节的旋转',
  'RotLab / scipy sequence': 'RotLab / scipy 顺序',
  '{seq} (intrinsic)': '{seq}（内旋）',
  'Rotation matrix R': '旋转矩阵 R',
  'Quaternion ({order})': '四元数（{order}）',
  'Euler angles {seq} (RotLab’s ranges)': '欧拉角 {seq}（RotLab 的取值范围）',
  'Axis-angle': '轴角',
  'axis ({axis}), angle {angle}°': '轴 ({axis})，角 {angle}°',
  'no axis (angle 0°)': '无旋转轴（角 0°）',
  Position: '位置',
  'none (no position channels)': '无（没有位置通道）',
  'Use in converter': '在转换器中使用',
  'Sent to the converter.': '已发送到转换器。',
  'The missing rotation channels ({axes}) count as 0°.': '缺少的旋转通道（{axes}）按 0° 计。',
  'Gimbal lock: the second angle is at {second}, so the first and third axes lie along one line, pointing the same way, and only the sum of the first and third angles is determined. How it is split between them is not unique: RotLab reports the same rotation with the third angle 0.':
    '万向节死锁：第二个角为 {second}，第一个轴和第三个轴落在同一条直线上，方向相同，只有第一个角与第三个角的和是确定的。它在两个角之间怎样分配并不唯一：RotLab 报告同一个旋转，并把第三个角设为 0。',
  'Gimbal lock: the second angle is at {second}, so the first and third axes lie along one line, pointing opposite ways, and only the difference of the first and third angles is determined. How it is split between them is not unique: RotLab reports the same rotation with the third angle 0.':
    '万向节死锁：第二个角为 {second}，第一个轴和第三个轴落在同一条直线上，方向相反，只有第一个角与第三个角的差是确定的。它在两个角之间怎样分配并不唯一：RotLab 报告同一个旋转，并把第三个角设为 0。',
  'Gimbal lock: the second angle is within {tolerance} rad of ±90°, so the first and third axes almost lie along one line, pointing the same way. RotLab’s angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves the first and third angle a lot while their sum hardly changes.':
    '万向节死锁：第二个角与 ±90° 相差不到 {tolerance} rad，第一个轴和第三个轴几乎落在同一条直线上，方向相同。只有 RotLab 给出的这组角能得到这个旋转，但它们是病态的：旋转稍有变化，第一个角和第三个角就会变化很大，而它们的和几乎不变。',
  'Gimbal lock: the second angle is within {tolerance} rad of ±90°, so the first and third axes almost lie along one line, pointing opposite ways. RotLab’s angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves the first and third angle a lot while their difference hardly changes.':
    '万向节死锁：第二个角与 ±90° 相差不到 {tolerance} rad，第一个轴和第三个轴几乎落在同一条直线上，方向相反。只有 RotLab 给出的这组角能得到这个旋转，但它们是病态的：旋转稍有变化，第一个角和第三个角就会变化很大，而它们的差几乎不变。',
  'R = R_first · R_second · R_third': 'R = R_第一 · R_第二 · R_第三',
  'RotLab reports the same rotation with its angles in its ranges (first and third in (−180°, 180°], second in [−90°, 90°]).':
    'RotLab 用其取值范围内的角度报告同一个旋转（第一、三个角在 (−180°, 180°]，第二个角在 [−90°, 90°]）。',
  'How BVH reads the channels': 'BVH 如何解读通道',
  "A joint’s rotation is the product of its rotation channels in the order listed: for Zrotation Xrotation Yrotation, R = Rz · Rx · Ry, a vector of the joint turned first by Ry, then Rx, then Rz. That is the intrinsic sequence ZXY of RotLab and of scipy’s R.from_euler('ZXY', …, degrees=True); the order differs from file to file, so read it from each joint.":
    "关节的旋转是其旋转通道按列出顺序的乘积：对于 Zrotation Xrotation Yrotation，R = Rz · Rx · Ry，关节中的向量先经 Ry、再经 Rx、最后经 Rz 旋转。这就是 RotLab 和 scipy 的 R.from_euler('ZXY', …, degrees=True) 中的内旋顺序 ZXY；不同文件的顺序不同，所以要逐个关节读取。",
  'Position channels (usually only at the root) are the joint’s translation in its parent’s frame, in the file’s length unit; they do not change the rotation.':
    '位置通道（通常只在根关节）是关节在父坐标系中的平移，单位为文件的长度单位；它们不影响旋转。',
  'channels: {message}': 'channels：{message}',
  'values: {message}': 'values：{message}',
});

const MATRIX_DIGITS = 6;

// What the lock means for this joint: the first and third axes pointing the
// same way (their sum stays) or opposite ways (their difference), as the
// core says (lib/gimballock.js).
function lockSentence(t, lock) {
  const same = sameWay(lock);
  if (lock.params.exact) {
    const second = { second: `${fmt(lock.params.second * RAD_TO_DEG, 4)}°` };
    return same
      ? t(
          'Gimbal lock: the second angle is at {second}, so the first and third axes lie along one line, pointing the same way, and only the sum of the first and third angles is determined. How it is split between them is not unique: RotLab reports the same rotation with the third angle 0.',
          second,
        )
      : t(
          'Gimbal lock: the second angle is at {second}, so the first and third axes lie along one line, pointing opposite ways, and only the difference of the first and third angles is determined. How it is split between them is not unique: RotLab reports the same rotation with the third angle 0.',
          second,
        );
  }
  const tolerance = { tolerance: lock.params.tolerance.toExponential(0) };
  return same
    ? t(
        'Gimbal lock: the second angle is within {tolerance} rad of ±90°, so the first and third axes almost lie along one line, pointing the same way. RotLab’s angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves the first and third angle a lot while their sum hardly changes.',
        tolerance,
      )
    : t(
        'Gimbal lock: the second angle is within {tolerance} rad of ±90°, so the first and third axes almost lie along one line, pointing opposite ways. RotLab’s angles are the only ones that give this rotation, but they are ill-conditioned: a tiny change of the rotation moves the first and third angle a lot while their difference hardly changes.',
        tolerance,
      );
}

export function mountBvh(root, rl, opts = {}) {
  const t = translator(opts.lang);
  const xyzw = opts.order === 'xyzw';
  const ignored = [];
  // The message of lib/bvh.js, or of the core, in the widget's language.
  const message = (e) => {
    if (!(e instanceof BvhError)) return errorText(e, t);
    return t(e.key, e.cause ? { ...e.params, message: errorText(e.cause, t) } : e.params);
  };

  // Settings from the link or the element's attributes; what does not read
  // falls back to the preset and is named.
  let start = { ...PRESET };
  if (opts.state && (opts.state.has('channels') || opts.state.has('values'))) {
    const wanted = { channels: opts.state.get('channels') ?? PRESET.channels, values: opts.state.get('values') ?? PRESET.values };
    try {
      jointRotation(rl, wanted.channels, wanted.values);
      start = wanted;
    } catch (e) {
      const text = message(e);
      ignored.push(
        e instanceof BvhError && e.field === 'values'
          ? t('values: {message}', { message: text })
          : t('channels: {message}', { message: text }),
      );
    }
  }

  const channels = field(t('BVH CHANNELS line'), { value: start.channels, size: 60, className: 'field wide' });
  const values = field(t('BVH frame values'), { value: start.values, size: 40, className: 'field wide' });
  const state = { texts: { ...start }, joint: null };

  const out = {
    formula: h('p', { class: 'formula' }),
    scipy: h('p', { class: 'formula scipy-call' }),
    seq: h('code'),
    matrix: h('div', { class: 'mat', role: 'img' }),
    quat: h('code'),
    euler: h('code'),
    axis: h('code'),
    position: h('code'),
  };
  const eulerTerm = h('dt');
  const note = h('p', { class: 'case', role: 'status' });
  const sent = h('span', { class: 'sent', role: 'status' });
  const useButton = opts.converter ? h('button', { type: 'button', text: t('Use in converter') }) : null;
  const line = (term, value) => h('div', { class: 'pair' }, typeof term === 'string' ? h('dt', { text: term }) : term, h('dd', {}, value));

  const el = h(
    'div',
    { class: 'widget tool bvh-widget' },
    h(
      'div',
      { class: 'cards' },
      h(
        'section',
        { class: 'card' },
        h('h3', { text: t('A joint’s channels') }),
        h('label', { class: 'stacked' }, h('span', { class: 'comp', text: t('CHANNELS line') }), channels.el),
        h('label', { class: 'stacked' }, h('span', { class: 'comp', text: t('One frame’s values for this joint') }), values.el),
        h('p', {
          class: 'note',
          text: t(
            'The CHANNELS line is in the joint’s block of the HIERARCHY section. A line of the MOTION section holds one frame: every channel of every joint, in the order the hierarchy declares them; take this joint’s numbers from it. Rotations are in degrees.',
          ),
        }),
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: t('The joint’s rotation') }),
        out.formula,
        out.scipy,
        h(
          'dl',
          { class: 'results' },
          line(t('RotLab / scipy sequence'), out.seq),
          line(t('Rotation matrix R'), out.matrix),
          line(t('Quaternion ({order})', { order: xyzw ? 'x, y, z, w' : 'w, x, y, z' }), out.quat),
          line(eulerTerm, out.euler),
          line(t('Axis-angle'), out.axis),
          line(t('Position'), out.position),
        ),
        note,
        useButton ? h('div', { class: 'row' }, useButton, sent) : null,
      ),
      h(
        'section',
        { class: 'card' },
        h('h3', { text: t('How BVH reads the channels') }),
        h('p', { class: 'formula', text: t('R = R_first · R_second · R_third') }),
        h('p', {
          class: 'note',
          text: t(
            "A joint’s rotation is the product of its rotation channels in the order listed: for Zrotation Xrotation Yrotation, R = Rz · Rx · Ry, a vector of the joint turned first by Ry, then Rx, then Rz. That is the intrinsic sequence ZXY of RotLab and of scipy’s R.from_euler('ZXY', …, degrees=True); the order differs from file to file, so read it from each joint.",
          ),
        }),
        h('p', {
          class: 'note',
          text: t(
            'Position channels (usually only at the root) are the joint’s translation in its parent’s frame, in the file’s length unit; they do not change the rotation.',
          ),
        }),
      ),
    ),
  );
  root.append(el);

  const deg = (r) => `${fmt(r * RAD_TO_DEG, 4)}°`;

  function render() {
    const j = state.joint;
    const a = j.analysis;
    const given = j.channels.filter((c) => c.endsWith('rotation')).map((c) => c[0]);
    out.formula.textContent = `R = ${given.map((axis) => `R${axis.toLowerCase()}(${deg(j.angles[j.seq.indexOf(axis)])})`).join(' · ')}`;
    const scipyAngles = j.angles.map(degreesText).join(', ');
    out.seq.textContent = t('{seq} (intrinsic)', { seq: `'${j.seq}'` });
    out.scipy.textContent = `R.from_euler('${j.seq}', [${scipyAngles}], degrees=True)`;
    out.matrix.replaceChildren(...a.matrix.flat().map((x) => h('span', { text: fmt(x, MATRIX_DIGITS) })));
    out.matrix.setAttribute('aria-label', a.matrix.map((r) => r.map((x) => fmt(x, MATRIX_DIGITS)).join(' ')).join('; '));
    const q = a.quat;
    out.quat.textContent = `(${(xyzw ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z]).map((x) => fmt(x, 6)).join(', ')})`;
    eulerTerm.textContent = t('Euler angles {seq} (RotLab’s ranges)', { seq: j.seq });
    out.euler.textContent = `(${a.euler.angles.map(deg).join(', ')})`;
    const codes = new Set(a.warnings.map((w) => w.code));
    out.axis.textContent = codes.has('AXIS_UNDEFINED')
      ? t('no axis (angle 0°)')
      : t('axis ({axis}), angle {angle}°', {
          axis: a.axisAngle.axis.map((x) => fmt(x, 4)).join(', '),
          angle: fmt(a.axisAngle.angle * RAD_TO_DEG, 4),
        });
    const pos = Object.keys(j.position);
    out.position.textContent = pos.length ? pos.map((c) => `${c} ${fmt(j.position[c], 6)}`).join(', ') : t('none (no position channels)');
    const notes = [];
    if (given.length < 3)
      notes.push(
        t('The missing rotation channels ({axes}) count as 0°.', {
          axes: j.seq
            .slice(given.length)
            .split('')
            .map((x) => `${x}rotation`)
            .join(', '),
        }),
      );
    const lock = lockWarning(a);
    if (lock) notes.push(lockSentence(t, lock));
    else if (a.euler.angles.some((x, i) => Math.abs(x - j.angles[i]) > 1e-9)) {
      notes.push(
        t('RotLab reports the same rotation with its angles in its ranges (first and third in (−180°, 180°], second in [−90°, 90°]).'),
      );
    }
    note.textContent = notes.join(' ');
    note.hidden = notes.length === 0;
    note.dataset.case = codes.has('GIMBAL_LOCK') ? 'lock' : 'general';
    sent.textContent = '';
    el.dataset.seq = j.seq;
  }

  function update() {
    channels.setError('');
    values.setError('');
    try {
      state.joint = jointRotation(rl, channels.value, values.value);
    } catch (e) {
      (e instanceof BvhError && e.field === 'channels' ? channels : values).setError(message(e));
      return; // the last rotation stays
    }
    state.texts = { channels: channels.value, values: values.value };
    render();
    if (opts.onState) opts.onState();
  }

  channels.input.addEventListener('input', update);
  values.input.addEventListener('input', update);
  if (useButton) {
    useButton.addEventListener('click', () => {
      opts.converter.setQuat(state.joint.analysis.quat);
      sent.textContent = t('Sent to the converter.');
    });
  }
  state.joint = jointRotation(rl, start.channels, start.values);
  render();

  return {
    el,
    ignored,
    getState() {
      return ['channels', 'values'].filter((k) => state.texts[k] !== PRESET[k]).map((k) => [k, state.texts[k]]);
    },
    get joint() {
      return state.joint;
    },
    destroy() {
      el.remove();
    },
  };
}
