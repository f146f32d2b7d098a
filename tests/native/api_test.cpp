// api/api.hpp: the validated layer. Every function rejects what the contract
// calls bad input (NaN, +-Infinity, a zero quaternion, a zero axis or
// vector where a direction is needed, a matrix that is not a rotation or is
// a reflection, an unknown sequence or method) with a message whose code says
// what is wrong and whose params name the function and the argument, with
// numbers (never NaN) for what its sentence quotes; and accepts everything
// else. (The text parsers are tested in parse_test.cpp.)
#include "api/api.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "expect.hpp"
#include "message.hpp"
#include "rotlab/quaternion.hpp"

namespace {

namespace api = rotlab::api;
using expect::describe;
using expect::maxDiff;
using expect::rows;
using rotlab::Code;
using rotlab::Mat3;
using rotlab::Message;
using rotlab::Quat;
using rotlab::RotationInput;
using rotlab::Vec3;

// ---- a table of every function and its arguments ---------------------------------------

// Valid arguments; a test corrupts one of them.
struct Args {
  Quat q0{0.5, 0.5, 0.5, 0.5}, q1{0.8, 0, 0.6, 0};
  Vec3 v0{1, 2, 3}, v1{0, 1, 0};
  Mat3 m = rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}});
  double x = 0.3;
  std::string seq = "XYZ", report = "zyz", method = "slerp";
};

enum class Slot { Q0, Q1, V0, V1, M, X, Seq, Report, Method };
// What the contract asks of the argument: finite only, a rotation (a
// non-zero quaternion, a rotation matrix), or a direction (a non-zero vector).
enum class Need { Finite, Rotation, Direction, Name };

struct Param {
  Slot slot;
  const char* name;  // as the message must name it
  Need need;
};

struct Function {
  std::string name;
  std::vector<Param> params;
  std::function<Message(const Args&)> call;  // the error, code None on success
};

template <typename T>
Message error(const rotlab::Result<T>& r) {
  return r.error;
}

RotationInput input(RotationInput::Kind kind, const Args& a) {
  RotationInput in{kind};
  in.matrix = a.m;
  in.quat = a.q0;
  in.vec = a.v0;
  in.angle = a.x;
  return in;
}

std::vector<Function> functions() {
  using K = RotationInput::Kind;
  const Param q{Slot::Q0, "q", Need::Rotation}, m{Slot::M, "m", Need::Rotation}, seq{Slot::Seq, "seq", Need::Name},
      angles{Slot::V0, "angles", Need::Finite}, axis{Slot::V0, "axis", Need::Direction},
      angle{Slot::X, "angle", Need::Finite}, v{Slot::V0, "v", Need::Finite}, q0{Slot::Q0, "q0", Need::Rotation},
      q1{Slot::Q1, "q1", Need::Rotation}, t{Slot::X, "t", Need::Finite}, method{Slot::Method, "method", Need::Name},
      report{Slot::Report, "options.seq", Need::Name};
  return {
      {"matrixFromQuat", {q}, [](const Args& a) { return error(api::matrixFromQuat(a.q0)); }},
      {"quatFromMatrix", {m}, [](const Args& a) { return error(api::quatFromMatrix(a.m)); }},
      {"matrixFromEuler", {seq, angles}, [](const Args& a) { return error(api::matrixFromEuler(a.seq, a.v0)); }},
      {"eulerFromMatrix", {m, seq}, [](const Args& a) { return error(api::eulerFromMatrix(a.m, a.seq)); }},
      {"quatFromEuler", {seq, angles}, [](const Args& a) { return error(api::quatFromEuler(a.seq, a.v0)); }},
      {"eulerFromQuat", {q, seq}, [](const Args& a) { return error(api::eulerFromQuat(a.q0, a.seq)); }},
      {"matrixFromAxisAngle", {axis, angle}, [](const Args& a) { return error(api::matrixFromAxisAngle(a.v0, a.x)); }},
      {"axisAngleFromMatrix", {m}, [](const Args& a) { return error(api::axisAngleFromMatrix(a.m)); }},
      {"quatFromAxisAngle", {axis, angle}, [](const Args& a) { return error(api::quatFromAxisAngle(a.v0, a.x)); }},
      {"axisAngleFromQuat", {q}, [](const Args& a) { return error(api::axisAngleFromQuat(a.q0)); }},
      {"quatFromRotvec", {v}, [](const Args& a) { return error(api::quatFromRotvec(a.v0)); }},
      {"rotvecFromQuat", {q}, [](const Args& a) { return error(api::rotvecFromQuat(a.q0)); }},
      {"matrixFromRotvec", {v}, [](const Args& a) { return error(api::matrixFromRotvec(a.v0)); }},
      {"rotvecFromMatrix", {m}, [](const Args& a) { return error(api::rotvecFromMatrix(a.m)); }},
      {"rotateVector",
       {q, {Slot::V1, "v", Need::Finite}},
       [](const Args& a) { return error(api::rotateVector(a.q0, a.v1)); }},
      {"quatMultiply",
       {{Slot::Q0, "a", Need::Finite}, {Slot::Q1, "b", Need::Finite}},
       [](const Args& a) { return error(api::quatMultiply(a.q0, a.q1)); }},
      {"quatConjugate", {{Slot::Q0, "q", Need::Finite}}, [](const Args& a) { return error(api::quatConjugate(a.q0)); }},
      {"quatInverse", {q}, [](const Args& a) { return error(api::quatInverse(a.q0)); }},
      {"quatNormalize", {q}, [](const Args& a) { return error(api::quatNormalize(a.q0)); }},
      {"rotationBetween",
       {{Slot::V0, "a", Need::Direction}, {Slot::V1, "b", Need::Direction}},
       [](const Args& a) { return error(api::rotationBetween(a.v0, a.v1)); }},
      {"rodrigues",
       {axis, angle, {Slot::V1, "v", Need::Finite}},
       [](const Args& a) { return error(api::rodrigues(a.v0, a.x, a.v1)); }},
      {"checkMatrix", {{Slot::M, "m", Need::Finite}}, [](const Args& a) { return error(api::checkMatrix(a.m)); }},
      {"nearestRotation",
       {{Slot::M, "m", Need::Finite}},
       [](const Args& a) { return error(api::nearestRotation(a.m)); }},
      {"slerp", {q0, q1, t}, [](const Args& a) { return error(api::slerp(a.q0, a.q1, a.x)); }},
      {"nlerp", {q0, q1, t}, [](const Args& a) { return error(api::nlerp(a.q0, a.q1, a.x)); }},
      {"interpolate",
       {method, q0, q1, t, seq},
       [](const Args& a) { return error(api::interpolate(a.method, a.q0, a.q1, a.x, a.seq)); }},
      {"interpolationCurve",
       {method, q0, q1, {Slot::Seq, "options.seq", Need::Name}, {Slot::V0, "options.point", Need::Finite}},
       [](const Args& a) { return error(api::interpolationCurve(a.method, a.q0, a.q1, 5, a.seq, false, a.v0)); }},
      {"rodriguesSteps",
       {axis, angle, {Slot::V1, "v", Need::Finite}},
       [](const Args& a) { return error(api::rodriguesSteps(a.v0, a.x, a.v1)); }},
      {"objectToWorld",
       {{Slot::Q0, "r", Need::Rotation}, {Slot::V0, "t", Need::Finite}, {Slot::V1, "p", Need::Finite}},
       [](const Args& a) { return error(api::objectToWorld(a.q0, a.v0, a.v1)); }},
      {"worldToObject",
       {{Slot::Q0, "r", Need::Rotation}, {Slot::V0, "t", Need::Finite}, {Slot::V1, "p", Need::Finite}},
       [](const Args& a) { return error(api::worldToObject(a.q0, a.v0, a.v1)); }},
      {"analyze",
       {{Slot::M, "input.matrix", Need::Finite}, report},
       [](const Args& a) { return error(api::analyze(input(K::Matrix, a), a.seq, a.report)); }},
      {"analyze",
       {{Slot::Q0, "input.quat", Need::Rotation}, report},
       [](const Args& a) { return error(api::analyze(input(K::Quat, a), a.seq, a.report)); }},
      {"analyze",
       {{Slot::Seq, "input.euler.seq", Need::Name}, {Slot::V0, "input.euler.angles", Need::Finite}, report},
       [](const Args& a) { return error(api::analyze(input(K::Euler, a), a.seq, a.report)); }},
      {"analyze",
       {{Slot::V0, "input.axisAngle.axis", Need::Direction}, {Slot::X, "input.axisAngle.angle", Need::Finite}, report},
       [](const Args& a) { return error(api::analyze(input(K::AxisAngle, a), a.seq, a.report)); }},
      {"analyze",
       {{Slot::V0, "input.rotvec", Need::Finite}, report},
       [](const Args& a) { return error(api::analyze(input(K::Rotvec, a), a.seq, a.report)); }},
  };
}

// A test name for each row: the function, and for analyze the input kind.
std::string rowName(const Function& f) {
  if (f.name != "analyze") return f.name;
  const std::string first = f.params[0].name;  // input.<kind>...
  std::string kind = first.substr(6, first.find('.', 6) - 6);
  kind[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(kind[0])));
  return "analyze" + kind;
}

// The corruptions of one argument, each with the message it must give: its
// code, and its texts after the function's name (the argument's name, and a
// value as typed). Its numbers are checked by `numbers`, given the message
// and the corrupted arguments; without it the message must carry none.
struct Corruption {
  std::string what;  // for the failure message
  Code code;
  std::vector<std::string> texts;
  std::function<void(Args&)> apply;
  std::function<void(const Message&, const Args&)> numbers = nullptr;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();

std::vector<Corruption> nonFinite(const Param& p) {
  std::vector<Corruption> out;
  const std::string n = p.name;
  for (double bad : {kNaN, kInf, -kInf}) {
    const std::string b = std::isnan(bad) ? "NaN" : bad > 0 ? "Infinity" : "-Infinity";
    switch (p.slot) {
      case Slot::Q0:
      case Slot::Q1:
        for (int c = 0; c < 4; ++c) {
          const std::string comp = std::string(1, "wxyz"[c]);
          out.push_back({n + "." + comp + " = " + b, Code::NOT_FINITE, {n + "." + comp}, [=](Args& a) {
                           Quat& q = p.slot == Slot::Q0 ? a.q0 : a.q1;
                           (c == 0 ? q.w : c == 1 ? q.x : c == 2 ? q.y : q.z) = bad;
                         }});
        }
        break;
      case Slot::V0:
      case Slot::V1:
        for (int i = 0; i < 3; ++i) {
          const std::string e = n + "[" + std::to_string(i) + "]";
          out.push_back(
              {e + " = " + b, Code::NOT_FINITE, {e}, [=](Args& a) { (p.slot == Slot::V0 ? a.v0 : a.v1)[i] = bad; }});
        }
        break;
      case Slot::M:
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            // Row-major naming: m[i][j] is row i, column j.
            const std::string e = n + "[" + std::to_string(i) + "][" + std::to_string(j) + "]";
            out.push_back({e + " = " + b, Code::NOT_FINITE, {e}, [=](Args& a) { rotlab::at(a.m, i, j) = bad; }});
          }
        break;
      case Slot::X:
        out.push_back({n + " = " + b, Code::NOT_FINITE, {n}, [=](Args& a) { a.x = bad; }});
        break;
      default:
        break;
    }
  }
  return out;
}

class ApiValidation : public ::testing::TestWithParam<Function> {
 protected:
  const Function& f = GetParam();

  void expectRejected(const Corruption& c) {
    Args a;
    c.apply(a);
    const Message e = f.call(a);
    ASSERT_TRUE(e) << f.name << " accepted " << c.what;
    EXPECT_EQ(rotlab::codeName(e.code), rotlab::codeName(c.code)) << "for " << c.what << ": " << e;
    std::vector<std::string> texts{f.name};
    texts.insert(texts.end(), c.texts.begin(), c.texts.end());
    EXPECT_EQ(e.texts(), texts) << "for " << c.what << " the message does not name the function and " << c.texts[0]
                                << ": " << e;
    for (int i = 0; i < e.count(); ++i) EXPECT_FALSE(std::isnan(e.number(i))) << "for " << c.what << ": " << e;
    if (c.numbers)
      c.numbers(e, a);
    else
      EXPECT_EQ(e.count(), 0) << "for " << c.what << ": " << e;
  }
  void expectAccepted(const std::string& what, const std::function<void(Args&)>& apply) {
    Args a;
    apply(a);
    EXPECT_EQ(describe(f.call(a)), "None") << f.name << " rejected " << what;
  }
};

TEST_P(ApiValidation, AcceptsValidArguments) { EXPECT_EQ(describe(f.call(Args{})), "None"); }

TEST_P(ApiValidation, RejectsNaNAndInfinityNamingTheArgument) {
  for (const Param& p : f.params)
    for (const Corruption& c : nonFinite(p)) expectRejected(c);
}

TEST_P(ApiValidation, RejectsAZeroQuaternionOrVectorWhereOneIsNeeded) {
  for (const Param& p : f.params) {
    if (p.need == Need::Rotation && (p.slot == Slot::Q0 || p.slot == Slot::Q1))
      expectRejected({std::string(p.name) + " = 0", Code::ZERO_QUATERNION, {p.name}, [&](Args& a) {
                        (p.slot == Slot::Q0 ? a.q0 : a.q1) = Quat(0, 0, 0, 0);
                      }});
    if (p.need == Need::Direction)
      expectRejected({std::string(p.name) + " = 0", Code::ZERO_DIRECTION, {p.name}, [&](Args& a) {
                        (p.slot == Slot::V0 ? a.v0 : a.v1) = Vec3(0.0);
                      }});
  }
}

TEST_P(ApiValidation, AcceptsZeroWhereTheContractAllowsIt) {
  // The raw algebra takes any quaternion; a vector to rotate or a rotation
  // vector may be zero; negative zeros are zeros.
  for (const Param& p : f.params) {
    if (p.need == Need::Finite && (p.slot == Slot::Q0 || p.slot == Slot::Q1))
      expectAccepted(std::string(p.name) + " = 0",
                     [&](Args& a) { (p.slot == Slot::Q0 ? a.q0 : a.q1) = Quat(0, 0, 0, 0); });
    if (p.need == Need::Finite && (p.slot == Slot::V0 || p.slot == Slot::V1))
      expectAccepted(std::string(p.name) + " = 0", [&](Args& a) { (p.slot == Slot::V0 ? a.v0 : a.v1) = Vec3(-0.0); });
    if (p.need == Need::Rotation && p.slot == Slot::Q0)
      expectAccepted(std::string(p.name) + " not unit", [&](Args& a) { a.q0 = Quat(0, 0, -1e-200, 0); });
    if (p.need == Need::Direction)
      expectAccepted(std::string(p.name) + " tiny",
                     [&](Args& a) { (p.slot == Slot::V0 ? a.v0 : a.v1) = Vec3(0, 1e-300, 0); });
  }
}

TEST_P(ApiValidation, RejectsMatricesThatAreNotRotations) {
  for (const Param& p : f.params) {
    if (p.slot != Slot::M || p.need != Need::Rotation) continue;
    const std::string n = p.name;
    // NOT_A_ROTATION {error, tolerance, determinant}: the matrix's own
    // ||m^T m - I|| and determinant, and the contract's tolerance. Its
    // sentence says "not orthogonal" (quoting the error) when the error
    // exceeds the tolerance, else "a reflection" (quoting the determinant).
    auto numbers = [](bool reflection) {
      return [reflection](const Message& e, const Args& a) {
        ASSERT_EQ(e.count(), 3) << e;
        const rotlab::MatrixCheck c = rotlab::checkMatrix(a.m);
        EXPECT_EQ(e.number(0), c.orthogonalityError) << e;
        EXPECT_EQ(e.number(1), 1e-6) << e;
        EXPECT_EQ(e.number(2), c.determinant) << e;
        if (reflection) {
          EXPECT_LE(e.number(0), e.number(1)) << e;
          EXPECT_LT(e.number(2), 0) << e;
          EXPECT_TRUE(std::isfinite(e.number(2))) << e;
        } else {
          EXPECT_GT(e.number(0), e.number(1)) << e;
        }
      };
    };
    expectRejected({n + " scaled by 1.001", Code::NOT_A_ROTATION, {n}, [](Args& a) { a.m *= 1.001; }, numbers(false)});
    expectRejected(
        {n + " a shear", Code::NOT_A_ROTATION, {n}, [](Args& a) { rotlab::at(a.m, 0, 2) = 0.1; }, numbers(false)});
    expectRejected({n + " zero", Code::NOT_A_ROTATION, {n}, [](Args& a) { a.m = Mat3(0.0); }, numbers(false)});
    // A huge one: the orthogonality error overflows to +Infinity (never NaN),
    // which the sentence writes in words.
    expectRejected({n + " 1e300", Code::NOT_A_ROTATION, {n}, [](Args& a) { a.m *= 1e300; }, numbers(false)});
    expectRejected(
        {n + " a reflection", Code::NOT_A_ROTATION, {n}, [](Args& a) { rotlab::at(a.m, 2, 2) = -1; }, numbers(true)});
    expectRejected(
        {n + " minus identity", Code::NOT_A_ROTATION, {n}, [](Args& a) { a.m = Mat3(-1.0); }, numbers(true)});
  }
}

TEST_P(ApiValidation, AcceptsMatricesWithinTheContractTolerance) {
  for (const Param& p : f.params) {
    if (p.slot != Slot::M) continue;
    // ||m^T m - I|| about 7e-7: a rotation, used as given.
    expectAccepted("m scaled by 1 + 2e-7", [](Args& a) { a.m *= 1 + 2e-7; });
    if (p.need == Need::Finite) {
      // checkMatrix, nearestRotation and analyze take any finite matrix.
      expectAccepted("m a reflection", [](Args& a) { a.m = Mat3(-1.0); });
      expectAccepted("m zero", [](Args& a) { a.m = Mat3(0.0); });
      expectAccepted("m huge", [](Args& a) { a.m *= 1e300; });
    }
  }
}

TEST_P(ApiValidation, RejectsUnknownSequencesAndMethodsQuotingThem) {
  for (const Param& p : f.params) {
    if (p.need != Need::Name) continue;
    const std::vector<std::string> bad = p.slot == Slot::Method
                                             ? std::vector<std::string>{"lerp", "", "Slerp", "slerp "}
                                             : std::vector<std::string>{"xYz", "XXY", "XY", "", "abc", "XYZX", "nan"};
    for (const std::string& s : bad) {
      // The value as typed ("nan" included) is a text, quoted by the sentence.
      expectRejected({std::string(p.name) + " = '" + s + "'",
                      p.slot == Slot::Method ? Code::UNKNOWN_METHOD : Code::UNKNOWN_SEQUENCE,
                      {p.name, s},
                      [&](Args& a) {
                        (p.slot == Slot::Method ? a.method : p.slot == Slot::Seq ? a.seq : a.report) = s;
                      }});
    }
  }
}

TEST_P(ApiValidation, AcceptsEverySequenceAndMethodOfTheContract) {
  for (const Param& p : f.params) {
    if (p.need != Need::Name) continue;
    if (p.slot == Slot::Method) {
      for (const char* s : {"matrix-lerp", "euler-lerp", "rotvec-lerp", "rotvec-offset", "quat-lerp", "nlerp", "slerp"})
        expectAccepted(s, [&](Args& a) { a.method = s; });
    } else {
      for (const char* s : ref::kSequences)
        expectAccepted(s, [&](Args& a) { (p.slot == Slot::Seq ? a.seq : a.report) = s; });
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFunction, ApiValidation, ::testing::ValuesIn(functions()),
                         [](const ::testing::TestParamInfo<Function>& i) { return rowName(i.param); });

// ---- results ---------------------------------------------------------------------------

TEST(Api, ReturnsWhatTheCoreComputes) {
  const Quat q(0.3, 0.1, -0.5, 0.8);
  const Mat3 m = rotlab::matrixFromQuat(q);
  EXPECT_EQ(api::matrixFromQuat(q).value, m);
  EXPECT_EQ(api::quatFromMatrix(m).value, rotlab::quatFromMatrix(m));
  EXPECT_EQ(api::eulerFromMatrix(m, "zyx").value.angles,
            rotlab::eulerFromMatrix(m, *rotlab::parseEulerSeq("zyx")).angles);
  EXPECT_EQ(api::slerp(q, Quat(1, 0, 0, 0), 0.25).value, rotlab::slerp(q, Quat(1, 0, 0, 0), 0.25));
  const auto c = api::checkMatrix(rows({{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.value.orthogonalityError, 0.75);
  EXPECT_FALSE(c.value.isRotation);
}

TEST(Api, AMatrixWithinToleranceIsUsedAsGiven) {
  // Not repaired first: the quaternion is that of the matrix as typed.
  Mat3 m = rows({{0, -1, 0}, {1, 0, 0}, {0, 0, 1}});
  rotlab::at(m, 0, 0) = 3e-7;
  const auto r = api::quatFromMatrix(m);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.value, rotlab::quatFromMatrix(m));
}

TEST(Api, AResultTooLargeToRepresentIsAnErrorThatSaysSo) {
  const auto r = api::quatMultiply(Quat(1e200, 0, 0, 1e200), Quat(1e200, 1e200, 0, 0));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(describe(r.error), "RESULT_OVERFLOW quatMultiply");
  const auto v = api::rotateVector(Quat(0.9, 0.1, 0.3, 0.3), Vec3(1.7e308, 1.7e308, 1.7e308));
  if (!v.ok()) {
    EXPECT_EQ(describe(v.error), "RESULT_OVERFLOW rotateVector");
  } else {
    EXPECT_TRUE(std::isfinite(v.value.x + v.value.y + v.value.z));
  }
}

TEST(Api, AnErrorLeavesTheNextCallUnaffected) {
  const Quat q(0.3, 0.1, -0.5, 0.8);
  const auto before = api::eulerFromQuat(q, "ZXZ");
  EXPECT_FALSE(api::eulerFromQuat(Quat(kNaN, 0, 0, 0), "ZXZ").ok());
  EXPECT_FALSE(api::eulerFromQuat(q, "ZXz").ok());
  const auto after = api::eulerFromQuat(q, "ZXZ");
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(after.value.angles, before.value.angles);
}

TEST(Api, AnalyzeAnalysesANonRotationMatrixInsteadOfRejectingIt) {
  RotationInput in{RotationInput::Kind::Matrix};
  in.matrix = rows({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}});
  const auto r = api::analyze(in, "XYZ", "XYZ");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.value.matrix, rotlab::nearestRotation(in.matrix));
}

TEST(Api, InterpolationCurveChecksTheNumberOfSamples) {
  const Quat q0(1, 0, 0, 0), q1(0.8, 0, 0.6, 0);
  const Vec3 point(1, 0, 0);
  for (double samples : {1.0, 0.0, -3.0, 100001.0, 2.5, 1e300}) {
    const Message e = api::interpolationCurve("slerp", q0, q1, samples, "XYZ", false, point).error;
    ASSERT_EQ(e.code, Code::OUT_OF_RANGE) << samples << ": " << e;
    EXPECT_EQ(e.texts(), (std::vector<std::string>{"interpolationCurve", "options.samples"})) << e;
    ASSERT_EQ(e.count(), 3) << e;  // value, min, max
    EXPECT_EQ(e.number(0), samples) << e;
    EXPECT_EQ(e.number(1), 2) << e;
    EXPECT_EQ(e.number(2), 100000) << e;
  }
  for (double samples : {2.0, 121.0, 100000.0}) {
    const auto r = api::interpolationCurve("slerp", q0, q1, samples, "XYZ", false, point);
    ASSERT_TRUE(r.ok()) << samples << ": " << r.error;
    EXPECT_EQ(r.value.size(), std::size_t(samples));
  }
}

TEST(Api, AnalyzeChecksDigitsAndInterpolateTheArc) {
  RotationInput in{RotationInput::Kind::Quat};
  in.quat = Quat(1, 0, 0, 0);
  const std::pair<double, std::string> bad[] = {{0, "0"}, {18, "18"}, {2.5, "2.5"}, {-1, "-1"}};
  for (const auto& [digits, shown] : bad)
    EXPECT_EQ(describe(api::analyze(in, "XYZ", "XYZ", digits).error),
              "OUT_OF_RANGE analyze options.digits " + shown + " 1 17");
  for (double digits : {1.0, 17.0}) EXPECT_TRUE(api::analyze(in, "XYZ", "XYZ", digits).ok()) << digits;
  const Quat q1(0.8, 0, 0.6, 0);
  EXPECT_EQ(describe(api::interpolate("slerp", in.quat, q1, 0.5, "XYZ", "long").error),
            "UNKNOWN_ARC interpolate options.arc long");
  EXPECT_TRUE(api::interpolate("slerp", in.quat, q1, 0.5, "XYZ", "longer").ok());
}

}  // namespace
