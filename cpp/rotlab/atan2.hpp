// atan2 correctly rounded, by Ziv's method (Ziv 1991, "Fast evaluation of
// elementary mathematical functions with correctly rounded last bit"): a fast
// evaluation to about 2^-64 with a rigorous error bound, a test of whether
// every number within that bound rounds to one and the same double, and a
// slow double-double atan2 only where it does not (about 1 call in 1700 on
// random arguments). The libm's atan2 (fdlibm's in musl and V8) is off by up
// to 1.2 ulps and rounds 1 in 6 cases the wrong way (measured); the Euler
// angles and the axis-angle use this one.
//
// The fast evaluation is inline and has no branch on the signs or the octant
// of its arguments, only the one that leaves extreme ones to the slow path:
// on the arguments of Euler conversions those branches go either way at
// random, and their mispredictions cost as much as the arithmetic (about
// 250 instructions, two divisions; without them 30 ns natively instead of
// 55 ns).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "doubledouble.hpp"

namespace rotlab::dd {

// atan2(y, x) to about 2^-66 relative (atan2.cpp), so its .hi is the
// correctly rounded angle but for rare hard cases. Zeros, infinities and NaN
// as std::atan2, with no low part (atan2(1, 0) is the double pi/2).
DD atan2(DD y, DD x);
inline DD atan2(double y, double x) { return atan2(DD{y, 0}, DD{x, 0}); }

// hi + lo within err of the exact value: an Approx.
struct Approx {
  double hi, lo, err;
};

namespace atan2_detail {

// atan(k / 64), k = 0 ... 64, to about 106 bits (mpmath, 60 digits).
inline constexpr DD kAtanTable[65] = {
    {0.0, 0.0},
    {0.015623728620476831, -4.913600136566304e-19},
    {0.031239833430268277, -1.188442711587748e-18},
    {0.046840712915969654, -1.655677442254952e-19},
    {0.06241880999595735, -1.5490756308295046e-18},
    {0.0779666338315423, 5.804551873143357e-18},
    {0.09347678115858947, -6.2844725995420954e-18},
    {0.10894195698986579, 6.8267122072409585e-18},
    {0.12435499454676144, -3.1253241424539383e-18},
    {0.13970887428916365, -2.9579864247315813e-18},
    {0.15499674192394097, 9.585415594114324e-18},
    {0.1702119252854744, -3.541164079802125e-18},
    {0.18534794999569476, 4.180692268843079e-18},
    {0.2003985538258785, 3.1399542871844493e-18},
    {0.21535769969773805, 4.738160130078733e-19},
    {0.23021958727684372, 1.2313404529142703e-17},
    {0.24497866312686414, 1.0698755618734451e-17},
    {0.2596296294082575, 1.9238754924615304e-17},
    {0.2741674511196588, 8.261353575163773e-18},
    {0.2885873618940774, -1.428369957377257e-17},
    {0.3028848683749714, -1.1010827903001369e-17},
    {0.31705575320914703, -1.893928924292642e-17},
    {0.3310960767041321, -7.952610375793799e-18},
    {0.34500217720710513, -2.2938804755578304e-17},
    {0.35877067027057225, -2.4623815582638635e-17},
    {0.3723984466767542, 1.9612311504845653e-17},
    {0.38588266939807375, 2.378822732491941e-17},
    {0.39922076957525254, 2.246598105617042e-17},
    {0.4124104415973873, -1.587652227770689e-17},
    {0.42544963737004227, 2.3315530741892885e-17},
    {0.43833655985795783, -2.494277030626541e-17},
    {0.4510696559885235, -2.2703795229420475e-17},
    {0.4636476090008061, 2.2698777452961687e-17},
    {0.4760693303227612, 1.4654487332256713e-17},
    {0.48833395105640554, -1.1373236189329585e-17},
    {0.5004408131472942, -4.7181675085518756e-17},
    {0.5123894603107377, -2.5462781472855804e-17},
    {0.5241796287829132, 5.520094119641666e-18},
    {0.5358112379604637, -4.0637956834825575e-18},
    {0.5472843809874369, 4.923709671396255e-17},
    {0.5585993153435624, -5.4556305485916264e-18},
    {0.5697564534829784, 1.2255062085054184e-17},
    {0.5807563535676704, -1.441464378193067e-17},
    {0.5915997103351114, 4.920495453686772e-17},
    {0.6022873461349642, 2.950430737228402e-17},
    {0.6128202021652414, -3.1552061848586226e-17},
    {0.6231993299340659, 2.672403885140095e-17},
    {0.6334258829691446, -2.7290767436015276e-17},
    {0.6435011087932844, 1.5834785051444286e-17},
    {0.6534263411807619, 3.5800634857340095e-17},
    {0.6632029927060933, -3.076054864429649e-17},
    {0.6728325475937632, -1.899315009714705e-17},
    {0.6823165548747481, 6.943223671560008e-18},
    {0.6916566218531999, -8.117151192285796e-18},
    {0.7008544078844502, -1.987626234335816e-17},
    {0.7099116184635249, -4.597166450584887e-17},
    {0.7188299996216245, -2.1478388444456983e-17},
    {0.7276113326265107, 2.569325697391839e-18},
    {0.7362574289814281, 3.473937648299457e-17},
    {0.7447701257160751, 3.708315849135547e-17},
    {0.7531512809621944, -2.4256934659182068e-17},
    {0.7614027698055784, 9.850030332752822e-18},
    {0.7695264804056583, -3.704991905602721e-17},
    {0.7775243103733478, -2.6676490951944502e-17},
    {0.7853981633974483, 3.061616997868383e-17},
};

// pi / 2 and pi to about 106 bits.
inline constexpr DD kHalfPi = {1.5707963267948966, 6.123233995736766e-17};

// twoSum when |a| >= |b| or a = 0 (Dekker's fast two-sum): 3 flops.
inline DD fastTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// c x exactly, as an unevaluated sum, for c = k / 64 (k <= 64, 7 bits): x
// split into halves of 26 and 27 bits (Veltkamp), each product exact.
inline DD timesTableStep(double c, double x) {
  const double h = split(x);
  return {c * h, c * (x - h)};
}

// atan(S / B) for double-doubles 0 < S <= B in [2^-500, 2^500] (not
// normalised to one ratio first): hi + lo and a bound on the error. With
// c = k / 64 the nearest to S / B, atan(S / B) = atan(c) + atan(u),
// u = (S - c B) / (B + c S), |u| <= 2^-7 (1 + 2^-50). Errors, with r the
// result (r >= |u| / 1.0001: for k = 0, u = S / B and r = atan(u); for
// k >= 1, r >= atan(1/128)):
//   - S - c B and B + c S: c B and c S exactly (timesTableStep); the high
//     parts' sums by two-sums (exact), the tails (each below 2^-27 B) added
//     with roundings under 2^-78 B: under 2^-78 in u, 2^-71 r for k >= 1
//     (k = 0: S and B exactly);
//   - u as uh + ul, one correction of uh = num.hi (1 / den.hi) by a
//     two-product: under 2^-100 |u|; uh itself within 2^-51 |u|;
//   - the series u - u^3/3 + ... + u^9/9 taken at uh: truncation below
//     |u|^11 / 11 < 2^-73 |u|; uh for u, under 2^-14 2^-51 |u| = 2^-65 |u|
//     (the series' slope is below u^2); its rounding (the sum is below
//     2^-15.5 |u|, evaluated to 5 ulps of itself) under 2^-66.5 |u|;
//   - atan(c) from the table to 2^-106, the final sums under 2^-68 |u|.
// In all, under 2^-64.4 r.
ROTLAB_DD_INLINE Approx atanRatio(DD S, DD B) {
  // k = 64 S / B rounded to an integer by adding 1.5 2^52: the sum is an
  // integer, and its last bits are k (no conversion, no branch).
  constexpr double kRoundToInteger = 0x1.8p52;
  const double shifted = S.hi / B.hi * 64 + kRoundToInteger;
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  const DD t = kAtanTable[bits & 127];  // k <= 64: S.hi <= B.hi
  const double c = (shifted - kRoundToInteger) * 0x1p-6;
  const DD cb = timesTableStep(c, B.hi), cs = timesTableStep(c, S.hi);
  const DD n = twoSum(S.hi, -cb.hi), d = twoSum(B.hi, cs.hi);
  const DD num = twoSum(n.hi, ((n.lo + S.lo) - cb.lo) - c * B.lo);
  const DD den = fastTwoSum(d.hi, ((d.lo + B.lo) + cs.lo) + c * S.lo);
  const double inv = 1 / den.hi, uh = num.hi * inv;
  const DD p = twoProdInRange(uh, den.hi);
  const double ul = ((((num.hi - p.hi) - p.lo) + num.lo) - uh * den.lo) * inv;
  const double z = uh * uh;
  const double series = uh * z * (-1.0 / 3 + z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9))));
  const DD s = twoSum(t.hi, uh);
  const DD r = fastTwoSum(s.hi, ((s.lo + t.lo) + ul) + series);
  return {r.hi, r.lo, 0x1p-64 * r.hi};
}

// c ? a : b by a bit mask: compilers turn a conditional choice of doubles
// into a branch, which mispredicts half the time on the octant of random
// arguments.
inline double choose(bool c, double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint64_t mask = 0 - static_cast<std::uint64_t>(c), r = (ua & mask) | (ub & ~mask);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

// The angle of the quadrant's corner the reduced angle a is measured from,
// and the direction: atan2 of (S, B) = (|y|, |x|) is a, of (|x|, |y|) (steep)
// pi/2 - a; for x < 0 pi minus those, pi - a and pi/2 + a.
inline constexpr DD kCorner[4] = {{0, 0}, kHalfPi, {2 * kHalfPi.hi, 2 * kHalfPi.lo}, kHalfPi};
inline constexpr double kDirection[4] = {1, -1, -1, 1};

}  // namespace atan2_detail

// atan2(y, x) of normalised double-doubles (|lo| <= ulp(hi) / 2) in about
// 100 flops and two divisions, no library calls and no branch on signs or
// octants; false, and nothing computed, for a zero, a part outside
// [2^-500, 2^500] or a non-finite one, which the slow path takes. The corner
// (0, pi/2 or pi, to 2^-106) plus or minus a, by a two-sum: the result is at
// least a, so a's relative bound holds for it, plus under 2^-104 for the sum.
ROTLAB_DD_INLINE bool atan2Fast(DD y, DD x, Approx& out) {
  using namespace atan2_detail;
  const double sy = std::copysign(1.0, y.hi), sx = std::copysign(1.0, x.hi);
  const DD ay = {sy * y.hi, sy * y.lo}, ax = {sx * x.hi, sx * x.lo};
  const bool steep = ay.hi > ax.hi;
  const DD S = {choose(steep, ax.hi, ay.hi), choose(steep, ax.lo, ay.lo)};
  const DD B = {choose(steep, ay.hi, ax.hi), choose(steep, ay.lo, ax.lo)};
  if (!(S.hi >= 0x1p-500 && B.hi <= 0x1p500)) return false;  // also zeros, infinities, NaN
  const Approx a = atanRatio(S, B);
  const int octant = static_cast<int>(steep) + 2 * static_cast<int>(sx < 0);
  const DD corner = kCorner[octant];
  const double direction = kDirection[octant];
  const DD s = twoSum(corner.hi, direction * a.hi);
  const DD r = fastTwoSum(s.hi, (s.lo + corner.lo) + direction * a.lo);
  out = {sy * r.hi, sy * r.lo, a.err + 0x1p-103 * r.hi};
  return true;
}

// a + b, with the sum's error; and the angle moved into (-pi, pi] by 2 pi.
ROTLAB_DD_INLINE Approx sum(const Approx& a, const Approx& b) {
  const DD s = twoSum(a.hi, b.hi);
  const DD r = atan2_detail::fastTwoSum(s.hi, (s.lo + a.lo) + b.lo);
  return {r.hi, r.lo, a.err + b.err + 0x1p-103 * (std::fabs(a.hi) + std::fabs(b.hi))};
}

ROTLAB_DD_INLINE Approx wrapAngle(const Approx& a) {
  constexpr DD k2Pi = {2 * kPi.hi, 2 * kPi.lo};
  // No turn, or one either way, chosen without a branch (the sum of two
  // random angles needs one in four cases).
  const double turn = a.hi > kPi.hi ? -1.0 : a.hi <= -kPi.hi ? 1.0 : 0.0;
  // With a turn, a.hi - 2 pi's high part is exact (Sterbenz: |a.hi| in
  // [pi, 2 pi]); without, this only renormalises.
  const DD r = atan2_detail::fastTwoSum(a.hi + turn * k2Pi.hi, a.lo + turn * k2Pi.lo);
  return {r.hi, r.lo, a.err + 0x1p-103 * std::fabs(a.hi)};
}

// Ziv's rounding test: true, with the double nearest to every number within
// a.err of a.hi + a.lo, when that double is one and the same.
ROTLAB_DD_INLINE bool rounded(const Approx& a, double& out) {
  const DD r = atan2_detail::fastTwoSum(a.hi, a.lo);
  std::uint64_t bits;
  std::memcpy(&bits, &r.hi, sizeof bits);
  // A power of two (or 0, or subnormal) has a narrower interval below it:
  // left to the slow path.
  if ((bits & 0x000fffffffffffffULL) == 0 || (bits & 0x7ff0000000000000ULL) == 0) return false;
  const std::uint64_t top = bits & 0x7ff0000000000000ULL;
  double scale;
  std::memcpy(&scale, &top, sizeof scale);  // 2^exponent of r.hi
  // r.hi is the nearest double to all of [r - err, r + err] when that
  // interval lies strictly inside (r.hi - ulp / 2, r.hi + ulp / 2); twice
  // the bound absorbs the rounding of this sum.
  if (!(std::fabs(r.lo) + 2 * a.err < 0x1p-53 * scale)) return false;
  out = r.hi;
  return true;
}

// Ziv's second step: the double nearest atan2(y, x) from the fast
// evaluation a (fast: atan2Fast returned true) when its test passes, from the
// slow atan2 otherwise; the same double either way but for hard cases
// (within 2^-66 of a midpoint), where the slow path's own error decides.
// Several angles can take their first steps together and then this.
ROTLAB_DD_INLINE double atan2Rounded(bool fast, const Approx& a, DD y, DD x) {
  double r;
  if (fast && rounded(a, r)) return r;
  return atan2(y, x).hi;
}

// Both steps for one angle.
ROTLAB_DD_INLINE double atan2Rounded(DD y, DD x) {
  Approx a;
  const bool fast = atan2Fast(y, x, a);
  return atan2Rounded(fast, a, y, x);
}
inline double atan2Rounded(double y, double x) { return atan2Rounded(DD{y, 0}, DD{x, 0}); }

}  // namespace rotlab::dd
