#include "axis_angle.hpp"

#include <cmath>
#include <initializer_list>

#include "doubledouble.hpp"
#include "kernels.hpp"
#include "lie.hpp"
#include "quaternion.hpp"
#include "scaling.hpp"
#include "vector.hpp"

namespace rotlab {

namespace {

// |v| as JavaScript's Math.hypot computes it in V8 (scaled by the largest
// component, squares summed with Kahan's compensation), so that a caller's
// Math.hypot(...v) <= Math.PI holds too.
double hypotAsV8(const Vec3& v) {
  const double big = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
  if (big == 0) return 0;
  double sum = 0, compensation = 0;
  for (double x : {v.x, v.y, v.z}) {
    const double n = std::fabs(x) / big;
    const double summand = n * n - compensation;
    const double preliminary = sum + summand;
    compensation = (preliminary - sum) - summand;
    sum = preliminary;
  }
  return std::sqrt(sum) * big;
}

bool longerThanPi(const Vec3& r) {
  return std::sqrt(glm::dot(r, r)) > kPi || std::hypot(r.x, std::hypot(r.y, r.z)) > kPi || hypotAsV8(r) > kPi;
}

}  // namespace

Quat quatFromAxisAngle(const Vec3& axis, double angle) {
  const Vec3 u = unit(axis);
  const double s = std::sin(0.5 * angle);
  return canonical(Quat(std::cos(0.5 * angle), s * u.x, s * u.y, s * u.z));
}

namespace {

// Rodrigues' formula, R = cos I + sin [u]x + (1 - cos) u u^T with u the
// axis a / |a|, entry by entry in double-double and rounded once: the only
// other errors are those of sin, cos and 1 - cos. While cos >= 1/2, 1 - cos
// is 2 sin^2(theta / 2) (full precision at small angles) and each diagonal
// entry 1 - (1 - cos)(a_j^2 + a_k^2) / |a|^2, a small correction to 1;
// beyond, 1 - cos directly (exact or rounded once, where the square's
// relative error would reach entries of size 1) and the diagonal
// cos + (1 - cos) a_i^2 / |a|^2. Measured against the quaternion's matrix:
// random 6.5e-16 -> 2.2e-16, next to pi 6.0e-16 -> 1.7e-16, half turns
// 4.8e-16 -> 1.1e-16 (Eigen: 4.5e-16, 4.6e-16, 4.4e-16). (A rotation
// vector keeps the quaternion's way: the rounding of its length would enter
// sin and cos here.)
Mat3 rodrigues(const Vec3& axis, double angle) {
  using dd::DD;
  double s, c, h, g;
  kernel::sincosOrLibm(angle, s, c);
  kernel::sincosOrLibm(0.5 * angle, h, g);
  const bool nearIdentity = c >= 0.5;
  const double t = nearIdentity ? 2 * h * h : 1 - c;
  // The axis scaled by a power of two (exact) to unit range.
  const double v[3] = {axis.x, axis.y, axis.z};
  const int e = scaling::exponent(v, 3);
  double a[3];
  for (int i = 0; i < 3; ++i) a[i] = std::ldexp(v[i], -e);
  DD n = {0, 0};
  for (double x : a) n = dd::add(n, dd::twoProd(x, x));
  const DD tn = dd::div({t, 0}, n), sr = dd::div({s, 0}, dd::sqrt(n));
  Mat3 m(0.0);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (nearIdentity) {
      const DD off = dd::mul(tn, dd::add(dd::twoProd(a[j], a[j]), dd::twoProd(a[k], a[k])));
      at(m, i, i) = dd::add({1, 0}, {-off.hi, -off.lo}).hi;
    } else {
      at(m, i, i) = dd::add({c, 0}, dd::mul(tn, dd::twoProd(a[i], a[i]))).hi;
    }
    const DD tij = dd::mul(tn, dd::twoProd(a[i], a[j])), sk = dd::mul(sr, a[k]);
    at(m, i, j) = dd::add(tij, {-sk.hi, -sk.lo}).hi;
    at(m, j, i) = dd::add(tij, sk).hi;
  }
  return m;
}

}  // namespace

Mat3 matrixFromAxisAngle(const Vec3& axis, double angle) { return rodrigues(axis, angle); }

namespace {

AxisAngle axisAngleFromPolar(const QuatPolar& p) {
  const double angle = 2 * p.half.hi;  // not std::fmin: a call in wasm
  return {Vec3(p.axis[0].hi, p.axis[1].hi, p.axis[2].hi), angle < kPi ? angle : kPi};
}

bool zeroVectorPart(const dd::DD q[4]) { return q[1].hi == 0 && q[2].hi == 0 && q[3].hi == 0; }

}  // namespace

AxisAngle axisAngleFromQuat(const Quat& q0) {
  const Quat q = canonical(q0);
  if (q.x == 0 && q.y == 0 && q.z == 0) return {Vec3(1, 0, 0), 0};
  return axisAngleFromPolar(polar(q, HalfAngle::Rounded));
}

// The matrix's quaternion in double-double, so the axis and angle are
// rounded once from it (not from a rounded quaternion).
AxisAngle axisAngleFromMatrix(const Mat3& m) {
  dd::DD q[4];
  quatOfMatrixDD(m, q);
  if (zeroVectorPart(q)) return {Vec3(1, 0, 0), 0};
  return axisAngleFromPolar(polar(q, HalfAngle::Rounded));
}

// Halving and doubling are exact, so these are bit for bit the formulas of
// the header written out.
Quat quatFromRotvec(const Vec3& v) { return canonical(quatExp(0.5 * v)); }

namespace {

// At a half turn the rotation vector's exact value u theta has length theta
// (pi, or a hair less), above the double pi: its rounded components are as
// likely as not to measure longer than pi. Among the vectors that step each
// rounded component from 1 ulp away from zero to 3 ulps toward it, this is
// the one nearest the exact value (in double-double) that no norm measures
// longer than pi.
Vec3 halfTurnRotvec(const QuatPolar& p, double wOverS, const Vec3& rounded) {
  using dd::DD;
  // theta = 2 atan2(s, w) = pi - 2 w / s to far below an ulp for w / s this
  // small, with pi's own low part (which atan2's rounded result lacks).
  const DD theta = dd::add(dd::kPi, {-2 * wOverS, 0});
  DD target[3];
  for (int i = 0; i < 3; ++i) target[i] = dd::mul(p.axis[i], theta);
  const double r[3] = {rounded.x, rounded.y, rounded.z};
  Vec3 best = rounded;
  double bestError = INFINITY;
  for (int n = 0; n < 125; ++n) {
    double c[3], error = 0;
    for (int i = 0; i < 3; ++i) {
      c[i] = r[i];
      const int steps = (i == 0 ? n : i == 1 ? n / 5 : n / 25) % 5 - 1;
      if (steps < 0 && c[i] != 0) c[i] = std::nextafter(c[i], std::copysign(INFINITY, c[i]));
      for (int step = 0; step < steps; ++step) c[i] = std::nextafter(c[i], 0.0);
      // c_i - hi is exact: a few ulps apart.
      const double d = (c[i] - target[i].hi) - target[i].lo;
      error += d * d;
    }
    const Vec3 candidate(c[0], c[1], c[2]);
    if (error < bestError && !longerThanPi(candidate)) {
      best = candidate;
      bestError = error;
    }
  }
  return best;
}

// Unit axis times angle from the polar form (lie.hpp), rounded once, except
// at a half turn (angle rounded to the double pi) where that product may
// measure longer than pi. w / s is the cosine part over the sine part.
Vec3 rotvecFromPolar(const QuatPolar& p, double wOverS) {
  const dd::DD angle = {2 * p.half.hi, 2 * p.half.lo};
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = dd::mul(p.axis[i], angle).hi;
  if (!longerThanPi(r)) return r;
  Vec3 shorter = halfTurnRotvec(p, wOverS, r);
  // The search always finds one; shortening by half-ulps is the last resort.
  for (int n = 0; n < 8 && longerThanPi(shorter); ++n) shorter *= 1 - 0x1p-53;
  return shorter;
}

}  // namespace

// 2 quatLog(q) of the w >= 0 representative (lie.hpp), bit for bit, but at
// a half turn, where the search above may change it.
Vec3 rotvecFromQuat(const Quat& q0) {
  const Quat q = canonical(q0);
  if (q.x == 0 && q.y == 0 && q.z == 0) return Vec3(0.0);
  return rotvecFromPolar(polar(q), q.w / std::hypot(q.x, std::hypot(q.y, q.z)));
}

Mat3 matrixFromRotvec(const Vec3& v) { return matrixFromQuat(quatFromRotvec(v)); }

// As axisAngleFromMatrix, from the matrix's quaternion in double-double.
Vec3 rotvecFromMatrix(const Mat3& m) {
  dd::DD q[4];
  quatOfMatrixDD(m, q);
  if (zeroVectorPart(q)) return Vec3(0.0);
  const double s = std::hypot(q[1].hi, std::hypot(q[2].hi, q[3].hi));
  return rotvecFromPolar(polar(q), q[0].hi / s);
}

}  // namespace rotlab
