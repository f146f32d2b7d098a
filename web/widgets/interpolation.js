// Interpolation, compared: every method of rl.interpolate from the same start
// to the same end, animated side by side in sync; plots over t of angular
// speed, of det and ‖RᵀR − I‖ for matrix lerp and of ‖q‖ for quaternion lerp;
// and the path the nose traces on the unit sphere. Every number comes from
// the core: rl.playground.interpolationCurve once per change, rl.interpolate
// for a t between samples. three.js and the 2D canvas only draw.
//
// Its state (opts.state, getState): from, to (lib/permalink.js readRotation
// notation, or three Euler angles in the Euler-lerp sequence), t, arc
// (shorter | longer), seq (the Euler-lerp sequence) and example (a preset).
import {
  BufferGeometry,
  DirectionalLight,
  DoubleSide,
  EllipseCurve,
  Float32BufferAttribute,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  Points,
  PointsMaterial,
  Scene,
  SphereGeometry,
  WebGLRenderer,
} from 'three';
import { errorText, h, uniqueId } from '../lib/dom.js';
import { textField as field } from '../kit/fields.js';
import { formatNumber as fmt, RAD_TO_DEG } from '../kit/format.js';
import { registerZh, translator } from '../lib/i18n.js';
import { readRotationAs, writeRotation } from '../lib/permalink.js';
import { linePlot, paddedRange } from '../kit/plot.js';
import { airplane as kitAirplane } from '../kit/stage.js';
import { SEQUENCES } from '../kit/constants.js';

// 241 samples: steps of 1/240 in t, fine enough that the plots and the
// sphere paths look smooth and an animation frame rarely skips a sample.
const SAMPLES = 241;
const SWEEP_MS = 4000; // one pass from t = 0 to t = 1 at speed 1×
const NOSE = [1, 0, 0];
const ALL_SEQUENCES = [...SEQUENCES, ...SEQUENCES.map((s) => s.toLowerCase())];
const PRESET = { t: 0.5, arc: 'shorter', seq: 'XYZ', example: 'lecture' };

const METHODS = [
  {
    id: 'matrix-lerp',
    note: (t) => t('(1 − t) R₀ + t R₁ entry by entry: in between it is no rotation, so the object shears and shrinks.'),
  },
  {
    id: 'euler-lerp',
    note: (t, seq) => t('Each {seq} Euler angle linearly: the path depends on the sequence and on where angles wrap.', { seq }),
  },
  { id: 'rotvec-lerp', note: (t) => t('The rotation vectors θu linearly: a straight line in that chart, not the shortest turn.') },
  { id: 'rotvec-offset', note: (t) => t('R₀ exp(t log(R₀ᵀR₁)): one fixed axis at constant speed, the same path as slerp.') },
  { id: 'quat-lerp', note: (t) => t('(1 − t) q₀ + t q₁ before normalising: ‖q‖ < 1 in between; as a rotation it equals nlerp.') },
  { id: 'nlerp', note: (t) => t('Quaternion lerp, normalised: the slerp path, but faster in the middle than at the ends.') },
  { id: 'slerp', note: (t) => t('Along the great arc of unit quaternions: constant angular speed.') },
];
const SLERP = METHODS.findIndex((m) => m.id === 'slerp');
const MATRIX_LERP = METHODS.findIndex((m) => m.id === 'matrix-lerp');
const QUAT_LERP = METHODS.findIndex((m) => m.id === 'quat-lerp');
const DASHED = ['nlerp', 'rotvec-offset'].map((id) => METHODS.findIndex((m) => m.id === id));

// The presets, their ends in readRotation notation (degrees): what the From
// and To fields show, and what a link's from/to are compared with.
const EXAMPLES = [
  { id: 'lecture', label: 'Ry(−90°) → Ry(+90°), as in the lecture', from: 'XYZ:0,-90,0', to: 'XYZ:0,90,0' },
  { id: 'zyx', label: 'identity → intrinsic ZYX (72°, 45°, 60°)', from: 'XYZ:0,0,0', to: 'ZYX:72,45,60' },
  { id: 'across-180', label: 'Rz(−170°) → Rz(+170°): 20° apart, across ±180°', from: 'XYZ:0,0,-170', to: 'XYZ:0,0,170' },
  { id: 'near-half-turn', label: 'identity → Rx(179°), nearly a half turn', from: 'XYZ:0,0,0', to: 'XYZ:179,0,0' },
];
const exampleOf = (id) => EXAMPLES.find((e) => e.id === id);

registerZh({
  '(1 − t) R₀ + t R₁ entry by entry: in between it is no rotation, so the object shears and shrinks.':
    '(1 − t) R₀ + t R₁ 逐元素插值：中间的矩阵不是旋转，所以物体会被剪切、压缩。',
  'Each {seq} Euler angle linearly: the path depends on the sequence and on where angles wrap.':
    '{seq} 欧拉角逐个线性插值：路径取决于旋转顺序，也取决于角度在哪里绕回。',
  'The rotation vectors θu linearly: a straight line in that chart, not the shortest turn.':
    '旋转向量 θu 线性插值：在旋转向量空间里是直线，但不是最短的转动。',
  'R₀ exp(t log(R₀ᵀR₁)): one fixed axis at constant speed, the same path as slerp.':
    'R₀ exp(t log(R₀ᵀR₁))：绕一根固定的轴匀速转动，路径与 slerp 相同。',
  '(1 − t) q₀ + t q₁ before normalising: ‖q‖ < 1 in between; as a rotation it equals nlerp.':
    '(1 − t) q₀ + t q₁，不做归一化：中间 ‖q‖ < 1；作为旋转它与 nlerp 相同。',
  'Quaternion lerp, normalised: the slerp path, but faster in the middle than at the ends.':
    '四元数线性插值再归一化：路径与 slerp 相同，但中间比两端转得快。',
  'Along the great arc of unit quaternions: constant angular speed.': '沿单位四元数的大圆弧：角速度恒定。',
  'Ry(−90°) → Ry(+90°), as in the lecture': 'Ry(−90°) → Ry(+90°)，课上的例子',
  'identity → intrinsic ZYX (72°, 45°, 60°)': '不旋转 → 内旋 ZYX (72°, 45°, 60°)',
  'Rz(−170°) → Rz(+170°): 20° apart, across ±180°': 'Rz(−170°) → Rz(+170°)：相差 20°，跨过 ±180°',
  'identity → Rx(179°), nearly a half turn': '不旋转 → Rx(179°)，接近半圈',
  'Custom ends': '自定义起点和终点',
  Example: '示例',
  'Interpolation example': '插值示例',
  'Or set either end to the converter’s rotation.': '也可以把任意一端设为转换器里的旋转。',
  'Ends: XYZ:0,-90,0 (Euler angles in degrees), {quat}, axis:0,1,0:90, rotvec:0,90,0 or matrix:…; or three angles in the Euler-lerp sequence.':
    '两端的写法：XYZ:0,-90,0（欧拉角，单位为度）、{quat}、axis:0,1,0:90、rotvec:0,90,0 或 matrix:…；也可以只写三个角，按欧拉角插值的顺序。',
  'Use converter’s rotation': '使用转换器里的旋转',
  'Use converter’s rotation as the start': '使用转换器里的旋转作为起点',
  'Use converter’s rotation as the end': '使用转换器里的旋转作为终点',
  'Start q₀ (t = 0)': '起点 q₀（t = 0）',
  'End q₁ (t = 1)': '终点 q₁（t = 1）',
  'Interpolation from': '插值起点',
  'Interpolation to': '插值终点',
  Play: '播放',
  Pause: '暂停',
  'Play the interpolation': '播放插值',
  'Pause the interpolation': '暂停插值',
  Speed: '速度',
  'Speed ': '速度 ',
  'Shorter arc': '短弧',
  ' Shorter arc': ' 短弧',
  'Longer arc': '长弧',
  ' Longer arc': ' 长弧',
  'Euler-lerp axis order': '欧拉角插值的轴顺序',
  'Euler lerp sequence ': '欧拉角插值顺序 ',
  '{seq} (intrinsic)': '{seq}（内旋）',
  '{seq} (extrinsic)': '{seq}（外旋）',
  'Longer arc: the quaternion methods and rotvec-offset go the long way round; the other methods do not depend on the sign of q₁.':
    '长弧：四元数方法和 rotvec-offset 绕远路转过去；其他方法与 q₁ 的符号无关。',
  'The object turned by {id} at the current t': '当前 t 时按 {id} 转动的物体',
  'The path of the nose on the unit sphere for each method': '每种方法下机头在单位球面上的路径',
  'Nose path on the unit sphere': '机头在单位球面上的路径',
  'Where the nose [1, 0, 0] goes; dots every 0.1 in t. matrix-lerp’s path leaves the sphere.':
    '机头 [1, 0, 0] 经过的地方；t 每隔 0.1 一个点。matrix-lerp 的路径会离开球面。',
  'Angular speed over t': '角速度随 t 的变化',
  'Matrix lerp: det and orthogonality error': '矩阵线性插值：行列式和正交误差',
  'Quaternion lerp: norm': '四元数线性插值：模长',
  'Method colours': '各方法的颜色',
  'Angular speed (°/unit t)': '角速度（°/单位 t）',
  'matrix-lerp: det R and ‖RᵀR − I‖': 'matrix-lerp：det R 和 ‖RᵀR − I‖',
  'quat-lerp: ‖q‖': 'quat-lerp：‖q‖',
  'The 3D views need WebGL, which this browser did not provide ({reason}). The plots still work.':
    '三维视图需要 WebGL，但这个浏览器没有提供（{reason}）。曲线图仍然可用。',
  'not a rotation, det = {det}': '不是旋转，det = {det}',
  'At t = {t}: det R = {det}, ‖RᵀR − I‖ = {err}. Solid: det R; dashed: ‖RᵀR − I‖. A rotation has det 1 (dotted) and error 0.':
    't = {t} 时：det R = {det}，‖RᵀR − I‖ = {err}。实线：det R；虚线：‖RᵀR − I‖。旋转矩阵的 det 为 1（点线），误差为 0。',
  'At t = {t}: ‖q‖ = {norm}. Unit quaternions have ‖q‖ = 1 (dotted).': 't = {t} 时：‖q‖ = {norm}。单位四元数的 ‖q‖ = 1（点线）。',
  'slerp is flat: ': 'slerp 是一条水平线：',
  'constant at {v}°/t (min {min}, max {max}), the angle from q₀ to q₁ per unit t.':
    '恒为 {v}°/t（最小 {min}，最大 {max}），即每单位 t 转过 q₀ 到 q₁ 的角度。',
  ' Off the scale: {list}.': '超出刻度：{list}。',
  '{id} (peak {peak}°/t)': '{id}（峰值 {peak}°/t）',
  // Between the items of a list.
  ', ': '、',
  ' nlerp turns as quat-lerp does, and on the shorter arc rotvec-offset as slerp does: their curves coincide (dashed). For matrix-lerp: the speed of its nearest rotation.':
    'nlerp 与 quat-lerp 转得一样，短弧上 rotvec-offset 与 slerp 一样：它们的曲线重合（虚线）。matrix-lerp 画的是与它最接近的旋转的角速度。',
  'Euler {seq}: {angles}': '欧拉角 {seq}：{angles}',
  ' (gimbal lock)': '（万向节死锁）',
  'axis-angle: {turn}': '轴角：{turn}',
  'no turn': '不转动',
  '{angle} about ({axis})': '绕 ({axis}) 转 {angle}',
  '{key}: {reason}': '{key}：{reason}',
  't must be a number from 0 to 1': 't 必须是 0 到 1 之间的数',
  'arc must be shorter or longer': 'arc 必须是 shorter 或 longer',
  'seq must be an Euler sequence such as XYZ (intrinsic) or zyx (extrinsic)': 'seq 必须是欧拉角顺序，如 XYZ（内旋）或 zyx（外旋）',
  'example must be one of: {ids}': 'example 必须是以下之一：{ids}',
});

// The settings of `params` (opts.state) over the preset, and what could not
// be read: {settings, ignored}. An end is {text, q} with text as the link
// writes it back; a bad value keeps the preset's.
function readSettings(params, rl, t, order) {
  const out = { ...PRESET, ends: null };
  const ignored = [];
  const get = (key) => (params && params.has(key) ? params.get(key) : null);
  const bad = (key, reason) => ignored.push(t('{key}: {reason}', { key, reason }));
  const seq = get('seq');
  if (seq !== null) {
    if (ALL_SEQUENCES.includes(seq)) out.seq = seq;
    else bad('seq', t('seq must be an Euler sequence such as XYZ (intrinsic) or zyx (extrinsic)'));
  }
  const example = get('example');
  if (example !== null) {
    if (exampleOf(example)) out.example = example;
    else bad('example', t('example must be one of: {ids}', { ids: EXAMPLES.map((e) => e.id).join(', ') }));
  }
  const preset = exampleOf(out.example);
  out.ends = [preset.from, preset.to].map((text) => readEnd(text, rl, out.seq, order));
  ['from', 'to'].forEach((key, k) => {
    const text = get(key);
    if (text === null) return;
    try {
      out.ends[k] = readEnd(text, rl, out.seq, order);
    } catch (e) {
      bad(key, errorText(e, t));
    }
  });
  if (out.ends.some((end, k) => end.text !== [preset.from, preset.to][k])) out.example = 'custom';
  const time = get('t');
  if (time !== null) {
    let v = NaN;
    try {
      v = rl.parseNumber(time);
    } catch {
      // named below, with the range
    }
    if (v >= 0 && v <= 1) out.t = v;
    else bad('t', t('t must be a number from 0 to 1'));
  }
  const arc = get('arc');
  if (arc !== null) {
    if (arc === 'shorter' || arc === 'longer') out.arc = arc;
    else bad('arc', t('arc must be shorter or longer'));
  }
  return { settings: out, ignored };
}

// One end as typed: any text readRotation reads (link notation, pasted
// code), or three Euler angles in `seq` (then written with the sequence, so
// a link does not depend on seq).
function readEnd(typed, rl, seq, order) {
  const { input, text } = readRotationAs(seq, typed, rl, { order });
  return { text, q: rl.analyze(input).quat };
}

// Colours are CSS variables (web/css/interpolation.css), so the legend, the
// plots and the 3D views agree and follow the theme.
function readPalette(el) {
  const css = getComputedStyle(el);
  const v = (name) => css.getPropertyValue(name).trim() || '#888888';
  return {
    methods: METHODS.map((m) => v(`--m-${m.id}`)),
    x: v('--interp-x'),
    y: v('--interp-y'),
    z: v('--interp-z'),
    ink: v('--ink'),
    muted: v('--muted'),
    line: v('--line'),
    body: v('--interp-body'),
  };
}

// A class, not a style attribute: the site's CSP allows no inline styles.
const swatch = (i) => h('span', { class: `interp-swatch m-${METHODS[i].id}` });

// Row-major Mat3 into a Matrix4 (whose set() also takes rows), unchanged: a
// matrix that is not a rotation is drawn as it is.
function setMatrix(obj, m) {
  obj.matrix.set(m[0][0], m[0][1], m[0][2], 0, m[1][0], m[1][1], m[1][2], 0, m[2][0], m[2][1], m[2][2], 0, 0, 0, 0, 1);
  obj.matrixWorldNeedsUpdate = true;
}

function lineGeometry(points) {
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(points.flat(), 3));
}

function worldAxes(mats, length) {
  const g = new Group();
  [mats.x, mats.y, mats.z].forEach((mat, i) => {
    const tip = [0, 0, 0];
    tip[i] = length;
    g.add(new Line(lineGeometry([[0, 0, 0], tip]), mat));
  });
  return g;
}

// The page's airplane (kit/stage.js) with its nose tip exactly at [1, 0, 0],
// the traced point; its +y wing in the y colour, and its edges drawn, so a
// matrix that flattens it still shows it as lines. Its matrix is set per
// cell (setMatrix).
function airplane(mats) {
  const g = kitAirplane(
    { body: mats.body, nose: mats.nose, wing: mats.body, leftWing: mats.wingY, tail: mats.body, fin: mats.fin, edges: mats.edge },
    { noseTip: 1 },
  );
  g.matrixAutoUpdate = false;
  return g;
}

function lights(scene) {
  scene.add(new HemisphereLight(0xffffff, 0x556070, 1.6));
  const sun = new DirectionalLight(0xffffff, 1.8);
  sun.position.set(2, -3, 5);
  scene.add(sun);
}

// z up, x to the right, y into the screen, seen a little from above.
function camera(distance) {
  const c = new PerspectiveCamera(30, 1, 0.1, 50);
  c.up.set(0, 0, 1);
  c.position.set(0.42, -0.85, 0.36).normalize().multiplyScalar(distance);
  c.lookAt(0, 0, 0);
  return c;
}

function circle(material, rotate) {
  const geometry = new BufferGeometry().setFromPoints(new EllipseCurve(0, 0, 1, 1).getPoints(96));
  if (rotate) rotate(geometry);
  return new LineLoop(geometry, material);
}

// One renderer for every cell (setViewport + setScissor per cell): a page may
// hold several widgets, and browsers allow only a few WebGL contexts.
function createGraphics(palette) {
  const renderer = new WebGLRenderer({ antialias: true, alpha: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(0x000000, 0);
  const lineMat = () => new LineBasicMaterial();
  const mats = {
    x: lineMat(),
    y: lineMat(),
    z: lineMat(),
    edge: new LineBasicMaterial({ transparent: true, opacity: 0.55 }),
    body: new MeshLambertMaterial({ flatShading: true, side: DoubleSide }),
    nose: new MeshLambertMaterial({ flatShading: true, side: DoubleSide }),
    wingY: new MeshLambertMaterial({ flatShading: true, side: DoubleSide }),
    fin: new MeshLambertMaterial({ flatShading: true, side: DoubleSide }),
    sphere: new MeshLambertMaterial({ transparent: true, opacity: 0.2, depthWrite: false }),
    circle: new LineBasicMaterial({ transparent: true, opacity: 0.6 }),
    paths: METHODS.map(() => lineMat()),
    dots: METHODS.map(() => new PointsMaterial({ size: 4, sizeAttenuation: false })),
    markers: METHODS.map(() => new MeshBasicMaterial()),
  };

  const objectScene = new Scene();
  lights(objectScene);
  objectScene.add(worldAxes(mats, 1.3));
  const object = airplane(mats);
  objectScene.add(object);

  const sphereScene = new Scene();
  lights(sphereScene);
  sphereScene.add(worldAxes(mats, 1.35));
  // A little inside the unit sphere, so the paths on it are drawn in front of
  // its near side and behind it on the far side.
  sphereScene.add(new Mesh(new SphereGeometry(0.985, 48, 24), mats.sphere));
  sphereScene.add(
    circle(mats.circle),
    circle(mats.circle, (g) => g.rotateX(Math.PI / 2)),
    circle(mats.circle, (g) => g.rotateY(Math.PI / 2)),
  );
  const paths = METHODS.map((m, i) => {
    const line = new Line(new BufferGeometry(), mats.paths[i]);
    const dots = new Points(new BufferGeometry(), mats.dots[i]);
    const marker = new Mesh(new SphereGeometry(0.05, 12, 8), mats.markers[i]);
    for (const o of [line, dots, marker]) {
      o.frustumCulled = false;
      sphereScene.add(o);
    }
    return { line, dots, marker };
  });

  function setColors(p) {
    mats.x.color.set(p.x);
    mats.y.color.set(p.y);
    mats.z.color.set(p.z);
    mats.edge.color.set(p.ink);
    mats.body.color.set(p.body);
    mats.nose.color.set(p.x);
    mats.wingY.color.set(p.y);
    mats.fin.color.set(p.z);
    mats.sphere.color.set(p.muted);
    mats.circle.color.set(p.line);
    p.methods.forEach((c, i) => [mats.paths[i], mats.dots[i], mats.markers[i]].forEach((m) => m.color.set(c)));
  }
  setColors(palette);

  // The nose's path for each method; dots every 0.1 in t show the speed.
  function setPaths(curves) {
    curves.forEach((curve, i) => {
      const { line, dots } = paths[i];
      line.geometry.dispose();
      dots.geometry.dispose();
      line.geometry = lineGeometry(curve.map((s) => s.point));
      dots.geometry = lineGeometry(curve.filter((s, k) => k % ((SAMPLES - 1) / 10) === 0).map((s) => s.point));
    });
  }

  const objectCamera = camera(4.9);
  const sphereCamera = camera(5.2);
  function renderCells(canvasBox, cells, matrices, sphereBox) {
    const view = (r) => {
      const x = r.left - canvasBox.left;
      const y = canvasBox.bottom - r.bottom;
      renderer.setViewport(x, y, r.width, r.height);
      renderer.setScissor(x, y, r.width, r.height);
    };
    renderer.setScissorTest(false);
    renderer.clear();
    renderer.setScissorTest(true);
    cells.forEach((cell, i) => {
      const r = cell.getBoundingClientRect();
      if (r.width < 1 || r.height < 1) return;
      view(r);
      objectCamera.aspect = r.width / r.height;
      objectCamera.updateProjectionMatrix();
      setMatrix(object, matrices[i].matrix);
      renderer.render(objectScene, objectCamera);
    });
    if (sphereBox.width >= 1 && sphereBox.height >= 1) {
      view(sphereBox);
      sphereCamera.aspect = sphereBox.width / sphereBox.height;
      sphereCamera.updateProjectionMatrix();
      renderer.render(sphereScene, sphereCamera);
    }
  }

  // Where the nose is now: column 0 of the matrix, the image of [1, 0, 0]
  // (api.md: column j is the image of basis vector j).
  function setMarkers(matrices) {
    matrices.forEach(({ matrix: m }, i) => paths[i].marker.position.set(m[0][0], m[1][0], m[2][0]));
  }

  function dispose() {
    for (const scene of [objectScene, sphereScene])
      scene.traverse((o) => {
        if (o.geometry) o.geometry.dispose();
      });
    for (const m of Object.values(mats).flat()) m.dispose();
    renderer.dispose();
    renderer.forceContextLoss();
  }

  return { canvas: renderer.domElement, renderer, setColors, setPaths, setMarkers, renderCells, dispose };
}

// The value that a fraction p of the finite values do not exceed.
function percentile(values, p) {
  const sorted = values.filter(Number.isFinite).sort((a, b) => a - b);
  return sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))] : 0;
}

function watchTheme(onChange) {
  const mo = new MutationObserver(onChange);
  mo.observe(document.documentElement, { attributes: true, attributeFilter: ['data-theme'] });
  const mq = window.matchMedia ? window.matchMedia('(prefers-color-scheme: dark)') : null;
  if (mq) mq.addEventListener('change', onChange);
  return () => {
    mo.disconnect();
    if (mq) mq.removeEventListener('change', onChange);
  };
}

export function mountInterpolation(root, rl, opts = {}) {
  const { converter } = opts;
  const t = translator(opts.lang);
  const { settings, ignored } = readSettings(opts.state, rl, t, opts.order);
  const state = {
    q0: settings.ends[0].q,
    q1: settings.ends[1].q,
    texts: settings.ends.map((e) => e.text),
    example: settings.example,
    seq: settings.seq,
    longerArc: settings.arc === 'longer',
    t: settings.t,
    direction: 1,
    speed: 1,
    playing: false,
    visible: true,
    dirty: false,
    curves: null,
    current: null,
    shown: null,
    rafId: 0,
    last: null,
  };
  let mounted = false; // onState() only for changes after mount()
  const currentRotation = () => (converter && converter.analysis ? converter.analysis.quat : state.shown && state.shown.quat);

  // Start and end: a preset, or the typed From and To fields.
  const example = h(
    'select',
    { 'aria-label': t('Interpolation example') },
    EXAMPLES.map((e) => h('option', { value: e.id, text: t(e.label) })),
    h('option', { value: 'custom', text: t('Custom ends'), disabled: true }),
  );
  const quatForm = opts.order === 'xyzw' ? 'quat:x,y,z,w' : 'quat:w,x,y,z';
  const exampleBox = h(
    'div',
    { class: 'interp-example' },
    h('label', {}, h('span', { text: t('Example') }), example),
    h('p', {
      class: 'note',
      text: t(
        'Ends: XYZ:0,-90,0 (Euler angles in degrees), {quat}, axis:0,1,0:90, rotvec:0,90,0 or matrix:…; or three angles in the Euler-lerp sequence.',
        { quat: quatForm },
      ),
    }),
    converter ? h('p', { class: 'note', text: t('Or set either end to the converter’s rotation.') }) : null,
  );
  const ends = [0, 1].map((k) => {
    const input = field(k === 0 ? t('Interpolation from') : t('Interpolation to'), { size: 16, className: 'field interp-end-field' });
    input.input.addEventListener('input', () => typeEnd(k));
    const summary = h('p', { class: 'interp-end-summary' });
    // The visible text is the same for both ends; the name says which one.
    const use = h('button', {
      type: 'button',
      text: t('Use converter’s rotation'),
      'aria-label': k === 0 ? t('Use converter’s rotation as the start') : t('Use converter’s rotation as the end'),
      hidden: !converter,
    });
    use.addEventListener('click', () => {
      const q = currentRotation();
      if (!q) return;
      // The field shows the end as a link would carry it: Euler angles in the
      // Euler-lerp sequence.
      const text = writeRotation(rl.analyze({ quat: q }, { seq: state.seq }), { seq: state.seq });
      const qs = [state.q0, state.q1];
      const texts = [...state.texts];
      qs[k] = q;
      texts[k] = text;
      input.setError('');
      setEnds(qs[0], qs[1], 'custom', texts);
    });
    const box = h(
      'div',
      { class: 'interp-end' },
      h('h4', { text: k === 0 ? t('Start q₀ (t = 0)') : t('End q₁ (t = 1)') }),
      input.el,
      summary,
      use,
    );
    return { box, input, summary, use };
  });

  // Playback and options.
  // Named apart from the other widgets' Play buttons on the page.
  const playButton = h('button', { type: 'button', class: 'interp-play', text: t('Play'), 'aria-label': t('Play the interpolation') });
  const slider = h('input', { type: 'range', min: '0', max: '1', step: '0.001', value: String(state.t), 'aria-label': 't' });
  const tOut = h('output', { class: 'interp-t' });
  const speed = h(
    'select',
    { 'aria-label': t('Speed') },
    [0.25, 0.5, 1, 2].map((s) => h('option', { value: String(s), text: `${s}×`, selected: s === 1 })),
  );
  const arcName = uniqueId('interp-arc');
  const shorter = h('input', { type: 'radio', name: arcName, value: 'shorter', checked: !state.longerArc, 'aria-label': t('Shorter arc') });
  const longer = h('input', { type: 'radio', name: arcName, value: 'longer', checked: state.longerArc, 'aria-label': t('Longer arc') });
  const seqSelect = h(
    'select',
    { 'aria-label': t('Euler-lerp axis order') },
    SEQUENCES.map((s) => h('option', { value: s, text: t('{seq} (intrinsic)', { seq: s }) })),
    SEQUENCES.map((s) => h('option', { value: s.toLowerCase(), text: t('{seq} (extrinsic)', { seq: s.toLowerCase() }) })),
  );
  seqSelect.value = state.seq;
  const arcNote = h('p', {
    class: 'note',
    hidden: true,
    text: t(
      'Longer arc: the quaternion methods and rotvec-offset go the long way round; the other methods do not depend on the sign of q₁.',
    ),
  });
  const status = h('p', { class: 'interp-status', role: 'status' });

  // The viewports: one cell per method, then the sphere of nose paths.
  const cells = METHODS.map((m, i) => {
    const badge = h('span', { class: 'interp-badge', hidden: true });
    const view = h(
      'div',
      { class: 'interp-view', role: 'img', 'aria-label': t('The object turned by {id} at the current t', { id: m.id }) },
      badge,
    );
    const note = h('p', { class: 'interp-note' });
    const cell = h(
      'figure',
      { class: 'interp-cell' },
      view,
      h('figcaption', {}, h('span', { class: 'interp-name' }, swatch(i), h('code', { text: m.id })), note),
    );
    return { cell, view, badge, note };
  });
  const sphereView = h('div', {
    class: 'interp-view',
    role: 'img',
    'aria-label': t('The path of the nose on the unit sphere for each method'),
  });
  const sphereCell = h(
    'figure',
    { class: 'interp-cell interp-sphere' },
    sphereView,
    h(
      'figcaption',
      {},
      h('span', { class: 'interp-name', text: t('Nose path on the unit sphere') }),
      h('p', {
        class: 'interp-note',
        text: t('Where the nose [1, 0, 0] goes; dots every 0.1 in t. matrix-lerp’s path leaves the sphere.'),
      }),
    ),
  );
  const views = h(
    'div',
    { class: 'interp-views' },
    cells.map((c) => c.cell),
    sphereCell,
  );

  // Plots.
  const plotCanvas = (label) => h('canvas', { class: 'interp-plot', role: 'img', 'aria-label': label });
  const speedCanvas = plotCanvas(t('Angular speed over t'));
  const detCanvas = plotCanvas(t('Matrix lerp: det and orthogonality error'));
  const normCanvas = plotCanvas(t('Quaternion lerp: norm'));
  const speedNote = h('p', { class: 'interp-plot-note' });
  const detNote = h('p', { class: 'interp-plot-note' });
  const normNote = h('p', { class: 'interp-plot-note' });
  const legend = h(
    'ul',
    { class: 'interp-legend', 'aria-label': t('Method colours') },
    METHODS.map((m, i) => h('li', {}, swatch(i), h('code', { text: m.id }))),
  );
  const plotBox = (title, canvas, note) => h('figure', { class: 'interp-plot-box' }, h('h4', { text: title }), canvas, note);

  const el = h(
    'div',
    { class: 'widget interpolation' },
    h('div', { class: 'interp-ends' }, exampleBox, ends[0].box, ends[1].box),
    h(
      'div',
      { class: 'controls interp-controls' },
      playButton,
      h('span', { class: 'interp-slider' }, h('span', { text: 't =' }), slider, tOut),
      h('label', {}, t('Speed '), speed),
      h('span', { class: 'radio-group' }, h('label', {}, shorter, t(' Shorter arc')), h('label', {}, longer, t(' Longer arc'))),
      h('label', {}, t('Euler lerp sequence '), seqSelect),
    ),
    arcNote,
    status,
    views,
    legend,
    h(
      'div',
      { class: 'interp-plots' },
      plotBox(t('Angular speed (°/unit t)'), speedCanvas, speedNote),
      plotBox(t('matrix-lerp: det R and ‖RᵀR − I‖'), detCanvas, detNote),
      plotBox(t('quat-lerp: ‖q‖'), normCanvas, normNote),
    ),
  );
  root.append(el);

  let palette = readPalette(el);
  let gfx = null;
  try {
    gfx = createGraphics(palette);
    gfx.canvas.classList.add('interp-gl');
    gfx.canvas.setAttribute('aria-hidden', 'true');
    views.append(gfx.canvas);
  } catch (e) {
    status.textContent = t('The 3D views need WebGL, which this browser did not provide ({reason}). The plots still work.', {
      reason: errorText(e, t),
    });
  }
  const speedPlot = linePlot(speedCanvas, { yLabel: '°/t' });
  const detPlot = linePlot(detCanvas);
  const normPlot = linePlot(normCanvas);
  const plots = [speedPlot, detPlot, normPlot];

  // The matrices at the current t, on the arc chosen (interpolate's arc
  // option: the quaternion methods and rotvec-offset turn the long way).
  function matricesAt(at) {
    const arc = { arc: state.longerArc ? 'longer' : 'shorter' };
    return METHODS.map((m, i) => {
      const r = rl.interpolate(m.id, state.q0, state.q1, at, state.seq, arc);
      return i === MATRIX_LERP ? { ...r, ...rl.checkMatrix(r.matrix) } : r;
    });
  }

  function showBadges(now) {
    cells.forEach((c, i) => {
      const r = now[i];
      let text = '';
      // No-break spaces: in a narrow cell the badge wraps after the comma.
      if (!r.isRotation) text = t('not a rotation, det = {det}', { det: fmt(r.determinant, 3) }).replace(/ = /g, '\u00a0=\u00a0');
      else if (i === QUAT_LERP) text = `‖q‖ = ${fmt(r.norm, 4)}`;
      c.badge.textContent = text;
      c.badge.hidden = !text;
      c.badge.classList.toggle('bad', !r.isRotation);
    });
    const m = now[MATRIX_LERP];
    detNote.textContent = t(
      'At t = {t}: det R = {det}, ‖RᵀR − I‖ = {err}. Solid: det R; dashed: ‖RᵀR − I‖. A rotation has det 1 (dotted) and error 0.',
      { t: fmt(state.t, 3), det: fmt(m.determinant, 4), err: fmt(m.orthogonalityError, 4) },
    );
    normNote.textContent = t('At t = {t}: ‖q‖ = {norm}. Unit quaternions have ‖q‖ = 1 (dotted).', {
      t: fmt(state.t, 3),
      norm: fmt(now[QUAT_LERP].norm, 4),
    });
  }

  function render() {
    if (!gfx || !state.current) return;
    if (!state.visible) {
      state.dirty = true;
      return;
    }
    state.dirty = false;
    gfx.renderCells(
      gfx.canvas.getBoundingClientRect(),
      cells.map((c) => c.view),
      state.current,
      sphereView.getBoundingClientRect(),
    );
  }

  // Everything that depends on t.
  function showT() {
    if (!state.curves) return;
    const at = state.t;
    el.dataset.t = String(Math.round(at * 1e6) / 1e6);
    slider.value = String(at);
    tOut.textContent = fmt(at, 3);
    try {
      state.current = matricesAt(at);
    } catch (e) {
      status.textContent = errorText(e, t);
      return;
    }
    showBadges(state.current);
    if (gfx) gfx.setMarkers(state.current);
    for (const p of plots) p.setCursor(at);
    render();
  }

  function showSpeedPlot(xs) {
    const speeds = state.curves.map((c) => c.map((s) => s.angularSpeed * RAD_TO_DEG));
    // Where matrix lerp passes a singular matrix its nearest rotation jumps,
    // and that spike would flatten every other curve: the scale follows what
    // each curve does most of the time, and the note names what leaves it.
    const hi = Math.max(...speeds.map((ys) => percentile(ys, 0.9)));
    const yRange = paddedRange([0, hi]);
    // Slerp first and thick, so methods on the same constant show on top of
    // it; the two that always copy another's speed dashed, so both show.
    const order = [SLERP, ...METHODS.map((m, i) => i).filter((i) => i !== SLERP)];
    speedPlot.setData({
      series: order.map((i) => ({
        xs,
        ys: speeds[i],
        color: palette.methods[i],
        width: i === SLERP ? 4 : 1.5,
        dash: DASHED.includes(i) ? [6, 4] : [],
      })),
      yRange,
    });
    const slerp = state.curves[SLERP].map((s) => s.angularSpeed);
    const lo = Math.min(...slerp);
    const top = Math.max(...slerp);
    speedCanvas.dataset.slerpSpeedMin = String(lo);
    speedCanvas.dataset.slerpSpeedMax = String(top);
    const off = METHODS.map((m, i) => ({ id: m.id, peak: Math.max(...speeds[i]) })).filter((o) => o.peak > yRange[1]);
    const list = off.map((o) => t('{id} (peak {peak}°/t)', { id: o.id, peak: fmt(o.peak, 1) })).join(t(', '));
    speedNote.replaceChildren(
      h('strong', { text: t('slerp is flat: ') }),
      t('constant at {v}°/t (min {min}, max {max}), the angle from q₀ to q₁ per unit t.', {
        v: fmt(lo * RAD_TO_DEG, 2),
        min: fmt(lo * RAD_TO_DEG, 4),
        max: fmt(top * RAD_TO_DEG, 4),
      }),
      off.length ? t(' Off the scale: {list}.', { list }) : '',
      t(
        ' nlerp turns as quat-lerp does, and on the shorter arc rotvec-offset as slerp does: their curves coincide (dashed). For matrix-lerp: the speed of its nearest rotation.',
      ),
    );
  }

  function showPlots() {
    const xs = state.curves[0].map((s) => s.t);
    showSpeedPlot(xs);
    const m = state.curves[MATRIX_LERP];
    const dets = m.map((s) => s.determinant);
    const errs = m.map((s) => s.orthogonalityError);
    const c = palette.methods[MATRIX_LERP];
    detPlot.setData({
      series: [
        { xs, ys: dets, color: c, width: 2 },
        { xs, ys: errs, color: c, width: 2, dash: [5, 3] },
      ],
      yRange: paddedRange(dets.concat(errs), { include: [0, 1] }),
      refs: [1],
    });
    const norms = state.curves[QUAT_LERP].map((s) => s.norm);
    normPlot.setData({
      series: [{ xs, ys: norms, color: palette.methods[QUAT_LERP], width: 2 }],
      yRange: paddedRange(norms, { include: [0, 1] }),
      refs: [1],
    });
  }

  function describe(q) {
    const e = rl.eulerFromQuat(q, state.seq);
    const aa = rl.axisAngleFromQuat(q);
    const angle = (r) => `${fmt(r * RAD_TO_DEG, 2)}°`;
    const turn =
      fmt(aa.angle * RAD_TO_DEG, 2) === '0'
        ? t('no turn')
        : t('{angle} about ({axis})', { angle: angle(aa.angle), axis: aa.axis.map((x) => fmt(x, 3)).join(', ') });
    const xyzw = opts.order === 'xyzw';
    const comps = xyzw ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z];
    return [
      t('Euler {seq}: {angles}', { seq: state.seq, angles: e.angles.map(angle).join(', ') }) + (e.gimbalLock ? t(' (gimbal lock)') : ''),
      t('axis-angle: {turn}', { turn }),
      `q (${xyzw ? 'x, y, z, w' : 'w, x, y, z'}) = (${comps.map((x) => fmt(x, 4)).join(', ')})`,
    ];
  }

  // Everything that depends on the ends, the sequence or the arc.
  function recompute() {
    try {
      state.curves = METHODS.map((m) =>
        rl.playground.interpolationCurve(m.id, state.q0, state.q1, {
          samples: SAMPLES,
          seq: state.seq,
          longerArc: state.longerArc,
          point: NOSE,
        }),
      );
      [state.q0, state.q1].forEach((q, k) => ends[k].summary.replaceChildren(...describe(q).map((line) => h('span', { text: line }))));
      status.textContent = '';
    } catch (e) {
      status.textContent = errorText(e, t);
      return;
    }
    cells.forEach((c, i) => (c.note.textContent = METHODS[i].note(t, state.seq)));
    arcNote.hidden = !state.longerArc;
    if (gfx) gfx.setPaths(state.curves);
    showPlots();
    showT();
  }

  // texts: the ends as the From and To fields show them and a link writes
  // them (readRotation notation); without texts, the quaternions as written.
  // typing: the index of the field being typed, which keeps its text.
  function setEnds(q0, q1, exampleId = 'custom', texts = null, typing = -1) {
    state.q0 = q0;
    state.q1 = q1;
    state.texts = texts || [q0, q1].map((q) => writeRotation(rl.analyze({ quat: q }, { seq: state.seq }), { seq: state.seq }));
    state.example = exampleId;
    example.value = exampleId;
    ends.forEach((end, k) => {
      if (k !== typing) end.input.value = state.texts[k];
      end.input.setError('');
    });
    recompute();
    changed();
  }
  function setExample(id) {
    const e = exampleOf(id);
    if (!e) return;
    const [a, b] = [e.from, e.to].map((text) => readEnd(text, rl, state.seq, opts.order));
    setEnds(a.q, b.q, e.id, [a.text, b.text]);
  }
  // A typed end: the last good rotation stays while the text does not read.
  function typeEnd(k) {
    const f = ends[k].input;
    let end;
    try {
      end = readEnd(f.value, rl, state.seq, opts.order);
    } catch (e) {
      f.setError(errorText(e, t));
      return;
    }
    f.setError('');
    const qs = [state.q0, state.q1];
    const texts = [...state.texts];
    qs[k] = end.q;
    texts[k] = end.text;
    setEnds(qs[0], qs[1], 'custom', texts, k);
  }
  function changed() {
    if (mounted && opts.onState) opts.onState();
  }

  // Playback: t runs 0 → 1 → 0 …, requestAnimationFrame only while playing
  // and on screen.
  function tick(time) {
    state.rafId = 0;
    if (!state.playing || !state.visible) return;
    // The first frame only takes the time; a long gap (a busy tab) counts as
    // one short step rather than a jump.
    const dt = state.last === null ? 0 : Math.min(100, Math.max(0, time - state.last));
    state.last = time;
    let at = state.t + (state.direction * state.speed * dt) / SWEEP_MS;
    if (at >= 1) [at, state.direction] = [1, -1];
    if (at <= 0) [at, state.direction] = [0, 1];
    state.t = at;
    showT();
    state.rafId = requestAnimationFrame(tick);
  }
  function loop() {
    if (state.rafId || !state.playing || !state.visible) return;
    state.last = null;
    state.rafId = requestAnimationFrame(tick);
  }
  function stopLoop() {
    if (state.rafId) cancelAnimationFrame(state.rafId);
    state.rafId = 0;
  }
  function setPlaying(on) {
    state.playing = on;
    playButton.textContent = on ? t('Pause') : t('Play');
    playButton.setAttribute('aria-label', on ? t('Pause the interpolation') : t('Play the interpolation'));
    playButton.classList.toggle('playing', on);
    if (on) {
      if (state.t >= 1) state.direction = -1;
      if (state.t <= 0) state.direction = 1;
      loop();
    } else {
      stopLoop();
      changed(); // t is in the state; while playing it changes every frame
    }
  }
  function setT(value) {
    state.t = Math.min(1, Math.max(0, Number(value) || 0));
    showT();
    if (!state.playing) changed();
  }

  playButton.addEventListener('click', () => setPlaying(!state.playing));
  slider.addEventListener('input', () => {
    setPlaying(false);
    setT(Number(slider.value));
  });
  speed.addEventListener('change', () => (state.speed = Number(speed.value)));
  for (const r of [shorter, longer])
    r.addEventListener('change', () => {
      state.longerArc = longer.checked;
      recompute();
      changed();
    });
  seqSelect.addEventListener('change', () => {
    state.seq = seqSelect.value;
    recompute();
    changed();
  });
  example.addEventListener('change', () => setExample(example.value));

  // Observers: size, visibility, theme.
  const resize = typeof ResizeObserver === 'function' ? new ResizeObserver(() => resizeCanvas()) : null;
  function resizeCanvas() {
    if (!gfx) return;
    gfx.renderer.setSize(views.clientWidth, views.clientHeight, false);
    render();
  }
  if (resize) resize.observe(views);
  const visibility =
    typeof IntersectionObserver === 'function'
      ? new IntersectionObserver((entries) => {
          state.visible = entries[entries.length - 1].isIntersecting;
          if (!state.visible) return stopLoop();
          if (state.dirty) render();
          loop();
        })
      : null;
  if (visibility) visibility.observe(el);
  const unwatchTheme = watchTheme(() => {
    palette = readPalette(el);
    if (gfx) gfx.setColors(palette);
    if (state.curves) showPlots();
    render();
  });

  example.value = state.example;
  ends.forEach((end, k) => (end.input.value = state.texts[k]));
  recompute();
  resizeCanvas();
  mounted = true;

  return {
    el,
    ignored,
    // What differs from the preset (the lecture's example, t = 0.5, the
    // shorter arc, XYZ): a preset by its id, other ends as typed.
    getState() {
      const out = [];
      const preset = exampleOf(PRESET.example);
      if (state.example === 'custom') {
        [preset.from, preset.to].forEach((text, k) => {
          if (state.texts[k] !== text) out.push([k === 0 ? 'from' : 'to', state.texts[k]]);
        });
      } else if (state.example !== PRESET.example) out.push(['example', state.example]);
      const time = Number(state.t.toFixed(4));
      if (time !== PRESET.t) out.push(['t', String(time)]);
      if (state.longerArc) out.push(['arc', 'longer']);
      if (state.seq !== PRESET.seq) out.push(['seq', state.seq]);
      return out;
    },
    show(analysis) {
      state.shown = analysis || null;
      for (const e of ends) e.use.hidden = !currentRotation();
    },
    // For the console and the tests.
    setEnds,
    setExample,
    setT,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    get t() {
      return state.t;
    },
    destroy() {
      stopLoop();
      state.playing = false;
      if (resize) resize.disconnect();
      if (visibility) visibility.disconnect();
      unwatchTheme();
      for (const p of plots) p.destroy();
      if (gfx) gfx.dispose();
      el.remove();
    },
  };
}
