'use strict';
// "Copy as code" (web/lib/codegen.js): every snippet, run as it is written —
// scipy in Debian's Python, three.js in Node, GLM and Eigen compiled with g++ —
// gives the rotation the core computed, to 1e-12 (a quaternion up to sign),
// for all 24 sequences, in degrees and radians.

const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');
const { loadRotLab } = require('../..');
const { ALL_SEQS, DEG, PI } = require('./helpers');
const { loadWebModule } = require('./web-module.cjs');

const TOL = 1e-12;
const PYTHON = '/usr/bin/python3'; // Debian's, with python3-scipy (the pyenv python3 on PATH has no scipy)

let rl;
let codegen;
let THREE;
beforeAll(async () => {
  rl = await loadRotLab();
  codegen = loadWebModule('web/lib/codegen.js');
  THREE = loadWebModule('three');
});

// A seeded generator, so that a failure can be reproduced.
function mulberry32(seed) {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function rotations() {
  const rand = mulberry32(105);
  const random = Array.from({ length: 6 }, () => ({ quat: { w: rand() - 0.5, x: rand() - 0.5, y: rand() - 0.5, z: rand() - 0.5 } }));
  return [
    ['the lecture example ZYX 72°, 45°, 60°', { euler: { seq: 'ZYX', angles: [72 * DEG, 45 * DEG, 60 * DEG] } }],
    ['the identity', { quat: { w: 1, x: 0, y: 0, z: 0 } }],
    ...random.map((r, i) => [`random rotation ${i + 1}`, r]),
    ['gimbal lock XYZ 20°, 90°, 10°', { euler: { seq: 'XYZ', angles: [20 * DEG, PI / 2, 10 * DEG] } }],
    ['gimbal lock zyx 30°, −90°, 40°', { euler: { seq: 'zyx', angles: [30 * DEG, -PI / 2, 40 * DEG] } }],
    ['gimbal lock ZXZ at 0', { euler: { seq: 'ZXZ', angles: [50 * DEG, 0, 20 * DEG] } }],
    ['gimbal lock yzy at 180°', { euler: { seq: 'yzy', angles: [50 * DEG, PI, 20 * DEG] } }],
    ['a half turn about x', { axisAngle: { axis: [1, 0, 0], angle: PI } }],
    ['a half turn about (1, 1, 0)', { axisAngle: { axis: [1, 1, 0], angle: PI } }],
    ['a half turn as the quaternion (0, 0.6, 0, 0.8)', { quat: { w: 0, x: 0.6, y: 0, z: 0.8 } }],
    ['a tiny rotation', { rotvec: [1e-9, -2e-9, 3e-9] }],
  ];
}

// Every (rotation, sequence, unit) with its analysis and snippets.
function allCases() {
  const cases = [];
  for (const [name, input] of rotations()) {
    for (const seq of ALL_SEQS) {
      for (const degrees of [true, false]) {
        const analysis = rl.analyze(input, { seq });
        cases.push({
          name: `${name}, ${seq}, ${degrees ? 'degrees' : 'radians'}`,
          seq,
          analysis,
          code: codegen.snippets(analysis, { seq, degrees }),
        });
      }
    }
  }
  return cases;
}

const flat = (m) => m.flat();
// Mismatches are collected, so that one run lists all of them.
let failures;
beforeEach(() => {
  failures = [];
});
afterEach(() => {
  expect(failures.slice(0, 20)).toEqual([]);
});
function expectClose(got, want, what, tol = TOL) {
  const err = Math.max(...got.map((g, i) => Math.abs(g - want[i])));
  if (!(err <= tol)) failures.push(`${what}: off by ${err}\n  got  ${got.join(', ')}\n  want ${want.join(', ')}`);
}
// q and −q are the same rotation.
function expectQuat(got, q, what, tol = TOL) {
  const want = [q.w, q.x, q.y, q.z];
  const dot = got.reduce((s, g, i) => s + g * want[i], 0);
  expectClose(dot < 0 ? got.map((g) => -g) : got, want, what, tol);
}
// Euler angles reproduce the rotation to 1e-12, except beside gimbal lock:
// within 1e-7 rad of it the contract sets the third angle to 0, which is
// exact at the lock and off by up to about 1e-7 beside it (the snippets say
// so). There the snippets must be as good as the core's own angles.
function eulerTol(a) {
  if (!a.euler.gimbalLock) return TOL;
  const q = rl.quatFromEuler(a.euler.seq, a.euler.angles);
  const s = Math.sign(q.w * a.quat.w + q.x * a.quat.x + q.y * a.quat.y + q.z * a.quat.z) || 1;
  const off = Math.max(...['w', 'x', 'y', 'z'].map((k) => Math.abs(s * q[k] - a.quat[k])));
  expect(off).toBeLessThan(2e-7);
  return TOL + 4 * off; // a matrix entry moves by up to about 4 times as much as q
}

// ---- scipy: one Python process for every snippet ----

const SCIPY_DRIVER = `
import json, sys
out = []
for text in json.load(sys.stdin):
    ns = {}
    exec(text, ns)
    out.append({k: [list(ns[k].as_quat()), ns[k].as_matrix().tolist()] for k in ("r", "r2")})
json.dump(out, sys.stdout)
`;
function runScipy(texts) {
  const stdout = execFileSync(PYTHON, ['-c', SCIPY_DRIVER], { input: JSON.stringify(texts), maxBuffer: 1 << 28 });
  return JSON.parse(String(stdout));
}

// ---- three.js: each snippet as the body of a function ----

function runThree(text) {
  const body = text.replace(/^import \* as THREE from "three";$/m, '');
  // eslint-disable-next-line no-new-func
  return new Function('THREE', `${body}\nreturn { q, q2: typeof q2 === 'undefined' ? null : q2 };`)(THREE);
}
const threeQuat = (q) => [q.w, q.x, q.y, q.z];
// three's Matrix4 elements are column-major; this is R row by row.
const threeMatrix = (q) => {
  const e = new THREE.Matrix4().makeRotationFromQuaternion(q).elements;
  return [0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => e[4 * j + i]));
};

// ---- GLM and Eigen: one C++ program, a function per snippet ----

const CPP_PRELUDE = `
#include <cstdio>
static void pq(double w, double x, double y, double z) { std::printf(" %.17g %.17g %.17g %.17g", w, x, y, z); }
static void pq(const glm::dquat& q) { pq(q.w, q.x, q.y, q.z); }
static void pq(const Eigen::Quaterniond& q) { pq(q.w(), q.x(), q.y(), q.z()); }
// Row by row: a glm::dmat3 is indexed m[column][row].
static void pm(const glm::dmat3& m) { for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) std::printf(" %.17g", m[j][i]); }
static void pm(const Eigen::Matrix3d& m) { for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) std::printf(" %.17g", m(i, j)); }
`;
// Prints q, m, qe and the library's own matrix of q, one line per snippet.
const CPP_PRINT = {
  glm: 'pq(q); pm(m); pq(qe); pm(glm::mat3_cast(q));',
  eigen: 'pq(q); pm(m); pq(qe); pm(q.toRotationMatrix());',
};
function runCpp(items) {
  const includes = new Set();
  const fns = items.map(({ lib, text }, i) => {
    const body = text.replace(/^#include .*$/gm, (line) => {
      includes.add(line);
      return '';
    });
    return `static void s${i}() {\n${body}\n${CPP_PRINT[lib]} std::printf("\\n");\n}`;
  });
  const source = [...includes, CPP_PRELUDE, ...fns, `int main() {\n${items.map((_, i) => `  s${i}();`).join('\n')}\n}`].join('\n');
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'rotlab-codegen-'));
  try {
    fs.writeFileSync(path.join(dir, 'snippets.cpp'), source);
    execFileSync('g++', ['-std=c++17', '-O0', '-I/usr/include/eigen3', '-o', path.join(dir, 'snippets'), path.join(dir, 'snippets.cpp')], {
      stdio: ['ignore', 'ignore', 'pipe'],
    });
    const lines = String(execFileSync(path.join(dir, 'snippets'), { maxBuffer: 1 << 28 }))
      .trim()
      .split('\n');
    return lines.map((l) => l.trim().split(' ').map(Number));
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

describe('every snippet reproduces the rotation', () => {
  let cases;
  beforeAll(() => {
    cases = allCases();
  });

  test('scipy: R.from_euler (upper case intrinsic, lower case extrinsic) and R.from_quat([x, y, z, w])', () => {
    const results = runScipy(cases.map((c) => c.code.scipy));
    expect(results).toHaveLength(cases.length);
    results.forEach((res, i) => {
      const { name, analysis: a } = cases[i];
      for (const k of ['r', 'r2']) {
        const [[x, y, z, w], m] = res[k];
        const tol = k === 'r' ? eulerTol(a) : TOL;
        expectQuat([w, x, y, z], a.quat, `${name}: scipy ${k} quaternion`, tol);
        expectClose(flat(m), flat(a.matrix), `${name}: scipy ${k} matrix`, tol);
      }
    });
  });

  test('three.js: Quaternion(x, y, z, w), and Euler with its axis-ordered angles wherever three has the order', () => {
    for (const { name, seq, analysis: a, code } of cases) {
      const { q, q2 } = runThree(code.three);
      expectClose(threeQuat(q), [a.quat.w, a.quat.x, a.quat.y, a.quat.z], `${name}: three q`);
      expectClose(threeMatrix(q), flat(a.matrix), `${name}: three's matrix of q`);
      const proper = seq[0].toUpperCase() === seq[2].toUpperCase();
      if (proper) {
        expect(q2).toBeNull();
      } else {
        expectQuat(threeQuat(q2), a.quat, `${name}: three Euler`, eulerTol(a));
      }
    }
  });

  test('GLM: dquat(w, x, y, z), a column-major dmat3 and angleAxis products; Eigen: Quaterniond(w, x, y, z), m << rows, AngleAxisd products', () => {
    const items = cases.flatMap((c) => [
      { lib: 'glm', text: c.code.glm, c },
      { lib: 'eigen', text: c.code.eigen, c },
    ]);
    const rows = runCpp(items);
    expect(rows).toHaveLength(items.length);
    rows.forEach((row, i) => {
      const { lib, c } = items[i];
      const a = c.analysis;
      expect(row).toHaveLength(26);
      const what = `${c.name}: ${lib}`;
      expectClose(row.slice(0, 4), [a.quat.w, a.quat.x, a.quat.y, a.quat.z], `${what} q`);
      expectClose(row.slice(4, 13), flat(a.matrix), `${what} m`);
      expectQuat(row.slice(13, 17), a.quat, `${what} qe (Euler angles)`, eulerTol(a));
      expectClose(row.slice(17, 26), flat(a.matrix), `${what}'s own matrix of q`);
    });
  });
});

describe('snippet text', () => {
  const lecture = () => rl.analyze({ euler: { seq: 'ZYX', angles: [72 * DEG, 45 * DEG, 60 * DEG] } }, { seq: 'ZYX' });

  test('the lecture example reads as typed, in degrees', () => {
    const s = codegen.snippets(lecture(), { degrees: true });
    expect(s.scipy).toContain("r = R.from_euler('ZYX', [72, 45, 60], degrees=True)");
    expect(s.three).toContain(
      "new THREE.Euler(THREE.MathUtils.degToRad(60), THREE.MathUtils.degToRad(45), THREE.MathUtils.degToRad(72), 'ZYX')",
    );
    expect(s.glm).toContain('glm::radians(72.0)');
    expect(s.eigen).toContain('72.0 * EIGEN_PI / 180');
  });

  test("quaternions are written in each library's order", () => {
    const a = lecture();
    const q = a.quat;
    const s = codegen.snippets(a, { degrees: false });
    const n = (x) => codegen.exact(x);
    expect(s.scipy).toContain(`R.from_quat([${[q.x, q.y, q.z, q.w].map(n).join(', ')}])`);
    expect(s.three).toContain(`new THREE.Quaternion(${[q.x, q.y, q.z, q.w].map(n).join(', ')})`);
    expect(s.glm).toContain(`glm::dquat q(${[q.w, q.x, q.y, q.z].map(n).join(', ')})`);
    expect(s.eigen).toContain(`Eigen::Quaterniond q(${[q.w, q.x, q.y, q.z].map(n).join(', ')})`);
  });

  test('radians are printed exactly: the text reads back as the same double', () => {
    const a = lecture();
    const s = codegen.snippets(a, { degrees: false });
    for (const x of a.euler.angles) expect(s.scipy).toContain(String(x));
    const printed = [...s.scipy.matchAll(/-?\d+\.\d+(e-?\d+)?/g)].map((m) => Number(m[0]));
    for (const x of [...a.euler.angles, a.quat.w, a.quat.x, a.quat.y, a.quat.z]) expect(printed).toContain(x);
  });

  test('numbers: shortest exact text, integers as C++ doubles, never -0, NaN or Infinity', () => {
    expect(codegen.exact(-0)).toBe('0');
    expect(codegen.exact(0.1)).toBe('0.1');
    expect(Number(codegen.exact(Math.PI))).toBe(Math.PI);
    expect(codegen.degreesText(72 * DEG)).toBe('72');
    expect(codegen.degreesText(1.2566370614359177)).toBe('72'); // the core's 72° after a round trip
    expect(codegen.degreesText(-0)).toBe('0');
    expect(() => codegen.exact(NaN)).toThrow(/not a finite number/);
    expect(() => codegen.degreesText(Infinity)).toThrow(/not a finite number/);
    for (const input of [
      { quat: { w: 0, x: 1, y: 0, z: 0 } },
      { euler: { seq: 'XYZ', angles: [-0, -0, -0] } },
      { axisAngle: { axis: [0, -1, 0], angle: PI } },
    ]) {
      for (const seq of ALL_SEQS) {
        for (const text of Object.values(codegen.snippets(rl.analyze(input, { seq }), { degrees: seq < 'a' }))) {
          expect(text).not.toMatch(/NaN|Infinity|undefined/);
          expect(text).not.toMatch(/(^|[^\w.])-0(?![\d.e])/);
        }
      }
    }
  });

  test('gimbal lock is said in every snippet that has Euler angles', () => {
    const s = codegen.snippets(rl.analyze({ euler: { seq: 'XYZ', angles: [0, PI / 2, 0] } }, { seq: 'XYZ' }));
    for (const lib of codegen.LIBRARIES) expect(s[lib]).toMatch(/gimbal lock/);
    const free = codegen.snippets(lecture());
    for (const lib of codegen.LIBRARIES) expect(free[lib]).not.toMatch(/gimbal lock/);
  });

  test('three.js has no Euler order for proper Euler angles; extrinsic sequences become the reversed intrinsic order', () => {
    const q = lecture().quat;
    expect(codegen.snippets(rl.analyze({ quat: q }, { seq: 'ZXZ' })).three).toMatch(/THREE\.Euler has no order 'ZXZ'/);
    expect(codegen.snippets(rl.analyze({ quat: q }, { seq: 'zyx' })).three).toMatch(/, 'XYZ'\);/);
  });

  test('an analysis for another sequence, or no analysis, is an error that says what to do', () => {
    expect(() => codegen.snippets(lecture(), { seq: 'XYZ' })).toThrow(/analyze with \{seq: 'XYZ'\}/);
    expect(() => codegen.snippets(null)).toThrow(/analyze\(\) result/);
  });
});

describe('the comments in the language of the page', () => {
  const { loadWebModules } = require('./web-module.cjs');
  const { codegen: cg, i18n } = loadWebModules({ codegen: 'web/lib/codegen.js', i18n: 'web/lib/i18n.js' });
  const comment = /^\s*(# |\/\/)/; // '# ' in Python, not #include
  test.each([
    ['ZYX', { euler: { seq: 'ZYX', angles: [72 * DEG, 45 * DEG, 60 * DEG] } }],
    ['zxz', { euler: { seq: 'zxz', angles: [50 * DEG, 0, 20 * DEG] } }],
    ['XYZ at gimbal lock', { euler: { seq: 'XYZ', angles: [20 * DEG, PI / 2, 10 * DEG] } }],
  ])('%s: with a zh translator every comment is Chinese and every line of code is the same', (name, input) => {
    const seq = input.euler.seq;
    const a = rl.analyze(input, { seq });
    const en = cg.snippets(a, { seq });
    const zh = cg.snippets(a, { seq, t: i18n.translator('zh') });
    for (const lib of cg.LIBRARIES) {
      const [e, z] = [en[lib].split('\n'), zh[lib].split('\n')];
      expect(z).toHaveLength(e.length);
      e.forEach((line, i) => {
        if (comment.test(line)) expect(z[i]).toMatch(/[\u4e00-\u9fff]/);
        else expect(z[i]).toBe(line);
      });
    }
    expect([...i18n.missing]).toEqual([]);
  });
});
