// rotlab/matrix.hpp: checkMatrix and nearestRotation.
#include "rotlab/matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "expect.hpp"
#include "rotlab/quaternion.hpp"

namespace {

using acc::Regime;
using expect::maxDiff;
using expect::rows;
using ref::Q;
using rotlab::Mat3;
using rotlab::Quat;

// ---- checkMatrix -----------------------------------------------------------------

TEST(CheckMatrix, AcceptsRotations) {
  const auto c = rotlab::checkMatrix(Mat3(1.0));
  EXPECT_EQ(c.determinant, 1);
  EXPECT_EQ(c.orthogonalityError, 0);
  EXPECT_TRUE(c.isRotation);
  for (const Mat3& m : acc::matrices(Regime::Random, 1)) {
    const auto r = rotlab::checkMatrix(m);
    EXPECT_NEAR(r.determinant, 1, 2e-15);
    EXPECT_LE(r.orthogonalityError, 2e-15);
    EXPECT_TRUE(r.isRotation);
  }
}

TEST(CheckMatrix, ReportsDeterminantAndOrthogonalityErrorOfAnyMatrix) {
  // ||m^T m - I||_F and det, by hand.
  auto c = rotlab::checkMatrix(rows({{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(c.determinant, 2);
  EXPECT_EQ(c.orthogonalityError, 3);
  EXPECT_FALSE(c.isRotation);
  // A shear (not symmetric): m^T m - I has 0.5, 0.5 and 0.25 off the zeros.
  c = rotlab::checkMatrix(rows({{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(c.determinant, 1);
  EXPECT_EQ(c.orthogonalityError, 0.75);
  EXPECT_FALSE(c.isRotation);
  c = rotlab::checkMatrix(Mat3(0.0));
  EXPECT_EQ(c.determinant, 0);
  EXPECT_DOUBLE_EQ(c.orthogonalityError, std::sqrt(3.0));
  EXPECT_FALSE(c.isRotation);
  // Row-major: a non-symmetric matrix with det 6 either way round.
  c = rotlab::checkMatrix(rows({{1, 2, 0}, {0, 3, 0}, {0, 0, 2}}));
  EXPECT_EQ(c.determinant, 6);
}

TEST(CheckMatrix, RejectsOrthogonalReflections) {
  for (const Mat3& m : {rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}), rows({{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}), Mat3(-1.0),
                        -rotlab::matrixFromQuat(Quat(0.3, 0.1, -0.5, 0.8))}) {
    const auto c = rotlab::checkMatrix(m);
    EXPECT_NEAR(c.determinant, -1, 2e-15);
    EXPECT_LE(c.orthogonalityError, 2e-15);
    EXPECT_FALSE(c.isRotation);
  }
}

TEST(CheckMatrix, UsesTheContractTolerance) {
  // (1 + d) R: ||m^T m - I|| = sqrt(3) ((1 + d)^2 - 1), 1e-6 at d = 2.886751e-7.
  const Mat3 r = rotlab::matrixFromQuat(Quat(0.6, 0, 0.8, 0));
  EXPECT_TRUE(rotlab::checkMatrix((1 + 2.85e-7) * r).isRotation);
  EXPECT_FALSE(rotlab::checkMatrix((1 + 2.92e-7) * r).isRotation);
  EXPECT_TRUE(rotlab::checkMatrix((1 - 2.85e-7) * r).isRotation);
  EXPECT_FALSE(rotlab::checkMatrix((1 - 2.92e-7) * r).isRotation);
  EXPECT_EQ(rotlab::kRotationTolerance, 1e-6);
}

// ---- nearestRotation ----------------------------------------------------------------

TEST(NearestRotation, LeavesARotationAlone) {
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Mat3& m : acc::matrices(r, 2)) EXPECT_LE(maxDiff(rotlab::nearestRotation(m), m), 1e-15) << acc::fmt(m);
}

TEST(NearestRotation, IsThePolarFactor) { expect::accurate("nearestRotation", Regime::Random); }

TEST(NearestRotation, IsThePolarFactorNextToRotationsAndRankDeficiency) {
  expect::accurate("nearestRotation", Regime::NearSingular);
}

// Properties that hold whatever the matrix: the result is a rotation, N^T M
// is symmetric (first-order optimality), and no nearby rotation is closer.
void expectNearest(const Mat3& m) {
  const Mat3 n = rotlab::nearestRotation(m);
  EXPECT_LE(expect::orthogonalityError(n), 2e-15) << acc::fmt(m);
  EXPECT_NEAR(expect::determinant(n), 1, 2e-15) << acc::fmt(m);
  const ref::M3 mq = ref::quad(m), nq = ref::quad(n), s = ref::mul(ref::transpose(nq), mq);
  Q scale = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) scale = fmaxq(scale, fabsq(mq.a[i][j]));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      EXPECT_LE(double(fabsq(s.a[i][j] - s.a[j][i])), 4e-15 * double(scale) + 1e-300) << acc::fmt(m);
  const Q best = ref::frobeniusDistance(nq, mq);
  ref::Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const ref::M3 turn = ref::matrixFromAxisAngle(rng.unitVector(), 1e-3Q);
    EXPECT_GE(double(ref::frobeniusDistance(ref::mul(turn, nq), mq) - best), -1e-25) << acc::fmt(m);
  }
}

TEST(NearestRotation, GivesAProperRotationForReflections) {
  // det < 0: the nearest rotation has det +1, never -1.
  for (const Mat3& m : {rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}), rows({{0, 2, 0}, {1, 0, 0}, {0, 0, 1}}),
                        rows({{1, 0.2, 0.1}, {-0.3, 2, 0}, {0.1, 0.4, -3}}),
                        -rotlab::matrixFromQuat(Quat(0.3, 0.1, -0.5, 0.8)), -1.01 * Mat3(1.0)})
    expectNearest(m);
}

TEST(NearestRotation, GivesARotationForMinusIdentityAndTheZeroMatrix) {
  // Every half turn is nearest to -I (||R + I||^2 = 6 - 2 tr R, at least 4),
  // and every rotation to 0: any of them is right, but it must be a rotation.
  const Mat3 n = rotlab::nearestRotation(Mat3(-1.0));
  EXPECT_LE(expect::orthogonalityError(n), 2e-15);
  EXPECT_NEAR(expect::determinant(n), 1, 2e-15);
  EXPECT_NEAR(double(ref::frobeniusDistance(ref::quad(n), ref::quad(Mat3(-1.0)))), 2, 2e-15);
  const Mat3 z = rotlab::nearestRotation(Mat3(0.0));
  EXPECT_LE(expect::orthogonalityError(z), 2e-15);
  EXPECT_NEAR(expect::determinant(z), 1, 2e-15);
}

TEST(NearestRotation, IsOptimalForArbitraryMatrices) {
  ref::Rng rng(4);
  for (int n = 0; n < 300; ++n) {
    Mat3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rotlab::at(m, i, j) = rng.normal();
    expectNearest(m);
  }
}

TEST(NearestRotation, ImprovesAPerturbedRotation) {
  ref::Rng rng(5);
  for (double e : {1e-12, 1e-8, 1e-4, 0.1}) {
    for (int n = 0; n < 200; ++n) {
      const Mat3 r = ref::round(ref::matrixFromQuat(rng.unitQuat()));
      Mat3 m = r;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) rotlab::at(m, i, j) += e * rng.normal();
      const Mat3 nr = rotlab::nearestRotation(m);
      EXPECT_LE(double(ref::frobeniusDistance(ref::quad(nr), ref::quad(m))),
                double(ref::frobeniusDistance(ref::quad(r), ref::quad(m))) + 1e-15);
      expectNearest(m);
    }
  }
}

TEST(NearestRotation, DependsOnlyOnTheDirectionOfTheMatrix) {
  // nearestRotation(s M) = nearestRotation(M) for s > 0; powers of two
  // scale exactly.
  const Mat3 r = rotlab::matrixFromQuat(Quat(0.3, -0.5, 0.7, 0.2));
  for (double s : {0x1p-1000, 0x1p-700, 0x1p-500, 1e-100, 1e100, 0x1p500, 0x1p700, 0x1p1000})
    EXPECT_LE(maxDiff(rotlab::nearestRotation(s * r), r), 1e-15) << "scale " << s;
}

}  // namespace
