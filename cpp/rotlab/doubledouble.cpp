#include "doubledouble.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace rotlab::dd {

namespace {

// atan(k / 64), k = 0 ... 64, to about 106 bits (mpmath, 60 digits).
constexpr DD kAtanTable[65] = {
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

constexpr DD kHalfPi = {1.5707963267948966, 6.123233995736766e-17};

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

// twoSum when |a| >= |b| or a = 0 (Dekker's fast two-sum): 3 flops.
DD fastTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// atan(S / B) for double-doubles 0 < S <= B (not normalised to one ratio
// first): hi + lo and a bound on the error. With c = k / 64 the nearest to
// S / B, atan(S / B) = atan(c) + atan(u), u = (S - c B) / (B + c S),
// |u| <= 1/128 (1 + 2^-50). Error, relative to the result r:
//   - S - c B and B + c S: c B and c S exactly (timesTableStep), their sums by
//     two-sums (exact) plus tails of at most four terms each, each term
//     below 2^-52 B: rounding them costs under 2^-102 B, under 2^-94 r for
//     k >= 1 (r >= atan(1/128) > 2^-7.01); for k = 0 both are S and B exactly;
//   - u as uh + ul (one correction of the quotient by a two-product): under
//     2^-100 |u|;
//   - the series u - u^3/3 + ... + u^9/9 on uh: truncation below
//     |u|^11 / 11 < 2^-73 |u|, its rounding (the correction is below
//     2^-15 |u|, evaluated to 8 ulps of itself) below 2^-66 |u|;
//   - atan(c) from the table to 2^-106, the final sums below 2^-67 |u|;
// and |u| <= 1.001 r (k = 0: u = S / B <= 1/128; k >= 1: |u| <= 1/128 <=
// r). In all, under 2^-65 r.
// c x exactly, as an unevaluated sum, for c = k / 64 (k <= 64, 7 bits): x
// split into halves of 26 and 27 bits (Veltkamp), each product exact.
DD timesTableStep(double c, double x) {
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double t = kSplit * x, h = t - (t - x);
  return {c * h, c * (x - h)};
}

Approx atanRatio(DD S, DD B) {
  const int k = static_cast<int>(S.hi / B.hi * 64 + 0.5);
  const double c = k * 0x1p-6;
  const DD cb = timesTableStep(c, B.hi), cs = timesTableStep(c, S.hi);
  const DD n = twoSum(S.hi, -cb.hi), d = twoSum(B.hi, cs.hi);
  const DD num = twoSum(n.hi, ((n.lo + S.lo) - cb.lo) - c * B.lo);
  const DD den = fastTwoSum(d.hi, ((d.lo + B.lo) + cs.lo) + c * S.lo);
  // The quotient by one reciprocal and one correction: uh within 2 ulps,
  // the residual num - uh den exact but for roundings below 2^-104 num.
  const double inv = 1 / den.hi, uh = num.hi * inv;
  const DD p = twoProd(uh, den.hi);
  const double ul = ((((num.hi - p.hi) - p.lo) + num.lo) - uh * den.lo) * inv;
  const double z = uh * uh;
  const double series = uh * z * (-1.0 / 3 + z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9))));
  const DD t = kAtanTable[k];
  const DD s = twoSum(t.hi, uh);
  const DD r = fastTwoSum(s.hi, ((s.lo + t.lo) + ul) + series);
  return {r.hi, r.lo, 0x1p-65 * r.hi};
}

// pi - a, pi / 2 - a for 0 <= a <= pi / 2: the result is at least a, so a's
// relative error bound holds for it; the added roundings are below 2^-104.
Approx minus(DD c, const Approx& a) {
  const DD s = twoSum(c.hi, -a.hi);
  const DD r = fastTwoSum(s.hi, (s.lo + c.lo) - a.lo);
  return {r.hi, r.lo, a.err + 0x1p-103 * std::fabs(r.hi)};
}

bool inFastRange(double a) { return a >= 0x1p-500 && a <= 0x1p500; }

}  // namespace

bool atan2Fast(DD y, DD x, Approx& out) {
  const DD ay = y.hi < 0 ? neg(y) : y, ax = x.hi < 0 ? neg(x) : x;
  if (!inFastRange(ay.hi) || !inFastRange(ax.hi)) return false;  // also zeros, infinities, NaN
  const bool steep = ay.hi > ax.hi;
  Approx a = steep ? atanRatio(ax, ay) : atanRatio(ay, ax);
  if (steep) a = minus(kHalfPi, a);
  if (x.hi < 0) a = minus(kPi, a);
  out = y.hi < 0 ? Approx{-a.hi, -a.lo, a.err} : a;
  return true;
}

Approx sum(const Approx& a, const Approx& b) {
  const DD s = twoSum(a.hi, b.hi);
  const DD r = fastTwoSum(s.hi, (s.lo + a.lo) + b.lo);
  return {r.hi, r.lo, a.err + b.err + 0x1p-103 * (std::fabs(a.hi) + std::fabs(b.hi))};
}

Approx wrapAngle(const Approx& a) {
  constexpr DD k2Pi = {2 * kPi.hi, 2 * kPi.lo};
  if (a.hi > kPi.hi || a.hi <= -kPi.hi) {
    const double turn = a.hi > 0 ? -1 : 1;
    // a.hi - 2 pi's high part is exact (Sterbenz: |a.hi| in [pi, 2 pi]).
    const DD r = fastTwoSum(a.hi + turn * k2Pi.hi, a.lo + turn * k2Pi.lo);
    return {r.hi, r.lo, a.err + 0x1p-103 * std::fabs(a.hi)};
  }
  return a;
}

bool rounded(const Approx& a, double& out) {
  const DD r = fastTwoSum(a.hi, a.lo);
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

double atan2Rounded(DD y, DD x) {
  Approx a;
  double r;
  if (atan2Fast(y, x, a) && rounded(a, r)) return r;
  return atan2(y, x).hi;
}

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
