'use strict';
// The cases of bench/single.cjs: for each function, K varied inputs in each
// library's own types (made before timing, as a user's data already is), one
// call that returns a new result object, and a reader of that result in
// RotLab's layout for the agreement check.
//
// Conventions made equal: RotLab's intrinsic 'ZYX' with angles [a, b, c] is
// Rz(a) Ry(b) Rx(c); three.js's Euler(x, y, z, 'ZYX') is the same rotation
// with x = c, y = b, z = a; gl-matrix's quat.fromEuler(out, x, y, z, 'zyx')
// takes the same x, y, z in degrees. three.js and gl-matrix keep
// quaternions as x, y, z, w; gl-matrix matrices are column-major; its
// arrays are made Float64Array (glMatrix.setMatrixArrayType), as a
// double-precision user would.

const SEQ = 'ZYX';
const DEG = 180 / Math.PI;

function rng(seed) {
  let s = seed >>> 0;
  const u32 = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (t ^ (t >>> 14)) >>> 0;
  };
  const uniform = () => ((u32() >>> 5) * 67108864 + (u32() >>> 6)) / 9007199254740992;
  const gauss = () => Math.sqrt(-2 * Math.log(1 - uniform())) * Math.cos(2 * Math.PI * uniform());
  return { uniform, gauss };
}

const maxDiff = (a, b) => a.reduce((m, x, k) => Math.max(m, Math.abs(x - b[k])), 0);
// q and -q are the same rotation.
const quatDiff = (a, b) =>
  Math.min(
    maxDiff(a, b),
    maxDiff(
      a,
      b.map((x) => -x),
    ),
  );

// RotLab's layouts: quaternion [w, x, y, z], matrix row-major 9, vector 3.
const rq = (q) => [q.w, q.x, q.y, q.z];
const tq = (q) => [q.w, q.x, q.y, q.z]; // THREE.Quaternion has the same names
const gq = (q) => [q[3], q[0], q[1], q[2]];
const t4 = (m) => {
  const e = m.elements; // column-major 4 x 4
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
};
const g3 = (m) => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];

function data(rl, THREE, glm, K) {
  const r = rng(20240611);
  const unitQuat = () => {
    const a = [r.gauss(), r.gauss(), r.gauss(), r.gauss()];
    const s = Math.hypot(...a);
    return a.map((x) => x / s);
  };
  const quats = (qs) => ({
    rl: qs.map(([w, x, y, z]) => ({ w, x, y, z })),
    three: qs.map(([w, x, y, z]) => new THREE.Quaternion(x, y, z, w)),
    gl: qs.map(([w, x, y, z]) => Float64Array.of(x, y, z, w)),
  });
  const seq = (f) => Array.from({ length: K }, f);
  const Q = quats(seq(unitQuat)),
    P = quats(seq(unitQuat));
  const T = seq(() => r.uniform());
  const E = seq(() => [0, 0, 0].map(() => (2 * r.uniform() - 1) * Math.PI));
  const rows = Q.rl.map((q) => rl.matrixFromQuat(q));
  const M = {
    rl: rows,
    three: rows.map((m) => new THREE.Matrix4().set(...m[0], 0, ...m[1], 0, ...m[2], 0, 0, 0, 0, 1)),
    gl: rows.map((m) => Float64Array.from([0, 1, 2, 3, 4, 5, 6, 7, 8], (k) => m[k % 3][Math.floor(k / 3)])),
  };
  const vecs = (vs) => ({ rl: vs, three: vs.map((v) => new THREE.Vector3(...v)), gl: vs.map((v) => Float64Array.from(v)) });
  const V = vecs(seq(() => [r.gauss(), r.gauss(), r.gauss()]));
  const A = vecs(seq(() => unitQuat().slice(1)).map((v) => v.map((x) => x / Math.hypot(...v))));
  const angle = seq(() => (2 * r.uniform() - 1) * Math.PI);
  return { Q, P, T, E, M, V, A, angle };
}

// {key, label, rotlab, peers, compare, note} with rotlab and each peer
// {name, f(j) -> new result, ref(result) -> RotLab's layout, checksum(result) -> number}.
function conversions(rl, THREE, glm, d) {
  const { Q, E, M, A, angle } = d;
  const impl = (name, f, ref, checksum) => ({ name, f, ref, checksum });
  return [
    {
      key: 'quatFromEuler',
      label: `quatFromEuler ('${SEQ}')`,
      compare: quatDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.quatFromEuler(SEQ, E[j]),
        rq,
        (q) => q.w,
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Quaternion().setFromEuler(new THREE.Euler(E[j][2], E[j][1], E[j][0], 'ZYX')),
          tq,
          (q) => q.w,
        ),
        impl(
          'gl-matrix',
          (j) => glm.quat.fromEuler(glm.quat.create(), E[j][2] * DEG, E[j][1] * DEG, E[j][0] * DEG, 'zyx'),
          gq,
          (q) => q[3],
        ),
      ],
    },
    {
      key: 'matrixFromQuat',
      label: 'matrixFromQuat',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.matrixFromQuat(Q.rl[j]),
        (m) => m.flat(),
        (m) => m[0][0],
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Matrix4().makeRotationFromQuaternion(Q.three[j]),
          t4,
          (m) => m.elements[0],
        ),
        impl(
          'gl-matrix',
          (j) => glm.mat3.fromQuat(glm.mat3.create(), Q.gl[j]),
          g3,
          (m) => m[0],
        ),
      ],
    },
    {
      key: 'quatFromMatrix',
      label: 'quatFromMatrix',
      compare: quatDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.quatFromMatrix(M.rl[j]),
        rq,
        (q) => q.w,
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Quaternion().setFromRotationMatrix(M.three[j]),
          tq,
          (q) => q.w,
        ),
        impl(
          'gl-matrix',
          (j) => glm.quat.fromMat3(glm.quat.create(), M.gl[j]),
          gq,
          (q) => q[3],
        ),
      ],
    },
    {
      key: 'eulerFromMatrix',
      label: `eulerFromMatrix ('${SEQ}')`,
      note: 'gl-matrix has no matrix → Euler angles',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.eulerFromMatrix(M.rl[j], SEQ),
        (e) => e.angles,
        (e) => e.angles[0],
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Euler().setFromRotationMatrix(M.three[j], 'ZYX'),
          (e) => [e.z, e.y, e.x],
          (e) => e.z,
        ),
      ],
    },
    {
      key: 'eulerFromQuat',
      label: `eulerFromQuat ('${SEQ}')`,
      note: 'gl-matrix has no quaternion → Euler angles',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.eulerFromQuat(Q.rl[j], SEQ),
        (e) => e.angles,
        (e) => e.angles[0],
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Euler().setFromQuaternion(Q.three[j], 'ZYX'),
          (e) => [e.z, e.y, e.x],
          (e) => e.z,
        ),
      ],
    },
    {
      key: 'axisAngleFromQuat',
      label: 'axisAngleFromQuat',
      note: 'three.js has none: plain JS on THREE.Quaternion (2 atan2(|v|, |w|), v / |v|)',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.axisAngleFromQuat(Q.rl[j]),
        (r) => [...r.axis, r.angle],
        (r) => r.angle,
      ),
      peers: [
        impl(
          'gl-matrix',
          (j) => {
            const axis = glm.vec3.create();
            return { axis, angle: glm.quat.getAxisAngle(axis, Q.gl[j]) };
          },
          shortAxisAngle,
          (r) => r.angle,
        ),
        impl(
          'plain JS',
          (j) => axisAngleFromQuat(Q.three[j]),
          (r) => [...r.axis, r.angle],
          (r) => r.angle,
        ),
      ],
    },
    {
      key: 'quatFromAxisAngle',
      label: 'quatFromAxisAngle',
      compare: quatDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.quatFromAxisAngle(A.rl[j], angle[j]),
        rq,
        (q) => q.w,
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Quaternion().setFromAxisAngle(A.three[j], angle[j]),
          tq,
          (q) => q.w,
        ),
        impl(
          'gl-matrix',
          (j) => glm.quat.setAxisAngle(glm.quat.create(), A.gl[j], angle[j]),
          gq,
          (q) => q[3],
        ),
      ],
    },
  ];
}

// gl-matrix's angle is 2 acos(w), in [0, 2 pi]: the same rotation as
// (-axis, 2 pi - angle), RotLab's range [0, pi].
function shortAxisAngle(r) {
  const a = Array.from(r.axis);
  return r.angle > Math.PI ? [...a.map((x) => -x), 2 * Math.PI - r.angle] : [...a, r.angle];
}

// What a three.js user writes for quaternion -> axis-angle.
function axisAngleFromQuat(q) {
  const s = Math.hypot(q.x, q.y, q.z),
    sign = q.w < 0 ? -1 / s : 1 / s;
  return { axis: [q.x * sign, q.y * sign, q.z * sign], angle: 2 * Math.atan2(s, Math.abs(q.w)) };
}

// What a user writes for nlerp on the shorter arc, with three.js objects.
function nlerpThree(THREE, a, b, t) {
  const s = a.dot(b) < 0 ? -t : t,
    u = 1 - t;
  return new THREE.Quaternion(u * a.x + s * b.x, u * a.y + s * b.y, u * a.z + s * b.z, u * a.w + s * b.w).normalize();
}

// The same with gl-matrix's functions.
function nlerpGl(glm, a, b, t) {
  const out = glm.quat.create();
  if (glm.quat.dot(a, b) < 0) glm.quat.lerp(out, a, glm.quat.scale(out, b, -1), t);
  else glm.quat.lerp(out, a, b, t);
  return glm.quat.normalize(out, out);
}

function algebra(rl, THREE, glm, d) {
  const { Q, P, T, V } = d;
  const impl = (name, f, ref, checksum) => ({ name, f, ref, checksum });
  return [
    {
      key: 'slerp',
      label: 'slerp',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.slerp(Q.rl[j], P.rl[j], T[j]),
        rq,
        (q) => q.w,
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Quaternion().slerpQuaternions(Q.three[j], P.three[j], T[j]),
          tq,
          (q) => q.w,
        ),
        impl(
          'gl-matrix',
          (j) => glm.quat.slerp(glm.quat.create(), Q.gl[j], P.gl[j], T[j]),
          gq,
          (q) => q[3],
        ),
      ],
    },
    {
      key: 'nlerp',
      label: 'nlerp',
      note: 'three.js has none: plain JS on THREE.Quaternion (dot, lerp, normalize); gl-matrix: quat.dot, quat.scale, quat.lerp, quat.normalize',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.nlerp(Q.rl[j], P.rl[j], T[j]),
        rq,
        (q) => q.w,
      ),
      peers: [
        impl(
          'gl-matrix',
          (j) => nlerpGl(glm, Q.gl[j], P.gl[j], T[j]),
          gq,
          (q) => q[3],
        ),
        impl(
          'plain JS',
          (j) => nlerpThree(THREE, Q.three[j], P.three[j], T[j]),
          tq,
          (q) => q.w,
        ),
      ],
    },
    {
      key: 'rotateVector',
      label: 'rotateVector',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.rotateVector(Q.rl[j], V.rl[j]),
        (v) => v,
        (v) => v[0],
      ),
      peers: [
        impl(
          'three.js',
          (j) => V.three[j].clone().applyQuaternion(Q.three[j]),
          (v) => [v.x, v.y, v.z],
          (v) => v.x,
        ),
        impl(
          'gl-matrix',
          (j) => glm.vec3.transformQuat(glm.vec3.create(), V.gl[j], Q.gl[j]),
          (v) => Array.from(v),
          (v) => v[0],
        ),
      ],
    },
    {
      key: 'quatMultiply',
      label: 'quatMultiply',
      compare: maxDiff,
      rotlab: impl(
        'RotLab',
        (j) => rl.quatMultiply(Q.rl[j], P.rl[j]),
        rq,
        (q) => q.w,
      ),
      peers: [
        impl(
          'three.js',
          (j) => new THREE.Quaternion().multiplyQuaternions(Q.three[j], P.three[j]),
          tq,
          (q) => q.w,
        ),
        impl(
          'gl-matrix',
          (j) => glm.quat.multiply(glm.quat.create(), Q.gl[j], P.gl[j]),
          gq,
          (q) => q[3],
        ),
      ],
    },
  ];
}

// analyze and the parsers have no peer: a goal in ns each.
function noPeer(rl, d, K) {
  const { Q, E, M, A, angle } = d;
  const r = rng(99);
  const num = () => (r.uniform() * 4 - 2).toFixed(4);
  const pick = (xs) => xs[Math.floor(r.uniform() * xs.length)];
  const numbers = Array.from({ length: K }, (_, j) =>
    pick([num(), `${num()}*pi`, `sqrt(${(j % 7) + 2})/2`, `${j % 90}deg`, `pi/${(j % 11) + 1}`, `atan2(${num()}, 1)`]),
  );
  const vectors = Array.from({ length: K }, (_, j) =>
    j % 3 === 0 ? `${num()}, ${num()}, ${num()}` : j % 3 === 1 ? `${num()} ${num()} ${num()}` : `[${num()}, pi/${(j % 5) + 2}, 0]`,
  );
  const mtext = (m) => m.map((row) => row.map((x) => x.toFixed(4)).join(' ')).join('; ');
  const matrices = M.rl.map((m, j) => (j % 2 ? mtext(m) : JSON.stringify(m.map((row) => row.map((x) => Number(x.toFixed(4)))))));
  const inputs = {
    matrix: M.rl.map((m) => ({ matrix: m })),
    quat: Q.rl.map((q) => ({ quat: q })),
    euler: E.map((angles) => ({ euler: { seq: SEQ, angles } })),
    axisAngle: A.rl.map((axis, j) => ({ axisAngle: { axis, angle: angle[j] } })),
    rotvec: A.rl.map((axis, j) => ({ rotvec: axis.map((x) => x * angle[j]) })),
  };
  const impl = (f, checksum) => ({ name: 'RotLab', f, checksum, ref: (x) => x });
  const rows = Object.entries(inputs).map(([kind, xs]) => ({
    key: `analyze-${kind}`,
    label: `analyze({${kind}})`,
    goalNs: 5000,
    peers: [],
    rotlab: impl(
      (j) => rl.analyze(xs[j]),
      (x) => x.quat.w,
    ),
  }));
  rows.push(
    {
      key: 'parseNumber',
      label: 'parseNumber (e.g. "sqrt(3)/2")',
      goalNs: 2000,
      peers: [],
      rotlab: impl(
        (j) => rl.parseNumber(numbers[j]),
        (x) => x,
      ),
    },
    {
      key: 'parseVector',
      label: 'parseVector (e.g. "0.5 -1 2")',
      goalNs: 2000,
      peers: [],
      rotlab: impl(
        (j) => rl.parseVector(vectors[j]),
        (x) => x[0],
      ),
    },
    {
      key: 'parseMatrix',
      label: 'parseMatrix (a typed 3 × 3)',
      goalNs: 2000,
      peers: [],
      rotlab: impl(
        (j) => rl.parseMatrix(matrices[j]),
        (x) => x[0][0],
      ),
    },
  );
  return rows;
}

function cases({ rl, THREE, glm, K }) {
  glm.glMatrix.setMatrixArrayType(Float64Array);
  const d = data(rl, THREE, glm, K);
  return [...conversions(rl, THREE, glm, d), ...algebra(rl, THREE, glm, d), ...noPeer(rl, d, K)];
}

module.exports = { cases };
