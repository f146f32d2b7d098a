// rotlab/atan2.hpp: the correctly rounded atan2 by Ziv's method. The slow
// double-double atan2 to about 2^-66; the fast one within its stated error
// bound (against quad precision) in every octant, at every scale and on both
// sides of every table step; the rounding test deciding only where the bound
// allows (right at a midpoint between two doubles it must defer) and then
// with the correctly rounded double; and the two steps together equal to the
// slow atan2's .hi bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "reference.hpp"
#include "rotlab/atan2.hpp"

namespace {

using ref::Q;
using rotlab::dd::Approx;
using rotlab::dd::DD;

// A double-double's exact value (hi + lo spans at most 107 bits here).
Q exactOf(DD a) { return Q(a.hi) + Q(a.lo); }

// The double-double nearest a quad.
DD toDD(Q a) {
  const double hi = double(a);
  return {hi, double(a - hi)};
}

// Arguments of every sign and scale, in every octant and next to the
// diagonal, and with the ratio of the smaller to the larger part right at,
// just below and just above each table step (k + 1/2) / 64, where the
// reduction's k changes; plain doubles, and double-doubles with low parts
// (the quaternion path's sums).
struct Args {
  DD y, x;
};
std::vector<Args> arguments(int n, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> unit(-1, 1), exponent(-140, 140);
  std::uniform_int_distribution<int> step(0, 64);
  std::vector<Args> out;
  for (int i = 0; i < n; ++i) {
    double y = unit(gen), x = unit(gen);
    switch (i % 6) {
      case 1:
        y *= std::pow(2.0, exponent(gen));
        break;
      case 2:
        x *= std::pow(2.0, exponent(gen));
        break;
      case 3:
        y = x * (1 + 1e-12 * unit(gen));  // next to the diagonal
        break;
      case 4: {  // a table step: |y| / |x| = (k + 1/2) / 64 (1 + tiny)
        const double t = (step(gen) + 0.5) / 64 * (1 + 0x1p-40 * unit(gen));
        y = std::copysign(std::fmin(t, 1.0) * std::fabs(x), y);
        break;
      }
      default:
        break;
    }
    DD a{y, 0}, b{x, 0};
    if (i % 2 == 1) {  // low parts up to half an ulp
      a.lo = 0x1p-54 * y * unit(gen);
      b.lo = 0x1p-54 * x * unit(gen);
      a = rotlab::dd::twoSum(a.hi, a.lo);
      b = rotlab::dd::twoSum(b.hi, b.lo);
    }
    out.push_back({a, b});
  }
  return out;
}

// ---- the slow atan2 -----------------------------------------------------------------

// dd::atan2: the angle to about 2^-66, so its rounded value is correctly
// rounded (the libm's atan2 is not, 1 in 6 cases for fdlibm's).
TEST(DoubleDoubleAtan2, CorrectlyRoundedOnRandomArgumentsOfEverySignAndScale) {
  std::mt19937_64 gen(8);
  std::uniform_real_distribution<double> unit(-1, 1), exponent(-300, 300);
  int wrong = 0;
  for (int n = 0; n < 200000; ++n) {
    double y = unit(gen), x = unit(gen);
    if (n % 4 == 1) y *= std::pow(10.0, exponent(gen));
    if (n % 4 == 2) x *= std::pow(10.0, exponent(gen));
    if (n % 4 == 3) y = x * (1 + 1e-9 * unit(gen));  // next to the diagonal
    const DD a = rotlab::dd::atan2(y, x);
    const Q exact = atan2q(Q(y), Q(x));
    ASSERT_LE(double(fabsq((Q(a.hi) + Q(a.lo)) - exact)), 0x1p-62 * std::fabs(a.hi) + 0x1p-1074) << y << " " << x;
    if (a.hi != double(exact)) ++wrong;
  }
  EXPECT_LE(wrong, 2);
}

TEST(DoubleDoubleAtan2, ZerosInfinitiesAndNaNAsTheLibm) {
  const double values[] = {0.0, -0.0, 1.0, -1.0, INFINITY, -INFINITY, NAN};
  for (double y : values)
    for (double x : values) {
      const double a = rotlab::dd::atan2(y, x).hi, b = std::atan2(y, x);
      if (std::isnan(b)) {
        EXPECT_TRUE(std::isnan(a));
      } else {
        EXPECT_EQ(a, b) << y << " " << x;
        EXPECT_EQ(std::signbit(a), std::signbit(b)) << y << " " << x;
      }
    }
}

// ---- the fast atan2 and its rounding test --------------------------------------------

TEST(Atan2Fast, WithinItsErrorBoundInEveryOctantAtEveryScaleAndTableStep) {
  double worst = 0;  // the largest error seen, as a fraction of the bound
  for (const Args& a : arguments(600000, 21)) {
    Approx f;
    ASSERT_TRUE(rotlab::dd::atan2Fast(a.y, a.x, f)) << a.y.hi << " " << a.x.hi;
    const Q exact = atan2q(exactOf(a.y), exactOf(a.x));
    const double error = double(fabsq(Q(f.hi) + Q(f.lo) - exact));
    ASSERT_LE(error, f.err) << ref::str(a.y.hi) << " " << ref::str(a.y.lo) << " " << ref::str(a.x.hi) << " "
                            << ref::str(a.x.lo);
    // The bound is about 2^-64 of the angle: not one the test could pass
    // with anything looser.
    ASSERT_LE(f.err, 0x1.01p-64 * std::fabs(f.hi));
    worst = std::fmax(worst, error / f.err);
  }
  // The bound is not vacuous: the errors come within a factor of 2^10 of it.
  EXPECT_GT(worst, 0x1p-10);
}

TEST(Atan2Fast, LeavesZerosInfinitiesNaNAndExtremeScalesToTheSlowPath) {
  const double values[] = {0.0, -0.0, INFINITY, -INFINITY, NAN, 0x1p-501, -0x1p-600, 0x1p501, 0x1p-1074, 1e308};
  for (double v : values)
    for (double w : {1.0, -1.0, v}) {
      Approx f;
      EXPECT_FALSE(rotlab::dd::atan2Fast({v, 0}, {w, 0}, f)) << v << " " << w;
      EXPECT_FALSE(rotlab::dd::atan2Fast({w, 0}, {v, 0}, f)) << w << " " << v;
    }
  // The range's own ends are inside it.
  Approx f;
  EXPECT_TRUE(rotlab::dd::atan2Fast({0x1p-500, 0}, {0x1p500, 0}, f));
}

// The two steps: the double nearest the exact angle whenever the test
// passes, the slow atan2's .hi otherwise, so always that .hi; and the test
// defers rarely.
TEST(Atan2Rounded, IsTheCorrectlyRoundedAngleAndTheSlowAtan2sBitForBit) {
  int deferred = 0, n = 0;
  for (const Args& a : arguments(600000, 22)) {
    Approx f;
    double fast;
    ASSERT_TRUE(rotlab::dd::atan2Fast(a.y, a.x, f));
    const double slow = rotlab::dd::atan2(a.y, a.x).hi, both = rotlab::dd::atan2Rounded(a.y, a.x);
    if (rotlab::dd::rounded(f, fast)) {
      ASSERT_EQ(fast, double(atan2q(exactOf(a.y), exactOf(a.x)))) << ref::str(a.y.hi) << " " << ref::str(a.x.hi);
      ASSERT_EQ(both, fast);
    } else {
      ++deferred;
      ASSERT_EQ(both, slow);
    }
    ASSERT_EQ(both, slow) << ref::str(a.y.hi) << " " << ref::str(a.x.hi);
    ++n;
  }
  // About 1 in 1700 (a bound of 2^-64 of the angle is 2^-11 to 2^-12 ulp).
  EXPECT_LT(deferred, n / 500);
  EXPECT_GT(deferred, 0);
}

// Right at a midpoint between two neighbouring doubles (y, x the sine and
// cosine of it to about 2^-106, less than any error bound the fast step
// states, which is at least 2^-103 of the angle) no bound decides the
// rounding: the fast step must defer. A hundredth of an ulp beside it the
// test decides, for the double on that side; in between (2^-40 ulp), where
// it may decide or not, it decides for the right one.
TEST(Atan2Rounded, DefersRightAtAMidpointAndDecidesAHundredthOfAnUlpBeside) {
  std::mt19937_64 gen(23);
  std::uniform_real_distribution<double> angle(-3.14, 3.14), tiny(-20, -1);
  int decided = 0;
  for (int n = 0; n < 20000; ++n) {
    // Every octant, and small angles (the reduction's k = 0).
    double d = n % 3 == 0 ? std::copysign(std::pow(10.0, tiny(gen)), angle(gen)) : angle(gen);
    if (n % 97 == 0) d = std::nextafter(0.7853981633974483 * (1 + n % 4), 0);  // next to the octants' edges
    const Q ulp = Q(std::nextafter(std::fabs(d), INFINITY)) - Q(std::fabs(d));
    const Q mid = Q(d) + std::copysign(1.0, d) * ulp / 2;
    for (double offset : {0.0, 0x1p-40, -0x1p-40, 0.01, -0.01}) {
      const Q m = mid + offset * ulp;
      Q s, c;
      sincosq(m, &s, &c);
      const DD y = toDD(s), x = toDD(c);
      Approx f;
      double r;
      ASSERT_TRUE(rotlab::dd::atan2Fast(y, x, f));
      const bool passes = rotlab::dd::rounded(f, r);
      if (offset == 0) ASSERT_FALSE(passes) << ref::str(m) << " decided " << r;
      if (std::fabs(offset) == 0.01) ASSERT_TRUE(passes) << ref::str(m);
      if (passes) {
        ASSERT_EQ(r, double(m)) << ref::str(m);
        ++decided;
      }
      ASSERT_EQ(rotlab::dd::atan2Rounded(y, x), rotlab::dd::atan2(y, x).hi) << ref::str(m);
    }
  }
  EXPECT_GE(decided, 2 * 20000);
}

TEST(Atan2Rounded, ZerosInfinitiesAndNaNAsTheLibm) {
  const double values[] = {0.0, -0.0, 1.0, -1.0, 0x1p-1074, -0x1p600, INFINITY, -INFINITY, NAN};
  for (double y : values)
    for (double x : values) {
      const double a = rotlab::dd::atan2Rounded(y, x), b = std::atan2(y, x);
      if (std::isnan(b)) {
        EXPECT_TRUE(std::isnan(a));
      } else {
        EXPECT_EQ(a, b) << y << " " << x;
        EXPECT_EQ(std::signbit(a), std::signbit(b)) << y << " " << x;
      }
    }
}

// The sum of two angles and its wrap into (-pi, pi], as the quaternion path
// adds arg P and arg Q (euler.cpp): within the summed bound, on both sides of
// +-pi.
TEST(Atan2Approx, SumAndWrapStayWithinTheirBound) {
  std::mt19937_64 gen(24);
  std::uniform_real_distribution<double> unit(-1, 1);
  int wrapped = 0;
  for (int n = 0; n < 100000; ++n) {
    const DD y1{unit(gen), 0}, x1{unit(gen), 0}, y2{unit(gen), 0}, x2{unit(gen), 0};
    Approx a, b;
    ASSERT_TRUE(rotlab::dd::atan2Fast(y1, x1, a) && rotlab::dd::atan2Fast(y2, x2, b));
    const double sign = n % 2 ? 1 : -1;
    const Approx s = rotlab::dd::wrapAngle(rotlab::dd::sum(a, {sign * b.hi, sign * b.lo, b.err}));
    Q exact = atan2q(Q(y1.hi), Q(x1.hi)) + sign * atan2q(Q(y2.hi), Q(x2.hi));
    if (exact > ref::kPi) exact -= 2 * ref::kPi, ++wrapped;
    if (exact <= -ref::kPi) exact += 2 * ref::kPi, ++wrapped;
    ASSERT_LE(double(fabsq(Q(s.hi) + Q(s.lo) - exact)), s.err) << n;
    ASSERT_TRUE(s.hi > -rotlab::kPi && s.hi <= rotlab::kPi) << s.hi;
  }
  EXPECT_GT(wrapped, 10000);
}

}  // namespace
