// The whole paths of rotation-vector interpolation (rotlab/rotvec_paths.hpp):
// what each way turns in total, how fast, and where it takes the probe.
#include <gtest/gtest.h>

#include <cmath>

#include "expect.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/lecture.hpp"
#include "rotlab/quaternion.hpp"
#include "rotlab/rotvec_paths.hpp"
#include "rotlab/vector.hpp"

namespace {

using rotlab::kPi;
using rotlab::Vec3;

constexpr double kDeg = kPi / 180;

double angleOf(const rotlab::Quat& a, const rotlab::Quat& b) {
  return rotlab::axisAngleFromQuat(rotlab::multiply(b, rotlab::conjugate(a))).angle;
}

// The lecture's example: (0, 0, 170 deg) to (0, 0, -170 deg) are 20 degrees
// apart across 180; the straight line between the vectors passes through 0
// and turns 340 degrees, fastest at the middle, where the vector is short.
TEST(RotvecPaths, ComponentWiseTakesTheLongWayAcrossAHalfTurn) {
  const auto p = rotlab::rotvecPaths(Vec3(0, 0, 170 * kDeg), Vec3(0, 0, -170 * kDeg), 129);
  EXPECT_NEAR(p.componentWise.turned, 340 * kDeg, 1e-12);
  EXPECT_NEAR(p.offset.turned, 20 * kDeg, 1e-12);
  // About one axis both paths are linear in the angle: constant speed.
  EXPECT_NEAR(p.componentWise.speedMin, 340 * kDeg, 1e-9);
  EXPECT_NEAR(p.componentWise.speedMax, 340 * kDeg, 1e-9);
  EXPECT_NEAR(p.offset.speedMin, 20 * kDeg, 1e-9);
  EXPECT_NEAR(p.offset.speedMax, 20 * kDeg, 1e-9);
}

// Off one axis the component-wise path changes speed while the offset path
// keeps it; each speed times the t span is the step, and the steps add up
// to the total.
TEST(RotvecPaths, OffsetKeepsItsSpeedWhereComponentWiseDoesNot) {
  const Vec3 r0(2.5, 0.3, 0), r1(-0.4, 0.2, 2.6);
  const int n = 65;
  const auto p = rotlab::rotvecPaths(r0, r1, n);
  const auto q0 = rotlab::quatFromRotvec(r0), q1 = rotlab::quatFromRotvec(r1);
  EXPECT_NEAR(p.offset.turned, angleOf(q0, q1), 1e-13);
  EXPECT_NEAR(p.offset.speedMin, p.offset.speedMax, 1e-12);
  EXPECT_GT(p.componentWise.speedMax - p.componentWise.speedMin, 0.01);  // 0.058 rad per unit t
  EXPECT_GE(p.componentWise.turned, p.offset.turned - 1e-12);
  // turned is the mean speed over t in [0, 1].
  EXPECT_LE(p.componentWise.speedMin, p.componentWise.turned);
  EXPECT_GE(p.componentWise.speedMax, p.componentWise.turned);
}

// The probe is a unit vector perpendicular to the axis of R1 R0^T, and the
// points are R_t p of rotvecLerp's rotations, from R0 p to R1 p.
TEST(RotvecPaths, PointsAreTheProbeCarriedAlongEachPath) {
  const Vec3 r0(0.2, -1.1, 0.4), r1(1.5, 0.9, -0.7);
  const int n = 11;
  const auto p = rotlab::rotvecPaths(r0, r1, n);
  const auto q0 = rotlab::quatFromRotvec(r0), q1 = rotlab::quatFromRotvec(r1);
  const Vec3 axis = rotlab::axisAngleFromQuat(rotlab::multiply(q1, rotlab::conjugate(q0))).axis;
  EXPECT_NEAR(rotlab::norm(p.probe), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(p.probe, axis), 0.0, 1e-15);
  ASSERT_EQ(p.componentWise.points.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(p.offset.points.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto s = rotlab::rotvecLerp(r0, r1, i / double(n - 1));
    EXPECT_EQ(p.componentWise.points[i], rotlab::rotateVector(rotlab::quatFromRotvec(s.componentWise), p.probe));
    EXPECT_EQ(p.offset.points[i], rotlab::rotateVector(rotlab::quatFromRotvec(s.offset), p.probe));
  }
  EXPECT_LE(expect::maxDiff(p.offset.points.back(), rotlab::rotateVector(q1, p.probe)), 1e-15);
}

// e_x along the axis of R1 R0^T has no perpendicular part: e_y's is used.
TEST(RotvecPaths, ProbeAvoidsAnAxisAlongX) {
  const auto p = rotlab::rotvecPaths(Vec3(0, 0, 0), Vec3(1, 0, 0), 3);
  EXPECT_NEAR(p.probe.x, 0.0, 1e-16);
  EXPECT_NEAR(rotlab::norm(p.probe), 1.0, 1e-15);
  EXPECT_NEAR(p.offset.turned, 1.0, 1e-15);
}

// apart: the angle between the two ways' rotations at t, 0 at both ends.
TEST(RotvecLerp, ApartIsTheAngleBetweenTheTwoRotations) {
  const Vec3 r0(0, 0, 170 * kDeg), r1(0, 0, -170 * kDeg);
  EXPECT_NEAR(rotlab::rotvecLerp(r0, r1, 0).apart, 0.0, 1e-15);
  EXPECT_NEAR(rotlab::rotvecLerp(r0, r1, 1).apart, 0.0, 1e-15);
  // At t = 0.5 component-wise is the identity, the offset 180 degrees.
  EXPECT_NEAR(rotlab::rotvecLerp(r0, r1, 0.5).apart, kPi, 1e-12);
}

}  // namespace
