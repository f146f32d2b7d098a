// The kernels' own sin/cos and atan2 (cpp/rotlab/kernels.hpp), which replace
// libm on the hot paths: sin and cos within an ulp of the exact value (quad
// precision), atan2 within 1.5 ulps as musl's,
// on random arguments and right at and beside the multiples of pi/2 where
// argument reduction cancels, and exactly right at 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "reference.hpp"
#include "rotlab/kernels.hpp"

namespace {

using rotlab::kernel::atan2Quadrant1;
using rotlab::kernel::sincos;

// |computed - exact| in units of the last place of the exact value.
double ulps(double computed, ref::Q exact) {
  const double e = double(exact);
  const double ulp = e == 0 ? 0x1p-1074 : std::nextafter(std::fabs(e), INFINITY) - std::fabs(e);
  return double(fabsq(ref::Q(computed) - exact)) / ulp;
}

void expectSinCos(double x) {
  double s, c;
  ASSERT_TRUE(sincos(x, s, c)) << x;
  EXPECT_LE(ulps(s, sinq(x)), 1.0) << "sin " << ref::str(x);
  EXPECT_LE(ulps(c, cosq(x)), 1.0) << "cos " << ref::str(x);
}

TEST(KernelSinCos, WithinAnUlpOnRandomArguments) {
  std::mt19937_64 rng(7);
  for (double range : {0.1, 1.0, 3.2, 7.0, 100.0, 1e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 20000; ++i) expectSinCos(u(rng));
  }
}

TEST(KernelSinCos, WithinAnUlpAtAndBesideMultiplesOfHalfPi) {
  for (int k = -200; k <= 200; ++k) {
    double x = double(k * (ref::kPi / 2));
    for (int step = 0; step < 40; ++step) x = std::nextafter(x, -INFINITY);
    for (int step = 0; step < 80; ++step, x = std::nextafter(x, INFINITY)) expectSinCos(x);
  }
}

TEST(KernelSinCos, ExactAtZeroAndForTinyArguments) {
  for (double x : {0.0, -0.0, 1e-300, -1e-300, 0x1p-1074, 1e-9, -1e-9}) {
    double s, c;
    ASSERT_TRUE(sincos(x, s, c));
    EXPECT_EQ(s, double(sinq(x)));
    EXPECT_EQ(std::signbit(s), std::signbit(x));
    EXPECT_EQ(c, double(cosq(x)));
  }
}

TEST(KernelSinCos, SaysWhereLibmMustBeUsed) {
  double s, c;
  EXPECT_FALSE(sincos(1e6, s, c));
  EXPECT_FALSE(sincos(-1e300, s, c));
  EXPECT_FALSE(sincos(double(NAN), s, c));
  EXPECT_FALSE(sincos(double(INFINITY), s, c));
}

// atan(y / x), as musl's atan2 (the libm of the wasm build) computes it: the
// rounded quotient adds up to half an ulp to atan's own error.
constexpr double kAtan2Ulps = 1.5;

TEST(KernelAtan2, WithinOneAndAHalfUlpsInTheFirstQuadrant) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 100000; ++i) {
    const double y = u(rng) * std::pow(10.0, int(rng() % 9) - 4), x = u(rng) * std::pow(10.0, int(rng() % 9) - 4);
    if (x == 0) continue;
    double a;
    ASSERT_TRUE(atan2Quadrant1(y, x, a));
    EXPECT_LE(ulps(a, atan2q(y, x)), kAtan2Ulps) << ref::str(y) << " " << ref::str(x);
  }
  // Beside the reduction thresholds 7/16, 11/16, 1 and at the ends.
  for (double r : {0.4375, 0.6875, 1.0, 1e-300, 0.0}) {
    double v = r;
    for (int step = 0; step < 20 && v > 0; ++step) v = std::nextafter(v, 0.0);
    for (int step = 0; step < 40; ++step, v = std::nextafter(v, 2.0)) {
      double a;
      ASSERT_TRUE(atan2Quadrant1(v, 1.0, a));
      EXPECT_LE(ulps(a, atan2q(v, 1)), kAtan2Ulps) << ref::str(v);
    }
  }
  double a;
  ASSERT_TRUE(atan2Quadrant1(0.0, 1.0, a));
  EXPECT_EQ(a, 0.0);
  ASSERT_TRUE(atan2Quadrant1(1.0, 0x1p-1074, a));
  EXPECT_EQ(a, double(ref::kPi / 2));
}

TEST(KernelAtan2, SaysWhereLibmMustBeUsed) {
  double a;
  EXPECT_FALSE(atan2Quadrant1(-1.0, 1.0, a));
  EXPECT_FALSE(atan2Quadrant1(1.0, 0.0, a));
  EXPECT_FALSE(atan2Quadrant1(1.0, -1.0, a));
  EXPECT_FALSE(atan2Quadrant1(double(INFINITY), 1.0, a));
  EXPECT_FALSE(atan2Quadrant1(double(NAN), 1.0, a));
}

}  // namespace

namespace {

// 2 / |q|^2 for the matrix of q: next to 1 without a division, and then
// exact above 1 and rounded at most once (half an ulp) below.
TEST(KernelTwoOverSquaredNorm, ExactAboveOneAndRoundedOnceBelow) {
  using Q = ref::Q;
  std::mt19937_64 gen(5);
  for (int n = 0; n < 20000; ++n) {
    const int k = static_cast<int>(gen() % (1u << 20));
    for (double x : {1 + k * 0x1p-52, 1 - k * 0x1p-53}) {
      const double s = rotlab::kernel::twoOverSquaredNorm(x);
      const Q exact = Q(2) / Q(x);
      const double ulp = s >= 2 ? 0x1p-51 : 0x1p-52;
      EXPECT_LE(double(fabsq(Q(s) - exact)), (x >= 1 ? 0.01 : 0.5) * ulp + 0x1p-62) << x;
    }
  }
  // Farther out it is the division.
  for (double x : {0.25, 0.9, 1.0 + 0x1p-31, 1.0 - 0x1p-31, 3.0, 1e10})
    EXPECT_EQ(rotlab::kernel::twoOverSquaredNorm(x), 2 / x) << x;
}
}  // namespace

namespace {

// rotate computes both of its formulas as one product (kernels.hpp): each
// lane must still be v + (R - I) v within 90 degrees of the identity and R v
// farther out, with exactly those operations in that order (== ignores only
// a zero's sign, which is all the shared product may change).
TEST(KernelRotate, IsVPlusRMinusIVNearTheIdentityAndRVFartherOut) {
  namespace k = rotlab::kernel;
  std::mt19937_64 gen(17);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> scale(0.5, 2);
  int near = 0;
  for (int i = 0; i < 100000; ++i) {
    k::Q4<double> q{g(gen), g(gen), g(gen), g(gen)};
    if (i % 3 == 0) q = {4 * q.w, q.x, q.y, q.z};  // many near the identity
    const double f = i % 5 == 0 ? scale(gen) : 1 / std::sqrt(k::sumSquares(q));
    q = {f * q.w, f * q.x, f * q.y, f * q.z};
    const k::V3<double> v{g(gen), g(gen), i % 7 == 0 ? 0.0 : g(gen)};
    const double n = k::sumSquares(q), s = k::twoOverSquaredNorm(n);
    double d[9], diag[3];
    k::rotationMinusIdentity(q, s, d, diag);
    d[0] = -diag[0], d[4] = -diag[1], d[8] = -diag[2];
    const k::V3<double> r = k::rotate(q, v);
    if (2 * (q.w * q.w) >= n) {
      ++near;
      EXPECT_EQ(r.x, v.x + (d[0] * v.x + d[1] * v.y + d[2] * v.z)) << i;
      EXPECT_EQ(r.y, v.y + (d[3] * v.x + d[4] * v.y + d[5] * v.z)) << i;
      EXPECT_EQ(r.z, v.z + (d[6] * v.x + d[7] * v.y + d[8] * v.z)) << i;
    } else {
      EXPECT_EQ(r.x, (1 + d[0]) * v.x + d[1] * v.y + d[2] * v.z) << i;
      EXPECT_EQ(r.y, d[3] * v.x + (1 + d[4]) * v.y + d[5] * v.z) << i;
      EXPECT_EQ(r.z, d[6] * v.x + d[7] * v.y + (1 + d[8]) * v.z) << i;
    }
  }
  EXPECT_GT(near, 20000);
}

// The lane helpers are the scalar operations: flipSign(m, x) is m ? -x : x
// and onlyWhere(m, x) is m ? x : +0, bit for bit, zeros and NaN included.
TEST(Lanes, FlipSignAndOnlyWhereAreTheScalarSelects) {
#ifdef ROTLAB_LANES2
  using rotlab::lanes::F64x2;
  const double xs[] = {0.0, -0.0, 1.5, -2.25, INFINITY, -INFINITY, NAN, 0x1p-1074};
  for (double a : xs)
    for (double b : xs) {
      const F64x2 x(_mm_set_pd(b, a));
      const auto m = F64x2(_mm_set_pd(-1.0, 1.0)) > F64x2(0.0);  // lanes: true, false
      double got[2];
      _mm_storeu_pd(got, rotlab::lanes::flipSign(m, x).v);
      const double want[2] = {-a, b};
      EXPECT_EQ(std::memcmp(got, want, sizeof got), 0) << a << " " << b;
      _mm_storeu_pd(got, rotlab::lanes::onlyWhere(m, x).v);
      const double kept[2] = {a, 0.0};
      EXPECT_EQ(std::memcmp(got, kept, sizeof got), 0) << a << " " << b;
    }
#else
  GTEST_SKIP() << "no SIMD lanes in this build";
#endif
}

}  // namespace
