// Double-double arithmetic (a value as an unevaluated sum hi + lo, about 106
// bits), for the conversions outside the batch loops: computed in it and
// rounded once, and for choosing among neighbouring doubles by their exact
// distance to the truth (the half-turn rotation vector). The error-free transformations
// are Knuth's two-sum and Dekker's two-product (exact on every target, so
// the results are the same natively and in the browser).
#pragma once

#include <cmath>

namespace rotlab::dd {

struct DD {
  double hi, lo;
};

inline DD twoSum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

// Dekker's product with Veltkamp's split, exact without an fma: in
// WebAssembly std::fma is musl's software fma, about a hundred times slower
// (it made the double-double paths cost microseconds). The split overflows
// beyond 2^995; there the fma.
inline DD twoProd(double a, double b) {
  const double p = a * b;
  if (!(std::fabs(a) <= 0x1p995 && std::fabs(b) <= 0x1p995)) return {p, std::fma(a, b, -p)};
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double ta = kSplit * a, ah = ta - (ta - a), al = a - ah;
  const double tb = kSplit * b, bh = tb - (tb - b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

inline DD renorm(double hi, double lo) { return twoSum(hi, lo); }

inline DD add(DD a, DD b) {
  const DD s = twoSum(a.hi, b.hi);
  return renorm(s.hi, s.lo + a.lo + b.lo);
}

inline DD mul(DD a, DD b) {
  const DD p = twoProd(a.hi, b.hi);
  return renorm(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

inline DD mul(DD a, double b) {
  const DD p = twoProd(a.hi, b);
  return renorm(p.hi, p.lo + a.lo * b);
}

inline DD div(DD a, DD b) {
  const double q1 = a.hi / b.hi;
  const DD r = add(a, mul(b, -q1));
  const double q2 = r.hi / b.hi;
  return renorm(q1, q2);
}

// sqrt(a) for a >= 0: the double root and one Newton correction (none for
// 0 or infinity).
inline DD sqrt(DD a) {
  const double h = std::sqrt(a.hi);
  if (h == 0 || !std::isfinite(h)) return {h, 0};
  const DD h2 = twoProd(h, h);
  return renorm(h, ((a.hi - h2.hi) - h2.lo + a.lo) / (2 * h));
}

// pi to about 106 bits.
constexpr DD kPi = {3.141592653589793116, 1.2246467991473532e-16};

// atan2(y, x) to about 2^-66 relative (doubledouble.cpp), so its .hi is the
// correctly rounded angle but for rare hard cases: the libm's atan2 (fdlibm's
// in musl and V8) is off by up to 1.2 ulps and rounds 1 in 6 cases the
// wrong way (measured). Zeros, infinities and NaN as std::atan2, with no
// low part (atan2(1, 0) is the double pi/2).
DD atan2(DD y, DD x);
inline DD atan2(double y, double x) { return atan2(DD{y, 0}, DD{x, 0}); }

// Ziv's method (Ziv 1991, "Fast evaluation of elementary mathematical
// functions with correctly rounded last bit"): a fast evaluation to about
// 2^-65 with a stated error bound, and the slow atan2 above only where the
// bound does not decide the rounding (1 call in 3000 on random arguments).
//
// hi + lo within err of the exact value: an Approx.
struct Approx {
  double hi, lo, err;
};

// atan2(y, x) of normalised double-doubles (|lo| <= ulp(hi) / 2) in about
// 100 flops, no division by libm and no library calls (doubledouble.cpp
// bounds its error); false, and nothing computed, for a zero, a part outside
// [2^-500, 2^500] or a non-finite one, which the slow path takes.
bool atan2Fast(DD y, DD x, Approx& out);

// a + b, with the sum's error; and the angle moved into (-pi, pi] by 2 pi.
Approx sum(const Approx& a, const Approx& b);
Approx wrapAngle(const Approx& a);

// Ziv's rounding test: true, with the double nearest to every number within
// a.err of a.hi + a.lo, when that double is one and the same.
bool rounded(const Approx& a, double& out);

// The double nearest atan2(y, x): the fast path when its test passes, the
// slow atan2 otherwise; the same double either way but for hard cases
// (within 2^-66 of a midpoint), where the slow path's own error decides.
double atan2Rounded(DD y, DD x);
inline double atan2Rounded(double y, double x) { return atan2Rounded(DD{y, 0}, DD{x, 0}); }

// sqrt(a^2 + b^2) in double-double, for the cosine parts of Euler angles
// (no rounded hypot); its error, about 2^-104 relative, is the sqrt's.
inline DD length(double a, double b) {
  const DD aa = twoProd(a, a), bb = twoProd(b, b);
  return sqrt(add(aa, bb));
}

}  // namespace rotlab::dd
