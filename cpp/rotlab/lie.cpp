#include "lie.hpp"

#include <cmath>

#include "scaling.hpp"
#include "vector.hpp"

namespace rotlab {

Quat quatExp(const Vec3& v) {
  const double t = norm(v);
  if (t == 0) return Quat(1, 0, 0, 0);
  const double k = std::sin(t) / t;
  return Quat(std::cos(t), k * v.x, k * v.y, k * v.z);
}

QuatPolar polar(const Quat& q) {
  using dd::DD;
  // The vector part scaled by a power of two (exact) into unit range, so
  // its length in double-double neither underflows nor overflows; the
  // formulas below are invariant under a positive scale of q.
  double v[3] = {q.x, q.y, q.z};
  const int e = scaling::exponent(v, 3);
  scaling::scale(v, 3, e);
  DD sum = {0, 0};
  for (double c : v) sum = dd::add(sum, dd::twoProd(c, c));
  const DD s = dd::sqrt(sum);  // |(x, y, z)| / 2^e
  QuatPolar p;
  for (int i = 0; i < 3; ++i) p.axis[i] = dd::div({v[i], 0}, s);
  if (q.w > 0 && std::ldexp(s.hi, e) <= 0x1p-8 * q.w) {
    // Near the identity h = atan(x) with x = |(x, y, z)| / w, by its series
    // (the terms left out are below x^11 / 11, under 2^-88 x): no atan2
    // rounding.
    DD x = dd::div(s, {q.w, 0});
    x = {std::ldexp(x.hi, e), std::ldexp(x.lo, e)};
    const double x2 = x.hi * x.hi;
    const double series = x2 * (1.0 / 3 - x2 * (1.0 / 5 - x2 * (1.0 / 7 - x2 / 9)));
    p.half = dd::add(x, dd::mul(x, -series));
  } else {
    // atan2 of the rounded length, plus the first-order effect of the part
    // the rounding dropped: d atan2(s, w) / ds = w / (s^2 + w^2). (w / 2^e
    // is finite unless w < 0 dwarfs a subnormal vector part: h is then pi.)
    const double w = std::ldexp(q.w, -e);
    const double h = std::atan2(s.hi, w);
    p.half = std::isfinite(w) ? dd::renorm(h, s.lo * (w / (s.hi * s.hi + w * w))) : DD{h, 0};
  }
  return p;
}

Vec3 quatLog(const Quat& q) {
  const Vec3 u(q.x, q.y, q.z);
  // The half angle from a sine part and a cosine part, both of q as given
  // (atan2 is scale-invariant, so q needs no normalisation): full precision
  // near 0 and near pi, where acos(w) loses half the digits.
  if (u.x == 0 && u.y == 0 && u.z == 0) return q.w > 0 ? Vec3(0.0) : Vec3(kPi, 0, 0);
  const QuatPolar p = polar(q);
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = dd::mul(p.axis[i], p.half).hi;
  return r;
}

Mat3 hat(const Vec3& v) {
  Mat3 m(0.0);
  at(m, 0, 1) = -v.z;
  at(m, 0, 2) = v.y;
  at(m, 1, 0) = v.z;
  at(m, 1, 2) = -v.x;
  at(m, 2, 0) = -v.y;
  at(m, 2, 1) = v.x;
  return m;
}

Vec3 vee(const Mat3& s) { return {at(s, 2, 1), at(s, 0, 2), at(s, 1, 0)}; }

Mat3 skewPart(const Mat3& m) {
  Mat3 s(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) at(s, i, j) = at(m, i, j) / 2 - at(m, j, i) / 2;
  return s;
}

}  // namespace rotlab
