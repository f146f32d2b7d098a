// Quaternions q = w + xi + yj + zk (Hamilton), rotating p by q p q*.
//
// Functions that use a quaternion as a rotation normalise it themselves;
// the algebra (multiply, conjugate, inverse) works on raw quaternions.
#pragma once

#include <cmath>

#include "doubledouble.hpp"
#include "scaling.hpp"
#include "types.hpp"

namespace rotlab {

// |x| and x / |x| for n <= 4 numbers scaled by a power of two first, for
// sums of squares outside the normal range (vector.cpp).
double scaledNorm(const double* x, int n);
void scaledUnitInPlace(double* x, int n);

// Length of n <= 4 doubles without overflow or underflow: the plain root of
// the sum of squares wherever that sum is in the normal range (inline: the
// common case is a few flops), scaled beyond it.
inline double normOf(const double* x, int n) {
  const double sum = scaling::sumOfSquares(x, n);
  return scaling::safe(sum) ? std::sqrt(sum) : scaledNorm(x, n);
}
inline double norm4(const double* a) { return normOf(a, 4); }
// x / |x| in place for n <= 4 numbers not all zero, safe for subnormal
// lengths; an x unit to working precision (scaling::kUnitAsIs) is kept.
inline void unitInPlace(double* x, int n) {
  const double sum = scaling::sumOfSquares(x, n);
  if (std::fabs(sum - 1) <= scaling::kUnitAsIs) return;
  if (!scaling::safe(sum)) return scaledUnitInPlace(x, n);
  const double len = std::sqrt(sum);
  for (int i = 0; i < n; ++i) x[i] /= len;
}
double norm(const Quat& q);

// q / |q| for any non-zero q, however large or small its entries.
Quat normalized(const Quat& q);

// The representative of q's rotation with w >= 0 (and w = +0, not -0). At an
// exact half turn (w = 0) the sign is free; we make the first non-zero of x,
// y, z positive so that the answer does not depend on how it was reached.
Quat canonical(const Quat& q);

Quat multiply(const Quat& a, const Quat& b);  // a b: b applied first
Quat conjugate(const Quat& q);
// q* / |q|^2, scaled so that it overflows only when the answer does.
Quat inverse(const Quat& q);

// The rotation matrix of q (any non-zero q), as I + s(...) with s = 2/|q|^2,
// so q needs no normalisation.
Mat3 matrixFromQuat(const Quat& q);

// Shepperd (1978): the largest of the trace and the three diagonal pivots
// gives the component computed by a square root of a number >= 1; the others
// follow by division by it, never by a small number. Then normalised and made
// canonical. The matrix is used as given (a near-rotation stays near).
Quat quatFromMatrix(const Mat3& m);

// The same pivot and formulas in double-double, not normalised (for
// polar(), which is scale-invariant), w >= 0 and at w = 0 the first
// non-zero of x, y, z positive, as canonical(): for axisAngleFromMatrix and
// rotvecFromMatrix, which then round once.
void quatOfMatrixDD(const Mat3& m, dd::DD q[4]);

// v rotated by q (any non-zero q): R(q) v.
Vec3 rotateVector(const Quat& q, const Vec3& v);

// A rigid transformation (R, t) from object to world coordinates:
// p_world = R p_object + t, and back, p_object = R^T (p_world - t).
Vec3 objectToWorld(const Quat& r, const Vec3& t, const Vec3& p);
Vec3 worldToObject(const Quat& r, const Vec3& t, const Vec3& p);

}  // namespace rotlab
