// The lecture's worked tools, for the playground's widgets: what two vectors
// have to do with each other, the axis and angle read off R - R^T, the log
// map with its two-valued half turn, angular velocity from two
// orientations, the swing-twist split, and the two ways of interpolating
// rotation vectors. Each returns the numbers a widget shows and the
// warnings a student should read; the inputs are valid (finite, non-zero
// where a direction or rotation is needed), as the API layer ensures.
#pragma once

#include <vector>

#include "analysis.hpp"
#include "types.hpp"

namespace rotlab {

// a and b (any finite vectors, zero allowed).
//   angle = atan2(|a x b|, a.b) in [0, pi], 0 when either is zero;
//   projection = (a.b / b.b) b, the part of a along b, 0 when b is zero;
//   rejection = a - projection, the part of a perpendicular to b, computed
//     as b x (a x b) / b.b, so that it keeps its relative precision when a
//     and b are nearly parallel (a - projection would cancel).
// Everything is computed from copies scaled by powers of two (crossDot),
// so nothing overflows or underflows unless the answer itself does.
// Warnings: ZERO_VECTOR (a or b is zero), PARALLEL or OPPOSITE (a x b is
// exactly zero, the case in which rotationBetween has no axis).
struct VectorInfo {
  double dot;
  Vec3 cross;
  double crossNorm;  // ‖a × b‖, the area of the parallelogram
  double normA, normB, angle;
  Vec3 projection, rejection;
  std::vector<Message> warnings;
};
VectorInfo vectorInfo(const Vec3& a, const Vec3& b);

// The axis and angle of m read the way the lecture first derives them:
// R - R^T = 2 sin(t) [u]x and trace R = 1 + 2 cos(t).
//   skew = (m - m^T) / 2, vector = vee(skew) = sin(t) u;
//   sinAngle = |vector|, cosAngle = (trace - 1) / 2,
//   angle = atan2(sinAngle, cosAngle) in [0, pi];
//   axis = vector / |vector|, undefined (hasAxis false) when vector is 0:
//   at 0 and at 180 degrees R - R^T vanishes. That is why the core itself
//   reads the axis through Shepperd's quaternion instead (axis_angle.hpp).
// m is any finite matrix; one that is not a rotation is used as given,
// with the warning NOT_ROTATION, so that a student can see what happens.
// Other warnings: AXIS_UNDEFINED (vector exactly 0), NEAR_HALF_TURN (within
// 1e-7 rad of 180 degrees, where the axis from R - R^T is mostly rounding).
struct SkewAxis {
  Mat3 skew;
  Vec3 vector;
  double sinAngle, cosAngle, angle;
  bool hasAxis;
  Vec3 axis;  // (0, 0, 0) when !hasAxis
  std::vector<Message> warnings;
};
SkewAxis skewAxis(const Mat3& m);

// log: SO(3) -> so(3) of a rotation matrix: rotvec = rotvecFromMatrix(m)
// (length in [0, pi]) and hat = [rotvec]x. Warning ANGLE_PI within 1e-7 rad
// of a half turn, where log is two-valued (r and -r).
struct So3Log {
  Vec3 rotvec;
  Mat3 hat;
  std::vector<Message> warnings;
};
So3Log so3Log(const Mat3& m);

// The constant angular velocity that turns q0 into q1 in time dt > 0, along
// the shorter arc (q0, q1 non-zero, normalised here):
//   world: q1 = exp(w dt / 2) q0, w = 2 log(q1 q0*) / dt, in fixed axes;
//   body:  q1 = q0 exp(b dt / 2), b = 2 log(q0* q1) / dt, in the object's
//          axes (b = R0^T w);
// angle = the angle of the relative rotation, in [0, pi]. Both logs are
// rotvecFromQuat's, of the w >= 0 representative: the shorter arc.
// Warning ANGLE_PI within 1e-7 rad of a half turn, where both arcs are
// (nearly) equally short and the sign of w is decided by rounding.
struct AngularVelocity {
  Vec3 world, body;
  double angle;
  std::vector<Message> warnings;
};
AngularVelocity angularVelocity(const Quat& q0, const Quat& q1, double dt);

// q / |q| = swing twist: twist a rotation about the unit d = axis / |axis|,
// swing a rotation about an axis perpendicular to d. With q = (w, v) and
// p = v.d, twist = (w, p d) / |(w, p)| and swing = q twist*.
//   twist is the representative with w >= 0 (and p > 0 when w = 0), so
//     twistAngle = 2 atan2(p, w) is in (-pi, pi], signed about d;
//   swing = q twist* then makes q = swing twist hold with q's own sign; its
//     w = +-|(w, p)| has the sign of q's w; swingAngle in [0, pi].
// Singular when the swing is a half turn: then w = p = 0 and every twist
// fits. The twist is returned as the identity (swing = q) with the warning
// TWIST_UNDEFINED; within 1e-7 rad of it, TWIST_NEAR_UNDEFINED (the twist
// is determined, but by numbers of the size of the distance to the
// singularity, so it changes fast).
struct SwingTwist {
  Quat swing, twist;
  double twistAngle, swingAngle;
  std::vector<Message> warnings;
};
SwingTwist swingTwist(const Quat& q, const Vec3& axis);

// The lecture's two ways of interpolating rotation vectors r0, r1 at t:
//   componentWise = (1 - t) r0 + t r1, which does not follow the rotation;
//   offset = the rotation vector of exp(t log(R1 R0^T)) R0, along the
//     shorter arc, which turns at a constant rate (the same rotation as
//     interpolate's 'rotvec-offset', R0 exp(t log(R0^T R1)), written in
//     fixed axes). Its length is in [0, pi]: at t = 0 it is r0 itself only
//     when |r0| <= pi.
// apart: the angle between the two rotations, in [0, pi].
struct RotvecLerp {
  Vec3 componentWise, offset;
  double apart;
};
RotvecLerp rotvecLerp(const Vec3& r0, const Vec3& r1, double t);

}  // namespace rotlab
