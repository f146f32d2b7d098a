// What every text entry point promises for any bytes (parse.hpp), checked by
// the libFuzzer target (parse_fuzzer.cpp) and, over the committed corpus and
// regression inputs, by the native tests (tests/native/parse_test.cpp).
//
// For each unit:
// - parseNumber, parseAngle, parseVector, parseAngleVector and parseMatrix
//   give a Result (no crash, UB, leak or hang: the sanitizers and libFuzzer's
//   -timeout see to those); an accepted value is finite;
// - an error is well-formed: a PARSE_ code with function and argument,
//   every text param valid UTF-8 and none but those two saying NaN or
//   Infinity, and its line and column (and an opener's) within the text;
// - parseNumber and parseAngle accept the same texts with the same errors
//   (they differ only in how a plain result is read), and so do parseVector
//   and parseAngleVector;
// - one grammar: "0,0,(T)" as a vector and "0 0 0;0 0 0;0 0 (T)" as a matrix
//   are accepted exactly when parseNumber(T) is, with the same value bit for
//   bit (T that closes the parenthesis itself, or that reaches the nesting
//   limit only one level deeper, excepted). This is the invariant the fuzz
//   finding of issue 10 broke: parseAngle(T, deg) finite where parseNumber(T)
//   overflowed.
// Across units nothing is promised: cos(30) differs, and 1e308*cos(0)deg...
// may overflow in one unit only.
#pragma once

#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include "../../tests/native/utf8.hpp"
#include "rotlab/parse.hpp"

namespace rotlab::fuzz {

inline bool mentionsNonFinite(std::string_view message) {
  std::string lower(message);
  for (char& c : lower)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
}

// The length in bytes of the character at s[i] as the parser counts columns
// (parse.cpp, decodeUtf8): a valid shortest-form sequence is one, any other
// byte one of its own.
inline size_t characterLength(std::string_view s, size_t i) {
  const unsigned char b0 = static_cast<unsigned char>(s[i]);
  size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    low = b0 == 0xE0 ? 0xA0 : 0x80;
    high = b0 == 0xED ? 0x9F : 0xBF;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    low = b0 == 0xF0 ? 0x90 : 0x80;
    high = b0 == 0xF4 ? 0x8F : 0xBF;
  }
  if (n == 0 || i + n > s.size()) return 1;
  for (size_t k = 1; k < n; ++k) {
    const unsigned char b = static_cast<unsigned char>(s[i + k]);
    if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return 1;
  }
  return n;
}

// Lines (from 1) and the most characters on one of them, with line breaks
// as the parser reads them (CRLF, LF, CR).
struct Extent {
  size_t lines = 1, longest = 0;
};

inline Extent extentOf(std::string_view text) {
  Extent e;
  size_t column = 0;
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '\r' || text[i] == '\n') {
      i += text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n' ? 2 : 1;
      ++e.lines;
      column = 0;
      continue;
    }
    i += characterLength(text, i);
    if (++column > e.longest) e.longest = column;
  }
  return e;
}

// A place (line, column from 1) lies within the text: columns up to one past
// the longest line (the end of the text has a column).
inline bool within(const Extent& e, double line, double column) {
  return line >= 1 && line <= static_cast<double>(e.lines) && column >= 1 &&
         column <= static_cast<double>(e.longest + 1);
}

// Every PARSE_ code but PARSE_EMPTY starts its numbers with line, column and
// multiline (wire/codes/text.cjs); PARSE_UNCLOSED has the opener's line and
// column after its expected token.
inline const char* checkPlaces(const Message& m, std::string_view text) {
  if (m.code == Code::PARSE_EMPTY) return m.count() == 1 ? nullptr : "PARSE_EMPTY with a place";
  if (m.count() < 3) return "a PARSE_ error without line, column and multiline";
  const Extent e = extentOf(text);
  if (!within(e, m.number(0), m.number(1))) return "an error whose line or column is outside the text";
  if (m.number(2) != 0 && m.number(2) != 1) return "multiline is not a bool";
  if (m.code == Code::PARSE_UNCLOSED && !within(e, m.number(4), m.number(5)))
    return "an opener whose line or column is outside the text";
  return nullptr;
}

inline bool sameMessage(const Message& a, const Message& b) {
  if (a.code != b.code || a.count() != b.count() || a.texts() != b.texts()) return false;
  for (int i = 0; i < a.count(); ++i)
    if (a.number(i) != b.number(i)) return false;
  return true;
}

template <typename T>
const char* checkResult(const Result<T>& r, std::string_view text) {
  if (r.ok()) return nullptr;
  if (std::string_view(codeName(r.error.code)).substr(0, 6) != "PARSE_")
    return "an error whose code is not the parser's";
  const auto& texts = r.error.texts();
  if (texts.size() < 2) return "an error without function and argument";
  for (size_t i = 0; i < texts.size(); ++i) {
    if (!isValidUtf8(texts[i])) return "a text param that is not UTF-8";
    if (i >= 2 && mentionsNonFinite(texts[i])) return "a text param that says NaN or Infinity";
  }
  return checkPlaces(r.error, text);
}

inline bool finite(double v) { return std::isfinite(v); }
inline bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite(const Mat3& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]); }

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// T's parentheses never close more than T opened, so "(T)" keeps T inside.
inline bool staysInside(std::string_view text) {
  long depth = 0;
  for (char c : text)
    if ((depth += c == '(' ? 1 : c == ')' ? -1 : 0) < 0) return false;
  return true;
}

inline bool tooDeep(const Message& m) { return m.code == Code::PARSE_TOO_DEEP; }

// "0,0,(T)" and "0 0 0;0 0 0;0 0 (T)" against parseNumber(T).
inline const char* checkOneGrammar(std::string_view text, AngleUnit unit, const Result<double>& n) {
  if (!staysInside(text)) return nullptr;
  const std::string t(text);
  const Result<Vec3> v = parseVector("0,0,(" + t + ")", unit);
  if (!(n.ok() && !v.ok() && tooDeep(v.error))) {
    if (v.ok() != n.ok()) return "an entry (T) and parseNumber(T) disagree";
    if (v.ok() && !sameBits(v.value.z, n.value)) return "an entry (T) has another value than parseNumber(T)";
  }
  const Result<Mat3> m = parseMatrix("0 0 0;0 0 0;0 0 (" + t + ")", unit);
  if (!(n.ok() && !m.ok() && tooDeep(m.error))) {
    if (m.ok() != n.ok()) return "a matrix entry (T) and parseNumber disagree";
    if (m.ok() && !sameBits(at(m.value, 2, 2), n.value))
      return "a matrix entry (T) has another value than parseNumber(T)";
  }
  return nullptr;
}

template <typename T>
const char* checkAccepted(const Result<T>& r, std::string_view text) {
  if (const char* problem = checkResult(r, text)) return problem;
  if (r.ok() && !finite(r.value)) return "an accepted value that is not finite";
  return nullptr;
}

// nullptr when every promise holds for this text; otherwise which one broke.
inline const char* violatedInvariant(std::string_view text) {
  for (AngleUnit unit : {AngleUnit::Deg, AngleUnit::Rad}) {
    const Result<double> n = parseNumber(text, unit);
    const Result<double> a = parseAngle(text, unit);
    const Result<Vec3> v = parseVector(text, unit);
    const Result<Vec3> av = parseAngleVector(text, unit);
    const Result<Mat3> m = parseMatrix(text, unit);
    for (const char* problem : {checkAccepted(n, text), checkAccepted(a, text), checkAccepted(v, text),
                                checkAccepted(av, text), checkAccepted(m, text)})
      if (problem) return problem;
    if (a.ok() != n.ok() || !sameMessage(a.error, n.error)) return "parseAngle and parseNumber disagree on one unit";
    if (av.ok() != v.ok() || !sameMessage(av.error, v.error))
      return "parseAngleVector and parseVector disagree on one unit";
    if (const char* problem = checkOneGrammar(text, unit, n)) return problem;
    // HOOK(parseRotation): when cpp/rotlab/rotation_text.hpp is on main,
    // check parseRotation(text, {unit, wxyz and xyzw}) here the same way:
    // checkAccepted on its Result (every number in it finite), and its
    // errors' line and column within the text.
  }
  return nullptr;
}

}  // namespace rotlab::fuzz
