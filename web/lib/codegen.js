// "Copy as code": the current rotation as scipy, three.js, GLM and Eigen
// source. Every number is one the core computed (analyze()); this module only
// writes them in each library's conventions, which is where people go wrong:
//
//   library  quaternion order                      Euler angles
//   scipy    from_quat([x, y, z, w]), scalar last  'XYZ' intrinsic, 'xyz' extrinsic (as RotLab)
//   three    Quaternion(x, y, z, w)                Euler(ax, ay, az, 'XYZ'): angles by axis,
//                                                  not by position; intrinsic orders only
//   GLM      dquat(w, x, y, z), w first            dmat3 is column-major
//   Eigen    Quaterniond(w, x, y, z), w first      AngleAxisd products; `m <<` fills rows
//
// The snippets name their results so that a test can run them verbatim:
// scipy r (Euler) and r2 (quaternion); three q (quaternion) and q2 (Euler,
// when THREE.Euler has the order); GLM and Eigen q (quaternion), m (matrix)
// and qe (Euler angles as a product of axis rotations). The comments are in
// the page's language (a translator from lib/i18n.js); the code is the same.
import { combination, lockWarning, sameWay } from './gimballock.js';
import { registerZh, translator } from './i18n.js';

registerZh({
  "'{seq}' in upper case: intrinsic (the axes move with the object), as in RotLab; lower case '{lower}' is extrinsic":
    "'{seq}' 大写：内旋（坐标轴随物体转动），与 RotLab 相同；小写 '{lower}' 是外旋",
  "'{seq}' in lower case: extrinsic (fixed world axes), as in RotLab; upper case '{upper}' is intrinsic":
    "'{seq}' 小写：外旋（世界坐标轴固定），与 RotLab 相同；大写 '{upper}' 是内旋",
  'the same rotation from its quaternion: scipy puts the scalar last, [x, y, z, w]':
    '同一个旋转由它的四元数给出：scipy 把标量放在最后，[x, y, z, w]',
  'three.js quaternions are (x, y, z, w)': 'three.js 的四元数是 (x, y, z, w)',
  "THREE.Euler has no order '{seq}' (proper Euler angles: the first and last axes are the same); use the quaternion":
    "THREE.Euler 没有 '{seq}' 这个顺序（经典欧拉角：第一个轴和最后一个轴相同）；请用四元数",
  "THREE.Euler takes the angles about x, y, z (in that order, whatever the order string); order '{order}' is intrinsic, as in RotLab":
    "THREE.Euler 按 x、y、z 的次序接收绕各轴的角（不论顺序字符串是什么）；顺序 '{order}' 是内旋，与 RotLab 相同",
  "THREE.Euler's orders are intrinsic: extrinsic '{seq}' is order '{order}'; it takes the angles about x, y, z, in that order":
    "THREE.Euler 的顺序都是内旋：外旋 '{seq}' 就是顺序 '{order}'；它按 x、y、z 的次序接收绕各轴的角",
  "glm::dquat's constructor takes w first: (w, x, y, z)": 'glm::dquat 的构造函数 w 在前：(w, x, y, z)',
  'glm::dmat3 is column-major: each glm::dvec3 is a column of R': 'glm::dmat3 按列存储：每个 glm::dvec3 是 R 的一列',
  "Euler angles '{seq}' (intrinsic): the factors in the sequence's order": "欧拉角 '{seq}'（内旋）：各因子按顺序从左到右相乘",
  "Euler angles '{seq}' (extrinsic): the first rotation is the rightmost factor": "欧拉角 '{seq}'（外旋）：第一个旋转是最右边的因子",
  "Eigen::Quaterniond's constructor takes w first: (w, x, y, z); q.coeffs() is x, y, z, w":
    'Eigen::Quaterniond 的构造函数 w 在前：(w, x, y, z)；q.coeffs() 是 x, y, z, w',
  'the comma initializer fills the matrix row by row': '逗号初始化按行填充矩阵',
  'gimbal lock: the first and third axes lie along one line, pointing the same way, and only the sum of the first and third angles is determined;':
    '万向节死锁：第一个轴和第三个轴落在同一条直线上，方向相同，只有第一个角与第三个角的和是确定的；',
  'gimbal lock: the first and third axes lie along one line, pointing opposite ways, and only the difference of the first and third angles is determined;':
    '万向节死锁：第一个轴和第三个轴落在同一条直线上，方向相反，只有第一个角与第三个角的差是确定的；',
  'how it is split between them is not unique, and RotLab sets the third to 0 (the quaternion is unique up to sign)':
    '它在两个角之间怎样分配并不唯一，RotLab 把第三个角设为 0（四元数除符号外是唯一的）',
  'near gimbal lock: these angles are the only ones that give this rotation, but ill-conditioned:':
    '接近万向节死锁：只有这组角能给出这个旋转，但它们是病态的：',
  'a tiny change of the rotation moves the first and third angle a lot while {combination} hardly changes':
    '旋转稍有变化，第一个角和第三个角就会变化很大，而它们的{combination}几乎不变',
});

const RAD_TO_DEG = 180 / Math.PI;
const AXIS = { X: 0, Y: 1, Z: 2 };
const UNIT = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

export const LIBRARIES = ['scipy', 'three', 'glm', 'eigen'];

function finite(x) {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new Error(`codegen: ${x} is not a finite number`);
  return x;
}

// The shortest decimal that reads back as exactly x (at most 17 significant
// digits; JavaScript's own Number → string rule), never "-0".
export function exact(x) {
  finite(x);
  return x === 0 ? '0' : String(x);
}

// An angle in degrees. Converting radians to degrees rounds, and so does each
// library's conversion back (np.deg2rad, glm::radians, ...), so the last one
// or two digits of an exact print of the degrees carry nothing but that
// rounding (72.00000000000003 for the core's 72°). The shortest decimal within
// 4 machine epsilons (relative) of the value is as faithful — its rotation
// differs by under 1e-15 rad — and reads as the student typed it.
export function degreesText(radians) {
  const d = finite(radians) * RAD_TO_DEG;
  if (d === 0) return '0';
  const tol = 4 * Number.EPSILON * Math.abs(d);
  for (let p = 1; p < 17; p += 1) {
    const v = Number(d.toPrecision(p));
    if (Math.abs(v - d) <= tol) return exact(v);
  }
  return exact(d);
}

// C++ needs a floating literal where a template deduces the type
// (glm::radians(72) does not compile): 72 → 72.0.
const cpp = (s) => (/^-?\d+$/.test(s) ? `${s}.0` : s);

const isIntrinsic = (seq) => seq === seq.toUpperCase();
const isProper = (seq) => seq[0].toUpperCase() === seq[2].toUpperCase();

// The factors of the rotation from left to right, as [axis letter, angle]:
// intrinsic 'ZYX' [a, b, c] is Rz(a) Ry(b) Rx(c); extrinsic 'zyx' [a, b, c]
// is Rx(c) Ry(b) Rz(a) (the first rotation is the rightmost factor).
function factors(seq, angles) {
  const f = [...seq.toUpperCase()].map((axis, i) => [axis, angles[i]]);
  return isIntrinsic(seq) ? f : f.reverse();
}

function checkAnalysis(analysis, seq) {
  const { quat, matrix, euler } = analysis || {};
  if (!quat || !matrix || !euler) throw new Error('codegen: snippets need an analyze() result');
  if (euler.seq !== seq)
    throw new Error(`codegen: the analysis has Euler angles for '${euler.seq}', not '${seq}': analyze with {seq: '${seq}'}`);
  [quat.w, quat.x, quat.y, quat.z, ...matrix.flat(), ...euler.angles].forEach(finite);
}

// Contract v1.2 (lib/gimballock.js): at exact lock the split is not unique,
// beside it (inside the band) unique but ill-conditioned.
function lockNote(analysis, comment, t) {
  const w = lockWarning(analysis);
  if (!w) return [];
  const combo = combination(w, t);
  const lines = w.params.exact
    ? [
        sameWay(w)
          ? t(
              'gimbal lock: the first and third axes lie along one line, pointing the same way, and only the sum of the first and third angles is determined;',
            )
          : t(
              'gimbal lock: the first and third axes lie along one line, pointing opposite ways, and only the difference of the first and third angles is determined;',
            ),
        t('how it is split between them is not unique, and RotLab sets the third to 0 (the quaternion is unique up to sign)'),
      ]
    : [
        t('near gimbal lock: these angles are the only ones that give this rotation, but ill-conditioned:'),
        t('a tiny change of the rotation moves the first and third angle a lot while {combination} hardly changes', { combination: combo }),
      ];
  return lines.map((line) => `${comment} ${line}`);
}

function scipy(analysis, seq, degrees, t) {
  const { quat: q, euler } = analysis;
  const angles = euler.angles.map(degrees ? degreesText : exact).join(', ');
  return [
    'from scipy.spatial.transform import Rotation as R',
    '',
    isIntrinsic(seq)
      ? `# ${t("'{seq}' in upper case: intrinsic (the axes move with the object), as in RotLab; lower case '{lower}' is extrinsic", { seq, lower: seq.toLowerCase() })}`
      : `# ${t("'{seq}' in lower case: extrinsic (fixed world axes), as in RotLab; upper case '{upper}' is intrinsic", { seq, upper: seq.toUpperCase() })}`,
    ...lockNote(analysis, '#', t),
    `r = R.from_euler('${seq}', [${angles}]${degrees ? ', degrees=True' : ''})`,
    `# ${t('the same rotation from its quaternion: scipy puts the scalar last, [x, y, z, w]')}`,
    `r2 = R.from_quat([${[q.x, q.y, q.z, q.w].map(exact).join(', ')}])`,
  ].join('\n');
}

// THREE.Euler's orders are intrinsic Tait-Bryan sequences. An extrinsic
// sequence is the intrinsic one of its axes reversed; proper Euler angles
// (ZXZ, ...) have no THREE.Euler order.
function three(analysis, seq, degrees, t) {
  const { quat: q, euler } = analysis;
  const lines = [
    'import * as THREE from "three";',
    '',
    `// ${t('three.js quaternions are (x, y, z, w)')}`,
    `const q = new THREE.Quaternion(${[q.x, q.y, q.z, q.w].map(exact).join(', ')});`,
  ];
  if (isProper(seq)) {
    lines.push(
      `// ${t("THREE.Euler has no order '{seq}' (proper Euler angles: the first and last axes are the same); use the quaternion", { seq })}`,
    );
    return lines.join('\n');
  }
  const f = factors(seq, euler.angles);
  const order = f.map(([axis]) => axis).join('');
  const byAxis = [0, 0, 0];
  for (const [axis, a] of f) byAxis[AXIS[axis]] = a;
  const angle = (a) => (degrees ? `THREE.MathUtils.degToRad(${degreesText(a)})` : exact(a));
  lines.push(
    isIntrinsic(seq)
      ? `// ${t("THREE.Euler takes the angles about x, y, z (in that order, whatever the order string); order '{order}' is intrinsic, as in RotLab", { order })}`
      : `// ${t("THREE.Euler's orders are intrinsic: extrinsic '{seq}' is order '{order}'; it takes the angles about x, y, z, in that order", { seq, order })}`,
    ...lockNote(analysis, '//', t),
    `const e = new THREE.Euler(${byAxis.map(angle).join(', ')}, '${order}');`,
    'const q2 = new THREE.Quaternion().setFromEuler(e);',
  );
  return lines.join('\n');
}

function eulerNote(seq, t) {
  return isIntrinsic(seq)
    ? t("Euler angles '{seq}' (intrinsic): the factors in the sequence's order", { seq })
    : t("Euler angles '{seq}' (extrinsic): the first rotation is the rightmost factor", { seq });
}

function glm(analysis, seq, degrees, t) {
  const { quat: q, matrix: m, euler } = analysis;
  const col = (j) => `glm::dvec3(${[0, 1, 2].map((i) => cpp(exact(m[i][j]))).join(', ')})`;
  const angle = (a) => (degrees ? `glm::radians(${cpp(degreesText(a))})` : cpp(exact(a)));
  const axis = (a) => `glm::dvec3(${UNIT[a].join(', ')})`;
  const product = factors(seq, euler.angles).map(([a, x]) => `glm::angleAxis(${angle(x)}, ${axis(a)})`);
  return [
    '#include <glm/glm.hpp>',
    '#include <glm/gtc/quaternion.hpp>',
    '',
    `// ${t("glm::dquat's constructor takes w first: (w, x, y, z)")}`,
    `glm::dquat q(${[q.w, q.x, q.y, q.z].map((x) => cpp(exact(x))).join(', ')});`,
    `// ${t('glm::dmat3 is column-major: each glm::dvec3 is a column of R')}`,
    `glm::dmat3 m(${col(0)},`,
    `             ${col(1)},`,
    `             ${col(2)});`,
    `// ${eulerNote(seq, t)}`,
    ...lockNote(analysis, '//', t),
    `glm::dquat qe = ${product.join('\n              * ')};`,
  ].join('\n');
}

function eigen(analysis, seq, degrees, t) {
  const { quat: q, matrix: m, euler } = analysis;
  const row = (i) => m[i].map((x) => cpp(exact(x))).join(', ');
  const angle = (a) => (degrees ? `${cpp(degreesText(a))} * EIGEN_PI / 180` : cpp(exact(a)));
  const product = factors(seq, euler.angles).map(([a, x]) => `Eigen::AngleAxisd(${angle(x)}, Eigen::Vector3d::Unit${a}())`);
  return [
    '#include <Eigen/Geometry>',
    '',
    `// ${t("Eigen::Quaterniond's constructor takes w first: (w, x, y, z); q.coeffs() is x, y, z, w")}`,
    `Eigen::Quaterniond q(${[q.w, q.x, q.y, q.z].map((x) => cpp(exact(x))).join(', ')});`,
    `// ${t('the comma initializer fills the matrix row by row')}`,
    'Eigen::Matrix3d m;',
    `m << ${row(0)},`,
    `     ${row(1)},`,
    `     ${row(2)};`,
    `// ${eulerNote(seq, t)}`,
    ...lockNote(analysis, '//', t),
    `Eigen::Quaterniond qe(${product.join('\n                    * ')});`,
  ].join('\n');
}

// {scipy, three, glm, eigen} for the rotation of `analysis` (an analyze()
// result whose Euler angles are for `seq`), angles in degrees or radians,
// comments in the language of t (English without).
export function snippets(analysis, { seq = analysis && analysis.euler && analysis.euler.seq, degrees = true, t = translator('en') } = {}) {
  checkAnalysis(analysis, seq);
  return {
    scipy: scipy(analysis, seq, degrees, t),
    three: three(analysis, seq, degrees, t),
    glm: glm(analysis, seq, degrees, t),
    eigen: eigen(analysis, seq, degrees, t),
  };
}
