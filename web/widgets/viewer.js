// The 3D view: the airplane turned by the converter's rotation, its body axes
// moving with it, the world axes fixed, and the rotation as an axis arrow with
// an arc for the angle. The orientation is the core's matrix as it is; the
// arrow and the arc are turned by matrices the core computes.
import * as THREE from 'three';
import { h } from '../lib/dom.js';
import { formatNumber as fmt, RAD_TO_DEG } from '../kit/format.js';
import { registerZh, translator } from '../lib/i18n.js';
import { airplane, airplaneMaterials, arrow, axes, createStage, label, setOrientation, turning } from '../kit/stage.js';

const ARC_RADIUS = 0.5;
const ARC_HEIGHT = 0.9; // along the axis, clear of the airplane
const ARC_TUBE = 0.018;

// Below this angle the axis is a placeholder (the core's AXIS_UNDEFINED).
const hasAxis = (a) => a.axisAngle.angle > 1e-7 && !a.warnings.some((w) => w.code === 'AXIS_UNDEFINED');

registerZh({
  'Thin lines: the world axes x, y, z. Arrows on the airplane: its body axes x′, y′, z′, which turn with it.':
    '细线：世界坐标系的 x、y、z 轴。飞机上的箭头：它的机体坐标轴 x′、y′、z′，随飞机一起转动。',
  'The rotation in 3D: an airplane, its body axes, the world axes and the rotation axis':
    '三维中的旋转：飞机、它的机体坐标轴、世界坐标轴和旋转轴',
  'axis ({axis}), angle {deg}° ({rad} rad)': '旋转轴 ({axis})，转角 {deg}°（{rad} rad）',
  'angle 0°: no rotation, so no axis': '转角 0°：没有旋转，也就没有旋转轴',
  'Reset view (3D view)': '重置视角（三维视图）',
});

// The rotation axis, built along +z and turned by the core onto the axis,
// with the arc of the angle around it: {group, drawArc(angle)}.
function rotationAxis(rl, axisMaterial, backMaterial) {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;
  group.add(
    arrow(rl, [0, 0, 1], { length: 1.6, radius: 0.02, head: 0.16, headRadius: 0.055, material: axisMaterial }),
    arrow(rl, [0, 0, -1], { length: 1.3, radius: 0.009, head: 0, material: backMaterial }),
  );
  const arc = new THREE.Mesh(new THREE.BufferGeometry(), axisMaterial);
  const arcHead = new THREE.Mesh(new THREE.ConeGeometry(0.05, 0.13, 16), axisMaterial);
  arcHead.matrixAutoUpdate = false;
  const angleTag = label('', 'angle');
  group.add(arc, arcHead, angleTag);

  // The arc from 0 to the angle in the plane z = ARC_HEIGHT, counter-clockwise
  // seen from the arrow's tip (right-hand rule); its head is placed and turned
  // along the arc's end by the core's rodrigues.
  function drawArc(angle) {
    arc.geometry.dispose();
    arc.geometry = new THREE.TorusGeometry(ARC_RADIUS, ARC_TUBE, 8, Math.max(8, Math.ceil(angle * 24)), angle).translate(0, 0, ARC_HEIGHT);
    const end = rl.rodrigues([0, 0, 1], angle, [ARC_RADIUS, 0, 0]);
    const along = rl.rodrigues([0, 0, 1], angle, [0, 1, 0]);
    arcHead.matrix.copy(turning(rl, [0, 1, 0], along)).setPosition(end[0], end[1], ARC_HEIGHT);
    arcHead.matrixWorldNeedsUpdate = true;
    const mid = rl.rodrigues([0, 0, 1], angle / 2, [ARC_RADIUS + 0.17, 0, 0]);
    angleTag.position.set(mid[0], mid[1], ARC_HEIGHT);
    angleTag.element.textContent = `${fmt(angle * RAD_TO_DEG, 1)}°`;
  }
  return { group, drawArc };
}

export function mountViewer(root, rl, opts = {}) {
  const t = translator(opts.lang);
  const caption = h('p', { class: 'viewer-caption', 'aria-live': 'polite' });
  const legend = h('p', {
    class: 'viewer-legend',
    text: t('Thin lines: the world axes x, y, z. Arrows on the airplane: its body axes x′, y′, z′, which turn with it.'),
  });
  const el = h('div', { class: 'widget viewer' });
  root.append(el);

  const basic = () => new THREE.MeshBasicMaterial({ color: 0x888888 });
  const worldMaterials = { x: basic(), y: basic(), z: basic() };
  const bodyMaterials = { x: basic(), y: basic(), z: basic() };
  const airplaneColors = airplaneMaterials();
  const axisMaterial = new THREE.MeshBasicMaterial({ color: 0x888888 });
  const backMaterial = new THREE.MeshBasicMaterial({ color: 0x888888, transparent: true, opacity: 0.35 });

  const stage = createStage(el, {
    ariaLabel: t('The rotation in 3D: an airplane, its body axes, the world axes and the rotation axis'),
    resetLabel: t('Reset view (3D view)'),
    t,
    colors: ['rot-axis'],
    onTheme(c) {
      for (const k of ['x', 'y', 'z']) {
        worldMaterials[k].color.set(c[k]);
        bodyMaterials[k].color.set(c[k]);
      }
      axisMaterial.color.set(c['rot-axis']);
      backMaterial.color.set(c['rot-axis']);
    },
  });
  el.append(caption, legend);

  stage.scene.add(axes(rl, worldMaterials, { length: 1.5, radius: 0.006, head: 0.08, headRadius: 0.025, className: 'world' }));

  // The object and its body axes share one orientation: the core's matrix.
  const body = new THREE.Group();
  body.add(airplane(airplaneColors), axes(rl, bodyMaterials, { length: 1.0, radius: 0.016, names: ['x′', 'y′', 'z′'], className: 'body' }));
  stage.scene.add(body);

  const rotation = rotationAxis(rl, axisMaterial, backMaterial);
  const axisGroup = rotation.group;
  stage.scene.add(axisGroup);

  function show(a) {
    if (!a) return;
    setOrientation(body, a.matrix);
    const { axis, angle } = a.axisAngle;
    const defined = hasAxis(a);
    axisGroup.visible = defined;
    if (defined) {
      axisGroup.matrix.copy(turning(rl, [0, 0, 1], axis));
      axisGroup.matrixWorldNeedsUpdate = true;
      rotation.drawArc(angle);
      caption.textContent = t('axis ({axis}), angle {deg}° ({rad} rad)', {
        axis: axis.map((x) => fmt(x, 3)).join(', '),
        deg: fmt(angle * RAD_TO_DEG, 2),
        rad: fmt(angle, 4),
      });
    } else {
      caption.textContent = t('angle 0°: no rotation, so no axis');
    }
    stage.render();
  }

  // Alone (embed.html, <rotlab-widget>), the converter's preset, the
  // lecture's example intrinsic ZYX (72°, 45°, 60°); a host's show() replaces it.
  axisGroup.visible = false;
  if (!opts.converter)
    show(rl.analyze({ euler: { seq: 'ZYX', angles: [72, 45, 60].map((d) => rl.parseAngle(String(d), 'deg')) } }, { seq: 'ZYX' }));
  stage.start();
  return {
    el,
    show,
    destroy() {
      stage.destroy();
      el.remove();
    },
  };
}
