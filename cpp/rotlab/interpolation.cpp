#include "interpolation.hpp"

#include <cmath>

#include "axis_angle.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"

namespace rotlab {

namespace {

// q1 flipped onto q0's hemisphere; both normalised.
void shorterArc(const Quat& q0, const Quat& q1, Quat& a, Quat& b) {
  a = normalized(q0);
  b = normalized(q1);
  if (glm::dot(a, b) < 0) b = -b;
}

Quat lerp(const Quat& a, const Quat& b, double t) {
  const double s = 1 - t;
  return Quat(s * a.w + t * b.w, s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z);
}

}  // namespace

Quat slerp(const Quat& q0, const Quat& q1, double t) {
  Quat a, b;
  shorterArc(q0, q1, a, b);
  const double omega = 2 * std::atan2(norm(a - b), norm(a + b));
  if (omega == 0) return a;
  const double s = std::sin(omega);
  const double ka = std::sin((1 - t) * omega) / s, kb = std::sin(t * omega) / s;
  return Quat(ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z);
}

Quat nlerp(const Quat& q0, const Quat& q1, double t) {
  Quat a, b;
  shorterArc(q0, q1, a, b);
  return normalized(lerp(a, b, t));
}

std::optional<Method> parseMethod(std::string_view n) {
  if (n == "matrix-lerp") return Method::MatrixLerp;
  if (n == "euler-lerp") return Method::EulerLerp;
  if (n == "rotvec-lerp") return Method::RotvecLerp;
  if (n == "rotvec-offset") return Method::RotvecOffset;
  if (n == "quat-lerp") return Method::QuatLerp;
  if (n == "nlerp") return Method::Nlerp;
  if (n == "slerp") return Method::Slerp;
  return std::nullopt;
}

Interpolated interpolate(Method method, const Quat& q0, const Quat& q1, double t, const EulerSeq& seq) {
  Mat3 m(1.0);
  double length = 1;
  switch (method) {
    case Method::MatrixLerp:
      m = (1 - t) * matrixFromQuat(q0) + t * matrixFromQuat(q1);
      break;
    case Method::EulerLerp: {
      const Vec3 e0 = eulerFromQuat(q0, seq).angles, e1 = eulerFromQuat(q1, seq).angles;
      m = matrixFromEuler(seq, (1 - t) * e0 + t * e1);
      break;
    }
    case Method::RotvecLerp:
      m = matrixFromRotvec((1 - t) * rotvecFromQuat(q0) + t * rotvecFromQuat(q1));
      break;
    case Method::RotvecOffset: {
      // R0 exp(t log(R0^T R1)), in quaternions; log is the principal one
      // (angle <= pi), so the offset takes the shorter way.
      const Quat a = normalized(q0);
      const Quat offset = quatFromRotvec(t * rotvecFromQuat(conjugate(a) * normalized(q1)));
      m = matrixFromQuat(a * offset);
      break;
    }
    case Method::QuatLerp: {
      Quat a, b;
      shorterArc(q0, q1, a, b);
      const Quat p = lerp(a, b, t);
      length = norm(p);
      if (length > 0) m = matrixFromQuat(p);
      break;
    }
    case Method::Nlerp:
      m = matrixFromQuat(nlerp(q0, q1, t));
      break;
    case Method::Slerp:
      m = matrixFromQuat(slerp(q0, q1, t));
      break;
  }
  return {m, checkMatrix(m).isRotation, length};
}

}  // namespace rotlab
