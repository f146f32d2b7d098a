#include "vector.hpp"

#include <cmath>

#include "quaternion.hpp"
#include "scaling.hpp"

namespace rotlab {

namespace {

// a*d - b*c with one rounding error in all (Kahan; Jeannerod, Louvet & Muller
// 2013 bound it by 2 ulp).
double diffOfProducts(double a, double d, double b, double c) {
  const double bc = b * c;
  const double err = std::fma(-b, c, bc);
  const double dop = std::fma(a, d, -bc);
  return dop + err;
}

// The largest component of v scaled to [1, 2) by a power of two (exact), so
// that products of components cannot overflow or underflow; e is the power.
Vec3 scaledToUnitRange(Vec3 v, int& e) {
  e = scaling::exponent(&v.x, 3);
  scaling::scale(&v.x, 3, e);
  return v;
}

}  // namespace

double scaledNorm(const double* x, int n) {
  double y[4];
  for (int i = 0; i < n; ++i) y[i] = x[i];
  const int e = scaling::exponent(y, n);
  scaling::scale(y, n, e);
  return std::ldexp(std::sqrt(scaling::sumOfSquares(y, n)), e);
}

void scaledUnitInPlace(double* x, int n) {
  scaling::scale(x, n, scaling::exponent(x, n));
  const double len = std::sqrt(scaling::sumOfSquares(x, n));
  for (int i = 0; i < n; ++i) x[i] /= len;
}

Vec3 unit(const Vec3& v) {
  double a[3] = {v.x, v.y, v.z};
  unitInPlace(a, 3);
  return {a[0], a[1], a[2]};
}

double norm(const Vec3& v) {
  const double a[3] = {v.x, v.y, v.z};
  return normOf(a, 3);
}

Vec3 crossAccurate(const Vec3& a, const Vec3& b) {
  return {diffOfProducts(a.y, b.z, a.z, b.y), diffOfProducts(a.z, b.x, a.x, b.z), diffOfProducts(a.x, b.y, a.y, b.x)};
}

ScaledPair scaledPair(const Vec3& a0, const Vec3& b0) {
  ScaledPair p;
  p.a = scaledToUnitRange(a0, p.ea);
  p.b = scaledToUnitRange(b0, p.eb);
  p.cross = crossAccurate(p.a, p.b);
  p.dot = glm::dot(p.a, p.b);
  return p;
}

Vec3 perpendicular(const Vec3& a) {
  const Vec3 m = glm::abs(a);
  Vec3 e(0.0);
  if (m.x <= m.y && m.x <= m.z)
    e.x = 1;
  else if (m.y <= m.z)
    e.y = 1;
  else
    e.z = 1;
  return unit(glm::cross(a, e));
}

Quat rotationBetween(const Vec3& a0, const Vec3& b0) {
  const ScaledPair p = scaledPair(a0, b0);
  const Vec3 &a = p.a, &c = p.cross;
  const double s = norm(c), d = p.dot;
  if (s == 0) {
    if (d > 0) return Quat(1, 0, 0, 0);
    const Vec3 u = perpendicular(a);
    return canonical(Quat(0, u.x, u.y, u.z));
  }
  // Half the angle between a and b; the quaternion is (cos h, sin h * c/|c|).
  const double h = 0.5 * std::atan2(s, d);
  const Vec3 u = std::sin(h) * unit(c);
  return Quat(std::cos(h), u.x, u.y, u.z);
}

RodriguesSteps rodriguesSteps(const Vec3& axis, double angle, const Vec3& v) {
  RodriguesSteps s;
  s.axis = unit(axis);
  s.parallel = glm::dot(s.axis, v) * s.axis;
  s.perpendicular = v - s.parallel;
  s.kCrossV = glm::cross(s.axis, v);
  s.turned = s.perpendicular * std::cos(angle) + s.kCrossV * std::sin(angle);
  s.result = s.parallel + s.turned;
  return s;
}

Vec3 rodrigues(const Vec3& axis, double angle, const Vec3& v) { return rodriguesSteps(axis, angle, v).result; }

}  // namespace rotlab
