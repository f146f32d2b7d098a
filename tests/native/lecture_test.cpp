// rotlab/lecture.hpp and rotlab/lie.hpp, the lecture widgets' functions:
// accuracy against the __float128 reference where a claim is made, the
// singular cases at and beside each singularity, the warnings, and the API
// layer's validation (api/api.hpp).
#include "rotlab/lecture.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "api/api.hpp"
#include "expect.hpp"
#include "message.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/lie.hpp"
#include "rotlab/quaternion.hpp"
#include "rotlab/vector.hpp"

namespace {

namespace api = rotlab::api;
using expect::describe;
using expect::maxDiff;
using expect::rows;
using ref::Q;
using rotlab::Code;
using rotlab::Mat3;
using rotlab::Message;
using rotlab::Quat;
using rotlab::Vec3;

constexpr double kPi = rotlab::kPi;
constexpr double u = DBL_EPSILON / 2;  // unit roundoff, 2^-53
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool has(const std::vector<Message>& ws, std::string_view code) {
  for (const auto& w : ws)
    if (rotlab::codeName(w.code) == code) return true;
  return false;
}
std::string codes(const std::vector<Message>& ws) {
  std::string s;
  for (const auto& w : ws) s += (s.empty() ? "" : " ") + std::string(rotlab::codeName(w.code));
  return "[" + s + "]";
}
// The error of an API call, as expect::describe writes it ("None" on success).
template <typename T>
std::string error(const rotlab::Result<T>& r) {
  return describe(r.error);
}
bool isZero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }
double normwise(const Vec3& x, const ref::V3& t) {
  const Q n = ref::norm(t);
  return double(ref::norm(ref::add(ref::quad(x), ref::scale(t, -1))) / (n == 0 ? 1 : n));
}

// Every warning becomes a sentence for a student (js/messages/playground.cjs)
// from its params: as many as wire/codes/playground.cjs lists, none of them
// NaN, and all finite but MATRIX_NOT_ROTATION's, which may be beyond the
// double range for a matrix with huge entries (the sentence then says so in
// words).
int paramCount(Code c) {
  switch (c) {
    case Code::PARALLEL:
    case Code::OPPOSITE:
    case Code::TWIST_UNDEFINED:
      return 0;
    case Code::SKEW_ZERO:
    case Code::LOG_HALF_TURN:
    case Code::VELOCITY_HALF_TURN:
      return 1;
    case Code::ZERO_VECTOR:
    case Code::NEAR_HALF_TURN:
    case Code::TWIST_NEAR_UNDEFINED:
      return 2;
    case Code::MATRIX_NOT_ROTATION:
      return 3;
    default:
      return -1;  // not a lecture warning
  }
}
void expectReadable(const std::vector<Message>& ws) {
  for (const auto& w : ws) {
    EXPECT_EQ(w.count(), paramCount(w.code)) << w;
    EXPECT_TRUE(w.texts().empty()) << w;
    for (int i = 0; i < w.count(); ++i) {
      EXPECT_FALSE(std::isnan(w.number(i))) << w;
      if (w.code != Code::MATRIX_NOT_ROTATION) EXPECT_TRUE(std::isfinite(w.number(i))) << w;
    }
  }
}

// ---- vectorInfo ----------------------------------------------------------------------

// The quad truth on the double inputs: dot and cross are exact in quad
// (products of doubles fit in 113 bits), the rest follows.
struct VectorTruth {
  Q dot, angle;
  ref::V3 cross, projection, rejection;
};
VectorTruth vectorTruth(const Vec3& a0, const Vec3& b0) {
  const ref::V3 a = ref::quad(a0), b = ref::quad(b0);
  VectorTruth t;
  t.dot = ref::dot(a, b);
  t.cross = ref::cross(a, b);
  t.angle = atan2q(ref::norm(t.cross), t.dot);
  t.projection = ref::scale(b, t.dot / ref::dot(b, b));
  t.rejection = ref::add(a, ref::scale(t.projection, -1));
  return t;
}

TEST(VectorInfo, GivesTheTextbookNumbersForASimplePair) {
  const rotlab::VectorInfo v = rotlab::vectorInfo(Vec3(1, 2, 3), Vec3(4, 5, 6));
  EXPECT_EQ(v.dot, 32);
  EXPECT_EQ(v.cross, Vec3(-3, 6, -3));
  EXPECT_EQ(v.normA, std::sqrt(14.0));
  EXPECT_EQ(v.normB, std::sqrt(77.0));
  EXPECT_NEAR(v.angle, std::atan2(std::sqrt(54.0), 32.0), 2 * u);
  EXPECT_LE(maxDiff(v.projection, Vec3(4, 5, 6) * (32.0 / 77)), 4 * u);
  EXPECT_LE(maxDiff(v.rejection, Vec3(1, 2, 3) - Vec3(4, 5, 6) * (32.0 / 77)), 4 * u);
  EXPECT_TRUE(v.warnings.empty()) << codes(v.warnings);
}

// b is a turned by 1e-15 .. pi - 1e-15 rad, lengths from 2^-450 to 2^450:
// the angle is within an ulp of pi of the truth everywhere, near 0 and near
// pi included (acos of the normalised dot product loses half the digits
// there); the cross product is within 2 u per component; the rejection
// keeps its relative precision even for nearly parallel vectors, where
// a - projection would cancel; the projection is accurate relative to |a|,
// the size of its condition.
TEST(VectorInfo, IsAccurateFromNearlyParallelToNearlyOppositeAtAnyScale) {
  ref::Rng rng(31);
  acc::Worst angle, cross, rejection, projection, dot;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const ref::V3 aq = rng.unitVector();
    const double e = rng.uniform(-15, 0.5);
    Q turn = Q(std::pow(10.0, e));
    if (n % 3 == 1) turn = ref::kPi - turn;
    if (n % 3 == 2) turn = Q(rng.uniform(0, kPi));
    const ref::V3 bq = ref::mul(ref::matrixFromAxisAngle(rng.perpendicularTo(aq), turn), aq);
    const double sa = std::ldexp(rng.uniform(0.5, 2), int(rng.uniform(-450, 450)));
    const double sb = std::ldexp(rng.uniform(0.5, 2), int(rng.uniform(-450, 450)));
    const Vec3 a = ref::round(ref::scale(aq, sa)), b = ref::round(ref::scale(bq, sb));
    const VectorTruth t = vectorTruth(a, b);
    const rotlab::VectorInfo v = rotlab::vectorInfo(a, b);
    auto where = [&] { return "a = " + acc::fmt(a) + ", b = " + acc::fmt(b); };
    angle.add(ref::angleError(v.angle, t.angle), where);
    double c = 0;
    for (int k = 0; k < 3; ++k)
      c = std::fmax(c, t.cross[k] == 0 ? std::fabs(v.cross[k]) : double(fabsq((v.cross[k] - t.cross[k]) / t.cross[k])));
    cross.add(c, where);
    dot.add(double(fabsq(v.dot - t.dot) / (ref::norm(ref::quad(a)) * ref::norm(ref::quad(b)))), where);
    rejection.add(normwise(v.rejection, t.rejection), where);
    projection.add(
        double(ref::norm(ref::add(ref::quad(v.projection), ref::scale(t.projection, -1))) / ref::norm(ref::quad(a))),
        where);
    EXPECT_TRUE(v.warnings.empty()) << where() << " " << codes(v.warnings);
  }
  RecordProperty("worst_angle_error", acc::fmt(angle.error));
  RecordProperty("worst_rejection_error", acc::fmt(rejection.error));
  EXPECT_LE(angle.error, 0x1p-51) << angle.where;
  EXPECT_LE(cross.error, 2 * u) << cross.where;
  EXPECT_LE(dot.error, 3 * u) << dot.where;
  EXPECT_LE(rejection.error, 5 * u) << rejection.where;
  EXPECT_LE(projection.error, 6 * u) << projection.where;
}

TEST(VectorInfo, ScalingByPowersOfTwoScalesTheResultsExactly) {
  const Vec3 a(0.3, -1.7, 2.9), b(-4.1, 0.2, 1.3);
  const rotlab::VectorInfo v0 = rotlab::vectorInfo(a, b);
  for (int ea : {-1000, -520, 0, 480, 1000})
    for (int eb : {-1000, -300, 0, 500, 1000}) {
      const Vec3 as = a * std::ldexp(1.0, ea), bs = b * std::ldexp(1.0, eb);
      const rotlab::VectorInfo v = rotlab::vectorInfo(as, bs);
      SCOPED_TRACE("2^" + std::to_string(ea) + " a, 2^" + std::to_string(eb) + " b");
      EXPECT_EQ(v.angle, v0.angle);
      // Exactly scaled where the scaled value is a normal double.
      if (std::abs(ea + eb) < 1000) {
        EXPECT_EQ(v.dot, std::ldexp(v0.dot, ea + eb));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(v.cross[k], std::ldexp(v0.cross[k], ea + eb));
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(v.projection[k], std::ldexp(v0.projection[k], ea));
        EXPECT_EQ(v.rejection[k], std::ldexp(v0.rejection[k], ea));
      }
      EXPECT_EQ(v.normA, std::ldexp(v0.normA, ea));
      EXPECT_TRUE(v.warnings.empty()) << codes(v.warnings);
    }
}

// PARALLEL and OPPOSITE are exactly the cases where rotationBetween has no
// axis from a x b: the identity (parallel) and a half turn about a chosen
// perpendicular (w = 0 exactly, opposite). Nearly parallel pairs whose cross
// product rounds to a non-zero vector are neither, at any scale.
TEST(VectorInfo, ParallelAndOppositeAreExactlyWhereRotationBetweenHasNoAxis) {
  ref::Rng rng(32);
  std::vector<std::pair<Vec3, Vec3>> pairs;
  for (int n = 0; n < 2000; ++n) {
    const Vec3 a = ref::round(ref::scale(rng.unitVector(), rng.uniform(0.1, 10)));
    const double k = std::ldexp(1.0, int(rng.uniform(-900, 900)));
    pairs.push_back({a, a * k});                                   // exactly parallel
    pairs.push_back({a, a * -k});                                  // exactly opposite
    pairs.push_back({a, a * rng.uniform(-3, 3)});                  // parallel or opposite up to rounding
    pairs.push_back({a * 1e-300, a * (1 + 0x1p-52) * 1e-300});     // tiny, nearly parallel
    pairs.push_back({a, Vec3(a.x, a.y, std::nextafter(a.z, 9))});  // one ulp apart
  }
  pairs.push_back({Vec3(1e-300, 0, 0), Vec3(0, 1e-300, 0)});  // a x b underflows unscaled
  pairs.push_back({Vec3(1, 0, 0), Vec3(1, 1e-300, 0)});
  int parallel = 0, opposite = 0;
  for (const auto& [a, b] : pairs) {
    const rotlab::VectorInfo v = rotlab::vectorInfo(a, b);
    const Quat r = rotlab::rotationBetween(a, b);
    const bool identity = r.w == 1 && r.x == 0 && r.y == 0 && r.z == 0;
    SCOPED_TRACE("a = " + acc::fmt(a) + ", b = " + acc::fmt(b) + " " + codes(v.warnings));
    EXPECT_EQ(has(v.warnings, "PARALLEL"), identity);
    EXPECT_EQ(has(v.warnings, "OPPOSITE"), r.w == 0);
    EXPECT_EQ(has(v.warnings, "PARALLEL") || has(v.warnings, "OPPOSITE"), isZero(v.cross) && v.dot != 0);
    if (has(v.warnings, "PARALLEL")) {
      ++parallel;
      EXPECT_EQ(v.angle, 0);
      EXPECT_EQ(v.rejection, Vec3(0.0));
    }
    if (has(v.warnings, "OPPOSITE")) {
      ++opposite;
      EXPECT_EQ(v.angle, kPi);
      EXPECT_EQ(v.rejection, Vec3(0.0));
    }
    expectReadable(v.warnings);
  }
  EXPECT_GE(parallel, 2000);
  EXPECT_GE(opposite, 2000);
  EXPECT_TRUE(rotlab::vectorInfo(Vec3(1e-300, 0, 0), Vec3(0, 1e-300, 0)).warnings.empty());
  EXPECT_EQ(rotlab::vectorInfo(Vec3(1e-300, 0, 0), Vec3(0, 1e-300, 0)).angle, kPi / 2);
}

TEST(VectorInfo, AZeroVectorWarnsAndGivesZerosNotNaN) {
  const Vec3 a(1, -2, 2), zero(0.0);
  const rotlab::VectorInfo za = rotlab::vectorInfo(zero, a), zb = rotlab::vectorInfo(a, zero),
                           zz = rotlab::vectorInfo(zero, zero);
  for (const auto* v : {&za, &zb, &zz}) {
    EXPECT_TRUE(has(v->warnings, "ZERO_VECTOR")) << codes(v->warnings);
    EXPECT_EQ(v->warnings.size(), 1u) << codes(v->warnings);
    EXPECT_EQ(v->angle, 0);
    EXPECT_EQ(v->dot, 0);
    EXPECT_EQ(v->cross, zero);
    EXPECT_EQ(v->projection, zero);
    expectReadable(v->warnings);
  }
  EXPECT_EQ(za.rejection, zero);
  EXPECT_EQ(zb.rejection, a);  // a - 0
  EXPECT_EQ(za.normB, 3);
  EXPECT_EQ(zb.normA, 3);
  // Which vector is zero: a, b, or both.
  EXPECT_EQ(describe(za.warnings[0]), "ZERO_VECTOR 1 0");
  EXPECT_EQ(describe(zb.warnings[0]), "ZERO_VECTOR 0 1");
  EXPECT_EQ(describe(zz.warnings[0]), "ZERO_VECTOR 1 1");
}

TEST(VectorInfo, HugeAndTinyVectorsGiveFiniteAnswersOrSayTheResultIsTooLarge) {
  const auto big = api::vectorInfo(Vec3(1e154, 2e154, -1e154), Vec3(3e150, 0, 1e150));
  ASSERT_TRUE(big.ok()) << big.error;
  EXPECT_NEAR(big.value.normA, std::sqrt(6.0) * 1e154, 1e140);
  const auto tiny = api::vectorInfo(Vec3(1e-300, 2e-300, 0), Vec3(0, 3e-310, 4e-310));
  ASSERT_TRUE(tiny.ok()) << tiny.error;
  EXPECT_EQ(tiny.value.dot, 0);  // 6e-610 is below the smallest double
  EXPECT_GT(tiny.value.angle, 0);
  EXPECT_LT(tiny.value.angle, kPi);
  // a . b = 1e400 is beyond double range: an error, not Infinity.
  const auto over = api::vectorInfo(Vec3(1e200, 0, 0), Vec3(1e200, 0, 0));
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(error(over), "RESULT_OVERFLOW vectorInfo");
  const auto max = api::vectorInfo(Vec3(DBL_MAX, 0, 0), Vec3(0, 1, 0));
  ASSERT_TRUE(max.ok()) << max.error;
  EXPECT_EQ(max.value.angle, kPi / 2);
  EXPECT_EQ(max.value.rejection, Vec3(DBL_MAX, 0, 0));
}

TEST(VectorInfo, RejectsNonFiniteInputNamingTheComponent) {
  EXPECT_EQ(error(api::vectorInfo(Vec3(1, kNaN, 0), Vec3(1, 0, 0))), "NOT_FINITE vectorInfo a[1]");
  EXPECT_EQ(error(api::vectorInfo(Vec3(1, 0, 0), Vec3(0, 0, -kInf))), "NOT_FINITE vectorInfo b[2]");
  EXPECT_TRUE(api::vectorInfo(Vec3(0.0), Vec3(0.0)).ok());
}

// ---- skewAxis ------------------------------------------------------------------------

// The quad truth of skewAxis on the double matrix.
struct SkewTruth {
  ref::V3 vector;
  Q sinAngle, cosAngle, angle;
};
SkewTruth skewTruth(const Mat3& m0) {
  const ref::M3 m = ref::quad(m0);
  const auto& a = m.a;
  SkewTruth t;
  t.vector = {{(a[2][1] - a[1][2]) / 2, (a[0][2] - a[2][0]) / 2, (a[1][0] - a[0][1]) / 2}};
  t.sinAngle = ref::norm(t.vector);
  t.cosAngle = (a[0][0] + a[1][1] + a[2][2] - 1) / 2;
  t.angle = atan2q(t.sinAngle, t.cosAngle);
  return t;
}

TEST(SkewAxis, ReadsTheAxisAndAngleOfAQuarterTurn) {
  const rotlab::SkewAxis s = rotlab::skewAxis(rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}));
  EXPECT_EQ(s.skew, rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(s.vector, Vec3(0, 0, 1));
  EXPECT_EQ(s.sinAngle, 1);
  EXPECT_EQ(s.cosAngle, 0);
  EXPECT_EQ(s.angle, kPi / 2);
  EXPECT_TRUE(s.hasAxis);
  EXPECT_EQ(s.axis, Vec3(0, 0, 1));
  EXPECT_TRUE(s.warnings.empty()) << codes(s.warnings);
}

// Random rotations and rotations within 1e-12 .. 1e-8 rad of 0: the angle
// from atan2(sin, cos) is within an ulp of pi (absolute) of the quad
// evaluation on the same matrix, and so is the axis away from a half turn;
// vector is sin(t) u exactly up to one rounding per component.
TEST(SkewAxis, IsAccurateOnRotationsAndNearTheIdentity) {
  ref::Rng rng(33);
  acc::Worst angle, axis, vector;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const Q t = n % 2 ? Q(std::pow(10.0, rng.uniform(-12, -8))) : Q(rng.uniform(0, 3.1));
    const Mat3 m = ref::round(ref::matrixFromAxisAngle(rng.unitVector(), t));
    const SkewTruth truth = skewTruth(m);
    const rotlab::SkewAxis s = rotlab::skewAxis(m);
    auto where = [&] { return "m = " + acc::fmt(m); };
    angle.add(ref::angleError(s.angle, truth.angle), where);
    vector.add(normwise(s.vector, truth.vector), where);
    ASSERT_TRUE(s.hasAxis) << where();
    axis.add(double(ref::norm(ref::add(ref::quad(s.axis), ref::scale(ref::normalize(truth.vector), -1)))), where);
    EXPECT_TRUE(s.warnings.empty()) << where() << " " << codes(s.warnings);
  }
  RecordProperty("worst_angle_error", acc::fmt(angle.error));
  EXPECT_LE(angle.error, 0x1p-51) << angle.where;
  EXPECT_LE(vector.error, 2 * u) << vector.where;
  EXPECT_LE(axis.error, 4 * u) << axis.where;
}

// At an exact half turn R = 2uu^T - I is symmetric, R - R^T = 0, and the
// axis cannot be read from it: null, with SKEW_ZERO {halfTurn: true}. Beside
// it (1e-9 rad away) there is an axis, with NEAR_HALF_TURN; 1e-6 away no
// warning.
TEST(SkewAxis, HasNoAxisAtAHalfTurnAndWarnsBesideIt) {
  ref::Rng rng(34);
  for (int n = 0; n < 200; ++n) {
    const ref::V3 k = rng.unitVector();
    const Mat3 half = ref::round(ref::matrixFromAxisAngle(k, ref::kPi));
    const rotlab::SkewAxis s = rotlab::skewAxis(half);
    EXPECT_FALSE(s.hasAxis) << acc::fmt(half);
    EXPECT_EQ(s.axis, Vec3(0.0));
    EXPECT_EQ(s.angle, kPi);
    EXPECT_EQ(codes(s.warnings), "[SKEW_ZERO]");
    EXPECT_EQ(describe(s.warnings.at(0)), "SKEW_ZERO 1");
    const rotlab::SkewAxis beside = rotlab::skewAxis(ref::round(ref::matrixFromAxisAngle(k, ref::kPi - 1e-9Q)));
    EXPECT_TRUE(beside.hasAxis);
    ASSERT_EQ(codes(beside.warnings), "[NEAR_HALF_TURN]");
    EXPECT_EQ(beside.warnings[0].number(0), beside.sinAngle);  // sin θ, as the sentence quotes it
    EXPECT_EQ(beside.warnings[0].number(1), 1e-7);             // the tolerance
    EXPECT_NEAR(beside.angle, kPi - 1e-9, 1e-15);
    const rotlab::SkewAxis away = rotlab::skewAxis(ref::round(ref::matrixFromAxisAngle(k, ref::kPi - 1e-6Q)));
    EXPECT_TRUE(away.warnings.empty()) << codes(away.warnings);
    // Beside the half turn the axis from R - R^T is only as good as
    // 1e-16 / sin(t): here within about 1e-7 of the true one.
    EXPECT_LE(double(ref::norm(ref::add(ref::quad(beside.axis), ref::scale(k, -1)))), 1e-6);
    expectReadable(beside.warnings);
    expectReadable(s.warnings);
  }
}

TEST(SkewAxis, HasNoAxisAtTheIdentity) {
  const rotlab::SkewAxis s = rotlab::skewAxis(Mat3(1.0));
  EXPECT_FALSE(s.hasAxis);
  EXPECT_EQ(s.angle, 0);
  EXPECT_EQ(s.cosAngle, 1);
  EXPECT_EQ(codes(s.warnings), "[SKEW_ZERO]");
  // Not a half turn, unlike diag(1, -1, -1): the sentences differ.
  EXPECT_EQ(describe(s.warnings.at(0)), "SKEW_ZERO 0");
  EXPECT_EQ(describe(rotlab::skewAxis(rows({{1, 0, 0}, {0, -1, 0}, {0, 0, -1}})).warnings.at(0)), "SKEW_ZERO 1");
}

// A matrix that is not a rotation is read as given, with MATRIX_NOT_ROTATION, so
// that a student sees sin^2 + cos^2 != 1; through the API it is no error.
TEST(SkewAxis, ANonRotationWarnsInsteadOfFailing) {
  for (const Mat3& m : {rows({{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}), rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}), Mat3(0.0),
                        rows({{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}), rows({{0, -2, 0}, {2, 0, 0}, {0, 0, 2}})}) {
    const auto r = api::skewAxis(m);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(has(r.value.warnings, "MATRIX_NOT_ROTATION")) << acc::fmt(m) << " " << codes(r.value.warnings);
    expectReadable(r.value.warnings);
  }
  const auto shear = rotlab::skewAxis(rows({{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(shear.vector, Vec3(0, 0, -0.25));
  EXPECT_EQ(shear.axis, Vec3(0, 0, -1));
  // ||m^T m - I||, det m and sin^2 + cos^2 = 0.25^2 + 1^2, which the sentence quotes.
  ASSERT_EQ(codes(shear.warnings), "[MATRIX_NOT_ROTATION]");
  const rotlab::MatrixCheck c = rotlab::checkMatrix(rows({{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(shear.warnings[0].number(0), c.orthogonalityError) << shear.warnings[0];
  EXPECT_EQ(shear.warnings[0].number(1), 1) << shear.warnings[0];
  EXPECT_EQ(shear.warnings[0].number(2), 1.0625) << shear.warnings[0];
  // A rotation within the contract's tolerance is a rotation.
  const Mat3 nearly = rows({{1, 0, 0}, {0, 1, -4e-7}, {0, 4e-7, 1}});
  EXPECT_FALSE(has(rotlab::skewAxis(nearly).warnings, "MATRIX_NOT_ROTATION"));
}

TEST(SkewAxis, HugeEntriesDoNotOverflow) {
  const auto r = api::skewAxis(rows({{DBL_MAX, -DBL_MAX, 0}, {DBL_MAX, -DBL_MAX, 0}, {0, 0, DBL_MAX}}));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.value.vector, Vec3(0, 0, DBL_MAX));
  EXPECT_EQ(r.value.skew, rows({{0, -DBL_MAX, 0}, {DBL_MAX, 0, 0}, {0, 0, 0}}));
  EXPECT_TRUE(has(r.value.warnings, "MATRIX_NOT_ROTATION"));
  expectReadable(r.value.warnings);
  const auto tiny = api::skewAxis(rows({{1e-310, -3e-310, 0}, {0, 0, 0}, {0, 0, 0}}));
  ASSERT_TRUE(tiny.ok()) << tiny.error;
  EXPECT_TRUE(tiny.value.hasAxis);
  EXPECT_EQ(tiny.value.axis, Vec3(0, 0, 1));
}

TEST(SkewAxis, RejectsNonFiniteEntriesNamingThem) {
  Mat3 m(1.0);
  rotlab::at(m, 1, 2) = kNaN;
  EXPECT_EQ(error(api::skewAxis(m)), "NOT_FINITE skewAxis m[1][2]");
  rotlab::at(m, 1, 2) = 0;
  rotlab::at(m, 2, 0) = -kInf;
  EXPECT_EQ(error(api::skewAxis(m)), "NOT_FINITE skewAxis m[2][0]");
}

// ---- quatExp and quatLog -------------------------------------------------------------

// The quad truth: exp(0, v) = (cos t, sin t v / t), log q = atan2(|u|, w) u / |u|.
ref::Qt quatExpTruth(const Vec3& v0) {
  const ref::V3 v = ref::quad(v0);
  const Q t = ref::norm(v);
  if (t == 0) return {1, 0, 0, 0};
  Q s, c;
  sincosq(t, &s, &c);
  return {c, s / t * v[0], s / t * v[1], s / t * v[2]};
}
ref::V3 quatLogTruth(const Quat& q0) {
  const ref::Qt q = ref::quad(q0);
  const ref::V3 u{{q.x, q.y, q.z}};
  const Q s = ref::norm(u);
  if (s == 0) return q.w > 0 ? ref::V3{{0, 0, 0}} : ref::V3{{ref::kPi, 0, 0}};
  return ref::scale(u, atan2q(s, q.w) / s);
}
double relativeVectorError(const Quat& q, const ref::Qt& t) {
  return normwise(Vec3(q.x, q.y, q.z), ref::V3{{t.x, t.y, t.z}});
}

TEST(QuatExp, IsExactlyTheIdentityAtZero) {
  const Quat q = rotlab::quatExp(Vec3(0.0));
  EXPECT_TRUE(expect::sameBits(q, Quat(1, 0, 0, 0))) << acc::fmt(q);
  const Quat m = rotlab::quatExp(Vec3(-0.0, -0.0, -0.0));
  EXPECT_EQ(m.w, 1);
  EXPECT_EQ(std::fabs(m.x) + std::fabs(m.y) + std::fabs(m.z), 0);
}

// |v| from 1e-300 to 1e-8, where sin(t)/t must not lose digits: the vector
// part within 2 u relative of the quad truth, however short. Up to |v| = pi
// (a full turn's half angle): every component within 2 ulps of 1, scaled by
// max(1, |v|), the condition of cos|v| and sin|v| in |v|.
TEST(QuatExp, IsAccurateFromTinyToLargeVectors) {
  ref::Rng rng(35);
  acc::Worst component, vector;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const bool tiny = n % 2;
    const double length = tiny ? std::pow(10.0, rng.uniform(-300, -8)) : rng.uniform(0, kPi);
    const Vec3 v = ref::round(ref::scale(rng.unitVector(), length));
    const Quat q = rotlab::quatExp(v);
    const ref::Qt t = quatExpTruth(v);
    auto where = [&] { return "v = " + acc::fmt(v); };
    component.add(ref::maxError(q, t) / std::fmax(1, length), where);
    if (tiny) vector.add(relativeVectorError(q, t), where);
  }
  RecordProperty("worst_error", acc::fmt(component.error));
  EXPECT_LE(component.error, 0x1p-51) << component.where;
  EXPECT_LE(vector.error, 2 * u) << vector.where;
  // Subnormal vectors too.
  const Quat sub = rotlab::quatExp(Vec3(0x1p-1074, 0, 3 * 0x1p-1074));
  EXPECT_EQ(sub.w, 1);
  EXPECT_EQ(sub.x, 0x1p-1074);
  EXPECT_EQ(sub.z, 3 * 0x1p-1074);
}

// exp(0, v) is the quaternion exponential, not a canonical representative:
// past |v| = pi/2 its w is negative, and exp of a full turn's half, pi, is -1.
TEST(QuatExp, IsTheExponentialNotACanonicalRepresentative) {
  const Quat q = rotlab::quatExp(Vec3(0, 0, 2));
  EXPECT_EQ(q.w, std::cos(2.0));
  EXPECT_LT(q.w, 0);
  EXPECT_EQ(q.z, std::sin(2.0));
  const Quat half = rotlab::quatExp(Vec3(kPi, 0, 0));
  EXPECT_EQ(half.w, -1);
  EXPECT_NEAR(half.x, 0, 2 * u);
  // A rotation vector r rotates like exp(r / 2), the canonical one of it.
  ref::Rng rng(36);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 r = ref::round(ref::scale(rng.unitVector(), rng.uniform(0, 12)));
    EXPECT_TRUE(expect::sameBits(rotlab::quatFromRotvec(r), rotlab::canonical(rotlab::quatExp(0.5 * r))))
        << acc::fmt(r);
  }
}

// quatFromRotvec and rotvecFromQuat are written on quatExp and quatLog;
// they are bit for bit the formulas of lie.hpp's header written out.
TEST(QuatExp, RotationVectorConversionsAreTheHeadersFormulasBitForBit) {
  ref::Rng rng(37);
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const double length = n % 3 == 0 ? std::pow(10.0, rng.uniform(-200, 0)) : rng.uniform(0, 4 * kPi);
    const Vec3 v = ref::round(ref::scale(rng.unitVector(), length));
    const double t = rotlab::norm(v), k = std::sin(0.5 * t) / t;
    const Quat written =
        t == 0 ? Quat(1, 0, 0, 0) : rotlab::canonical(Quat(std::cos(0.5 * t), k * v.x, k * v.y, k * v.z));
    ASSERT_TRUE(expect::sameBits(rotlab::quatFromRotvec(v), written)) << acc::fmt(v);
    const Quat q = ref::round(rng.unitQuat());
    const Vec3 r = 2.0 * rotlab::quatLog(rotlab::canonical(q));
    const Vec3 got = rotlab::rotvecFromQuat(q);
    // (rotvecFromQuat then shortens a half-turn vector longer than pi.)
    if (rotlab::norm(r) < kPi - 1e-9) {
      ASSERT_EQ(got, r) << acc::fmt(q);
    }
  }
}

// Random quaternions of any length (log is scale-invariant), near 1, near
// -1 and pure: within two ulps of 1 of the quad truth, scaled by max(1, |log q|)
// (an ulp of pi, like the angles' targets).
TEST(QuatLog, IsAccurateAndScaleInvariant) {
  ref::Rng rng(38);
  acc::Worst worst;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    ref::Qt t = rng.unitQuat();
    if (n % 4 == 1) t = ref::normalize({1, Q(rng.normal() * 1e-10), Q(rng.normal() * 1e-10), Q(rng.normal() * 1e-10)});
    if (n % 4 == 2) t = ref::normalize({-1, Q(rng.normal() * 1e-10), Q(rng.normal() * 1e-10), Q(rng.normal() * 1e-10)});
    if (n % 4 == 3) t.w = Q(rng.normal() * 1e-12);
    const Quat q = ref::round(ref::scale(t, Q(std::ldexp(rng.uniform(0.5, 2), int(rng.uniform(-500, 500))))));
    const Vec3 l = rotlab::quatLog(q);
    const ref::V3 truth = quatLogTruth(q);
    worst.add(acc::vectorErr(ref::maxError(l, truth), truth), [&] { return "q = " + acc::fmt(q); });
    EXPECT_LE(rotlab::norm(l), kPi);
  }
  RecordProperty("worst_scaled_error", acc::fmt(worst.scaled));
  EXPECT_LE(worst.scaled, 0x1p-51) << worst.whereScaled;
}

// log(-q) = (pi - t)(-axis) when log(q) = t axis: they differ by pi along the
// axis, and both double to rotation vectors of the same rotation.
TEST(QuatLog, OfMinusQIsAHalfTurnOfTheHalfAngleAway) {
  ref::Rng rng(39);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = ref::round(rng.unitQuat());
    const Vec3 a = rotlab::quatLog(q), b = rotlab::quatLog(-q);
    const Vec3 axis = rotlab::unit(Vec3(q.x, q.y, q.z));
    EXPECT_LE(maxDiff(a - b, kPi * axis), 8 * u) << acc::fmt(q);
    EXPECT_LE(expect::maxDiffEitherSign(rotlab::quatFromRotvec(2.0 * a), rotlab::quatFromRotvec(2.0 * b)), 8 * u);
  }
}

TEST(QuatLog, InvertsQuatExpWithinHalfAngleOfPi) {
  ref::Rng rng(40);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 v =
        ref::round(ref::scale(rng.unitVector(), n % 2 ? rng.uniform(0, 3.1) : std::pow(10.0, rng.uniform(-15, 0))));
    EXPECT_LE(maxDiff(rotlab::quatLog(rotlab::quatExp(v)), v), 4 * u * std::fmax(1, rotlab::norm(v))) << acc::fmt(v);
  }
}

TEST(QuatLog, OfPlusAndMinusOne) {
  EXPECT_EQ(rotlab::quatLog(Quat(1, 0, 0, 0)), Vec3(0.0));
  EXPECT_EQ(rotlab::quatLog(Quat(3e-300, 0, 0, 0)), Vec3(0.0));
  EXPECT_EQ(rotlab::quatLog(Quat(-1, 0, 0, 0)), Vec3(kPi, 0, 0));
  EXPECT_EQ(rotlab::quatLog(Quat(-1e300, 0, -0.0, 0)), Vec3(kPi, 0, 0));
  EXPECT_EQ(rotlab::quatLog(Quat(0, 0, 2, 0)), Vec3(0, kPi / 2, 0));
}

TEST(QuatExpLog, ValidateTheirArguments) {
  EXPECT_EQ(error(api::quatExp(Vec3(0, kNaN, 0))), "NOT_FINITE quatExp v[1]");
  EXPECT_EQ(error(api::quatExp(Vec3(DBL_MAX, DBL_MAX, 0))), "VECTOR_TOO_LONG quatExp v");
  EXPECT_TRUE(api::quatExp(Vec3(1e308, 1e308, 0)).ok());
  EXPECT_TRUE(api::quatExp(Vec3(0.0)).ok());
  EXPECT_EQ(error(api::quatLog(Quat(0, 0, 0, 0))), "ZERO_QUATERNION quatLog q");
  EXPECT_EQ(error(api::quatLog(Quat(1, 0, kInf, 0))), "NOT_FINITE quatLog q.y");
  EXPECT_TRUE(api::quatLog(Quat(1e-320, 0, 0, -1e-320)).ok());
}

// ---- so3Exp and so3Log ---------------------------------------------------------------

TEST(So3, ExpIsMatrixFromRotvecAndLogIsRotvecFromMatrix) {
  ref::Rng rng(41);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 r = ref::round(ref::scale(rng.unitVector(), rng.uniform(0, 10)));
    const auto e = api::so3Exp(r);
    ASSERT_TRUE(e.ok()) << e.error;
    EXPECT_EQ(e.value, rotlab::matrixFromRotvec(r)) << acc::fmt(r);
    const auto l = api::so3Log(e.value);
    ASSERT_TRUE(l.ok()) << l.error;
    EXPECT_EQ(l.value.rotvec, rotlab::rotvecFromMatrix(e.value));
    EXPECT_LE(rotlab::norm(l.value.rotvec), kPi);
  }
}

TEST(So3, HatIsTheCrossProductMatrix) {
  const rotlab::So3Log l = rotlab::so3Log(ref::round(ref::matrixFromAxisAngle(ref::V3{{1, 2, 2}}, Q(1.2))));
  EXPECT_EQ(l.hat, rotlab::hat(l.rotvec));
  const Vec3 w(0.3, -0.7, 1.1);
  EXPECT_LE(maxDiff(l.hat * w, glm::cross(l.rotvec, w)), 2 * u);
  EXPECT_EQ(rotlab::hat(Vec3(1, 2, 3)), rows({{0, -3, 2}, {3, 0, -1}, {-2, 1, 0}}));
  EXPECT_EQ(rotlab::vee(rotlab::hat(Vec3(1, 2, 3))), Vec3(1, 2, 3));
  EXPECT_TRUE(l.warnings.empty()) << codes(l.warnings);
}

// At a half turn log is two-valued: LOG_HALF_TURN at it and within 1e-7 rad of
// it, not 1e-6 rad away.
TEST(So3, LogWarnsThatAHalfTurnHasTwoLogs) {
  ref::Rng rng(42);
  for (int n = 0; n < 200; ++n) {
    const ref::V3 k = rng.unitVector();
    for (Q t : {ref::kPi, ref::kPi - 1e-12Q, ref::kPi - 5e-8Q}) {
      const rotlab::So3Log l = rotlab::so3Log(ref::round(ref::matrixFromAxisAngle(k, t)));
      EXPECT_EQ(codes(l.warnings), "[LOG_HALF_TURN]") << ref::str(t);
      if (!l.warnings.empty()) EXPECT_EQ(describe(l.warnings[0]), "LOG_HALF_TURN 1e-07");
      expectReadable(l.warnings);
    }
    EXPECT_TRUE(rotlab::so3Log(ref::round(ref::matrixFromAxisAngle(k, ref::kPi - 1e-6Q))).warnings.empty());
  }
  EXPECT_TRUE(rotlab::so3Log(Mat3(1.0)).warnings.empty());
  EXPECT_EQ(rotlab::so3Log(Mat3(1.0)).rotvec, Vec3(0.0));
}

TEST(So3, ValidatesItsArguments) {
  EXPECT_EQ(error(api::so3Exp(Vec3(kInf, 0, 0))), "NOT_FINITE so3Exp r[0]");
  EXPECT_EQ(error(api::so3Exp(Vec3(-DBL_MAX, 0, -DBL_MAX))), "VECTOR_TOO_LONG so3Exp r");
  // A reflection: orthogonal (error 0 within the tolerance 1e-6), determinant -1.
  EXPECT_EQ(error(api::so3Log(rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}))), "NOT_A_ROTATION so3Log m 0 1e-06 -1");
  // Not orthogonal: the error quoted is ||m^T m - I|| of m, beyond the tolerance.
  const Message twice = api::so3Log(Mat3(2.0)).error;
  ASSERT_EQ(twice.code, Code::NOT_A_ROTATION) << twice;
  EXPECT_EQ(twice.texts(), (std::vector<std::string>{"so3Log", "m"}));
  EXPECT_EQ(twice.number(0), rotlab::checkMatrix(Mat3(2.0)).orthogonalityError) << twice;
  EXPECT_GT(twice.number(0), twice.number(1)) << twice;
  EXPECT_EQ(twice.number(1), 1e-6) << twice;
  EXPECT_EQ(twice.number(2), 8) << twice;
  Mat3 m(1.0);
  rotlab::at(m, 0, 1) = kNaN;
  EXPECT_EQ(error(api::so3Log(m)), "NOT_FINITE so3Log m[0][1]");
}

// ---- angularVelocity -----------------------------------------------------------------

// 2 log of the w >= 0 representative, in quad.
ref::V3 rotvecTruth(const ref::Qt& q) { return ref::rotvecFromQuat(q); }
ref::Qt expTruth(const ref::V3& v) {
  const Q t = ref::norm(v);
  if (t == 0) return {1, 0, 0, 0};
  Q s, c;
  sincosq(t, &s, &c);
  return {c, s / t * v[0], s / t * v[1], s / t * v[2]};
}

// q1 = exp(w dt / 2) q0 built in quad from a known w: the result is w to a
// few ulps of |w| dt / dt, compared with the quad evaluation on the rounded
// quaternions; body = R0^T world.
TEST(AngularVelocity, RecoversAConstantAngularVelocityInWorldAndBodyAxes) {
  ref::Rng rng(43);
  acc::Worst world, body, known;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const double dt = std::ldexp(rng.uniform(0.5, 2), int(rng.uniform(-20, 5)));
    const Q turn = n % 3 ? Q(rng.uniform(0, 3.1)) : Q(std::pow(10.0, rng.uniform(-12, -3)));
    const ref::V3 omega = ref::scale(rng.unitVector(), turn / dt);
    const ref::Qt q0t = ref::scale(rng.unitQuat(), Q(rng.uniform(0.5, 3)));
    const ref::Qt q1t = ref::mul(expTruth(ref::scale(omega, Q(dt) / 2)), q0t);
    const Quat q0 = ref::round(q0t), q1 = ref::round(n % 2 ? ref::neg(q1t) : q1t);
    const rotlab::AngularVelocity v = rotlab::angularVelocity(q0, q1, dt);
    const ref::Qt a = ref::normalize(ref::quad(q0)), b = ref::normalize(ref::quad(q1));
    const ref::V3 wt = ref::scale(rotvecTruth(ref::mul(b, ref::conj(a))), 1 / Q(dt));
    const ref::V3 bt = ref::scale(rotvecTruth(ref::mul(ref::conj(a), b)), 1 / Q(dt));
    auto where = [&] { return "q0 = " + acc::fmt(q0) + ", q1 = " + acc::fmt(q1) + ", dt = " + acc::fmt(dt); };
    // Errors in units of the rotation vector (w dt), scaled by max(1, angle).
    world.add(acc::vectorErr(ref::maxError(v.world * dt, ref::scale(wt, Q(dt))), ref::scale(wt, Q(dt))), where);
    body.add(acc::vectorErr(ref::maxError(v.body * dt, ref::scale(bt, Q(dt))), ref::scale(bt, Q(dt))), where);
    known.add(ref::maxError(v.world * dt, ref::scale(omega, Q(dt))), where);
    // body = R0^T world, in units of the rotation vector.
    EXPECT_LE(ref::maxError(v.body * dt, ref::mul(ref::transpose(ref::matrixFromQuat(a)), ref::quad(v.world * dt))),
              8 * u * std::fmax(1, double(turn)))
        << where();
    EXPECT_NEAR(v.angle, double(turn), 1e-14) << where();
    EXPECT_TRUE(v.warnings.empty()) << where() << codes(v.warnings);
  }
  RecordProperty("worst_scaled_error", acc::fmt(world.scaled));
  EXPECT_LE(world.scaled, 0x1p-51) << world.whereScaled;
  EXPECT_LE(body.scaled, 0x1p-51) << body.whereScaled;
  // Against the w the quaternions were made from (their rounding included).
  EXPECT_LE(known.error, 2e-15) << known.where;
}

TEST(AngularVelocity, TakesTheShorterArcWhateverTheSigns) {
  const Quat q0 = rotlab::quatFromAxisAngle(Vec3(1, 2, 2), 0.4);
  // q1 is q0 turned by 1.5 pi about z: the shorter way is -0.5 pi.
  const Quat q1 = rotlab::multiply(Quat(std::cos(0.75 * kPi), 0, 0, std::sin(0.75 * kPi)), q0);
  const rotlab::AngularVelocity v = rotlab::angularVelocity(q0, q1, 0.5);
  EXPECT_LE(maxDiff(v.world, Vec3(0, 0, -kPi)), 8 * u);
  EXPECT_NEAR(v.angle, kPi / 2, 4 * u);
  for (const auto& [a, b] : {std::pair{-q0, q1}, std::pair{q0, -q1}, std::pair{-q0, -q1}}) {
    const rotlab::AngularVelocity w = rotlab::angularVelocity(a, b, 0.5);
    EXPECT_EQ(w.world, v.world);
    EXPECT_EQ(w.body, v.body);
  }
  // The same orientation twice: exactly no motion; and nearly, for another
  // multiple of q0 (whose normalisation rounds differently).
  const rotlab::AngularVelocity still = rotlab::angularVelocity(q0, q0, 1e-3);
  EXPECT_EQ(still.world, Vec3(0.0));
  EXPECT_EQ(still.body, Vec3(0.0));
  EXPECT_EQ(still.angle, 0);
  EXPECT_LE(rotlab::norm(rotlab::angularVelocity(q0, 3.0 * q0, 1e-3).world), 1e-12);
}

// Half a turn apart the direction of turning is ambiguous: VELOCITY_HALF_TURN at and
// within 1e-7 rad of it, none 1e-6 rad away.
TEST(AngularVelocity, WarnsWhenTheSamplesAreAHalfTurnApart) {
  ref::Rng rng(44);
  for (int n = 0; n < 200; ++n) {
    const ref::Qt q0 = rng.unitQuat();
    const ref::V3 k = rng.unitVector();
    for (Q t : {ref::kPi, ref::kPi - 1e-12Q, ref::kPi - 5e-8Q}) {
      const Quat q1 = ref::round(ref::mul(ref::quatFromAxisAngle(k, t), q0));
      const rotlab::AngularVelocity v = rotlab::angularVelocity(ref::round(q0), q1, 0.1);
      EXPECT_EQ(codes(v.warnings), "[VELOCITY_HALF_TURN]") << ref::str(t);
      if (!v.warnings.empty()) EXPECT_EQ(describe(v.warnings[0]), "VELOCITY_HALF_TURN 1e-07");
      EXPECT_LE(rotlab::norm(v.world) * 0.1, kPi * (1 + 2 * u));
      expectReadable(v.warnings);
    }
    const Quat far = ref::round(ref::mul(ref::quatFromAxisAngle(k, ref::kPi - 1e-6Q), q0));
    EXPECT_TRUE(rotlab::angularVelocity(ref::round(q0), far, 0.1).warnings.empty());
  }
}

TEST(AngularVelocity, ValidatesItsArguments) {
  const Quat q(1, 0, 0, 0), r(0.8, 0.6, 0, 0);
  EXPECT_EQ(error(api::angularVelocity(q, r, 0)), "NOT_POSITIVE angularVelocity dt 0");
  // -0 is quoted as a zero (the sentence writes it "0").
  const Message minusZero = api::angularVelocity(q, r, -0.0).error;
  EXPECT_EQ(minusZero.code, Code::NOT_POSITIVE) << minusZero;
  EXPECT_EQ(minusZero.texts(), (std::vector<std::string>{"angularVelocity", "dt"}));
  ASSERT_EQ(minusZero.count(), 1);
  EXPECT_EQ(minusZero.number(0), 0);
  EXPECT_EQ(error(api::angularVelocity(q, r, -2)), "NOT_POSITIVE angularVelocity dt -2");
  EXPECT_EQ(error(api::angularVelocity(q, r, kNaN)), "NOT_FINITE angularVelocity dt");
  EXPECT_EQ(error(api::angularVelocity(q, r, kInf)), "NOT_FINITE angularVelocity dt");
  EXPECT_EQ(error(api::angularVelocity(q, r, -kInf)), "NOT_FINITE angularVelocity dt");
  EXPECT_EQ(error(api::angularVelocity(Quat(0, 0, 0, 0), r, 1)), "ZERO_QUATERNION angularVelocity q0");
  EXPECT_EQ(error(api::angularVelocity(q, Quat(1, kNaN, 0, 0), 1)), "NOT_FINITE angularVelocity q1.x");
  // A subnormal time step: the velocity is beyond double range.
  EXPECT_EQ(error(api::angularVelocity(q, r, 1e-320)), "RESULT_OVERFLOW angularVelocity");
  EXPECT_TRUE(api::angularVelocity(q, q, 1e-320).ok());
  EXPECT_TRUE(api::angularVelocity(Quat(1e300, 0, 0, 1e300), Quat(1e-300, 1e-300, 0, 0), 1e300).ok());
}

// ---- swingTwist ----------------------------------------------------------------------

// The decomposition in quad on the double inputs (see lecture.hpp).
struct SwingTwistTruth {
  ref::Qt swing, twist;
  Q twistAngle, n;  // n = |(w, v.d)|, the distance from the singularity
};
SwingTwistTruth swingTwistTruth(const Quat& q0, const Vec3& axis) {
  const ref::Qt q = ref::normalize(ref::quad(q0));
  const ref::V3 d = ref::normalize(ref::quad(axis));
  Q w = q.w, p = ref::dot(ref::V3{{q.x, q.y, q.z}}, d);
  if (w < 0 || (w == 0 && p < 0)) w = -w, p = -p;
  SwingTwistTruth t;
  t.n = hypotq(w, p);
  t.twistAngle = 2 * atan2q(p, w);
  t.twist = {w / t.n, p / t.n * d[0], p / t.n * d[1], p / t.n * d[2]};
  t.swing = ref::mul(q, ref::conj(t.twist));
  return t;
}
Vec3 vectorPart(const Quat& q) { return {q.x, q.y, q.z}; }

// Random q of any length and sign and any axis length: q / |q| = swing twist
// to three ulps (a product of two rounded unit quaternions), swing
// perpendicular to the axis to two ulps and twist along it to one,
// angles in range; and the parts within 2 ulps of the quad decomposition
// times its condition 1 / |(w, v.d)|.
TEST(SwingTwist, SplitsQIntoASwingPerpendicularToTheAxisAndATwistAboutIt) {
  ref::Rng rng(45);
  acc::Worst recompose, perpendicular, along, parts;
  for (int n = 0; n < acc::kRandomCases; ++n) {
    const Quat q =
        ref::round(ref::scale(rng.unitQuat(), Q(std::ldexp(rng.uniform(0.5, 2), int(rng.uniform(-300, 300))))));
    const Vec3 axis = ref::round(ref::scale(rng.unitVector(), Q(std::ldexp(1.3, int(rng.uniform(-300, 300))))));
    const rotlab::SwingTwist st = rotlab::swingTwist(q, axis);
    const SwingTwistTruth t = swingTwistTruth(q, axis);
    const Vec3 d = rotlab::unit(axis);
    auto where = [&] { return "q = " + acc::fmt(q) + ", axis = " + acc::fmt(axis); };
    recompose.add(ref::maxError(rotlab::multiply(st.swing, st.twist), ref::normalize(ref::quad(q))), where);
    perpendicular.add(std::fabs(glm::dot(vectorPart(st.swing), d)), where);
    along.add(rotlab::norm(glm::cross(vectorPart(st.twist), d)), where);
    parts.add(double(t.n) * std::fmax(ref::maxError(st.twist, t.twist), ref::maxError(st.swing, t.swing)), where);
    parts.add(double(t.n) * ref::angleError(st.twistAngle, t.twistAngle), where);
    EXPECT_GE(st.twist.w, 0) << where();
    EXPECT_GT(st.twistAngle, -kPi) << where();
    EXPECT_LE(st.twistAngle, kPi) << where();
    EXPECT_GE(st.swingAngle, 0) << where();
    EXPECT_LE(st.swingAngle, kPi) << where();
    EXPECT_NEAR(rotlab::norm(st.swing), 1, 2 * 0x1p-52);
    EXPECT_NEAR(rotlab::norm(st.twist), 1, 2 * 0x1p-52);
    if (t.n > 1e-6) {
      EXPECT_TRUE(st.warnings.empty()) << where() << codes(st.warnings);
    }
  }
  RecordProperty("worst_recomposition_error", acc::fmt(recompose.error));
  EXPECT_LE(recompose.error, 3 * 0x1p-52) << recompose.where;
  EXPECT_LE(perpendicular.error, 0x1p-51) << perpendicular.where;
  EXPECT_LE(along.error, 0x1p-52) << along.where;
  EXPECT_LE(parts.error, 0x1p-51) << parts.where;
}

TEST(SwingTwist, APureTwistHasNoSwingAndAPureSwingNoTwist) {
  const Vec3 d(0, 0, 2);
  const rotlab::SwingTwist twist = rotlab::swingTwist(rotlab::quatFromAxisAngle(d, 1.25), d);
  EXPECT_LE(maxDiff(twist.swing, Quat(1, 0, 0, 0)), 2 * u);
  EXPECT_NEAR(twist.twistAngle, 1.25, 4 * u);
  EXPECT_EQ(twist.swingAngle, 0);
  const rotlab::SwingTwist swing = rotlab::swingTwist(rotlab::quatFromAxisAngle(Vec3(1, 1, 0), 2), d);
  EXPECT_TRUE(expect::sameBits(swing.twist, Quat(1, 0, 0, 0)));
  EXPECT_EQ(swing.twistAngle, 0);
  EXPECT_NEAR(swing.swingAngle, 2, 4 * u);
  EXPECT_TRUE(expect::sameBits(rotlab::swingTwist(Quat(1, 0, 0, 0), d).twist, Quat(1, 0, 0, 0)));
}

// The twist angle is signed about the axis as given and falls in (-pi, pi]:
// a half twist is +pi, whichever way the axis points.
TEST(SwingTwist, TwistAngleIsSignedAboutTheAxisInMinusPiToPi) {
  const ref::V3 k{{0.36, 0.48, 0.8}};
  for (Q phi : {-3.0Q, -1.0Q, -1e-9Q, 1e-9Q, 0.5Q, 3.0Q}) {
    const Quat q = ref::round(ref::quatFromAxisAngle(k, phi));
    const Vec3 d = ref::round(k);
    EXPECT_NEAR(rotlab::swingTwist(q, d).twistAngle, double(phi), 1e-15) << ref::str(phi);
    EXPECT_NEAR(rotlab::swingTwist(q, -d).twistAngle, -double(phi), 1e-15) << ref::str(phi);
    EXPECT_NEAR(rotlab::swingTwist(-q, d).twistAngle, double(phi), 1e-15) << ref::str(phi);
  }
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, -3, 0), Vec3(0, 0, 1)})
    for (const Quat& q : {Quat(0, 1, 0, 0), Quat(0, 0, -1, 0), Quat(0, 0, 0, 1)}) {
      if (glm::dot(vectorPart(q), d) == 0) continue;
      const rotlab::SwingTwist st = rotlab::swingTwist(q, d);
      EXPECT_EQ(st.twistAngle, kPi) << acc::fmt(q) << " about " << acc::fmt(d);
      EXPECT_EQ(st.twist.w, 0);
      EXPECT_LE(maxDiff(rotlab::multiply(st.swing, st.twist), q), 0) << acc::fmt(st.swing);
    }
}

// Singular when the swing is a half turn: w and v.d are then exactly 0 (for
// a quad rotation rounded to double, when the axis is a coordinate axis)
// and every twist fits: twist = identity, swing = q, TWIST_UNDEFINED.
TEST(SwingTwist, IsUndefinedExactlyWhenTheSwingIsAHalfTurn) {
  ref::Rng rng(46);
  for (int n = 0; n < 600; ++n) {
    const int k = n % 3;
    ref::V3 d{{0, 0, 0}};
    d[k] = n % 2 ? 1 : -1;
    const Q alpha = Q(rng.uniform(-kPi, kPi)), phi = Q(rng.uniform(-kPi, kPi));
    ref::V3 s{{0, 0, 0}};
    s[(k + 1) % 3] = cosq(alpha), s[(k + 2) % 3] = sinq(alpha);
    const Quat q = ref::round(ref::mul(ref::quatFromAxisAngle(s, ref::kPi), ref::quatFromAxisAngle(d, phi)));
    ASSERT_EQ(q.w, 0);
    const rotlab::SwingTwist st = rotlab::swingTwist(q, ref::round(d));
    EXPECT_EQ(codes(st.warnings), "[TWIST_UNDEFINED]") << acc::fmt(q);
    EXPECT_TRUE(expect::sameBits(st.twist, Quat(1, 0, 0, 0)));
    EXPECT_EQ(st.twistAngle, 0);
    EXPECT_EQ(st.swingAngle, kPi);
    EXPECT_LE(maxDiff(st.swing, rotlab::normalized(q)), 0);
    expectReadable(st.warnings);
  }
}

// 1e-9 rad before and after the half-turn swing, |(w, v.d)| is about 5e-10:
// still q = swing twist to three ulps and swing perpendicular to the axis, and
// the twist within a few ulps of the quad decomposition of the same double q
// times the condition 1 / |(w, v.d)|, here about 1e-6 -- the price of the
// singularity, which TWIST_NEAR_UNDEFINED says.
TEST(SwingTwist, BesideTheSingularityItStaysAccurateToItsCondition) {
  ref::Rng rng(47);
  acc::Worst recompose, scaledTwist;
  for (int n = 0; n < 2000; ++n) {
    const ref::V3 d = rng.unitVector(), s = rng.perpendicularTo(d);
    const Q swingAngle = ref::kPi + (n % 2 ? 1e-9Q : -1e-9Q);
    const Q phi = Q(rng.uniform(-3.1, 3.1));
    const Quat q = ref::round(ref::mul(ref::quatFromAxisAngle(s, swingAngle), ref::quatFromAxisAngle(d, phi)));
    const Vec3 axis = ref::round(d);
    const rotlab::SwingTwist st = rotlab::swingTwist(q, axis);
    const SwingTwistTruth t = swingTwistTruth(q, axis);
    auto where = [&] { return "q = " + acc::fmt(q) + ", axis = " + acc::fmt(axis); };
    ASSERT_EQ(codes(st.warnings), "[TWIST_NEAR_UNDEFINED]") << where();
    // The tolerance, and the sensitivity of the twist angle to a change of
    // q by 1e-16: 2e-16 / |(w, v.d)|.
    EXPECT_EQ(st.warnings[0].number(0), 1e-7) << st.warnings[0];
    EXPECT_NEAR(st.warnings[0].number(1) * double(t.n), 2e-16, 1e-21) << where() << " " << st.warnings[0];
    recompose.add(ref::maxError(rotlab::multiply(st.swing, st.twist), ref::normalize(ref::quad(q))), where);
    scaledTwist.add(double(t.n) * ref::angleError(st.twistAngle, t.twistAngle), where);
    EXPECT_LE(std::fabs(glm::dot(vectorPart(st.swing), rotlab::unit(axis))), 0x1p-51) << where();
    // Against the constructed twist: rounding q to double moves w and v.d
    // by an ulp, which turns the twist by about 2u / 5e-10.
    EXPECT_LE(ref::angleError(st.twistAngle, phi), 2e-6) << where();
    EXPECT_NEAR(st.swingAngle, kPi - 1e-9, 1e-12) << where();
    expectReadable(st.warnings);
  }
  EXPECT_LE(recompose.error, 3 * 0x1p-52) << recompose.where;
  EXPECT_LE(scaledTwist.error, 4 * u) << scaledTwist.where;
  // 1e-6 rad away: no warning.
  const Quat q = rotlab::multiply(rotlab::quatFromAxisAngle(Vec3(1, 0, 0), kPi - 1e-6),
                                  rotlab::quatFromAxisAngle(Vec3(0, 0, 1), 1));
  EXPECT_TRUE(rotlab::swingTwist(q, Vec3(0, 0, 1)).warnings.empty());
}

TEST(SwingTwist, ValidatesItsArguments) {
  EXPECT_EQ(error(api::swingTwist(Quat(1, 0, 0, 0), Vec3(0.0))), "ZERO_DIRECTION swingTwist axis");
  EXPECT_EQ(error(api::swingTwist(Quat(1, 0, 0, 0), Vec3(0, kNaN, 1))), "NOT_FINITE swingTwist axis[1]");
  EXPECT_EQ(error(api::swingTwist(Quat(0, 0, 0, 0), Vec3(0, 0, 1))), "ZERO_QUATERNION swingTwist q");
  const auto r = api::swingTwist(Quat(1e300, 1e300, 1e300, 1e300), Vec3(1e-300, 0, 0));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.value.twistAngle, kPi / 2, 4 * u);
}

// ---- rotvecLerp ----------------------------------------------------------------------

TEST(RotvecLerp, ComponentWiseIsTheLinearFormula) {
  ref::Rng rng(48);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 r0 = ref::round(ref::scale(rng.unitVector(), rng.uniform(0, 7)));
    const Vec3 r1 = ref::round(ref::scale(rng.unitVector(), rng.uniform(0, 7)));
    const double t = rng.uniform(-1, 2);
    EXPECT_EQ(rotlab::rotvecLerp(r0, r1, t).componentWise, (1 - t) * r0 + t * r1);
    EXPECT_EQ(rotlab::rotvecLerp(r0, r1, 0).componentWise, r0);
    EXPECT_EQ(rotlab::rotvecLerp(r0, r1, 1).componentWise, r1);
  }
}

// exp(t log(R1 R0^T)) R0 is interpolate's 'rotvec-offset' R0 exp(t log(R0^T R1))
// written in fixed axes; it turns at a constant rate along the shorter arc,
// from R0 to R1, and is within 6 ulps (scaled by max(1, |r|)) of its quad
// evaluation: a chain of five rounded steps (two products, two logs, an exp).
TEST(RotvecLerp, OffsetTurnsAtAConstantRateFromR0ToR1AlongTheShorterArc) {
  ref::Rng rng(49);
  acc::Worst worst;
  const rotlab::EulerSeq seq = *rotlab::parseEulerSeq("XYZ");
  for (int n = 0; n < 1000; ++n) {
    const Vec3 r0 = ref::round(ref::scale(rng.unitVector(), rng.uniform(0, 3)));
    const Vec3 r1 = ref::round(ref::scale(rng.unitVector(), rng.uniform(0, 9)));
    const Quat q0 = rotlab::quatFromRotvec(r0), q1 = rotlab::quatFromRotvec(r1);
    const double total = rotlab::axisAngleFromQuat(rotlab::multiply(rotlab::conjugate(q0), q1)).angle;
    Quat previous = q0;
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      const Vec3 offset = rotlab::rotvecLerp(r0, r1, t).offset;
      const Quat q = rotlab::quatFromRotvec(offset);
      EXPECT_LE(rotlab::norm(offset), kPi);
      EXPECT_LE(maxDiff(rotlab::matrixFromRotvec(offset),
                        rotlab::interpolate(rotlab::Method::RotvecOffset, q0, q1, t, seq).matrix),
                2e-15);
      if (k > 0) {
        EXPECT_NEAR(rotlab::axisAngleFromQuat(rotlab::multiply(rotlab::conjugate(previous), q)).angle, total / 10,
                    1e-14);
      }
      previous = q;
      // Quad: the same formula, exp(t log(q1 q0*)) q0.
      const ref::Qt a = ref::quatFromRotvec(ref::quad(r0)), b = ref::quatFromRotvec(ref::quad(r1));
      const ref::V3 step = ref::rotvecFromQuat(ref::mul(b, ref::conj(a)));
      const ref::V3 truth = ref::rotvecFromQuat(ref::mul(ref::quatFromRotvec(ref::scale(step, Q(t))), a));
      if (std::fabs(double(ref::norm(truth)) - kPi) > 1e-6)  // away from the sign flip of a half turn
        worst.add(acc::vectorErr(ref::maxError(offset, truth), truth),
                  [&] { return acc::fmt(r0) + " " + acc::fmt(r1); });
    }
    EXPECT_LE(maxDiff(rotlab::rotvecLerp(r0, r1, 0).offset, r0), 8 * u) << acc::fmt(r0);
    EXPECT_LE(expect::maxDiffEitherSign(rotlab::quatFromRotvec(rotlab::rotvecLerp(r0, r1, 1).offset), q1), 8 * u);
  }
  RecordProperty("worst_scaled_error", acc::fmt(worst.scaled));
  EXPECT_LE(worst.scaled, 6 * 0x1p-52) << worst.whereScaled;
}

TEST(RotvecLerp, ValidatesItsArguments) {
  EXPECT_EQ(error(api::rotvecLerp(Vec3(0.0), Vec3(1, 0, 0), kNaN)), "NOT_FINITE rotvecLerp t");
  EXPECT_EQ(error(api::rotvecLerp(Vec3(0, 0, kInf), Vec3(1, 0, 0), 0)), "NOT_FINITE rotvecLerp r0[2]");
  EXPECT_EQ(error(api::rotvecLerp(Vec3(0.0), Vec3(DBL_MAX, DBL_MAX, 0), 0.5)), "VECTOR_TOO_LONG rotvecLerp r1");
  EXPECT_EQ(error(api::rotvecLerp(Vec3(1e300, 0, 0), Vec3(-1e300, 0, 0), 1e10)), "RESULT_OVERFLOW rotvecLerp");
  EXPECT_TRUE(api::rotvecLerp(Vec3(1e300, 0, 0), Vec3(-1e300, 0, 0), 0.25).ok());
}

}  // namespace
