// Quaternions q = w + xi + yj + zk (Hamilton), rotating p by q p q*.
//
// Functions that use a quaternion as a rotation normalise it themselves;
// the algebra (multiply, conjugate, inverse) works on raw quaternions.
#pragma once

#include "doubledouble.hpp"
#include "types.hpp"

namespace rotlab {

// Length of 4 doubles without overflow or underflow (defined in vector.cpp,
// beside the 3-vector version).
double norm4(const double* a);
// x / |x| in place for n numbers not all zero, safe for subnormal lengths
// (vector.cpp, beside unit()).
void unitInPlace(double* x, int n);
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
