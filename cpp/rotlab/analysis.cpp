#include "analysis.hpp"

#include <cmath>

#include "matrix.hpp"
#include "messages.gen.hpp"
#include "quaternion.hpp"

namespace rotlab {

double roundingOrthogonalityBound(int digits) {
  const double delta = 0.5 * std::pow(10.0, 1 - digits);
  const double d = 3 * delta;
  return 2 * d + d * d;
}

double roundingUnitBound(int digits) { return 2 * 0.5 * std::pow(10.0, 1 - digits); }

namespace {

// At gimbal lock only a + c or a - c is well determined. Which one depends on
// the sequence and on which singular value was hit; rather than tabulate 24
// cases, shift the pair both ways and keep the shift that reproduces the
// rotation: that is also the example of a second triple for the sentence.
Message gimbalLockWarning(const EulerSeq& seq, const EulerAngles& e, double distance) {
  const Mat3 target = matrixFromEuler(seq, e.angles);
  const double shift = kPi / 6;
  const Vec3& a = e.angles;
  const Vec3 sum(a.x - shift, a.y, a.z + shift), diff(a.x + shift, a.y, a.z + shift);
  auto gap = [&](const Vec3& angles) {
    const Mat3 d = matrixFromEuler(seq, angles) - target;
    double s = 0;
    for (int i = 0; i < 3; ++i) s += glm::dot(d[i], d[i]);
    return s;
  };
  const bool isSum = gap(sum) <= gap(diff);
  const bool exact = distance <= kZeroThirdAngleDistance;
  return msg::gimbalLock(seq, distance, kGimbalLockTolerance, a.y, a, isSum ? sum : diff, isSum, exact);
}

void eulerWarnings(const EulerSeq& seq, const EulerAngles& e, std::vector<Message>& out) {
  const double d = e.lockDistance;
  if (e.gimbalLock) {
    out.push_back(gimbalLockWarning(seq, e, d));
  } else if (d <= kNearGimbalLock) {
    const double singular = seq.proper() ? (e.angles.y < 0.5 * kPi ? 0 : kPi) : std::copysign(0.5 * kPi, e.angles.y);
    out.push_back(msg::nearGimbalLock(seq, d, kNearGimbalLock, e.angles.y, singular));
  }
}

void axisWarnings(double angle, std::vector<Message>& out) {
  if (angle <= kAxisTolerance) out.push_back(msg::axisUndefined(angle, kAxisTolerance));
  if (angle >= kPi - kAxisTolerance) out.push_back(msg::axisSignAmbiguous(angle, kAxisTolerance));
}

// A matrix as typed: kept when it is a rotation, else its nearest rotation,
// with warnings that say why. Typed to `digits` significant digits, a matrix
// off by no more than that rounding can cause is a rotation as typed
// (ROUNDED_ROTATION, said calmly) rather than NOT_ORTHOGONAL.
Mat3 matrixWarnings(const Mat3& m, int digits, std::vector<Message>& out) {
  const MatrixCheck c = checkMatrix(m);
  if (c.isRotation) return m;
  if (c.orthogonalityError > kRotationTolerance) {
    const double rounding = digits > 0 ? roundingOrthogonalityBound(digits) : 0;
    if (c.orthogonalityError <= rounding)
      out.push_back(msg::roundedRotation(c.orthogonalityError, digits, rounding));
    else
      out.push_back(msg::notOrthogonal(c.orthogonalityError, kRotationTolerance));
  }
  // An orthogonal matrix that fails has det = -1: a reflection, possibly
  // without any NOT_ORTHOGONAL.
  if (c.determinant < 0) out.push_back(msg::reflection(c.determinant));
  return nearestRotation(m);
}

Quat quatWarnings(const Quat& q, int digits, std::vector<Message>& out) {
  const double n = norm(q);
  const double tolerance = digits > 0 ? std::fmax(kUnitTolerance, roundingUnitBound(digits)) : kUnitTolerance;
  if (std::fabs(n - 1) > tolerance) out.push_back(msg::notUnit(n, tolerance));
  return canonical(normalized(q));
}

}  // namespace

Analysis analyze(const RotationInput& in, const EulerSeq& report, int digits) {
  Analysis a;
  a.seq = report;
  switch (in.kind) {
    case RotationInput::Kind::Matrix:
      a.matrix = matrixWarnings(in.matrix, digits, a.warnings);
      a.quat = quatFromMatrix(a.matrix);
      break;
    case RotationInput::Kind::Quat:
      a.quat = quatWarnings(in.quat, digits, a.warnings);
      a.matrix = matrixFromQuat(a.quat);
      break;
    case RotationInput::Kind::Euler:
      a.matrix = matrixFromEuler(in.seq, in.vec);
      a.quat = quatFromEuler(in.seq, in.vec);
      break;
    case RotationInput::Kind::AxisAngle:
      a.matrix = matrixFromAxisAngle(in.vec, in.angle);
      a.quat = quatFromAxisAngle(in.vec, in.angle);
      break;
    case RotationInput::Kind::Rotvec:
      a.matrix = matrixFromRotvec(in.vec);
      a.quat = quatFromRotvec(in.vec);
      break;
  }
  a.euler = eulerFromQuat(a.quat, report);
  a.axisAngle = axisAngleFromQuat(a.quat);
  a.rotvec = rotvecFromQuat(a.quat);
  eulerWarnings(report, a.euler, a.warnings);
  axisWarnings(a.axisAngle.angle, a.warnings);
  return a;
}

}  // namespace rotlab
