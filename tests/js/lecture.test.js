'use strict';
// rl.playground's functions for the lecture widgets (cpp/rotlab/lecture.hpp,
// cpp/rotlab/lie.hpp): their shapes as JavaScript sees them, their values
// against the independent formulas of helpers.js, and their errors for
// hostile input. Results never hold NaN, Infinity or -0. Warnings are
// {code, params, message} (contract v1.2 for the page's functions too: codes
// and params in wire/codes/playground.cjs, sentences in js/messages), and
// every Error carries code and params. Also interpolate's options.arc, which
// moved the page's longer arc into the core.

const { loadRotLab } = require('../..');
const { render } = require('../../js/messages/index.cjs');
const playgroundCodes = require('../../wire/codes/playground.cjs').codes;
const h = require('./helpers');

const { PI, Q } = h;
const EXACT = 1e-15;
const TIGHT = 1e-14;

let rl;
let p;
beforeAll(async () => {
  rl = await loadRotLab();
  p = rl.playground;
});

// Every number in a result, however deeply nested (warnings' text aside).
function numbers(x, out = []) {
  if (typeof x === 'number') out.push(x);
  else if (Array.isArray(x)) x.forEach((y) => numbers(y, out));
  else if (x && typeof x === 'object') for (const [k, v] of Object.entries(x)) if (k !== 'warnings') numbers(v, out);
  return out;
}
function caught(fn) {
  try {
    fn();
  } catch (e) {
    return e;
  }
  return undefined;
}
function expectClean(result) {
  for (const x of numbers(result)) {
    expect(Number.isFinite(x)).toBe(true);
    expect(Object.is(x, -0)).toBe(false);
  }
}
const isVec3 = (v) => Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number');
const isMat3 = (m) => Array.isArray(m) && m.length === 3 && m.every(isVec3);
const isQuat = (q) => q && typeof q === 'object' && !Array.isArray(q) && ['w', 'x', 'y', 'z'].every((k) => typeof q[k] === 'number');
const codes = (r) => r.warnings.map((w) => w.code);
const warning = (r, code) => r.warnings.find((w) => w.code === code);
const AXIS_TOLERANCE = 1e-7; // analysis.hpp kAxisTolerance: the half-turn band of the lecture warnings
function expectWarnings(r) {
  expect(Array.isArray(r.warnings)).toBe(true);
  for (const w of r.warnings) {
    expect(Object.keys(w).sort()).toEqual(['code', 'message', 'params']);
    expect(w.code).toMatch(/^[A-Z_]+$/);
    expect(Object.keys(playgroundCodes)).toContain(w.code);
    expect(Object.getPrototypeOf(w.params)).toBe(Object.prototype);
    expect(Object.keys(w.params).sort()).toEqual(Object.keys(playgroundCodes[w.code].params).sort());
    // Numbers (an overflowing sum of squares may be Infinity: the sentence has words for it), never NaN.
    for (const v of Object.values(w.params)) expect(typeof v === 'boolean' || (typeof v === 'number' && !Number.isNaN(v))).toBe(true);
    expect(w.message.length).toBeGreaterThan(20);
    expect(w.message).toBe(render(w.code, w.params, 'en'));
    expect(w.message).not.toMatch(/NaN|Infinity|\bnan\b|\binf\b|\{\w+(\|[\w:.]+)?\}/);
  }
}

// A value of each kind, and hostile values of each kind.
const GOOD = { vec: [0.3, -0.2, 0.9], mat: h.Rx(0.4), quat: Q(0.9, 0.1, -0.3, 0.2), num: 0.5 };
const BAD = {
  vec: [
    undefined,
    null,
    5,
    '1 2 3',
    [1, 2],
    [1, 2, 3, 4],
    ['1', 0, 0],
    [null, 0, 0],
    { x: 1, y: 2, z: 3 },
    [NaN, 0, 0],
    [0, Infinity, 0],
    [0, 0, -Infinity],
  ],
  mat: [
    undefined,
    null,
    'I',
    [1, 0, 0, 0, 1, 0, 0, 0, 1],
    [
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0],
    ],
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, '1'],
    ],
    [
      [NaN, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ],
    [
      [1, 0, 0],
      [0, 1, -Infinity],
      [0, 0, 1],
    ],
  ],
  quat: [
    undefined,
    null,
    1,
    [1, 0, 0, 0],
    Q(1, 0, 0),
    { w: '1', x: 0, y: 0, z: 0 },
    Q(NaN, 0, 0, 0),
    Q(0, 0, Infinity, 0),
    Q(0, 0, 0, 0),
    Q(-0, -0, -0, -0),
  ],
  num: [undefined, null, '0.5', [0.5], NaN, Infinity, -Infinity],
};
// name: argument kinds, in order.
const SIGNATURES = {
  vectorInfo: [
    ['a', 'vec'],
    ['b', 'vec'],
  ],
  skewAxis: [['m', 'mat']],
  quatExp: [['v', 'vec']],
  quatLog: [['q', 'quat']],
  so3Exp: [['r', 'vec']],
  so3Log: [['m', 'mat']],
  angularVelocity: [
    ['q0', 'quat'],
    ['q1', 'quat'],
    ['dt', 'num'],
  ],
  swingTwist: [
    ['q', 'quat'],
    ['axis', 'vec'],
  ],
  rotvecLerp: [
    ['r0', 'vec'],
    ['r1', 'vec'],
    ['t', 'num'],
  ],
};

describe('every lecture function', () => {
  test.each(Object.keys(SIGNATURES))('%s is on rl.playground and accepts good arguments', (name) => {
    expect(typeof p[name]).toBe('function');
    const r = p[name](...SIGNATURES[name].map(([, kind]) => GOOD[kind]));
    expectClean(r);
  });

  test.each(Object.keys(SIGNATURES))('%s throws an Error naming itself and the argument for every hostile value', (name) => {
    const sig = SIGNATURES[name];
    sig.forEach(([arg, kind], i) => {
      for (const bad of BAD[kind]) {
        const args = sig.map(([, k]) => GOOD[k]);
        args[i] = bad;
        let error;
        try {
          p[name](...args);
        } catch (e) {
          error = e;
        }
        expect(error).toBeInstanceOf(Error);
        expect(error.code).toMatch(/^[A-Z][A-Z0-9_]*$/);
        expect(error.params.function).toBe(name);
        expect(
          error.params.argument === arg || error.params.argument.startsWith(`${arg}[`) || error.params.argument.startsWith(`${arg}.`),
        ).toBe(true);
        expect(error.message).toBe(render(error.code, error.params, 'en'));
        expect(error.message.startsWith(`${name}: ${arg}`)).toBe(true);
        expect(error.message).not.toMatch(/NaN|Infinity|undefined is|null is/);
      }
    });
  });

  test('a failed call leaves the module working', () => {
    for (let n = 0; n < 2000; n++) expect(() => p.vectorInfo([NaN, 0, 0], [1, 0, 0])).toThrow();
    expect(p.vectorInfo([1, 0, 0], [0, 1, 0]).angle).toBeCloseTo(PI / 2, 15);
  });
});

describe('vectorInfo', () => {
  test('has the documented shape', () => {
    const r = p.vectorInfo([1, 2, 3], [4, 5, 6]);
    expect(Object.keys(r).sort()).toEqual(['angle', 'cross', 'crossNorm', 'dot', 'normA', 'normB', 'projection', 'rejection', 'warnings']);
    expect(typeof r.crossNorm).toBe('number');
    for (const k of ['cross', 'projection', 'rejection']) expect(isVec3(r[k])).toBe(true);
    expectWarnings(r);
    expect(r.warnings).toEqual([]);
  });

  test('matches the textbook formulas', () => {
    const a = [1, 2, 3];
    const b = [4, 5, 6];
    const r = p.vectorInfo(a, b);
    expect(r.dot).toBe(32);
    expect(r.cross).toEqual([-3, 6, -3]);
    expect(r.crossNorm).toBe(Math.sqrt(54));
    expect(r.normA).toBeCloseTo(Math.sqrt(14), 15);
    expect(r.normB).toBeCloseTo(Math.sqrt(77), 14);
    expect(r.angle).toBeCloseTo(Math.atan2(Math.sqrt(54), 32), 15);
    const proj = h.vscale(b, 32 / 77);
    expect(r.projection).toBeNear(proj, EXACT);
    expect(r.rejection).toBeNear(
      a.map((x, i) => x - proj[i]),
      EXACT,
    );
    // The rejection is perpendicular to b; projection + rejection = a.
    expect(Math.abs(h.dot(r.rejection, b))).toBeLessThan(TIGHT);
    expect(r.projection.map((x, i) => x + r.rejection[i])).toBeNear(a, EXACT);
  });

  test('the angle is accurate near 0 and near 180 degrees, where acos of the dot product is not', () => {
    for (const e of [1e-3, 1e-8, 1e-12, 1e-15]) {
      const b = h.mulv(h.Rz(e), [1, 0, 0]);
      expect(Math.abs(p.vectorInfo([1, 0, 0], b).angle - e) / e).toBeLessThan(1e-15);
      const c = h.mulv(h.Rz(PI - e), [1, 0, 0]);
      expect(Math.abs(p.vectorInfo([1, 0, 0], c).angle - (PI - e))).toBeLessThan(1e-15);
    }
  });

  test('the rejection of nearly parallel vectors keeps its digits', () => {
    const a = [1, 1e-12, 0];
    const b = [1, 0, 0];
    expect(p.vectorInfo(a, b).rejection).toEqual([0, 1e-12, 0]);
    const r = p.vectorInfo([3, 4, 5e-13], [3, 4, 0]);
    expect(Math.abs(r.rejection[2] / 5e-13 - 1)).toBeLessThan(1e-15);
    expect(Math.abs(r.rejection[0]) + Math.abs(r.rejection[1])).toBeLessThan(1e-28);
  });

  test('crossNorm is ‖a × b‖, accurate where the cross product keeps its digits and without overflow on the way', () => {
    for (const [a, b] of [
      [
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [0.3, -0.2, 0.9],
        [-1, 2, 0.5],
      ],
      [
        [1, 1e-12, 0],
        [1, 0, 0],
      ],
      [
        [1e200, 0, 0],
        [0, 1e100, 0],
      ],
      [
        [1e-200, 0, 0],
        [0, 1e-100, 0],
      ],
      [
        [3e-310, 0, 0],
        [0, 4e10, 3e10],
      ],
    ]) {
      const r = p.vectorInfo(a, b);
      expect(Math.abs(r.crossNorm - h.norm(r.cross))).toBeLessThanOrEqual(2e-16 * h.norm(r.cross));
      // |a × b| = |a| |b| sin(angle)
      expect(Math.abs(r.crossNorm - r.normA * r.normB * Math.sin(r.angle))).toBeLessThanOrEqual(1e-15 * r.normA * r.normB);
      expectClean(r);
    }
    expect(p.vectorInfo([1, 2, 3], [2, 4, 6]).crossNorm).toBe(0);
    expect(p.vectorInfo([0, 0, 0], [2, 4, 6]).crossNorm).toBe(0);
    expect(p.vectorInfo([1e-300, 0, 0], [0, 1e-300, 0]).crossNorm).toBe(0); // underflows, like cross
    expect(p.vectorInfo([1e300, 0, 0], [0, 1e-300, 1e-300]).crossNorm).toBeCloseTo(Math.SQRT2, 14);
  });

  test('crossNorm beyond the double range, with every cross component finite: RESULT_OVERFLOW, never Infinity', () => {
    // a × b = [0, -1.5e308, 1.5e308]: finite components, length 2.1e308.
    let r;
    let error;
    try {
      r = p.vectorInfo([1.5e154, 0, 0], [0, 1e154, 1e154]);
    } catch (e) {
      error = e;
    }
    if (r) expect(Number.isFinite(r.crossNorm)).toBe(true);
    expect(error && error.code).toBe('RESULT_OVERFLOW');
    expect(error.params).toEqual({ function: 'vectorInfo' });
  });

  test('PARALLEL and OPPOSITE when a x b is exactly zero, as rotationBetween sees it', () => {
    const par = p.vectorInfo([1, 2, 3], [2, 4, 6]);
    expect(codes(par)).toEqual(['PARALLEL']);
    expect(par.warnings[0].params).toEqual({});
    expect(par.angle).toBe(0);
    expect(par.rejection).toEqual([0, 0, 0]);
    expect(rl.rotationBetween([1, 2, 3], [2, 4, 6])).toEqual(Q(1, 0, 0, 0));
    const opp = p.vectorInfo([1, 2, 3], [-0.5, -1, -1.5]);
    expect(codes(opp)).toEqual(['OPPOSITE']);
    expect(opp.warnings[0].params).toEqual({});
    expect(opp.angle).toBe(PI);
    expect(rl.rotationBetween([1, 2, 3], [-0.5, -1, -1.5]).w).toBe(0);
    expectWarnings(par);
    expectWarnings(opp);
    // One ulp off parallel is not parallel.
    expect(codes(p.vectorInfo([1, 2, 3], [1, 2, 3 + 4.5e-16]))).toEqual([]);
  });

  test('ZERO_VECTOR for a zero a or b: zeros, never NaN', () => {
    const za = p.vectorInfo([0, 0, 0], [1, 2, 2]);
    const zb = p.vectorInfo([1, 2, 2], [0, 0, 0]);
    const zz = p.vectorInfo([0, 0, 0], [-0, -0, -0]);
    expect(za.warnings[0].params).toEqual({ a: true, b: false });
    expect(zb.warnings[0].params).toEqual({ a: false, b: true });
    expect(zz.warnings[0].params).toEqual({ a: true, b: true });
    expect(new Set([za, zb, zz].map((r) => r.warnings[0].message)).size).toBe(3);
    for (const r of [za, zb, zz]) {
      expect(codes(r)).toEqual(['ZERO_VECTOR']);
      expect(r.angle).toBe(0);
      expect(r.projection).toEqual([0, 0, 0]);
      expectClean(r);
      expectWarnings(r);
    }
    expect(zb.rejection).toEqual([1, 2, 2]);
    expect(za.rejection).toEqual([0, 0, 0]);
    expect(za.normB).toBe(3);
  });

  test('huge and tiny vectors: finite answers, or an error when the answer is beyond double range', () => {
    const big = p.vectorInfo([1e300, 0, 0], [0, 1e-300, 1e-300]);
    expect(big.angle).toBe(PI / 2);
    expect(big.dot).toBe(0);
    expectClean(big);
    const tiny = p.vectorInfo([1e-300, 0, 0], [0, 1e-300, 0]);
    expect(tiny.angle).toBe(PI / 2);
    expect(codes(tiny)).toEqual([]); // a x b underflows, but they are not parallel
    expectClean(tiny);
    const sub = p.vectorInfo([5e-324, 0, 0], [5e-324, 5e-324, 0]);
    expect(sub.angle).toBeCloseTo(PI / 4, 15);
    expectClean(sub);
    expect(() => p.vectorInfo([1e200, 0, 0], [1e200, 0, 0])).toThrow('vectorInfo: the result is too large to represent');
    expect(caught(() => p.vectorInfo([1e200, 0, 0], [1e200, 0, 0]))).toMatchObject({
      code: 'RESULT_OVERFLOW',
      params: { function: 'vectorInfo' },
    });
    expect(p.vectorInfo([1.7e308, 0, 0], [0, 1, 0]).rejection).toEqual([1.7e308, 0, 0]);
  });
});

describe('skewAxis', () => {
  test('has the documented shape', () => {
    const r = p.skewAxis(h.Rz(0.5));
    expect(Object.keys(r).sort()).toEqual(['angle', 'axis', 'cosAngle', 'sinAngle', 'skew', 'vector', 'warnings']);
    expect(isMat3(r.skew)).toBe(true);
    expect(isVec3(r.vector)).toBe(true);
    expect(isVec3(r.axis)).toBe(true);
    expectWarnings(r);
    expect(r.warnings).toEqual([]);
  });

  test('reads sin, cos, angle and axis of a rotation off R - R^T and the trace', () => {
    const axis = h.unit([1, -2, 2]);
    for (const angle of [1e-9, 0.3, 1, 2, 3]) {
      const m = h.axisAngleMatrix(axis, angle);
      const r = p.skewAxis(m);
      expect(r.skew).toBeNear(h.mscale(h.mdiff(m, h.transpose(m)), 0.5), EXACT);
      expect(r.vector).toBeNear(h.vscale(axis, Math.sin(angle)), EXACT);
      expect(r.sinAngle).toBeCloseTo(Math.sin(angle), 15);
      expect(r.cosAngle).toBeCloseTo(Math.cos(angle), 15);
      expect(r.angle).toBeNear(angle, 2 * EXACT);
      expect(r.axis).toBeNear(axis, angle < 1e-6 ? 1e-7 : 2 * EXACT);
    }
  });

  test('no axis at 0 and at exactly 180 degrees, where R - R^T vanishes: SKEW_ZERO {halfTurn}', () => {
    const id = p.skewAxis(h.I3());
    expect(id.axis).toBeNull();
    expect(id.angle).toBe(0);
    expect(codes(id)).toEqual(['SKEW_ZERO']);
    expect(id.warnings[0].params).toEqual({ halfTurn: false });
    const half = p.skewAxis(h.halfTurnMatrix([1, 2, 2]));
    expect(half.axis).toBeNull();
    expect(half.vector).toEqual([0, 0, 0]);
    expect(half.angle).toBe(PI);
    expect(codes(half)).toEqual(['SKEW_ZERO']);
    expect(half.warnings[0].params).toEqual({ halfTurn: true });
    expect(half.warnings[0].message).not.toBe(id.warnings[0].message);
    expect(half.warnings[0].message).toMatch(/180°/);
    expectWarnings(id);
    expectWarnings(half);
    expectClean(half);
  });

  test('beside 180 degrees there is an axis, with NEAR_HALF_TURN', () => {
    const axis = h.unit([1, 2, 2]);
    const r = p.skewAxis(h.axisAngleMatrix(axis, PI - 1e-9));
    expect(r.axis).not.toBeNull();
    expect(r.axis).toBeNear(axis, 1e-6);
    expect(codes(r)).toEqual(['NEAR_HALF_TURN']);
    expectWarnings(r);
    expect(r.warnings[0].params).toEqual({ sinAngle: r.sinAngle, tolerance: AXIS_TOLERANCE });
    expect(r.warnings[0].params.sinAngle).toBeNear(1e-9, 1e-15);
    expect(codes(p.skewAxis(h.axisAngleMatrix(axis, PI - 1e-5)))).toEqual([]);
  });

  test('a matrix that is not a rotation is used as given, with MATRIX_NOT_ROTATION {error, determinant, sumOfSquares}', () => {
    const shear = [
      [1, 0.5, 0],
      [0, 1, 0],
      [0, 0, 1],
    ];
    const r = p.skewAxis(shear);
    expect(codes(r)).toEqual(['MATRIX_NOT_ROTATION']);
    expectWarnings(r);
    expect(r.vector).toEqual([0, 0, -0.25]);
    expect(r.axis).toEqual([0, 0, -1]);
    expect(r.cosAngle).toBe(1);
    const c = rl.checkMatrix(shear);
    expect(r.warnings[0].params).toEqual({ error: c.orthogonalityError, determinant: c.determinant, sumOfSquares: 1.0625 });
    expect(r.warnings[0].message).toContain('1.06');
    for (const m of [h.diag(2, 2, 2), h.diag(1, 1, -1), h.diag(0, 0, 0), h.mscale(h.Rx(0.3), 1e300)]) {
      const s = p.skewAxis(m);
      expect(codes(s)).toContain('MATRIX_NOT_ROTATION');
      const w = warning(s, 'MATRIX_NOT_ROTATION');
      const squares = s.sinAngle ** 2 + s.cosAngle ** 2;
      if (Number.isFinite(squares))
        expect(w.params.sumOfSquares).toBeNear(s.sinAngle ** 2 + s.cosAngle ** 2, 1e-15 * (1 + s.sinAngle ** 2 + s.cosAngle ** 2));
      expectClean(s);
      expectWarnings(s);
    }
  });

  test('huge entries do not overflow on the way', () => {
    const M = 1.7e308;
    const r = p.skewAxis([
      [M, -M, 0],
      [M, -M, 0],
      [0, 0, M],
    ]);
    expect(r.vector).toEqual([0, 0, M]);
    expect(r.axis).toEqual([0, 0, 1]);
    expectClean(r);
  });

  test('non-finite entries are an error naming the entry', () => {
    expect(() =>
      p.skewAxis([
        [1, 0, 0],
        [0, 1, NaN],
        [0, 0, 1],
      ]),
    ).toThrow('skewAxis: m[1][2] is not a finite number');
    expect(
      caught(() =>
        p.skewAxis([
          [1, 0, 0],
          [0, 1, NaN],
          [0, 0, 1],
        ]),
      ),
    ).toMatchObject({ code: 'NOT_FINITE', params: { function: 'skewAxis', argument: 'm[1][2]' } });
  });
});

describe('quatExp and quatLog', () => {
  test('exp of the pure quaternion (0, v) is (cos|v|, sin|v| v/|v|)', () => {
    const v = [0.3, -0.4, 1.2];
    const t = h.norm(v);
    const q = p.quatExp(v);
    expect(isQuat(q)).toBe(true);
    expect(q).toBeNear(Q(Math.cos(t), ...h.vscale(v, Math.sin(t) / t)), EXACT);
    expect(p.quatExp([0, 0, 0])).toEqual(Q(1, 0, 0, 0));
    expect(p.quatExp([-0, -0, -0])).toEqual(Q(1, 0, 0, 0));
  });

  test('is accurate for tiny vectors, where sin(x)/x must not cancel', () => {
    const q8 = p.quatExp([1e-8, 0, -2e-8]);
    expect(q8).toBeNear(Q(1 - 2.5e-16, 1e-8 * (1 - 5e-16 / 6), 0, -2e-8 * (1 - 5e-16 / 6)), 2e-16);
    for (const e of [1e-12, 1e-100, 1e-300, 5e-324]) {
      const q = p.quatExp([e, 0, -2 * e]);
      expect(q.w).toBe(1);
      expect(q.x).toBe(e);
      expect(q.z).toBe(-2 * e);
      expectClean(q);
    }
  });

  test('past |v| = pi/2 the quaternion has w < 0: the exponential, not a canonical representative', () => {
    expect(p.quatExp([0, 2, 0]).w).toBeCloseTo(Math.cos(2), 15);
    expect(p.quatExp([PI, 0, 0])).toBeNear(Q(-1, 0, 0, 0), EXACT);
    // A rotation vector r is the rotation of exp(r / 2).
    const r = [1, -2, 2.5];
    expect(p.quatExp(h.vscale(r, 0.5))).toBeQuatUpToSign(rl.quatFromRotvec(r), EXACT);
  });

  test('log gives the half-angle vector, of length in [0, pi], for any non-zero length of q', () => {
    const q = rl.quatFromAxisAngle([0, 0, 1], 1.2);
    expect(p.quatLog(q)).toBeNear([0, 0, 0.6], EXACT);
    expect(p.quatLog(h.qscale(q, 1e300))).toBeNear([0, 0, 0.6], EXACT);
    expect(p.quatLog(h.qscale(q, 1e-300))).toBeNear([0, 0, 0.6], EXACT);
    expect(h.vscale(p.quatLog(q), 2)).toBeNear(rl.rotvecFromQuat(q), EXACT);
    expect(p.quatLog(Q(1, 0, 0, 0))).toEqual([0, 0, 0]);
    expect(p.quatLog(Q(-1, 0, 0, 0))).toEqual([PI, 0, 0]);
    expect(p.quatLog(Q(0, 0, 5, 0))).toEqual([0, PI / 2, 0]);
  });

  test('log of -q differs from log of q by a half turn of the half angle: the same rotation', () => {
    const q = rl.quatFromAxisAngle([1, 2, 2], 1);
    const a = p.quatLog(q);
    const b = p.quatLog(h.qneg(q));
    const axis = h.unit([1, 2, 2]);
    expect(a.map((x, i) => x - b[i])).toBeNear(h.vscale(axis, PI), TIGHT);
    expect(h.norm(b)).toBeCloseTo(PI - 0.5, 14);
    expect(rl.quatFromRotvec(h.vscale(b, 2))).toBeQuatUpToSign(q, TIGHT);
  });

  test('log inverts exp for |v| < pi', () => {
    for (const v of [
      [1e-10, 0, 0],
      [0.5, 0.5, -0.5],
      [0, 0, 3.1],
      [-2, 1, 1],
    ])
      expect(p.quatLog(p.quatExp(v))).toBeNear(v, 4 * EXACT);
  });

  test('hostile input', () => {
    expect(() => p.quatExp([1.7e308, 1.7e308, 0])).toThrow('quatExp: v is too long: its length is beyond the range of double precision');
    expect(() => p.quatLog(Q(0, 0, 0, 0))).toThrow('quatLog: q is the zero quaternion');
    expect(() => p.quatLog([1, 0, 0, 0])).toThrow('quatLog: q must be a quaternion {w, x, y, z}, got an array of length 4');
    expectClean(p.quatExp([1e300, 0, 0]));
    expectClean(p.quatLog(Q(5e-324, 0, 0, -5e-324)));
  });
});

describe('so3Exp and so3Log', () => {
  test('exp is Rodrigues, the same as matrixFromRotvec', () => {
    const r = [0.4, -1.1, 2];
    expect(p.so3Exp(r)).toEqual(rl.matrixFromRotvec(r));
    expect(p.so3Exp(r)).toBeNear(h.rotvecMatrix(r), 2 * EXACT);
    expect(p.so3Exp([0, 0, 0])).toEqual(h.I3());
  });

  test('log is rotvecFromMatrix with its hat [r]x', () => {
    const m = h.axisAngleMatrix([1, 2, 2], 2.5);
    const l = p.so3Log(m);
    expect(Object.keys(l).sort()).toEqual(['hat', 'rotvec', 'warnings']);
    expect(l.rotvec).toEqual(rl.rotvecFromMatrix(m));
    expect(l.rotvec).toBeNear(h.vscale(h.unit([1, 2, 2]), 2.5), TIGHT);
    const [x, y, z] = l.rotvec;
    expect(l.hat).toEqual([
      [0, -z, y],
      [z, 0, -x],
      [-y, x, 0],
    ]);
    expect(h.mulv(l.hat, [1, 0, 0])).toBeNear(h.cross(l.rotvec, [1, 0, 0]), EXACT);
    expect(l.warnings).toEqual([]);
    expectClean(p.so3Log(h.I3()));
  });

  test('LOG_HALF_TURN {tolerance} at and beside a half turn, where log is two-valued', () => {
    for (const m of [h.halfTurnMatrix([1, 2, 2]), h.axisAngleMatrix([0, 1, 0], PI - 1e-9)]) {
      const l = p.so3Log(m);
      expect(codes(l)).toEqual(['LOG_HALF_TURN']);
      expect(l.warnings[0].params).toEqual({ tolerance: AXIS_TOLERANCE });
      expectWarnings(l);
      expect(h.norm(l.rotvec)).toBeLessThanOrEqual(PI);
      // exp(-r) is the same rotation.
      expect(p.so3Exp(h.vscale(l.rotvec, -1))).toBeNear(m, 1e-8);
    }
    expect(codes(p.so3Log(h.axisAngleMatrix([0, 1, 0], PI - 1e-5)))).toEqual([]);
  });

  test('hostile input', () => {
    expect(() => p.so3Log(h.diag(1, 1, -1))).toThrow('so3Log: m is not a rotation matrix: its determinant is -1');
    expect(() => p.so3Log(h.diag(2, 2, 2))).toThrow(/^so3Log: m is not a rotation matrix/);
    expect(() => p.so3Exp([-1.7e308, 0, -1.7e308])).toThrow('so3Exp: r is too long');
    expectClean(p.so3Exp([1e300, -1e300, 1e-300]));
  });
});

describe('angularVelocity', () => {
  const q0 = h.qAxisAngle([1, 2, 2], 0.7);

  test('has the documented shape and recovers a constant angular velocity', () => {
    const omega = [0.4, -1.2, 2];
    const dt = 0.05;
    const q1 = h.qmul(h.qAxisAngle(omega, h.norm(omega) * dt), q0); // exp(omega dt / 2) q0
    const v = p.angularVelocity(q0, q1, dt);
    expect(Object.keys(v).sort()).toEqual(['angle', 'body', 'warnings', 'world']);
    expect(v.world).toBeNear(omega, 1e-12);
    // body = R0^T world
    expect(v.body).toBeNear(h.mulv(h.transpose(h.quatMatrix(q0)), omega), 1e-12);
    expect(v.angle).toBeCloseTo(h.norm(omega) * dt, 14);
    expect(v.warnings).toEqual([]);
    // q1 = q0 exp(body dt / 2)
    expect(h.qmul(q0, h.qAxisAngle(v.body, h.norm(v.body) * dt))).toBeQuatUpToSign(q1, TIGHT);
  });

  test('takes the shorter arc whatever the signs and lengths of q0 and q1', () => {
    const q1 = h.qmul(h.qAxisAngle([0, 0, 1], 1.5 * PI), q0); // the shorter way is -0.5 pi
    const v = p.angularVelocity(q0, q1, 0.5);
    expect(v.world).toBeNear([0, 0, -PI], 1e-14);
    expect(v.angle).toBeCloseTo(PI / 2, 14);
    for (const [a, b] of [
      [h.qneg(q0), q1],
      [q0, h.qscale(q1, -1e-200)],
      [h.qscale(q0, 1e200), h.qneg(q1)],
    ])
      expect(p.angularVelocity(a, b, 0.5).world).toBeNear(v.world, 1e-14);
    expect(p.angularVelocity(q0, q0, 1e-3).world).toEqual([0, 0, 0]);
  });

  test('VELOCITY_HALF_TURN {tolerance} when the samples are half a turn apart', () => {
    const v = p.angularVelocity(Q(1, 0, 0, 0), Q(0, 0, 1, 0), 0.1);
    expect(codes(v)).toEqual(['VELOCITY_HALF_TURN']);
    expect(v.warnings[0].params).toEqual({ tolerance: AXIS_TOLERANCE });
    expect(codes(p.angularVelocity(Q(1, 0, 0, 0), h.qAxisAngle([0, 1, 0], PI - 0.5e-7), 0.1))).toEqual(['VELOCITY_HALF_TURN']);
    expect(codes(p.angularVelocity(Q(1, 0, 0, 0), h.qAxisAngle([0, 1, 0], PI - 1e-5), 0.1))).toEqual([]);
    expect(v.angle).toBe(PI);
    expect(h.norm(v.world) * 0.1).toBeCloseTo(PI, 14);
    expectWarnings(v);
    expectClean(v);
  });

  test('dt must be finite and greater than 0', () => {
    for (const dt of [0, -0, -1, -1e-300])
      expect(() => p.angularVelocity(q0, q0, dt)).toThrow(/^angularVelocity: dt must be greater than 0 \(a time step\), got -?[0-9e.+-]+$/);
    expect(() => p.angularVelocity(q0, q0, 0)).toThrow('angularVelocity: dt must be greater than 0 (a time step), got 0');
    for (const dt of [0, -1])
      expect(caught(() => p.angularVelocity(q0, q0, dt))).toMatchObject({
        code: 'NOT_POSITIVE',
        params: { function: 'angularVelocity', argument: 'dt', value: dt },
      });
    expect(caught(() => p.angularVelocity(q0, q0, NaN))).toMatchObject({
      code: 'NOT_FINITE',
      params: { function: 'angularVelocity', argument: 'dt' },
    });
    for (const dt of [NaN, Infinity, -Infinity])
      expect(() => p.angularVelocity(q0, q0, dt)).toThrow('angularVelocity: dt is not a finite number');
    expect(() => p.angularVelocity(q0, q0, '0.1')).toThrow('angularVelocity: dt must be a number, got a string');
    expect(() => p.angularVelocity(q0, Q(0.8, 0.6, 0, 0), 1e-320)).toThrow('angularVelocity: the result is too large to represent');
    expectClean(p.angularVelocity(q0, Q(0.8, 0.6, 0, 0), 1e300));
  });
});

describe('swingTwist', () => {
  const recompose = (st) => h.qmul(st.swing, st.twist);

  test('q = swing twist, twist about the axis, swing about a perpendicular axis', () => {
    const q = rl.quatFromEuler('ZYX', [0.3, 0.5, -0.4]);
    for (const axis of [
      [0, 0, 1],
      [0, 0, 7],
      [1, -2, 0.5],
    ]) {
      const st = p.swingTwist(q, axis);
      expect(Object.keys(st).sort()).toEqual(['swing', 'swingAngle', 'twist', 'twistAngle', 'warnings']);
      expect(isQuat(st.swing) && isQuat(st.twist)).toBe(true);
      expect(recompose(st)).toBeNear(q, EXACT);
      const d = h.unit(axis);
      expect(Math.abs(h.dot(h.qvec(st.swing), d))).toBeLessThan(EXACT);
      expect(h.norm(h.cross(h.qvec(st.twist), d))).toBeLessThan(EXACT);
      expect(st.twist.w).toBeGreaterThanOrEqual(0);
      expect(st.twistAngle).toBeCloseTo(2 * Math.atan2(h.dot(h.qvec(st.twist), d), st.twist.w), 15);
      expect(st.swingAngle).toBeCloseTo(h.quatAngleBetween(Q(1, 0, 0, 0), st.swing), 15);
      expect(st.warnings).toEqual([]);
    }
    // Twisting ZYX: the twist about z is the first angle when the others are 0.
    expect(p.swingTwist(rl.quatFromEuler('ZYX', [0.3, 0, 0]), [0, 0, 1]).twistAngle).toBeCloseTo(0.3, 15);
  });

  test('q is normalised first and keeps its sign: q/|q| = swing twist', () => {
    const q = h.qscale(rl.quatFromAxisAngle([1, 1, 0], 2), -1e250);
    const st = p.swingTwist(q, [0, 0, 1]);
    expect(recompose(st)).toBeNear(h.qunit(q), EXACT);
    expect(st.swing.w).toBeLessThan(0);
    expectClean(st);
  });

  test('the twist angle is signed about the axis, in (-pi, pi]', () => {
    for (const phi of [-3, -1, 0.5, 3]) {
      const q = h.qAxisAngle([0, 1, 0], phi);
      expect(p.swingTwist(q, [0, 1, 0]).twistAngle).toBeCloseTo(phi, 14);
      expect(p.swingTwist(q, [0, -1, 0]).twistAngle).toBeCloseTo(-phi, 14);
    }
    expect(p.swingTwist(Q(0, 1, 0, 0), [-1, 0, 0]).twistAngle).toBe(PI);
    expect(p.swingTwist(Q(0, 1, 0, 0), [1, 0, 0]).twistAngle).toBe(PI);
  });

  test('TWIST_UNDEFINED exactly at a half-turn swing: twist = identity, swing = q', () => {
    const twist = h.qAxisAngle([0, 0, 1], 0.8);
    const swing = Q(0, Math.cos(0.3), Math.sin(0.3), 0); // a half turn about an axis perpendicular to z
    const q = h.qmul(swing, twist);
    expect(q.w).toBe(0);
    const st = p.swingTwist(q, [0, 0, 1]);
    expect(codes(st)).toEqual(['TWIST_UNDEFINED']);
    expect(st.warnings[0].params).toEqual({});
    expect(st.twist).toEqual(Q(1, 0, 0, 0));
    expect(st.twistAngle).toBe(0);
    expect(st.swingAngle).toBe(PI);
    expect(st.swing).toBeNear(h.qunit(q), EXACT);
    expectWarnings(st);
  });

  test('beside the singularity (swing 180 degrees +- 1e-9): accurate to its condition, with TWIST_NEAR_UNDEFINED', () => {
    for (const e of [-1e-9, 1e-9]) {
      const swing = h.qAxisAngle([1, 0, 0], PI + e);
      const q = h.qmul(swing, h.qAxisAngle([0, 0, 1], 0.8));
      const st = p.swingTwist(q, [0, 0, 1]);
      expect(codes(st)).toEqual(['TWIST_NEAR_UNDEFINED']);
      const w = st.warnings[0].params;
      expect(w.tolerance).toBe(AXIS_TOLERANCE);
      // A change of 1e-16 in q moves the twist angle by about 2e-16 / |(w, p)| ≈ 2e-16 / 1e-9 / 2.
      expect(w.sensitivity).toBeGreaterThan(5e-8);
      expect(w.sensitivity).toBeLessThan(1e-6);
      expect(recompose(st)).toBeNear(q, EXACT);
      expect(st.swingAngle).toBeCloseTo(PI - 1e-9, 12);
      expect(Math.abs(st.twistAngle - 0.8)).toBeLessThan(1e-6);
      expectWarnings(st);
    }
    expect(codes(p.swingTwist(h.qmul(h.qAxisAngle([1, 0, 0], PI - 1e-5), h.qAxisAngle([0, 0, 1], 0.8)), [0, 0, 1]))).toEqual([]);
  });

  test('hostile input', () => {
    expect(() => p.swingTwist(Q(1, 0, 0, 0), [0, 0, 0])).toThrow('swingTwist: axis is the zero vector, which has no direction');
    expect(() => p.swingTwist(Q(1, 0, 0, 0), [-0, 0, -0])).toThrow('swingTwist: axis is the zero vector');
    expect(() => p.swingTwist(Q(0, 0, 0, 0), [0, 0, 1])).toThrow('swingTwist: q is the zero quaternion');
    expectClean(p.swingTwist(Q(5e-324, 0, 0, 5e-324), [1e-300, 0, 1e300]));
  });
});

describe('rotvecLerp', () => {
  test('component-wise is (1 - t) r0 + t r1; offset follows the rotation along the shorter arc', () => {
    const r0 = [0.2, 0.1, -0.3];
    const r1 = [0, 2.5, 1];
    const r = p.rotvecLerp(r0, r1, 0.25);
    expect(Object.keys(r).sort()).toEqual(['apart', 'componentWise', 'offset']);
    expect(r.componentWise).toEqual(r0.map((x, i) => 0.75 * x + 0.25 * r1[i]));
    // The offset is interpolate's 'rotvec-offset'.
    const m = rl.interpolate('rotvec-offset', rl.quatFromRotvec(r0), rl.quatFromRotvec(r1), 0.25).matrix;
    expect(rl.matrixFromRotvec(r.offset)).toBeNear(m, 2 * EXACT);
    expect(p.rotvecLerp(r0, r1, 0).offset).toBeNear(r0, EXACT);
    expect(p.rotvecLerp(r0, r1, 1).offset).toBeNear(r1, 2 * EXACT);
  });

  test('the offset turns at a constant rate; the component-wise one does not', () => {
    const r0 = [2.8, 0, 0];
    const r1 = [0, 2.8, 0];
    const angles = (key) => {
      const qs = Array.from({ length: 11 }, (_, k) => rl.quatFromRotvec(p.rotvecLerp(r0, r1, k / 10)[key]));
      return qs.slice(1).map((q, k) => h.quatAngleBetween(qs[k], q));
    };
    const offset = angles('offset');
    for (const a of offset) expect(a).toBeCloseTo(offset[0], 13);
    const linear = angles('componentWise');
    expect(Math.max(...linear) - Math.min(...linear)).toBeGreaterThan(1e-3);
  });

  test('offset takes the shorter way round; its length is at most pi', () => {
    const r = p.rotvecLerp([0, 0, 3], [0, 0, -3], 0.25);
    // 3 rad and -3 rad about z are 2 pi - 6 = 0.283 rad apart the short way, through pi.
    expect(rl.quatFromRotvec(r.offset)).toBeQuatUpToSign(rl.quatFromRotvec([0, 0, 3 + 0.25 * (2 * PI - 6)]), TIGHT);
    expect(r.componentWise).toEqual([0, 0, 1.5]);
    expect(h.norm(r.offset)).toBeLessThanOrEqual(PI);
  });

  test('hostile input', () => {
    expect(() => p.rotvecLerp([0, 0, 0], [1, 0, 0], NaN)).toThrow('rotvecLerp: t is not a finite number');
    expect(() => p.rotvecLerp([0, 0, 0], [1.7e308, 1.7e308, 0], 0.5)).toThrow('rotvecLerp: r1 is too long');
    expect(() => p.rotvecLerp([1e300, 0, 0], [-1e300, 0, 0], 1e10)).toThrow('rotvecLerp: the result is too large to represent');
    expectClean(p.rotvecLerp([1e300, 0, 0], [-1e300, 0, 0], 0.25));
    expectClean(p.rotvecLerp([1e-300, 0, 0], [0, 5e-324, 0], 1e300));
  });
});

// interpolate(method, q0, q1, t, seq, {arc}): the longer arc, which the page
// used to make in JavaScript, now from the core. Only the quaternion methods
// and the rotation-vector offset have another arc; matrix-lerp, euler-lerp
// and rotvec-lerp interpolate numbers that have no "other way round".
describe("interpolate's options.arc", () => {
  const q0 = h.qAxisAngle([1, 2, 2], 0.4);
  const turn = 1.1; // q1 = q0 turned by 1.1 rad about u (in the object's axes)
  const u = h.unit([0, -1, 3]);
  const q1 = h.qmul(q0, h.qAxisAngle(u, turn));
  const R0 = h.quatMatrix(q0);
  // R0 turned by angle about u: the rotation at parameter t of an arc that turns by `total`.
  const along = (total, t) => h.mul(R0, h.axisAngleMatrix(u, total * t));
  const ARC_METHODS = ['slerp', 'nlerp', 'quat-lerp', 'rotvec-offset'];
  const NO_ARC = ['matrix-lerp', 'euler-lerp', 'rotvec-lerp'];
  const at = (method, t, arc, a = q0, b = q1) => rl.interpolate(method, a, b, t, 'ZYX', arc === undefined ? undefined : { arc });

  test.each(ARC_METHODS)('%s: the longer arc turns the other way round, by 2 pi - angle, from q0 to q1', (method) => {
    for (const t of [0, 0.25, 0.5, 0.75, 1]) {
      const shorter = at(method, t, 'shorter');
      const longer = at(method, t, 'longer');
      expect(shorter.isRotation && longer.isRotation).toBe(true);
      expectClean(longer);
      if (method === 'slerp' || method === 'rotvec-offset') {
        // constant speed: exactly along the arcs
        expect(shorter.matrix).toBeNear(along(turn, t), 1e-14);
        expect(longer.matrix).toBeNear(along(turn - 2 * PI, t), 1e-14);
      }
      // The ends are q0 and q1 either way.
      if (t === 0 || t === 1) expect(longer.matrix).toBeNear(shorter.matrix, 1e-14);
    }
    // Midway the two arcs are half a turn apart: the shorter at turn / 2, the longer at turn / 2 - pi.
    expect(at(method, 0.5, 'longer').matrix).toBeNear(along(turn / 2 - PI, 1), 1e-14);
    expect(at(method, 0.5, 'shorter').matrix).toBeNear(along(turn / 2, 1), 1e-14);
  });

  test.each(ARC_METHODS)('%s: every sample of the longer arc lies on it (the turn about u from q0, beyond the shorter arc)', (method) => {
    for (let k = 1; k < 10; k++) {
      const m = at(method, k / 10, 'longer').matrix;
      // R0^T m is a turn about u (or -u) by an angle in the longer arc, (turn, 2 pi) the other way.
      const rel = h.mul(h.transpose(R0), m);
      const rv = rl.rotvecFromMatrix(rel);
      const signed = h.dot(rv, u);
      expect(h.norm(h.cross(rv, u))).toBeLessThan(1e-13);
      // The longer arc goes through negative angles from 0 down to turn - 2 pi.
      const angle = signed > 0 ? signed - 2 * PI : signed;
      expect(angle).toBeLessThan(1e-13);
      expect(angle).toBeGreaterThan(turn - 2 * PI - 1e-13);
    }
  });

  test('quat-lerp on the longer arc: the norm of (1 - t) q0 - t q1', () => {
    for (const t of [0.25, 0.5, 0.9]) {
      const r = at('quat-lerp', t, 'longer');
      const c0 = h.qunit(q0);
      const c1 = h.qunit(q1);
      const sign = h.qdot(c0, c1) < 0 ? 1 : -1;
      expect(r.norm).toBeNear(
        h.qnorm(
          h.Q(
            (1 - t) * c0.w + sign * t * c1.w,
            (1 - t) * c0.x + sign * t * c1.x,
            (1 - t) * c0.y + sign * t * c1.y,
            (1 - t) * c0.z + sign * t * c1.z,
          ),
        ),
        1e-15,
      );
      expect(r.norm).toBeLessThan(at('quat-lerp', t, 'shorter').norm);
    }
  });

  test.each(ARC_METHODS)('%s: the arcs do not depend on the signs of q0 and q1', (method) => {
    for (const arc of ['shorter', 'longer'])
      for (const [a, b] of [
        [h.qneg(q0), q1],
        [q0, h.qneg(q1)],
        [h.qscale(q0, -3), h.qscale(q1, 0.5)],
      ])
        expect(rl.interpolate(method, a, b, 0.3, 'ZYX', { arc }).matrix).toBeNear(at(method, 0.3, arc).matrix, 1e-14);
  });

  test.each(NO_ARC)('%s: has no other arc, so options.arc changes nothing', (method) => {
    for (const t of [0, 0.3, 0.5, 1]) expect(at(method, t, 'longer')).toEqual(at(method, t, 'shorter'));
  });

  test('the default is the shorter arc: no options, {}, {arc: undefined}; seq may be left out before options', () => {
    for (const method of [...ARC_METHODS, ...NO_ARC]) {
      const shorter = at(method, 0.3, 'shorter');
      expect(rl.interpolate(method, q0, q1, 0.3, 'ZYX')).toEqual(shorter);
      expect(rl.interpolate(method, q0, q1, 0.3, 'ZYX', {})).toEqual(shorter);
      expect(rl.interpolate(method, q0, q1, 0.3, 'ZYX', { arc: undefined })).toEqual(shorter);
      expect(rl.interpolate(method, q0, q1, 0.3, undefined, { arc: 'longer' })).toEqual(
        rl.interpolate(method, q0, q1, 0.3, 'XYZ', { arc: 'longer' }),
      );
    }
  });

  test('interpolationCurve with longerArc follows interpolate with arc longer', () => {
    for (const method of [...ARC_METHODS, ...NO_ARC]) {
      const curve = p.interpolationCurve(method, q0, q1, { samples: 5, seq: 'ZYX', longerArc: true });
      curve.forEach((s, i) => {
        const r = at(method, i / 4, 'longer');
        expect(s.t).toBe(i / 4);
        expect(s.matrix).toEqual(r.matrix);
      });
    }
  });

  test.each([
    ["'long'", { arc: 'long' }, 'UNKNOWN_ARC', { value: 'long' }],
    ["'Longer'", { arc: 'Longer' }, 'UNKNOWN_ARC', { value: 'Longer' }],
    ["''", { arc: '' }, 'UNKNOWN_ARC', { value: '' }],
    ['a number', { arc: 1 }, 'WRONG_TYPE', { expected: 'string', received: 'number' }],
    ['null', { arc: null }, 'WRONG_TYPE', { expected: 'string', received: 'null' }],
    ['a boolean', { arc: true }, 'WRONG_TYPE', { expected: 'string', received: 'boolean' }],
  ])('arc %s: an Error %s naming options.arc', (what, options, code, params) => {
    const e = caught(() => rl.interpolate('slerp', q0, q1, 0.5, 'XYZ', options));
    expect(e).toBeInstanceOf(Error);
    expect(e.code).toBe(code);
    expect(e.params).toMatchObject({ function: 'interpolate', argument: 'options.arc', ...params });
    expect(e.message).toBe(render(e.code, e.params, 'en'));
    expect(rl.interpolate('slerp', q0, q1, 0.5)).toEqual(at('slerp', 0.5, 'shorter'));
  });

  test.each([
    ['null', null, 'null'],
    ['a string', 'longer', 'string'],
    ['a number', 1, 'number'],
    ['an array', ['longer'], 'array'],
  ])('options %s: WRONG_TYPE naming options', (what, options, received) => {
    const e = caught(() => rl.interpolate('slerp', q0, q1, 0.5, 'XYZ', options));
    expect(e.code).toBe('WRONG_TYPE');
    expect(e.params).toMatchObject({ function: 'interpolate', argument: 'options', expected: 'options', received });
  });
});
