// rotlab/quaternion.hpp: length, normalisation, the w >= 0 representative,
// the Hamilton product, matrices from and to quaternions, rotating vectors.
#include "rotlab/quaternion.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "expect.hpp"

namespace {

using acc::Regime;
using expect::maxDiff;
using expect::rows;
using expect::sameBits;
using rotlab::Mat3;
using rotlab::Quat;
using rotlab::Vec3;

constexpr double u = DBL_EPSILON / 2;

// ---- length and normalisation ---------------------------------------------------

TEST(QuaternionNorm, NeitherOverflowsNorUnderflows) {
  EXPECT_EQ(rotlab::norm(Quat(1, 2, 2, 4)), 5);
  EXPECT_NEAR(rotlab::norm(Quat(1e300, 1e300, 1e300, 1e300)) / 2e300, 1, 2 * u);
  EXPECT_NEAR(rotlab::norm(Quat(-1e-300, 1e-300, 1e-300, 1e-300)) / 2e-300, 1, 2 * u);
}

TEST(Normalized, GivesAUnitQuaternionAtAnyScale) {
  for (double s : {1e-300, 1e-160, 1e-5, 1.0, 7.0, 1e160, 1e300}) {
    const Quat q = rotlab::normalized(Quat(s, -2 * s, 2 * s, 4 * s));
    EXPECT_LE(maxDiff(q, Quat(0.2, -0.4, 0.4, 0.8)), 2 * u) << s;
  }
}

// ---- canonical ----------------------------------------------------------------------

TEST(Canonical, MakesWNonNegative) {
  EXPECT_TRUE(sameBits(rotlab::canonical(Quat(-0.5, 0.5, -0.5, 0.5)), Quat(0.5, -0.5, 0.5, -0.5)));
  EXPECT_TRUE(sameBits(rotlab::canonical(Quat(0.5, 0.5, -0.5, 0.5)), Quat(0.5, 0.5, -0.5, 0.5)));
}

TEST(Canonical, AtAHalfTurnMakesTheFirstNonZeroOfXYZPositive) {
  EXPECT_TRUE(sameBits(rotlab::canonical(Quat(0, -0.6, 0.8, 0)), Quat(0, 0.6, -0.8, 0)));
  EXPECT_TRUE(sameBits(rotlab::canonical(Quat(0, 0, -0.6, 0.8)), Quat(0, 0, 0.6, -0.8)));
  EXPECT_TRUE(sameBits(rotlab::canonical(Quat(0, 0, 0, -1)), Quat(0, 0, 0, 1)));
  EXPECT_TRUE(sameBits(rotlab::canonical(Quat(0, 0.6, -0.8, 0)), Quat(0, 0.6, -0.8, 0)));
}

TEST(Canonical, NeverReturnsNegativeZero) {
  for (const Quat& q :
       {Quat(-0.0, -0.0, -1, -0.0), Quat(-0.0, 0, 0, 1), Quat(-1, -0.0, 0.0, -0.0), Quat(1, -0.0, -0.0, -0.0)}) {
    const Quat c = rotlab::canonical(q);
    EXPECT_FALSE(std::signbit(c.w) || (c.x == 0 && std::signbit(c.x)) || (c.y == 0 && std::signbit(c.y)) ||
                 (c.z == 0 && std::signbit(c.z)))
        << acc::fmt(q) << " -> " << acc::fmt(c);
  }
}

// ---- algebra ------------------------------------------------------------------------

TEST(Multiply, IsTheHamiltonProduct) {
  const Quat one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  EXPECT_EQ(rotlab::multiply(i, j), k);
  EXPECT_EQ(rotlab::multiply(j, k), i);
  EXPECT_EQ(rotlab::multiply(k, i), j);
  EXPECT_EQ(rotlab::multiply(j, i), -k);
  EXPECT_EQ(rotlab::multiply(i, i), -one);
  EXPECT_EQ(rotlab::multiply(rotlab::multiply(i, j), k), -one);  // ijk = -1
  // Raw quaternions: lengths multiply, nothing is normalised.
  EXPECT_EQ(rotlab::multiply(Quat(2, 0, 0, 0), Quat(0, 3, 0, 0)), Quat(0, 6, 0, 0));
}

TEST(Multiply, AppliesTheRightFactorFirst) {
  // a b rotates v as a (b v). a: a quarter turn about z, b: about x.
  const double c = std::sqrt(0.5);
  const Quat a(c, 0, 0, c), b(c, c, 0, 0);
  const Vec3 v(0, 1, 0);
  // a b: first b (y -> z), then a (z -> z).
  EXPECT_LE(maxDiff(rotlab::rotateVector(rotlab::multiply(a, b), v), Vec3(0, 0, 1)), acc::kUnitTarget);
  // b a: first a (y -> -x), then b (-x -> -x).
  EXPECT_LE(maxDiff(rotlab::rotateVector(rotlab::multiply(b, a), v), Vec3(-1, 0, 0)), acc::kUnitTarget);
  ref::Rng rng(1);
  for (int n = 0; n < 1000; ++n) {
    const Quat p = ref::round(rng.unitQuat()), q = ref::round(rng.unitQuat());
    const Vec3 w = ref::round(rng.unitVector());
    EXPECT_LE(
        maxDiff(rotlab::rotateVector(rotlab::multiply(p, q), w), rotlab::rotateVector(p, rotlab::rotateVector(q, w))),
        3e-15);
  }
}

TEST(Multiply, AccurateOnRandomQuaternions) { expect::accurate("multiply", Regime::Random); }

TEST(Multiply, AccurateNextToZeroAndHalfTurns) { expect::accurate("multiply", Regime::NearSingular); }

TEST(Conjugate, NegatesTheVectorPartExactly) {
  EXPECT_TRUE(sameBits(rotlab::conjugate(Quat(0.1, -0.2, 0.3, 4)), Quat(0.1, 0.2, -0.3, -4)));
}

TEST(Inverse, IsConjugateOverSquaredLengthWithoutOverflow) {
  EXPECT_EQ(rotlab::inverse(Quat(2, 0, 0, 0)), Quat(0.5, 0, 0, 0));
  EXPECT_LE(maxDiff(rotlab::inverse(Quat(0, 0, 0.5, 0)), Quat(0, 0, -2, 0)), 0);
  // |q|^2 alone would overflow or underflow here.
  const Quat big = rotlab::inverse(Quat(1e200, 0, 0, -1e200));
  EXPECT_NEAR(big.w / 5e-201, 1, 4 * u);
  EXPECT_NEAR(big.z / 5e-201, 1, 4 * u);
  const Quat tiny = rotlab::inverse(Quat(0, 3e-170, 4e-170, 0));
  EXPECT_NEAR(tiny.x / -1.2e169, 1, 4 * u);
  EXPECT_NEAR(tiny.y / -1.6e169, 1, 4 * u);
}

TEST(Inverse, TimesTheQuaternionIsOne) {
  ref::Rng rng(2);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = ref::round(ref::scale(rng.unitQuat(), rng.uniform(0.01, 100)));
    EXPECT_LE(maxDiff(rotlab::multiply(q, rotlab::inverse(q)), Quat(1, 0, 0, 0)), 1e-15) << acc::fmt(q);
    EXPECT_LE(maxDiff(rotlab::multiply(rotlab::inverse(q), q), Quat(1, 0, 0, 0)), 1e-15) << acc::fmt(q);
  }
}

// ---- matrixFromQuat -----------------------------------------------------------------

TEST(MatrixFromQuat, IsRowMajorWithColumnJTheImageOfBasisVectorJ) {
  // A quarter turn about z: x -> y, y -> -x. Not symmetric, so a transposed
  // matrix cannot pass.
  const double c = std::sqrt(0.5);
  const Mat3 m = rotlab::matrixFromQuat(Quat(c, 0, 0, c));
  EXPECT_LE(maxDiff(m, rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}})), 2 * u);
  EXPECT_NEAR(rotlab::at(m, 1, 0), 1, 2 * u);   // row 1, column 0: the y of the image of x
  EXPECT_NEAR(rotlab::at(m, 0, 1), -1, 2 * u);  // row 0, column 1: the x of the image of y
  // A third of a turn about (1, 1, 1): x -> y -> z -> x, exactly.
  const Mat3 p = rotlab::matrixFromQuat(Quat(0.5, 0.5, 0.5, 0.5));
  EXPECT_EQ(maxDiff(p, rows({{0, 0, 1}, {1, 0, 0}, {0, 1, 0}})), 0);
  ref::Rng rng(3);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = ref::round(rng.unitQuat());
    const Mat3 r = rotlab::matrixFromQuat(q);
    for (int j = 0; j < 3; ++j) {
      Vec3 e(0.0);
      e[j] = 1;
      const Vec3 image = rotlab::rotateVector(q, e);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(rotlab::at(r, i, j), image[i], 2e-15);
    }
  }
}

TEST(MatrixFromQuat, GivesTheSameMatrixForQAndMinusQ) {
  ref::Rng rng(4);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = ref::round(ref::scale(rng.unitQuat(), rng.uniform(0.1, 10)));
    EXPECT_EQ(rotlab::matrixFromQuat(q), rotlab::matrixFromQuat(-q)) << acc::fmt(q);
  }
}

TEST(MatrixFromQuat, NormalisesItsArgument) {
  ref::Rng rng(5);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = ref::round(rng.unitQuat());
    const Mat3 m = rotlab::matrixFromQuat(q);
    for (double s : {1e-300, 0.01, 3.0, 1e300}) EXPECT_LE(maxDiff(rotlab::matrixFromQuat(s * q), m), 1e-15);
  }
}

TEST(MatrixFromQuat, GivesARotation) {
  for (const Quat& q : acc::quats(Regime::Random, 6)) {
    const Mat3 m = rotlab::matrixFromQuat(q);
    EXPECT_LE(expect::orthogonalityError(m), 2e-15);
    EXPECT_NEAR(expect::determinant(m), 1, 2e-15);
  }
}

TEST(MatrixFromQuat, AccurateOnRandomRotations) { expect::accurate("matrixFromQuat", Regime::Random); }

TEST(MatrixFromQuat, AccurateNextToZeroAndHalfTurns) { expect::accurate("matrixFromQuat", Regime::NearSingular); }

// ---- quatFromMatrix -----------------------------------------------------------------

TEST(QuatFromMatrix, ReturnsWNonNegative) {
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Mat3& m : acc::matrices(r, 7)) EXPECT_GE(rotlab::quatFromMatrix(m).w, 0) << acc::fmt(m);
}

TEST(QuatFromMatrix, IsExactForHalfTurnsAboutTheAxes) {
  EXPECT_TRUE(sameBits(rotlab::quatFromMatrix(rows({{1, 0, 0}, {0, -1, 0}, {0, 0, -1}})), Quat(0, 1, 0, 0)));
  EXPECT_TRUE(sameBits(rotlab::quatFromMatrix(rows({{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}})), Quat(0, 0, 1, 0)));
  EXPECT_TRUE(sameBits(rotlab::quatFromMatrix(rows({{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}})), Quat(0, 0, 0, 1)));
  EXPECT_TRUE(sameBits(rotlab::quatFromMatrix(Mat3(1.0)), Quat(1, 0, 0, 0)));
}

TEST(QuatFromMatrix, ReadsTheMatrixRowMajor) {
  // The quarter turn about +z, written by rows; its transpose turns about -z.
  const double c = std::sqrt(0.5);
  EXPECT_LE(maxDiff(rotlab::quatFromMatrix(rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}})), Quat(c, 0, 0, c)), 2 * u);
  EXPECT_LE(maxDiff(rotlab::quatFromMatrix(rows({{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}})), Quat(c, 0, 0, -c)), 2 * u);
}

TEST(QuatFromMatrix, InvertsMatrixFromQuat) {
  for (const Quat& q : acc::quats(Regime::Random, 8, false))
    EXPECT_LE(expect::maxDiffEitherSign(rotlab::quatFromMatrix(rotlab::matrixFromQuat(q)), q), 1e-15) << acc::fmt(q);
}

// Next to the identity w = sqrt(1 + trace) / 2 is within an ulp of 1, and
// the sum 1 + trace (near 4) would round away digits that w keeps: w is to be
// that value of the matrix as given rounded once (half an ulp; it was 0.74).
TEST(QuatFromMatrix, NextToTheIdentityRoundsWOnce) {
  ref::Rng rng(31);
  double worst = 0;
  using ref::Q;
  for (Q t : {1e-12Q, 1e-9Q, 1e-7Q, 1e-6Q, 1e-5Q, 1e-4Q, 1e-3Q})
    for (int n = 0; n < 300; ++n) {
      const Mat3 m = ref::round(ref::matrixFromAxisAngle(rng.unitVector(), t));
      const Q exact = sqrtq(1 + (Q(rotlab::at(m, 0, 0)) + Q(rotlab::at(m, 1, 1)) + Q(rotlab::at(m, 2, 2)))) / 2;
      const double w = rotlab::quatFromMatrix(m).w;
      const double ulp = exact < 1 ? 0x1p-53 : 0x1p-52;
      worst = std::fmax(worst, double(fabsq(Q(w) - exact)) / ulp);
    }
  EXPECT_LE(worst, 0.501);
}

TEST(QuatFromMatrix, AccurateOnRandomRotations) { expect::accurate("quatFromMatrix", Regime::Random); }

TEST(QuatFromMatrix, AccurateNextToZeroAndHalfTurns) { expect::accurate("quatFromMatrix", Regime::NearSingular); }

// ---- rotateVector -----------------------------------------------------------------

TEST(RotateVector, AgreesWithTheMatrixAndKeepsLength) {
  ref::Rng rng(9);
  for (const Quat& q : acc::quats(Regime::Random, 10)) {
    const Vec3 v = ref::round(ref::scale(rng.unitVector(), 2));
    const Vec3 r = rotlab::rotateVector(q, v);
    EXPECT_LE(maxDiff(r, rotlab::matrixFromQuat(q) * v), 4e-15);
    EXPECT_NEAR(rotlab::norm(r), 2, 4e-15);
  }
}

TEST(RotateVector, NormalisesTheQuaternion) {
  const double c = std::sqrt(0.5);
  EXPECT_LE(maxDiff(rotlab::rotateVector(Quat(5 * c, 0, 0, 5 * c), Vec3(1, 0, 0)), Vec3(0, 1, 0)), acc::kUnitTarget);
  EXPECT_LE(maxDiff(rotlab::rotateVector(Quat(0, 1e-300, 0, 0), Vec3(0, 1, 0)), Vec3(0, -1, 0)), 0);
}

TEST(RotateVector, AccurateOnRandomRotations) { expect::accurate("rotateVector", Regime::Random); }

TEST(RotateVector, AccurateNextToZeroAndHalfTurns) { expect::accurate("rotateVector", Regime::NearSingular); }

}  // namespace
