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

template <typename T>
std::string errorOf(const Result<T>& r, std::string_view text) {
  EXPECT_FALSE(r.ok()) << "'" << text << "' parsed, but should not";
  return r.error;
}
std::string numberError(std::string_view text) {
  return errorOf(parseNumber(text), text);
}
std::string vectorError(std::string_view text) {
  return errorOf(parseVector(text), text);
}
std::string matrixError(std::string_view text) {
  return errorOf(parseMatrix(text), text);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// JavaScript must never show a student the words NaN or Infinity.
bool mentionsNonFinite(const std::string& message) {
  std::string lower;
  for (char c : message)
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return contains(lower, "nan") || contains(lower, "inf");
}

void expectMatrix(const Mat3& m, const double (&rows)[3][3],
                  const std::string& text) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_DOUBLE_EQ(at(m, i, j), rows[i][j])
          << "'" << text << "' row " << i << " column " << j;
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
  EXPECT_FALSE(parseNumber("3^2 (2)").ok());  // a space ends it, as in 2 pi
  EXPECT_FALSE(parseNumber("(2)(2)").ok());   // only after a number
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
  EXPECT_TRUE(contains(r.error, "column 5")) << r.error;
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

std::string errorIn(std::string_view text, AngleUnit unit) {
  return errorOf(parseNumber(text, unit), text);
}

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
    EXPECT_DOUBLE_EQ(n,
                     std::pow(3.0, 32) * (unit == kDeg ? 32 * kPi / 180 : 32));
    EXPECT_EQ(numberIn("2^sin(30)", unit),
              std::pow(2.0, numberIn("sin(30)", unit)));
  }
  EXPECT_EQ(numberIn("2^sin(30)", kDeg), std::sqrt(2.0));
}

TEST(ParseUnits, ErrorsNameTheColumnAndWhatIsWrong) {
  const auto expectError = [](const char* text, const char* part) {
    for (AngleUnit unit : {kDeg, kRad}) {
      const std::string m = errorIn(text, unit);
      EXPECT_TRUE(contains(m, part)) << text << ": " << m;
      EXPECT_EQ(parseAngle(text, unit).error, m);
    }
  };
  expectError("asin(1)deg",
              "the unit 'deg' at column 8 follows a value that is already an "
              "angle");
  expectError("(30deg)rad", "the unit 'rad' at column 8 follows a value that");
  expectError("90deg deg", "second unit 'deg' at column 7");
  expectError("2^(30deg)",
              "the exponent at column 3 is an angle: an exponent must be a "
              "plain number");
  expectError("2^3deg", "the exponent at column 3 is an angle");
  expectError("(30deg)^2", "an angle raised to a power at column 8");
  expectError("30deg*30deg", "an angle times an angle at column 6");
  expectError("asin(1)*acos(0)", "an angle times an angle at column 8");
  expectError("1/(30deg)", "a plain number divided by an angle at column 2");
  expectError("2/asin(1)", "a plain number divided by an angle at column 2");
  expectError("sqrt(4deg)",
              "sqrt at column 1 takes a plain number, not an angle");
  expectError("1 + asin(30deg)", "asin at column 5 takes a plain number");
  expectError("atan2(1deg, 1)", "atan2 at column 1 takes a plain number");
}

TEST(ParseUnits, VectorsAndMatricesReadTheirEntriesInTheUnit) {
  const Result<Mat3> m =
      parseMatrix("1 0 0; 0 cos(30) -sin(30); 0 sin(30) cos(30)", kDeg);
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
  for (const char* text :
       {"[1, 2, 3]", "(1 2 3)", "1,2,3", "1 2 3", " 1 , 2 , 3 ", "[1 2 3]",
        "(1, 2, 3)", "[ 1,2 3 ]", "np.array([1, 2, 3])", "array([1, 2, 3])",
        "1\n2\n3", "1\r\n2\r\n3\r\n"}) {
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

TEST(ParseVector, InsideParenthesesASignIsBinaryAgain) {
  EXPECT_EQ(vector("(1 -1) 2 3"), Vec3(0, 2, 3));
}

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
  EXPECT_EQ(vector("sqrt(2)/2, sqrt(2)/2, 0"),
            Vec3(std::sqrt(2.0) / 2, std::sqrt(2.0) / 2, 0));
}

TEST(ParseVector, CountsEntries) {
  std::string m = vectorError("1 2");
  EXPECT_TRUE(contains(m, "expected 3 entries, found 2")) << m;
  EXPECT_TRUE(contains(m, "column 4")) << m;
  m = vectorError("1 2 3 4");
  EXPECT_TRUE(contains(m, "expected 3 entries, found 4")) << m;
  EXPECT_TRUE(contains(m, "column 7")) << m;
  m = vectorError("[]");
  EXPECT_TRUE(contains(m, "found 0")) << m;
  // Columns count code points: each π is two bytes but one column.
  m = vectorError("\u03C0 \u03C0 \u03C0 \u03C0");
  EXPECT_TRUE(contains(m, "entry 4 starts at column 7")) << m;
}

TEST(ParseVector, ReportsBracketsAndSeparators) {
  std::string m = vectorError("[1, 2, 3");
  EXPECT_EQ(m,
            "expected ']' at column 9 to close the '[' at column 1, found the "
            "end of the text");
  m = vectorError("1 2 3]");
  EXPECT_TRUE(contains(m, "']' at column 6")) << m;
  m = vectorError("(1, 2");
  EXPECT_TRUE(contains(m, "expected ')' at column 6")) << m;
  m = vectorError("1(2)3");
  EXPECT_TRUE(contains(m, "expected an operator, ',' or a space at column 5"))
      << m;
  m = vectorError("1 2 3; 4 5 6");
  EXPECT_TRUE(contains(m, "';' at column 6")) << m;
  m = vectorError("[1,,2,3]");
  EXPECT_TRUE(contains(m, "expected a number, a name or '(' at column 4")) << m;
  m = vectorError("1,2,3,");
  EXPECT_TRUE(contains(m, "column 7")) << m;
  m = vectorError("(1 2 3) + 1");
  EXPECT_TRUE(contains(m, "expected the end of the text at column 9")) << m;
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
  for (const char* text :
       {"[[1,2,3],[4,5,6],[7,8,9]]", "[[1 2 3] [4 5 6] [7 8 9]]",
        "[[1 2 3],[4 5 6],[7 8 9]]", "[ [1, 2, 3], [4, 5, 6], [7, 8, 9] ]",
        "[[1,2,3],\n [4,5,6],\n [7,8,9]]", "[[1 2 3]\n [4 5 6]\n [7 8 9]]",
        "[1,2,3]\n[4,5,6]\n[7,8,9]", "[1 2 3] [4 5 6] [7 8 9]"})
    expectMatrix(matrix(text), k123, text);
}

TEST(ParseMatrix, OneRowALineWithAnyLineEndings) {
  for (const char* text :
       {"1 2 3\n4 5 6\n7 8 9", "1 2 3\r\n4 5 6\r\n7 8 9\r\n",
        "\n\n1 2 3\n4 5 6\n7 8 9\n\n\n", "1 2 3   \n4 5 6\t\n7 8 9  ",
        "1 2 3\n\n4 5 6\n  \n7 8 9", "1 2 3\r4 5 6\r7 8 9",
        "1, 2, 3\n4, 5, 6\n7, 8, 9"})
    expectMatrix(matrix(text), k123, text);
}

TEST(ParseMatrix, AcceptsMatlabAndNumpyNotation) {
  for (const char* text :
       {"[1 2 3; 4 5 6; 7 8 9]", "[1 2 3\n 4 5 6\n 7 8 9]",
        "[1 2 3;\n 4 5 6;\n 7 8 9]\n", "[1, 2, 3; 4, 5, 6; 7, 8, 9]",
        "np.array([[1,2,3],[4,5,6],[7,8,9]])",
        "numpy.array([[1,2,3],[4,5,6],[7,8,9]])",
        "array([[1., 2., 3.],\n       [4., 5., 6.],\n       [7., 8., 9.]])",
        "Matrix([[1, 2, 3], [4, 5, 6], [7, 8, 9]])"})
    expectMatrix(matrix(text), k123, text);
}

TEST(ParseMatrix, EntriesAreExpressions) {
  const std::string text =
      "cos(30deg) -sin(30deg) 0; sin(30deg) cos(30deg) 0; 0 0 1";
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  const double expected[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  expectMatrix(matrix(text), expected, text);
}

TEST(ParseMatrix, ALineBreakInsideParenthesesIsWhiteSpace) {
  expectMatrix(matrix("1 (2\n+0) 3\n4 5 6\n7 8 9"), k123, "paren");
}

TEST(ParseMatrix, CountsEntriesPerRow) {
  std::string m = matrixError("1 0 0; 0 1; 0 0 1");
  EXPECT_EQ(m,
            "expected 3 entries in row 2, found 2 (the row ends at column 11)");
  m = matrixError("1 0 0 0 1 0 0 0 1");
  EXPECT_TRUE(contains(m, "expected 3 entries in row 1, found 9")) << m;
  EXPECT_TRUE(contains(m, "column 7")) << m;
  m = matrixError("1 0 0;; 0 1 0; 0 0 1");
  EXPECT_TRUE(contains(m, "in row 2, found 0")) << m;
  m = matrixError("[1 0 0; 0 1 0; 0 0]");
  EXPECT_TRUE(contains(m, "in row 3, found 2")) << m;
}

TEST(ParseMatrix, CountsRows) {
  std::string m = matrixError("1 0 0; 0 1 0; 0 0 1; 1 1 1");
  EXPECT_EQ(m, "expected 3 rows, found 4 (row 4 starts at column 22)");
  m = matrixError("1 0 0; 0 1 0");
  EXPECT_TRUE(contains(m, "expected 3 rows, found 2")) << m;
  EXPECT_TRUE(contains(m, "column 13")) << m;
  m = matrixError("[[1,0,0],[0,1,0]]");
  EXPECT_TRUE(contains(m, "expected 3 rows, found 2")) << m;
}

TEST(ParseMatrix, MultiLineMessagesNameTheLine) {
  std::string m = matrixError("1 0 0\n0 1\n0 0 1");
  EXPECT_EQ(m,
            "expected 3 entries in row 2, found 2 (the row ends at line 2, "
            "column 4)");
  m = matrixError("1 0 0\n0 1 0\n0 0 1\n1 2 3");
  EXPECT_TRUE(contains(m, "row 4 starts at line 4, column 1")) << m;
  m = matrixError("1 0 0\n0 1 0\n0 0 1 +");
  EXPECT_TRUE(
      contains(m, "expected a number, a name or '(' at line 3, column 8"))
      << m;
}

TEST(ParseMatrix, ReportsBrackets) {
  std::string m = matrixError("[[1,0,0],[0,1,0],[0,0,1]");
  EXPECT_TRUE(contains(m, "expected ']' at column 25 to close the '['")) << m;
  m = matrixError("np.array([[1,0,0],[0,1,0],[0,0,1]]");
  EXPECT_TRUE(contains(m, "expected ')' at column 35")) << m;
  m = matrixError("[[1,0,0],[0,1,0],[0,0,1]] x");
  EXPECT_TRUE(contains(m, "expected the end of the text at column 27")) << m;
}

// ------------------------------------------------------------ errors

TEST(ParseErrors, SayWhatWasExpectedAndAtWhichColumn) {
  EXPECT_EQ(numberError("1 + 2 * )"),
            "expected a number, a name or '(' at column 9, found ')'");
  EXPECT_EQ(numberError("1 +"),
            "expected a number, a name or '(' at column 4, found the end of "
            "the text");
  EXPECT_EQ(numberError("1 2"),
            "expected an operator or the end of the text at column 3, found "
            "'2'");
  EXPECT_EQ(numberError("(1+2"),
            "expected ')' at column 5 to close the '(' at column 1, found the "
            "end of the text");
  EXPECT_TRUE(contains(numberError("1+2)"), "')' at column 4"));
  EXPECT_TRUE(contains(numberError("2 pi"), "column 3"));
}

TEST(ParseErrors, ColumnsCountCodePoints) {
  EXPECT_TRUE(contains(numberError("\u03C0\u00D72 + )"), "at column 7"));
  EXPECT_TRUE(contains(numberError("\u22121\u00B0 \u00B0"), "at column 5"));
}

TEST(ParseErrors, LinesAreNamedOnlyForMultiLineText) {
  EXPECT_TRUE(contains(numberError("1 +\n2 +\n)"), "at line 3, column 1"));
  const std::string m = numberError("1 + )\n");
  EXPECT_TRUE(contains(m, "at column 5")) << m;
  EXPECT_FALSE(contains(m, "line")) << m;
  EXPECT_TRUE(contains(numberError("\n\n1 + )"), "at column 5"));
}

TEST(ParseErrors, EmptyTextAsksForANumber) {
  for (const char* text : {"", "   ", "\n\n", "\t\r\n"}) {
    EXPECT_EQ(numberError(text), "expected a number, but the text is empty");
    EXPECT_TRUE(contains(vectorError(text), "expected a vector of 3 numbers"));
    EXPECT_TRUE(contains(matrixError(text), "expected a matrix of 3 rows"));
  }
}

TEST(ParseErrors, NonFiniteValuesAreErrors) {
  EXPECT_EQ(numberError("1e400"),
            "the number at column 1 is too large (not a finite number)");
  EXPECT_EQ(numberError("1e308*10"),
            "the result at column 6 is too large (not a finite number)");
  EXPECT_TRUE(contains(numberError("10^400"), "not a finite number"));
  EXPECT_TRUE(contains(numberError("2^2^2^2^2"), "not a finite number"));
  EXPECT_TRUE(contains(numberError("-1e308-1e308"), "not a finite number"));
  EXPECT_TRUE(contains(vectorError("1 1e400 0"), "column 3"));
  EXPECT_TRUE(contains(matrixError("1 0 0; 0 1e999 0; 0 0 1"), "column 10"));
}

TEST(ParseErrors, DivisionByZero) {
  EXPECT_EQ(numberError("1/0"), "division by zero at column 2");
  EXPECT_EQ(numberError("1 / (1-1)"), "division by zero at column 3");
  EXPECT_EQ(numberError("0/0"), "division by zero at column 2");
  EXPECT_TRUE(contains(numberError("0^-1"), "0 raised to a negative power"));
}

TEST(ParseErrors, FunctionsOutsideTheirDomain) {
  EXPECT_EQ(numberError("sqrt(-1)"),
            "sqrt of a negative number at column 1 (found -1)");
  EXPECT_EQ(numberError("1 + asin(2)"),
            "asin needs a value between -1 and 1 at column 5 (found 2)");
  EXPECT_TRUE(contains(numberError("acos(-1.5)"),
                       "acos needs a value between -1 and 1"));
  EXPECT_TRUE(contains(numberError("(-8)^(1/3)"), "fractional power"));
}

TEST(ParseErrors, MisusedFunctions) {
  EXPECT_EQ(numberError("sin 3"),
            "expected '(' after sin at column 5, found '3'");
  EXPECT_TRUE(contains(numberError("sin()"), "column 5"));
  EXPECT_EQ(numberError("atan2(1)"),
            "atan2 at column 1 takes 2 values (y, x), found 1");
  EXPECT_EQ(numberError("sqrt(1, 2)"),
            "sqrt at column 1 takes 1 value, found 2");
}

TEST(ParseErrors, MisusedUnits) {
  EXPECT_EQ(numberError("deg"),
            "the unit 'deg' at column 1 must follow a number or a ')'");
  EXPECT_TRUE(contains(numberError("\u00B0"), "must follow a number"));
  EXPECT_TRUE(
      contains(numberError("90deg deg"), "second unit 'deg' at column 7"));
  EXPECT_TRUE(contains(numberError("90deg rad"), "second unit"));
}

TEST(ParseErrors, UnknownNamesAreQuotedUnlessTheyReadAsNonFinite) {
  std::string m = numberError("2 * foo");
  EXPECT_TRUE(contains(m, "unknown name 'foo' at column 5")) << m;
  EXPECT_TRUE(contains(m, "sqrt")) << m;  // lists what is known
  m = numberError("banana");
  EXPECT_TRUE(contains(m, "unknown name at column 1")) << m;
  m = numberError("information");
  EXPECT_FALSE(contains(m, "information")) << m;
}

TEST(ParseErrors, NaNAndInfinityAreNotFiniteNumbers) {
  for (const char* text : {"NaN", "nan", "Infinity", "-Infinity", "inf", "INF",
                           "\u221E", "1 + NaN"}) {
    const std::string m = numberError(text);
    EXPECT_TRUE(contains(m, "not a finite number at column")) << text << m;
    EXPECT_FALSE(mentionsNonFinite(m)) << m;
  }
  EXPECT_FALSE(mentionsNonFinite(vectorError("NaN 0 0")));
  EXPECT_FALSE(mentionsNonFinite(matrixError("1 0 0; 0 Infinity 0; 0 0 1")));
}

TEST(ParseErrors, NamesCharactersThatDoNotBelong) {
  EXPECT_EQ(numberError("1 @ 2"),
            "expected an operator or the end of the text at column 3, found "
            "'@'");
  EXPECT_TRUE(contains(numberError("\xFF"), "not UTF-8 text (0xFF)"));
  EXPECT_TRUE(contains(numberError("1 \xC3"), "column 3"));    // truncated
  EXPECT_TRUE(contains(numberError("\xC0\xAF"), "0xC0"));      // overlong
  EXPECT_TRUE(contains(numberError("\xED\xA0\x80"), "0xED"));  // surrogate
  EXPECT_TRUE(contains(numberError("1\0"s), "control character (U+0000)"));
  EXPECT_TRUE(contains(numberError("1\0"s), "column 2"));
  EXPECT_TRUE(contains(numberError("\u00E9"), "'\u00E9'"));
  EXPECT_TRUE(contains(numberError("1\u202E"), "U+202E"));  // not echoed
}

// Every message from a broad set of bad inputs: non-empty, valid UTF-8,
// never NaN or Infinity, and placed at a column unless the text is empty.
TEST(ParseErrors, EveryMessageIsFitForAStudent) {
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
    const std::string messages[] = {
        parseNumber(text).error, parseVector(text).error,
        parseMatrix(text).error, parseAngle(text, AngleUnit::Deg).error};
    for (const std::string& m : messages) {
      if (m.empty()) continue;  // that reading accepted it
      EXPECT_FALSE(mentionsNonFinite(m)) << m;
      EXPECT_TRUE(isValidUtf8(m)) << m;
      EXPECT_TRUE(contains(m, "column")) << text << ": " << m;
    }
  }
}

// ------------------------------------------------------------ hostile input

TEST(ParseHostile, NestingIsLimitedWithAMessage) {
  const std::string deep(1000000, '(');
  const std::string m = numberError(deep);
  EXPECT_TRUE(contains(m, "too many nested")) << m;
  EXPECT_TRUE(contains(m, "column 201")) << m;
  EXPECT_TRUE(contains(vectorError(deep), "too many nested"));
  EXPECT_TRUE(contains(matrixError("[" + deep), "too many nested"));
  EXPECT_TRUE(contains(numberError(std::string(1000000, '-') + "1"),
                       "too many nested"));
  std::string powers;
  for (int i = 0; i < 100000; ++i) powers += "1^";
  EXPECT_TRUE(contains(numberError(powers + "1"), "too many nested"));
  std::string calls;
  for (int i = 0; i < 100000; ++i) calls += "2sin(";
  EXPECT_TRUE(contains(numberError(calls), "too many nested"));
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
  EXPECT_TRUE(contains(numberError(std::string(1000000, '9')), "too large"));
  EXPECT_EQ(number("0." + std::string(1000000, '0') + "1"), 0);
  EXPECT_TRUE(contains(numberError(std::string(1000000, ' ')), "empty"));
  EXPECT_TRUE(contains(numberError(std::string(1000000, 'x')), "unknown"));
  EXPECT_TRUE(contains(matrixError(std::string(1000000, '\n') + "1"),
                       "expected 3 entries in row 1, found 1"));
  std::string rows;
  while (rows.size() < 1000000) rows += "1 0 0;";
  EXPECT_TRUE(contains(matrixError(rows), "expected 3 rows, found"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  EXPECT_LT(seconds, 10);
}

TEST(ParseHostile, RandomBytesAlwaysGiveAResult) {
  std::mt19937 random(20240601);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 64);
  for (int n = 0; n < 20000; ++n) {
    std::string text(static_cast<size_t>(length(random)), '\0');
    for (char& c : text) c = static_cast<char>(byte(random));
    const Result<double> a = parseNumber(text);
    const Result<Vec3> v = parseVector(text);
    const Result<Mat3> m = parseMatrix(text);
    for (const std::string* e : {&a.error, &v.error, &m.error}) {
      EXPECT_TRUE(isValidUtf8(*e));
      EXPECT_FALSE(mentionsNonFinite(*e)) << *e;
    }
    if (a.ok()) {
      EXPECT_TRUE(std::isfinite(a.value));
    }
  }
}

// Random strings over the grammar's own alphabet reach deep into the parser;
// whatever they parse to must be finite.
TEST(ParseHostile, RandomExpressionsKeepEveryPromiseOfTheFuzzTarget) {
  const std::vector<std::string> pieces = {
      "1",      "0",      "2.5",       "1e3",   "e",    "pi",  "\u03C0", "+",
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
  const std::filesystem::path here =
      std::filesystem::path(__FILE__).parent_path();
  size_t count = 0;
  for (const char* folder : {"parse_corpus", "parse_regressions"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(here / folder)) {
      const std::string text = readFile(entry.path());
      const char* problem = fuzz::violatedInvariant(text);
      EXPECT_EQ(problem, nullptr)
          << entry.path().filename() << ": " << (problem ? problem : "");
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
