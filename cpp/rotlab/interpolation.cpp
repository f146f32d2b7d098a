#include "interpolation.hpp"

#include <cmath>

#include "axis_angle.hpp"
#include "kernels.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace rotlab {

namespace {

enum class Arc { Shorter, Longer };

// q1 flipped onto q0's hemisphere (the other one for the longer arc); both
// normalised.
void chooseArc(const Quat& q0, const Quat& q1, Quat& a, Quat& b, Arc arc = Arc::Shorter) {
  a = normalized(q0);
  b = normalized(q1);
  if ((kernel::dot(kernel::fromQuat(a), kernel::fromQuat(b)) < 0) == (arc == Arc::Shorter)) b = -b;
}

Quat slerpArc(const Quat& q0, const Quat& q1, double t, Arc arc) {
  Quat a, b;
  chooseArc(q0, q1, a, b, arc);
  // norm() is sqrt of the plain sum of squares wherever that sum is in the
  // normal range (as the batch pairs compute it), and scaled beyond it.
  const double dn = norm(a - b), pn = norm(a + b);
  if (dn == 0) return a;
  kernel::Q4<double> q;
  kernel::slerpFromNorms(kernel::fromQuat(a), kernel::fromQuat(b), dn, pn, t, q);
  return kernel::toQuat(q);
}

Quat lerp(const Quat& a, const Quat& b, double t) {
  const double s = 1 - t;
  return Quat(s * a.w + t * b.w, s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z);
}

}  // namespace

Quat slerp(const Quat& q0, const Quat& q1, double t) { return slerpArc(q0, q1, t, Arc::Shorter); }

namespace {
Quat nlerpArc(const Quat& q0, const Quat& q1, double t, Arc arc) {
  Quat a, b;
  chooseArc(q0, q1, a, b, arc);
  return normalized(lerp(a, b, t));
}
}  // namespace

Quat nlerp(const Quat& q0, const Quat& q1, double t) { return nlerpArc(q0, q1, t, Arc::Shorter); }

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

namespace {

Interpolated interpolateArc(Method method, const Quat& q0, const Quat& q1, double t, const EulerSeq& seq, Arc arc) {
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
      Vec3 r = rotvecFromQuat(conjugate(a) * normalized(q1));
      // The long way: the same axis, turned by angle - 2 pi.
      const double angle = norm(r);
      if (arc == Arc::Longer && angle > 0) r *= (angle - 2 * kPi) / angle;
      m = matrixFromQuat(a * quatFromRotvec(t * r));
      break;
    }
    case Method::QuatLerp: {
      Quat a, b;
      chooseArc(q0, q1, a, b, arc);
      const Quat p = lerp(a, b, t);
      length = norm(p);
      if (length > 0) m = matrixFromQuat(p);
      break;
    }
    case Method::Nlerp:
      m = matrixFromQuat(nlerpArc(q0, q1, t, arc));
      break;
    case Method::Slerp:
      m = matrixFromQuat(slerpArc(q0, q1, t, arc));
      break;
  }
  return {m, checkMatrix(m).isRotation, length, method == Method::QuatLerp};
}

// The rotation a sample stands for: itself, or the nearest one.
Quat asRotation(const Interpolated& i) { return quatFromMatrix(i.isRotation ? i.matrix : nearestRotation(i.matrix)); }

double angleBetween(const Quat& a, const Quat& b) { return axisAngleFromQuat(conjugate(a) * b).angle; }

}  // namespace

Interpolated interpolate(Method method, const Quat& q0, const Quat& q1, double t, const EulerSeq& seq, bool longerArc) {
  return interpolateArc(method, q0, q1, t, seq, longerArc ? Arc::Longer : Arc::Shorter);
}

std::vector<CurveSample> interpolationCurve(Method method, const Quat& q0, const Quat& q1, int samples,
                                            const EulerSeq& seq, bool longerArc, const Vec3& point) {
  const Arc arc = longerArc ? Arc::Longer : Arc::Shorter;
  std::vector<CurveSample> out(samples);
  std::vector<Quat> rotations(samples);
  for (int i = 0; i < samples; ++i) {
    CurveSample& s = out[i];
    s.t = static_cast<double>(i) / (samples - 1);
    s.at = interpolateArc(method, q0, q1, s.t, seq, arc);
    const MatrixCheck c = checkMatrix(s.at.matrix);
    s.determinant = c.determinant;
    s.orthogonalityError = c.orthogonalityError;
    s.point = s.at.matrix * point;
    rotations[i] = asRotation(s.at);
  }
  // Central differences inside, one-sided at the ends.
  for (int i = 0; i < samples; ++i) {
    const int lo = i > 0 ? i - 1 : i, hi = i + 1 < samples ? i + 1 : i;
    out[i].angularSpeed = angleBetween(rotations[lo], rotations[hi]) / (out[hi].t - out[lo].t);
  }
  return out;
}

}  // namespace rotlab
