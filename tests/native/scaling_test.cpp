// rotlab/scaling.hpp: power-of-two scaling without libm calls, equal bit for
// bit to std::ldexp and std::ilogb, into and out of the subnormals too.
#include "rotlab/scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Scaling, TimesPowerOfTwoIsLdexpBitForBit) {
  std::mt19937_64 gen(61);
  std::uniform_real_distribution<double> unit(-2, 2), exponent(-1074, 1023);
  std::uniform_int_distribution<int> e(-1100, 1100);
  for (int n = 0; n < 200000; ++n) {
    const double x = unit(gen) * std::pow(2.0, std::floor(exponent(gen)));
    const int k = n % 8 == 0 ? -1022 - n % 60 : e(gen);  // rounding into the subnormals, often
    ASSERT_TRUE(sameBits(rotlab::scaling::timesPowerOfTwo(x, k), std::ldexp(x, k))) << x << " " << k;
  }
  const double special[] = {0.0, -0.0, INFINITY, -INFINITY, 0x1p-1074, -0x1.8p-1073, 0x1.fffffffffffffp1023, 1.5};
  for (double x : special)
    for (int k : {-1075, -1074, -1023, -1022, -1, 0, 1, 1022, 1023, 1024, 2000})
      EXPECT_TRUE(sameBits(rotlab::scaling::timesPowerOfTwo(x, k), std::ldexp(x, k))) << x << " " << k;
}

TEST(Scaling, ExponentIsTheLargestComponentsIlogb) {
  std::mt19937_64 gen(62);
  std::uniform_real_distribution<double> unit(-1, 1), exponent(-1080, 1023);
  for (int n = 0; n < 100000; ++n) {
    double x[4];
    for (double& v : x) v = unit(gen) * std::pow(2.0, exponent(gen));
    double big = 0;
    for (double v : x) big = std::fmax(big, std::fabs(v));
    ASSERT_EQ(rotlab::scaling::exponent(x, 4), big == 0 ? 0 : std::ilogb(big)) << big;
  }
  const double zeros[3] = {0.0, -0.0, 0.0}, subnormal[3] = {0x1p-1070, -0x1p-1060, 0}, infinite[3] = {1, -INFINITY, 0};
  EXPECT_EQ(rotlab::scaling::exponent(zeros, 3), 0);
  EXPECT_EQ(rotlab::scaling::exponent(subnormal, 3), -1060);
  EXPECT_EQ(rotlab::scaling::exponent(infinite, 3), std::ilogb(INFINITY));
}

}  // namespace
