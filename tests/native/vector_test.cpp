// rotlab/vector.hpp: robust length, the accurate cross product,
// perpendicular, rotationBetween and rodrigues.
#include "rotlab/vector.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "expect.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/quaternion.hpp"

namespace {

using acc::Regime;
using expect::maxDiff;
using ref::Q;
using rotlab::Quat;
using rotlab::Vec3;

constexpr double u = DBL_EPSILON / 2;  // unit roundoff, 2^-53

double relativeError(double x, Q truth) { return truth == 0 ? std::fabs(x) : double(fabsq((x - truth) / truth)); }

// ---- norm --------------------------------------------------------------------

TEST(Norm, IsExactForPythagoreanQuadruples) {
  EXPECT_EQ(rotlab::norm(Vec3(3, 4, 0)), 5);
  EXPECT_EQ(rotlab::norm(Vec3(2, -3, 6)), 7);
  EXPECT_EQ(rotlab::norm(Vec3(0, 0, 0)), 0);
}

TEST(Norm, NeitherOverflowsNorUnderflows) {
  EXPECT_NEAR(rotlab::norm(Vec3(3e200, 4e200, 0)) / 5e200, 1, 2 * u);
  EXPECT_NEAR(rotlab::norm(Vec3(3e-200, 4e-200, 0)) / 5e-200, 1, 2 * u);
  EXPECT_EQ(rotlab::norm(Vec3(DBL_MAX, 0, 0)), DBL_MAX);
  EXPECT_EQ(rotlab::norm(Vec3(0, -DBL_MAX / 2, DBL_MAX / 2)), std::sqrt(0.5) * DBL_MAX);
  // Subnormal entries, exact multiples of 2^-1074.
  EXPECT_EQ(rotlab::norm(Vec3(3 * 0x1p-1074, 4 * 0x1p-1074, 0)), 5 * 0x1p-1074);
  EXPECT_EQ(rotlab::norm(Vec3(0x1p-1074, 0, 0)), 0x1p-1074);
}

TEST(Norm, IsAccurateToTheTextbookBound) {
  // sqrt of a sum of 3 squares: relative error below 2.5 u (Higham 2002,
  // section 3.1); we allow 3 u, for any scale.
  ref::Rng rng(1);
  double worst = 0;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const double scale = std::ldexp(1.0, int(rng.uniform(-1000, 1000)));
    const Vec3 v = ref::round(ref::scale(rng.unitVector(), rng.uniform(0.5, 2) * scale));
    worst = std::fmax(worst, relativeError(rotlab::norm(v), ref::norm(ref::quad(v))));
  }
  RecordProperty("worst_relative_error", acc::fmt(worst));
  EXPECT_LE(worst, 3 * u);
}

// ---- crossAccurate -------------------------------------------------------------

// Products of doubles are exact in quad, so the quad cross product of the
// double inputs is exact to 1e-34: each component of ours must be within 2 u
// of it, relative (Jeannerod, Louvet & Muller 2013), even when it is tiny next
// to the products, as for nearly parallel vectors.
TEST(CrossAccurate, EachComponentIsWithinTwoUnitRoundoffs) {
  ref::Rng rng(2);
  double worst = 0;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const ref::V3 aq = rng.unitVector();
    // Every other pair nearly parallel: b = a turned by 1e-14 .. 1e-2.
    const Q angle = n % 2 ? Q(std::pow(10.0, rng.uniform(-14, -2))) : Q(rng.uniform(0, 3));
    const ref::V3 bq = ref::mul(ref::matrixFromAxisAngle(rng.perpendicularTo(aq), angle), aq);
    const Vec3 a = ref::round(aq), b = ref::round(bq);
    const Vec3 c = rotlab::crossAccurate(a, b);
    const ref::V3 t = ref::cross(ref::quad(a), ref::quad(b));
    for (int k = 0; k < 3; ++k) worst = std::fmax(worst, relativeError(c[k], t[k]));
  }
  RecordProperty("worst_relative_error", acc::fmt(worst));
  EXPECT_LE(worst, 2 * u);
}

TEST(CrossAccurate, IsRightHandedAndVanishesForParallelVectors) {
  EXPECT_EQ(rotlab::crossAccurate(Vec3(1, 0, 0), Vec3(0, 1, 0)), Vec3(0, 0, 1));
  EXPECT_EQ(rotlab::crossAccurate(Vec3(0, 1, 0), Vec3(0, 0, 1)), Vec3(1, 0, 0));
  EXPECT_EQ(rotlab::crossAccurate(Vec3(0, 0, 1), Vec3(1, 0, 0)), Vec3(0, 1, 0));
  const Vec3 a(0.1, -0.7, 0.3);
  EXPECT_EQ(rotlab::crossAccurate(a, a), Vec3(0.0));
  EXPECT_EQ(rotlab::crossAccurate(a, -2.0 * a), Vec3(0.0));
}

// ---- perpendicular ---------------------------------------------------------------

TEST(Perpendicular, IsAUnitVectorPerpendicularToA) {
  ref::Rng rng(3);
  std::vector<Vec3> in = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {1, 1, 1}, {-1e-300, 0, 1e-300}, {1e300, 2e300, -3e300}};
  for (int n = 0; n < 1000; ++n) in.push_back(ref::round(ref::scale(rng.unitVector(), rng.uniform(0.1, 10))));
  for (const Vec3& a : in) {
    const Vec3 p = rotlab::perpendicular(a);
    const ref::V3 pq = ref::quad(p), aq = ref::quad(a);
    EXPECT_NEAR(double(ref::norm(pq)), 1, 4 * u) << acc::fmt(a);
    EXPECT_LE(double(fabsq(ref::dot(pq, aq)) / ref::norm(aq)), 4 * u) << acc::fmt(a);
  }
}

// ---- rotationBetween ---------------------------------------------------------------

TEST(RotationBetween, AccurateOnRandomDirections) { expect::accurate("rotationBetween", Regime::Random); }

TEST(RotationBetween, AccurateForNearlyParallelAndNearlyOppositeDirections) {
  expect::accurate("rotationBetween", Regime::NearSingular);
}

TEST(RotationBetween, TakesAToBAlongTheShortestArc) {
  ref::Rng rng(4);
  for (const auto& p : acc::vectorPairs(Regime::Random, 5)) {
    const Quat q = rotlab::rotationBetween(p.a, p.b);
    EXPECT_GE(q.w, 0);
    const Vec3 ua = p.a / rotlab::norm(p.a), ub = p.b / rotlab::norm(p.b);
    EXPECT_LE(maxDiff(rotlab::rotateVector(q, ua), ub), 1e-15);
    // Minimal: the axis is perpendicular to both, and the angle is theirs.
    const Vec3 axis(q.x, q.y, q.z);
    EXPECT_LE(std::fabs(glm::dot(axis, ua)), 1e-15);
    EXPECT_LE(std::fabs(glm::dot(axis, ub)), 1e-15);
    const double between = std::atan2(rotlab::norm(glm::cross(ua, ub)), glm::dot(ua, ub));
    EXPECT_NEAR(rotlab::axisAngleFromQuat(q).angle, between, 1e-15);
  }
}

TEST(RotationBetween, IsTheIdentityForTheSameDirection) {
  for (const Vec3& a : {Vec3(1, 0, 0), Vec3(0.3, -0.2, 0.9), Vec3(1e-300, 1e-300, 0)}) {
    EXPECT_TRUE(expect::sameBits(rotlab::rotationBetween(a, a), Quat(1, 0, 0, 0)));
    EXPECT_TRUE(expect::sameBits(rotlab::rotationBetween(a, 4.0 * a), Quat(1, 0, 0, 0)));
    // 3 a is rounded, so only nearly parallel.
    EXPECT_LE(maxDiff(rotlab::rotationBetween(a, 3.0 * a), Quat(1, 0, 0, 0)), acc::kUnitTarget);
  }
}

TEST(RotationBetween, OppositeDirectionsGiveAHalfTurnAboutAPerpendicularAxis) {
  for (const Vec3& a : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1), Vec3(1, 2, 3), Vec3(-1e200, 3e200, 2e200),
                        Vec3(0.6, 0.8, 0), Vec3(1e-300, 0, -2e-300)}) {
    const Quat q = rotlab::rotationBetween(a, -0.5 * a);
    EXPECT_EQ(q.w, 0) << acc::fmt(a);
    const Vec3 axis(q.x, q.y, q.z), ua = a / rotlab::norm(a);
    EXPECT_NEAR(rotlab::norm(axis), 1, 4 * u) << acc::fmt(a);
    EXPECT_LE(std::fabs(glm::dot(axis, ua)), 4 * u) << acc::fmt(a);
    EXPECT_LE(maxDiff(rotlab::rotateVector(q, ua), -ua), 1e-15) << acc::fmt(a);
  }
}

TEST(RotationBetween, DependsOnlyOnTheDirections) {
  ref::Rng rng(6);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 a = ref::round(rng.unitVector()), b = ref::round(rng.unitVector());
    const Quat q = rotlab::rotationBetween(a, b);
    // Powers of two scale exactly, so the answer must not move at all.
    EXPECT_TRUE(expect::sameBits(rotlab::rotationBetween(0x1p900 * a, 0x1p-900 * b), q));
    EXPECT_LE(maxDiff(rotlab::rotationBetween(3.7 * a, 0.2 * b), q), acc::kUnitTarget);
  }
}

// ---- rodrigues ---------------------------------------------------------------------

TEST(Rodrigues, AccurateOnRandomArguments) { expect::accurate("rodrigues", Regime::Random); }

TEST(Rodrigues, AccurateNextToZeroAndHalfTurns) { expect::accurate("rodrigues", Regime::NearSingular); }

TEST(Rodrigues, IsRightHanded) {
  const double h = rotlab::kPi / 2;
  EXPECT_LE(maxDiff(rotlab::rodrigues(Vec3(0, 0, 1), h, Vec3(1, 0, 0)), Vec3(0, 1, 0)), acc::kUnitTarget);
  EXPECT_LE(maxDiff(rotlab::rodrigues(Vec3(1, 0, 0), h, Vec3(0, 1, 0)), Vec3(0, 0, 1)), acc::kUnitTarget);
  EXPECT_LE(maxDiff(rotlab::rodrigues(Vec3(0, 2, 0), h, Vec3(0, 0, 1)), Vec3(1, 0, 0)), acc::kUnitTarget);
}

TEST(Rodrigues, AgreesWithRotateVector) {
  for (const auto& c : acc::axisAngleArgs(Regime::Random, 7)) {
    const Vec3 v(0.48, -0.6, 0.64);
    EXPECT_LE(maxDiff(rotlab::rodrigues(c.axis, c.angle, v),
                      rotlab::rotateVector(rotlab::quatFromAxisAngle(c.axis, c.angle), v)),
              2e-15)
        << "axis " << acc::fmt(c.axis) << " angle " << c.angle;
  }
}

TEST(Rodrigues, KeepsTheComponentAlongTheAxisAndTheLength) {
  ref::Rng rng(8);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 k = ref::round(rng.unitVector()), v = ref::round(ref::scale(rng.unitVector(), 3));
    const Vec3 r = rotlab::rodrigues(k, rng.uniform(-10, 10), v);
    EXPECT_NEAR(glm::dot(r, k), glm::dot(v, k), 4e-15);
    EXPECT_NEAR(rotlab::norm(r), 3, 4e-15);
  }
}

}  // namespace
