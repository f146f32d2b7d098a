// Euler angles for all 24 sequence strings.
//
// Upper case is intrinsic (axes move with the object): "XYZ" with [a, b, c]
// is Rx(a) Ry(b) Rz(c). Lower case is extrinsic (fixed world axes): "xyz" with
// [a, b, c] is Rz(c) Ry(b) Rx(a), as scipy's Rotation.from_euler. An
// extrinsic sequence is the intrinsic one read backwards, with its angles
// reversed; everything below is written once, for intrinsic sequences.
//
// Results: first and third angle in (-pi, pi]; second in [-pi/2, pi/2]
// (Tait-Bryan) or [0, pi] (proper Euler).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "types.hpp"

namespace rotlab {

// Gimbal lock (contract v1.2). Let delta be how far the rotation's own middle
// angle is from its singular value (EulerAngles::lockDistance). Within
// kGimbalLockTolerance the result is flagged locked: first and third angle
// are then ill-conditioned (a change of the rotation by eps moves them by up
// to eps / delta, while the combination that survives at lock, their sum or
// difference, stays put). The angles returned reproduce the rotation to a few
// ulps everywhere, inside the band too.
constexpr double kGimbalLockTolerance = 1e-7;
// Within this of lock the split is not unique to working precision (the
// rotation does not tell the third angle apart from 0 by more than an ulp or
// two), and the third angle is returned as 0: that costs at most about
// 2 delta, here 2^-49, and the middle angle is the one that costs least.
constexpr double kZeroThirdAngleDistance = 0x1p-50;

struct EulerSeq {
  int axes[3];     // 0 = x, 1 = y, 2 = z, in the order the string names them
  bool intrinsic;  // upper case
  bool proper() const { return axes[0] == axes[2]; }
  std::string name() const;  // back to the string, "XYZ" or "xyz"
};

// One of the 12 axis sequences, all upper or all lower case; anything else
// (mixed case, "XXY", "XY") is not a sequence.
std::optional<EulerSeq> parseEulerSeq(std::string_view s);

struct EulerAngles {
  Vec3 angles;
  bool gimbalLock;  // lockDistance <= kGimbalLockTolerance
  // delta in radians, in [0, pi/2]: the distance of the rotation's own middle
  // angle from its nearest singular value (pi/2 or -pi/2 for Tait-Bryan, the
  // nearer of 0 and pi for proper Euler), for every result. Computed from the
  // parts that vanish at lock, as atan2(vanishing, other): the length of the
  // two matrix entries beside the sine entry, or the shorter of the
  // quaternion path's P and Q (euler.cpp); so it keeps its relative
  // precision next to lock, where pi/2 - |b| would be only ulp(pi/2) = 2e-16
  // accurate. Within about an ulp of the returned middle angle's distance
  // (distanceFromGimbalLock), but for the fitted middle angle at lock.
  double lockDistance;
};

Mat3 matrixFromEuler(const EulerSeq& seq, const Vec3& angles);
Quat quatFromEuler(const EulerSeq& seq, const Vec3& angles);  // w >= 0

// How each angle's atan2 is rounded to the nearest double: by Ziv's two
// steps (atan2.hpp), or by the slow double-double atan2 alone, the reference
// that the two steps equal bit for bit (tests/native/euler_test.cpp).
enum class Rounding { Ziv, SlowAtan2Only };

// Straight from the quaternion (Bernardes & Viollet 2022, "Quaternion to
// Euler angles conversion: a direct, general and computationally efficient
// method"): every angle is an atan2 of a sine part and a cosine part, so none
// loses precision near 0, pi or gimbal lock the way asin/acos of a matrix
// entry does.
EulerAngles eulerFromQuat(const Quat& q, const EulerSeq& seq, Rounding rounding = Rounding::Ziv);
// Straight from the matrix entries, by atan2 (see euler.cpp): going through
// the quaternion would amplify its rounding near gimbal lock.
EulerAngles eulerFromMatrix(const Mat3& m, const EulerSeq& seq, Rounding rounding = Rounding::Ziv);

// How far the second angle is from its nearest singular value (pi/2 for
// Tait-Bryan, 0 or pi for proper Euler).
double distanceFromGimbalLock(const EulerSeq& seq, double secondAngle);

// The axis letters of the first and third rotation (as the sequence writes
// them), which line up at gimbal lock.
char axisLetter(const EulerSeq& seq, int index);

}  // namespace rotlab
