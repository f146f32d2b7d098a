#include "atan2.hpp"

#include <cmath>

namespace rotlab::dd {

namespace {

using atan2_detail::kAtanTable;
using atan2_detail::kHalfPi;

DD neg(DD a) { return {-a.hi, -a.lo}; }

// atan(t) for 0 <= t <= 1: t = c + (t - c) with c = k / 64 the nearest, and
// atan(t) = atan(c) + atan(u), u = (t - c) / (1 + t c), |u| <= 1/128. Its
// series u - u^3/3 + ... to u^11 leaves out less than 2^-70 u, and is
// summed in double after the first term (relative size u^2 / 3 < 2^-15), so
// the result is within about 2^-66 of atan(t).
DD atanUnit(DD t) {
  const int k = static_cast<int>(std::nearbyint(t.hi * 64));
  const double c = k / 64.0;
  const DD num = add(t, {-c, 0});
  const DD den = add({1, 0}, mul(t, c));
  const DD u = div(num, den);
  const double u2 = u.hi * u.hi;
  const double tail = u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 - u2 / 11))));
  return add(kAtanTable[k], add(u, {u.hi * tail, 0}));
}

}  // namespace

DD atan2(DD y, DD x) {
  // Zeros, infinities and NaN: the libm's exact conventions.
  if (!std::isfinite(y.hi) || !std::isfinite(x.hi) || y.hi == 0 || x.hi == 0) return {std::atan2(y.hi, x.hi), 0};
  const DD ay = y.hi < 0 ? neg(y) : y, ax = x.hi < 0 ? neg(x) : x;
  // The ratio of the smaller to the larger, scaled by a power of two first
  // (exact) so that neither part overflows or underflows on the way.
  const bool steep = ay.hi > ax.hi;
  const DD big = steep ? ay : ax, small = steep ? ax : ay;
  const int e = std::ilogb(big.hi);
  const DD b = {std::ldexp(big.hi, -e), std::ldexp(big.lo, -e)},
           s = {std::ldexp(small.hi, -e), std::ldexp(small.lo, -e)};
  DD a = atanUnit(div(s, b));
  if (steep) a = add(kHalfPi, neg(a));
  if (x.hi < 0) a = add(kPi, neg(a));
  return y.hi < 0 ? neg(a) : a;
}

}  // namespace rotlab::dd
