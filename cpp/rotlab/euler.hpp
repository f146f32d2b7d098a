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

// Within this of its singular value the second angle is "locked": the split
// between first and third angle is not unique, and the third is returned as 0.
constexpr double kGimbalLockTolerance = 1e-7;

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
  bool gimbalLock;
};

Mat3 matrixFromEuler(const EulerSeq& seq, const Vec3& angles);
Quat quatFromEuler(const EulerSeq& seq, const Vec3& angles);  // w >= 0

// Straight from the quaternion (Bernardes & Viollet 2022, "Quaternion to
// Euler angles conversion: a direct, general and computationally efficient
// method"): every angle is an atan2 of a sine part and a cosine part, so none
// loses precision near 0, pi or gimbal lock the way asin/acos of a matrix
// entry does.
EulerAngles eulerFromQuat(const Quat& q, const EulerSeq& seq);
// Straight from the matrix entries, by atan2 (see euler.cpp): going through
// the quaternion would amplify its rounding near gimbal lock.
EulerAngles eulerFromMatrix(const Mat3& m, const EulerSeq& seq);

// How far the second angle is from its nearest singular value (pi/2 for
// Tait-Bryan, 0 or pi for proper Euler).
double distanceFromGimbalLock(const EulerSeq& seq, double secondAngle);

// The axis letters of the first and third rotation (as the sequence writes
// them), which line up at gimbal lock.
char axisLetter(const EulerSeq& seq, int index);

}  // namespace rotlab
