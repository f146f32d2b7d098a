// Text input (contract v1.2, "Text input" and "Units inside expressions"):
// what a person types into the page.
#include "rotlab/parse.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/parse_invariants.hpp"
#include "message.hpp"
#include "rotlab/messages.gen.hpp"
#include "utf8.hpp"

namespace rotlab {
namespace {

using namespace std::string_literals;

double number(std::string_view text) {
  const Result<double> r = parseNumber(text);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

double degrees(std::string_view text) {
  const Result<double> r = parseAngle(text, AngleUnit::Deg);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

Vec3 vector(std::string_view text) {
  const Result<Vec3> r = parseVector(text);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

Mat3 matrix(std::string_view text) {
  const Result<Mat3> r = parseMatrix(text);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

// An error as a test reads it (wire/codes/text.cjs): the code, the place as
// line:column ("*" when the sentence names the line), then the rest of the
// numbers, tokens by name, and the texts after function and argument:
//   "PARSE_UNEXPECTED 1:9 operand text ')'"
const char* const kReadings[] = {"number", "vector", "matrix"};
const char* const kExpected[] = {"end", "operator-or-end", "operand", "separator", "open-bracket"};
const char* const kClosers[] = {"close-paren", "close-bracket"};
const char* const kFound[] = {"end", "line-end", "text", "hidden-name", "byte", "control", "invisible"};
static_assert(token_reading::kMatrix == 2 && token_expected::kOpenBracket == 4 && token_closer::kCloseBracket == 1 &&
                  token_found::kInvisible == 6 && token_found::kText == 2,
              "the names above follow wire/codes/text.cjs");

// Which numbers of a code are tokens, and of which list.
const char* const* tokenList(Code code, int i) {
  switch (code) {
    case Code::PARSE_EMPTY:
      return i == 0 ? kReadings : nullptr;
    case Code::PARSE_UNEXPECTED:
      return i == 3 ? kExpected : i == 4 ? kFound : nullptr;
    case Code::PARSE_CALL_WITHOUT_PAREN:
      return i == 3 ? kFound : nullptr;
    case Code::PARSE_UNCLOSED:
      return i == 3 ? kClosers : i == 6 ? kFound : nullptr;
    default:
      return nullptr;
  }
}

std::string describe(const Message& m) {
  std::string out(codeName(m.code));
  char buffer[40];
  for (int i = 0; i < m.count(); ++i) {
    if (m.code != Code::PARSE_EMPTY && i < 3) {
      if (i == 0)
        std::snprintf(buffer, sizeof buffer, " %.10g:%.10g%s", m.number(0), m.number(1), m.number(2) != 0 ? "*" : "");
      if (i == 0) out += buffer;
      continue;
    }
    if (const char* const* list = tokenList(m.code, i)) {
      out += std::string(" ") + list[static_cast<int>(m.number(i))];
    } else if (m.code == Code::PARSE_UNCLOSED && i == 4) {
      std::snprintf(buffer, sizeof buffer, " %.10g:%.10g", m.number(4), m.number(5));
      out += buffer;
      ++i;
    } else {
      std::snprintf(buffer, sizeof buffer, " %.10g", m.number(i));
      out += buffer;
    }
  }
  for (size_t i = 2; i < m.texts().size(); ++i) out += " '" + m.texts()[i] + "'";
  return out;
}

template <typename T>
std::string errorOf(const Result<T>& r, std::string_view text) {
  EXPECT_FALSE(r.ok()) << "'" << text << "' parsed, but should not";
  return r.ok() ? "" : describe(r.error);
}
std::string numberError(std::string_view text) { return errorOf(parseNumber(text), text); }
std::string vectorError(std::string_view text) { return errorOf(parseVector(text), text); }
std::string matrixError(std::string_view text) { return errorOf(parseMatrix(text), text); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expectMatrix(const Mat3& m, const double (&rows)[3][3], const std::string& text) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_DOUBLE_EQ(at(m, i, j), rows[i][j]) << "'" << text << "' row " << i << " column " << j;
}

constexpr double k123[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};

// ------------------------------------------------------------ numbers

TEST(ParseNumber, FollowsArithmeticPrecedenceAndLeftAssociativity) {
  EXPECT_EQ(number("1+2*3"), 7);
  EXPECT_EQ(number("(1+2)*3"), 9);
  EXPECT_EQ(number("7-2-1"), 4);
  EXPECT_EQ(number("8/4/2"), 1);
  EXPECT_EQ(number("2*3/4"), 1.5);
  EXPECT_EQ(number("+5"), 5);
  EXPECT_EQ(number("--5"), 5);
}

TEST(ParseNumber, PowerIsRightAssociativeAndBindsTighterThanASign) {
  EXPECT_EQ(number("-2^2"), -4);
  EXPECT_EQ(number("2^-1"), 0.5);
  EXPECT_EQ(number("2^3^2"), 512);
  EXPECT_EQ(number("(-2)^2"), 4);
  EXPECT_EQ(number("-2^-2"), -0.25);
  EXPECT_EQ(number("(-2)^3"), -8);
  EXPECT_DOUBLE_EQ(number("2^0.5"), std::sqrt(2.0));
}

TEST(ParseNumber, ReadsDecimalAndScientificNotation) {
  EXPECT_EQ(number("1e-3"), 1e-3);
  EXPECT_EQ(number("1E3"), 1000);
  EXPECT_EQ(number(".5"), 0.5);
  EXPECT_EQ(number("5."), 5);
  EXPECT_EQ(number("1.5e+2"), 150);
  EXPECT_EQ(number("5.e1"), 50);
  EXPECT_EQ(number("0.1"), 0.1);
  EXPECT_EQ(number("1e-400"), 0);  // underflow is a finite value
}

TEST(ParseNumber, AnEWithoutExponentDigitsIsEulersNumber) {
  EXPECT_DOUBLE_EQ(number("2e"), 2 * std::exp(1.0));
  EXPECT_DOUBLE_EQ(number("e"), std::exp(1.0));
}

TEST(ParseNumber, AcceptsUnicodeOperators) {
  EXPECT_EQ(number("2 \u2212 1"), 1);  // − minus sign
  EXPECT_EQ(number("\u22125"), -5);
  EXPECT_EQ(number("2\u00D73"), 6);    // ×
  EXPECT_EQ(number("2\u00B73"), 6);    // ·
  EXPECT_EQ(number("6\u00F74"), 1.5);  // ÷
}

TEST(ParseNumber, KnowsPiAndEInAnyCase) {
  EXPECT_EQ(number("pi"), kPi);
  EXPECT_EQ(number("\u03C0"), kPi);
  EXPECT_EQ(number("PI"), kPi);
  EXPECT_EQ(number("Pi"), kPi);
  EXPECT_DOUBLE_EQ(number("E"), std::exp(1.0));
}

TEST(ParseNumber, EvaluatesFunctionsInRadians) {
  EXPECT_EQ(number("sqrt(4)"), 2);
  EXPECT_DOUBLE_EQ(number("sin(pi/2)"), 1);
  EXPECT_EQ(number("cos(0)"), 1);
  EXPECT_DOUBLE_EQ(number("tan(pi/4)"), 1);
  EXPECT_DOUBLE_EQ(number("asin(1)"), kPi / 2);
  EXPECT_DOUBLE_EQ(number("acos(-1)"), kPi);
  EXPECT_DOUBLE_EQ(number("atan(1)"), kPi / 4);
  EXPECT_DOUBLE_EQ(number("atan2(1, -1)"), 3 * kPi / 4);
  EXPECT_EQ(number("abs(-3)"), 3);
  EXPECT_DOUBLE_EQ(number("sin(30deg)"), 0.5);
  EXPECT_DOUBLE_EQ(number("SQRT(2)^2"), 2);
  EXPECT_DOUBLE_EQ(number("sin (pi/2)"), 1);
}

TEST(ParseNumber, ANumberAgainstANameOrParenthesisMultiplies) {
  EXPECT_EQ(number("2pi"), 2 * kPi);
  EXPECT_EQ(number("3\u03C0/4"), 3 * kPi / 4);
  EXPECT_EQ(number("2(1+1)"), 4);
  EXPECT_DOUBLE_EQ(number("2sqrt(4)"), 4);
  // The coefficient binds like one number, as on paper.
  EXPECT_DOUBLE_EQ(number("1/2pi"), 1 / (2 * kPi));
  EXPECT_DOUBLE_EQ(number("2pi^2"), 2 * kPi * kPi);
  EXPECT_DOUBLE_EQ(number("-2pi"), -2 * kPi);
}

// As on Casio's calculators: ^ first, then the juxtaposed product, then * /.
TEST(ParseNumber, JuxtapositionBindsLooserThanAPower) {
  EXPECT_EQ(number("3^2(2)"), 18);  // 3²·2, not 3^(2·2) = 81
  EXPECT_DOUBLE_EQ(number("2^3pi"), 8 * kPi);
  EXPECT_DOUBLE_EQ(number("2^-1pi"), kPi / 2);
  EXPECT_EQ(number("2(3)^2"), 18);
  EXPECT_EQ(number("2^3^2(1)"), 512);
  EXPECT_EQ(number("3^(2)(2)"), 18);
  EXPECT_DOUBLE_EQ(number("1/2pi"), 1 / (2 * kPi));  // still tighter than /
  EXPECT_FALSE(parseNumber("3^2 (2)").ok());         // a space ends it, as in 2 pi
  EXPECT_FALSE(parseNumber("(2)(2)").ok());          // only after a number
}

TEST(ParseNumber, DegreeSuffixGivesExactRadians) {
  EXPECT_EQ(number("90deg"), kPi / 2);
  EXPECT_EQ(number("90\u00B0"), kPi / 2);
  EXPECT_EQ(number("90 deg"), kPi / 2);
  EXPECT_EQ(number("90 \u00B0"), kPi / 2);
  EXPECT_EQ(number("(45+45)deg"), kPi / 2);
  EXPECT_EQ(number("180deg"), kPi);
  EXPECT_EQ(number("45deg"), kPi / 4);
  EXPECT_EQ(number("-90deg"), -kPi / 2);
  EXPECT_EQ(number("90DEG"), kPi / 2);
}

TEST(ParseNumber, RadSuffixLeavesTheValue) {
  EXPECT_EQ(number("1rad"), 1);
  EXPECT_EQ(number("pi/2 rad"), kPi / 2);
  EXPECT_EQ(number("(1+1) rad"), 2);
}

TEST(ParseNumber, WhiteSpaceInsideAnExpressionIsFree) {
  EXPECT_EQ(number("1 - 1"), 0);
  EXPECT_EQ(number("1 -1"), 0);
  EXPECT_EQ(number("  1 +  2 "), 3);
  EXPECT_EQ(number("\t1\n+2\r\n"), 3);
  EXPECT_EQ(number("\u00A01\u2009+\u00A02"), 3);  // no-break and thin spaces
  EXPECT_EQ(number("\xEF\xBB\xBF"
                   "7"),
            7);  // byte order mark
}

// ------------------------------------------------------------ angles

TEST(ParseAngle, PlainNumbersAreInTheGivenUnit) {
  EXPECT_EQ(degrees("90"), kPi / 2);
  EXPECT_EQ(degrees("45+45"), kPi / 2);
  EXPECT_EQ(degrees("-180"), -kPi);
  const Result<double> r = parseAngle("1.5", AngleUnit::Rad);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value, 1.5);
}

TEST(ParseAngle, ASuffixOverridesTheUnitOfWhatItFollows) {
  EXPECT_EQ(degrees("pi/2 rad"), kPi / 2);
  EXPECT_EQ(degrees("90\u00B0"), kPi / 2);
  EXPECT_EQ(degrees("90deg"), kPi / 2);
  EXPECT_EQ(degrees("90 deg"), kPi / 2);
  // A plain term beside a suffixed one is in the field's unit.
  EXPECT_DOUBLE_EQ(degrees("90deg + 0.5"), kPi / 2 + 0.5 / 180 * kPi);
  const Result<double> r = parseAngle("90deg", AngleUnit::Rad);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value, kPi / 2);
}

TEST(ParseAngle, WithoutASuffixTheWholeValueIsInTheUnit) {
  EXPECT_DOUBLE_EQ(degrees("pi/2"), kPi / 2 / 180 * kPi);
  const Result<double> r = parseAngle("pi/2", AngleUnit::Rad);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value, kPi / 2);
}

TEST(ParseAngle, ReportsErrorsLikeParseNumber) {
  const Result<double> r = parseAngle("90 +", AngleUnit::Deg);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(describe(r.error), "PARSE_UNEXPECTED 1:5 operand end ''");
  EXPECT_FALSE(parseAngle("", AngleUnit::Rad).ok());
  EXPECT_FALSE(parseAngle("1e400", AngleUnit::Deg).ok());
}

// ------------------------------------------------------------ units (v1.2)

double numberIn(std::string_view text, AngleUnit unit) {
  const Result<double> r = parseNumber(text, unit);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

double angleIn(std::string_view text, AngleUnit unit) {
  const Result<double> r = parseAngle(text, unit);
  EXPECT_TRUE(r.ok()) << "'" << text << "': " << r.error;
  return r.value;
}

std::string errorIn(std::string_view text, AngleUnit unit) { return errorOf(parseNumber(text, unit), text); }

constexpr AngleUnit kDeg = AngleUnit::Deg, kRad = AngleUnit::Rad;

TEST(ParseUnits, InDegreeModeTrigonometryReadsAPlainArgumentInDegrees) {
  // The lecture's matrix typed on a calculator in degree mode.
  EXPECT_EQ(numberIn("cos(60)", kDeg), 0.5);
  EXPECT_DOUBLE_EQ(numberIn("cos(30)", kDeg), std::sqrt(3.0) / 2);
  EXPECT_EQ(numberIn("tan(45)", kDeg), 1);
  // In radian mode, and in v1's parseNumber, a plain argument is radians.
  EXPECT_EQ(numberIn("cos(30)", kRad), std::cos(30.0));
  EXPECT_EQ(number("cos(30)"), std::cos(30.0));
  // A suffixed argument is in its own unit in either mode.
  EXPECT_DOUBLE_EQ(numberIn("cos(pi/6 rad)", kDeg), std::sqrt(3.0) / 2);
  EXPECT_EQ(numberIn("sin(30deg)", kRad), 0.5);
}

TEST(ParseUnits, DegreeArgumentsAreExactAtTheAnglesOfTheLecture) {
  // Reduced exactly and converted in double-double: no 6.1e-17 for cos 90°.
  for (AngleUnit unit : {kDeg, kRad}) {
    EXPECT_EQ(numberIn("sin(30deg)", unit), 0.5);
    EXPECT_EQ(numberIn("cos(90deg)", unit), 0);
    EXPECT_EQ(numberIn("cos(60deg)", unit), 0.5);
    EXPECT_EQ(numberIn("sin(150deg)", unit), 0.5);
    EXPECT_EQ(numberIn("sin(-30deg)", unit), -0.5);
    EXPECT_EQ(numberIn("cos(180deg)", unit), -1);
    EXPECT_EQ(numberIn("sin(180deg)", unit), 0);
    EXPECT_EQ(numberIn("sin(720deg)", unit), 0);
    EXPECT_EQ(numberIn("cos(270deg)", unit), 0);
    EXPECT_EQ(numberIn("sin(45deg)", unit), std::sqrt(2.0) / 2);
    EXPECT_EQ(numberIn("tan(45deg)", unit), 1);
    EXPECT_EQ(numberIn("tan(135deg)", unit), -1);
  }
  EXPECT_FALSE(parseNumber("tan(90)", kDeg).ok());  // exactly infinite
  // Reduced exactly: 1e6° is 280°; sin(1e6·π/180) in radians is 3e-13 off.
  EXPECT_EQ(numberIn("sin(1e6)", kDeg), numberIn("-cos(10)", kDeg));
}

TEST(ParseUnits, InverseTrigonometryGivesAnAngle) {
  EXPECT_EQ(angleIn("asin(1)", kDeg), kPi / 2);  // not asin(1) degrees
  EXPECT_EQ(numberIn("asin(1)", kDeg), kPi / 2);
  EXPECT_EQ(angleIn("atan2(1, 1)", kDeg), kPi / 4);
  EXPECT_EQ(angleIn("acos(0) + 90", kDeg), kPi);  // angle + plain in unit
  EXPECT_EQ(numberIn("asin(1)/2", kDeg), kPi / 4);
}

TEST(ParseUnits, AnAngleAndAPlainNumberAddInTheUnit) {
  EXPECT_EQ(angleIn("45 + 45deg", kDeg), kPi / 2);
  EXPECT_EQ(numberIn("45 + 45deg", kDeg), kPi / 2);
  EXPECT_DOUBLE_EQ(angleIn("1rad + 90", kDeg), 1 + kPi / 2);
  EXPECT_DOUBLE_EQ(angleIn("2*45deg - 45", kDeg), kPi / 4);
  EXPECT_DOUBLE_EQ(angleIn("90deg + 0.5", kDeg), kPi / 2 + 0.5 / 180 * kPi);
  // In radian mode the plain term is radians.
  EXPECT_DOUBLE_EQ(angleIn("45 + 45deg", kRad), 45 + kPi / 4);
  EXPECT_DOUBLE_EQ(number("45 + 45deg"), 45 + kPi / 4);
  // Only sums reach across: a product's plain factor stays plain.
  EXPECT_EQ(numberIn("2*45deg", kRad), kPi / 2);
}

TEST(ParseUnits, ProductsAndQuotientsOfAnglesFollowTheirUnits) {
  EXPECT_EQ(numberIn("90deg/45deg", kRad), 2);  // angle ÷ angle is plain
  EXPECT_EQ(numberIn("90deg/(pi/4 rad)", kRad), 2);
  EXPECT_EQ(angleIn("90deg/45deg", kDeg), 2.0 / 180 * kPi);  // plain: 2°
  EXPECT_EQ(numberIn("90deg*2", kRad), kPi);
  EXPECT_EQ(numberIn("90deg/2", kRad), kPi / 4);
  EXPECT_EQ(numberIn("abs(-30deg)", kRad), kPi / 6);
  EXPECT_EQ(numberIn("-(90deg)", kRad), -kPi / 2);
}

TEST(ParseUnits, ASuffixOnADivisorMakesAnAngleOfTheQuotient) {
  for (AngleUnit unit : {kDeg, kRad}) {
    EXPECT_EQ(angleIn("pi/2 rad", unit), kPi / 2);  // the contract's example
    EXPECT_EQ(numberIn("pi/2 rad", unit), kPi / 2);
    EXPECT_EQ(numberIn("180/2deg", unit), kPi / 2);
    EXPECT_EQ(numberIn("1/2deg", unit), 0.5 / 180 * kPi);
    EXPECT_EQ(numberIn("3\u03C0/4 rad", unit), 3 * kPi / 4);
    EXPECT_EQ(numberIn("1/2pi rad", unit), 1 / (2 * kPi));
    EXPECT_EQ(numberIn("1/-2deg", unit), -0.5 / 180 * kPi);
  }
}

// The contract: a plain result is read in parseAngle's unit, and pi is a
// plain number, so in a degree field pi/2 is 1.5708°, as on a calculator in
// degree mode; a quarter turn is pi/2 rad.
TEST(ParseUnits, PlainPiOverTwoInADegreeFieldIsPiOverTwoDegrees) {
  EXPECT_EQ(angleIn("pi/2", kDeg), kPi / 2 / 180 * kPi);
  EXPECT_EQ(angleIn("pi/2", kRad), kPi / 2);
  EXPECT_EQ(numberIn("pi/2", kDeg), kPi / 2);  // plain, as it is
}

TEST(ParseUnits, TheUnitNeverReachesIntoAnExponent) {
  // The fuzz finding: 3^32(32+0deg) is 3^32 times an angle, in every reading.
  for (AngleUnit unit : {kDeg, kRad}) {
    const double n = numberIn("3^32(32+0deg)", unit);
    EXPECT_EQ(angleIn("3^32(32+0deg)", unit), n);
    EXPECT_DOUBLE_EQ(n, std::pow(3.0, 32) * (unit == kDeg ? 32 * kPi / 180 : 32));
    EXPECT_EQ(numberIn("2^sin(30)", unit), std::pow(2.0, numberIn("sin(30)", unit)));
  }
  EXPECT_EQ(numberIn("2^sin(30)", kDeg), std::sqrt(2.0));
}

TEST(ParseUnits, ErrorsNameTheColumnAndWhatIsWrong) {
  const auto expectError = [](const char* text, const char* expected) {
    for (AngleUnit unit : {kDeg, kRad}) {
      EXPECT_EQ(errorIn(text, unit), expected) << text;
      EXPECT_EQ(errorOf(parseAngle(text, unit), text), expected) << text;
    }
  };
  expectError("asin(1)deg", "PARSE_UNIT_ON_ANGLE 1:8 'deg'");
  expectError("(30deg)rad", "PARSE_UNIT_ON_ANGLE 1:8 'rad'");
  expectError("90deg deg", "PARSE_SECOND_UNIT 1:7 'deg'");
  expectError("2^(30deg)", "PARSE_ANGLE_EXPONENT 1:3");
  expectError("2^3deg", "PARSE_ANGLE_EXPONENT 1:3");
  expectError("(30deg)^2", "PARSE_ANGLE_POWER 1:8");
  expectError("30deg*30deg", "PARSE_ANGLE_PRODUCT 1:6");
  expectError("asin(1)*acos(0)", "PARSE_ANGLE_PRODUCT 1:8");
  expectError("1/(30deg)", "PARSE_DIVIDE_BY_ANGLE 1:2");
  expectError("2/asin(1)", "PARSE_DIVIDE_BY_ANGLE 1:2");
  expectError("sqrt(4deg)", "PARSE_ANGLE_ARGUMENT 1:1 'sqrt'");
  expectError("1 + asin(30deg)", "PARSE_ANGLE_ARGUMENT 1:5 'asin'");
  expectError("atan2(1deg, 1)", "PARSE_ANGLE_ARGUMENT 1:1 'atan2'");
}

TEST(ParseUnits, VectorsAndMatricesReadTheirEntriesInTheUnit) {
  const Result<Mat3> m = parseMatrix("1 0 0; 0 cos(30) -sin(30); 0 sin(30) cos(30)", kDeg);
  ASSERT_TRUE(m.ok()) << m.error;
  const double c = std::sqrt(3.0) / 2;
  const double expected[3][3] = {{1, 0, 0}, {0, c, -0.5}, {0, 0.5, c}};
  expectMatrix(m.value, expected, "rotation by 30 degrees about x");
  const Result<Vec3> v = parseVector("cos(60), 90deg, 90", kDeg);
  ASSERT_TRUE(v.ok()) << v.error;
  EXPECT_EQ(v.value, Vec3(0.5, kPi / 2, 90));  // plain entries as they are
  EXPECT_EQ(vector("cos(60), 90deg, 90").x, std::cos(60.0));
}

TEST(ParseUnits, AngleVectorsReadPlainEntriesInTheUnit) {
  const Result<Vec3> v = parseAngleVector("0, 45+45deg, 90", kDeg);
  ASSERT_TRUE(v.ok()) << v.error;
  EXPECT_EQ(v.value, Vec3(0, kPi / 2, kPi / 2));
  const Result<Vec3> r = parseAngleVector("[pi/2 rad, 1, asin(1)]", kRad);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.value, Vec3(kPi / 2, 1, kPi / 2));
  EXPECT_FALSE(parseAngleVector("1 2", kDeg).ok());
}

// ------------------------------------------------------------ vectors

TEST(ParseVector, AcceptsCommasSpacesAndOptionalBrackets) {
  for (const char* text : {"[1, 2, 3]", "(1 2 3)", "1,2,3", "1 2 3", " 1 , 2 , 3 ", "[1 2 3]", "(1, 2, 3)", "[ 1,2 3 ]",
                           "np.array([1, 2, 3])", "array([1, 2, 3])", "1\n2\n3", "1\r\n2\r\n3\r\n"}) {
    const Vec3 v = vector(text);
    EXPECT_EQ(v, Vec3(1, 2, 3)) << text;
  }
}

TEST(ParseVector, WhiteSpaceBeforeASignStartsANewEntry) {
  EXPECT_EQ(vector("0 -1 0"), Vec3(0, -1, 0));
  EXPECT_EQ(vector("1 - 1 2 3"), Vec3(0, 2, 3));
  EXPECT_EQ(vector("1-1 2 3"), Vec3(0, 2, 3));
  EXPECT_EQ(vector("1 +2 3"), Vec3(1, 2, 3));
  EXPECT_EQ(vector("1 + 2 3 4"), Vec3(3, 3, 4));
  EXPECT_EQ(vector("0, -1, +1"), Vec3(0, -1, 1));
  EXPECT_EQ(vector("[1 -1, 0]"), Vec3(1, -1, 0));
  EXPECT_EQ(vector("2*-1 0 0"), Vec3(-2, 0, 0));
  EXPECT_EQ(vector("\u22121 \u22122 \u22123"), Vec3(-1, -2, -3));
}

TEST(ParseVector, InsideParenthesesASignIsBinaryAgain) { EXPECT_EQ(vector("(1 -1) 2 3"), Vec3(0, 2, 3)); }

TEST(ParseVector, CommasInsideACallSeparateItsArguments) {
  EXPECT_DOUBLE_EQ(vector("atan2(1, 2) 0 0").x, std::atan2(1.0, 2.0));
  const Vec3 v = vector("[atan2(1, 2), atan2(0, -1), 0]");
  EXPECT_DOUBLE_EQ(v.x, std::atan2(1.0, 2.0));
  EXPECT_DOUBLE_EQ(v.y, kPi);
}

TEST(ParseVector, AnEntryMayStartWithParentheses) {
  EXPECT_EQ(vector("(1+2) 3 4"), Vec3(3, 3, 4));
  EXPECT_EQ(vector("(1+2)*2 0 0"), Vec3(6, 0, 0));
  EXPECT_FALSE(parseVector("((1, 2, 3))").ok());  // one entry, with commas
}

TEST(ParseVector, EntriesAreExpressions) {
  const Vec3 v = vector("pi/2 -pi 1e-3");
  EXPECT_EQ(v, Vec3(kPi / 2, -kPi, 1e-3));
  EXPECT_EQ(vector("90deg 45 deg 0"), Vec3(kPi / 2, kPi / 4, 0));
  EXPECT_EQ(vector("sqrt(2)/2, sqrt(2)/2, 0"), Vec3(std::sqrt(2.0) / 2, std::sqrt(2.0) / 2, 0));
}

TEST(ParseVector, CountsEntries) {
  EXPECT_EQ(vectorError("1 2"), "PARSE_ENTRY_COUNT 1:4 2 0");      // ends at 4
  EXPECT_EQ(vectorError("1 2 3 4"), "PARSE_ENTRY_COUNT 1:7 4 0");  // entry 4
  EXPECT_EQ(vectorError("[]"), "PARSE_ENTRY_COUNT 1:2 0 0");
  // Columns count code points: each π is two bytes but one column.
  EXPECT_EQ(vectorError("\u03C0 \u03C0 \u03C0 \u03C0"), "PARSE_ENTRY_COUNT 1:7 4 0");
}

TEST(ParseVector, ReportsBracketsAndSeparators) {
  EXPECT_EQ(vectorError("[1, 2, 3"), "PARSE_UNCLOSED 1:9 close-bracket 1:1 end ''");
  EXPECT_EQ(vectorError("1 2 3]"), "PARSE_CLOSES_NOTHING 1:6 ']'");
  EXPECT_EQ(vectorError("(1, 2"), "PARSE_UNCLOSED 1:6 close-paren 1:1 end ''");
  EXPECT_EQ(vectorError("1(2)3"), "PARSE_UNEXPECTED 1:5 separator text '3'");
  EXPECT_EQ(vectorError("1 2 3; 4 5 6"), "PARSE_SEMICOLON_IN_VECTOR 1:6");
  EXPECT_EQ(vectorError("[1,,2,3]"), "PARSE_UNEXPECTED 1:4 operand text ','");
  EXPECT_EQ(vectorError("1,2,3,"), "PARSE_UNEXPECTED 1:7 operand end ''");
  EXPECT_EQ(vectorError("(1 2 3) + 1"), "PARSE_UNEXPECTED 1:9 end text '+'");
}

// ------------------------------------------------------------ matrices

TEST(ParseMatrix, RowsSeparatedBySemicolonsAreRowsAsTyped) {
  const Mat3 m = matrix("1 2 3; 4 5 6; 7 8 9");
  EXPECT_EQ(at(m, 0, 1), 2);  // row 0, column 1
  EXPECT_EQ(at(m, 1, 0), 4);
  expectMatrix(m, k123, "1 2 3; 4 5 6; 7 8 9");
  expectMatrix(matrix("1,2,3;4,5,6;7,8,9"), k123, "commas");
  expectMatrix(matrix("1 2 3; 4 5 6; 7 8 9;"), k123, "trailing ;");
}

TEST(ParseMatrix, NestedBracketsWithCommasOrSpaces) {
  for (const char* text : {"[[1,2,3],[4,5,6],[7,8,9]]", "[[1 2 3] [4 5 6] [7 8 9]]", "[[1 2 3],[4 5 6],[7 8 9]]",
                           "[ [1, 2, 3], [4, 5, 6], [7, 8, 9] ]", "[[1,2,3],\n [4,5,6],\n [7,8,9]]",
                           "[[1 2 3]\n [4 5 6]\n [7 8 9]]", "[1,2,3]\n[4,5,6]\n[7,8,9]", "[1 2 3] [4 5 6] [7 8 9]"})
    expectMatrix(matrix(text), k123, text);
}

TEST(ParseMatrix, OneRowALineWithAnyLineEndings) {
  for (const char* text :
       {"1 2 3\n4 5 6\n7 8 9", "1 2 3\r\n4 5 6\r\n7 8 9\r\n", "\n\n1 2 3\n4 5 6\n7 8 9\n\n\n",
        "1 2 3   \n4 5 6\t\n7 8 9  ", "1 2 3\n\n4 5 6\n  \n7 8 9", "1 2 3\r4 5 6\r7 8 9", "1, 2, 3\n4, 5, 6\n7, 8, 9"})
    expectMatrix(matrix(text), k123, text);
}

TEST(ParseMatrix, AcceptsMatlabAndNumpyNotation) {
  for (const char* text :
       {"[1 2 3; 4 5 6; 7 8 9]", "[1 2 3\n 4 5 6\n 7 8 9]", "[1 2 3;\n 4 5 6;\n 7 8 9]\n",
        "[1, 2, 3; 4, 5, 6; 7, 8, 9]", "np.array([[1,2,3],[4,5,6],[7,8,9]])", "numpy.array([[1,2,3],[4,5,6],[7,8,9]])",
        "array([[1., 2., 3.],\n       [4., 5., 6.],\n       [7., 8., 9.]])",
        "Matrix([[1, 2, 3], [4, 5, 6], [7, 8, 9]])"})
    expectMatrix(matrix(text), k123, text);
}

TEST(ParseMatrix, EntriesAreExpressions) {
  const std::string text = "cos(30deg) -sin(30deg) 0; sin(30deg) cos(30deg) 0; 0 0 1";
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  const double expected[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  expectMatrix(matrix(text), expected, text);
}

TEST(ParseMatrix, ALineBreakInsideParenthesesIsWhiteSpace) {
  expectMatrix(matrix("1 (2\n+0) 3\n4 5 6\n7 8 9"), k123, "paren");
}

TEST(ParseMatrix, CountsEntriesPerRow) {
  // count, then the row (from 1); the place is where the row ends, or where
  // entry 4 starts.
  EXPECT_EQ(matrixError("1 0 0; 0 1; 0 0 1"), "PARSE_ENTRY_COUNT 1:11 2 2");
  EXPECT_EQ(matrixError("1 0 0 0 1 0 0 0 1"), "PARSE_ENTRY_COUNT 1:7 9 1");
  EXPECT_EQ(matrixError("1 0 0;; 0 1 0; 0 0 1"), "PARSE_ENTRY_COUNT 1:7 0 2");
  EXPECT_EQ(matrixError("[1 0 0; 0 1 0; 0 0]"), "PARSE_ENTRY_COUNT 1:19 2 3");
}

TEST(ParseMatrix, CountsRows) {
  EXPECT_EQ(matrixError("1 0 0; 0 1 0; 0 0 1; 1 1 1"), "PARSE_ROW_COUNT 1:22 4");
  EXPECT_EQ(matrixError("1 0 0; 0 1 0"), "PARSE_ROW_COUNT 1:13 2");
  EXPECT_EQ(matrixError("[[1,0,0],[0,1,0]]"), "PARSE_ROW_COUNT 1:17 2");
}

TEST(ParseMatrix, MultiLineMessagesNameTheLine) {
  EXPECT_EQ(matrixError("1 0 0\n0 1\n0 0 1"), "PARSE_ENTRY_COUNT 2:4* 2 2");
  EXPECT_EQ(matrixError("1 0 0\n0 1 0\n0 0 1\n1 2 3"), "PARSE_ROW_COUNT 4:1* 4");
  EXPECT_EQ(matrixError("1 0 0\n0 1 0\n0 0 1 +"), "PARSE_UNEXPECTED 3:8* operand end ''");
  EXPECT_EQ(matrixError("1 0 0\n0 1 +\n0 0 1"), "PARSE_UNEXPECTED 2:6* operand line-end ''");
}

TEST(ParseMatrix, ReportsBrackets) {
  EXPECT_EQ(matrixError("[[1,0,0],[0,1,0],[0,0,1]"), "PARSE_UNCLOSED 1:25 close-bracket 1:1 end ''");
  EXPECT_EQ(matrixError("np.array([[1,0,0],[0,1,0],[0,0,1]]"), "PARSE_UNCLOSED 1:35 close-paren 1:9 end ''");
  EXPECT_EQ(matrixError("[[1,0,0],[0,1,0],[0,0,1]] x"), "PARSE_UNEXPECTED 1:27 end text 'x'");
}

// ------------------------------------------------------------ errors

TEST(ParseErrors, SayWhatWasExpectedAndAtWhichColumn) {
  EXPECT_EQ(numberError("1 + 2 * )"), "PARSE_UNEXPECTED 1:9 operand text ')'");
  EXPECT_EQ(numberError("1 +"), "PARSE_UNEXPECTED 1:4 operand end ''");
  EXPECT_EQ(numberError("1 2"), "PARSE_UNEXPECTED 1:3 operator-or-end text '2'");
  EXPECT_EQ(numberError("(1+2"), "PARSE_UNCLOSED 1:5 close-paren 1:1 end ''");
  EXPECT_EQ(numberError("1+2)"), "PARSE_CLOSES_NOTHING 1:4 ')'");
  EXPECT_EQ(numberError("2 pi"), "PARSE_UNEXPECTED 1:3 operator-or-end text 'pi'");
}

TEST(ParseErrors, ColumnsCountCodePoints) {
  EXPECT_EQ(numberError("\u03C0\u00D72 + )"), "PARSE_UNEXPECTED 1:7 operand text ')'");
  EXPECT_EQ(numberError("\u22121\u00B0 \u00B0"), "PARSE_SECOND_UNIT 1:5 '\u00B0'");
}

TEST(ParseErrors, LinesAreNamedOnlyForMultiLineText) {
  EXPECT_EQ(numberError("1 +\n2 +\n)"), "PARSE_UNEXPECTED 3:1* operand text ')'");
  EXPECT_EQ(numberError("1 + )\n"), "PARSE_UNEXPECTED 1:5 operand text ')'");
  EXPECT_EQ(numberError("\n\n1 + )"), "PARSE_UNEXPECTED 3:5 operand text ')'");
}

TEST(ParseErrors, EmptyTextAsksForWhatTheReadingWants) {
  for (const char* text : {"", "   ", "\n\n", "\t\r\n"}) {
    EXPECT_EQ(numberError(text), "PARSE_EMPTY number");
    EXPECT_EQ(vectorError(text), "PARSE_EMPTY vector");
    EXPECT_EQ(matrixError(text), "PARSE_EMPTY matrix");
  }
}

TEST(ParseErrors, NonFiniteValuesAreErrors) {
  EXPECT_EQ(numberError("1e400"), "PARSE_NUMBER_TOO_LARGE 1:1");
  EXPECT_EQ(numberError("1e308*10"), "PARSE_RESULT_TOO_LARGE 1:6");
  EXPECT_EQ(numberError("10^400"), "PARSE_RESULT_TOO_LARGE 1:3");
  EXPECT_EQ(numberError("2^2^2^2^2"), "PARSE_RESULT_TOO_LARGE 1:2");
  EXPECT_EQ(numberError("-1e308-1e308"), "PARSE_RESULT_TOO_LARGE 1:7");
  EXPECT_EQ(vectorError("1 1e400 0"), "PARSE_NUMBER_TOO_LARGE 1:3");
  EXPECT_EQ(matrixError("1 0 0; 0 1e999 0; 0 0 1"), "PARSE_NUMBER_TOO_LARGE 1:10");
}

TEST(ParseErrors, DivisionByZero) {
  EXPECT_EQ(numberError("1/0"), "PARSE_DIVISION_BY_ZERO 1:2");
  EXPECT_EQ(numberError("1 / (1-1)"), "PARSE_DIVISION_BY_ZERO 1:3");
  EXPECT_EQ(numberError("0/0"), "PARSE_DIVISION_BY_ZERO 1:2");
  EXPECT_EQ(numberError("0^-1"), "PARSE_ZERO_TO_NEGATIVE_POWER 1:2");
}

TEST(ParseErrors, FunctionsOutsideTheirDomain) {
  EXPECT_EQ(numberError("sqrt(-1)"), "PARSE_SQRT_OF_NEGATIVE 1:1 -1");
  EXPECT_EQ(numberError("1 + asin(2)"), "PARSE_OUTSIDE_UNIT_RANGE 1:5 2 'asin'");
  EXPECT_EQ(numberError("acos(-1.5)"), "PARSE_OUTSIDE_UNIT_RANGE 1:1 -1.5 'acos'");
  EXPECT_EQ(numberError("(-8)^(1/3)"), "PARSE_NEGATIVE_TO_FRACTIONAL_POWER 1:5");
  // The fuzzer's UBSan finding: a huge argument is a number param as it is.
  EXPECT_EQ(numberError("sqrt(-79012345678901234567890)"), "PARSE_SQRT_OF_NEGATIVE 1:1 -7.901234568e+22");
}

TEST(ParseErrors, MisusedFunctions) {
  EXPECT_EQ(numberError("sin 3"), "PARSE_CALL_WITHOUT_PAREN 1:5 text 'sin' '3'");
  EXPECT_EQ(numberError("sin()"), "PARSE_UNEXPECTED 1:5 operand text ')'");
  EXPECT_EQ(numberError("atan2(1)"), "PARSE_ARITY 1:1 2 1 'atan2'");
  EXPECT_EQ(numberError("sqrt(1, 2)"), "PARSE_ARITY 1:1 1 2 'sqrt'");
}

TEST(ParseErrors, MisusedUnits) {
  EXPECT_EQ(numberError("deg"), "PARSE_UNIT_FIRST 1:1 'deg'");
  EXPECT_EQ(numberError("\u00B0"), "PARSE_UNIT_FIRST 1:1 '\u00B0'");
  EXPECT_EQ(numberError("90deg deg"), "PARSE_SECOND_UNIT 1:7 'deg'");
  EXPECT_EQ(numberError("90deg rad"), "PARSE_SECOND_UNIT 1:7 'rad'");
}

TEST(ParseErrors, UnknownNamesAreShownUnlessTheyReadAsNonFinite) {
  EXPECT_EQ(numberError("2 * foo"), "PARSE_UNKNOWN_NAME 1:5 'foo'");
  EXPECT_EQ(numberError("banana"), "PARSE_UNKNOWN_NAME 1:1 ''");
  EXPECT_EQ(numberError("information"), "PARSE_UNKNOWN_NAME 1:1 ''");
  // Shown up to 41 characters; the sentence cuts at 40 and adds "...".
  EXPECT_EQ(numberError(std::string(50, 'x')), "PARSE_UNKNOWN_NAME 1:1 '" + std::string(41, 'x') + "'");
}

TEST(ParseErrors, NaNAndInfinityAreNotFiniteNumbers) {
  for (const char* text : {"NaN", "nan", "Infinity", "inf", "INF", "\u221E"})
    EXPECT_EQ(numberError(text), "PARSE_NOT_FINITE_NAME 1:1") << text;
  EXPECT_EQ(numberError("-Infinity"), "PARSE_NOT_FINITE_NAME 1:2");
  EXPECT_EQ(numberError("1 + NaN"), "PARSE_NOT_FINITE_NAME 1:5");
  EXPECT_EQ(vectorError("NaN 0 0"), "PARSE_NOT_FINITE_NAME 1:1");
  EXPECT_EQ(matrixError("1 0 0; 0 Infinity 0; 0 0 1"), "PARSE_NOT_FINITE_NAME 1:10");
}

TEST(ParseErrors, NamesCharactersThatDoNotBelong) {
  EXPECT_EQ(numberError("1 @ 2"), "PARSE_UNEXPECTED 1:3 operator-or-end text '@'");
  EXPECT_EQ(numberError("\xFF"), "PARSE_UNEXPECTED 1:1 operand byte 'FF'");
  EXPECT_EQ(numberError("1 \xC3"), "PARSE_UNEXPECTED 1:3 operator-or-end byte 'C3'");
  EXPECT_EQ(numberError("\xC0\xAF"), "PARSE_UNEXPECTED 1:1 operand byte 'C0'");
  EXPECT_EQ(numberError("\xED\xA0\x80"), "PARSE_UNEXPECTED 1:1 operand byte 'ED'");
  EXPECT_EQ(numberError("1\0"s), "PARSE_UNEXPECTED 1:2 operator-or-end control '0000'");
  EXPECT_EQ(numberError("\u00E9"), "PARSE_UNEXPECTED 1:1 operand text '\u00E9'");
  EXPECT_EQ(numberError("1\u202E"),  // not shown: it would reverse the text
            "PARSE_UNEXPECTED 1:2 operator-or-end invisible '202E'");
}

// Every error from a broad set of bad inputs (for some readings; 1e is 1·e)
// is the fuzz target's well-formed error: a PARSE_ code, valid UTF-8, no NaN or
// Infinity, a place inside the text.
TEST(ParseErrors, EveryErrorIsWellFormed) {
  const std::vector<std::string> bad = {"1 +",
                                        "(",
                                        ")",
                                        "1/0",
                                        "sqrt(-1)",
                                        "asin(2)",
                                        "1e400",
                                        "NaN",
                                        "Infinity",
                                        "nan 0 0",
                                        "foo",
                                        "1 2 3 4",
                                        "1 2",
                                        "[1,2,3",
                                        "1 0 0; 0 1",
                                        "[[1,0,0]]",
                                        "\xFF\xFE",
                                        "1\0"s + "2",
                                        "deg",
                                        "2^^2",
                                        "atan2(1,2,3)",
                                        "1..2",
                                        "1.2.3",
                                        "., ., .",
                                        "[[[",
                                        "]]]",
                                        "np.array(",
                                        "array([1,2,3]",
                                        "sin",
                                        "inferior",
                                        "nano",
                                        "\u221E",
                                        "1e",
                                        "e+",
                                        "1 0 0\n0 1 0\n0 0 1\n0",
                                        "[1 0 0\n0 1 0",
                                        "(1 2 3",
                                        std::string(300, '('),
                                        std::string(300, '-') + "1"};
  for (const std::string& text : bad) {
    EXPECT_EQ(fuzz::violatedInvariant(text), nullptr) << text;
  }
}

// ------------------------------------------------------------ hostile input

TEST(ParseHostile, NestingIsLimitedWithAMessage) {
  const std::string deep(1000000, '(');
  EXPECT_EQ(numberError(deep), "PARSE_TOO_DEEP 1:201 200");
  EXPECT_TRUE(contains(vectorError(deep), "PARSE_TOO_DEEP"));
  EXPECT_TRUE(contains(matrixError("[" + deep), "PARSE_TOO_DEEP"));
  EXPECT_TRUE(contains(numberError(std::string(1000000, '-') + "1"), "PARSE_TOO_DEEP"));
  std::string powers;
  for (int i = 0; i < 100000; ++i) powers += "1^";
  EXPECT_TRUE(contains(numberError(powers + "1"), "PARSE_TOO_DEEP"));
  std::string calls;
  for (int i = 0; i < 100000; ++i) calls += "2sin(";
  EXPECT_TRUE(contains(numberError(calls), "PARSE_TOO_DEEP"));
}

TEST(ParseHostile, NestingJustBelowTheLimitWorks) {
  const int depth = 199;
  EXPECT_EQ(number(std::string(depth, '(') + "1" + std::string(depth, ')')), 1);
}

TEST(ParseHostile, AMillionCharactersParseInLinearTime) {
  std::string sum;
  for (int i = 0; i < 500000; ++i) sum += "+1";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(number(sum), 500000);
  EXPECT_EQ(vector(sum + " 0 0").x, 500000);
  EXPECT_EQ(numberError(std::string(1000000, '9')), "PARSE_NUMBER_TOO_LARGE 1:1");
  EXPECT_EQ(number("0." + std::string(1000000, '0') + "1"), 0);
  EXPECT_EQ(numberError(std::string(1000000, ' ')), "PARSE_EMPTY number");
  EXPECT_TRUE(contains(numberError(std::string(1000000, 'x')), "PARSE_UNKNOWN_NAME 1:1"));
  EXPECT_EQ(matrixError(std::string(1000000, '\n') + "1"), "PARSE_ENTRY_COUNT 1000001:2 1 1");
  std::string rows;
  while (rows.size() < 1000000) rows += "1 0 0;";
  EXPECT_TRUE(contains(matrixError(rows), "PARSE_ROW_COUNT 1:19"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10);
}

TEST(ParseHostile, RandomBytesKeepEveryPromiseOfTheFuzzTarget) {
  std::mt19937 random(20240601);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 64);
  for (int n = 0; n < 5000; ++n) {
    std::string text(static_cast<size_t>(length(random)), '\0');
    for (char& c : text) c = static_cast<char>(byte(random));
    const char* problem = fuzz::violatedInvariant(text);
    EXPECT_EQ(problem, nullptr) << problem;
  }
}

// Random strings over the grammar's own alphabet reach deep into the parser;
// whatever they parse to must be finite.
TEST(ParseHostile, RandomExpressionsKeepEveryPromiseOfTheFuzzTarget) {
  const std::vector<std::string> pieces = {"1",      "0",      "2.5",       "1e3",   "e",    "pi",  "\u03C0", "+",
                                           "-",      "*",      "/",         "^",     "(",    ")",   "[",      "]",
                                           ",",      ";",      " ",         "\n",    "deg",  "rad", "\u00B0", "sin(",
                                           "cos(",   "atan2(", "sqrt(",     "asin(", "abs(", "30",  "90deg",  "32",
                                           "\u2212", "\u00D7", "np.array(", "1e308", "NaN",  "\r\n"};
  std::mt19937 random(7);
  std::uniform_int_distribution<size_t> pick(0, pieces.size() - 1);
  std::uniform_int_distribution<int> length(0, 30);
  for (int n = 0; n < 5000; ++n) {
    std::string text;
    for (int k = length(random); k > 0; --k) text += pieces[pick(random)];
    const char* problem = fuzz::violatedInvariant(text);
    EXPECT_EQ(problem, nullptr) << "'" << text << "': " << problem;
  }
}

// ------------------------------------------------------------ fuzzing

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The fuzzer's seeds and every finding it made, with the fuzzer's own checks
// (cpp/fuzz/parse_invariants.hpp): a finding stays fixed.
TEST(ParseFuzzInputs, KeepEveryPromiseOfTheFuzzTarget) {
  const std::filesystem::path here = std::filesystem::path(__FILE__).parent_path();
  size_t count = 0;
  for (const char* folder : {"parse_corpus", "parse_regressions"}) {
    for (const auto& entry : std::filesystem::directory_iterator(here / folder)) {
      const std::string text = readFile(entry.path());
      const char* problem = fuzz::violatedInvariant(text);
      EXPECT_EQ(problem, nullptr) << entry.path().filename() << ": " << (problem ? problem : "");
      ++count;
    }
  }
  EXPECT_GE(count, 16u);
}

// Issue 10's finding: parseAngle(text, deg) was 1.9e14 where parseNumber(text)
// overflowed, because the degrees of a mixed sum reached into an exponent
// (3^32(32+0deg)). Now every reading of one unit agrees.
TEST(ParseFuzzInputs, TheUnitOfAMixedSumNoLongerReachesIntoAnExponent) {
  const std::string text =
      "1+3^32-1+1*3^-3^-+1sin(32+0deg)  +2+3^+1sin(32+0deg)  "
      "+2+3^32(32+0deg)+3^32-1+1*3^-3^-+1sin(32+0deg)  "
      "+2+3^32(32+0deg)+3^32-1+1*3^-3^-+1sin(32+0deg)  "
      "+2+3^32-1+3^32-1+1*3^-3^-+1sin(32+0deg)  +2+3^+1sin(32+0deg)  "
      "+2+3^32\u2212\n4";
  EXPECT_EQ(fuzz::violatedInvariant(text), nullptr);
  for (AngleUnit unit : {AngleUnit::Deg, AngleUnit::Rad}) {
    const Result<double> n = parseNumber(text, unit);
    const Result<double> a = parseAngle(text, unit);
    ASSERT_TRUE(n.ok()) << n.error;  // 3^32 times an angle: finite
    ASSERT_TRUE(a.ok()) << a.error;
    EXPECT_EQ(a.value, n.value);  // the result is an angle
  }
}

}  // namespace
}  // namespace rotlab
