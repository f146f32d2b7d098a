#include "lie.hpp"

#include <cmath>

#include "atan2.hpp"
#include "scaling.hpp"
#include "vector.hpp"

namespace rotlab {

Quat quatExp(const Vec3& v) {
  const double t = norm(v);
  if (t == 0) return Quat(1, 0, 0, 0);
  const double k = std::sin(t) / t;
  return Quat(std::cos(t), k * v.x, k * v.y, k * v.z);
}

QuatPolar polar(const dd::DD q[4], HalfAngle half) {
  using dd::DD;
  // The vector part scaled by a power of two (exact) into unit range, so
  // its length in double-double neither underflows nor overflows; the
  // formulas below are invariant under a positive scale of q.
  const double his[3] = {q[1].hi, q[2].hi, q[3].hi};
  const int e = scaling::exponent(his, 3);
  DD v[3];
  for (int i = 0; i < 3; ++i)
    v[i] = {scaling::timesPowerOfTwo(q[i + 1].hi, -e), scaling::timesPowerOfTwo(q[i + 1].lo, -e)};
  DD sum = {0, 0};
  for (const DD& c : v) sum = dd::add(sum, dd::mul(c, c));
  const DD s = dd::sqrt(sum);  // |(x, y, z)| / 2^e
  QuatPolar p;
  for (int i = 0; i < 3; ++i) p.axis[i] = dd::div(v[i], s);
  // w on the same scale; infinite only where w dwarfs the vector part.
  const DD w = {scaling::timesPowerOfTwo(q[0].hi, -e), scaling::timesPowerOfTwo(q[0].lo, -e)};
  if (w.hi > 0 && s.hi <= 0x1p-8 * w.hi) {
    // Near the identity h = atan(x) with x = |(x, y, z)| / w, by its series
    // (the terms left out are below x^11 / 11 <= 2^-83 x): no atan2
    // rounding. (Where w / 2^e overflowed, x is below 2^-1020: its double.)
    const DD x = std::isfinite(w.hi) ? dd::div(s, w) : DD{std::ldexp(s.hi, e) / q[0].hi, 0};
    const double x2 = x.hi * x.hi;
    const double series = x2 * (1.0 / 3 - x2 * (1.0 / 5 - x2 * (1.0 / 7 - x2 / 9)));
    p.half = dd::add(x, dd::mul(x, -series));
  } else if (half == HalfAngle::Rounded) {
    // Its nearest double only, by Ziv's method (atan2.hpp): the slow atan2's
    // .hi where the fast one's rounding test fails.
    p.half = {dd::atan2Rounded(s, w), 0};
  } else {
    // atan2 of both parts in double-double (w is finite unless w < 0 dwarfs
    // the vector part, and the half angle is then pi).
    p.half = dd::atan2(s, w);
  }
  return p;
}

QuatPolar polar(const Quat& q, HalfAngle half) {
  const dd::DD c[4] = {{q.w, 0}, {q.x, 0}, {q.y, 0}, {q.z, 0}};
  return polar(c, half);
}

Vec3 quatLog(const Quat& q) {
  const Vec3 u(q.x, q.y, q.z);
  // The half angle from a sine part and a cosine part, both of q as given
  // (atan2 is scale-invariant, so q needs no normalisation): full precision
  // near 0 and near pi, where acos(w) loses half the digits.
  if (u.x == 0 && u.y == 0 && u.z == 0) return q.w > 0 ? Vec3(0.0) : Vec3(kPi, 0, 0);
  const QuatPolar p = polar(q);
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = dd::mul(p.axis[i], p.half).hi + 0.0;  // an underflow to -0 made +0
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
