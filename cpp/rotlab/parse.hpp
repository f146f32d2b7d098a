// Text a person types into the page: numbers, vectors and matrices written as
// expressions (contract v1, "Text input").
//
// Expressions
//   + - * / ^ and parentheses; ^ is right-associative and binds tighter than a
//   sign: -2^2 = -4, 2^-1 = 0.5, 2^3^2 = 512. Constants pi, π, e; functions
//   sqrt sin cos tan asin acos atan atan2(y, x) abs, in radians. Names ignore
//   case. Numbers 12, .5, 5., 1e-3, 1E3 (a digit must follow the e, so 2e is
//   2·e). The Unicode minus − is '-', × · ⋅ are '*', ÷ is '/'.
//   A number written directly against a name or '(' multiplies it and binds
//   like one number, as on paper: 2pi, 3π/4, 2(1+1), and 1/2pi = 1/(2pi).
//   A unit after a number, constant, parenthesis or call, with or without a
//   space: deg or ° gives radians (value / 180 * pi, so 90deg is exactly the
//   double pi/2; (45+45)deg is pi/2), rad leaves the value as it is.
//
// Rows (a vector, each row of a matrix)
//   Exactly 3 entries separated by commas and/or white space. White space
//   separates entries, so "0 -1 0" is three entries: a + or - after white
//   space and directly against what follows starts a new entry, while "1 - 1"
//   and "1-1" are one. Commas inside a call separate its arguments.
//
// Errors
//   Every failure is a Result with a message for a student that says what was
//   expected and where: "at column 7" (columns from 1, in Unicode code points),
//   or "at line 2, column 3" when the text has content on several lines. A
//   value that is not finite (1e400, 1/0, sqrt(-1)) is an error. Any byte
//   string, invalid UTF-8 included, gives a Result; nesting deeper than 200
//   levels is an error, so the parser's stack use is bounded.
#pragma once

#include <string_view>

#include "result.hpp"
#include "types.hpp"

namespace rotlab {

enum class AngleUnit { Deg, Rad };

// One expression; white space inside it is free ("1 -1" is 0). Units
// convert: parseNumber("90deg") is pi/2.
Result<double> parseNumber(std::string_view text);

// One row of 3 entries, optionally in [ ] or ( ), or wrapped as numpy prints
// it: "1, 0, 0", "[1 0 0]", "(1, 2, 3)", "np.array([1, 2, 3])". Line breaks
// are white space, so a column typed one entry a line works too.
Result<Vec3> parseVector(std::string_view text);

// 3 rows, at(m, i, j) = row i, column j as typed. Rows are separated by ';'
// or line breaks ("1 0 0; 0 1 0; 0 0 1", one row a line), or each in
// brackets: "[[1,0,0],[0,1,0],[0,0,1]]" with commas or spaces. Also MATLAB
// "[1 0 0; 0 1 0; 0 0 1]" and numpy "np.array([[...]])" / "array([[...]])"
// as printed over several lines. CRLF, blank lines around the rows and
// trailing white space are fine; a trailing ';' is allowed.
Result<Mat3> parseMatrix(std::string_view text);

// An angle in radians. A text without a deg, ° or rad suffix is a value in
// `unit`: with Deg, "90" and "45+45" are pi/2, and "asin(1)" is asin(1)
// degrees. Where suffixes appear they say the unit of what they follow, and
// a sum that mixes suffixed and plain terms reads the plain terms in `unit`:
// with Deg, "90°", "pi/2 rad", "45 + 45deg" are pi/2 and "1rad + 90" is
// 1 + pi/2.
Result<double> parseAngle(std::string_view text, AngleUnit unit);

}  // namespace rotlab
