// Interpolation, compared: every method of rl.interpolate from the same start
// to the same end, animated side by side in sync; plots over t of angular
// speed, of det and ‖RᵀR − I‖ for matrix lerp and of ‖q‖ for quaternion lerp;
// and the path the nose traces on the unit sphere. Every number comes from
// the core: rl.playground.interpolationCurve once per change, rl.interpolate
// for a t between samples. three.js and the 2D canvas only draw.
import {
  BoxGeometry,
  BufferGeometry,
  ConeGeometry,
  DirectionalLight,
  DoubleSide,
  EdgesGeometry,
  EllipseCurve,
  Float32BufferAttribute,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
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
import { errorText, fmt, h, RAD_TO_DEG, uniqueId } from '../lib/dom.js';
import { linePlot, paddedRange } from '../lib/plot.js';
import { SEQUENCES } from './converter.js';

// 241 samples: steps of 1/240 in t, fine enough that the plots and the
// sphere paths look smooth and an animation frame rarely skips a sample.
const SAMPLES = 241;
const SWEEP_MS = 4000; // one pass from t = 0 to t = 1 at speed 1×
const NOSE = [1, 0, 0];
const IDENTITY = { w: 1, x: 0, y: 0, z: 0 };
const deg = (d) => d / RAD_TO_DEG;

const METHODS = [
  { id: 'matrix-lerp', note: () => '(1 − t) R₀ + t R₁ entry by entry: in between it is no rotation, so the object shears and shrinks.' },
  { id: 'euler-lerp', note: (seq) => `Each ${seq} Euler angle linearly: the path depends on the sequence and on where angles wrap.` },
  { id: 'rotvec-lerp', note: () => 'The rotation vectors θu linearly: a straight line in that chart, not the shortest turn.' },
  { id: 'rotvec-offset', note: () => 'R₀ exp(t log(R₀ᵀR₁)): one fixed axis at constant speed, the same path as slerp.' },
  { id: 'quat-lerp', note: () => '(1 − t) q₀ + t q₁ before normalising: ‖q‖ < 1 in between; as a rotation it equals nlerp.' },
  { id: 'nlerp', note: () => 'Quaternion lerp, normalised: the slerp path, but faster in the middle than at the ends.' },
  { id: 'slerp', note: () => 'Along the great arc of unit quaternions: constant angular speed.' },
];
const SLERP = METHODS.findIndex((m) => m.id === 'slerp');
const MATRIX_LERP = METHODS.findIndex((m) => m.id === 'matrix-lerp');
const QUAT_LERP = METHODS.findIndex((m) => m.id === 'quat-lerp');
const DASHED = ['nlerp', 'rotvec-offset'].map((id) => METHODS.findIndex((m) => m.id === id));

const EXAMPLES = [
  {
    id: 'lecture',
    label: 'Ry(−90°) → Ry(+90°), as in the lecture',
    ends: (rl) => [rl.quatFromAxisAngle([0, 1, 0], -Math.PI / 2), rl.quatFromAxisAngle([0, 1, 0], Math.PI / 2)],
  },
  {
    id: 'zyx',
    label: 'identity → intrinsic ZYX (72°, 45°, 60°)',
    ends: (rl) => [IDENTITY, rl.quatFromEuler('ZYX', [72, 45, 60].map(deg))],
  },
  {
    id: 'across-180',
    label: 'Rz(−170°) → Rz(+170°): 20° apart, across ±180°',
    ends: (rl) => [rl.quatFromAxisAngle([0, 0, 1], deg(-170)), rl.quatFromAxisAngle([0, 0, 1], deg(170))],
  },
  {
    id: 'near-half-turn',
    label: 'identity → Rx(179°), nearly a half turn',
    ends: (rl) => [IDENTITY, rl.quatFromAxisAngle([1, 0, 0], deg(179))],
  },
];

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

// The object: nose along +x (tip exactly at [1, 0, 0], the traced point),
// wings along y with the +y one coloured, a fin up +z. Edges are drawn too,
// so a matrix that flattens the object still shows it as lines.
function airplane(mats) {
  const g = new Group();
  g.matrixAutoUpdate = false;
  const part = (geometry, material, [x, y, z]) => {
    for (const obj of [new Mesh(geometry, material), new LineSegments(new EdgesGeometry(geometry), mats.edge)]) {
      obj.position.set(x, y, z);
      obj.frustumCulled = false;
      g.add(obj);
    }
  };
  part(new BoxGeometry(1.3, 0.2, 0.2), mats.body, [-0.05, 0, 0]);
  part(new ConeGeometry(0.14, 0.4, 8).rotateZ(-Math.PI / 2), mats.nose, [0.8, 0, 0]);
  part(new BoxGeometry(0.4, 0.75, 0.04), mats.wingY, [0.05, 0.475, 0]);
  part(new BoxGeometry(0.4, 0.75, 0.04), mats.body, [0.05, -0.475, 0]);
  part(new BoxGeometry(0.3, 0.04, 0.38), mats.fin, [-0.55, 0, 0.29]);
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
  sphereScene.add(circle(mats.circle), circle(mats.circle, (g) => g.rotateX(Math.PI / 2)), circle(mats.circle, (g) => g.rotateY(Math.PI / 2)));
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

export function mountInterpolation(root, rl, { converter } = {}) {
  const first = EXAMPLES[0].ends(rl);
  const state = {
    q0: first[0],
    q1: first[1],
    seq: 'XYZ',
    longerArc: false,
    t: 0.5,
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
  const currentRotation = () => (converter && converter.analysis ? converter.analysis.quat : state.shown && state.shown.quat);

  // Start and end.
  const example = h(
    'select',
    { 'aria-label': 'Example' },
    EXAMPLES.map((e) => h('option', { value: e.id, text: e.label })),
    h('option', { value: 'custom', text: 'Custom (from the converter)', disabled: true }),
  );
  const exampleBox = h(
    'div',
    { class: 'interp-example' },
    h('label', {}, h('span', { text: 'Example' }), example),
    converter ? h('p', { class: 'note', text: 'Or set either end to the converter’s rotation.' }) : null,
  );
  const ends = [0, 1].map((k) => {
    const summary = h('p', { class: 'interp-end-summary' });
    const use = h('button', { type: 'button', text: 'Use converter’s rotation', hidden: !converter });
    use.addEventListener('click', () => {
      const q = currentRotation();
      if (!q) return;
      if (k === 0) setEnds(q, state.q1, 'custom');
      else setEnds(state.q0, q, 'custom');
    });
    const box = h('div', { class: 'interp-end' }, h('h4', { text: k === 0 ? 'Start q₀ (t = 0)' : 'End q₁ (t = 1)' }), summary, use);
    return { box, summary, use };
  });

  // Playback and options.
  const playButton = h('button', { type: 'button', class: 'interp-play', text: 'Play' });
  const slider = h('input', { type: 'range', min: '0', max: '1', step: '0.001', value: String(state.t), 'aria-label': 't' });
  const tOut = h('output', { class: 'interp-t' });
  const speed = h(
    'select',
    { 'aria-label': 'Speed' },
    [0.25, 0.5, 1, 2].map((s) => h('option', { value: String(s), text: `${s}×`, selected: s === 1 })),
  );
  const arcName = uniqueId('interp-arc');
  const shorter = h('input', { type: 'radio', name: arcName, value: 'shorter', checked: true, 'aria-label': 'Shorter arc' });
  const longer = h('input', { type: 'radio', name: arcName, value: 'longer', 'aria-label': 'Longer arc' });
  const seqSelect = h(
    'select',
    { 'aria-label': 'Euler-lerp axis order' },
    SEQUENCES.map((s) => h('option', { value: s, text: `${s} (intrinsic)` })),
    SEQUENCES.map((s) => h('option', { value: s.toLowerCase(), text: `${s.toLowerCase()} (extrinsic)` })),
  );
  const arcNote = h('p', {
    class: 'note',
    hidden: true,
    text: 'Longer arc: the quaternion methods and rotvec-offset go the long way round; the other methods do not depend on the sign of q₁.',
  });
  const status = h('p', { class: 'interp-status', role: 'status' });

  // The viewports: one cell per method, then the sphere of nose paths.
  const cells = METHODS.map((m, i) => {
    const badge = h('span', { class: 'interp-badge', hidden: true });
    const view = h('div', { class: 'interp-view', role: 'img', 'aria-label': `The object turned by ${m.id} at the current t` }, badge);
    const note = h('p', { class: 'interp-note' });
    const cell = h('figure', { class: 'interp-cell' }, view, h('figcaption', {}, h('span', { class: 'interp-name' }, swatch(i), h('code', { text: m.id })), note));
    return { cell, view, badge, note };
  });
  const sphereView = h('div', { class: 'interp-view', role: 'img', 'aria-label': 'The path of the nose on the unit sphere for each method' });
  const sphereCell = h(
    'figure',
    { class: 'interp-cell interp-sphere' },
    sphereView,
    h(
      'figcaption',
      {},
      h('span', { class: 'interp-name', text: 'Nose path on the unit sphere' }),
      h('p', { class: 'interp-note', text: 'Where the nose [1, 0, 0] goes; dots every 0.1 in t. matrix-lerp’s path leaves the sphere.' }),
    ),
  );
  const views = h('div', { class: 'interp-views' }, cells.map((c) => c.cell), sphereCell);

  // Plots.
  const plotCanvas = (label) => h('canvas', { class: 'interp-plot', role: 'img', 'aria-label': label });
  const speedCanvas = plotCanvas('Angular speed over t');
  const detCanvas = plotCanvas('Matrix lerp: det and orthogonality error');
  const normCanvas = plotCanvas('Quaternion lerp: norm');
  const speedNote = h('p', { class: 'interp-plot-note' });
  const detNote = h('p', { class: 'interp-plot-note' });
  const normNote = h('p', { class: 'interp-plot-note' });
  const legend = h(
    'ul',
    { class: 'interp-legend', 'aria-label': 'Method colours' },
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
      h('label', {}, 'Speed ', speed),
      h('span', { class: 'radio-group' }, h('label', {}, shorter, ' Shorter arc'), h('label', {}, longer, ' Longer arc')),
      h('label', {}, 'Euler lerp sequence ', seqSelect),
    ),
    arcNote,
    status,
    views,
    legend,
    h(
      'div',
      { class: 'interp-plots' },
      plotBox('Angular speed (°/unit t)', speedCanvas, speedNote),
      plotBox('matrix-lerp: det R and ‖RᵀR − I‖', detCanvas, detNote),
      plotBox('quat-lerp: ‖q‖', normCanvas, normNote),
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
    status.textContent = `The 3D views need WebGL, which this browser did not provide (${errorText(e)}). The plots still work.`;
  }
  const speedPlot = linePlot(speedCanvas, { yLabel: '°/t' });
  const detPlot = linePlot(detCanvas);
  const normPlot = linePlot(normCanvas);
  const plots = [speedPlot, detPlot, normPlot];

  // The matrices at the current t. rl.interpolate has no longer-arc option,
  // so on the longer arc the nearest sample of the curve stands in.
  function matricesAt(t) {
    return METHODS.map((m, i) => {
      if (state.longerArc) return state.curves[i][Math.round(t * (SAMPLES - 1))];
      const r = rl.interpolate(m.id, state.q0, state.q1, t, state.seq);
      return i === MATRIX_LERP ? { ...r, ...rl.checkMatrix(r.matrix) } : r;
    });
  }

  function showBadges(now) {
    cells.forEach((c, i) => {
      const r = now[i];
      let text = '';
      // No-break spaces: in a narrow cell the badge wraps after the comma.
      if (!r.isRotation) text = `not a rotation, det\u00a0=\u00a0${fmt(r.determinant, 3)}`;
      else if (i === QUAT_LERP) text = `‖q‖ = ${fmt(r.norm, 4)}`;
      c.badge.textContent = text;
      c.badge.hidden = !text;
      c.badge.classList.toggle('bad', !r.isRotation);
    });
    const m = now[MATRIX_LERP];
    detNote.textContent = `At t = ${fmt(state.t, 3)}: det R = ${fmt(m.determinant, 4)}, ‖RᵀR − I‖ = ${fmt(m.orthogonalityError, 4)}. Solid: det R; dashed: ‖RᵀR − I‖. A rotation has det 1 (dotted) and error 0.`;
    normNote.textContent = `At t = ${fmt(state.t, 3)}: ‖q‖ = ${fmt(now[QUAT_LERP].norm, 4)}. Unit quaternions have ‖q‖ = 1 (dotted).`;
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
    const t = state.t;
    el.dataset.t = String(Math.round(t * 1e6) / 1e6);
    slider.value = String(t);
    tOut.textContent = fmt(t, 3);
    try {
      state.current = matricesAt(t);
    } catch (e) {
      status.textContent = errorText(e);
      return;
    }
    showBadges(state.current);
    if (gfx) gfx.setMarkers(state.current);
    for (const p of plots) p.setCursor(t);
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
      series: order.map((i) => ({ xs, ys: speeds[i], color: palette.methods[i], width: i === SLERP ? 4 : 1.5, dash: DASHED.includes(i) ? [6, 4] : [] })),
      yRange,
    });
    const slerp = state.curves[SLERP].map((s) => s.angularSpeed);
    const lo = Math.min(...slerp);
    const top = Math.max(...slerp);
    speedCanvas.dataset.slerpSpeedMin = String(lo);
    speedCanvas.dataset.slerpSpeedMax = String(top);
    const off = METHODS.map((m, i) => ({ id: m.id, peak: Math.max(...speeds[i]) })).filter((o) => o.peak > yRange[1]);
    speedNote.replaceChildren(
      h('strong', { text: 'slerp is flat: ' }),
      `constant at ${fmt(lo * RAD_TO_DEG, 2)}°/t (min ${fmt(lo * RAD_TO_DEG, 4)}, max ${fmt(top * RAD_TO_DEG, 4)}), the angle from q₀ to q₁ per unit t.`,
      off.length ? ` Off the scale: ${off.map((o) => `${o.id} (peak ${fmt(o.peak, 1)}°/t)`).join(', ')}.` : '',
      ' nlerp turns as quat-lerp does, and on the shorter arc rotvec-offset as slerp does: their curves coincide (dashed). For matrix-lerp: the speed of its nearest rotation.',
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
    const turn = fmt(aa.angle * RAD_TO_DEG, 2) === '0' ? 'no turn' : `${angle(aa.angle)} about (${aa.axis.map((x) => fmt(x, 3)).join(', ')})`;
    return [
      `Euler ${state.seq}: ${e.angles.map(angle).join(', ')}${e.gimbalLock ? ' (gimbal lock)' : ''}`,
      `axis-angle: ${turn}`,
      `q = (${[q.w, q.x, q.y, q.z].map((x) => fmt(x, 4)).join(', ')})`,
    ];
  }

  // Everything that depends on the ends, the sequence or the arc.
  function recompute() {
    try {
      state.curves = METHODS.map((m) =>
        rl.playground.interpolationCurve(m.id, state.q0, state.q1, { samples: SAMPLES, seq: state.seq, longerArc: state.longerArc, point: NOSE }),
      );
      [state.q0, state.q1].forEach((q, k) => ends[k].summary.replaceChildren(...describe(q).map((line) => h('span', { text: line }))));
      status.textContent = '';
    } catch (e) {
      status.textContent = errorText(e);
      return;
    }
    cells.forEach((c, i) => (c.note.textContent = METHODS[i].note(state.seq)));
    arcNote.hidden = !state.longerArc;
    if (gfx) gfx.setPaths(state.curves);
    showPlots();
    showT();
  }

  function setEnds(q0, q1, exampleId = 'custom') {
    state.q0 = q0;
    state.q1 = q1;
    example.value = exampleId;
    recompute();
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
    let t = state.t + (state.direction * state.speed * dt) / SWEEP_MS;
    if (t >= 1) [t, state.direction] = [1, -1];
    if (t <= 0) [t, state.direction] = [0, 1];
    state.t = t;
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
    playButton.textContent = on ? 'Pause' : 'Play';
    playButton.classList.toggle('playing', on);
    if (on) {
      if (state.t >= 1) state.direction = -1;
      if (state.t <= 0) state.direction = 1;
      loop();
    } else stopLoop();
  }
  function setT(t) {
    state.t = Math.min(1, Math.max(0, Number(t) || 0));
    showT();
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
    });
  seqSelect.addEventListener('change', () => {
    state.seq = seqSelect.value;
    recompute();
  });
  example.addEventListener('change', () => {
    const e = EXAMPLES.find((x) => x.id === example.value);
    if (e) setEnds(...e.ends(rl), e.id);
  });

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

  recompute();
  resizeCanvas();

  return {
    el,
    show(analysis) {
      state.shown = analysis || null;
      for (const e of ends) e.use.hidden = !currentRotation();
    },
    // For the console and the tests.
    setEnds,
    setExample(id) {
      const e = EXAMPLES.find((x) => x.id === id);
      if (e) setEnds(...e.ends(rl), e.id);
    },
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
