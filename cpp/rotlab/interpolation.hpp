// Interpolation between two rotations, the good way and the instructive bad
// ways the lecture compares.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "euler.hpp"
#include "types.hpp"

namespace rotlab {

// Along the shorter arc (q1 negated when q0.q1 < 0), at constant angular
// speed. The angle between q0 and q1 is 2 atan2(|q0 - q1|, |q0 + q1|), exact
// when they are nearly equal (where acos(q0.q1) is the classic failure), and
// sin(t W)/sin(W) is evaluated as it stands, which is accurate for any W > 0;
// W = 0 is q0 itself. Exact at both ends: t = 0 gives q0 and t = 1 gives the
// (possibly negated) q1, both normalised.
Quat slerp(const Quat& q0, const Quat& q1, double t);

// Normalised linear interpolation on the shorter arc.
Quat nlerp(const Quat& q0, const Quat& q1, double t);

enum class Method { MatrixLerp, EulerLerp, RotvecLerp, RotvecOffset, QuatLerp, Nlerp, Slerp };
std::optional<Method> parseMethod(std::string_view name);

struct Interpolated {
  Mat3 matrix;
  bool isRotation;       // by checkMatrix's rule
  double norm;           // length of the un-normalised quaternion (QuatLerp only)
  bool hasNorm = false;  // QuatLerp
};

// longerArc: the other way round, the long way (q1 taken as -q1 where the
// shorter arc would not, and rotvec-offset by angle - 2 pi).
Interpolated interpolate(Method method, const Quat& q0, const Quat& q1, double t, const EulerSeq& seq,
                         bool longerArc = false);

// The playground's plots, computed here so the page does no rotation math.
// One sample of a method's path from q0 (t = 0) to q1 (t = 1).
struct CurveSample {
  double t;
  Interpolated at;
  double determinant, orthogonalityError;
  // |dR/dt| as an angle per unit t: the angle between the rotations (the
  // nearest ones, for matrix lerp) of the neighbouring samples over their t
  // distance. Flat for slerp.
  double angularSpeed;
  Vec3 point;  // R(t) p: the path a point of the object traces
};

// samples >= 2, evenly spaced in [0, 1]. longerArc makes the quaternion
// methods and the rotation-vector offset go the long way round (the other
// methods do not depend on the sign of q1).
std::vector<CurveSample> interpolationCurve(Method method, const Quat& q0, const Quat& q1, int samples,
                                            const EulerSeq& seq, bool longerArc, const Vec3& point);

}  // namespace rotlab
