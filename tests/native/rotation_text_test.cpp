// rotlab/rotation_text.hpp: one rotation as text (contract v1.2,
// parseRotation): the link notation, and code as it is pasted or as "Copy as
// code" (web/lib/codegen.js) writes it.
#include "rotlab/rotation_text.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "expect.hpp"
#include "message.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/quaternion.hpp"
#include "utf8.hpp"

namespace rotlab {
namespace {

using Kind = RotationInput::Kind;
constexpr double kDeg = kPi / 180;
const AngleUnit kDegrees = AngleUnit::Deg, kRadians = AngleUnit::Rad;

RotationText read(std::string_view text, AngleUnit unit = kDegrees, QuatOrder order = QuatOrder::Wxyz) {
  const Result<RotationText> r = parseRotation(text, unit, order);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// An error as the tests read it: its code, where reading stopped, the
// number params after line and column, and its texts after function and
// argument (for the parser's PARSE_ codes: multiline first among the
// numbers, and what was found, if the code names it, first among the texts).
struct TextError {
  std::string code;
  int line = 0, column = 0;
  std::vector<double> numbers;
  std::vector<std::string> texts;
  std::string text() const { return texts.empty() ? "" : texts[0]; }
};

TextError errorOf(std::string_view text, AngleUnit unit = kDegrees) {
  const Result<RotationText> r = parseRotation(text, unit, QuatOrder::Wxyz);
  EXPECT_FALSE(r.ok()) << "'" << text << "' was read, but should not be";
  TextError e;
  e.code = std::string(codeName(r.error.code));
  if (r.error.count() >= 2) {
    e.line = static_cast<int>(r.error.number(0));
    e.column = static_cast<int>(r.error.number(1));
  }
  for (int i = 2; i < r.error.count(); ++i) e.numbers.push_back(r.error.number(i));
  const auto& t = r.error.texts();
  if (t.size() > 2) e.texts.assign(t.begin() + 2, t.end());
  return e;
}

// The code and the place of a text's error.
#define EXPECT_ERROR_AT(input, code_, line_, column_)                    \
  do {                                                                   \
    const TextError e_ = errorOf(input);                                 \
    EXPECT_EQ(e_.code, code_) << "'" << (input) << "'";                  \
    EXPECT_EQ(e_.line, line_) << "'" << (input) << "': " << e_.code;     \
    EXPECT_EQ(e_.column, column_) << "'" << (input) << "': " << e_.code; \
  } while (0)

// The parser's error about a number inside the text, kept with its code and
// every position moved to the whole text: the code, where it stopped, the
// numbers after the column (multiline for the whole text, then the code's
// own: for PARSE_UNCLOSED the closer, openLine, openColumn, found) and its
// texts after function and argument.
#define EXPECT_PARSE_ERROR(input, code_, line_, column_, numbers_, texts_)           \
  do {                                                                               \
    EXPECT_ERROR_AT(input, code_, line_, column_);                                   \
    const TextError n_ = errorOf(input);                                             \
    EXPECT_EQ(n_.numbers, (std::vector<double> numbers_)) << "'" << (input) << "'";  \
    EXPECT_EQ(n_.texts, (std::vector<std::string> texts_)) << "'" << (input) << "'"; \
  } while (0)

// The rotation as a unit quaternion with w >= 0, whatever the form.
Quat quatOf(const RotationText& r) { return analyze(r, *parseEulerSeq("XYZ")).quat; }

// q and -q are the same rotation.
double quatDistance(const Quat& a, const Quat& b) {
  const Quat na = normalized(a), nb = normalized(b);
  const double s = dot(na, nb) < 0 ? -1 : 1;
  double d = 0;
  for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(na[k] - s * nb[k]));
  return d;
}

#define EXPECT_SAME_ROTATION(got, want, tol) EXPECT_LE(quatDistance(quatOf(got), want), tol)

Quat eulerQuat(const char* seq, double a, double b, double c) {
  return quatFromEuler(*parseEulerSeq(seq), Vec3(a, b, c));
}
Quat axisQuat(Vec3 axis, double angle) { return quatFromAxisAngle(axis, angle); }

// ------------------------------------------------------------ links

TEST(RotationTextLink, ReadsEulerAnglesForEverySequenceInDegrees) {
  for (const std::string& seq : expect::allSequences()) {
    const RotationText r = read(seq + ":72,45,60");
    ASSERT_EQ(r.kind, Kind::Euler) << seq;
    EXPECT_EQ(r.seq.name(), seq);
    EXPECT_EQ(r.vec, Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg)) << seq;
  }
}

TEST(RotationTextLink, ReadsAnglesInTheUnitUnlessASuffixSaysOtherwise) {
  EXPECT_EQ(read("ZYX:1,2,3", kRadians).vec, Vec3(1, 2, 3));
  EXPECT_EQ(read("ZYX:90,pi/2 rad,45deg").vec, Vec3(kPi / 2, kPi / 2, kPi / 4));
  EXPECT_EQ(read("ZYX:pi/2,90\u00B0,0", kRadians).vec, Vec3(kPi / 2, kPi / 2, 0));
}

TEST(RotationTextLink, EachAngleIsAnExpressionAndCommasInsideACallDoNotSplit) {
  // v1.2: atan2 returns an angle (45 degrees, whatever the unit) ...
  const RotationText r = read("ZYX:atan2(1,1),(45+45),-sqrt(4)", kDegrees);
  EXPECT_EQ(r.vec, Vec3(kPi / 4, kPi / 2, -2 * kDeg));
  EXPECT_EQ(read("ZYX:atan2(1,1),(45+45),-sqrt(4)", kRadians).vec, Vec3(kPi / 4, 90, -2));
  // ... so a unit on it is an error, at the unit
  EXPECT_PARSE_ERROR("ZYX:atan2(1,1) rad,(45+45),-sqrt(4)", "PARSE_UNIT_ON_ANGLE", 1, 16, ({0}), ({"rad"}));
}

TEST(RotationTextLink, AllowsWhiteSpaceAndAnEnclosingBracket) {
  EXPECT_EQ(read("  zyx : 72 , 45 ,60  \n").vec, Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg));
  EXPECT_EQ(read("ZYX:[72, 45, 60]").vec, read("ZYX:72,45,60").vec);
  EXPECT_EQ(read("ZYX:(72, 45, 60)").vec, read("ZYX:72,45,60").vec);
  // (1+1) is the first entry, not an enclosing pair
  EXPECT_EQ(read("ZYX:(1+1),2,3", kRadians).vec, Vec3(2, 2, 3));
}

TEST(RotationTextLink, MixedCaseSequenceIsAnErrorThatNamesTheSequence) {
  EXPECT_ERROR_AT("xYz:1,2,3", "ROTATION_MIXED_CASE", 1, 1);
  EXPECT_EQ(errorOf("  xYz:1,2,3").text(), "xYz");
  EXPECT_ERROR_AT("  xYz:1,2,3", "ROTATION_MIXED_CASE", 1, 3);
}

TEST(RotationTextLink, ASequenceWithRepeatedAxesIsAnError) {
  EXPECT_ERROR_AT("XXY:1,2,3", "ROTATION_NOT_A_SEQUENCE", 1, 1);
  EXPECT_ERROR_AT("zzz:1,2,3", "ROTATION_NOT_A_SEQUENCE", 1, 1);
  EXPECT_EQ(errorOf("zzz:1,2,3").text(), "zzz");
}

TEST(RotationTextLink, WrongNumberOfAnglesNamesTheCountAndTheColumn) {
  // too few: where the list ends; too many: where the extra entry starts
  EXPECT_ERROR_AT("ZYX:72,45", "ROTATION_COUNT", 1, 10);
  EXPECT_EQ(errorOf("ZYX:72,45").numbers, (std::vector<double>{3, 3, 2, token_rotationItems::kAngles}));
  EXPECT_ERROR_AT("ZYX:72,45,60,1", "ROTATION_COUNT", 1, 14);
  EXPECT_EQ(errorOf("ZYX:72,45,60,1").numbers[2], 4);
  EXPECT_ERROR_AT("ZYX:", "ROTATION_COUNT", 1, 5);
  EXPECT_EQ(errorOf("ZYX:").numbers[2], 0);
  EXPECT_ERROR_AT("ZYX:1,,3", "ROTATION_EXPECTED", 1, 7);
  EXPECT_EQ(errorOf("ZYX:1,,3").numbers[0], token_rotationExpected::kNumber);
}

TEST(RotationTextLink, AnErrorInsideANumberIsAtItsColumnInTheWholeText) {
  using namespace token_expected;
  EXPECT_PARSE_ERROR("ZYX:72,45,60+", "PARSE_UNEXPECTED", 1, 14, ({0, kOperand, token_found::kEnd}), ({""}));
  EXPECT_PARSE_ERROR("ZYX:72,45+,60", "PARSE_UNEXPECTED", 1, 11, ({0, kOperand, token_found::kEnd}), ({""}));
  EXPECT_PARSE_ERROR("ZYX: 72, foo, 60", "PARSE_UNKNOWN_NAME", 1, 10, ({0}), ({"foo"}));
  // the place where the parser stopped is the message's; another it names
  // (where the '(' opened) is moved to the whole text too
  EXPECT_PARSE_ERROR("ZYX:atan2(1,1,0,0", "PARSE_UNCLOSED", 1, 18,
                     ({0, token_closer::kCloseParen, 1, 10, token_found::kEnd}), ({""}));
  EXPECT_PARSE_ERROR("axis:(1,0,0:90", "PARSE_UNCLOSED", 1, 12,
                     ({0, token_closer::kCloseParen, 1, 6, token_found::kEnd}), ({""}));
  EXPECT_PARSE_ERROR("quat:1,0,0,1/0", "PARSE_DIVISION_BY_ZERO", 1, 13, ({0}), ({}));
  // a link over several lines: lines of the whole text, and multiline
  EXPECT_PARSE_ERROR("ZYX:atan2(1,\n1,0,0", "PARSE_UNCLOSED", 2, 6,
                     ({1, token_closer::kCloseParen, 1, 10, token_found::kEnd}), ({""}));
  EXPECT_PARSE_ERROR("ZYX:\n1,\n2,\n3+", "PARSE_UNEXPECTED", 4, 3, ({1, kOperand, token_found::kEnd}), ({""}));
  EXPECT_PARSE_ERROR("matrix:1,0,0\n0,1,0\n0,0,(1", "PARSE_UNCLOSED", 3, 7,
                     ({1, token_closer::kCloseParen, 3, 5, token_found::kEnd}), ({""}));
}

TEST(RotationTextLink, ColumnsCountCodePointsNotBytes) {
  // π and ° are two bytes each in UTF-8, one column each
  EXPECT_PARSE_ERROR("ZYX:\u03C0,90\u00B0,x", "PARSE_UNKNOWN_NAME", 1, 11, ({0}), ({"x"}));
  EXPECT_PARSE_ERROR("ZYX:\u03C0,atan2(1,\u03C0,0", "PARSE_UNCLOSED", 1, 18,
                     ({0, token_closer::kCloseParen, 1, 12, token_found::kEnd}), ({""}));
}

TEST(RotationTextLink, QuaternionFollowsTheOrderUnlessTheHeadNamesOne) {
  const Quat q(0.5, 0.5, -0.5, 0.5);
  EXPECT_EQ(read("quat:0.5,0.5,-0.5,0.5").quat, q);
  EXPECT_EQ(read("quat:0.5,-0.5,0.5,0.5", kDegrees, QuatOrder::Xyzw).quat, q);
  EXPECT_EQ(read("wxyz:0.5,0.5,-0.5,0.5", kDegrees, QuatOrder::Xyzw).quat, q);
  EXPECT_EQ(read("xyzw:0.5,-0.5,0.5,0.5", kDegrees, QuatOrder::Wxyz).quat, q);
  EXPECT_EQ(read("Quat:[0.5, 0.5, -0.5, 0.5]").kind, Kind::Quat);
  EXPECT_EQ(read("QUAT: sqrt(2)/2, 0, 0, sqrt(2)/2").quat.w, std::sqrt(2.0) / 2);
}

TEST(RotationTextLink, QuaternionEntriesArePlainNumbersNotAngles) {
  EXPECT_EQ(read("quat:1,0,0,0", kDegrees).quat, Quat(1, 0, 0, 0));
  EXPECT_EQ(read("quat:90,0,0,0", kDegrees).quat.w, 90);
}

TEST(RotationTextLink, AZeroQuaternionOrAxisIsAnError) {
  EXPECT_ERROR_AT("quat:0,0,0,0", "ROTATION_ZERO_QUATERNION", 1, 6);
  EXPECT_ERROR_AT("axis:0,0,0:90", "ROTATION_ZERO_AXIS", 1, 6);
  EXPECT_ERROR_AT("quat:1,0,0", "ROTATION_COUNT", 1, 11);
}

TEST(RotationTextLink, RotationVectorComponentsAreAngles) {
  const RotationText r = read("rotvec:0,0,90");
  ASSERT_EQ(r.kind, Kind::Rotvec);
  EXPECT_EQ(r.vec, Vec3(0, 0, kPi / 2));
  EXPECT_EQ(read("rotvec:0,0,pi/2", kRadians).vec, Vec3(0, 0, kPi / 2));
}

TEST(RotationTextLink, AxisAngleTakesAnyVectorFormAndAnAngle) {
  for (const char* text : {"axis:0,0,1:90", "axis:0 0 1:90", "axis:[0, 0, 1]:90", "axis: 0,0,1 : 90deg"}) {
    const RotationText r = read(text);
    ASSERT_EQ(r.kind, Kind::AxisAngle) << text;
    EXPECT_EQ(r.vec, Vec3(0, 0, 1)) << text;
    EXPECT_EQ(r.angle, kPi / 2) << text;
  }
  EXPECT_ERROR_AT("axis:0,0,1", "ROTATION_EXPECTED", 1, 11);
  EXPECT_EQ(errorOf("axis:0,0,1").numbers[0], token_rotationExpected::kAxisAngle);
  EXPECT_ERROR_AT("axis:0,0,1:", "ROTATION_EXPECTED", 1, 12);
}

TEST(RotationTextLink, MatrixTakesEveryParseMatrixForm) {
  for (const char* text : {"matrix:0,-1,0;1,0,0;0,0,1", "matrix: 0 -1 0; 1 0 0; 0 0 1",
                           "matrix:[[0,-1,0],[1,0,0],[0,0,1]]", "Matrix:[0 -1 0; 1 0 0; 0 0 1]"}) {
    const RotationText r = read(text);
    ASSERT_EQ(r.kind, Kind::Matrix) << text;
    EXPECT_EQ(at(r.matrix, 0, 1), -1) << text;
    EXPECT_EQ(at(r.matrix, 1, 0), 1) << text;
  }
  EXPECT_PARSE_ERROR("matrix:1,0,0;0,1,0", "PARSE_ROW_COUNT", 1, 19, ({0, 2}), ({}));
  EXPECT_PARSE_ERROR("matrix:1,0,0;0,1,0;0,0,x", "PARSE_UNKNOWN_NAME", 1, 24, ({0}), ({"x"}));
}

TEST(RotationTextLink, AnUnknownHeadIsAnErrorThatListsTheForms) {
  EXPECT_ERROR_AT("euler:1,2,3", "ROTATION_BAD_HEAD", 1, 1);
  EXPECT_EQ(errorOf("euler:1,2,3").text(), "euler");
  EXPECT_ERROR_AT(" XY:1,2", "ROTATION_BAD_HEAD", 1, 2);
}

TEST(RotationTextLink, NonFiniteWordsAreErrorsThatDoNotSayNaN) {
  EXPECT_PARSE_ERROR("ZYX:nan,0,0", "PARSE_NOT_FINITE_NAME", 1, 5, ({0}), ({}));
  EXPECT_PARSE_ERROR("quat:inf,0,0,0", "PARSE_NOT_FINITE_NAME", 1, 6, ({0}), ({}));
  EXPECT_PARSE_ERROR("ZYX:1e400,0,0", "PARSE_NUMBER_TOO_LARGE", 1, 5, ({0}), ({}));
  EXPECT_PARSE_ERROR("rotvec:Infinity,0,0", "PARSE_NOT_FINITE_NAME", 1, 8, ({0}), ({}));
}

TEST(RotationTextLink, ReadsAShortLinkInAboutAMicrosecond) {
  constexpr int kRuns = 20000;
  double sum = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kRuns; ++i) sum += parseRotation("ZYX:72,45,60", kDegrees, QuatOrder::Wxyz).value.vec.x;
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / kRuns;
  EXPECT_GT(sum, 0);
  RecordProperty("microseconds_per_link", std::to_string(us));
  std::printf("parseRotation(\"ZYX:72,45,60\"): %.2f us\n", us);
  EXPECT_LT(us, 5.0);  // ~1 us on an idle machine; headroom for a shared one
}

// ------------------------------------------------------------ scipy

TEST(RotationTextScipy, FromEulerInDegreesAndRadians) {
  const RotationText r = read("R.from_euler('zyx', [72, 45, 60], degrees=True)", kRadians);
  ASSERT_EQ(r.kind, Kind::Euler);
  EXPECT_EQ(r.seq.name(), "zyx");
  EXPECT_EQ(r.vec, Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg));
  // scipy's own unit applies, whatever the page's unit says
  EXPECT_EQ(read("Rotation.from_euler('XYZ', [0.1, 0.2, 0.3])", kDegrees).vec, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(read("R.from_euler(\"XYZ\", (0.1, 0.2, 0.3), False)").vec, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(read("R.from_euler(seq='xyz', angles=[1, 2, 3], degrees=True)").vec, Vec3(1, 2, 3) / 180.0 * kPi);
}

TEST(RotationTextScipy, FromEulerWithOneOrTwoAxes) {
  const RotationText one = read("R.from_euler('z', 90, degrees=True)");
  ASSERT_EQ(one.kind, Kind::AxisAngle);
  EXPECT_EQ(one.vec, Vec3(0, 0, 1));
  EXPECT_EQ(one.angle, kPi / 2);
  EXPECT_EQ(read("R.from_euler('x', [90], degrees=True)").angle, kPi / 2);
  const RotationText two = read("R.from_euler('ZY', [0.3, 0.4])");
  ASSERT_EQ(two.kind, Kind::Euler);
  EXPECT_SAME_ROTATION(two, eulerQuat("ZYX", 0.3, 0.4, 0), 1e-15);
  const RotationText ext = read("R.from_euler('zy', [0.3, 0.4])");
  EXPECT_SAME_ROTATION(ext, eulerQuat("zyx", 0.3, 0.4, 0), 1e-15);
}

TEST(RotationTextScipy, NumpySpellingsInsideNumbersAndLists) {
  EXPECT_EQ(read("R.from_euler('zyx', [np.pi/2, 0, -np.pi])").vec, Vec3(kPi / 2, 0, -kPi));
  EXPECT_EQ(read("R.from_euler('zyx', np.deg2rad([90, 45, 0]))").vec, Vec3(kPi / 2, kPi / 4, 0));
  EXPECT_EQ(read("R.from_euler('zyx', np.radians([90, 45, 0]))").vec, Vec3(kPi / 2, kPi / 4, 0));
  EXPECT_EQ(read("R.from_euler('zyx', [np.deg2rad(90), math.pi, 2**-1])").vec, Vec3(kPi / 2, kPi, 0.5));
  EXPECT_EQ(read("R.from_euler('zyx', np.array([1, 2, 3]))").vec, Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(read("R.from_quat([0, 0, np.sin(np.pi/4), np.cos(np.pi/4)])").quat.w, std::sqrt(0.5));
}

// Code computes in its language: numpy's functions take and give radians as
// plain numbers, and degrees=True reads the number they gave in degrees,
// whatever the page's unit (not v1.2's units inside expressions, which are
// the link notation's).
TEST(RotationTextScipy, NumpyFunctionsAreInRadiansAndDegreesReadsTheirNumber) {
  const double atan1 = std::atan2(1.0, 1.0);
  for (AngleUnit unit : {kDegrees, kRadians}) {
    EXPECT_EQ(read("R.from_euler('z', np.arctan2(1, 1))", unit).angle, atan1);
    EXPECT_EQ(read("R.from_euler('z', np.arctan2(1, 1), degrees=True)", unit).angle, atan1 / 180 * kPi);
    EXPECT_DOUBLE_EQ(read("R.from_euler('z', np.sin(30), degrees=True)", unit).angle, std::sin(30.0) / 180 * kPi);
    EXPECT_EQ(read("R.from_euler('zyx', [90, 45, 0], degrees=True)", unit).vec, Vec3(kPi / 2, kPi / 4, 0));
    EXPECT_EQ(read("R.from_euler('zyx', np.deg2rad([np.arctan2(1, 1), 0, 0]))", unit).vec.x, atan1 / 180 * kPi);
  }
}

TEST(RotationTextScipy, FromQuatIsScalarLastUnlessScalarFirst) {
  EXPECT_EQ(read("R.from_quat([0.1, 0.2, 0.3, 0.9])").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("R.from_quat([0.9, 0.1, 0.2, 0.3], scalar_first=True)").quat, Quat(0.9, 0.1, 0.2, 0.3));
  // the page's order does not apply to code
  EXPECT_EQ(read("R.from_quat([0.1, 0.2, 0.3, 0.9])", kDegrees, QuatOrder::Xyzw).quat, Quat(0.9, 0.1, 0.2, 0.3));
}

TEST(RotationTextScipy, FromMatrixAndFromRotvec) {
  const RotationText m = read("R.from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])");
  ASSERT_EQ(m.kind, Kind::Matrix);
  EXPECT_EQ(at(m.matrix, 0, 1), -1);
  EXPECT_EQ(read("R.from_matrix(np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]]))").kind, Kind::Matrix);
  EXPECT_EQ(read("R.from_dcm([[1, 0, 0], [0, 1, 0], [0, 0, 1]])").kind, Kind::Matrix);
  EXPECT_EQ(read("R.from_rotvec([0, 0, np.pi/2])").vec, Vec3(0, 0, kPi / 2));
  EXPECT_EQ(read("R.from_rotvec([0, 0, 90], degrees=True)").vec, Vec3(0, 0, kPi / 2));
}

TEST(RotationTextScipy, VariablesAssignedBeforeAreReadWhereTheyAreUsed) {
  const RotationText r = read(
      "import numpy as np\n"
      "from scipy.spatial.transform import Rotation as R\n"
      "angles = [72, 45, 60]\n"
      "seq = 'ZYX'\n"
      "r = R.from_euler(seq, angles, degrees=True)\n"
      "print(r.as_quat())\n");
  ASSERT_EQ(r.kind, Kind::Euler);
  EXPECT_EQ(r.seq.name(), "ZYX");
  EXPECT_EQ(r.vec, Vec3(72 * kDeg, 45 * kDeg, 60 * kDeg));
  const RotationText m = read(
      "m = np.array([[0, -1, 0],\n"
      "              [1, 0, 0],\n"
      "              [0, 0, 1]])\n"
      "r = R.from_matrix(m)\n");
  EXPECT_EQ(m.kind, Kind::Matrix);
}

TEST(RotationTextScipy, MethodsKeepOrInvertTheRotation) {
  EXPECT_EQ(read("R.from_euler('z', 90, degrees=True).as_quat()").kind, Kind::AxisAngle);
  const RotationText inv = read("r = R.from_rotvec([0.1, 0.2, 0.3])\nr.inv()");
  EXPECT_EQ(inv.vec, -Vec3(0.1, 0.2, 0.3));
  const RotationText product = read(
      "a = R.from_euler('x', 30, degrees=True)\n"
      "b = R.from_rotvec([0.1, 0.2, 0.3])\n"
      "c = a * b\n");
  EXPECT_SAME_ROTATION(product, multiply(axisQuat(Vec3(1, 0, 0), 30 * kDeg), quatFromRotvec(Vec3(0.1, 0.2, 0.3))),
                       1e-15);
}

TEST(RotationTextScipy, ErrorsNameTheArgument) {
  EXPECT_ERROR_AT("R.from_euler('zyx', [1, 2])", "ROTATION_COUNT", 1, 21);
  EXPECT_EQ(errorOf("R.from_euler('zyx', [1, 2])").numbers[2], 2);
  EXPECT_EQ(errorOf("R.from_euler('zyx', [1, 2, 3, 4])").numbers[2], 4);
  EXPECT_ERROR_AT("R.from_euler('zYx', [1, 2, 3])", "ROTATION_SCIPY_AXES", 1, 14);
  EXPECT_EQ(errorOf("R.from_euler('zYx', [1, 2, 3])").text(), "zYx");
  EXPECT_ERROR_AT("R.from_euler('zzx', [1, 2, 3])", "ROTATION_NOT_A_SEQUENCE", 1, 14);
  EXPECT_ERROR_AT("R.from_quat([0, 0, 0, 0])", "ROTATION_ZERO_QUATERNION", 1, 1);
  EXPECT_ERROR_AT("R.from_euler('zyx', [1, 2, 3], degrees=Maybe)", "ROTATION_EXPECTED", 1, 40);
  EXPECT_ERROR_AT("R.from_mrp([0, 0, 1])", "ROTATION_SCIPY_FORM", 1, 1);
  EXPECT_EQ(errorOf("R.from_mrp([0, 0, 1])").text(), "from_mrp");
  EXPECT_PARSE_ERROR("R.from_euler('zyx', [1, 2, np.nan])", "PARSE_NOT_FINITE_NAME", 1, 28, ({0}), ({}));
  EXPECT_PARSE_ERROR("R.from_euler('zyx', [1, 2, 1/0])", "PARSE_DIVISION_BY_ZERO", 1, 29, ({0}), ({}));
}

// ------------------------------------------------------------ three.js

TEST(RotationTextThree, QuaternionIsXyzw) {
  EXPECT_EQ(read("new THREE.Quaternion(0.1, 0.2, 0.3, 0.9)").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("new Quaternion(0.1, 0.2, 0.3, 0.9)", kDegrees, QuatOrder::Wxyz).quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("new THREE.Quaternion().set(0.1, 0.2, 0.3, 0.9)").quat, Quat(0.9, 0.1, 0.2, 0.3));
}

TEST(RotationTextThree, EulerOrderIsIntrinsicAndArgumentsAreByAxis) {
  // 'ZXY' with (x, y, z) = (0.1, 0.2, 0.3) is Rz(0.3) Rx(0.1) Ry(0.2)
  const RotationText r = read("new THREE.Euler(0.1, 0.2, 0.3, 'ZXY')");
  ASSERT_EQ(r.kind, Kind::Euler);
  EXPECT_EQ(r.seq.name(), "ZXY");
  EXPECT_EQ(r.vec, Vec3(0.3, 0.1, 0.2));
  EXPECT_SAME_ROTATION(
      r, multiply(multiply(axisQuat(Vec3(0, 0, 1), 0.3), axisQuat(Vec3(1, 0, 0), 0.1)), axisQuat(Vec3(0, 1, 0), 0.2)),
      1e-15);
  EXPECT_EQ(read("new THREE.Euler(0.1, 0.2, 0.3)").seq.name(), "XYZ");
  EXPECT_ERROR_AT("new THREE.Euler(0, 0, 0, 'zxy')", "ROTATION_THREE_ORDER", 1, 26);
  EXPECT_EQ(errorOf("new THREE.Euler(0, 0, 0, 'ZXZ')").text(), "ZXZ");
}

TEST(RotationTextThree, DegToRadMathPiAndSetters) {
  EXPECT_EQ(read("new THREE.Euler(THREE.MathUtils.degToRad(90), 0, Math.PI / "
                 "4, 'XYZ')")
                .vec,
            Vec3(kPi / 2, 0, kPi / 4));
  const RotationText aa = read(
      "const q = new THREE.Quaternion();\n"
      "q.setFromAxisAngle(new THREE.Vector3(0, 0, 1), Math.PI / 2);\n");
  ASSERT_EQ(aa.kind, Kind::AxisAngle);
  EXPECT_EQ(aa.vec, Vec3(0, 0, 1));
  EXPECT_EQ(aa.angle, kPi / 2);
  const RotationText e = read(
      "const e = new THREE.Euler(0.1, 0.2, 0.3, 'YXZ');\n"
      "const q2 = new THREE.Quaternion().setFromEuler(e);\n");
  EXPECT_EQ(e.seq.name(), "YXZ");
  EXPECT_EQ(read("new THREE.Matrix3().set(0, -1, 0, 1, 0, 0, 0, 0, 1)").kind, Kind::Matrix);
  EXPECT_EQ(at(read("new THREE.Matrix3().set(0, -1, 0, 1, 0, 0, 0, 0, 1)").matrix, 0, 1),
            -1);  // set() is row by row
}

// ------------------------------------------------------------ GLM

TEST(RotationTextGlm, QuaternionIsWxyzAlsoAsADeclaration) {
  EXPECT_EQ(read("glm::dquat(0.9, 0.1, 0.2, 0.3)").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("glm::dquat q(0.9, 0.1, 0.2, 0.3);").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("glm::quat q{0.9f, 0.1f, 0.2f, 0.3f};").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("auto q = glm::dquat(1.0, glm::dvec3(0.0, 0.0, 0.0));").quat, Quat(1, 0, 0, 0));
}

TEST(RotationTextGlm, QuaternionOfAVectorIsGlmsExtrinsicXyz) {
  // GLM's quat(eulerAngles) is Rz(z) Ry(y) Rx(x) (checked against GLM 0.9.9)
  const RotationText r = read("glm::dquat(glm::dvec3(0.1, 0.2, 0.3))");
  ASSERT_EQ(r.kind, Kind::Euler);
  EXPECT_EQ(r.seq.name(), "xyz");
  EXPECT_EQ(r.vec, Vec3(0.1, 0.2, 0.3));
}

TEST(RotationTextGlm, AngleAxisRadiansAndPi) {
  const RotationText r = read("glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1))");
  ASSERT_EQ(r.kind, Kind::AxisAngle);
  EXPECT_EQ(r.angle, kPi / 2);
  EXPECT_EQ(read("glm::angleAxis(glm::pi<double>() / 2, "
                 "glm::normalize(glm::dvec3(0, 0, 2)))")
                .angle,
            kPi / 2);
  // glm::radians converts the number, even one atan2 gave (in radians)
  EXPECT_EQ(read("glm::angleAxis(glm::radians(atan2(1.0, 1.0)), "
                 "glm::dvec3(0, 0, 1))")
                .angle,
            std::atan2(1.0, 1.0) / 180 * kPi);
  EXPECT_EQ(read("glm::angleAxis(glm::radians(45.0) + glm::radians(45.0), "
                 "glm::dvec3(0, 0, 1))")
                .angle,
            kPi / 2);
  EXPECT_ERROR_AT("glm::angleAxis(1.0, glm::dvec3(0, 0, 0))", "ROTATION_ZERO_AXIS", 1, 21);
}

// GLM 0.9.9's eulerAngleABC(a, b, c) is Ra(a) Rb(b) Rc(c): intrinsic, angles
// in the name's order (measured against gtx/euler_angles.hpp).
TEST(RotationTextGlm, EveryEulerAngleFunctionIsIntrinsicInTheNamesOrder) {
  for (const std::string& seq : expect::allSequences()) {
    if (seq[0] >= 'x') continue;
    const RotationText r = read("glm::eulerAngle" + seq + "(0.1, 0.2, 0.3)");
    ASSERT_EQ(r.kind, Kind::Euler) << seq;
    EXPECT_EQ(r.seq.name(), seq);
    EXPECT_EQ(r.vec, Vec3(0.1, 0.2, 0.3));
  }
  EXPECT_EQ(read("glm::yawPitchRoll(0.1, 0.2, 0.3)").seq.name(), "YXZ");
  EXPECT_SAME_ROTATION(read("glm::eulerAngleZY(0.1, 0.2)"), eulerQuat("ZYX", 0.1, 0.2, 0), 1e-15);
  EXPECT_EQ(read("glm::eulerAngleX(0.5)").kind, Kind::AxisAngle);
  EXPECT_ERROR_AT("glm::eulerAngleXYZ(0.1, 0.2)", "ROTATION_ARGUMENTS", 1, 1);
  EXPECT_EQ(errorOf("glm::eulerAngleXYZ(0.1, 0.2)").numbers, (std::vector<double>{3, 3, 2}));
}

TEST(RotationTextGlm, MatrixArgumentsAreColumns) {
  const RotationText r = read(
      "glm::dmat3 m(glm::dvec3(0, 1, 0),\n"
      "             glm::dvec3(-1, 0, 0),\n"
      "             glm::dvec3(0, 0, 1));");
  ASSERT_EQ(r.kind, Kind::Matrix);
  EXPECT_EQ(at(r.matrix, 0, 1), -1);  // column 1 is (-1, 0, 0)
  EXPECT_EQ(at(read("glm::dmat3(0, 1, 0, -1, 0, 0, 0, 0, 1)").matrix, 0, 1), -1);
  EXPECT_EQ(read("glm::mat3_cast(glm::dquat(1, 0, 0, 0))").kind, Kind::Quat);
}

TEST(RotationTextGlm, RotateOfTheIdentityIsAnAxisAngle) {
  const RotationText r = read(
      "glm::mat4 m = glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), "
      "glm::vec3(0, 1, 0));");
  ASSERT_EQ(r.kind, Kind::AxisAngle);
  EXPECT_EQ(r.angle, kPi / 4);
}

// ------------------------------------------------------------ Eigen

TEST(RotationTextEigen, QuaternionIsWxyz) {
  EXPECT_EQ(read("Eigen::Quaterniond q(0.9, 0.1, 0.2, 0.3);").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("Quaterniond(0.9, 0.1, 0.2, 0.3)").quat, Quat(0.9, 0.1, 0.2, 0.3));
  EXPECT_EQ(read("Eigen::Quaternion<double>(0.9, 0.1, 0.2, 0.3)").quat, Quat(0.9, 0.1, 0.2, 0.3));
}

TEST(RotationTextEigen, AProductOfThreeAxisRotationsIsIntrinsicEuler) {
  const RotationText r = read(
      "Eigen::Quaterniond q(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())\n"
      "                   * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY())\n"
      "                   * Eigen::AngleAxisd(0.3, "
      "Eigen::Vector3d::UnitX()));");
  ASSERT_EQ(r.kind, Kind::Euler);
  EXPECT_EQ(r.seq.name(), "ZYX");
  EXPECT_EQ(r.vec, Vec3(0.1, 0.2, 0.3));
  // a negative axis flips the angle; ZXZ is a sequence too
  const RotationText p = read(
      "AngleAxisd(0.1, Vector3d(0, 0, -1)) * AngleAxisd(0.2, "
      "Vector3d::UnitX()) * "
      "AngleAxisd(0.3, Vector3d::UnitZ())");
  EXPECT_EQ(p.seq.name(), "ZXZ");
  EXPECT_EQ(p.vec, Vec3(-0.1, 0.2, 0.3));
}

TEST(RotationTextEigen, OtherProductsAreComposed) {
  const RotationText r = read(
      "AngleAxisd(0.1, Vector3d::UnitZ()) * AngleAxisd(0.2, "
      "Vector3d::UnitZ())");
  EXPECT_EQ(r.kind, Kind::Quat);
  EXPECT_SAME_ROTATION(r, axisQuat(Vec3(0, 0, 1), 0.3), 1e-15);
  const RotationText four = read(
      "AngleAxisd(0.1, Vector3d::UnitZ()) * AngleAxisd(0.2, Vector3d::UnitY()) "
      "* "
      "AngleAxisd(0.3, Vector3d::UnitX()) * AngleAxisd(0.4, Vector3d(1, 1, "
      "0).normalized())");
  EXPECT_SAME_ROTATION(four, multiply(eulerQuat("ZYX", 0.1, 0.2, 0.3), axisQuat(Vec3(1, 1, 0), 0.4)), 1e-15);
}

TEST(RotationTextEigen, CommaInitializerFillsRowsAndMPiReads) {
  const RotationText m = read(
      "Eigen::Matrix3d m;\n"
      "m << 0, -1, 0,\n"
      "     1, 0, 0,\n"
      "     0, 0, 1;\n");
  ASSERT_EQ(m.kind, Kind::Matrix);
  EXPECT_EQ(at(m.matrix, 0, 1), -1);
  EXPECT_EQ(read("Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d(0, 0, "
                 "1)).toRotationMatrix()")
                .angle,
            kPi / 2);
  EXPECT_EQ(read("Eigen::AngleAxisd(90.0 * EIGEN_PI / 180, Eigen::Vector3d::UnitZ())").angle, kPi / 2);
  EXPECT_EQ(read("std::cout << q.coeffs() << std::endl;\nEigen::Quaterniond "
                 "q(1, 0, 0, 0);")
                .kind,
            Kind::Quat);
}

// ------------------------------------------------------------ matrices

TEST(RotationTextMatrix, APastedBlockIsAMatrix) {
  for (const char* text : {"[[0, -1, 0], [1, 0, 0], [0, 0, 1]]", "[0 -1 0; 1 0 0; 0 0 1]", "0 -1 0\n1 0 0\n0 0 1\n",
                           "array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n"
                           "       [ 0.,  0.,  1.]])",
                           "np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])", "R = [0 -1 0; 1 0 0; 0 0 1];",
                           "[[0. -1.  0.]\n [1.  0.  0.]\n [0.  0.  1.]]"}) {
    const RotationText r = read(text);
    ASSERT_EQ(r.kind, Kind::Matrix) << text;
    EXPECT_EQ(at(r.matrix, 0, 1), -1) << text;
    EXPECT_EQ(at(r.matrix, 1, 0), 1) << text;
  }
}

TEST(RotationTextMatrix, ANonRotationMatrixIsReadAsTyped) {
  // analyze gives the nearest rotation and says so
  EXPECT_EQ(read("[[2, 0, 0], [0, 1, 0], [0, 0, 1]]").matrix[0][0], 2);
}

// ------------------------------------------------------------ snippets

TEST(RotationTextCode, TheLastStatementThatMakesARotationWins) {
  const RotationText r = read(
      "# scipy\n"
      "r = R.from_euler('z', 10, degrees=True)  # first\n"
      "r2 = R.from_quat([0, 0, 0, 1])\n"
      "print(r2.as_matrix())\n");
  EXPECT_EQ(r.kind, Kind::Quat);
}

TEST(RotationTextCode, PythonTypeAnnotationsAreAssignments) {
  EXPECT_EQ(read("rotation: Rotation = R.identity()\nrotation.as_quat()").quat, Quat(1, 0, 0, 0));
}

TEST(RotationTextCode, CommentsOfEveryLanguageAreSkipped) {
  const RotationText r = read(
      "// three.js \u56db\u5143\u6570 (x, y, z, w)\n"
      "/* new THREE.Quaternion(1, 0, 0, 0)\n   spans lines */\n"
      "const q = new THREE.Quaternion(0, 0, 0, 1); # not this: new "
      "THREE.Quaternion(1,0,0,0)\n");
  EXPECT_EQ(r.quat, Quat(1, 0, 0, 0));
}

TEST(RotationTextCode, ErrorsNameTheLineAndColumnInTheWholeSnippet) {
  EXPECT_PARSE_ERROR("import numpy as np\nr = R.from_euler('zyx', [1, 2, foo])", "PARSE_UNKNOWN_NAME", 2, 32, ({1}),
                     ({"foo"}));
  EXPECT_ERROR_AT("x = 1\nr = R.from_euler('zyx', [1, 2, 3]", "ROTATION_UNCLOSED", 2, 34);
  EXPECT_EQ(errorOf("x = 1\nr = R.from_euler('zyx', [1, 2, 3]").numbers,
            (std::vector<double>{2, 17, token_rotationSeen::kEnd}));
  EXPECT_ERROR_AT("a = 1\nr = R.from_euler('zyx, [1, 2, 3])", "ROTATION_UNTERMINATED", 2, 18);
  EXPECT_ERROR_AT("/* one\ntwo", "ROTATION_UNTERMINATED", 1, 1);
  EXPECT_PARSE_ERROR(
      "m = np.array([[1, 0, 0],\n              [0, 1, 0],\n              [0, "
      "0, x]])\n"
      "R.from_matrix(m)",
      "PARSE_UNKNOWN_NAME", 3, 22, ({1}), ({"x"}));
  EXPECT_ERROR_AT("q = glm::dquat(1, 0, 0, 0) q", "ROTATION_EXPECTED", 1, 28);
}

TEST(RotationTextCode, TextWithNoRotationSaysWhatWasExpected) {
  EXPECT_ERROR_AT("import numpy as np\nprint(1)", "ROTATION_UNRECOGNISED", 1, 1);
  EXPECT_EQ(errorOf("import numpy as np\nprint(1)").text(), "import");
  EXPECT_ERROR_AT("# only a comment", "ROTATION_EMPTY", 1, 1);
  EXPECT_EQ(errorOf("# only a comment").numbers[0], 1);  // comments
  EXPECT_EQ(errorOf(" \n ").numbers[0], 0);
  EXPECT_ERROR_AT("", "ROTATION_EMPTY", 1, 1);
}

// ------------------------------------------------------------ hostile input

// A failure is a code with a line and a column, and texts that a page can
// show: valid UTF-8 that never says NaN or Infinity.
void expectCleanFailure(std::string_view text) {
  for (AngleUnit unit : {kDegrees, kRadians}) {
    const Result<RotationText> r = parseRotation(text, unit, QuatOrder::Xyzw);
    if (r.ok()) continue;
    // parseRotation's own codes, or the parser's about a number in it
    const std::string_view code = codeName(r.error.code);
    EXPECT_TRUE(code.rfind("ROTATION_", 0) == 0 || (code.rfind("PARSE_", 0) == 0 && code != "PARSE_EMPTY")) << r.error;
    ASSERT_GE(r.error.count(), 2) << r.error;
    EXPECT_GE(r.error.number(0), 1) << r.error;
    EXPECT_GE(r.error.number(1), 1) << r.error;
    for (const std::string& t : r.error.texts()) {
      EXPECT_TRUE(isValidUtf8(t)) << t;
      std::string lower;
      for (char c : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      EXPECT_FALSE(contains(lower, "nan") || contains(lower, "inf")) << t;
    }
  }
}

TEST(RotationTextHostile, UnbalancedQuotesAndBracketsFailCleanly) {
  for (const char* text : {"R.from_euler('zyx", "R.from_euler(\"zyx', [1,2,3])", "R.from_euler('zyx', [1, 2, 3]",
                           "R.from_euler('zyx', [1, 2, 3]))", "ZYX:(1,2,3", "ZYX:1),2,3", "]]]", "((((", "'''",
                           "new THREE.Quaternion(", "glm::dquat q(1, 0, 0, 0", "Eigen::Matrix3d m;\nm << 1, 0"}) {
    EXPECT_FALSE(parseRotation(text, kDegrees, QuatOrder::Wxyz).ok()) << text;
    expectCleanFailure(text);
  }
}

TEST(RotationTextHostile, DeepNestingIsAnErrorNotACrash) {
  for (const std::string& open :
       {std::string("("), std::string("["), std::string("R.from_matrix("), std::string("glm::radians(")}) {
    std::string text;
    for (int i = 0; i < 100000; ++i) text += open;
    text += "1";
    EXPECT_FALSE(parseRotation(text, kDegrees, QuatOrder::Wxyz).ok());
    expectCleanFailure(text);
  }
  std::string nested = "q = ";
  for (int i = 0; i < 5000; ++i) nested += "(";
  nested += "glm::dquat(1, 0, 0, 0)";
  for (int i = 0; i < 5000; ++i) nested += ")";
  expectCleanFailure(nested);
}

TEST(RotationTextHostile, InvalidUtf8AndControlCharactersFailCleanly) {
  for (const std::string& text : {std::string("ZYX:\xff,0,0"), std::string("\xc3(R.from_quat([0,0,0,1])"),
                                  std::string("quat:1,0,0,\xe2\x88"), std::string("R.from_euler('\xff\xfe', [1,2,3])"),
                                  std::string("ZYX:1\0,2,3", 10), std::string("\x01\x02\x03")}) {
    expectCleanFailure(text);
  }
}

TEST(RotationTextHostile, HugeTextsAreReadInLinearTime) {
  std::string statements;
  for (int i = 0; i < 20000; ++i) statements += "a" + std::to_string(i) + " = [1, 2, 3]\n";
  statements += "r = R.from_euler('zyx', a19999)\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(read(statements).vec, Vec3(1, 2, 3));
  std::string numbers = "ZYX:";
  for (int i = 0; i < 100000; ++i) numbers += "1+";
  numbers += "1,0,0";
  EXPECT_EQ(read(numbers, kRadians).vec.x, 100001);
  std::string chain = "v0 = 1\n";  // variables read through variables
  for (int i = 1; i < 1000; ++i) chain += "v" + std::to_string(i) + " = v" + std::to_string(i - 1) + "\n";
  chain += "R.from_euler('z', v999)";
  expectCleanFailure(chain);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5);
}

TEST(RotationTextHostile, NonFiniteWordsInCodeAreErrors) {
  for (const char* text :
       {"R.from_quat([np.nan, 0, 0, 1])", "R.from_euler('z', np.inf)", "new THREE.Quaternion(NaN, 0, 0, 1)",
        "glm::dquat(Infinity, 0, 0, 1)", "R.from_euler('z', 1e308 * 10)", "R.from_rotvec([inf, 0, 0])"}) {
    EXPECT_FALSE(parseRotation(text, kDegrees, QuatOrder::Wxyz).ok()) << text;
    expectCleanFailure(text);
  }
}

// ------------------------------------------------------------ Copy as code

// One snippet of tests/native/data/codegen_snippets.txt (written by
// codegen_snippets.cjs from web/lib/codegen.js) and the rotation it stands
// for, as analyze() gave it to codegen.
struct Snippet {
  std::string name, library, seq;
  Quat quat;
  Mat3 matrix;
  std::string eulerSeq;
  Vec3 euler;
  std::string code;
};

std::vector<std::string> splitAt(const std::string& s, const std::string& sep) {
  std::vector<std::string> parts;
  for (size_t from = 0;;) {
    const size_t to = s.find(sep, from);
    parts.push_back(s.substr(from, to - from));
    if (to == std::string::npos) return parts;
    from = to + sep.size();
  }
}

std::vector<Snippet> readSnippets() {
  const std::string here = __FILE__;
  const std::string file = here.substr(0, here.rfind('/')) + "/data/codegen_snippets.txt";
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::vector<Snippet> out;
  Snippet s;
  bool inCode = false;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line.substr(line.find(' ') + 1));
    if (line.rfind("@case ", 0) == 0) {
      s = Snippet{};
      s.name = line.substr(6);
      const std::vector<std::string> parts = splitAt(s.name, "; ");
      s.library = parts.at(1);
      s.seq = parts.at(2);
    } else if (line.rfind("@quat ", 0) == 0) {
      words >> s.quat.w >> s.quat.x >> s.quat.y >> s.quat.z;
    } else if (line.rfind("@matrix ", 0) == 0) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) words >> at(s.matrix, i, j);
    } else if (line.rfind("@euler ", 0) == 0) {
      words >> s.eulerSeq >> s.euler.x >> s.euler.y >> s.euler.z;
      inCode = true;
    } else if (line == "@end") {
      out.push_back(s);
      inCode = false;
    } else if (inCode) {
      s.code += line + "\n";
    }
  }
  return out;
}

// What a statement of each kind stands for: the Euler angles as printed, or
// the quaternion (a matrix is the quaternion's, to rounding).
Quat expected(const Snippet& s, Kind kind) {
  if (kind == Kind::Euler) return quatFromEuler(*parseEulerSeq(s.eulerSeq), s.euler);
  return s.quat;
}

// A place where a statement ends: a line that ends with ';' or ')' and is not
// continued on the next ('* factor' or ', entry').
std::vector<size_t> statementEnds(const std::string& code) {
  std::vector<std::string> lines;
  std::istringstream in(code);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<size_t> ends;
  size_t offset = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    offset += lines[i].size() + 1;
    const std::string& l = lines[i];
    const bool closes = !l.empty() && (l.back() == ';' || l.back() == ')');
    const size_t next = i + 1 < lines.size() ? lines[i + 1].find_first_not_of(' ') : std::string::npos;
    const bool continued = next != std::string::npos && lines[i + 1][next] == '*';
    if (closes && !continued && l[0] != '#' && l.rfind("//", 0) != 0) ends.push_back(offset);
  }
  return ends;
}

TEST(RotationTextCopyAsCode, EverySnippetReadsBackAsItsRotation) {
  const std::vector<Snippet> snippets = readSnippets();
  ASSERT_EQ(snippets.size(), 24u * 4 * 2 * 4);
  int failures = 0;
  for (const Snippet& s : snippets) {
    const Result<RotationText> r = parseRotation(s.code, kDegrees, QuatOrder::Xyzw);
    if (!r.ok()) {
      ADD_FAILURE() << s.name << ": " << r.error << "\n" << s.code;
      if (++failures > 5) return;
      continue;
    }
    const double d = quatDistance(quatOf(r.value), expected(s, r.value.kind));
    EXPECT_LE(d, 1e-12) << s.name << "\n" << s.code;
  }
}

// Each statement that makes a rotation, not only the last: the snippet cut
// after it reads as the same rotation, and together the statements are the
// forms the library's snippet writes.
TEST(RotationTextCopyAsCode, EveryStatementOfEverySnippetReadsBack) {
  const std::vector<Snippet> snippets = readSnippets();
  size_t statements = 0;
  for (const Snippet& s : snippets) {
    std::set<Kind> kinds;
    for (size_t end : statementEnds(s.code)) {
      const std::string part = s.code.substr(0, end);
      const Result<RotationText> r = parseRotation(part, kRadians, QuatOrder::Wxyz);
      // before the first rotation (imports, #include) there is none to read
      if (kinds.empty() && !r.ok() && r.error.code == Code::ROTATION_UNRECOGNISED) continue;
      ASSERT_TRUE(r.ok()) << s.name << ": " << r.error << "\n" << part;
      kinds.insert(r.value.kind);
      ++statements;
      EXPECT_LE(quatDistance(quatOf(r.value), expected(s, r.value.kind)), 1e-12) << s.name << "\n" << part;
    }
    const bool proper =
        s.seq[0] == s.seq[2] || s.seq[0] == s.seq[2] + ('a' - 'A') || s.seq[0] + ('a' - 'A') == s.seq[2];
    std::set<Kind> want = {Kind::Quat, Kind::Euler};
    if (s.library == "glm" || s.library == "eigen") want.insert(Kind::Matrix);
    if (s.library == "three" && proper) want = {Kind::Quat};
    EXPECT_EQ(kinds, want) << s.name << "\n" << s.code;
  }
  RecordProperty("statements", std::to_string(statements));
  EXPECT_GT(statements, snippets.size() * 2);
}

}  // namespace
}  // namespace rotlab
