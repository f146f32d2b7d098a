// The quad reference checked against itself: its independent formulas must
// agree to quad precision before they can judge the double core.
#include "reference.hpp"

#include <gtest/gtest.h>

#include "expect.hpp"

namespace {

using ref::Q;

double maxDiff(const ref::M3& a, const ref::M3& b) {
  Q e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = fmaxq(e, fabsq(a.a[i][j] - b.a[i][j]));
  return double(e);
}
double maxDiff(const ref::Qt& a, const ref::Qt& b) {
  return double(fmaxq(fmaxq(fabsq(a.w - b.w), fabsq(a.x - b.x)), fmaxq(fabsq(a.y - b.y), fabsq(a.z - b.z))));
}
double maxDiffEitherSign(const ref::Qt& a, const ref::Qt& b) {
  return std::fmin(maxDiff(a, b), maxDiff(a, ref::neg(b)));
}

constexpr double kQuad = 1e-30;  // agreement expected between quad formulas

TEST(Reference, ElementaryRotationsAreRightHanded) {
  const ref::V3 x{{1, 0, 0}}, y{{0, 1, 0}}, z{{0, 0, 1}};
  auto same = [](const ref::V3& a, const ref::V3& b) { return double(ref::norm(ref::add(a, ref::scale(b, -1)))); };
  EXPECT_EQ(same(ref::mul(ref::rotationAbout(0, ref::kPi / 2), y), z), 0);
  EXPECT_EQ(same(ref::mul(ref::rotationAbout(1, ref::kPi / 2), z), x), 0);
  EXPECT_EQ(same(ref::mul(ref::rotationAbout(2, ref::kPi / 2), x), y), 0);
}

TEST(Reference, QuaternionMatrixAndRodriguesAgree) {
  ref::Rng rng(1);
  for (int n = 0; n < 1000; ++n) {
    const ref::V3 axis = rng.unitVector();
    const Q t = rng.uniform(-7, 7);
    const ref::Qt q = ref::quatFromAxisAngle(axis, t);
    EXPECT_LE(maxDiff(ref::matrixFromQuat(q), ref::matrixFromAxisAngle(axis, t)), kQuad);
    EXPECT_LE(maxDiffEitherSign(ref::quatFromMatrix(ref::matrixFromQuat(q)), q), kQuad);
    EXPECT_LE(double(ref::orthogonalityError(ref::matrixFromQuat(q))), kQuad);
    EXPECT_LE(double(fabsq(ref::det(ref::matrixFromQuat(q)) - 1)), kQuad);
  }
}

TEST(Reference, HalfTurnsAreExact) {
  // Exactly pi: the matrix is 2 k k^T - I and the quaternion has w = 0.
  const ref::V3 k = ref::normalize(ref::V3{{1, 2, 3}});
  const ref::M3 m = ref::matrixFromAxisAngle(k, ref::kPi);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_LE(double(fabsq(m.a[i][j] - (2 * k[i] * k[j] - (i == j)))), kQuad);
  EXPECT_EQ(double(ref::quatFromAxisAngle(k, ref::kPi).w), 0.0);
}

class ReferenceEuler : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceEuler, QuaternionAndMatrixProductsAgree) {
  const ref::Seq s = ref::seq(GetParam());
  ref::Rng rng(2);
  for (int n = 0; n < 500; ++n) {
    const Q a[3] = {rng.uniform(-7, 7), rng.uniform(-7, 7), rng.uniform(-7, 7)};
    EXPECT_LE(maxDiff(ref::matrixFromQuat(ref::quatFromEuler(s, a)), ref::matrixFromEuler(s, a)), kQuad);
  }
}

TEST_P(ReferenceEuler, ExtractionInvertsTheProduct) {
  const ref::Seq s = ref::seq(GetParam());
  ref::Rng rng(3);
  const double lo = s.proper() ? 0.01 : -1.56, hi = s.proper() ? 3.13 : 1.56;
  for (int n = 0; n < 500; ++n) {
    const Q a[3] = {rng.uniform(-3.14, 3.14), rng.uniform(lo, hi), rng.uniform(-3.14, 3.14)};
    const ref::Euler e = ref::eulerFromMatrix(ref::matrixFromEuler(s, a), s);
    EXPECT_FALSE(e.gimbalLock);
    for (int k = 0; k < 3; ++k) EXPECT_LE(double(fabsq(e.angles[k] - a[k])), 1e-28) << GetParam();
  }
}

TEST_P(ReferenceEuler, LockedExtractionReproducesTheRotation) {
  const ref::Seq s = ref::seq(GetParam());
  ref::Rng rng(4);
  for (Q b : acc::secondAnglesNearLock(s)) {
    if (ref::distanceFromGimbalLock(s, b) > 1e-9Q) continue;
    for (int n = 0; n < 50; ++n) {
      const Q a[3] = {rng.uniform(-3.14, 3.14), b, rng.uniform(-3.14, 3.14)};
      const ref::M3 m = ref::matrixFromEuler(s, a);
      const ref::Euler e = ref::eulerFromMatrix(m, s);
      ASSERT_TRUE(e.gimbalLock);
      EXPECT_EQ(double(e.lockDistance), double(ref::distanceFromGimbalLock(s, b)));
      // Contract v1.2: the third angle is 0 only at lock (within 2^-50), where
      // the rotation with it folded into the first is exact; beside it the
      // direct formulas reproduce the rotation too.
      if (ref::distanceFromGimbalLock(s, b) == 0) EXPECT_EQ(double(e.angles[2]), 0.0);
      EXPECT_LE(maxDiff(ref::matrixFromEuler(s, e.angles), m), kQuad) << GetParam();
    }
  }
}

// What makes "the exactly rounded answer" meaningful for a matrix beside
// gimbal lock: the angles of the rounded matrix, read off its entries, are
// those of the exact rotation to within a few ulps, although the first and
// third angles' sensitivity to a perturbation of the rotation is 1/d.
TEST_P(ReferenceEuler, RoundedMatrixDeterminesTheAnglesBesideLock) {
  const ref::Seq s = ref::seq(GetParam());
  ref::Rng rng(5);
  for (Q b : acc::secondAnglesNearLock(s)) {
    if (ref::distanceFromGimbalLock(s, b) < 1e-7Q) continue;
    for (int n = 0; n < 50; ++n) {
      const Q a[3] = {rng.uniform(-3.14, 3.14), b, rng.uniform(-3.14, 3.14)};
      const ref::M3 exact = ref::matrixFromEuler(s, a);
      const ref::Euler e = ref::eulerFromMatrix(exact, s);
      const ref::Euler r = ref::eulerFromMatrix(ref::quad(ref::round(exact)), s);
      for (int k = 0; k < 3; ++k) EXPECT_LE(ref::angleError(double(r.angles[k]), e.angles[k]), 5e-16) << GetParam();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSequences, ReferenceEuler, ::testing::ValuesIn(expect::allSequences()),
                         expect::SequenceName());

TEST(Reference, RotationBetweenTakesAToB) {
  ref::Rng rng(6);
  for (Q t : {1e-12Q, 1e-8Q, 1.0Q, ref::kPi - 1e-8Q, ref::kPi - 1e-12Q}) {
    for (int n = 0; n < 100; ++n) {
      const ref::V3 a = rng.unitVector();
      const ref::V3 b = ref::mul(ref::matrixFromAxisAngle(rng.perpendicularTo(a), t), a);
      const ref::V3 r = ref::rotate(ref::rotationBetween(a, b), a);
      EXPECT_LE(double(ref::norm(ref::add(r, ref::scale(b, -1)))), 1e-20);
    }
  }
}

TEST(Reference, NearestRotationIsUVTransposedOfTheSingularValueDecomposition) {
  // m = U diag(s) V^T, |s_3| smallest: the nearest rotation is U V^T, for
  // det m > 0, det m < 0 and rank 2 alike.
  ref::Rng rng(8);
  for (int n = 0; n < 500; ++n) {
    const ref::M3 u = ref::matrixFromQuat(rng.unitQuat()), v = ref::matrixFromQuat(rng.unitQuat());
    const Q s3 = n % 5 == 0 ? 1e-12Q : n % 5 == 1 ? -1e-12Q : Q(rng.uniform(-0.5, 0.5));
    const ref::M3 d = {{{rng.uniform(1, 2), 0, 0}, {0, rng.uniform(1, 2), 0}, {0, 0, s3}}};
    const ref::M3 m = ref::mul(ref::mul(u, d), ref::transpose(v));
    EXPECT_LE(maxDiff(ref::nearestRotation(m), ref::mul(u, ref::transpose(v))), 1e-28) << n;
  }
}

TEST(Reference, SlerpHasConstantSpeedAndExactEnds) {
  ref::Rng rng(7);
  for (int n = 0; n < 200; ++n) {
    const ref::Qt a = rng.unitQuat(), b = rng.unitQuat();
    EXPECT_LE(maxDiff(ref::slerp(a, b, 0), a), kQuad);
    const ref::Qt b1 = ref::dot(a, b) < 0 ? ref::neg(b) : b;
    EXPECT_LE(maxDiff(ref::slerp(a, b, 1), b1), kQuad);
    const Q total = acosq(ref::dot(a, b1));
    for (Q t : {0.1Q, 0.25Q, 0.5Q, 0.9Q}) {
      const ref::Qt q = ref::slerp(a, b, t);
      EXPECT_LE(double(fabsq(acosq(ref::dot(a, q)) - t * total)), 1e-25);
      EXPECT_LE(double(fabsq(ref::norm(q) - 1)), kQuad);
    }
  }
}

}  // namespace
