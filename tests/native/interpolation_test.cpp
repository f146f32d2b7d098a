// rotlab/interpolation.hpp: slerp, nlerp, and the seven methods of
// interpolate that the lecture compares.
#include "rotlab/interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "expect.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/quaternion.hpp"

namespace {

using acc::Regime;
using expect::maxDiff;
using expect::rows;
using expect::sameBits;
using ref::Q;
using rotlab::Mat3;
using rotlab::Method;
using rotlab::Quat;
using rotlab::Vec3;

constexpr double kPi = rotlab::kPi;
constexpr double kDeg = kPi / 180;

Quat about(const Vec3& axis, double angle) { return rotlab::quatFromAxisAngle(axis, angle); }

// The 4D angle between two unit quaternions, in quad: 2 atan2(|a - b|, |a + b|).
double between(const Quat& a, const Quat& b) {
  const ref::Qt p = ref::normalize(ref::quad(a)), q = ref::normalize(ref::quad(b));
  const ref::Qt d{p.w - q.w, p.x - q.x, p.y - q.y, p.z - q.z}, s{p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z};
  return double(2 * atan2q(ref::norm(d), ref::norm(s)));
}

// ---- slerp ----------------------------------------------------------------------------

TEST(Slerp, IsExactAtBothEnds) {
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const auto& p : acc::quatPairs(r, 1)) {
      const Quat a = rotlab::normalized(p.q0), b = rotlab::normalized(p.q1);
      EXPECT_TRUE(sameBits(rotlab::slerp(p.q0, p.q1, 0), a)) << acc::fmt(p.q0) << " " << acc::fmt(p.q1);
      EXPECT_TRUE(sameBits(rotlab::slerp(p.q0, p.q1, 1), glm::dot(a, b) < 0 ? -b : b))
          << acc::fmt(p.q0) << " " << acc::fmt(p.q1);
    }
}

TEST(Slerp, HasConstantAngularSpeed) {
  for (const auto& p : acc::quatPairs(Regime::Random, 2)) {
    const Quat a = rotlab::normalized(p.q0);
    const double total = between(a, rotlab::slerp(p.q0, p.q1, 1));
    for (double t : {0.1, 0.25, 0.5, 0.8, 1.0}) {
      const Quat q = rotlab::slerp(p.q0, p.q1, t);
      EXPECT_NEAR(between(a, q), t * total, 1e-15) << t;
      EXPECT_NEAR(double(ref::norm(ref::quad(q))), 1, acc::kUnitTarget);
    }
    // Outside [0, 1] too, along the same great circle.
    for (double t : {-0.5, 1.5}) EXPECT_NEAR(between(a, rotlab::slerp(p.q0, p.q1, t)), std::fabs(t) * total, 2e-15);
  }
}

TEST(Slerp, TakesTheShorterArc) {
  for (const auto& p : acc::quatPairs(Regime::Random, 3)) {
    const Quat q = rotlab::slerp(p.q0, p.q1, p.t);
    EXPECT_TRUE(sameBits(q, rotlab::slerp(p.q0, -p.q1, p.t))) << acc::fmt(p.q0) << " " << acc::fmt(p.q1);
    // At most a quarter turn of S^3 from q0: the rotation angle is at most pi.
    EXPECT_LE(between(rotlab::normalized(p.q0), q), kPi / 2 + 1e-15);
  }
  // A rotation by 10 degrees about z, given as q and as -q: the path from the
  // identity turns by 5 degrees at t = 1/2, not by 175.
  const Quat target = about(Vec3(0, 0, 1), 10 * kDeg);
  for (const Quat& q1 : {target, -target}) {
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(rotlab::slerp(Quat(1, 0, 0, 0), q1, 0.5));
    EXPECT_NEAR(a.angle, 5 * kDeg, 1e-15);
  }
}

TEST(Slerp, IsStableForEqualAndNearlyEqualRotations) {
  const Quat q(0.3, -0.1, 0.9, 0.3);
  for (double t : {0.0, 0.3, 1.0}) EXPECT_TRUE(sameBits(rotlab::slerp(q, q, t), rotlab::normalized(q)));
  for (double t : {0.0, 0.3, 1.0}) EXPECT_TRUE(sameBits(rotlab::slerp(q, -q, t), rotlab::normalized(q)));
  for (double t : {0.0, 0.3, 1.0}) EXPECT_TRUE(sameBits(rotlab::slerp(q, 4.0 * q, t), rotlab::normalized(q)));
}

TEST(Slerp, AccurateOnRandomPairs) { expect::accurate("slerp", Regime::Random); }

TEST(Slerp, AccurateForNearlyEqualPairsAndOppositeSigns) { expect::accurate("slerp", Regime::NearSingular); }

// ---- nlerp ----------------------------------------------------------------------------

TEST(Nlerp, IsAUnitQuaternionOnTheShorterArc) {
  for (const auto& p : acc::quatPairs(Regime::Random, 4)) {
    const Quat q = rotlab::nlerp(p.q0, p.q1, p.t);
    EXPECT_NEAR(double(ref::norm(ref::quad(q))), 1, acc::kUnitTarget);
    EXPECT_TRUE(sameBits(q, rotlab::nlerp(p.q0, -p.q1, p.t)));
    // Between the ends on the great circle: the two partial angles add up.
    const Quat a = rotlab::slerp(p.q0, p.q1, 0), b = rotlab::slerp(p.q0, p.q1, 1);
    EXPECT_NEAR(between(a, q) + between(q, b), between(a, b), 2e-15);
    EXPECT_LE(maxDiff(rotlab::nlerp(p.q0, p.q1, 0.5), rotlab::slerp(p.q0, p.q1, 0.5)), 1e-15);
  }
}

TEST(Nlerp, AccurateOnRandomPairs) { expect::accurate("nlerp", Regime::Random); }

TEST(Nlerp, AccurateForNearlyEqualPairsAndOppositeSigns) { expect::accurate("nlerp", Regime::NearSingular); }

// ---- interpolate ----------------------------------------------------------------------

TEST(ParseMethod, AcceptsTheSevenContractNamesOnly) {
  const std::pair<const char*, Method> names[] = {{"matrix-lerp", Method::MatrixLerp},
                                                  {"euler-lerp", Method::EulerLerp},
                                                  {"rotvec-lerp", Method::RotvecLerp},
                                                  {"rotvec-offset", Method::RotvecOffset},
                                                  {"quat-lerp", Method::QuatLerp},
                                                  {"nlerp", Method::Nlerp},
                                                  {"slerp", Method::Slerp}};
  for (const auto& [s, m] : names) EXPECT_EQ(rotlab::parseMethod(s), m) << s;
  for (const char* s : {"", "Slerp", "SLERP", "lerp", "slerp ", "matrix_lerp", "quat-slerp", "rotvec"})
    EXPECT_FALSE(rotlab::parseMethod(s)) << "'" << s << "'";
}

const std::vector<std::string> kMethods = {"matrix-lerp", "euler-lerp", "rotvec-lerp", "rotvec-offset",
                                           "quat-lerp",   "nlerp",      "slerp"};

class InterpolateAllMethods : public ::testing::TestWithParam<std::string> {
 protected:
  Method method = *rotlab::parseMethod(GetParam());
  rotlab::EulerSeq xyz = *rotlab::parseEulerSeq("XYZ");
};

TEST_P(InterpolateAllMethods, StartsAtTheFirstRotationAndEndsAtTheSecond) {
  ref::Rng rng(5);
  for (int n = 0; n < 500; ++n) {
    const Quat q0 = ref::round(rng.unitQuat()), q1 = ref::round(rng.unitQuat());
    const auto a = rotlab::interpolate(method, q0, q1, 0, xyz), b = rotlab::interpolate(method, q0, q1, 1, xyz);
    EXPECT_LE(maxDiff(a.matrix, rotlab::matrixFromQuat(q0)), 2e-15) << GetParam();
    EXPECT_LE(maxDiff(b.matrix, rotlab::matrixFromQuat(q1)), 2e-15) << GetParam();
    EXPECT_TRUE(a.isRotation);
    EXPECT_TRUE(b.isRotation);
  }
}

TEST_P(InterpolateAllMethods, AgreeOnTheMidpointOfATurnAboutOneAxis) {
  // From the identity to 100 degrees about z every method but matrix-lerp
  // turns by 50 degrees about z at t = 1/2 (Euler XYZ angles are [0, 0, t 100]).
  const auto r = rotlab::interpolate(method, Quat(1, 0, 0, 0), about(Vec3(0, 0, 1), 100 * kDeg), 0.5, xyz);
  if (method == Method::MatrixLerp) {
    EXPECT_FALSE(r.isRotation);
    return;
  }
  EXPECT_LE(maxDiff(r.matrix, rotlab::matrixFromAxisAngle(Vec3(0, 0, 1), 50 * kDeg)), 1e-15) << GetParam();
  EXPECT_TRUE(r.isRotation);
}

TEST_P(InterpolateAllMethods, IsARotationExceptForMatrixLerp) {
  ref::Rng rng(6);
  for (int n = 0; n < 500; ++n) {
    const Quat q0 = ref::round(rng.unitQuat()), q1 = ref::round(rng.unitQuat());
    const auto r = rotlab::interpolate(method, q0, q1, rng.uniform(0.05, 0.95), xyz);
    EXPECT_EQ(r.isRotation, rotlab::checkMatrix(r.matrix).isRotation);
    if (method != Method::MatrixLerp) {
      EXPECT_TRUE(r.isRotation) << GetParam();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seven, InterpolateAllMethods, ::testing::ValuesIn(kMethods),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(Interpolate, MatrixLerpMidpointOfOppositeTurnsAboutYIsNotARotation) {
  // (R_y(-90) + R_y(90)) / 2 = diag(0, 1, 0).
  const Quat q0 = about(Vec3(0, 1, 0), -90 * kDeg), q1 = about(Vec3(0, 1, 0), 90 * kDeg);
  const auto r = rotlab::interpolate(Method::MatrixLerp, q0, q1, 0.5, *rotlab::parseEulerSeq("XYZ"));
  EXPECT_LE(maxDiff(r.matrix, rows({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}})), acc::kUnitTarget);
  EXPECT_FALSE(r.isRotation);
}

TEST(Interpolate, MatrixLerpIsTheEntrywiseLerp) {
  const Quat q0(0.3, 0.1, -0.5, 0.8), q1(-0.2, 0.7, 0.1, 0.4);
  const auto r = rotlab::interpolate(Method::MatrixLerp, q0, q1, 0.3, *rotlab::parseEulerSeq("XYZ"));
  EXPECT_LE(maxDiff(r.matrix, 0.7 * rotlab::matrixFromQuat(q0) + 0.3 * rotlab::matrixFromQuat(q1)), acc::kUnitTarget);
}

TEST(Interpolate, QuatLerpReportsTheLengthOfTheUnnormalisedQuaternion) {
  // Identity to 120 degrees about z: q0.q1 = cos 60, so at t = 1/2 the lerp
  // has length cos 30 degrees, and its direction is the 60 degree turn.
  const Quat q0(1, 0, 0, 0), q1 = about(Vec3(0, 0, 1), 120 * kDeg);
  const auto seq = *rotlab::parseEulerSeq("XYZ");
  for (const Quat& b : {q1, -q1}) {
    const auto r = rotlab::interpolate(Method::QuatLerp, q0, b, 0.5, seq);
    EXPECT_NEAR(r.norm, std::cos(30 * kDeg), acc::kUnitTarget);
    EXPECT_LE(maxDiff(r.matrix, rotlab::matrixFromAxisAngle(Vec3(0, 0, 1), 60 * kDeg)), 1e-15);
    EXPECT_TRUE(r.isRotation);
  }
  // In general |(1 - t) a + t b| with a.b >= 0, and 1 at the ends.
  ref::Rng rng(7);
  for (int n = 0; n < 500; ++n) {
    const Quat a = ref::round(rng.unitQuat()), c = ref::round(rng.unitQuat());
    const double t = rng.uniform(0, 1), d = std::fabs(glm::dot(a, c));
    const auto r = rotlab::interpolate(Method::QuatLerp, a, c, t, seq);
    EXPECT_NEAR(r.norm, std::sqrt((1 - t) * (1 - t) + t * t + 2 * t * (1 - t) * d), 1e-15);
    EXPECT_NEAR(rotlab::interpolate(Method::QuatLerp, a, c, 0, seq).norm, 1, acc::kUnitTarget);
  }
}

TEST(Interpolate, EulerLerpInterpolatesTheAnglesOfTheGivenSequence) {
  for (const char* name : {"XYZ", "zyx", "ZXZ"}) {
    const auto seq = *rotlab::parseEulerSeq(name);
    const Vec3 e0(0.1, 0.2, 0.3), e1(0.5, 0.9, -0.4);
    const Quat q0 = rotlab::quatFromEuler(seq, e0), q1 = rotlab::quatFromEuler(seq, e1);
    const auto r = rotlab::interpolate(Method::EulerLerp, q0, q1, 0.25, seq);
    EXPECT_LE(maxDiff(r.matrix, rotlab::matrixFromEuler(seq, 0.75 * e0 + 0.25 * e1)), 1e-15) << name;
  }
}

TEST(Interpolate, RotvecLerpInterpolatesTheRotationVectors) {
  const Quat q0(0.3, 0.1, -0.5, 0.8), q1(0.2, 0.7, 0.1, -0.4);
  const Vec3 v0 = rotlab::rotvecFromQuat(q0), v1 = rotlab::rotvecFromQuat(q1);
  const auto r = rotlab::interpolate(Method::RotvecLerp, q0, q1, 0.6, *rotlab::parseEulerSeq("XYZ"));
  EXPECT_LE(maxDiff(r.matrix, rotlab::matrixFromRotvec(0.4 * v0 + 0.6 * v1)), 1e-15);
}

TEST(Interpolate, RotvecOffsetIsSlerp) {
  // R0 exp(t log(R0^T R1)) is the geodesic: the same rotations as slerp.
  const auto seq = *rotlab::parseEulerSeq("XYZ");
  for (const auto& p : acc::quatPairs(Regime::Random, 8)) {
    const auto r = rotlab::interpolate(Method::RotvecOffset, p.q0, p.q1, p.t, seq);
    EXPECT_LE(maxDiff(r.matrix, rotlab::matrixFromQuat(rotlab::slerp(p.q0, p.q1, p.t))), 4e-15);
  }
}

TEST(Interpolate, NlerpAndSlerpAreTheMatricesOfTheQuaternionFunctions) {
  const auto seq = *rotlab::parseEulerSeq("XYZ");
  for (const auto& p : acc::quatPairs(Regime::Random, 9)) {
    EXPECT_LE(maxDiff(rotlab::interpolate(Method::Slerp, p.q0, p.q1, p.t, seq).matrix,
                      rotlab::matrixFromQuat(rotlab::slerp(p.q0, p.q1, p.t))),
              1e-15);
    EXPECT_LE(maxDiff(rotlab::interpolate(Method::Nlerp, p.q0, p.q1, p.t, seq).matrix,
                      rotlab::matrixFromQuat(rotlab::nlerp(p.q0, p.q1, p.t))),
              1e-15);
  }
}

}  // namespace
