// The 3D stage of the widgets that draw 3D (only they load this module, and
// three.js with it): a stage (renderer, camera, orbit controls, labels) that
// draws on demand, and the parts every view shows (the airplane, axes,
// arrows). three.js only draws here: every rotation
// is a row-major matrix from the core, put into an object's matrix as it is,
// and every part that must point somewhere is turned by a matrix the core
// computed (rl.rotationBetween, then rl.matrixFromQuat).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { h } from '../lib/dom.js';
import { registerZh, translator } from '../lib/i18n.js';

registerZh({
  'Reset view': '重置视角',
  'This view needs WebGL, which this browser does not provide.': '这个视图需要 WebGL，但此浏览器不支持。',
});

// Our Mat3 is row-major, and so are the arguments of Matrix4.set.
function matrix4FromRows(m) {
  return new THREE.Matrix4().set(m[0][0], m[0][1], m[0][2], 0, m[1][0], m[1][1], m[1][2], 0, m[2][0], m[2][1], m[2][2], 0, 0, 0, 0, 1);
}

// Gives an object a fixed orientation (a Mat3 from the core). Its position and
// scale, if any, are kept in a parent.
export function setOrientation(object, m) {
  object.matrixAutoUpdate = false;
  object.matrix.copy(matrix4FromRows(m));
  object.matrixWorldNeedsUpdate = true;
}

// The minimal rotation taking direction `from` to direction `to`, from the core.
export function turning(rl, from, to) {
  return matrix4FromRows(rl.matrixFromQuat(rl.rotationBetween(from, to)));
}

const UP = [0, 1, 0]; // the direction three.js builds cylinders and cones along

// An arrow from the origin along `dir` (cylinder shaft and cone head).
// With head 0, a plain rod.
export function arrow(rl, dir, { length = 1, radius = 0.012, head = 0.12, headRadius = 0.04, material }) {
  const group = new THREE.Group();
  const shaft = new THREE.CylinderGeometry(radius, radius, length - head, 12).translate(0, (length - head) / 2, 0);
  group.add(new THREE.Mesh(shaft, material));
  if (head > 0) group.add(new THREE.Mesh(new THREE.ConeGeometry(headRadius, head, 16).translate(0, length - head / 2, 0), material));
  group.matrixAutoUpdate = false;
  group.matrix.copy(turning(rl, UP, dir));
  return group;
}

// A text label at a point of the scene, styled by CSS (class label3d).
export function label(text, className = '') {
  const el = h('span', { class: `label3d ${className}`.trim(), text });
  return new CSS2DObject(el);
}

const AXES = [
  ['x', [1, 0, 0]],
  ['y', [0, 1, 0]],
  ['z', [0, 0, 1]],
];

// Three coloured axes x red, y green, z blue, labelled. `materials` maps
// x, y, z to materials (shared with the caller, which recolours them).
export function axes(
  rl,
  materials,
  { length = 1, radius = 0.01, head = 0.1, headRadius = 0.032, names = ['x', 'y', 'z'], className = '' } = {},
) {
  const group = new THREE.Group();
  AXES.forEach(([c, dir], i) => {
    group.add(arrow(rl, dir, { length, radius, head, headRadius, material: materials[c] }));
    const tag = label(names[i], `axis-${c} ${className}`.trim());
    tag.position.set(...dir.map((d) => d * (length + 0.12)));
    group.add(tag);
  });
  return group;
}

// The object a rotation turns, the one airplane of the page: nose along +x
// (its tip at noseTip on the x axis: the point the interpolation traces),
// wings along y (the left one, +y, in materials.leftWing when given), a fin
// up along +z, so that every orientation reads at a glance. materials: body,
// nose, wing, fin, and optional leftWing, tail (the tailplane; else wing)
// and edges (a line material: the edges are drawn too, so that a matrix
// that flattens the airplane, as matrix lerp does, still shows it).
export function airplane(materials, { noseTip = 0.8 } = {}) {
  const group = new THREE.Group();
  const k = noseTip / 0.8; // the parts below are sized for a tip at 0.8
  const m = { leftWing: materials.wing, tail: materials.wing, ...materials };
  for (const [geometry, material] of [
    [box(1.0, 0.16, 0.16, 0, 0, 0), m.body],
    [noseCone(), m.nose],
    [box(0.34, 0.65, 0.035, 0.06, 0.325, 0), m.leftWing],
    [box(0.34, 0.65, 0.035, 0.06, -0.325, 0), m.wing],
    [box(0.16, 0.5, 0.03, -0.42, 0, 0), m.tail],
    [box(0.22, 0.03, 0.34, -0.4, 0, 0.24), m.fin],
  ]) {
    geometry.scale(k, k, k);
    const parts = [new THREE.Mesh(geometry, material)];
    if (m.edges) parts.push(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30), m.edges)); // not the cone's facets
    for (const part of parts) part.frustumCulled = false; // a flattening matrix confuses the culling
    group.add(...parts);
  }
  return group;
}

const box = (sx, sy, sz, x, y, z) => new THREE.BoxGeometry(sx, sy, sz).translate(x, y, z);

// The nose cone, from x = 0.5 to its tip at x = 0.8. three.js builds a cone
// along y; renaming the axes (x ← y, y ← −x, z ← z) points it along x: a
// fixed relabelling of coordinates, no angle computed.
const Y_TO_X = new THREE.Matrix4().set(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
const noseCone = () => new THREE.ConeGeometry(0.09, 0.3, 20).translate(0, 0.15, 0).applyMatrix4(Y_TO_X).translate(0.5, 0, 0);

// The airplane's colours: distinct from each other and from the axis colours.
export function airplaneMaterials() {
  const m = (color) => new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05 });
  return { body: m(0xc7ccd4), nose: m(0x4b5563), wing: m(0xf0a030), fin: m(0x8b5cf6) };
}

// The page's colours for one element (custom properties inherit, so a widget's
// stylesheet may add its own).
export function cssColors(el, names) {
  const style = getComputedStyle(el);
  return Object.fromEntries(names.map((n) => [n, style.getPropertyValue(`--${n}`).trim() || '#888888']));
}

// Calls onChange when the page switches between light and dark.
function watchTheme(onChange) {
  const media = matchMedia('(prefers-color-scheme: dark)');
  const observer = new MutationObserver(onChange);
  observer.observe(document.documentElement, { attributes: true, attributeFilter: ['data-theme'] });
  media.addEventListener('change', onChange);
  return () => {
    observer.disconnect();
    media.removeEventListener('change', onChange);
  };
}

function disposeTree(root) {
  const done = new Set();
  root.traverse((o) => {
    for (const thing of [o.geometry, ...(Array.isArray(o.material) ? o.material : [o.material])])
      if (thing && !done.has(thing)) {
        done.add(thing);
        thing.dispose();
      }
  });
}

// A 3D stage inside `parent`: z-up world, orbit by dragging, labels, and a
// "Reset view" button. It draws only when asked (render()) or when the view
// moves, and not at all while off screen. onTheme(colors) runs at start and
// whenever the theme changes, with the page's colours and the custom
// properties named in `colors`. t: the widget's translator (lib/i18n.js).
// resetLabel: the button's accessible name, translated, which says whose view
// it resets ("Reset view (gimbal)"): a page may hold several stages, and each
// control's name must be its own.
export function createStage(
  parent,
  { ariaLabel, resetLabel, colors: names = [], cameraAt = [4.1, 2.8, 3.1], onTheme = () => {}, t = translator('en') },
) {
  const canvas = h('canvas', { role: 'img', 'aria-label': ariaLabel });
  const reset = h('button', { type: 'button', class: 'stage-reset', text: t('Reset view'), 'aria-label': resetLabel || null });
  const el = h('div', { class: 'stage3d' }, canvas, reset);
  parent.append(el);
  const scene = new THREE.Scene();
  const renderer = webGL(canvas);
  if (!renderer) {
    // Without WebGL the widget keeps its text; the stage says why it is empty.
    el.replaceChildren(h('p', { class: 'stage-fallback', text: t('This view needs WebGL, which this browser does not provide.') }));
    return { el, scene, render() {}, start() {}, destroy: () => el.remove() };
  }
  const labels = new CSS2DRenderer();
  labels.domElement.classList.add('stage-labels');
  el.append(labels.domElement);
  const { camera, controls } = orbitCamera(canvas, cameraAt);
  addLights(scene);
  const frames = frameLoop(el, { renderer, labels, scene, camera });
  const applyTheme = () => {
    const colors = cssColors(el, ['panel', 'ink', 'muted', 'line', 'x', 'y', 'z', ...names]);
    renderer.setClearColor(colors.panel);
    onTheme(colors);
    frames.render();
  };
  const unwatchTheme = watchTheme(applyTheme);
  controls.addEventListener('change', frames.render);
  const onReset = () => controls.reset();
  reset.addEventListener('click', onReset);
  return {
    el,
    scene,
    render: frames.render,
    // Call once the scene is built: the first colours and the first frame.
    start: applyTheme,
    destroy() {
      frames.stop();
      unwatchTheme();
      reset.removeEventListener('click', onReset);
      controls.removeEventListener('change', frames.render);
      controls.dispose();
      disposeTree(scene);
      renderer.dispose();
      // Free the WebGL context now rather than when the browser runs out of them.
      const lose = renderer.getContext().getExtension('WEBGL_lose_context');
      if (lose) lose.loseContext();
      el.remove();
    },
  };
}

// A WebGL renderer on the canvas, or null where the browser has no WebGL.
function webGL(canvas) {
  try {
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    return renderer;
  } catch {
    return null;
  }
}

// A z-up camera at cameraAt looking at the origin, turned by dragging (no
// pan, no zoom: the wheel scrolls the page).
function orbitCamera(canvas, cameraAt) {
  const camera = new THREE.PerspectiveCamera(34, 1.5, 0.1, 100);
  camera.up.set(0, 0, 1); // before the controls read it
  camera.position.set(...cameraAt);
  const controls = new OrbitControls(camera, canvas);
  controls.enablePan = false;
  controls.enableZoom = false;
  controls.target.set(0, 0, 0);
  controls.update();
  controls.saveState();
  return { camera, controls };
}

function addLights(scene) {
  const sky = new THREE.HemisphereLight(0xffffff, 0x667080, 1.6);
  sky.position.set(0, 0, 1);
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 1.5, 5);
  scene.add(sky, sun);
}

// Drawing on demand: render() asks for a frame, drawn at the next animation
// frame while the stage is on screen (or when it comes back). The stage's
// size is the stylesheet's (.stage3d); the canvas follows it, out of the
// layout, so resizing it does not resize the stage.
function frameLoop(el, { renderer, labels, scene, camera }) {
  let visible = true;
  let dirty = true;
  let frame = 0;
  let size = [0, 0];
  const draw = () => {
    frame = 0;
    if (!visible) return;
    dirty = false;
    renderer.render(scene, camera);
    labels.render(scene, camera);
  };
  const render = () => {
    dirty = true;
    if (!frame && visible) frame = requestAnimationFrame(draw);
  };
  const resizer = new ResizeObserver(() => {
    const [width, height] = [el.clientWidth, el.clientHeight];
    if (!width || !height || (width === size[0] && height === size[1])) return;
    size = [width, height];
    renderer.setSize(width, height);
    labels.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    render();
  });
  resizer.observe(el);
  const watcher = new IntersectionObserver((entries) => {
    visible = entries[entries.length - 1].isIntersecting;
    if (visible && dirty) render();
  });
  watcher.observe(el);
  const stop = () => {
    if (frame) cancelAnimationFrame(frame);
    resizer.disconnect();
    watcher.disconnect();
  };
  return { render, stop };
}
