// Text a person types into the page: numbers, vectors and matrices written as
// expressions (contract v1.2, "Text input" and "Units inside expressions").
//
// Expressions
//   + - * / ^ and parentheses; ^ is right-associative and binds tighter than a
//   sign: -2^2 = -4, 2^-1 = 0.5, 2^3^2 = 512. Constants pi, π, e; functions
//   sqrt sin cos tan asin acos atan atan2(y, x) abs. Names ignore case.
//   Numbers 12, .5, 5., 1e-3, 1E3 (a digit must follow the e, so 2e is 2·e).
//   The Unicode minus − is '-', × · ⋅ are '*', ÷ is '/'.
//
// Juxtaposition
//   A number, or a number raised to a power, written directly against a name
//   or '(' multiplies it, and binds tighter than * and / but looser than ^:
//   2pi, 3π/4, 2(1+1), 1/2pi = 1/(2pi), 2pi^2 = 2(pi^2), 3^2(2) = 18 (3²·2),
//   2^3pi = 8pi. This is the order of Casio's scientific calculators
//   (fx-991MS, fx-570/991ES PLUS user's guides, "Calculation Priority
//   Sequence": powers, then implied multiplication, then × ÷); TI and
//   WolframAlpha agree that ^ comes first (3^2(2) = 18), and differ only in
//   reading 1/2pi as pi/2, which we do not follow: on paper 1/2π is 1/(2π).
//   A space ends a juxtaposition: "2 pi" is an error, in a row two entries.
//
// Units: plain numbers and angles (contract v1.2)
//   Every value is a plain number or an angle.
//   - A deg, ° or rad suffix makes an angle of the number, constant,
//     parenthesised expression or call just before it, with or without a
//     space: 90deg, 90 °, (45+45)deg, 2pi rad. A suffix on what is already an
//     angle is an error (asin(1)deg, (30deg)rad, 90deg deg).
//   - A suffix on a divisor makes an angle of the quotient: pi/2 rad is
//     (pi/2) rad and 1/2deg is half a degree. A plain number divided by an
//     angle would mean "per radian" or "per degree" (its value depends on the
//     unit), so the contract's "with 'deg', pi/2 rad is π/2" can only mean
//     this; 1/(30deg) and 1/asin(1) are errors.
//   - sin, cos, tan take an angle; a plain argument is an angle in the unit
//     of the call (AngleUnit), so with Deg cos(30) is cos 30°, as on a
//     calculator in degree mode. Arguments in degrees are reduced exactly
//     and converted in double-double, so sin(30) is exactly 0.5 and cos(90)
//     exactly 0 in degree mode, and so are sin(30deg) and cos(90deg).
//   - asin, acos, atan, atan2 take plain numbers and return angles.
//   - angle ± plain reads the plain term as an angle in the unit, so with Deg
//     45 + 45deg is 90°, and 1rad + 90 is 1 + π/2 radians.
//   - angle × plain and angle ÷ plain are angles; angle ÷ angle is plain
//     (90deg/45deg = 2). angle × angle is an error, as is an angle raised to
//     a power and the square root of an angle: 30°·30° is 900 deg² or
//     0.274 rad² depending on the unit, which is the ambiguity this typing
//     exists to remove, while a ratio of angles is the same in every unit.
//     Write such a value with plain numbers: (pi/6)^2.
//   - An exponent must be plain: 2^(30deg) is an error, 2^sin(30) is fine.
//     By the first rule 2^3deg is 2^(3deg), an error too; write (2^3)deg.
//   - abs keeps the kind: abs(-30deg) is 30°.
//   - pi and e are plain numbers.
//   At the end parseNumber, parseVector and parseMatrix give an angle in
//   radians and a plain number as it is; parseAngle reads a plain result in
//   its unit. So with Deg, parseAngle("pi/2") is π/2 degrees (0.0274 rad):
//   pi/2 is a plain number like 1.5708, and a degree field reads a plain
//   number in degrees, as the contract says and as a calculator in degree
//   mode does; write pi/2 rad for a quarter turn. The unit never reaches
//   inside an exponent or a function's result: what a subexpression is does
//   not depend on where it stands.
//
// Rows (a vector, each row of a matrix)
//   Exactly 3 entries separated by commas and/or white space. White space
//   separates entries, so "0 -1 0" is three entries: a + or - after white
//   space and directly against what follows starts a new entry, while "1 - 1"
//   and "1-1" are one. Commas inside a call separate its arguments.
//
// Errors
//   Every failure is a Result whose error is a Message with a PARSE_ code
//   (wire/codes/text.cjs; sentences in js/messages/text.cjs) and its params:
//   function and argument, left empty here for the api layer to fill in;
//   line and column (from 1, columns in Unicode code points) and multiline
//   (the text has content on several lines, so the sentence names the line);
//   what was expected and what was found (a token, and the text as typed).
//   PARSE_EMPTY alone has no place: an empty text has no character to point
//   at. A value that is not finite (1e400, 1/0, sqrt(-1)) is an error. Any
//   byte string, invalid UTF-8 included, gives a Result, and every text
//   param is valid UTF-8; nesting deeper than 200 levels is an error
//   (PARSE_TOO_DEEP), so the parser's stack use is bounded. For one unit,
//   parseNumber, parseAngle, parseVector and parseMatrix read an expression
//   the same way: an entry (T) of a vector or matrix is accepted, with the
//   same value, exactly when parseNumber(T) is (cpp/fuzz/parse_invariants.hpp
//   checks this and the rest for any bytes).
#pragma once

#include <string_view>

#include "result.hpp"
#include "types.hpp"

namespace rotlab {

enum class AngleUnit { Deg, Rad };

// One expression; white space inside it is free ("1 -1" is 0). `unit` is the
// unit of a plain number where an angle is needed (see Units above); the
// result is an angle in radians or a plain number as it is:
// parseNumber("90deg") is pi/2, parseNumber("cos(60)", Deg) is 0.5.
Result<double> parseNumber(std::string_view text, AngleUnit unit = AngleUnit::Rad);

// One row of 3 entries, optionally in [ ] or ( ), or wrapped as numpy prints
// it: "1, 0, 0", "[1 0 0]", "(1, 2, 3)", "np.array([1, 2, 3])". Line breaks
// are white space, so a column typed one entry a line works too. Each entry
// as parseNumber reads it.
Result<Vec3> parseVector(std::string_view text, AngleUnit unit = AngleUnit::Rad);

// 3 rows, at(m, i, j) = row i, column j as typed. Rows are separated by ';'
// or line breaks ("1 0 0; 0 1 0; 0 0 1", one row a line), or each in
// brackets: "[[1,0,0],[0,1,0],[0,0,1]]" with commas or spaces. Also MATLAB
// "[1 0 0; 0 1 0; 0 0 1]" and numpy "np.array([[...]])" / "array([[...]])"
// as printed over several lines. CRLF, blank lines around the rows and
// trailing white space are fine; a trailing ';' is allowed. Each entry as
// parseNumber reads it: with Deg, "1 0 0; 0 cos(30) -sin(30); ..." is a
// rotation by 30° about x.
Result<Mat3> parseMatrix(std::string_view text, AngleUnit unit = AngleUnit::Rad);

// An angle in radians: as parseNumber, but a plain result is read in `unit`.
// With Deg, "90", "45+45", "90°", "pi/2 rad", "45 + 45deg" are pi/2,
// "1rad + 90" is 1 + pi/2, "asin(1)" is pi/2 (asin gives an angle) and
// "pi/2" is pi/2 degrees.
Result<double> parseAngle(std::string_view text, AngleUnit unit);

// A row of 3 angles in radians (a rotation vector's or Euler angles'
// components): the rows of parseVector, each entry read as parseAngle reads
// a text, so with Deg "0, 0, 90" is (0, 0, pi/2).
Result<Vec3> parseAngleVector(std::string_view text, AngleUnit unit);

}  // namespace rotlab
