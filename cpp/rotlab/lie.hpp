// The exp and log maps as the lecture writes them: of unit quaternions
// (exp of a pure quaternion, log back to its vector part), and the hat and
// vee operators between vectors and skew-symmetric matrices.
//
// The rotation-vector forms, exp: R^3 -> SO(3) and log back, are
// quatFromRotvec / matrixFromRotvec and rotvecFromQuat / rotvecFromMatrix
// (axis_angle.hpp); they are written on top of quatExp and quatLog here:
// quatFromRotvec(r) = quatExp(r / 2), rotvecFromQuat(q) = 2 quatLog(q) of the
// w >= 0 representative.
#pragma once

#include "doubledouble.hpp"
#include "types.hpp"

namespace rotlab {

// exp(0, v) = (cos t, sin t v / t) with t = |v|, for any finite v whose
// length is finite. sin(t)/t is evaluated as it stands: sin is accurate for
// tiny arguments and the quotient is then correctly rounded, so the only
// special case is t = 0 exactly, where the answer is exactly (1, 0, 0, 0)
// (Sophus switches to a Taylor series below 1e-10; in double precision the
// direct quotient is already as good there). |v| > pi/2 gives w < 0: this
// is the quaternion exponential, not a canonical representative.
Quat quatExp(const Vec3& v);

// The vector part of log(q / |q|) for q non-zero: atan2(|u|, w) u / |u| with
// u = (x, y, z), half the rotation angle along the axis, of length in
// [0, pi]. Of q as given, not of its w >= 0 representative: log(-q) is
// (pi - t) (-u/|u|) when log(q) is t u/|u|, the two differ by pi along the
// axis, a half turn of the half angle (their doubles, the rotation vectors,
// differ by a full turn and are the same rotation). The scalar part
// ln |q| is not returned. At u = 0 the axis is undefined: log(1) = 0, and
// log(-1) is pi times any unit vector, returned as (pi, 0, 0).
Vec3 quatLog(const Quat& q);

// The polar form behind quatLog and the axis-angle of a quaternion, in
// double-double: q / |q| = (cos h, sin h u), u the unit axis and h in
// [0, pi] the half angle, for q with a non-zero vector part. Each result
// rounded from it once has only the error of atan2 (or, near the identity,
// none but the rounding): the axis, u h, 2 h, u 2 h.
struct QuatPolar {
  dd::DD axis[3], half;
};
// HalfAngle::Rounded: the half angle only as its nearest double (a low part
// of 0), all the axis-angle needs, by Ziv's method at a fraction of the cost
// of the double-double atan2, and the same double as that atan2's .hi (the
// fast one decides only where its error bound puts the exact angle on one
// side of a midpoint; the slow one, more accurate, rounds to that side too).
enum class HalfAngle { DoubleDouble, Rounded };
QuatPolar polar(const Quat& q, HalfAngle half = HalfAngle::DoubleDouble);

// The same of a quaternion given in double-double (w, x, y, z), such as the
// quaternion of a matrix in quatOfMatrixDD (quaternion.hpp).
QuatPolar polar(const dd::DD q[4], HalfAngle half = HalfAngle::DoubleDouble);

// [v]x, the matrix with [v]x w = v x w:
//   [[0, -z, y], [z, 0, -x], [-y, x, 0]].
Mat3 hat(const Vec3& v);

// The vector of a skew-symmetric s, the inverse of hat: (s21, s02, s10)
// with s_ij row i, column j, read from the lower-left of each pair.
Vec3 vee(const Mat3& s);

// (m - m^T) / 2, entry by entry as m_ij / 2 - m_ji / 2, which cannot
// overflow (and equals the rounded (m_ij - m_ji) / 2 otherwise: halving is
// exact).
Mat3 skewPart(const Mat3& m);

}  // namespace rotlab
