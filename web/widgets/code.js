// "Copy as code": the page's rotation as scipy, three.js, GLM and Eigen
// source (lib/codegen.js), with each library's conventions said next to its
// snippet. It follows the converter (show(analysis, typedEuler)); the Euler
// angles for another sequence come from the core (rl.analyze), never from
// this module. The snippets hold RotLab's angles; when the angles the person
// entered differ (outside RotLab's ranges, or at gimbal lock: lib/typedeuler.js)
// the widget says so next to them.
import { LIBRARIES, snippets } from '../lib/codegen.js';
import { h } from '../lib/dom.js';
import { formatNumber as fmt, RAD_TO_DEG } from '../kit/format.js';
import { registerZh, translator } from '../lib/i18n.js';
import { formula, lockWarning } from '../lib/gimballock.js';
import { secondRange, typedEulerCase } from '../lib/typedeuler.js';

const AXES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const SEQS = [...AXES, ...AXES.map((s) => s.toLowerCase())];
const TITLES = { scipy: 'scipy', three: 'three.js', glm: 'GLM', eigen: 'Eigen' };

registerZh({
  'Code Euler sequence': '代码 欧拉角顺序',
  'Code angle unit': '代码 角度单位',
  'Euler sequence': '欧拉角顺序',
  'Angles in': '角度单位',
  'same as the rotation ({seq})': '与当前旋转相同（{seq}）',
  'intrinsic (upper case)': '内旋（大写）',
  'extrinsic (lower case)': '外旋（小写）',
  degrees: '角度制',
  radians: '弧度制',
  'The rotation: quaternion ({order}) = ({q}); Euler angles {seq} = ({angles}).':
    '当前旋转：四元数（{order}）= ({q})；欧拉角 {seq} = ({angles})。',
  'Copy {lib} code': '复制 {lib} 代码',
  '{lib} code to copy': '待复制的 {lib} 代码',
  Copy: '复制',
  'Copied to the clipboard.': '已复制到剪贴板。',
  'The browser did not allow copying. The code is selected in the box below: press Ctrl+C (⌘C on a Mac).':
    '浏览器不允许复制。代码已在下面的文本框中选中：请按 Ctrl+C（Mac 上为 ⌘C）。',
  'from_quat takes [x, y, z, w]: the scalar last. In from_euler, upper case is intrinsic (axes that move with the object) and lower case extrinsic (fixed world axes) — the same as RotLab.':
    'from_quat 接受 [x, y, z, w]：标量在最后。from_euler 中大写表示内旋（坐标轴随物体转动），小写表示外旋（固定的世界坐标轴），与 RotLab 相同。',
  'Quaternion(x, y, z, w): the scalar last. THREE.Euler(x, y, z, order) takes the angles about x, y and z in that order, whatever the order string, and its orders are intrinsic: an extrinsic sequence is written as the reversed order. It has no proper Euler orders (ZXZ, …).':
    'Quaternion(x, y, z, w)：标量在最后。THREE.Euler(x, y, z, order) 按 x、y、z 的顺序接受绕各轴的角度，与顺序字符串无关；它的顺序都是内旋：外旋序列写成反过来的顺序。它没有经典欧拉角顺序（ZXZ 等）。',
  'glm::dquat(w, x, y, z): w first in the constructor. glm::dmat3 is column-major: m[j] is column j, so the constructor lists the columns of R, not its rows.':
    'glm::dquat(w, x, y, z)：构造函数中 w 在最前。glm::dmat3 按列存储：m[j] 是第 j 列，所以构造函数依次给出 R 的各列，而不是各行。',
  'Eigen::Quaterniond(w, x, y, z): w first in the constructor, although coeffs() stores x, y, z, w. The comma initializer m << … fills the matrix row by row. Euler angles are a product of AngleAxisd: intrinsic in the sequence’s order, extrinsic reversed.':
    'Eigen::Quaterniond(w, x, y, z)：构造函数中 w 在最前，尽管 coeffs() 按 x、y、z、w 存储。逗号初始化 m << … 按行填充矩阵。欧拉角写成 AngleAxisd 的乘积：内旋按序列顺序相乘，外旋顺序相反。',
  'Every snippet is run by RotLab’s tests: scipy in Python, three.js in Node, GLM and Eigen compiled with g++; each gives this rotation to 1e-12 (up to the sign of q). At gimbal lock the Euler angles are one of many that give it, and the snippets say so.':
    '每段代码都由 RotLab 的测试运行：scipy 在 Python 中，three.js 在 Node 中，GLM 和 Eigen 用 g++ 编译；每段都给出这个旋转，误差不超过 1e-12（q 可差一个符号）。在万向节死锁时，欧拉角只是众多可能取值之一，代码中会注明。',
  'These are RotLab’s Euler angles: the same rotation as the angles you entered ({typed}), for RotLab keeps θ1 and θ3 in (−180°, 180°] and θ2 in [{min}, {max}].':
    '这里是 RotLab 的欧拉角：与你输入的角（{typed}）是同一个旋转，因为 RotLab 把 θ1 和 θ3 限定在 (−180°, 180°]，把 θ2 限定在 [{min}, {max}]。',
  'These are RotLab’s Euler angles: another split of θ1 and θ3 for the same rotation as the angles you entered ({typed}), for at gimbal lock only {formula} is determined, and RotLab sets θ3 to 0.':
    '这里是 RotLab 的欧拉角：与你输入的角（{typed}）是同一个旋转，只是 θ1 和 θ3 的另一种分配，因为在万向节死锁时只有 {formula} 是确定的，RotLab 把 θ3 设为 0。',
  'These are RotLab’s Euler angles: another split of θ1 and θ3 for the same rotation as the angles you entered ({typed}), for this close to gimbal lock only {formula} is well determined.':
    '这里是 RotLab 的欧拉角：与你输入的角（{typed}）是同一个旋转，只是 θ1 和 θ3 的另一种分配，因为离万向节死锁这么近时，只有 {formula} 能准确确定。',
  'seq: "{value}" is not an Euler sequence (such as ZYX or zyx)': 'seq：“{value}” 不是欧拉角顺序（例如 ZYX 或 zyx）',
  'unit: "{value}" is neither deg nor rad': 'unit：“{value}” 既不是 deg 也不是 rad',
});

// Each library's conventions, said next to its snippet.
const conventions = (t) => ({
  scipy: t(
    'from_quat takes [x, y, z, w]: the scalar last. In from_euler, upper case is intrinsic (axes that move with the object) and lower case extrinsic (fixed world axes) — the same as RotLab.',
  ),
  three: t(
    'Quaternion(x, y, z, w): the scalar last. THREE.Euler(x, y, z, order) takes the angles about x, y and z in that order, whatever the order string, and its orders are intrinsic: an extrinsic sequence is written as the reversed order. It has no proper Euler orders (ZXZ, …).',
  ),
  glm: t(
    'glm::dquat(w, x, y, z): w first in the constructor. glm::dmat3 is column-major: m[j] is column j, so the constructor lists the columns of R, not its rows.',
  ),
  eigen: t(
    'Eigen::Quaterniond(w, x, y, z): w first in the constructor, although coeffs() stores x, y, z, w. The comma initializer m << … fills the matrix row by row. Euler angles are a product of AngleAxisd: intrinsic in the sequence’s order, extrinsic reversed.',
  ),
});

const short = (text) => {
  const chars = Array.from(text);
  return chars.length > 30 ? `${chars.slice(0, 30).join('')}…` : text;
};

// The widget's own settings from opts.state: seq (the snippets' sequence;
// default: the rotation's) and unit (deg or rad; default deg), and what was
// ignored. The rotation itself comes through show(analysis).
function readSettings(state, t) {
  const out = { seq: '', degrees: true, ignored: [] };
  const seq = state ? state.get('seq') : null;
  if (seq !== null) {
    if (SEQS.includes(seq)) out.seq = seq;
    else out.ignored.push(t('seq: "{value}" is not an Euler sequence (such as ZYX or zyx)', { value: short(seq) }));
  }
  const unit = state ? state.get('unit') : null;
  if (unit !== null) {
    if (unit === 'deg' || unit === 'rad') out.degrees = unit === 'deg';
    else out.ignored.push(t('unit: "{value}" is neither deg nor rad', { value: short(unit) }));
  }
  return out;
}

// The angles entered next to RotLab's, when they differ; '' otherwise.
function typedNote(rl, t, typed, an, angle) {
  const kind = typedEulerCase(typed, an);
  if (!kind) return '';
  const p = { typed: typed.angles.map(angle).join(', ') };
  if (kind === 'range') {
    const [min, max] = secondRange(rl, an.euler.seq);
    return t(
      'These are RotLab’s Euler angles: the same rotation as the angles you entered ({typed}), for RotLab keeps θ1 and θ3 in (−180°, 180°] and θ2 in [{min}, {max}].',
      { ...p, min: angle(min), max: angle(max) },
    );
  }
  const lock = lockWarning(an);
  const f = { ...p, formula: formula(lock) };
  return lock.params.exact
    ? t(
        'These are RotLab’s Euler angles: another split of θ1 and θ3 for the same rotation as the angles you entered ({typed}), for at gimbal lock only {formula} is determined, and RotLab sets θ3 to 0.',
        f,
      )
    : t(
        'These are RotLab’s Euler angles: another split of θ1 and θ3 for the same rotation as the angles you entered ({typed}), for this close to gimbal lock only {formula} is well determined.',
        f,
      );
}

function snippetCard(t, lib, onCopy) {
  const code = h('code');
  const status = h('span', { class: 'copy-status', role: 'status' });
  const fallback = h('textarea', {
    class: 'copy-fallback',
    readonly: true,
    hidden: true,
    rows: 8,
    spellcheck: 'false',
    'aria-label': t('{lib} code to copy', { lib: TITLES[lib] }),
  });
  const button = h('button', { type: 'button', class: 'copy', text: t('Copy'), 'aria-label': t('Copy {lib} code', { lib: TITLES[lib] }) });
  button.addEventListener('click', () => onCopy(lib));
  const el = h(
    'section',
    { class: 'card code-card', 'data-lib': lib },
    h('div', { class: 'code-head' }, h('h3', { text: TITLES[lib] }), button),
    h('p', { class: 'note', text: conventions(t)[lib] }),
    h('pre', { class: 'code' }, code),
    status,
    fallback,
  );
  return { el, code, status, fallback };
}

export function mountCode(root, rl, opts = {}) {
  const t = translator(opts.lang);
  const settings = readSettings(opts.state, t);
  const state = {
    seq: settings.seq,
    degrees: settings.degrees,
    // The lecture's example until the host shows its rotation.
    analysis: rl.analyze({ euler: { seq: 'ZYX', angles: ['72', '45', '60'].map((a) => rl.parseAngle(a, 'deg')) } }, { seq: 'ZYX' }),
    typed: null, // the Euler angles as entered, {seq, angles}, or null
    code: null,
  };
  const notify = () => opts.onState && opts.onState();

  const follow = h('option', { value: '' });
  const seqSelect = h(
    'select',
    { 'aria-label': t('Code Euler sequence') },
    follow,
    h(
      'optgroup',
      { label: t('intrinsic (upper case)') },
      AXES.map((s) => h('option', { value: s, text: s })),
    ),
    h(
      'optgroup',
      { label: t('extrinsic (lower case)') },
      AXES.map((s) => h('option', { value: s.toLowerCase(), text: s.toLowerCase() })),
    ),
  );
  seqSelect.value = state.seq;
  const unitSelect = h(
    'select',
    { 'aria-label': t('Code angle unit') },
    h('option', { value: 'deg', text: t('degrees') }),
    h('option', { value: 'rad', text: t('radians') }),
  );
  unitSelect.value = state.degrees ? 'deg' : 'rad';
  const summary = h('p', { class: 'code-summary', role: 'status' });
  const typedLine = h('p', { class: 'note code-typed', hidden: true });

  const cards = {};
  const copy = async (lib) => {
    const card = cards[lib];
    const text = state.code[lib];
    try {
      if (!navigator.clipboard || !navigator.clipboard.writeText) throw new Error('no clipboard');
      await navigator.clipboard.writeText(text);
      card.fallback.hidden = true;
      card.status.textContent = t('Copied to the clipboard.');
    } catch {
      // Denied (a headless or sandboxed page, no permission): the text to
      // copy, selected, where the keyboard can take it.
      card.fallback.value = text;
      card.fallback.hidden = false;
      card.fallback.focus();
      card.fallback.select();
      card.status.textContent = t('The browser did not allow copying. The code is selected in the box below: press Ctrl+C (⌘C on a Mac).');
    }
  };
  for (const lib of LIBRARIES) cards[lib] = snippetCard(t, lib, copy);

  const el = h(
    'div',
    { class: 'widget code-widget' },
    h(
      'div',
      { class: 'controls' },
      h('label', {}, h('span', { class: 'comp', text: t('Euler sequence') }), ' ', seqSelect),
      h('label', {}, h('span', { class: 'comp', text: t('Angles in') }), ' ', unitSelect),
    ),
    summary,
    typedLine,
    h(
      'div',
      { class: 'code-cards' },
      LIBRARIES.map((lib) => cards[lib].el),
    ),
    h('p', {
      class: 'note',
      text: t(
        'Every snippet is run by RotLab’s tests: scipy in Python, three.js in Node, GLM and Eigen compiled with g++; each gives this rotation to 1e-12 (up to the sign of q). At gimbal lock the Euler angles are one of many that give it, and the snippets say so.',
      ),
    }),
  );
  root.append(el);

  function render() {
    const a = state.analysis;
    const seq = state.seq || a.euler.seq;
    follow.textContent = t('same as the rotation ({seq})', { seq: a.euler.seq });
    const an = seq === a.euler.seq ? a : rl.analyze({ quat: a.quat }, { seq });
    state.code = snippets(an, { seq, degrees: state.degrees, t });
    for (const lib of LIBRARIES) {
      const card = cards[lib];
      card.code.textContent = state.code[lib];
      card.status.textContent = '';
      card.fallback.hidden = true;
      card.fallback.value = '';
    }
    const q = an.quat;
    const xyzw = opts.order === 'xyzw';
    const angle = (r) => (state.degrees ? `${fmt(r * RAD_TO_DEG, 4)}°` : fmt(r, 6));
    summary.textContent = t('The rotation: quaternion ({order}) = ({q}); Euler angles {seq} = ({angles}).', {
      order: xyzw ? 'x, y, z, w' : 'w, x, y, z',
      q: (xyzw ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z]).map((x) => fmt(x, 6)).join(', '),
      seq,
      angles: an.euler.angles.map(angle).join(', '),
    });
    typedLine.textContent = typedNote(rl, t, state.typed, an, angle);
    typedLine.hidden = !typedLine.textContent;
    el.dataset.seq = seq;
  }

  seqSelect.addEventListener('change', () => {
    state.seq = seqSelect.value;
    render();
    notify();
  });
  unitSelect.addEventListener('change', () => {
    state.degrees = unitSelect.value === 'deg';
    render();
    notify();
  });
  render();

  return {
    el,
    ignored: settings.ignored,
    show(analysis, typedEuler = null) {
      if (!analysis) return;
      state.analysis = analysis;
      state.typed = typedEuler;
      render();
    },
    getState() {
      const out = [];
      if (state.seq) out.push(['seq', state.seq]);
      if (!state.degrees) out.push(['unit', 'rad']);
      return out;
    },
    get code() {
      return { ...state.code };
    },
    destroy() {
      el.remove();
    },
  };
}
