// rotlab/euler.hpp: the 24 sequence strings, their meaning, the ranges of
// returned angles, gimbal lock, and accuracy against the quad reference.
#include "rotlab/euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "expect.hpp"
#include "rotlab/quaternion.hpp"

namespace {

using acc::Regime;
using expect::maxDiff;
using expect::rows;
using ref::Q;
using rotlab::EulerSeq;
using rotlab::Mat3;
using rotlab::Quat;
using rotlab::Vec3;

constexpr double kPi = rotlab::kPi;
constexpr double kDeg = kPi / 180;

EulerSeq seqOf(const std::string& s) { return *rotlab::parseEulerSeq(s); }

// The textbook elementary rotations, written here rather than taken from
// the core, in double.
Mat3 rot(char axis, double t) {
  const double c = std::cos(t), s = std::sin(t);
  switch (std::toupper(axis)) {
    case 'X':
      return rows({{1, 0, 0}, {0, c, -s}, {0, s, c}});
    case 'Y':
      return rows({{c, 0, s}, {0, 1, 0}, {-s, 0, c}});
    default:
      return rows({{c, -s, 0}, {s, c, 0}, {0, 0, 1}});
  }
}

// The contract, literally: intrinsic "ABC" [a, b, c] = R_A(a) R_B(b) R_C(c);
// extrinsic "abc" [a, b, c] = R_C(c) R_B(b) R_A(a).
Mat3 contractMatrix(const std::string& s, const Vec3& a) {
  if (std::isupper(static_cast<unsigned char>(s[0]))) return rot(s[0], a.x) * rot(s[1], a.y) * rot(s[2], a.z);
  return rot(s[2], a.z) * rot(s[1], a.y) * rot(s[0], a.x);
}

// How far the angles are from reproducing a rotation, in quad.
double reproductionError(const std::string& s, const Vec3& angles, const ref::M3& rotation) {
  const Q a[3] = {angles.x, angles.y, angles.z};
  const ref::M3 m = ref::matrixFromEuler(ref::seq(s), a);
  Q e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = fmaxq(e, fabsq(m.a[i][j] - rotation.a[i][j]));
  return double(e);
}

double singularValueNear(const EulerSeq& s, double b) {
  if (!s.proper()) return b > 0 ? kPi / 2 : -kPi / 2;
  return b < kPi / 2 ? 0 : kPi;
}

bool inRange(const EulerSeq& s, const Vec3& a) {
  const bool outer = a.x > -kPi && a.x <= kPi && a.z > -kPi && a.z <= kPi;
  return outer && (s.proper() ? a.y >= 0 && a.y <= kPi : a.y >= -kPi / 2 && a.y <= kPi / 2);
}

// ---- the sequence strings -----------------------------------------------------------

TEST(EulerSequence, ExactlyThe24ContractStringsParse) {
  std::set<std::string> accepted;
  const std::string letters = "XYZxyz";
  for (char a : letters)
    for (char b : letters)
      for (char c : letters) {
        const std::string s{a, b, c};
        if (rotlab::parseEulerSeq(s)) accepted.insert(s);
      }
  EXPECT_EQ(accepted, std::set<std::string>(std::begin(ref::kSequences), std::end(ref::kSequences)));
}

TEST(EulerSequence, RejectsEverythingElse) {
  for (const char* s :
       {"", "X", "XY", "XYZX", "xYz", "Xyz", "XXY", "XYY", "xxy", "ABC", "xyz ", " xyz", "123", "XZZ", "yzz"})
    EXPECT_FALSE(rotlab::parseEulerSeq(s)) << "'" << s << "'";
}

TEST(EulerSequence, DistanceFromGimbalLockAndAxisLetters) {
  EXPECT_DOUBLE_EQ(rotlab::distanceFromGimbalLock(seqOf("XYZ"), kPi / 2 - 0.25), 0.25);
  EXPECT_DOUBLE_EQ(rotlab::distanceFromGimbalLock(seqOf("zyx"), -kPi / 2 + 0.25), 0.25);
  EXPECT_DOUBLE_EQ(rotlab::distanceFromGimbalLock(seqOf("ZXZ"), 0.25), 0.25);
  EXPECT_DOUBLE_EQ(rotlab::distanceFromGimbalLock(seqOf("yxy"), kPi - 0.25), 0.25);
  EXPECT_EQ(rotlab::axisLetter(seqOf("zyx"), 0), 'z');
  EXPECT_EQ(rotlab::axisLetter(seqOf("ZYX"), 2), 'X');
  EXPECT_EQ(rotlab::kGimbalLockTolerance, 1e-7);
}

class EulerAllSequences : public ::testing::TestWithParam<std::string> {
 protected:
  std::string name = GetParam();
  EulerSeq seq = seqOf(GetParam());
  ref::Seq rseq = ref::seq(GetParam());
};

TEST_P(EulerAllSequences, ParsesAndNamesItself) {
  EXPECT_EQ(seq.name(), name);
  EXPECT_EQ(seq.intrinsic, bool(std::isupper(static_cast<unsigned char>(name[0]))));
  EXPECT_EQ(seq.proper(), name[0] == name[2]);
  for (int n = 0; n < 3; ++n) EXPECT_EQ(rotlab::axisLetter(seq, n), name[n]);
}

// ---- meaning --------------------------------------------------------------------------

TEST(EulerConvention, IntrinsicXYZIsRxRyRzAndExtrinsicXyzIsRzRyRx) {
  // A quarter turn about x and one about y: the two orders give different,
  // non-symmetric matrices, so neither a swapped order nor a transpose passes.
  const Vec3 a(90 * kDeg, 90 * kDeg, 0);
  EXPECT_LE(maxDiff(rotlab::matrixFromEuler(seqOf("XYZ"), a), rows({{0, 0, 1}, {1, 0, 0}, {0, 1, 0}})), 1e-15);
  EXPECT_LE(maxDiff(rotlab::matrixFromEuler(seqOf("xyz"), a), rows({{0, 1, 0}, {0, 0, -1}, {-1, 0, 0}})), 1e-15);
  const Vec3 b(0.1, -0.7, 1.9);
  EXPECT_LE(maxDiff(rotlab::matrixFromEuler(seqOf("XYZ"), b), rot('x', b.x) * rot('y', b.y) * rot('z', b.z)), 1e-15);
  EXPECT_LE(maxDiff(rotlab::matrixFromEuler(seqOf("xyz"), b), rot('z', b.z) * rot('y', b.y) * rot('x', b.x)), 1e-15);
}

TEST(EulerConvention, FirstAngleOfZYXIsAHeadingAboutZ) {
  // Row-major: a quarter turn about z takes x to y, so row 1, column 0 is 1.
  const Mat3 m = rotlab::matrixFromEuler(seqOf("ZYX"), Vec3(kPi / 2, 0, 0));
  EXPECT_NEAR(rotlab::at(m, 1, 0), 1, 1e-16);
  EXPECT_NEAR(rotlab::at(m, 0, 1), -1, 1e-16);
}

TEST_P(EulerAllSequences, MatrixIsTheContractProductOfElementaryRotations) {
  ref::Rng rng(1);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 a(rng.uniform(-7, 7), rng.uniform(-7, 7), rng.uniform(-7, 7));
    EXPECT_LE(maxDiff(rotlab::matrixFromEuler(seq, a), contractMatrix(name, a)), 2e-15) << acc::fmt(a);
  }
}

TEST_P(EulerAllSequences, MatrixOfSmallAnglesIsRoundedOnce) {
  // Every angle small: each entry within half an ulp of 1 of the exact one
  // (the diagonal is rounded once; the product of three matrices rounded it
  // up to 1.5 ulps).
  ref::Rng rng(12);
  double worst = 0;
  for (double scale : {1e-12, 1e-8, 1e-6, 1e-4, 1e-2})
    for (int n = 0; n < 60; ++n) {
      const Vec3 v(rng.uniform(-1, 1) * scale, rng.uniform(-1, 1) * scale, rng.uniform(-1, 1) * scale);
      const Q a[3] = {v.x, v.y, v.z};
      worst = std::fmax(worst, ref::maxError(rotlab::matrixFromEuler(seq, v), ref::matrixFromEuler(rseq, a)));
    }
  EXPECT_LE(worst, 0x1p-53) << name;
}

TEST_P(EulerAllSequences, ExtrinsicIsTheReversedIntrinsicWithReversedAngles) {
  std::string reversed{name[2], name[1], name[0]};
  for (char& c : reversed) c = std::islower(static_cast<unsigned char>(name[0])) ? std::toupper(c) : std::tolower(c);
  const EulerSeq other = seqOf(reversed);
  ref::Rng rng(2);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 a(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4));
    EXPECT_LE(maxDiff(rotlab::matrixFromEuler(seq, a), rotlab::matrixFromEuler(other, Vec3(a.z, a.y, a.x))),
              acc::kUnitTarget);
  }
}

TEST_P(EulerAllSequences, QuaternionIsTheMatrixsRotationWithWNonNegative) {
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Vec3& a : acc::eulerAngles(rseq, r, 3)) {
      const Quat q = rotlab::quatFromEuler(seq, a);
      EXPECT_GE(q.w, 0) << acc::fmt(a);
      EXPECT_LE(maxDiff(rotlab::matrixFromQuat(q), rotlab::matrixFromEuler(seq, a)), 2e-15) << acc::fmt(a);
    }
}

// ---- ranges ---------------------------------------------------------------------------

TEST_P(EulerAllSequences, ReturnedAnglesAreInTheContractRanges) {
  std::vector<Mat3> in = acc::matrices(Regime::Random, 4);
  for (const Mat3& m : acc::matrices(Regime::NearSingular, 4)) in.push_back(m);
  for (const Vec3& a : acc::eulerAngles(rseq, Regime::NearSingular, 4)) in.push_back(rotlab::matrixFromEuler(seq, a));
  // Angles at the ends of the ranges: -pi must come back as pi.
  for (double a : {-kPi, 0.0, kPi, kPi / 2, -kPi / 2})
    for (double b : {-kPi, -kPi / 2, 0.0, 0.3, kPi / 2, kPi})
      for (double c : {-kPi, 0.0, kPi, -kPi / 2}) in.push_back(rotlab::matrixFromEuler(seq, Vec3(a, b, c)));
  for (const Mat3& m : in) {
    const Vec3 a = rotlab::eulerFromMatrix(m, seq).angles;
    EXPECT_TRUE(inRange(seq, a)) << name << " " << acc::fmt(a) << " from " << acc::fmt(m);
    const Quat q = rotlab::quatFromMatrix(m);
    for (const Quat& p : {q, -2.0 * q}) {
      const Vec3 b = rotlab::eulerFromQuat(p, seq).angles;
      EXPECT_TRUE(inRange(seq, b)) << name << " " << acc::fmt(b) << " from " << acc::fmt(p);
    }
  }
}

// ---- gimbal lock ----------------------------------------------------------------------

// Rotations with the second angle exactly singular, made exactly in quad
// (entries that are 0 are exactly 0), for random first and third angles.
std::vector<acc::EulerCase> exactlyLocked(const ref::Seq& s, int count) {
  ref::Rng rng(5);
  std::vector<acc::EulerCase> out;
  const std::vector<Q> singular =
      s.proper() ? std::vector<Q>{0, ref::kPi} : std::vector<Q>{-ref::kPi / 2, ref::kPi / 2};
  for (Q b : singular)
    for (int n = 0; n < count; ++n) {
      const Q a[3] = {rng.uniform(-kPi, kPi), b, rng.uniform(-kPi, kPi)};
      out.push_back(acc::eulerCase(s, a));
    }
  return out;
}

TEST_P(EulerAllSequences, ExactAtGimbalLock) {
  for (const auto& c : exactlyLocked(rseq, 200)) {
    const Mat3 m = ref::round(c.matrix);
    const Quat q = ref::round(c.quat);
    for (const auto& [e, what] : {std::pair{rotlab::eulerFromMatrix(m, seq), "matrix " + acc::fmt(m)},
                                  std::pair{rotlab::eulerFromQuat(q, seq), "quat " + acc::fmt(q)}}) {
      EXPECT_TRUE(e.gimbalLock) << name << " " << what;
      EXPECT_EQ(e.lockDistance, 0.0) << name << " " << what;
      EXPECT_EQ(e.angles.z, 0.0) << name << " " << what;  // the contract's third angle, for every sequence
      EXPECT_FALSE(std::signbit(e.angles.z)) << name << " " << what;
      EXPECT_NEAR(e.angles.y, singularValueNear(seq, e.angles.y), 1e-15) << name << " " << what;
      EXPECT_LE(reproductionError(name, e.angles, c.matrix), 1e-15) << name << " " << what;
    }
  }
}

TEST_P(EulerAllSequences, SecondAngleIsExactlySingularForAnExactlyLockedQuaternion) {
  for (const auto& c : exactlyLocked(rseq, 100)) {
    const Quat q = ref::round(c.quat);
    const auto e = rotlab::eulerFromQuat(q, seq);
    EXPECT_EQ(e.angles.y, singularValueNear(seq, e.angles.y)) << name << " " << acc::fmt(q);
  }
}

// Distances from lock that contract v1.2 tells apart: exactly at it; at and
// beside 2^-50, within which the third angle is 0 (either answer is right
// within a factor 2 of it, so 2^-51 and 2^-49 are decided); inside the 1e-7
// band; at and beside its edge; outside.
const Q kBandDistances[] = {0,      0x1p-51Q, 0x1p-50Q * (1 - 1e-3Q), 0x1p-50Q * (1 + 1e-3Q), 0x1p-49Q, 1e-12Q,
                            1e-10Q, 1e-8Q,    1e-7Q * (1 - 1e-3Q),    1e-7Q * (1 + 1e-3Q),    1e-6Q};

// The reproduction bound: three angles each rounded to ulp(pi) / 2 move a
// rotation by at most 3 * 2.2e-16, the input's rounding adds an ulp of 1;
// with the third angle returned as 0 (distance d <= 2^-50 from lock) the
// part it carried, up to 2 d, is lost too.
double reproductionBound(const rotlab::EulerAngles& e) {
  return 1e-15 + (e.angles.z == 0 && e.lockDistance <= 0x1p-49 ? 2 * e.lockDistance : 0);
}

// The v1.2 rule for one result, against the quad reference of its input:
// flag, zero third angle, ranges, lockDistance and reproduction.
void expectLockRule(const std::string& name, const EulerSeq& seq, const rotlab::EulerAngles& e, const ref::M3& truth,
                    const std::string& what) {
  const ref::Euler t = ref::eulerFromMatrix(truth, ref::seq(name));
  const double d = double(t.lockDistance);
  EXPECT_EQ(e.gimbalLock, d <= 1e-7) << name << " " << what << " distance " << d;
  if (d <= 0x1p-51) EXPECT_EQ(e.angles.z, 0.0) << name << " " << what << " distance " << d;
  if (d >= 0x1p-49) EXPECT_NE(e.angles.z, 0.0) << name << " " << what << " distance " << d;
  EXPECT_TRUE(inRange(seq, e.angles)) << name << " " << acc::fmt(e.angles) << " " << what;
  EXPECT_LE(std::fabs(e.lockDistance - d), 8e-16 * d + 1e-30) << name << " " << what << " distance " << d;
  EXPECT_LE(reproductionError(name, e.angles, truth), reproductionBound(e)) << name << " " << what << " distance " << d;
}

TEST_P(EulerAllSequences, InsideTheLockBandReproducesTheRotation) {
  ref::Rng rng(6);
  const std::vector<Q> singular =
      rseq.proper() ? std::vector<Q>{0, ref::kPi} : std::vector<Q>{-ref::kPi / 2, ref::kPi / 2};
  for (Q d : kBandDistances)
    for (Q b0 : singular)
      for (Q side : {1, -1})
        for (int n = 0; n < 20; ++n) {
          const Q a[3] = {rng.uniform(-kPi, kPi), b0 + side * d, rng.uniform(-kPi, kPi)};
          const acc::EulerCase c = acc::eulerCase(rseq, a);
          const Mat3 m = ref::round(c.matrix);
          const Quat q = ref::round(c.quat);
          expectLockRule(name, seq, rotlab::eulerFromMatrix(m, seq), ref::quad(m), "matrix " + acc::fmt(m));
          expectLockRule(name, seq, rotlab::eulerFromQuat(q, seq), ref::matrixFromQuat(ref::quad(q)),
                         "quat " + acc::fmt(q));
        }
}

TEST_P(EulerAllSequences, InsideTheLockBandReproducesAMatrixWithAbsoluteErrors) {
  // A matrix from a quaternion, computed in double, carries absolute errors of
  // an ulp in its small entries (2 (q_i q_k - w q_j) cancels; and, perturbed
  // by up to 2^-53 here, in every entry), so next to lock first and third angle are each off by up
  // to eps / distance; the combination that lock keeps comes from the 2x2
  // block, and the rotation is reproduced all the same.
  ref::Rng rng(8);
  const std::vector<double> singular =
      seq.proper() ? std::vector<double>{0, kPi} : std::vector<double>{-kPi / 2, kPi / 2};
  for (double d : {0.0, 1e-15, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4})
    for (double b0 : singular)
      for (int n = 0; n < 20; ++n) {
        const Vec3 angles(rng.uniform(-kPi, kPi), b0 + (b0 > 0 ? -d : d), rng.uniform(-kPi, kPi));
        Mat3 m = rotlab::matrixFromQuat(rotlab::quatFromEuler(seq, angles));
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) rotlab::at(m, i, j) += rng.uniform(-1, 1) * 0x1p-53;
        const rotlab::EulerAngles e = rotlab::eulerFromMatrix(m, seq);
        EXPECT_TRUE(inRange(seq, e.angles)) << name << " " << acc::fmt(m);
        // m itself is off the rotations by up to about 5e-16 (its rounding and
        // the perturbation), which no angles can reproduce.
        EXPECT_LE(reproductionError(name, e.angles, ref::quad(m)), reproductionBound(e) + 1e-15)
            << name << " " << acc::fmt(m);
      }
}

TEST_P(EulerAllSequences, LockDistanceIsTheRotationsOwnDistanceFromLock) {
  // For every result, not only in the band: to a few ulps of itself (an atan
  // of parts rounded once each, within an ulp; 8e-16 relative), or to the
  // reference's own rounding (1e-30) where the core's is exactly 0.
  for (Regime r : {Regime::Random, Regime::NearSingular})
    for (const Mat3& m : acc::eulerInputMatrices(rseq, r, 3)) {
      const ref::Euler t = ref::eulerFromMatrix(ref::quad(m), rseq);
      const double d = double(t.lockDistance);
      EXPECT_LE(std::fabs(rotlab::eulerFromMatrix(m, seq).lockDistance - d), 8e-16 * d + 1e-30)
          << name << " " << acc::fmt(m);
      const Quat q = rotlab::quatFromMatrix(m);
      const double dq = double(ref::eulerFromMatrix(ref::matrixFromQuat(ref::quad(q)), rseq).lockDistance);
      EXPECT_LE(std::fabs(rotlab::eulerFromQuat(q, seq).lockDistance - dq), 8e-16 * dq + 1e-30)
          << name << " " << acc::fmt(q);
    }
}

TEST(EulerLock, TheFlagFollowsTheReturnedMiddleAngleForAnAcceptedNonRotation) {
  // Off orthogonality by 7e-7 (accepted as a rotation). 'xyz' is locked by
  // m's own middle angle, and the best-fitting one would leave the lock band:
  // m's own is returned, and the flag says locked. For every sequence, and
  // for the quaternion path too, the flag is the returned angle's.
  const Mat3 ms[] = {expect::rows({{5e-7, 0, 1}, {0, 1, 0}, {-1, 0, 0}}),
                     expect::rows({{1, 0, 0}, {0, 1, 0}, {0, 5e-7, 1}})};
  const auto x = rotlab::eulerFromMatrix(ms[0], *rotlab::parseEulerSeq("xyz"));
  EXPECT_TRUE(x.gimbalLock);
  EXPECT_EQ(x.angles.z, 0.0);
  for (const Mat3& m : ms)
    for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
                             "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
      const EulerSeq seq = *rotlab::parseEulerSeq(name);
      const auto e = rotlab::eulerFromMatrix(m, seq);
      EXPECT_EQ(e.gimbalLock, rotlab::distanceFromGimbalLock(seq, e.angles.y) <= 1e-7) << name << " " << acc::fmt(m);
    }
}

TEST_P(EulerAllSequences, NotLockedJustOutsideTheTolerance) {
  // 2e-7 and 1e-6 from lock: not locked, the three angles reproduce the
  // rotation (the first and third may be anything; the third is not 0).
  ref::Rng rng(7);
  for (Q d : {2e-7Q, -2e-7Q, 1e-6Q, -1e-6Q}) {
    const std::vector<Q> singular =
        rseq.proper() ? std::vector<Q>{0, ref::kPi} : std::vector<Q>{-ref::kPi / 2, ref::kPi / 2};
    for (Q b0 : singular)
      for (int n = 0; n < 50; ++n) {
        const Q a[3] = {rng.uniform(0.5, 2.5), b0 + d, rng.uniform(0.5, 2.5)};
        const acc::EulerCase c = acc::eulerCase(rseq, a);
        const Mat3 m = ref::round(c.matrix);
        const Quat q = ref::round(c.quat);
        for (const auto& e : {rotlab::eulerFromMatrix(m, seq), rotlab::eulerFromQuat(q, seq)}) {
          EXPECT_FALSE(e.gimbalLock) << name << " " << acc::fmt(m);
          EXPECT_NE(e.angles.z, 0.0) << name << " " << acc::fmt(m);
          EXPECT_LE(reproductionError(name, e.angles, c.matrix), 1e-15) << name << " " << acc::fmt(m);
        }
      }
  }
}

TEST_P(EulerAllSequences, GimbalLockFlagFollowsTheTolerance) {
  for (Q d : {0.9e-7Q, 1.1e-7Q}) {
    const Q b = rseq.proper() ? d : ref::kPi / 2 - d;
    const Q a[3] = {0.4, b, -1.1};
    const acc::EulerCase c = acc::eulerCase(rseq, a);
    EXPECT_EQ(rotlab::eulerFromMatrix(ref::round(c.matrix), seq).gimbalLock, d < 1e-7Q) << name << " " << ref::str(d);
    EXPECT_EQ(rotlab::eulerFromQuat(ref::round(c.quat), seq).gimbalLock, d < 1e-7Q) << name << " " << ref::str(d);
  }
}

// ---- the angles reproduce the rotation ------------------------------------------------

TEST_P(EulerAllSequences, AnglesReproduceRandomRotations) {
  // Backward error, lock or not: rounding three angles of size up to pi
  // alone moves the rotation by up to 3 ulp(pi) / 2.
  const auto in = acc::quats(Regime::Random, 8);
  for (size_t n = 0; n < in.size(); n += 5) {
    const Quat& q = in[n];
    const ref::M3 exact = ref::matrixFromQuat(ref::quad(q));
    const Mat3 m = ref::round(exact);
    EXPECT_LE(reproductionError(name, rotlab::eulerFromQuat(q, seq).angles, exact), 1e-15) << acc::fmt(q);
    EXPECT_LE(reproductionError(name, rotlab::eulerFromMatrix(m, seq).angles, ref::quad(m)), 1e-15) << acc::fmt(m);
  }
}

// ---- rounding by Ziv's method -----------------------------------------------------------

// Bit for bit, the flag and every double of the result.
bool sameBits(const rotlab::EulerAngles& a, const rotlab::EulerAngles& b) {
  const double x[4] = {a.angles.x, a.angles.y, a.angles.z, a.lockDistance};
  const double y[4] = {b.angles.x, b.angles.y, b.angles.z, b.lockDistance};
  return std::memcmp(x, y, sizeof x) == 0 && a.gimbalLock == b.gimbalLock;
}

// Each angle from the fast atan2 where its rounding test passes and from the
// slow double-double atan2 elsewhere (atan2.hpp) is that slow atan2's alone,
// bit for bit: on random rotations; at the identity, next to it and next to
// and at half turns; at lock and at every distance from it that the contract
// tells apart (2^-50, 1e-10, 1e-7 and beside them); on matrices with absolute
// errors in their small entries (the 2x2 block's combination next to lock);
// and on scaled quaternions.
TEST_P(EulerAllSequences, ZivsRoundingIsTheSlowAtan2sBitForBit) {
  std::vector<Mat3> ms;
  std::vector<Quat> qs;
  for (Regime r : {Regime::Random, Regime::NearSingular}) {
    for (const Mat3& m : acc::eulerInputMatrices(rseq, r, 41)) ms.push_back(m);
    for (const Quat& q : acc::eulerInputQuats(rseq, r, 42)) qs.push_back(q);
  }
  ref::Rng rng(43);
  const std::vector<Q> singular =
      rseq.proper() ? std::vector<Q>{0, ref::kPi} : std::vector<Q>{-ref::kPi / 2, ref::kPi / 2};
  for (Q d : kBandDistances)
    for (Q b0 : singular)
      for (Q side : {1, -1})
        for (int n = 0; n < 20; ++n) {
          const Q a[3] = {rng.uniform(-kPi, kPi), b0 + side * d, n % 5 == 0 ? Q(0) : rng.uniform(-kPi, kPi)};
          const acc::EulerCase c = acc::eulerCase(rseq, a);
          ms.push_back(ref::round(c.matrix));
          qs.push_back(ref::round(c.quat));
          Mat3 m = rotlab::matrixFromQuat(ref::round(c.quat));
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) rotlab::at(m, i, j) += rng.uniform(-1, 1) * 0x1p-53;
          ms.push_back(m);
        }
  for (double s : {0x1p-900, 0x1p-300, 0x1p300, 0x1p900})
    for (const Quat& q : acc::quats(Regime::Random, 44, false)) qs.push_back(s * q);
  for (const Mat3& m : ms) {
    const rotlab::EulerAngles z = rotlab::eulerFromMatrix(m, seq),
                              slow = rotlab::eulerFromMatrix(m, seq, rotlab::Rounding::SlowAtan2Only);
    EXPECT_TRUE(sameBits(z, slow)) << name << " " << acc::fmt(m) << ": " << acc::fmt(z.angles) << " " << z.lockDistance
                                   << " vs " << acc::fmt(slow.angles) << " " << slow.lockDistance;
  }
  for (const Quat& q : qs) {
    const rotlab::EulerAngles z = rotlab::eulerFromQuat(q, seq),
                              slow = rotlab::eulerFromQuat(q, seq, rotlab::Rounding::SlowAtan2Only);
    EXPECT_TRUE(sameBits(z, slow)) << name << " " << acc::fmt(q) << ": " << acc::fmt(z.angles) << " " << z.lockDistance
                                   << " vs " << acc::fmt(slow.angles) << " " << slow.lockDistance;
  }
}

// ---- accuracy against the quad reference ----------------------------------------------

TEST_P(EulerAllSequences, EulerFromMatrixAccurateOnRandomRotations) {
  expect::accurate("eulerFromMatrix", name, Regime::Random);
}
TEST_P(EulerAllSequences, EulerFromMatrixAccurateNextToGimbalLockAndHalfTurns) {
  expect::accurate("eulerFromMatrix", name, Regime::NearSingular);
}
TEST_P(EulerAllSequences, EulerFromQuatAccurateOnRandomRotations) {
  expect::accurate("eulerFromQuat", name, Regime::Random);
}
TEST_P(EulerAllSequences, EulerFromQuatAccurateNextToGimbalLockAndHalfTurns) {
  expect::accurate("eulerFromQuat", name, Regime::NearSingular);
}
TEST_P(EulerAllSequences, MatrixFromEulerAccurateOnRandomAngles) {
  expect::accurate("matrixFromEuler", name, Regime::Random);
}
TEST_P(EulerAllSequences, MatrixFromEulerAccurateNextToGimbalLock) {
  expect::accurate("matrixFromEuler", name, Regime::NearSingular);
}
TEST_P(EulerAllSequences, QuatFromEulerAccurateOnRandomAngles) {
  expect::accurate("quatFromEuler", name, Regime::Random);
}
TEST_P(EulerAllSequences, QuatFromEulerAccurateNextToGimbalLock) {
  expect::accurate("quatFromEuler", name, Regime::NearSingular);
}

INSTANTIATE_TEST_SUITE_P(All24, EulerAllSequences, ::testing::ValuesIn(expect::allSequences()), expect::SequenceName());

}  // namespace
