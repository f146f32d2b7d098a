// rotlab/analysis.hpp: every representation of one typed rotation, and the
// warnings a student reads.
#include "rotlab/analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "expect.hpp"
#include "message.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/quaternion.hpp"

namespace {

using expect::maxDiff;
using expect::rows;
using ref::Q;
using rotlab::Analysis;
using rotlab::EulerSeq;
using rotlab::Mat3;
using rotlab::Quat;
using rotlab::RotationInput;
using rotlab::Vec3;

constexpr double kPi = rotlab::kPi;
constexpr double kDeg = kPi / 180;
using Kind = RotationInput::Kind;

EulerSeq seqOf(const char* s) { return *rotlab::parseEulerSeq(s); }

RotationInput matrixInput(const Mat3& m) {
  RotationInput in{Kind::Matrix};
  in.matrix = m;
  return in;
}
RotationInput quatInput(const Quat& q) {
  RotationInput in{Kind::Quat};
  in.quat = q;
  return in;
}
RotationInput eulerInput(const char* seq, const Vec3& angles) {
  RotationInput in{Kind::Euler};
  in.seq = seqOf(seq);
  in.vec = angles;
  return in;
}
RotationInput axisAngleInput(const Vec3& axis, double angle) {
  RotationInput in{Kind::AxisAngle};
  in.vec = axis;
  in.angle = angle;
  return in;
}
RotationInput rotvecInput(const Vec3& v) {
  RotationInput in{Kind::Rotvec};
  in.vec = v;
  return in;
}

std::vector<std::string> codes(const Analysis& a) {
  std::vector<std::string> c;
  for (const auto& w : a.warnings) c.emplace_back(rotlab::codeName(w.code));
  return c;
}
bool has(const Analysis& a, const std::string& code) {
  const auto c = codes(a);
  return std::find(c.begin(), c.end(), code) != c.end();
}
std::string list(const Analysis& a) {
  std::string s;
  for (const auto& c : codes(a)) s += c + " ";
  return "[" + s + "]";
}

// A warning carries what its sentence quotes (wire/codes/analysis.cjs): its
// params in number, none of them NaN (the sentences would write a NaN as "a
// value too large to show"), and every one finite but the two that may be
// beyond the double range: NOT_ORTHOGONAL's ||m^T m - I|| and REFLECTION's
// determinant, of matrices with huge entries.
int paramCount(rotlab::Code c) {
  using rotlab::Code;
  switch (c) {
    case Code::GIMBAL_LOCK:
      return 11;  // seq, distance, tolerance, second, angles (3), other (3), sum, exact
    case Code::NEAR_GIMBAL_LOCK:
      return 5;
    case Code::AXIS_UNDEFINED:
    case Code::AXIS_SIGN_AMBIGUOUS:
    case Code::NOT_ORTHOGONAL:
    case Code::NOT_UNIT:
      return 2;
    case Code::ROUNDED_ROTATION:
      return 3;
    case Code::REFLECTION:
      return 1;
    default:
      return -1;  // not a warning of analyze
  }
}
void expectWellFormed(const rotlab::Message& w) {
  EXPECT_EQ(w.count(), paramCount(w.code)) << w;
  EXPECT_TRUE(w.texts().empty()) << w;
  for (int i = 0; i < w.count(); ++i) {
    EXPECT_FALSE(std::isnan(w.number(i))) << w;
    const bool mayOverflow = (w.code == rotlab::Code::NOT_ORTHOGONAL && i == 0) || w.code == rotlab::Code::REFLECTION;
    if (!mayOverflow) EXPECT_TRUE(std::isfinite(w.number(i))) << i << ": " << w;
  }
}

// Every representation in the analysis is the same rotation, r, to 1e-15.
void expectConsistent(const Analysis& a, const ref::M3& r, const std::string& what) {
  EXPECT_LE(maxDiff(a.matrix, r), 1e-15) << what;
  EXPECT_GE(a.quat.w, 0) << what;
  EXPECT_LE(maxDiff(rotlab::matrixFromQuat(a.quat), r), 1e-15) << what;
  const Q e[3] = {a.euler.angles.x, a.euler.angles.y, a.euler.angles.z};
  const double lockSlack = a.euler.gimbalLock ? 2 * rotlab::distanceFromGimbalLock(a.seq, a.euler.angles.y) : 0;
  EXPECT_LE(maxDiff(ref::round(ref::matrixFromEuler(ref::seq(a.seq.name()), e)), r), 1e-15 + lockSlack) << what;
  EXPECT_LE(maxDiff(rotlab::matrixFromAxisAngle(a.axisAngle.axis, a.axisAngle.angle), r), 1e-15) << what;
  EXPECT_LE(maxDiff(a.rotvec, a.axisAngle.angle * a.axisAngle.axis), 1e-15) << what;
  for (const auto& w : a.warnings) expectWellFormed(w);
}

// ---- every form of one rotation -----------------------------------------------------

TEST(Analyze, EveryInputFormGivesTheSameRotationInEveryRepresentation) {
  ref::Rng rng(1);
  for (int n = 0; n < 300; ++n) {
    const ref::Qt q = rng.unitQuat();
    const ref::M3 r = ref::matrixFromQuat(q);
    const Quat dq = ref::round(q);
    const EulerSeq report = seqOf(ref::kSequences[n % 24]);
    const ref::AxisAngle aa = ref::axisAngleFromQuat(q);
    const Vec3 axis = ref::round(aa.axis);
    const double angle = double(aa.angle);
    const ref::Euler e = ref::eulerFromMatrix(r, ref::seq("zxz"));
    for (const RotationInput& in :
         {matrixInput(ref::round(r)), quatInput(dq), quatInput(-3.0 * dq), axisAngleInput(2.0 * axis, angle),
          axisAngleInput(-axis, -angle), rotvecInput(angle * axis),
          eulerInput("zxz", Vec3(double(e.angles[0]), double(e.angles[1]), double(e.angles[2])))}) {
      const Analysis a = rotlab::analyze(in, report);
      EXPECT_EQ(a.seq.name(), report.name());
      expectConsistent(a, r, "input kind " + std::to_string(int(in.kind)) + " report " + report.name());
    }
  }
}

TEST(Analyze, LectureExampleIntrinsicZYX) {
  // Intrinsic ZYX [72, 45, 60] degrees is 81.11 degrees about (0.275, 0.830, 0.485).
  const Analysis a = rotlab::analyze(eulerInput("ZYX", Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg)), seqOf("ZYX"));
  EXPECT_NEAR(a.axisAngle.angle / kDeg, 81.11, 0.005);
  EXPECT_LE(maxDiff(a.axisAngle.axis, Vec3(0.275, 0.830, 0.485)), 0.0005);
  EXPECT_LE(maxDiff(a.euler.angles, Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg)), 1e-15);
  EXPECT_TRUE(a.warnings.empty()) << list(a);
}

TEST(Analyze, ReportsTheRequestedSequence) {
  const Vec3 angles(0.3, 1.1, -0.4);
  const Analysis a = rotlab::analyze(eulerInput("XYZ", angles), seqOf("zyz"));
  EXPECT_EQ(a.seq.name(), "zyz");
  EXPECT_LE(maxDiff(a.euler.angles,
                    rotlab::eulerFromMatrix(rotlab::matrixFromEuler(seqOf("XYZ"), angles), seqOf("zyz")).angles),
            1e-15);
  const Analysis b = rotlab::analyze(eulerInput("XYZ", angles), seqOf("XYZ"));
  EXPECT_LE(maxDiff(b.euler.angles, angles), 1e-15);
}

// ---- a matrix that is not a rotation ----------------------------------------------------

TEST(Analyze, ANonRotationMatrixIsAnalysedAsItsNearestRotation) {
  for (const Mat3& m :
       {rows({{1, 0, 0}, {0, 1, 0}, {0, 0, 1.1}}), rows({{1, 0.2, 0}, {0, 1, 0}, {0, 0, 1}}),
        rows({{2, 0, 0}, {0, 0, -3}, {0, 1, 0}}), rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}),
        rows({{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}), rows({{0.5, 0.1, -0.3}, {0.2, 0.9, 0.1}, {0.4, -0.2, -0.8}}),
        1e200 * rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}), Mat3(0.0), Mat3(-1.0)}) {
    const Analysis a = rotlab::analyze(matrixInput(m), seqOf("XYZ"));
    const Mat3 n = rotlab::nearestRotation(m);
    EXPECT_EQ(a.matrix, n) << acc::fmt(m);
    expectConsistent(a, ref::quad(n), acc::fmt(m));
    const auto c = rotlab::checkMatrix(m);
    EXPECT_EQ(has(a, "NOT_ORTHOGONAL"), c.orthogonalityError > 1e-6) << acc::fmt(m) << list(a);
    EXPECT_EQ(has(a, "REFLECTION"), c.determinant < 0) << acc::fmt(m) << list(a);
  }
}

TEST(Analyze, ARotationMatrixIsKeptAsGiven) {
  ref::Rng rng(2);
  for (int n = 0; n < 100; ++n) {
    Mat3 m = ref::round(ref::matrixFromQuat(rng.unitQuat()));
    rotlab::at(m, 0, 1) += 1e-8;  // still within 1e-6 of orthogonal
    const Analysis a = rotlab::analyze(matrixInput(m), seqOf("XYZ"));
    EXPECT_EQ(a.matrix, m);
    EXPECT_FALSE(has(a, "NOT_ORTHOGONAL")) << list(a);
    EXPECT_FALSE(has(a, "REFLECTION")) << list(a);
  }
}

TEST(Analyze, WarnsAboutAReflectionThatIsOrthogonal) {
  const Analysis a = rotlab::analyze(matrixInput(rows({{1, 0, 0}, {0, -1, 0}, {0, 0, 1}})), seqOf("XYZ"));
  EXPECT_TRUE(has(a, "REFLECTION")) << list(a);
  EXPECT_NEAR(expect::determinant(a.matrix), 1, 2e-15);
}

// ---- gimbal lock --------------------------------------------------------------------------

TEST(Analyze, WarnsOfGimbalLockForXYZWithSecondAngle90Degrees) {
  const Analysis a = rotlab::analyze(eulerInput("XYZ", Vec3(0, 90 * kDeg, 0)), seqOf("XYZ"));
  EXPECT_TRUE(a.euler.gimbalLock);
  EXPECT_TRUE(has(a, "GIMBAL_LOCK")) << list(a);
  EXPECT_FALSE(has(a, "NEAR_GIMBAL_LOCK")) << list(a);
  EXPECT_EQ(a.euler.angles.z, 0);
}

TEST(Analyze, GimbalLockFollowsTheReportedSequence) {
  // The identity is locked for proper sequences (second angle 0), not for
  // Tait-Bryan ones.
  for (const char* s : ref::kSequences) {
    const Analysis a = rotlab::analyze(quatInput(Quat(1, 0, 0, 0)), seqOf(s));
    EXPECT_EQ(has(a, "GIMBAL_LOCK"), s[0] == s[2]) << s << list(a);
    // 1e-8 and 5e-8 from lock: locked (within 1e-7).
    const Q b = s[0] == s[2] ? Q(kPi) - 5e-8Q : ref::kPi / 2 - 1e-8Q;
    const Q angles[3] = {0.3, b, -0.2};
    const Analysis c = rotlab::analyze(quatInput(ref::round(ref::quatFromEuler(ref::seq(s), angles))), seqOf(s));
    EXPECT_TRUE(has(c, "GIMBAL_LOCK")) << s << list(c);
    EXPECT_FALSE(has(c, "NEAR_GIMBAL_LOCK")) << s << list(c);
  }
}

TEST(Analyze, WarnsNearGimbalLockWithinTwoDegrees) {
  for (const char* s : ref::kSequences) {
    const bool proper = s[0] == s[2];
    for (double d : {1e-6, 0.5 * kDeg, 1.99 * kDeg, 2.01 * kDeg, 5 * kDeg}) {
      const double b = proper ? (d < kDeg ? d : kPi - d) : (d < kDeg ? -kPi / 2 + d : kPi / 2 - d);
      const Analysis a = rotlab::analyze(eulerInput(s, Vec3(0.4, b, 0.7)), seqOf(s));
      EXPECT_FALSE(has(a, "GIMBAL_LOCK")) << s << " " << d << list(a);
      EXPECT_EQ(has(a, "NEAR_GIMBAL_LOCK"), d < 2 * kDeg) << s << " " << d << list(a);
    }
  }
}

// ---- axis warnings --------------------------------------------------------------------------

TEST(Analyze, WarnsThatTheAxisIsUndefinedForTinyAngles) {
  for (double t : {0.0, 1e-12, 1e-8, 0.9e-7, 1.1e-7, 1e-6}) {
    const Analysis a = rotlab::analyze(axisAngleInput(Vec3(0, 1, 1), t), seqOf("XYZ"));
    EXPECT_EQ(has(a, "AXIS_UNDEFINED"), t <= 1e-7) << t << list(a);
    EXPECT_FALSE(has(a, "AXIS_SIGN_AMBIGUOUS")) << t << list(a);
  }
  EXPECT_TRUE(has(rotlab::analyze(matrixInput(Mat3(1.0)), seqOf("XYZ")), "AXIS_UNDEFINED"));
  EXPECT_TRUE(has(rotlab::analyze(rotvecInput(Vec3(0.0)), seqOf("XYZ")), "AXIS_UNDEFINED"));
}

TEST(Analyze, WarnsThatTheAxisSignIsFreeForHalfTurns) {
  for (double d : {0.0, 1e-12, 1e-8, 0.9e-7, 1.1e-7, 1e-6}) {
    const Analysis a = rotlab::analyze(axisAngleInput(Vec3(1, 2, 2), kPi - d), seqOf("XYZ"));
    EXPECT_EQ(has(a, "AXIS_SIGN_AMBIGUOUS"), d <= 1e-7) << d << list(a);
    EXPECT_FALSE(has(a, "AXIS_UNDEFINED")) << d << list(a);
  }
  EXPECT_TRUE(has(rotlab::analyze(quatInput(Quat(0, 0, 0, 1)), seqOf("XYZ")), "AXIS_SIGN_AMBIGUOUS"));
  EXPECT_TRUE(has(rotlab::analyze(matrixInput(rows({{1, 0, 0}, {0, -1, 0}, {0, 0, -1}})), seqOf("XYZ")),
                  "AXIS_SIGN_AMBIGUOUS"));
}

// ---- quaternion length ------------------------------------------------------------------------

TEST(Analyze, WarnsAboutAQuaternionThatIsNotUnitAndNormalisesIt) {
  for (double s : {2.0, 0.5, 1 + 2e-9, 1 - 2e-9, 1 + 0.5e-9, 1.0}) {
    const Quat q = s * Quat(0.5, 0.5, -0.5, 0.5);
    const Analysis a = rotlab::analyze(quatInput(q), seqOf("XYZ"));
    EXPECT_EQ(has(a, "NOT_UNIT"), std::fabs(s - 1) > 1e-9) << s << list(a);
    EXPECT_LE(maxDiff(a.quat, Quat(0.5, 0.5, -0.5, 0.5)), acc::kUnitTarget) << s;
  }
  // Only quaternion input is about length.
  EXPECT_FALSE(has(rotlab::analyze(axisAngleInput(Vec3(0, 0, 5), 1), seqOf("XYZ")), "NOT_UNIT"));
}

TEST(Analyze, WarningsOfHugeMatricesCarryNumbersNotNaN) {
  // Entries at the ends of the double range make ||m^T m - I|| overflow: the
  // warning carries it as +Infinity (which the sentence writes in words),
  // never as NaN, with the tolerance it exceeds.
  const Mat3 huge = 1e300 * rows({{1, 2, 0}, {0, 1, 3}, {1, 0, 1}});
  const Analysis a = rotlab::analyze(matrixInput(huge), seqOf("XYZ"));
  EXPECT_TRUE(has(a, "NOT_ORTHOGONAL")) << list(a);
  for (const auto& w : a.warnings) {
    expectWellFormed(w);
    if (w.code == rotlab::Code::NOT_ORTHOGONAL) {
      EXPECT_EQ(w.number(0), rotlab::checkMatrix(huge).orthogonalityError) << w;
      EXPECT_GT(w.number(0), w.number(1)) << w;
      EXPECT_EQ(w.number(1), 1e-6) << w;
    }
  }
  // A huge reflection: the determinant beyond range is -Infinity, not NaN.
  const Mat3 mirror = 1e300 * rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}});
  const Analysis b = rotlab::analyze(matrixInput(mirror), seqOf("XYZ"));
  ASSERT_TRUE(has(b, "REFLECTION")) << list(b);
  for (const auto& w : b.warnings) {
    expectWellFormed(w);
    if (w.code == rotlab::Code::REFLECTION) EXPECT_EQ(w.number(0), -INFINITY) << w;
  }
  EXPECT_LE(expect::orthogonalityError(a.matrix), 2e-15);
}

}  // namespace
