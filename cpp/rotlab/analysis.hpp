// Everything the page shows for one rotation typed in any form: the other
// forms, and the warnings a student should read, with the reason.
#pragma once

#include <vector>

#include "axis_angle.hpp"
#include "euler.hpp"
#include "message.hpp"
#include "types.hpp"

namespace rotlab {

// Thresholds of the warnings (radians unless said otherwise).
constexpr double kAxisTolerance = 1e-7;            // AXIS_UNDEFINED, AXIS_SIGN_AMBIGUOUS
constexpr double kNearGimbalLock = 2 * kPi / 180;  // NEAR_GIMBAL_LOCK: within 2 degrees
constexpr double kUnitTolerance = 1e-9;            // NOT_UNIT: | |q| - 1 | above this

struct Analysis {
  Mat3 matrix;
  Quat quat;  // w >= 0
  EulerSeq seq;
  EulerAngles euler;
  AxisAngle axisAngle;
  Vec3 rotvec;
  std::vector<Message> warnings;  // codes and params (wire/codes/analysis.cjs)
};

// One rotation as typed. Only the member named by `kind` is read. The input
// is valid (finite; non-zero quaternion and axis); a matrix may be anything
// finite and is replaced by its nearest rotation when it is not one.
struct RotationInput {
  enum class Kind { Matrix, Quat, Euler, AxisAngle, Rotvec } kind;
  Mat3 matrix{1.0};
  Quat quat{1, 0, 0, 0};
  EulerSeq seq{{0, 1, 2}, true};
  Vec3 vec{0.0};  // Euler angles, axis or rotation vector
  double angle = 0;
};

// How far from orthogonal (‖MᵀM − I‖_F) a rotation typed with `digits`
// significant digits can come out by rounding alone: each entry of a
// rotation is at most 1 in size, so rounding moves it by at most
// δ = ½·10^(1−digits); with M = R + Δ, ‖MᵀM − I‖ = ‖RᵀΔ + ΔᵀR + ΔᵀΔ‖ ≤
// 2‖Δ‖ + ‖Δ‖² and ‖Δ‖_F ≤ 3δ.
double roundingOrthogonalityBound(int digits);
// The same for the length of a quaternion typed with `digits` significant
// digits: | ‖q + Δ‖ − 1 | ≤ ‖Δ‖ ≤ 2δ.
double roundingUnitBound(int digits);

// digits: the significant digits typed (the fewest among the entries), or 0
// when unknown; it decides ROUNDED_ROTATION and NOT_UNIT (contract v1.2).
Analysis analyze(const RotationInput& input, const EulerSeq& report, int digits = 0);

}  // namespace rotlab
