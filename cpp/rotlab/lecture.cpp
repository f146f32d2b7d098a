#include "lecture.hpp"

#include "messages.gen.hpp"

#include <cmath>
#include <string>

#include "axis_angle.hpp"
#include "lie.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace rotlab {

namespace {

bool isZero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// v 2^e, exactly (short of overflow and subnormals).
Vec3 ldexp3(const Vec3& v, int e) { return {std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e)}; }

// Within kAxisTolerance of a half turn: the threshold of AXIS_SIGN_AMBIGUOUS.
bool nearHalfTurn(double angle) { return angle >= kPi - kAxisTolerance; }

}  // namespace

VectorInfo vectorInfo(const Vec3& a, const Vec3& b) {
  VectorInfo r{};
  const ScaledPair p = scaledPair(a, b);
  r.dot = std::ldexp(p.dot, p.ea + p.eb);
  r.cross = ldexp3(p.cross, p.ea + p.eb);
  r.crossNorm = std::ldexp(norm(p.cross), p.ea + p.eb);
  r.normA = norm(a);
  r.normB = norm(b);
  const bool zeroA = isZero(a), zeroB = isZero(b);
  if (zeroA || zeroB) {
    r.warnings.push_back(msg::zeroVector(zeroA, zeroB));
    r.rejection = a;  // a - 0
    return r;
  }
  r.angle = std::atan2(norm(p.cross), p.dot);
  if (isZero(p.cross)) r.warnings.push_back(p.dot > 0 ? msg::parallel() : msg::opposite());
  // With a = 2^ea a', b = 2^eb b': (a.b / b.b) b = 2^ea (a'.b' / b'.b') b',
  // and b x (a x b) / b.b = 2^ea b' x (a' x b') / b'.b', where a' x b' is
  // already there, accurate to an ulp per component even when tiny.
  const double bb = glm::dot(p.b, p.b);
  r.projection = ldexp3((p.dot / bb) * p.b, p.ea);
  r.rejection = ldexp3(crossAccurate(p.b, p.cross) / bb, p.ea);
  return r;
}

SkewAxis skewAxis(const Mat3& m) {
  SkewAxis s{};
  s.skew = skewPart(m);
  s.vector = vee(s.skew);
  s.sinAngle = norm(s.vector);
  // (trace - 1) / 2 with every term halved first (exact), so that nothing
  // overflows on the way unless the answer itself does.
  s.cosAngle = at(m, 0, 0) / 2 + at(m, 1, 1) / 2 + at(m, 2, 2) / 2 - 0.5;
  s.angle = std::atan2(s.sinAngle, s.cosAngle);
  s.hasAxis = s.sinAngle > 0;
  s.axis = s.hasAxis ? unit(s.vector) : Vec3(0.0);

  const MatrixCheck c = checkMatrix(m);
  if (!c.isRotation) {
    const double one = s.sinAngle * s.sinAngle + s.cosAngle * s.cosAngle;
    s.warnings.push_back(msg::matrixNotRotation(c.orthogonalityError, c.determinant, one));
  }
  if (!s.hasAxis)
    s.warnings.push_back(msg::skewZero(!(s.cosAngle > 0)));
  else if (nearHalfTurn(s.angle))
    s.warnings.push_back(msg::nearHalfTurn(s.sinAngle, kAxisTolerance));
  return s;
}

So3Log so3Log(const Mat3& m) {
  So3Log l;
  l.rotvec = rotvecFromMatrix(m);
  l.hat = hat(l.rotvec);
  if (nearHalfTurn(norm(l.rotvec))) l.warnings.push_back(msg::logHalfTurn(kAxisTolerance));
  return l;
}

AngularVelocity angularVelocity(const Quat& q0, const Quat& q1, double dt) {
  AngularVelocity v;
  const Quat a = normalized(q0), b = normalized(q1);
  const Quat world = multiply(b, conjugate(a)), body = multiply(conjugate(a), b);
  v.world = rotvecFromQuat(world) / dt;
  v.body = rotvecFromQuat(body) / dt;
  v.angle = axisAngleFromQuat(world).angle;
  if (nearHalfTurn(v.angle)) v.warnings.push_back(msg::velocityHalfTurn(kAxisTolerance));
  return v;
}

SwingTwist swingTwist(const Quat& q0, const Vec3& axis) {
  SwingTwist r;
  const Quat q = normalized(q0);
  const Vec3 d = unit(axis);
  double w = q.w, p = glm::dot(Vec3(q.x, q.y, q.z), d);
  if (w == 0 && p == 0) {
    r.swing = q;
    r.twist = Quat(1, 0, 0, 0);
    r.twistAngle = 0;
    r.swingAngle = kPi;
    r.warnings.push_back(msg::twistUndefined());
    return r;
  }
  // The twist (w, p d) / |(w, p)|, in the sign with w >= 0 (p > 0 at w = 0)
  // so that its angle 2 atan2(p, w) falls in (-pi, pi].
  if (w < 0 || (w == 0 && p < 0)) w = -w, p = -p;
  r.twistAngle = 2 * std::atan2(p, w);
  const double n = std::hypot(w, p);
  w /= n, p /= n;
  r.twist = Quat(w, p * d.x, p * d.y, p * d.z);
  r.swing = multiply(q, conjugate(r.twist));
  r.swingAngle = axisAngleFromQuat(r.swing).angle;
  if (nearHalfTurn(r.swingAngle)) r.warnings.push_back(msg::twistNearUndefined(kAxisTolerance, 2e-16 / n));
  return r;
}

RotvecLerp rotvecLerp(const Vec3& r0, const Vec3& r1, double t) {
  RotvecLerp r;
  r.componentWise = (1 - t) * r0 + t * r1;
  // log(R1 R0^T) in quaternions; rotvecFromQuat takes the w >= 0
  // representative, so the offset goes the shorter way.
  const Quat q0 = quatFromRotvec(r0);
  const Vec3 step = rotvecFromQuat(multiply(quatFromRotvec(r1), conjugate(q0)));
  r.offset = rotvecFromQuat(multiply(quatFromRotvec(t * step), q0));
  r.apart = axisAngleFromQuat(multiply(quatFromRotvec(r.offset), conjugate(quatFromRotvec(r.componentWise)))).angle;
  return r;
}

}  // namespace rotlab
