'use strict';
// Contract v1.2, Euler angles: matrixFromEuler, quatFromEuler, eulerFromMatrix,
// eulerFromQuat over all 24 sequence strings; intrinsic vs extrinsic against
// products of elementary rotations; returned ranges; gimbal lock at and beside
// every singular value (v1.2: the angles reproduce the rotation inside the
// 1e-7 band too; the third is 0 only within 2^-50 of lock).

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, ALL_SEQS, isProper } = h;
const TIGHT = 1e-14;

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// Generic angles inside the returned ranges, away from gimbal lock.
const generic = (seq) => (isProper(seq) ? [0.4, 1.9, -2.2] : [0.4, -0.9, 2.2]);
const reversed = (seq) => seq.split('').reverse().join('');
const swapCase = (seq) => (h.isIntrinsic(seq) ? seq.toLowerCase() : seq.toUpperCase());

describe.each(ALL_SEQS)('sequence %s', (seq) => {
  describe('matrixFromEuler', () => {
    test.each([[[0.3, -0.7, 1.1]], [[2.5, 1.2, -3.0]], [[-4, 5, 7.5]], [[PI / 2, PI / 2, 0]]])(
      '%j equals the product of elementary rotations',
      (angles) => {
        expect(rl.matrixFromEuler(seq, angles)).toBeNear(h.eulerMatrix(seq, angles), TIGHT);
      },
    );

    test('upper case and the reversed lower case sequence with reversed angles give one matrix', () => {
      const [a, b, c] = [0.3, -0.7, 1.1];
      const other = reversed(swapCase(seq));
      expect(rl.matrixFromEuler(seq, [a, b, c])).toBeNear(rl.matrixFromEuler(other, [c, b, a]), TIGHT);
    });

    test('a single nonzero angle is the elementary rotation about its axis', () => {
      for (let k = 0; k < 3; k++) {
        const angles = [0, 0, 0];
        angles[k] = 0.8;
        expect(rl.matrixFromEuler(seq, angles)).toBeNear(h.elementary(seq[k], 0.8), TIGHT);
      }
    });
  });

  describe('quatFromEuler', () => {
    test.each([[[0.3, -0.7, 1.1]], [[2.5, 1.2, -3.0]], [[3, 2, 3]], [[-4, 5, 7.5]]])(
      '%j equals the product of elementary quaternions, with w >= 0',
      (angles) => {
        const q = rl.quatFromEuler(seq, angles);
        expect(q.w).toBeGreaterThanOrEqual(0);
        expect(q).toBeNear(h.canonical(h.eulerQuat(seq, angles)), TIGHT);
      },
    );
  });

  describe.each([
    ['eulerFromMatrix', (angles) => h.eulerMatrix(seq, angles), (api, x) => api.eulerFromMatrix(x, seq)],
    ['eulerFromQuat', (angles) => h.eulerQuat(seq, angles), (api, x) => api.eulerFromQuat(x, seq)],
  ])('%s', (name, make, extract) => {
    test('generic angles come back as they were', () => {
      const angles = generic(seq);
      const r = extract(rl, make(angles));
      expect(r.gimbalLock).toBe(false);
      expect(r.angles).toBeNear(angles, 1e-13);
    });

    test('angles outside the ranges come back inside them and reproduce the rotation', () => {
      for (const angles of [
        [4, 2.5, -3.5],
        [-3.5, -2, 6],
        [PI, 0.5, PI],
        [-PI, -0.5, -PI],
      ]) {
        const r = extract(rl, make(angles));
        h.expectEulerRanges(seq, r.angles);
        expect(h.eulerMatrix(seq, r.angles)).toBeNear(h.eulerMatrix(seq, angles), 1e-13);
      }
    });

    // Singular second angles, and the side of each from which the range is
    // approached.
    const singular = isProper(seq)
      ? [
          ['0', 0, +1],
          ['pi', PI, -1],
        ]
      : [
          ['pi/2', PI / 2, -1],
          ['-pi/2', -PI / 2, +1],
        ];

    describe.each(singular)('gimbal lock at second angle %s', (label, s0, side) => {
      const [a, c] = [0.7, -1.1];

      test('exactly at lock: locked, third angle 0, reproduces the rotation', () => {
        // s0 is the double nearest the singular value, within 2^-50 of it:
        // there the split is not unique to working precision (contract v1.2).
        const r = extract(rl, make([a, s0, c]));
        expect(r.gimbalLock).toBe(true);
        expect(r.angles[2] === 0).toBe(true);
        h.expectEulerRanges(seq, r.angles);
        expect(h.eulerMatrix(seq, r.angles)).toBeNear(h.eulerMatrix(seq, [a, s0, c]), 1e-15);
      });

      test.each([1e-12, 1e-10, 1e-8, 0.99e-7])('%p rad off: locked, and the angles reproduce the rotation (contract v1.2)', (off) => {
        const b = s0 + side * off;
        const r = extract(rl, make([a, b, c]));
        expect(r.gimbalLock).toBe(true);
        h.expectEulerRanges(seq, r.angles);
        // Beyond 2^-49 of lock the split is the one that reproduces the
        // rotation, not a zero third angle. It is ill-conditioned (first and
        // third angle move by up to eps / off), but their combination, and
        // so the rotation, is kept to working precision.
        expect(r.angles[2] === 0).toBe(false);
        expect(Math.abs(r.angles[1] - b)).toBeLessThanOrEqual(1e-15);
        expect(h.eulerMatrix(seq, r.angles)).toBeNear(h.eulerMatrix(seq, [a, b, c]), 1e-14);
      });

      test.each([1.01e-7, 2e-7, 1e-6, 1e-3])('%p rad off: not locked, the angles come back', (off) => {
        const b = s0 + side * off;
        const r = extract(rl, make([a, b, c]));
        expect(r.gimbalLock).toBe(false);
        h.expectEulerRanges(seq, r.angles);
        // First and third are ill-conditioned near lock: error ~ eps / off.
        expect(r.angles).toBeNear([a, b, c], 1e-14 / off);
        expect(h.eulerMatrix(seq, r.angles)).toBeNear(h.eulerMatrix(seq, [a, b, c]), 1e-13);
      });

      test('at lock the first angle carries the combined rotation, for several splits', () => {
        for (const [a1, c1] of [
          [0, 0],
          [1, 2],
          [-2.5, 2.9],
          [3, 3],
        ]) {
          const r = extract(rl, make([a1, s0, c1]));
          expect(r.gimbalLock).toBe(true);
          expect(r.angles[2] === 0).toBe(true);
          h.expectEulerRanges(seq, r.angles);
          expect(h.eulerMatrix(seq, r.angles)).toBeNear(h.eulerMatrix(seq, [a1, s0, c1]), 1e-14);
        }
      });
    });
  });

  test('eulerFromQuat: a non-unit, negated quaternion is the same rotation', () => {
    const q = h.eulerQuat(seq, generic(seq));
    expect(rl.eulerFromQuat(h.qscale(q, -3), seq).angles).toBeNear(generic(seq), 1e-13);
    expect(rl.eulerFromQuat(h.qscale(q, 1e-4), seq).angles).toBeNear(generic(seq), 1e-13);
  });

  test.each([
    ['x', h.diag(1, -1, -1)],
    ['y', h.diag(-1, 1, -1)],
    ['z', h.diag(-1, -1, 1)],
    [
      'z with -0 entries',
      [
        [-1, -0, 0],
        [-0, -1, -0],
        [-0, -0, 1],
      ],
    ],
    [
      'x with -0 entries',
      [
        [1, -0, -0],
        [-0, -1, -0],
        [-0, -0, -1],
      ],
    ],
  ])('exact half turns about %s: angles at the ends of their ranges stay in range', (name, m) => {
    const r = rl.eulerFromMatrix(m, seq);
    h.expectEulerRanges(seq, r.angles);
    expect(h.eulerMatrix(seq, r.angles)).toBeNear(m, 1e-15);
    const rq = rl.eulerFromQuat(rl.quatFromMatrix(m), seq);
    h.expectEulerRanges(seq, rq.angles);
    expect(h.eulerMatrix(seq, rq.angles)).toBeNear(m, 1e-15);
  });
});

// The 24 rotations that map the coordinate axes onto each other: signed
// permutation matrices with det +1. Their Euler angles sit exactly on the
// range ends (+-pi, +-pi/2, 0) and on every gimbal lock.
function cubeRotations() {
  const perms = [
    [0, 1, 2],
    [0, 2, 1],
    [1, 0, 2],
    [1, 2, 0],
    [2, 0, 1],
    [2, 1, 0],
  ];
  const out = [];
  for (const p of perms) {
    for (let signs = 0; signs < 8; signs++) {
      const m = [
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ];
      for (let i = 0; i < 3; i++) m[i][p[i]] = (signs >> i) & 1 ? -1 : 1;
      if (h.det(m) > 0) out.push(m);
    }
  }
  return out;
}

describe.each(ALL_SEQS)('the 24 axis-permuting rotations in %s', (seq) => {
  test.each(cubeRotations().map((m) => [JSON.stringify(m), m]))('%s: in range, exact, third angle 0 when locked', (name, m) => {
    for (const r of [rl.eulerFromMatrix(m, seq), rl.eulerFromQuat(rl.quatFromMatrix(m), seq)]) {
      h.expectEulerRanges(seq, r.angles);
      expect(h.eulerMatrix(seq, r.angles)).toBeNear(m, 1e-15);
      if (r.gimbalLock) expect(r.angles[2] === 0).toBe(true);
    }
  });
});

describe('intrinsic vs extrinsic, by hand', () => {
  test("'XYZ' [a, b, c] is Rx(a) Ry(b) Rz(c) and 'xyz' [a, b, c] is Rz(c) Ry(b) Rx(a)", () => {
    const [a, b, c] = [0.3, -0.7, 1.1];
    expect(rl.matrixFromEuler('XYZ', [a, b, c])).toBeNear(h.mulAll(h.Rx(a), h.Ry(b), h.Rz(c)), TIGHT);
    expect(rl.matrixFromEuler('xyz', [a, b, c])).toBeNear(h.mulAll(h.Rz(c), h.Ry(b), h.Rx(a)), TIGHT);
    expect(rl.matrixFromEuler('XYZ', [a, b, c])).not.toBeNear(rl.matrixFromEuler('xyz', [a, b, c]), 0.1);
  });

  test("'ZYZ' [a, b, c] is Rz(a) Ry(b) Rz(c) and 'zyz' [a, b, c] is Rz(c) Ry(b) Rz(a)", () => {
    const [a, b, c] = [0.3, 0.7, 1.1];
    expect(rl.matrixFromEuler('ZYZ', [a, b, c])).toBeNear(h.mulAll(h.Rz(a), h.Ry(b), h.Rz(c)), TIGHT);
    expect(rl.matrixFromEuler('zyz', [a, b, c])).toBeNear(h.mulAll(h.Rz(c), h.Ry(b), h.Rz(a)), TIGHT);
  });

  test('intrinsic axes move with the object, extrinsic ones stay: the image of x under [90deg, 90deg, 0]', () => {
    // Intrinsic: after Rx(90deg) the moved y axis is world z, and a quarter
    // turn about z takes x to y. Extrinsic: Ry(90deg) about world y takes x to -z.
    const m = rl.matrixFromEuler('XYZ', [PI / 2, PI / 2, 0]);
    expect(h.column(m, 0)).toBeNear([0, 1, 0], 1e-15);
    const e = rl.matrixFromEuler('xyz', [PI / 2, PI / 2, 0]);
    expect(h.column(e, 0)).toBeNear([0, 0, -1], 1e-15);
  });
});
