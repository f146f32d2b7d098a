// rotlab/axis_angle.hpp: axis-angle and rotation vectors, their ranges, the
// singular cases (angle 0, angle pi), and accuracy against the quad reference.
#include "rotlab/axis_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "expect.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/lie.hpp"
#include "rotlab/quaternion.hpp"
#include "rotlab/vector.hpp"

namespace {

using acc::Regime;
using expect::maxDiff;
using expect::rows;
using expect::sameBits;
using rotlab::Mat3;
using rotlab::Quat;
using rotlab::Vec3;

constexpr double kPi = rotlab::kPi;
constexpr double kDeg = kPi / 180;

// ---- ranges and conventions --------------------------------------------------------

TEST(AxisAngle, ResultsHaveAUnitAxisAndAnAngleInZeroToPi) {
  std::vector<Quat> in;
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Quat& q : acc::quats(r, 1)) in.push_back(q), in.push_back(-q);
  for (const Quat& q : in) {
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(q);
    EXPECT_GE(a.angle, 0) << acc::fmt(q);
    EXPECT_LE(a.angle, kPi) << acc::fmt(q);
    EXPECT_NEAR(rotlab::norm(a.axis), 1, acc::kUnitTarget) << acc::fmt(q);
    const rotlab::AxisAngle b = rotlab::axisAngleFromMatrix(rotlab::matrixFromQuat(q));
    EXPECT_GE(b.angle, 0) << acc::fmt(q);
    EXPECT_LE(b.angle, kPi) << acc::fmt(q);
    EXPECT_NEAR(rotlab::norm(b.axis), 1, acc::kUnitTarget) << acc::fmt(q);
  }
}

TEST(RotationVector, ResultsHaveLengthAtMostPi) {
  // As a caller measures it (the length of the returned doubles), also at
  // exact half turns, where the angle is exactly pi.
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Quat& q : acc::quats(r, 1))
      for (const Quat& p : {q, -q}) {
        const Vec3 v = rotlab::rotvecFromQuat(p);
        EXPECT_LE(rotlab::norm(v), kPi) << acc::fmt(p) << " gives " << acc::fmt(v);
        EXPECT_LE(rotlab::norm(rotlab::rotvecFromMatrix(rotlab::matrixFromQuat(p))), kPi) << acc::fmt(p);
      }
}

TEST(AxisAngle, IsRightHanded) {
  // A quarter turn about z takes x to y: row 1, column 0 of the row-major
  // matrix is 1, row 0, column 1 is -1.
  const Mat3 m = rotlab::matrixFromAxisAngle(Vec3(0, 0, 1), kPi / 2);
  EXPECT_LE(maxDiff(m, rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}})), acc::kUnitTarget);
  const double c = std::sqrt(0.5);
  EXPECT_LE(maxDiff(rotlab::quatFromAxisAngle(Vec3(0, 0, 1), kPi / 2), Quat(c, 0, 0, c)), acc::kUnitTarget);
  EXPECT_LE(maxDiff(rotlab::matrixFromRotvec(Vec3(0, 0, kPi / 2)), m), acc::kUnitTarget);
}

TEST(AxisAngle, AcceptsAnyAxisLengthAndAnyFiniteAngle) {
  ref::Rng rng(2);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 k = ref::round(rng.unitVector());
    const double t = rng.uniform(-kPi, kPi);
    const Quat q = rotlab::quatFromAxisAngle(k, t);
    EXPECT_GE(q.w, 0);
    for (double s : {1e-300, 0.01, 7.0, 1e300})
      EXPECT_LE(maxDiff(rotlab::quatFromAxisAngle(s * k, t), q), acc::kUnitTarget);
    // The same rotation: -t about -k, t + 4 pi about k, t + 2 pi (q -> -q).
    EXPECT_LE(maxDiff(rotlab::quatFromAxisAngle(-k, -t), q), acc::kUnitTarget);
    EXPECT_LE(maxDiff(rotlab::quatFromAxisAngle(k, t + 4 * kPi), q), 4e-15);
    EXPECT_LE(maxDiff(rotlab::quatFromAxisAngle(k, t + 2 * kPi), q), 4e-15);
    EXPECT_LE(maxDiff(rotlab::matrixFromAxisAngle(k, t + 2 * kPi), rotlab::matrixFromAxisAngle(k, t)), 4e-15);
  }
}

TEST(AxisAngle, QuaternionsFromConversionsHaveWNonNegative) {
  for (Regime r : {Regime::Random, Regime::NearSingular}) {
    for (const auto& c : acc::axisAngleArgs(r, 9)) {
      EXPECT_GE(rotlab::quatFromAxisAngle(c.axis, c.angle).w, 0) << acc::fmt(c.axis) << " " << c.angle;
      EXPECT_GE(rotlab::quatFromRotvec(c.angle * c.axis).w, 0) << acc::fmt(c.axis) << " " << c.angle;
    }
  }
}

TEST(AxisAngle, MatrixAndQuaternionFormsAgree) {
  for (const auto& c : acc::axisAngleArgs(Regime::Random, 3)) {
    EXPECT_LE(maxDiff(rotlab::matrixFromAxisAngle(c.axis, c.angle),
                      rotlab::matrixFromQuat(rotlab::quatFromAxisAngle(c.axis, c.angle))),
              1e-15);
  }
}

// ---- the singular cases ------------------------------------------------------------

TEST(AxisAngle, TheIdentityHasAngleZeroAndThePlaceholderAxisX) {
  for (const Quat& q : {Quat(1, 0, 0, 0), Quat(-1, 0, 0, 0), Quat(3, 0, 0, 0), Quat(1e-300, 0, 0, 0)}) {
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(q);
    EXPECT_EQ(a.angle, 0) << acc::fmt(q);
    EXPECT_EQ(a.axis, Vec3(1, 0, 0)) << acc::fmt(q);
    EXPECT_EQ(rotlab::rotvecFromQuat(q), Vec3(0.0)) << acc::fmt(q);
  }
  const rotlab::AxisAngle m = rotlab::axisAngleFromMatrix(Mat3(1.0));
  EXPECT_EQ(m.angle, 0);
  EXPECT_EQ(m.axis, Vec3(1, 0, 0));
  EXPECT_TRUE(sameBits(rotlab::quatFromRotvec(Vec3(0.0)), Quat(1, 0, 0, 0)));
  EXPECT_EQ(rotlab::matrixFromRotvec(Vec3(0.0)), Mat3(1.0));
}

TEST(AxisAngle, TinyAnglesKeepFullPrecision) {
  // 2 acos(w) would give 0 or 2.1e-8 here; atan2 of the sine and cosine parts
  // gives the angle to the last bit.
  for (double t : {1e-300, 1e-100, 1e-12, 1e-8}) {
    const Vec3 k(0.6, 0, -0.8);
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(rotlab::quatFromAxisAngle(k, t));
    EXPECT_NEAR(a.angle / t, 1, acc::kUnitTarget) << t;
    EXPECT_LE(maxDiff(a.axis, k), acc::kUnitTarget) << t;
    const Vec3 v = rotlab::rotvecFromQuat(rotlab::quatFromRotvec(t * k));
    EXPECT_LE(maxDiff(v / t, k), acc::kUnitTarget) << t;
  }
}

TEST(AxisAngle, HalfTurnsHaveAngleExactlyPiAndEitherAxisSign) {
  for (const Vec3& k : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.6, 0, -0.8), Vec3(0, -0.8, 0.6)}) {
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(Quat(0, k.x, k.y, k.z));
    EXPECT_EQ(a.angle, kPi);
    EXPECT_LE(std::fmin(maxDiff(a.axis, k), maxDiff(a.axis, -k)), acc::kUnitTarget);
    // Matrix 2 k k^T - I, written by hand: the axis from R - R^T would vanish.
    Mat3 m(0.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rotlab::at(m, i, j) = 2 * k[i] * k[j] - (i == j);
    const rotlab::AxisAngle b = rotlab::axisAngleFromMatrix(m);
    EXPECT_NEAR(b.angle, kPi, acc::kUnitTarget);
    EXPECT_LE(std::fmin(maxDiff(b.axis, k), maxDiff(b.axis, -k)), acc::kUnitTarget);
    EXPECT_NEAR(rotlab::norm(rotlab::rotvecFromMatrix(m)), kPi, acc::kUnitTarget);
  }
}

// ---- rotation vectors ----------------------------------------------------------------

// At an exact half turn the exact vector u pi measures longer than the double
// pi, so its rounded components often do too. The result must measure at most
// pi every way (sqrt of the dot product, hypot, JavaScript's Math.hypot; the
// last checked in Jest) and still be next to u pi: on these cases it was up
// to 2.9e-16 relative when every component was shortened alike; the nearest
// such vector is within 2.3e-16 (the grid of doubles is 4.4e-16 apart there).
TEST(RotationVector, AtExactHalfTurnsIsTheNearestOfLengthAtMostPi) {
  ref::Rng rng(41);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    const Vec3 k = ref::round(rng.unitVector());
    const Vec3 r = rotlab::rotvecFromQuat(Quat(0, k.x, k.y, k.z));
    EXPECT_LE(std::sqrt(glm::dot(r, r)), kPi) << acc::fmt(k);
    EXPECT_LE(std::hypot(r.x, std::hypot(r.y, r.z)), kPi) << acc::fmt(k);
    const ref::V3 exact = ref::scale(ref::normalize(ref::quad(k)), ref::kPi);
    const ref::V3 minus = ref::scale(exact, -1);
    const ref::V3 got = ref::quad(r);
    const ref::Q d = std::min(ref::norm(ref::add(got, minus)), ref::norm(ref::add(got, exact)));
    worst = std::fmax(worst, double(d / ref::kPi));
  }
  EXPECT_LE(worst, 2.4e-16);
}

TEST(RotationVector, IsTheAxisTimesTheAngle) {
  for (const Quat& q : acc::quats(Regime::Random, 4)) {
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(q);
    EXPECT_LE(maxDiff(rotlab::rotvecFromQuat(q), a.angle * a.axis), 1e-15);
  }
}

TEST(RotationVector, ExpAndLogInvertEachOther) {
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Vec3& v : acc::rotvecs(r, 5)) {
      const Vec3 back = rotlab::rotvecFromQuat(rotlab::quatFromRotvec(v));
      if (rotlab::norm(v) > kPi - 1e-7) continue;  // the sign is free at pi
      EXPECT_LE(maxDiff(back, v), 2e-15) << acc::fmt(v);
      EXPECT_LE(maxDiff(rotlab::rotvecFromMatrix(rotlab::matrixFromRotvec(v)), v), 4e-15) << acc::fmt(v);
    }
}

TEST(RotationVector, ALongArgumentIsTheSameRotationAsItsShortEquivalent) {
  // |v| > pi is allowed; the result has length in [0, pi]: v (1 - 2 pi / |v|).
  ref::Rng rng(6);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 k = ref::round(rng.unitVector());
    const double t = rng.uniform(kPi + 0.01, 2 * kPi - 0.01);
    const Vec3 v = rotlab::rotvecFromQuat(rotlab::quatFromRotvec(t * k));
    EXPECT_LE(maxDiff(v, (t - 2 * kPi) * k), 4e-15) << t;
    EXPECT_LE(rotlab::norm(v), kPi);
  }
}

// ---- the lecture's example -------------------------------------------------------------

TEST(AxisAngle, LectureExampleIntrinsicZYX) {
  // Intrinsic ZYX [72, 45, 60] degrees is 81.11 degrees about
  // (0.275, 0.830, 0.485).
  const Quat q = rotlab::quatFromEuler(*rotlab::parseEulerSeq("ZYX"), Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg));
  const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(q);
  EXPECT_NEAR(a.angle / kDeg, 81.11, 0.005);
  EXPECT_LE(maxDiff(a.axis, Vec3(0.275, 0.830, 0.485)), 0.0005);
}

// ---- accuracy against the quad reference ----------------------------------------------

TEST(QuatFromAxisAngle, AccurateOnRandomArguments) { expect::accurate("quatFromAxisAngle", Regime::Random); }
TEST(QuatFromAxisAngle, AccurateNextToZeroAndHalfTurns) { expect::accurate("quatFromAxisAngle", Regime::NearSingular); }
TEST(MatrixFromAxisAngle, AccurateOnRandomArguments) { expect::accurate("matrixFromAxisAngle", Regime::Random); }
TEST(MatrixFromAxisAngle, AccurateNextToZeroAndHalfTurns) {
  expect::accurate("matrixFromAxisAngle", Regime::NearSingular);
}
TEST(AxisAngleFromQuat, AccurateOnRandomRotations) { expect::accurate("axisAngleFromQuat", Regime::Random); }
TEST(AxisAngleFromQuat, AccurateNextToZeroAndHalfTurns) { expect::accurate("axisAngleFromQuat", Regime::NearSingular); }
TEST(AxisAngleFromMatrix, AccurateOnRandomRotations) { expect::accurate("axisAngleFromMatrix", Regime::Random); }
TEST(AxisAngleFromMatrix, AccurateNextToZeroAndHalfTurns) {
  expect::accurate("axisAngleFromMatrix", Regime::NearSingular);
}
TEST(QuatFromRotvec, AccurateOnRandomRotations) { expect::accurate("quatFromRotvec", Regime::Random); }
TEST(QuatFromRotvec, AccurateNextToZeroAndHalfTurns) { expect::accurate("quatFromRotvec", Regime::NearSingular); }
TEST(MatrixFromRotvec, AccurateOnRandomRotations) { expect::accurate("matrixFromRotvec", Regime::Random); }
TEST(MatrixFromRotvec, AccurateNextToZeroAndHalfTurns) { expect::accurate("matrixFromRotvec", Regime::NearSingular); }
TEST(RotvecFromQuat, AccurateOnRandomRotations) { expect::accurate("rotvecFromQuat", Regime::Random); }
TEST(RotvecFromQuat, AccurateNextToZeroAndHalfTurns) { expect::accurate("rotvecFromQuat", Regime::NearSingular); }
TEST(RotvecFromMatrix, AccurateOnRandomRotations) { expect::accurate("rotvecFromMatrix", Regime::Random); }
TEST(RotvecFromMatrix, AccurateNextToZeroAndHalfTurns) { expect::accurate("rotvecFromMatrix", Regime::NearSingular); }

}  // namespace

namespace {

// The axis-angle's half angle by Ziv's method (lie.hpp, HalfAngle::Rounded)
// against the double-double polar form it rounds: the same axis and angle,
// bit for bit, on random rotations of every scale; at, next to and far next
// to the identity (the series there, the fast atan2 beyond); next to and at
// half turns; with vector parts far smaller than w; and from matrices (their
// quaternion in double-double).
TEST(AxisAngle, ZivsRoundingIsTheDoubleDoublePolarFormsBitForBit) {
  auto fromPolar = [](const rotlab::QuatPolar& p) {
    return rotlab::AxisAngle{Vec3(p.axis[0].hi, p.axis[1].hi, p.axis[2].hi), std::fmin(2 * p.half.hi, kPi)};
  };
  auto same = [](const rotlab::AxisAngle& a, const rotlab::AxisAngle& b) {
    const double x[4] = {a.axis.x, a.axis.y, a.axis.z, a.angle}, y[4] = {b.axis.x, b.axis.y, b.axis.z, b.angle};
    return std::memcmp(x, y, sizeof x) == 0;
  };
  std::vector<Quat> qs;
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Quat& q : acc::quats(r, 51)) qs.push_back(q);
  ref::Rng rng(52);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    for (double t : {1e-300, 1e-20, 1e-9, 0.003, 0.0039, 0.004, 0.0041, 0.5})  // the series ends at |v| / w = 2^-8
      qs.push_back(Quat(n % 2 ? 1.0 : -1.0, t * v.x, t * v.y, t * v.z));
    for (double s : {0x1p-1000, 0x1p-600, 0x1p600, 0x1p1000}) qs.push_back(s * Quat(rng.uniform(-1, 1), v.x, v.y, v.z));
  }
  for (const Quat& q : qs) {
    const Quat c = rotlab::canonical(q);
    if (c.x == 0 && c.y == 0 && c.z == 0) continue;
    const rotlab::AxisAngle z = rotlab::axisAngleFromQuat(q), slow = fromPolar(rotlab::polar(c));
    EXPECT_TRUE(same(z, slow)) << acc::fmt(q) << ": " << acc::fmt(z.axis) << " " << z.angle << " vs "
                               << acc::fmt(slow.axis) << " " << slow.angle;
  }
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Mat3& m : acc::matrices(r, 53)) {
      rotlab::dd::DD q[4];
      rotlab::quatOfMatrixDD(m, q);
      if (q[1].hi == 0 && q[2].hi == 0 && q[3].hi == 0) continue;
      const rotlab::AxisAngle z = rotlab::axisAngleFromMatrix(m), slow = fromPolar(rotlab::polar(q));
      EXPECT_TRUE(same(z, slow)) << acc::fmt(m) << ": " << acc::fmt(z.axis) << " " << z.angle << " vs "
                                 << acc::fmt(slow.axis) << " " << slow.angle;
    }
}

// The polar form at extreme scales (review findings): a subnormal w with a
// smaller vector part, a huge w with a far smaller one. The angle is
// 2 atan(|v| / w), scale-invariant.
TEST(AxisAngle, ExtremeScalesOfANonUnitQuaternion) {
  struct Case {
    Quat q;
    ref::Q angle;
  };
  const Case cases[] = {{Quat(1e-309, 1e-312, 0, 0), 2 * atanq(ref::Q(1e-312) / ref::Q(1e-309))},
                        {Quat(1.5e308, 1e300, 0, 0), 2 * atanq(ref::Q(1e300) / ref::Q(1.5e308))},
                        {Quat(1e10, 0, 1e-310, 0), 2 * atanq(ref::Q(1e-310) / ref::Q(1e10))}};
  for (const Case& c : cases) {
    const rotlab::AxisAngle a = rotlab::axisAngleFromQuat(c.q);
    EXPECT_LE(double(fabsq(ref::Q(a.angle) - c.angle)), 0.5 * std::fabs(a.angle) * 0x1p-52 + 0x1p-1074)
        << acc::fmt(c.q);
    EXPECT_EQ(std::fabs(a.axis.x) + std::fabs(a.axis.y) + std::fabs(a.axis.z), 1) << acc::fmt(c.q);
    const Vec3 r = rotlab::rotvecFromQuat(c.q);
    EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z)) << acc::fmt(c.q);
    EXPECT_LE(double(fabsq(ref::Q(rotlab::norm(r)) - c.angle)), std::fabs(a.angle) * 0x1p-52 + 0x1p-1074)
        << acc::fmt(c.q);
  }
}

}  // namespace
