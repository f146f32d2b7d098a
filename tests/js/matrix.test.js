'use strict';
// Contract v1, "Matrices": checkMatrix (any finite 3x3) and nearestRotation
// (the closest rotation in the Frobenius norm, det +1 also for det <= 0).

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, I3 } = h;
const TIGHT = 1e-14;

// Non-symmetric rotations.
const U = h.axisAngleMatrix([1, -2, 3], 0.9);
const V = h.axisAngleMatrix([-2, 0.5, 1], 2.3);
const svd = (s1, s2, s3) => h.mulAll(U, h.diag(s1, s2, s3), h.transpose(V));

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

describe('checkMatrix', () => {
  test('a rotation: determinant 1, orthogonality error ~0, isRotation', () => {
    const r = rl.checkMatrix(U);
    expect(r.determinant).toBeNear(1, TIGHT);
    expect(r.orthogonalityError).toBeLessThan(1e-14);
    expect(r.isRotation).toBe(true);
  });

  test('the identity is exact', () => {
    expect(rl.checkMatrix(I3())).toEqual({ determinant: 1, orthogonalityError: 0, isRotation: true });
  });

  test('2 I: determinant 8, error ||4I - I||_F = sqrt(27), not a rotation', () => {
    const r = rl.checkMatrix(h.diag(2, 2, 2));
    expect(r.determinant).toBeNear(8, TIGHT);
    expect(r.orthogonalityError).toBeNear(Math.sqrt(27), TIGHT);
    expect(r.isRotation).toBe(false);
  });

  test('an orthogonal reflection: determinant -1, error 0, not a rotation', () => {
    const m = h.mul(U, h.diag(1, 1, -1));
    const r = rl.checkMatrix(m);
    expect(r.determinant).toBeNear(-1, TIGHT);
    expect(r.orthogonalityError).toBeLessThan(1e-14);
    expect(r.isRotation).toBe(false);
  });

  test('the zero matrix: determinant 0, error sqrt(3), not a rotation', () => {
    const r = rl.checkMatrix([
      [0, 0, 0],
      [0, 0, 0],
      [0, 0, 0],
    ]);
    expect(r.determinant).toBe(0);
    expect(r.orthogonalityError).toBeNear(Math.sqrt(3), TIGHT);
    expect(r.isRotation).toBe(false);
  });

  test('a general non-symmetric matrix: determinant and ||m^T m - I||_F as defined', () => {
    const m = [
      [1, 2, 3],
      [0, 4, 5],
      [1, 0, 6],
    ];
    const r = rl.checkMatrix(m);
    expect(r.determinant).toBeNear(22, 1e-13);
    expect(r.orthogonalityError).toBeNear(h.orthogonalityError(m), 1e-13);
    expect(r.isRotation).toBe(false);
  });

  test.each([
    [0.5e-6, true],
    [0.99e-6, true],
    [1.01e-6, false],
    [2e-6, false],
  ])('orthogonality error %p: isRotation %p (threshold 1e-6)', (err, want) => {
    // U diag(1 + d, 1, 1): error (1 + d)^2 - 1 = err exactly when d = sqrt(1 + err) - 1.
    const d = Math.sqrt(1 + err) - 1;
    const m = h.mul(U, h.diag(1 + d, 1, 1));
    const r = rl.checkMatrix(m);
    expect(r.orthogonalityError).toBeNear(err, 1e-15);
    expect(r.isRotation).toBe(want);
    expect(r.determinant).toBeNear(1 + d, TIGHT);
  });

  test.each([1e160, 1e200, 1e300])('accepts any finite 3x3, also %p R (not a rotation)', (scale) => {
    let r;
    expect(() => {
      r = rl.checkMatrix(h.mscale(U, scale));
    }).not.toThrow();
    expect(r.isRotation).toBe(false);
  });

  test.each([1e-120, 1e-200, 1e-300])('accepts any finite 3x3, also %p R: determinant and error', (scale) => {
    const r = rl.checkMatrix(h.mscale(U, scale));
    expect(r.isRotation).toBe(false);
    expect(r.determinant).toBeGreaterThanOrEqual(0);
    expect(r.orthogonalityError).toBeNear(Math.sqrt(3), 1e-12);
  });

  test('a small orthogonality error with det < 0 is still not a rotation', () => {
    const m = h.mul(U, h.diag(-1 - 1e-8, 1, 1));
    expect(rl.checkMatrix(m).isRotation).toBe(false);
  });
});

describe('nearestRotation', () => {
  const expectRotation = (m) => {
    expect(h.orthogonalityError(m)).toBeLessThan(1e-14);
    expect(h.det(m)).toBeNear(1, TIGHT);
  };

  test('a rotation is its own nearest rotation', () => {
    expect(rl.nearestRotation(U)).toBeNear(U, TIGHT);
    expect(rl.nearestRotation(I3())).toBeNear(I3(), TIGHT);
  });

  test('U diag(3, 2, 0.5) V^T gives U V^T (polar factor)', () => {
    const r = rl.nearestRotation(svd(3, 2, 0.5));
    expectRotation(r);
    expect(r).toBeNear(h.mul(U, h.transpose(V)), 1e-13);
  });

  test('a scaled rotation 1.1 R gives R', () => {
    expect(rl.nearestRotation(h.mscale(U, 1.1))).toBeNear(U, TIGHT);
  });

  test.each([1e-300, 1e-200, 1e-160, 1e-100, 1e-20, 1e20, 1e100, 1e150, 1e155, 1e160, 1e200, 1e300])(
    'any finite scale: %p R gives R',
    (scale) => {
      expect(rl.nearestRotation(h.mscale(U, scale))).toBeNear(U, 1e-13);
    },
  );

  test.each([1e-200, 1e200])('any finite scale: %p U diag(3, 2, -0.5) V^T gives U V^T', (scale) => {
    expect(rl.nearestRotation(h.mscale(svd(3, 2, -0.5), scale))).toBeNear(h.mul(U, h.transpose(V)), 1e-13);
  });

  test('det < 0, U diag(3, 2, -0.5) V^T: the smallest singular direction flips, giving U V^T', () => {
    const r = rl.nearestRotation(svd(3, 2, -0.5));
    expectRotation(r);
    expect(r).toBeNear(h.mul(U, h.transpose(V)), 1e-13);
  });

  test('det < 0, U diag(3, -2, 0.5) V^T: gives U diag(1, -1, -1) V^T', () => {
    const r = rl.nearestRotation(svd(3, -2, 0.5));
    expectRotation(r);
    expect(r).toBeNear(h.mulAll(U, h.diag(1, -1, -1), h.transpose(V)), 1e-13);
  });

  test('det = 0, U diag(3, 2, 0) V^T: gives U V^T', () => {
    const r = rl.nearestRotation(svd(3, 2, 0));
    expectRotation(r);
    expect(r).toBeNear(h.mul(U, h.transpose(V)), 1e-13);
  });

  test('an orthogonal reflection U diag(1, 1, -1): a rotation at the least distance, 2', () => {
    // All singular values are 1, so several rotations are equally close; any one will do.
    const m = h.mul(U, h.diag(1, 1, -1));
    const r = rl.nearestRotation(m);
    expectRotation(r);
    expect(h.frobenius(h.mdiff(m, r))).toBeNear(2, 1e-13);
  });

  test('-I: one of the half turns, at distance 2', () => {
    const m = h.diag(-1, -1, -1);
    const r = rl.nearestRotation(m);
    expectRotation(r);
    expect(h.frobenius(h.mdiff(m, r))).toBeNear(2, 1e-13);
  });

  test('the zero matrix: every rotation is equally close, the result is one', () => {
    expectRotation(
      rl.nearestRotation([
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ]),
    );
  });

  test('is idempotent', () => {
    const m = [
      [1, 2, 3],
      [0, 4, 5],
      [1, 0, 6],
    ];
    const r = rl.nearestRotation(m);
    expectRotation(r);
    expect(rl.nearestRotation(r)).toBeNear(r, TIGHT);
  });

  test('no nearby rotation is closer', () => {
    const m = [
      [1, 2, 3],
      [0, -4, 5],
      [1, 0, 6],
    ];
    const r = rl.nearestRotation(m);
    const dist = h.frobenius(h.mdiff(m, r));
    for (const axis of [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 1, 1],
    ]) {
      for (const t of [1e-3, -1e-3]) {
        const other = h.mul(r, h.axisAngleMatrix(axis, t));
        expect(h.frobenius(h.mdiff(m, other))).toBeGreaterThanOrEqual(dist - 1e-12);
      }
    }
    // and the far side of the group is much farther
    expect(h.frobenius(h.mdiff(m, h.mul(r, h.axisAngleMatrix([1, 1, 1], PI))))).toBeGreaterThan(dist);
  });
});
