// Double-double arithmetic (a value as an unevaluated sum hi + lo, about 106
// bits), for the conversions outside the batch loops: computed in it and
// rounded once, and for choosing among neighbouring doubles by their exact
// distance to the truth (the half-turn rotation vector). The error-free transformations
// are Knuth's two-sum and Dekker's two-product (exact on every target, so
// the results are the same natively and in the browser).
#pragma once

#include <cmath>

// Inlined always: in WebAssembly a double-double passed to or returned from
// a function that stays out of line goes through the stack in linear memory,
// and clang keeps the larger of these functions out of line. (Which calls it
// inlines changes no result: the operations and their order are the same.)
#define ROTLAB_DD_INLINE inline __attribute__((always_inline))

namespace rotlab::dd {

struct DD {
  double hi, lo;
};

inline DD twoSum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

// Veltkamp's split: the high 26 bits of a (rounded), so that a - split(a)
// fits in 27 and products of the halves of two doubles are exact. Overflows
// beyond 2^995.
inline double split(double a) {
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double t = kSplit * a;
  return t - (t - a);
}

// Dekker's product for |a|, |b| <= 2^995 (and a b not below 2^-969, where
// the low part would be subnormal): exact without an fma.
inline DD twoProdInRange(double a, double b) {
  const double p = a * b;
  const double ah = split(a), al = a - ah, bh = split(b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

// Dekker's product, exact on every target: in WebAssembly std::fma is musl's
// software fma, about a hundred times slower (it made the double-double paths
// cost microseconds). Beyond 2^995, where the split overflows, the fma.
inline DD twoProd(double a, double b) {
  if (!(std::fabs(a) <= 0x1p995 && std::fabs(b) <= 0x1p995)) return {a * b, std::fma(a, b, -(a * b))};
  return twoProdInRange(a, b);
}

inline DD renorm(double hi, double lo) { return twoSum(hi, lo); }

ROTLAB_DD_INLINE DD add(DD a, DD b) {
  const DD s = twoSum(a.hi, b.hi);
  return renorm(s.hi, s.lo + a.lo + b.lo);
}

ROTLAB_DD_INLINE DD mul(DD a, DD b) {
  const DD p = twoProd(a.hi, b.hi);
  return renorm(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

ROTLAB_DD_INLINE DD mul(DD a, double b) {
  const DD p = twoProd(a.hi, b);
  return renorm(p.hi, p.lo + a.lo * b);
}

ROTLAB_DD_INLINE DD div(DD a, DD b) {
  const double q1 = a.hi / b.hi;
  const DD r = add(a, mul(b, -q1));
  const double q2 = r.hi / b.hi;
  return renorm(q1, q2);
}

// sqrt(a) for a >= 0: the double root and one Newton correction (none for
// 0 or infinity).
ROTLAB_DD_INLINE DD sqrt(DD a) {
  const double h = std::sqrt(a.hi);
  if (h == 0 || !std::isfinite(h)) return {h, 0};
  const DD h2 = twoProd(h, h);
  return renorm(h, ((a.hi - h2.hi) - h2.lo + a.lo) / (2 * h));
}

// pi to about 106 bits.
constexpr DD kPi = {3.141592653589793116, 1.2246467991473532e-16};

// sqrt(a^2 + b^2) in double-double, for the cosine parts of Euler angles
// (no rounded hypot); its error, about 2^-104 relative, is the sqrt's.
ROTLAB_DD_INLINE DD length(double a, double b) {
  const DD aa = twoProd(a, a), bb = twoProd(b, b);
  return sqrt(add(aa, bb));
}

}  // namespace rotlab::dd
