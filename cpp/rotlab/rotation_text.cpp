#include "rotation_text.hpp"

#include "text_chars.hpp"

#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

#include "axis_angle.hpp"
#include "euler.hpp"
#include "matrix.hpp"
#include "messages.gen.hpp"
#include "quaternion.hpp"

namespace rotlab {

namespace {

// Every recursive path (parentheses around rotations, variables read through
// variables, degToRad inside degToRad) counts levels, so that a pasted
// "((((..." cannot overflow the wasm stack.
constexpr int kMaxDepth = 64;
constexpr size_t kNone = static_cast<size_t>(-1);

// ---------------------------------------------------------------- the parser

// The parser's functions, in one place, so that the units of v1.2 (a `unit`
// for plain numbers, whose cos(30) follows it) change one line each.
Result<double> plainNumber(std::string_view text, AngleUnit unit) { return parseNumber(text, unit); }
Result<double> angleNumber(std::string_view text, AngleUnit unit) { return parseAngle(text, unit); }
Result<Vec3> plainVector(std::string_view text, AngleUnit unit) { return parseVector(text, unit); }
Result<Mat3> plainMatrix(std::string_view text, AngleUnit unit) { return parseMatrix(text, unit); }

// ---------------------------------------------------------------- positions

// Characters as the parser reads them (text_chars.hpp), so that columns
// agree with the parser's.
using text::isSpace;
using text::kNotUtf8;
using text::lineBreakAt;
inline size_t decode(std::string_view s, size_t i, char32_t& cp) { return text::decodeUtf8(s, i, cp); }

// The length of the white space or line break at s[i], or 0.
size_t blankAt(std::string_view s, size_t i) {
  if (i >= s.size()) return 0;
  const unsigned char b = static_cast<unsigned char>(s[i]);
  if (b > ' ' && b < 0x80) return 0;  // the common case, printable ASCII
  if (const size_t n = lineBreakAt(s, i)) return n;
  char32_t cp;
  const size_t n = decode(s, i, cp);
  return isSpace(cp) ? n : 0;
}

struct LineColumn {
  size_t line = 1;
  size_t column = 1;
};

LineColumn locate(std::string_view s, size_t offset) {
  LineColumn p;
  for (size_t i = 0; i < offset && i < s.size();) {
    if (const size_t lineBreak = lineBreakAt(s, i)) {
      i += lineBreak;
      ++p.line;
      p.column = 1;
    } else {
      char32_t cp;
      i += decode(s, i, cp);
      ++p.column;
    }
  }
  return p;
}

// The offset of a line and column in s, or kNone.
size_t offsetOf(std::string_view s, LineColumn want) {
  LineColumn p;
  for (size_t i = 0;;) {
    if (p.line == want.line && p.column == want.column) return i;
    if (i >= s.size()) return kNone;
    if (const size_t lineBreak = lineBreakAt(s, i)) {
      i += lineBreak;
      ++p.line;
      p.column = 1;
    } else {
      char32_t cp;
      i += decode(s, i, cp);
      ++p.column;
    }
  }
}

// As the parser says it: the line only when the text has content on several
// lines.
bool hasSeveralLines(std::string_view s) {
  size_t lines = 0;
  bool content = false;
  for (size_t i = 0; i < s.size();) {
    if (const size_t lineBreak = lineBreakAt(s, i)) {
      content = false;
      i += lineBreak;
    } else if (const size_t blank = blankAt(s, i)) {
      i += blank;
    } else {
      if (!content && ++lines > 1) return true;
      content = true;
      char32_t cp;
      i += decode(s, i, cp);
    }
  }
  return false;
}

size_t readDigits(const std::string& s, size_t& i) {
  size_t value = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9' && value < (1u << 30))
    value = value * 10 + static_cast<size_t>(s[i++] - '0');
  return value;
}

bool startsWith(const std::string& s, size_t i, std::string_view word) { return s.compare(i, word.size(), word) == 0; }

// ---------------------------------------------------------------- words

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool containsIgnoreCase(std::string_view text, std::string_view word) {
  for (size_t i = 0; i + word.size() <= text.size(); ++i)
    if (equalsIgnoreCase(text.substr(i, word.size()), word)) return true;
  return false;
}

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

template <size_t N>
bool oneOf(std::string_view word, const char* const (&words)[N]) {
  for (const char* w : words)
    if (word == w) return true;
  return false;
}

// Text of the input that a message may show: short, printable ASCII, and
// never something that reads as NaN or Infinity.
bool showable(std::string_view text) {
  constexpr size_t kLongest = 24;
  if (text.empty() || text.size() > kLongest) return false;
  for (char c : text)
    if (c < 0x20 || c > 0x7E) return false;
  return !containsIgnoreCase(text, "nan") && !containsIgnoreCase(text, "inf");
}

// What a message says was found where reading stopped.
struct Found {
  int seen;               // token_rotationSeen
  std::string_view text;  // as typed, when showable
};

// ---------------------------------------------------------------- rotations

RotationInput quatInput(const Quat& q) {
  RotationInput r{RotationInput::Kind::Quat};
  r.quat = q;
  return r;
}
RotationInput eulerInput(const EulerSeq& seq, const Vec3& angles) {
  RotationInput r{RotationInput::Kind::Euler};
  r.seq = seq;
  r.vec = angles;
  return r;
}
RotationInput axisAngleInput(const Vec3& axis, double angle) {
  RotationInput r{RotationInput::Kind::AxisAngle};
  r.vec = axis;
  r.angle = angle;
  return r;
}
RotationInput matrixInput(const Mat3& m) {
  RotationInput r{RotationInput::Kind::Matrix};
  r.matrix = m;
  return r;
}
RotationInput rotvecInput(const Vec3& v) {
  RotationInput r{RotationInput::Kind::Rotvec};
  r.vec = v;
  return r;
}

bool isZero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }
bool isZero(const Quat& q) { return q.w == 0 && isZero(Vec3(q.x, q.y, q.z)); }

Vec3 basis(int axis) {
  Vec3 v(0.0);
  v[axis] = 1;
  return v;
}

// The axis (0, 1, 2) of a rotation about one coordinate axis, with its angle
// signed by the axis' direction; -1 when it is not one.
int elementaryAxis(const RotationInput& r, double& angle) {
  if (r.kind != RotationInput::Kind::AxisAngle) return -1;
  int axis = -1;
  for (int k = 0; k < 3; ++k) {
    if (r.vec[k] == 0) continue;
    if (axis >= 0) return -1;
    axis = k;
  }
  if (axis >= 0) angle = r.vec[axis] > 0 ? r.angle : -r.angle;
  return axis;
}

// Euler angles of `letters` (1 to 3 axes, consecutive ones different):
// fewer than 3 are completed by the axis not yet named with angle 0, so
// Rz(a) Ry(b) is intrinsic ZYX (a, b, 0) and one axis is an axis-angle.
bool eulerOfAxes(const int* axes, const double* angles, size_t n, bool intrinsic, RotationInput& out) {
  for (size_t k = 1; k < n; ++k)
    if (axes[k] == axes[k - 1]) return false;
  if (n == 1) {
    out = axisAngleInput(basis(axes[0]), angles[0]);
    return true;
  }
  EulerSeq seq{{axes[0], axes[1], 3 - axes[0] - axes[1]}, intrinsic};
  if (n == 3) seq.axes[2] = axes[2];
  out = eulerInput(seq, Vec3(angles[0], angles[1], n == 3 ? angles[2] : 0));
  return true;
}

// The inverse, in the same form where there is one: the transpose, the
// conjugate, the angle negated, or the Euler sequence read backwards
// (intrinsic XYZ (a, b, c) inverted is intrinsic ZYX (-c, -b, -a)).
RotationInput inverted(RotationInput r) {
  switch (r.kind) {
    case RotationInput::Kind::Matrix:
      r.matrix = glm::transpose(r.matrix);
      break;
    case RotationInput::Kind::Quat:
      r.quat = conjugate(r.quat);
      break;
    case RotationInput::Kind::AxisAngle:
      r.angle = -r.angle;
      break;
    case RotationInput::Kind::Rotvec:
      r.vec = -r.vec;
      break;
    case RotationInput::Kind::Euler:
      std::swap(r.seq.axes[0], r.seq.axes[2]);
      r.vec = -Vec3(r.vec.z, r.vec.y, r.vec.x);
      break;
  }
  return r;
}

bool isIdentity(const RotationInput& r) {
  if (r.kind == RotationInput::Kind::Quat) return r.quat.w != 0 && r.quat.x == 0 && r.quat.y == 0 && r.quat.z == 0;
  if (r.kind == RotationInput::Kind::Matrix) return r.matrix == Mat3(1.0);
  return false;
}

// ---------------------------------------------------------------- code tokens

enum class K { Name, Number, String, Punct, Other };

// A token of code. Names join their qualifiers: np.pi, glm::dquat and
// Eigen::Vector3d::UnitZ are one name each.
struct Tok {
  K kind;
  size_t begin, end;  // byte offsets in the text
  bool lineBefore;    // a line break between the previous token and this one
};

// Comments blanked to spaces (line breaks kept) and a backslash that joins
// lines blanked too, so that every offset is still the text's own. Strings
// are kept; an unterminated one or an unterminated block comment is an
// error at its start.
struct Cleaned {
  std::string text;
  size_t errorAt = kNone;
  const char* error = nullptr;
};

size_t skipString(std::string_view s, size_t i) {
  const char quote = s[i];
  const bool triple = i + 2 < s.size() && s[i + 1] == quote && s[i + 2] == quote;
  for (size_t j = i + (triple ? 3 : 1); j < s.size(); ++j) {
    if (s[j] == '\\') {
      ++j;
    } else if (triple ? s.compare(j, 3, std::string(3, quote)) == 0 : s[j] == quote) {
      return j + (triple ? 3 : 1);
    } else if (!triple && lineBreakAt(s, j)) {
      return kNone;
    }
  }
  return kNone;
}

Cleaned clean(std::string_view s) {
  Cleaned c;
  c.text.assign(s);
  auto blank = [&](size_t from, size_t to) {
    for (size_t k = from; k < to; ++k)
      if (s[k] != '\n' && s[k] != '\r') c.text[k] = ' ';
  };
  for (size_t i = 0; i < s.size();) {
    const char ch = s[i];
    const char next = i + 1 < s.size() ? s[i + 1] : '\0';
    if (ch == '\'' || ch == '"') {
      const size_t end = skipString(s, i);
      if (end == kNone) {
        c.errorAt = i;
        const bool triple = s.compare(i, 3, std::string(3, ch)) == 0;
        c.error = ch == '"' ? (triple ? "\"\"\"" : "\"") : (triple ? "'''" : "'");
        return c;
      }
      i = end;
    } else if (ch == '#' || (ch == '/' && next == '/')) {
      size_t end = i;
      while (end < s.size() && !lineBreakAt(s, end)) ++end;
      blank(i, end);
      i = end;
    } else if (ch == '/' && next == '*') {
      const size_t close = s.find("*/", i + 2);
      if (close == std::string_view::npos) {
        c.errorAt = i;
        c.error = "*/";
        return c;
      }
      blank(i, close + 2);
      i = close + 2;
    } else if (ch == '\\' && lineBreakAt(s, i + 1)) {
      blank(i, i + 1);
      i += 1 + lineBreakAt(s, i + 1);
    } else {
      ++i;
    }
  }
  return c;
}

// One name: identifiers joined by '.' or '::' where a letter follows.
size_t scanName(std::string_view s, size_t i) {
  for (;;) {
    while (i < s.size() && (isLetter(s[i]) || isDigit(s[i]))) ++i;
    const size_t joint = s.compare(i, 2, "::") == 0 ? 2 : i < s.size() && s[i] == '.' ? 1 : 0;
    if (joint == 0 || i + joint >= s.size() || !isLetter(s[i + joint])) return i;
    i += joint;
  }
}

// A number as the parser reads it, and a C suffix (72.0f, 1.0L) after it.
size_t scanNumber(std::string_view s, size_t i) {
  while (i < s.size() && isDigit(s[i])) ++i;
  if (i < s.size() && s[i] == '.') ++i;
  while (i < s.size() && isDigit(s[i])) ++i;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    const size_t sign = i + 1 < s.size() && (s[i + 1] == '+' || s[i + 1] == '-');
    if (i + 1 + sign < s.size() && isDigit(s[i + 1 + sign])) {
      i += 1 + sign;
      while (i < s.size() && isDigit(s[i])) ++i;
    }
  }
  const bool suffix = i < s.size() && (s[i] == 'f' || s[i] == 'F' || s[i] == 'l' || s[i] == 'L');
  if (suffix && !(i + 1 < s.size() && (isLetter(s[i + 1]) || isDigit(s[i + 1])))) ++i;
  return i;
}

std::vector<Tok> tokenize(std::string_view s) {
  std::vector<Tok> toks;
  bool lineBefore = false;
  for (size_t i = 0; i < s.size();) {
    if (lineBreakAt(s, i)) lineBefore = true;
    if (const size_t blank = blankAt(s, i)) {
      i += blank;
      continue;
    }
    Tok t{K::Other, i, i + 1, lineBefore};
    lineBefore = false;
    const char c = s[i];
    if (isLetter(c)) {
      t = {K::Name, i, scanName(s, i), t.lineBefore};
    } else if (isDigit(c) || (c == '.' && i + 1 < s.size() && isDigit(s[i + 1]))) {
      t = {K::Number, i, scanNumber(s, i), t.lineBefore};
    } else if (c == '\'' || c == '"') {
      t = {K::String, i, skipString(s, i), t.lineBefore};
    } else if (s.compare(i, 2, "<<") == 0 || s.compare(i, 2, "**") == 0 || s.compare(i, 2, "::") == 0 ||
               s.compare(i, 2, "==") == 0) {
      t = {K::Punct, i, i + 2, t.lineBefore};
    } else if (static_cast<unsigned char>(c) < 0x80) {
      t.kind = K::Punct;
    } else {
      char32_t cp;
      t.end = i + decode(s, i, cp);
    }
    toks.push_back(t);
    i = t.end;
  }
  return toks;
}

bool isOpener(char c) { return c == '(' || c == '[' || c == '{'; }
char closerOf(char c) { return c == '(' ? ')' : c == '[' ? ']' : '}'; }

// ---------------------------------------------------------------- the reader

// A variable: the rotation it was given, or the tokens of its value (a list,
// a number, a string), read where it is used.
struct Variable {
  std::string_view type;  // as declared (Eigen::Matrix3d m;), or ""
  bool isRotation = false;
  RotationInput rotation{RotationInput::Kind::Quat};
  size_t begin = 0, end = 0;  // tokens of the value
};

enum class Got { None, Rotation, Failed };

struct Range {
  size_t begin, end;  // tokens [begin, end)
  bool empty() const { return begin >= end; }
};

struct Arg {
  Range range;
  std::string_view key;  // a keyword argument's name, or ""
};

// The text rewritten for the parser: library spellings of constants and
// functions as the grammar writes them (np.pi -> pi, glm::radians(x) ->
// (x)deg), with the offset in the whole text of every byte, so that the
// parser's columns can be moved back.
struct Rewritten {
  std::string text;
  std::vector<size_t> from;  // one more than text: the end maps too
  void add(std::string_view s, size_t origin) {
    text.append(s);
    from.insert(from.end(), s.size(), origin);
  }
  void copy(std::string_view whole, size_t begin, size_t end) {
    text.append(whole.substr(begin, end - begin));
    for (size_t k = begin; k < end; ++k) from.push_back(k);
  }
};

// The last part of a qualified name: from_euler in R.from_euler, UnitZ in
// Eigen::Vector3d::UnitZ.
std::string_view lastPart(std::string_view name) {
  const size_t dot = name.rfind('.'), colons = name.rfind("::");
  size_t from = 0;
  if (dot != std::string_view::npos) from = dot + 1;
  if (colons != std::string_view::npos && colons + 2 > from) from = colons + 2;
  return name.substr(from);
}

bool isArrayName(std::string_view name) {
  static const char* const k[] = {"array",      "asarray",   "matrix",      "Matrix",        "np.array",
                                  "np.asarray", "np.matrix", "numpy.array", "numpy.asarray", "numpy.matrix"};
  return oneOf(name, k);
}

bool isVectorName(std::string_view last) {
  static const char* const k[] = {"vec3",    "dvec3", "fvec3", "Vector3d", "Vector3f",
                                  "Vector3", "vec4",  "dvec4", "Vector4d"};
  return oneOf(last, k);
}

bool isDegToRad(std::string_view name) {
  const std::string_view last = lastPart(name);
  return last == "radians" || last == "deg2rad" || last == "degToRad";
}

// Library spellings of the parser's constants.
const char* constantFor(std::string_view name) {
  struct Pair {
    const char* library;
    const char* grammar;
  };
  static const Pair k[] = {
      {"np.pi", "pi"},
      {"numpy.pi", "pi"},
      {"math.pi", "pi"},
      {"Math.PI", "pi"},
      {"M_PI", "pi"},
      {"EIGEN_PI", "pi"},
      {"glm::pi", "pi"},
      {"std::numbers::pi", "pi"},
      {"M_PI_2", "(pi/2)"},
      {"M_PI_4", "(pi/4)"},
      {"glm::half_pi", "(pi/2)"},
      {"glm::quarter_pi", "(pi/4)"},
      {"glm::two_pi", "(2pi)"},
      {"math.tau", "(2pi)"},
      {"np.e", "e"},
      {"math.e", "e"},
      {"Math.E", "e"},
      {"M_E", "e"},
      {"glm::e", "e"},
      // so that the parser says these are not finite numbers
      {"np.nan", "nan"},
      {"math.nan", "nan"},
      {"NaN", "nan"},
      {"np.inf", "inf"},
      {"math.inf", "inf"},
      {"Infinity", "inf"},
  };
  for (const Pair& p : k)
    if (name == p.library) return p.grammar;
  return nullptr;
}

// Library spellings of the parser's functions: np.arctan2, std::sqrt, ...
const char* functionFor(std::string_view name) {
  struct Pair {
    const char* library;
    const char* grammar;
  };
  static const Pair k[] = {
      {"sqrt", "sqrt"},    {"sin", "sin"},     {"cos", "cos"},     {"tan", "tan"},     {"asin", "asin"},
      {"acos", "acos"},    {"atan", "atan"},   {"atan2", "atan2"}, {"abs", "abs"},     {"fabs", "abs"},
      {"absolute", "abs"}, {"arcsin", "asin"}, {"arccos", "acos"}, {"arctan", "atan"}, {"arctan2", "atan2"},
  };
  const std::string_view last = lastPart(name);
  for (const Pair& p : k)
    if (last == p.library) return p.grammar;
  return nullptr;
}

bool isGlmQuatName(std::string_view f) {
  static const char* const k[] = {"quat",          "dquat",      "fquat",      "qua",          "highp_dquat",
                                  "mediump_dquat", "lowp_dquat", "highp_quat", "mediump_quat", "lowp_quat"};
  return oneOf(f, k);
}

bool isGlmMatrixName(std::string_view f) {
  static const char* const k[] = {"mat3", "dmat3", "fmat3", "mat3x3", "dmat3x3",
                                  "mat4", "dmat4", "fmat4", "mat4x4", "dmat4x4"};
  return oneOf(f, k);
}

class Reader {
 public:
  Reader(std::string_view text, AngleUnit unit, QuatOrder order) : text_(text), unit_(unit), order_(order) {}
  Result<RotationText> read();

 private:
  // ---- messages (codes and params: wire/codes/rotation-text.cjs)
  LineColumn position(size_t offset);
  Found found(size_t tok) const;
  Found foundAt(size_t offset) const;
  // The message of `make` (a maker of messages.gen.hpp) at `offset`: the
  // function and argument are left for the api layer, then the line and
  // column, then `params`.
  template <typename Make, typename... Params>
  bool fail(size_t offset, Make make, Params&&... params) {
    const LineColumn p = position(offset);
    error_ = make("", "", static_cast<double>(p.line), static_cast<double>(p.column), std::forward<Params>(params)...);
    return false;
  }
  template <typename Make, typename... Params>
  Got failed(size_t offset, Make make, Params&&... params) {
    fail(offset, make, std::forward<Params>(params)...);
    return Got::Failed;
  }
  bool failExpected(size_t offset, int expected, const Found& f);
  bool failAtToken(size_t tok, int expected);
  bool failUnclosed(size_t open, size_t end);
  bool failTooDeep(size_t offset);
  template <typename Map>
  bool failFromParser(const Message& parser, std::string_view sub, Map toWhole);

  // ---- the link notation
  bool link(size_t headBegin, size_t headEnd, size_t colon);
  bool linkEuler(std::string_view head, size_t headBegin, size_t body);
  bool linkList(size_t begin, size_t end, size_t count, bool angles, int items, double* out);
  bool linkEntry(size_t begin, size_t end, bool angle, double& out);
  bool linkAxis(size_t body);

  // ---- code: statements
  bool code();
  bool statements();
  bool wholeMatrix();
  Got statement(Range r);
  Got declaration(Range r, size_t name);
  Got commaInitializer(size_t name, Range list);
  Got assignment(std::string_view target, Range value);

  // ---- code: rotations
  Got product(size_t& i, size_t end, RotationInput& out);
  Got factor(size_t& i, size_t end, RotationInput& out);
  Got name(size_t& i, size_t end, RotationInput& out);
  Got methods(size_t& i, size_t end, RotationInput& out);
  Got method(std::string_view m, size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got threeSet(size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got call(size_t nameTok, size_t open, const std::vector<Arg>& args, RotationInput& out);
  Got scipy(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got scipyEuler(size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got three(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got glm(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got glmQuat(size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got glmEuler(std::string_view letters, size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got glmMatrix(size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got eigen(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out);
  Got quaternion(const Quat& q, size_t at, RotationInput& out);
  Got axisAngle(const Vec3& axis, double angle, Range axisRange, RotationInput& out);
  Got compose(const std::vector<RotationInput>& factors, const std::vector<size_t>& at, RotationInput& out);
  bool quatOf(const RotationInput& r, size_t at, Quat& q);

  // ---- code: arguments
  std::vector<Arg> arguments(size_t open);
  const Arg* argument(const std::vector<Arg>& args, size_t position, std::string_view key);
  bool checkArity(std::string_view f, size_t at, const std::vector<Arg>& args, size_t least, size_t most,
                  const char* signature);
  bool required(const Arg* a, size_t at, int expected);
  Got rotationArg(const Arg* a, size_t at, RotationInput& out);
  Got matrixArg(const Arg* a, size_t at, RotationInput& out);
  const Variable* variable(Range r);
  bool number(Range r, bool angle, AngleUnit unit, double& out);
  bool matrixText(Range r, AngleUnit unit, Mat3& out);
  bool numbers(Range r, size_t least, size_t most, bool angles, AngleUnit unit, int items, std::vector<double>& out);
  bool vec3(Range r, bool angles, AngleUnit unit, Vec3& out);
  bool listItems(Range r, bool angles, AngleUnit unit, std::vector<double>& out);
  bool listCall(Range r, bool angles, AngleUnit unit, std::vector<double>& out);
  bool string(Range r, std::string_view& out);
  bool flag(const Arg* a, bool& out);
  void rewrite(Range r, Rewritten& out, int depth);
  size_t closing(size_t open, size_t end);
  size_t skipTemplate(size_t i, size_t end);

  std::string_view tokText(size_t i) const {
    const Tok& t = toks_[i];
    return std::string_view(clean_).substr(t.begin, t.end - t.begin);
  }
  bool isPunct(size_t i, std::string_view p) const {
    return i < toks_.size() && toks_[i].kind == K::Punct && tokText(i) == p;
  }
  size_t offsetOfTok(size_t i) const { return i < toks_.size() ? toks_[i].begin : text_.size(); }

  std::string_view text_;
  AngleUnit unit_;
  QuatOrder order_;
  std::string clean_;  // the text with comments blanked out
  std::vector<Tok> toks_;
  std::vector<size_t> match_;  // the bracket that closes each opener
  std::unordered_map<std::string_view, Variable> vars_;
  RotationInput result_{RotationInput::Kind::Quat};
  Message error_;
  bool declared_ = false;  // the last statement declared a variable
  int soft_ = 0;           // > 0 while a failure would be dropped
  int severalLines_ = -1;  // not yet known
  int depth_ = 0;
};

// Counts one level of recursion for as long as it lives.
struct Level {
  int& depth;
  explicit Level(int& d) : depth(++d) {}
  ~Level() { --depth; }
  bool tooDeep() const { return depth > kMaxDepth; }
};

// ---------------------------------------------------------------- messages

LineColumn Reader::position(size_t offset) {
  // A failure that will be dropped (soft_) is not worth locating: a text of
  // many such statements would take quadratic time.
  if (soft_ > 0) return LineColumn{};
  return locate(text_, offset);
}

// What was found at a token: its text where a message can show it (short,
// printable; a string without its quotes).
Found Reader::found(size_t tok) const {
  if (tok >= toks_.size()) return Found{token_rotationSeen::kEnd, ""};
  const Tok& t = toks_[tok];
  std::string_view text = text_.substr(t.begin, t.end - t.begin);
  if (t.kind == K::String) {
    const size_t q = text.size() >= 6 && text[1] == text[0] && text[2] == text[0] ? 3 : 1;
    text = text.substr(q, text.size() - 2 * q);
  }
  if (!showable(text)) return Found{token_rotationSeen::kOther, ""};
  return Found{token_rotationSeen::kText, text};
}

Found Reader::foundAt(size_t offset) const {
  if (offset >= text_.size()) return Found{token_rotationSeen::kEnd, ""};
  const std::string_view c = text_.substr(offset, 1);
  if (!showable(c)) return Found{token_rotationSeen::kOther, ""};
  return Found{token_rotationSeen::kText, c};
}

bool Reader::failExpected(size_t offset, int expected, const Found& f) {
  return fail(offset, msg::rotationExpected, expected, f.seen, f.text);
}

bool Reader::failAtToken(size_t tok, int expected) { return failExpected(offsetOfTok(tok), expected, found(tok)); }

bool Reader::failTooDeep(size_t offset) { return fail(offset, msg::rotationTooDeep, static_cast<double>(kMaxDepth)); }

// The parser's message about `sub` (a part of the text, or a rewriting of
// one), with its code and params, every position in it moved to the whole
// text: where it stopped (line, column) and, for PARSE_UNCLOSED, where the
// bracket opened; multiline for the whole text. toWhole maps an offset in
// sub to one in the text. An empty entry (PARSE_EMPTY: no position) is
// placed where sub starts, as ROTATION_NUMBER.
template <typename Map>
bool Reader::failFromParser(const Message& parser, std::string_view sub, Map toWhole) {
  if (soft_ > 0) return fail(0, msg::rotationNumber, "");
  if (parser.code == Code::PARSE_EMPTY || parser.count() < 3) return fail(toWhole(0), msg::rotationNumber, "");
  if (severalLines_ < 0) severalLines_ = hasSeveralLines(text_) ? 1 : 0;
  error_ = parser;
  auto move = [&](int lineAt) {
    const LineColumn inSub{static_cast<size_t>(parser.number(lineAt)), static_cast<size_t>(parser.number(lineAt + 1))};
    const size_t offset = offsetOf(sub, inSub);
    const LineColumn p = position(toWhole(offset == kNone ? sub.size() : offset));
    error_.setNumber(lineAt, static_cast<double>(p.line));
    error_.setNumber(lineAt + 1, static_cast<double>(p.column));
  };
  move(0);
  error_.setNumber(2, severalLines_);
  // PARSE_UNCLOSED: line, column, multiline, expected, openLine, openColumn.
  if (parser.code == Code::PARSE_UNCLOSED) move(4);
  return false;
}

// ---------------------------------------------------------------- links

size_t skipBlanks(std::string_view s, size_t i, size_t end) {
  while (i < end)
    if (const size_t n = blankAt(s, i))
      i += n;
    else
      break;
  return i;
}

// The end of s[begin, end) without the white space after it.
size_t trimEnd(std::string_view s, size_t begin, size_t end) {
  size_t last = begin;
  if (end > begin && blankAt(s, end - 1) == 0 && static_cast<unsigned char>(s[end - 1]) < 0x80)
    return end;  // ends in printable ASCII: nothing to trim
  for (size_t i = begin; i < end;) {
    const size_t n = blankAt(s, i);
    if (n == 0) {
      char32_t cp;
      i += decode(s, i, cp);
      last = i;
    } else {
      i += n;
    }
  }
  return last;
}

bool isAxisLetters(std::string_view head) {
  if (head.size() != 3) return false;
  for (char c : head)
    if (!((c >= 'x' && c <= 'z') || (c >= 'X' && c <= 'Z'))) return false;
  return true;
}

bool isLinkWord(std::string_view head) {
  for (const char* w : {"quat", "wxyz", "xyzw", "rotvec", "axis", "matrix"})
    if (equalsIgnoreCase(head, w)) return true;
  return false;
}

bool Reader::link(size_t headBegin, size_t headEnd, size_t colon) {
  const std::string_view head = text_.substr(headBegin, headEnd - headBegin);
  const size_t body = colon + 1, end = text_.size();
  if (isAxisLetters(head)) return linkEuler(head, headBegin, body);
  double v[4];
  if (equalsIgnoreCase(head, "rotvec")) {
    if (!linkList(body, end, 3, true, token_rotationItems::kAngles, v)) return false;
    result_ = rotvecInput(Vec3(v[0], v[1], v[2]));
    return true;
  }
  if (equalsIgnoreCase(head, "axis")) return linkAxis(body);
  if (equalsIgnoreCase(head, "matrix")) {
    const size_t b = skipBlanks(text_, body, end), e = trimEnd(text_, b, end);
    if (b == e) return failExpected(b, token_rotationExpected::kMatrix, foundAt(b));
    const std::string_view sub = text_.substr(b, e - b);
    const Result<Mat3> m = plainMatrix(sub, unit_);
    if (!m.ok()) return failFromParser(m.error, sub, [b](size_t o) { return b + o; });
    result_ = matrixInput(m.value);
    return true;
  }
  if (!linkList(body, end, 4, false, token_rotationItems::kNumbers, v)) return false;
  const bool xyzw = equalsIgnoreCase(head, "xyzw") || (equalsIgnoreCase(head, "quat") && order_ == QuatOrder::Xyzw);
  const Quat q = xyzw ? Quat(v[3], v[0], v[1], v[2]) : Quat(v[0], v[1], v[2], v[3]);
  if (isZero(q)) return fail(skipBlanks(text_, body, end), msg::rotationZeroQuaternion);
  result_ = quatInput(q);
  return true;
}

bool Reader::linkEuler(std::string_view head, size_t headBegin, size_t body) {
  bool upper = true, lower = true;
  for (char c : head) (c >= 'X' && c <= 'Z' ? lower : upper) = false;
  if (!upper && !lower) return fail(headBegin, msg::rotationMixedCase, head);
  const std::optional<EulerSeq> seq = parseEulerSeq(head);
  if (!seq) return fail(headBegin, msg::rotationNotASequence, head);
  double v[3];
  if (!linkList(body, text_.size(), 3, true, token_rotationItems::kAngles, v)) return false;
  result_ = eulerInput(*seq, Vec3(v[0], v[1], v[2]));
  return true;
}

// The entries of s[b, e): separated by commas outside parentheses and
// brackets, the whole optionally enclosed in [ ] or ( ). The first few are
// kept (a link has at most 4), all are counted; no allocation, since a link
// is read on every change of a field.
struct Entries {
  static constexpr size_t kKept = 5;
  size_t begin[kKept], end[kKept];
  size_t count = 0;
};

Entries splitEntries(std::string_view s, size_t b, size_t e) {
  const char first = s[b];
  if ((first == '[' || first == '(') && s[e - 1] == (first == '[' ? ']' : ')')) {
    // Enclosed only when the first bracket is the one that closes last.
    int depth = 0;
    size_t close = kNone;
    for (size_t i = b; i < e && close == kNone; ++i) {
      if (isOpener(s[i])) ++depth;
      if ((s[i] == ')' || s[i] == ']' || s[i] == '}') && --depth == 0) close = i;
    }
    if (close == e - 1) ++b, --e;
  }
  Entries entries;
  const auto add = [&entries](size_t from, size_t to) {
    if (entries.count < Entries::kKept) {
      entries.begin[entries.count] = from;
      entries.end[entries.count] = to;
    }
    ++entries.count;
  };
  int depth = 0;
  size_t start = b;
  for (size_t i = b; i < e; ++i) {
    if (isOpener(s[i])) ++depth;
    if ((s[i] == ')' || s[i] == ']' || s[i] == '}') && depth > 0) --depth;
    if (s[i] == ',' && depth == 0) {
      add(start, i);
      start = i + 1;
    }
  }
  add(start, e);
  return entries;
}

// `count` (at most 4) expressions separated by commas.
// The count is wrong where the list ends (too few) or where the entry one
// too many starts.
bool Reader::linkList(size_t begin, size_t end, size_t count, bool angles, int items, double* out) {
  const size_t b = skipBlanks(text_, begin, end), e = trimEnd(text_, b, end);
  const double n = static_cast<double>(count);
  if (b == e) return fail(b, msg::rotationCount, n, n, 0.0, items);
  const Entries entries = splitEntries(text_, b, e);
  for (size_t k = 0; k < entries.count && k < count; ++k)
    if (!linkEntry(entries.begin[k], entries.end[k], angles, out[k])) return false;
  if (entries.count == count) return true;
  const size_t at = entries.count < count ? e : skipBlanks(text_, entries.begin[count], e);
  return fail(at, msg::rotationCount, n, n, static_cast<double>(entries.count), items);
}

bool Reader::linkEntry(size_t begin, size_t end, bool angle, double& out) {
  const size_t b = skipBlanks(text_, begin, end), e = trimEnd(text_, b, end);
  if (b == e) return failExpected(b, token_rotationExpected::kNumber, foundAt(b));
  const std::string_view sub = text_.substr(b, e - b);
  const Result<double> r = angle ? angleNumber(sub, unit_) : plainNumber(sub, unit_);
  if (!r.ok()) return failFromParser(r.error, sub, [b](size_t o) { return b + o; });
  out = r.value;
  return true;
}

bool Reader::linkAxis(size_t body) {
  const size_t end = text_.size();
  const size_t colon = text_.find(':', body);
  if (colon == std::string_view::npos) {
    const size_t at = trimEnd(text_, body, end);
    return failExpected(at, token_rotationExpected::kAxisAngle, foundAt(at));
  }
  const size_t b = skipBlanks(text_, body, colon), e = trimEnd(text_, b, colon);
  if (b == e) return failExpected(b, token_rotationExpected::kAxis, foundAt(b));
  const std::string_view sub = text_.substr(b, e - b);
  const Result<Vec3> axis = plainVector(sub, unit_);
  if (!axis.ok()) return failFromParser(axis.error, sub, [b](size_t o) { return b + o; });
  if (isZero(axis.value)) return fail(b, msg::rotationZeroAxis);
  double angle;
  if (!linkEntry(colon + 1, end, true, angle)) return false;
  result_ = axisAngleInput(axis.value, angle);
  return true;
}

// ---------------------------------------------------------------- statements

// Does the line break between tokens a and b leave the statement open? After
// an operator or a comma, and before one (the next line starts with '* ...'
// or '.method()'), it does.
bool continues(std::string_view prev, K prevKind, std::string_view next, K nextKind) {
  static const char* const kAfter[] = {",", "=", "*", "+", "-", "/", "<<", ".", "**", "::"};
  static const char* const kBefore[] = {"*", ".", "+", "-", "/", "<<", ",", "**", ")", "]", "}"};
  if (prevKind == K::Punct && oneOf(prev, kAfter)) return true;
  if (prevKind == K::Name && prev == "new") return true;
  return nextKind == K::Punct && oneOf(next, kBefore);
}

bool Reader::code() {
  Cleaned cleaned = clean(text_);
  if (cleaned.error) {
    const bool comment = text_[cleaned.errorAt] == '/';
    return fail(cleaned.errorAt, msg::rotationUnterminated,
                comment ? token_rotationUnterminated::kComment : token_rotationUnterminated::kString, cleaned.error);
  }
  clean_ = std::move(cleaned.text);
  toks_ = tokenize(clean_);
  if (toks_.empty())
    return fail(0, msg::rotationEmpty, hasSeveralLines(clean_) || skipBlanks(text_, 0, text_.size()) < text_.size());
  match_.assign(toks_.size(), kNone);
  std::vector<size_t> open;
  for (size_t i = 0; i < toks_.size(); ++i) {
    if (toks_[i].kind != K::Punct || tokText(i).size() != 1) continue;
    const char c = tokText(i)[0];
    if (isOpener(c)) {
      open.push_back(i);
    } else if ((c == ')' || c == ']' || c == '}') && !open.empty() && closerOf(tokText(open.back())[0]) == c) {
      match_[open.back()] = i;
      open.pop_back();
    }
  }
  if (toks_[0].kind != K::Name) return wholeMatrix();
  return statements();
}

// Statements end at ';' or at a line break outside brackets that does not
// continue the expression. The rotation is the last one a statement makes.
bool Reader::statements() {
  bool made = false;
  size_t start = 0;
  int depth = 0;
  const auto run = [&](size_t end) {
    const Got g = statement(Range{start, end});
    if (g == Got::Rotation) made = true;
    return g != Got::Failed;
  };
  for (size_t i = 0; i < toks_.size(); ++i) {
    if (i > start && depth == 0 && toks_[i].lineBefore &&
        !continues(tokText(i - 1), toks_[i - 1].kind, tokText(i), toks_[i].kind)) {
      if (!run(i)) return false;
      start = i;
    }
    if (toks_[i].kind != K::Punct) continue;
    const std::string_view p = tokText(i);
    if (p == ";" && depth == 0) {
      if (!run(i)) return false;
      start = i + 1;
    } else if (p.size() == 1 && isOpener(p[0])) {
      ++depth;
    } else if ((p == ")" || p == "]" || p == "}") && depth > 0) {
      --depth;
    }
  }
  if (!run(toks_.size())) return false;
  if (made) return true;
  const Found f = found(0);
  return fail(toks_[0].begin, msg::rotationUnrecognised, f.seen, f.text);
}

// A matrix typed or pasted alone: rows as parseMatrix reads them, numbers in
// the page's unit.
bool Reader::wholeMatrix() {
  Rewritten rw;
  rewrite(Range{0, toks_.size()}, rw, 0);
  rw.from.push_back(toks_.back().end);
  const Result<Mat3> m = plainMatrix(rw.text, unit_);
  if (!m.ok()) return failFromParser(m.error, rw.text, [&rw](size_t o) { return rw.from[o]; });
  result_ = matrixInput(m.value);
  return true;
}

Got Reader::statement(Range r) {
  static const char* const kKeywords[] = {"const",     "let",    "var",   "auto",  "static",
                                          "constexpr", "export", "final", "return"};
  size_t i = r.begin;
  while (i < r.end && toks_[i].kind == K::Name && oneOf(tokText(i), kKeywords)) ++i;
  if (i >= r.end) return Got::None;
  if (toks_[i].kind == K::Name) {
    if (isPunct(i + 1, "=")) return assignment(tokText(i), Range{i + 2, r.end});
    if (isPunct(i + 1, "<<")) return commaInitializer(i, Range{i + 2, r.end});
    // Python's annotated assignment, r: Rotation = ...
    if (isPunct(i + 1, ":"))
      for (size_t j = i + 2; j < r.end && toks_[j].kind == K::Name; ++j)
        if (isPunct(j + 1, "=")) return assignment(tokText(i), Range{j + 2, r.end});
    const size_t name = skipTemplate(i + 1, r.end);
    if (name < r.end && toks_[name].kind == K::Name && tokText(i) != "new") {
      const Got g = declaration(Range{i, r.end}, name);
      if (g != Got::None || declared_) return g;
    }
  }
  RotationInput out;
  size_t j = i;
  const Got g = product(j, r.end, out);
  if (g != Got::Rotation) return g;
  if (j < r.end) {
    failAtToken(j, token_rotationExpected::kStatementEnd);
    return Got::Failed;
  }
  // q.setFromEuler(e) changes q (three.js); a method called for its value
  // alone (r.inv()) is the rotation of the statement either way.
  const std::string_view head = tokText(i);
  const size_t dot = head.rfind('.');
  if (toks_[i].kind == K::Name && dot != std::string_view::npos) {
    const auto v = vars_.find(head.substr(0, dot));
    if (v != vars_.end() && v->second.isRotation) v->second.rotation = out;
  }
  result_ = out;
  return Got::Rotation;
}

// TYPE NAME; TYPE NAME = value; TYPE NAME(args) or TYPE NAME{args}.
// declared_ says whether the statement had one of these shapes.
Got Reader::declaration(Range r, size_t name) {
  declared_ = false;
  const size_t after = name + 1;
  const std::string_view var = tokText(name);
  const std::string_view type = tokText(r.begin);
  if (after == r.end) {
    Variable v;
    v.type = type;
    vars_[var] = v;
    declared_ = true;
    return Got::None;
  }
  if (isPunct(after, "=")) {
    declared_ = true;
    return assignment(var, Range{after + 1, r.end});
  }
  if (!(isPunct(after, "(") || isPunct(after, "{")) || closing(after, r.end) != r.end - 1) return Got::None;
  declared_ = true;
  RotationInput out;
  const Got g = call(r.begin, after, arguments(after), out);
  Variable v;
  v.type = type;
  if (g == Got::Rotation) {
    v.isRotation = true;
    v.rotation = out;
    result_ = out;
  } else {
    // glm::dvec3 axis(0, 0, 1): the list (0, 0, 1) is its value.
    v.begin = after;
    v.end = r.end;
  }
  vars_[var] = v;
  return g;
}

// Eigen's comma initializer, m << r00, r01, ..., r22, for a matrix declared
// before (Eigen::Matrix3d m;): the entries row by row.
Got Reader::commaInitializer(size_t name, Range list) {
  const auto v = vars_.find(tokText(name));
  if (v == vars_.end() || v->second.type.find("Matrix") == std::string_view::npos) return Got::None;
  std::vector<double> e;
  if (!numbers(list, 9, 9, false, AngleUnit::Rad, token_rotationItems::kEntries, e)) return Got::Failed;
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) at(m, i, j) = e[3 * i + j];
  v->second.isRotation = true;
  v->second.rotation = result_ = matrixInput(m);
  return Got::Rotation;
}

// name = value. A list (a nested list, np.array(..)) is a matrix where it
// reads as one and otherwise a value for later (angles = [72, 45, 60]).
Got Reader::assignment(std::string_view target, Range value) {
  if (value.empty()) return Got::None;
  Variable v;
  v.begin = value.begin;
  v.end = value.end;
  const size_t first = value.begin;
  const bool list = isPunct(first, "[") || (toks_[first].kind == K::Name && isArrayName(tokText(first)) &&
                                            isPunct(first + 1, "(") && closing(first + 1, value.end) == value.end - 1);
  RotationInput out;
  Got g = Got::None;
  if (list) {
    Mat3 m;
    ++soft_;
    const bool read = matrixText(value, AngleUnit::Rad, m);
    --soft_;
    if (read) {
      out = matrixInput(m);
      g = Got::Rotation;
    } else {
      error_ = Message();
    }
  } else {
    size_t j = value.begin;
    g = product(j, value.end, out);
    if (g == Got::Failed) return g;
    if (g == Got::Rotation && j < value.end) {
      failAtToken(j, token_rotationExpected::kStatementEnd);
      return Got::Failed;
    }
  }
  if (g == Got::Rotation) {
    v.isRotation = true;
    v.rotation = result_ = out;
  }
  vars_[target] = v;
  return g;
}

// ---------------------------------------------------------------- rotations

Got Reader::product(size_t& i, size_t end, RotationInput& out) {
  std::vector<RotationInput> factors;
  std::vector<size_t> at;
  for (;;) {
    at.push_back(offsetOfTok(i));
    RotationInput f;
    const Got g = factor(i, end, f);
    if (g != Got::Rotation) return g;
    factors.push_back(f);
    if (i >= end || !isPunct(i, "*")) break;
    ++i;
  }
  if (factors.size() == 1) {
    out = factors[0];
    return Got::Rotation;
  }
  return compose(factors, at, out);
}

bool Reader::failUnclosed(size_t open, size_t end) {
  static const char* const kClosers[] = {")", "]", "}"};
  const char o = tokText(open)[0];
  const char* closer = kClosers[o == '(' ? 0 : o == '[' ? 1 : 2];
  const LineColumn opened = position(toks_[open].begin);
  const Found f = found(end);
  return fail(offsetOfTok(end), msg::rotationUnclosed, closer, static_cast<double>(opened.line),
              static_cast<double>(opened.column), f.seen, f.text);
}

Got Reader::factor(size_t& i, size_t end, RotationInput& out) {
  const Level level(depth_);
  if (level.tooDeep()) return failTooDeep(offsetOfTok(i)) ? Got::None : Got::Failed;
  if (i >= end) return Got::None;
  if (isPunct(i, "(")) {
    const size_t close = closing(i, end);
    if (close == kNone) return failUnclosed(i, end) ? Got::None : Got::Failed;
    size_t j = i + 1;
    const Got g = product(j, close, out);
    if (g != Got::Rotation) return g;
    if (j != close) return Got::None;  // (q, 2) is a tuple
    i = close + 1;
    return methods(i, end, out);
  }
  if (isPunct(i, "[")) {
    const size_t close = closing(i, end);
    if (close == kNone) return failUnclosed(i, end) ? Got::None : Got::Failed;
    Mat3 m;
    if (!matrixText(Range{i, close + 1}, AngleUnit::Rad, m)) return Got::Failed;
    out = matrixInput(m);
    i = close + 1;
    return methods(i, end, out);
  }
  if (toks_[i].kind == K::Name) return name(i, end, out);
  return Got::None;
}

// A constructor or function call, a variable, or a method of a variable,
// then any methods called on the result.
Got Reader::name(size_t& i, size_t end, RotationInput& out) {
  if (tokText(i) == "new") ++i;
  if (i >= end || toks_[i].kind != K::Name) return Got::None;
  const size_t nameTok = i;
  const std::string_view qn = tokText(i);
  const size_t dot = qn.rfind('.');
  const auto receiver = dot == std::string_view::npos ? vars_.end() : vars_.find(qn.substr(0, dot));
  const bool onVariable = receiver != vars_.end() && receiver->second.isRotation;
  const size_t open = skipTemplate(i + 1, end);
  if (open < end && (isPunct(open, "(") || isPunct(open, "{"))) {
    const size_t close = closing(open, end);
    if (close == kNone) return failUnclosed(open, end) ? Got::None : Got::Failed;
    const std::vector<Arg> args = arguments(open);
    Got g = Got::None;
    if (onVariable) {
      out = receiver->second.rotation;
      g = method(qn.substr(dot + 1), toks_[nameTok].begin, args, out);
    } else {
      g = call(nameTok, open, args, out);
    }
    if (g != Got::Rotation) return g;
    i = close + 1;
    return methods(i, end, out);
  }
  i = open;
  const auto v = vars_.find(qn);
  if (v != vars_.end() && v->second.isRotation) {
    out = v->second.rotation;
    return methods(i, end, out);
  }
  // numpy's m.T
  if (onVariable && qn.substr(dot + 1) == "T") {
    out = inverted(receiver->second.rotation);
    return methods(i, end, out);
  }
  return Got::None;
}

Got Reader::methods(size_t& i, size_t end, RotationInput& out) {
  while (i + 1 < end && isPunct(i, ".") && toks_[i + 1].kind == K::Name) {
    const std::string_view m = tokText(i + 1);
    const size_t at = toks_[i + 1].begin;
    if (!isPunct(i + 2, "(")) {
      if (m != "T") return Got::None;
      out = inverted(out);
      i += 2;
      continue;
    }
    const size_t close = closing(i + 2, end);
    if (close == kNone) return failUnclosed(i + 2, end) ? Got::None : Got::Failed;
    const Got g = method(m, at, arguments(i + 2), out);
    if (g != Got::Rotation) return g;
    i = close + 1;
  }
  return Got::Rotation;
}

// Methods that give the same rotation in another form, its inverse, or (the
// setters of three.js) a new rotation from their arguments.
Got Reader::method(std::string_view m, size_t at, const std::vector<Arg>& args, RotationInput& out) {
  static const char* const kSame[] = {"as_quat", "as_matrix", "as_dcm",     "as_rotvec",        "as_euler",
                                      "as_mrp",  "normalize", "normalized", "toRotationMatrix", "matrix",
                                      "clone",   "eval",      "finished"};
  static const char* const kInverse[] = {"inv",        "inverse",   "invert",    "conjugate",
                                         "conjugated", "transpose", "transposed"};
  static const char* const kFromRotation[] = {"setFromEuler",          "setFromQuaternion",
                                              "setFromRotationMatrix", "makeRotationFromQuaternion",
                                              "makeRotationFromEuler", "copy"};
  if (oneOf(m, kSame)) return Got::Rotation;
  if (oneOf(m, kInverse)) {
    out = inverted(out);
    return Got::Rotation;
  }
  if (oneOf(m, kFromRotation)) {
    if (args.empty() && m == "copy") return Got::Rotation;
    return rotationArg(argument(args, 0, ""), at, out);
  }
  if (m == "setFromAxisAngle" || m == "makeRotationAxis") {
    if (!checkArity(m, at, args, 2, 2, "(axis, angle)")) return Got::Failed;
    Vec3 axis;
    double angle;
    if (!vec3(args[0].range, false, AngleUnit::Rad, axis) || !number(args[1].range, true, AngleUnit::Rad, angle))
      return Got::Failed;
    return axisAngle(axis, angle, args[0].range, out);
  }
  if (m == "makeRotationX" || m == "makeRotationY" || m == "makeRotationZ") {
    double angle;
    if (!checkArity(m, at, args, 1, 1, "(angle)") || !number(args[0].range, true, AngleUnit::Rad, angle))
      return Got::Failed;
    out = axisAngleInput(basis(m.back() - 'X'), angle);
    return Got::Rotation;
  }
  if (m == "set") return threeSet(at, args, out);
  if (m == "multiply" || m == "premultiply") {
    RotationInput other;
    const Got g = rotationArg(argument(args, 0, ""), at, other);
    if (g != Got::Rotation) return g;
    const std::vector<RotationInput> f =
        m == "multiply" ? std::vector<RotationInput>{out, other} : std::vector<RotationInput>{other, out};
    return compose(f, {at, at}, out);
  }
  return Got::None;
}

// three.js set(): a quaternion's x, y, z, w or a Matrix3's 9 entries row by
// row.
Got Reader::threeSet(size_t pos, const std::vector<Arg>& args, RotationInput& out) {
  if (args.size() != 4 && args.size() != 9) {
    checkArity("set", pos, args, 4, 9, "(x, y, z, w) or (9 entries, row by row)");
    return Got::Failed;
  }
  std::vector<double> v(args.size());
  for (size_t k = 0; k < args.size(); ++k)
    if (!number(args[k].range, false, AngleUnit::Rad, v[k])) return Got::Failed;
  if (args.size() == 4) return quaternion(Quat(v[3], v[0], v[1], v[2]), pos, out);
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) at(m, i, j) = v[3 * i + j];
  out = matrixInput(m);
  return Got::Rotation;
}

Got Reader::quaternion(const Quat& q, size_t at, RotationInput& out) {
  if (isZero(q)) return failed(at, msg::rotationZeroQuaternion);
  out = quatInput(q);
  return Got::Rotation;
}

Got Reader::axisAngle(const Vec3& axis, double angle, Range axisRange, RotationInput& out) {
  if (isZero(axis)) return failed(offsetOfTok(axisRange.begin), msg::rotationZeroAxis);
  out = axisAngleInput(axis, angle);
  return Got::Rotation;
}

// ---------------------------------------------------------------- libraries

Got Reader::call(size_t nameTok, size_t open, const std::vector<Arg>& args, RotationInput& out) {
  const std::string_view qn = tokText(nameTok), f = lastPart(qn);
  const size_t at = toks_[nameTok].begin;
  const bool eigenStyle = qn.find("::") != std::string_view::npos || isPunct(nameTok + 1, "<");
  if (f.compare(0, 5, "from_") == 0 || f == "identity" || f == "Identity") return scipy(f, at, args, out);
  if ((f == "Quaternion" && !eigenStyle) || f == "Euler" || f == "Matrix3" || f == "Matrix4")
    return three(f, at, args, out);
  static const char* const kEigen[] = {"Quaternion", "Quaterniond", "Quaternionf", "AngleAxis",
                                       "AngleAxisd", "AngleAxisf",  "Matrix3d",    "Matrix3f"};
  if (oneOf(f, kEigen) || (f == "Matrix" && eigenStyle)) return eigen(f, at, args, out);
  const Got g = glm(f, at, args, out);
  if (g != Got::None) return g;
  if (isArrayName(qn)) {
    Mat3 m;
    if (!matrixText(Range{nameTok, match_[open] + 1}, AngleUnit::Rad, m)) return Got::Failed;
    out = matrixInput(m);
    return Got::Rotation;
  }
  // print(r), torch.tensor(..): a call of one argument that is a rotation
  // passes it on; a list that is no matrix there is not an error.
  if (args.size() != 1 || !args[0].key.empty()) return Got::None;
  ++soft_;
  const Got passed = rotationArg(&args[0], at, out);
  --soft_;
  if (passed != Got::Failed) return passed;
  if (isPunct(args[0].range.begin, "[")) {
    error_ = Message();
    return Got::None;
  }
  // Read again for the message, once: inner calls of this kind are soft.
  return soft_ > 0 ? passed : rotationArg(&args[0], at, out);
}

Got Reader::scipy(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out) {
  if (f == "identity" || f == "Identity") return quaternion(Quat(1, 0, 0, 0), at, out);
  if (f == "from_euler") return scipyEuler(at, args, out);
  bool degrees = false;
  std::vector<double> v;
  if (f == "from_quat") {
    bool scalarFirst = false;
    const Arg* q = argument(args, 0, "quat");
    if (!checkArity(f, at, args, 1, 2, "(quat, scalar_first=False)") ||
        !required(q, at, token_rotationExpected::kList) || !flag(argument(args, kNone, "scalar_first"), scalarFirst) ||
        !numbers(q->range, 4, 4, false, AngleUnit::Rad, token_rotationItems::kNumbers, v))
      return Got::Failed;
    return quaternion(scalarFirst ? Quat(v[0], v[1], v[2], v[3]) : Quat(v[3], v[0], v[1], v[2]), at, out);
  }
  if (f == "from_matrix" || f == "from_dcm") {
    if (!checkArity(f, at, args, 1, 1, "(matrix)")) return Got::Failed;
    return matrixArg(argument(args, 0, "matrix"), at, out);
  }
  if (f == "from_rotvec") {
    const Arg* r = argument(args, 0, "rotvec");
    if (!checkArity(f, at, args, 1, 2, "(rotvec, degrees=False)") || !required(r, at, token_rotationExpected::kList) ||
        !flag(argument(args, 1, "degrees"), degrees) ||
        !numbers(r->range, 3, 3, true, degrees ? AngleUnit::Deg : AngleUnit::Rad, token_rotationItems::kNumbers, v))
      return Got::Failed;
    out = rotvecInput(Vec3(v[0], v[1], v[2]));
    return Got::Rotation;
  }
  return failed(at, msg::rotationScipyForm, showable(f) ? f : "");
}

// R.from_euler(seq, angles, degrees=False): 1 to 3 axes, all lower case
// (extrinsic) or all upper case (intrinsic), as scipy reads them.
Got Reader::scipyEuler(size_t at, const std::vector<Arg>& args, RotationInput& out) {
  const Arg* s = argument(args, 0, "seq");
  const Arg* a = argument(args, 1, "angles");
  bool degrees = false;
  std::string_view letters;
  if (!checkArity("from_euler", at, args, 2, 3, "(seq, angles, degrees=False)") ||
      !required(s, at, token_rotationExpected::kString) || !required(a, at, token_rotationExpected::kList) ||
      !flag(argument(args, 2, "degrees"), degrees) || !string(s->range, letters))
    return Got::Failed;
  int axes[3];
  bool upper = true, lower = true;
  for (size_t k = 0; k < letters.size() && k < 3; ++k) {
    const char c = letters[k];
    (c >= 'X' && c <= 'Z' ? lower : upper) = false;
    axes[k] = c >= 'x' ? c - 'x' : c - 'X';
    if (!((c >= 'x' && c <= 'z') || (c >= 'X' && c <= 'Z'))) upper = lower = false;
  }
  const size_t where0 = offsetOfTok(s->range.begin);
  const Found f = found(s->range.begin);
  if (letters.empty() || letters.size() > 3 || (!upper && !lower))
    return failed(where0, msg::rotationScipyAxes, f.seen, f.text);
  std::vector<double> v;
  const AngleUnit unit = degrees ? AngleUnit::Deg : AngleUnit::Rad;
  if (!numbers(a->range, letters.size(), letters.size(), true, unit, token_rotationItems::kAngles, v))
    return Got::Failed;
  if (!eulerOfAxes(axes, v.data(), letters.size(), upper, out))
    return failed(where0, msg::rotationNotASequence, f.text);
  return Got::Rotation;
}

Got Reader::three(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out) {
  std::vector<double> v(4, 0.0);
  if (f == "Matrix3" || f == "Matrix4") {
    if (!args.empty()) return Got::None;
    out = matrixInput(Mat3(1.0));
    return Got::Rotation;
  }
  if (f == "Quaternion") {
    if (args.empty()) return quaternion(Quat(1, 0, 0, 0), at, out);
    if (!checkArity("THREE.Quaternion", at, args, 4, 4, "(x, y, z, w)")) return Got::Failed;
    for (size_t k = 0; k < 4; ++k)
      if (!number(args[k].range, false, AngleUnit::Rad, v[k])) return Got::Failed;
    return quaternion(Quat(v[3], v[0], v[1], v[2]), at, out);
  }
  // THREE.Euler(x, y, z, order): the angles about x, y and z whatever the
  // order, which is intrinsic.
  if (!checkArity("THREE.Euler", at, args, 0, 4, "(x, y, z, order)")) return Got::Failed;
  for (size_t k = 0; k < 3 && k < args.size(); ++k)
    if (!number(args[k].range, true, AngleUnit::Rad, v[k])) return Got::Failed;
  std::string_view order = "XYZ";
  if (args.size() == 4 && !string(args[3].range, order)) return Got::Failed;
  static const char* const kOrders[] = {"XYZ", "YXZ", "ZXY", "ZYX", "YZX", "XZY"};
  if (!oneOf(order, kOrders)) {
    const Found f = found(args[3].range.begin);
    return failed(offsetOfTok(args[3].range.begin), msg::rotationThreeOrder, f.seen, f.text);
  }
  const EulerSeq seq = *parseEulerSeq(order);
  out = eulerInput(seq, Vec3(v[seq.axes[0]], v[seq.axes[1]], v[seq.axes[2]]));
  return Got::Rotation;
}

Got Reader::glm(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out) {
  static const char* const kSame[] = {"mat3_cast", "toMat3", "quat_cast", "toQuat", "mat4_cast", "toMat4", "normalize"};
  static const char* const kInverse[] = {"inverse", "conjugate", "transpose", "inv"};
  if (isGlmQuatName(f)) return glmQuat(at, args, out);
  if (isGlmMatrixName(f)) return glmMatrix(at, args, out);
  if (f.compare(0, 10, "eulerAngle") == 0) return glmEuler(f.substr(10), at, args, out);
  if (f == "yawPitchRoll") return glmEuler("YXZ", at, args, out);
  if (f == "angleAxis" || f == "rotate") {
    // angleAxis(angle, axis); rotate(m, angle, axis) is m times that.
    const size_t n = f == "rotate" ? 3 : 2;
    if (args.size() != n) return Got::None;  // rotate(q, v) turns a vector
    RotationInput base = quatInput(Quat(1, 0, 0, 0)), turn;
    if (n == 3) {
      const Got g = rotationArg(&args[0], at, base);
      if (g != Got::Rotation) return g;
    }
    double angle;
    Vec3 axis;
    if (!number(args[n - 2].range, true, AngleUnit::Rad, angle) ||
        !vec3(args[n - 1].range, false, AngleUnit::Rad, axis))
      return Got::Failed;
    if (axisAngle(axis, angle, args[n - 1].range, turn) != Got::Rotation) return Got::Failed;
    return compose({base, turn}, {at, at}, out);
  }
  const bool same = oneOf(f, kSame), inverse = oneOf(f, kInverse);
  if (!(same || inverse) || args.size() != 1) return Got::None;
  const Got g = rotationArg(&args[0], at, out);
  if (g == Got::Rotation && inverse) out = inverted(out);
  return g;
}

// glm::dquat(w, x, y, z), (w, axis part), (a rotation), or (dvec3 angles):
// GLM's quaternion of Euler angles, Rz(z) Ry(y) Rx(x), extrinsic xyz.
Got Reader::glmQuat(size_t at, const std::vector<Arg>& args, RotationInput& out) {
  std::vector<double> v(4);
  switch (args.size()) {
    case 0:
      return quaternion(Quat(1, 0, 0, 0), at, out);
    case 1: {
      const Got g = rotationArg(&args[0], at, out);
      if (g != Got::None) return g;
      Vec3 angles;
      if (!vec3(args[0].range, true, AngleUnit::Rad, angles)) return Got::Failed;
      out = eulerInput(*parseEulerSeq("xyz"), angles);
      return Got::Rotation;
    }
    case 2: {
      Vec3 u;
      if (!number(args[0].range, false, AngleUnit::Rad, v[0]) || !vec3(args[1].range, false, AngleUnit::Rad, u))
        return Got::Failed;
      return quaternion(Quat(v[0], u.x, u.y, u.z), at, out);
    }
    case 4:
      for (size_t k = 0; k < 4; ++k)
        if (!number(args[k].range, false, AngleUnit::Rad, v[k])) return Got::Failed;
      return quaternion(Quat(v[0], v[1], v[2], v[3]), at, out);
    default:
      checkArity("glm::dquat", at, args, 4, 4, "(w, x, y, z)");
      return Got::Failed;
  }
}

// glm::eulerAngleYXZ(a, b, c) is Ry(a) Rx(b) Rz(c) (GLM 0.9.9,
// gtx/euler_angles.hpp): intrinsic, angles in the name's order; the names
// of one and two axes too.
Got Reader::glmEuler(std::string_view letters, size_t at, const std::vector<Arg>& args, RotationInput& out) {
  int axes[3];
  if (letters.empty() || letters.size() > 3) return Got::None;
  for (size_t k = 0; k < letters.size(); ++k) {
    if (letters[k] < 'X' || letters[k] > 'Z') return Got::None;
    axes[k] = letters[k] - 'X';
  }
  if (!checkArity("glm::eulerAngle" + std::string(letters), at, args, letters.size(), letters.size(), "(angles)"))
    return Got::Failed;
  double angles[3];
  for (size_t k = 0; k < letters.size(); ++k)
    if (!number(args[k].range, true, AngleUnit::Rad, angles[k])) return Got::Failed;
  if (!eulerOfAxes(axes, angles, letters.size(), true, out)) return Got::None;
  return Got::Rotation;
}

// GLM's matrices are column-major: 3 dvec3 are columns, 9 numbers go column
// by column; one number s is s I; a mat4's rotation is its upper left 3x3.
Got Reader::glmMatrix(size_t pos, const std::vector<Arg>& args, RotationInput& out) {
  Mat3 m(1.0);
  if (args.size() == 1) {
    const Got g = rotationArg(&args[0], pos, out);
    if (g != Got::None) return g;
    double s;
    if (!number(args[0].range, false, AngleUnit::Rad, s)) return Got::Failed;
    m = Mat3(s);
  } else if (args.size() == 3) {
    for (int j = 0; j < 3; ++j)
      if (!vec3(args[j].range, false, AngleUnit::Rad, m[j])) return Got::Failed;
  } else if (args.size() == 9 || args.size() == 16) {
    const size_t rows = args.size() == 9 ? 3 : 4;
    for (size_t j = 0; j < 3; ++j)
      for (size_t i = 0; i < 3; ++i)
        if (!number(args[rows * j + i].range, false, AngleUnit::Rad, at(m, static_cast<int>(i), static_cast<int>(j))))
          return Got::Failed;
  } else if (!args.empty()) {
    checkArity("glm::dmat3", pos, args, 3, 3, "(3 columns, or 9 numbers column by column)");
    return Got::Failed;
  }
  out = matrixInput(m);
  return Got::Rotation;
}

Got Reader::eigen(std::string_view f, size_t at, const std::vector<Arg>& args, RotationInput& out) {
  if (args.size() == 1) return rotationArg(&args[0], at, out);
  if (args.empty()) return Got::None;  // declared, set later
  std::vector<double> v(4);
  if (f.compare(0, 9, "AngleAxis") == 0) {
    if (!checkArity(f, at, args, 2, 2, "(angle, axis)")) return Got::Failed;
    Vec3 axis;
    if (!number(args[0].range, true, AngleUnit::Rad, v[0]) || !vec3(args[1].range, false, AngleUnit::Rad, axis))
      return Got::Failed;
    return axisAngle(axis, v[0], args[1].range, out);
  }
  if (f.compare(0, 10, "Quaternion") != 0) return Got::None;
  if (!checkArity(f, at, args, 4, 4, "(w, x, y, z)")) return Got::Failed;
  for (size_t k = 0; k < 4; ++k)
    if (!number(args[k].range, false, AngleUnit::Rad, v[k])) return Got::Failed;
  return quaternion(Quat(v[0], v[1], v[2], v[3]), at, out);
}

// A product of rotations, left to right (A * B applies B first). Identity
// factors drop out (glm::rotate(glm::dmat4(1.0), ..)); up to three
// rotations about coordinate axes that form a sequence are those Euler
// angles, intrinsic; anything else is the product of the quaternions.
Got Reader::compose(const std::vector<RotationInput>& factors, const std::vector<size_t>& at, RotationInput& out) {
  std::vector<size_t> kept;
  for (size_t k = 0; k < factors.size(); ++k)
    if (!isIdentity(factors[k])) kept.push_back(k);
  if (kept.empty()) return quaternion(Quat(1, 0, 0, 0), at[0], out);
  if (kept.size() == 1) {
    out = factors[kept[0]];
    return Got::Rotation;
  }
  if (kept.size() <= 3) {
    int axes[3];
    double angles[3];
    size_t n = 0;
    for (size_t k : kept) {
      axes[n] = elementaryAxis(factors[k], angles[n]);
      if (axes[n] < 0) break;
      ++n;
    }
    if (n == kept.size() && eulerOfAxes(axes, angles, n, true, out)) return Got::Rotation;
  }
  Quat q(1, 0, 0, 0);
  for (size_t k : kept) {
    Quat f;
    if (!quatOf(factors[k], at[k], f)) return Got::Failed;
    q = multiply(q, f);
  }
  out = quatInput(q);
  return Got::Rotation;
}

bool Reader::quatOf(const RotationInput& r, size_t at, Quat& q) {
  switch (r.kind) {
    case RotationInput::Kind::Matrix:
      if (!checkMatrix(r.matrix).isRotation) return fail(at, msg::rotationFactorNotRotation);
      q = quatFromMatrix(r.matrix);
      return true;
    case RotationInput::Kind::Quat:
      q = normalized(r.quat);
      return true;
    case RotationInput::Kind::Euler:
      q = quatFromEuler(r.seq, r.vec);
      return true;
    case RotationInput::Kind::AxisAngle:
      q = quatFromAxisAngle(r.vec, r.angle);
      return true;
    case RotationInput::Kind::Rotvec:
      q = quatFromRotvec(r.vec);
      return true;
  }
  return true;
}

// ---------------------------------------------------------------- arguments

// The arguments of the call whose '(' is at `open`: split at commas outside
// brackets; name=value is a keyword argument. A trailing comma is allowed.
std::vector<Arg> Reader::arguments(size_t open) {
  const size_t close = match_[open];
  std::vector<Arg> args;
  const auto add = [&](size_t b, size_t e) {
    Arg a{Range{b, e}, ""};
    const std::string_view first = b < e ? tokText(b) : "";
    if (e - b >= 2 && toks_[b].kind == K::Name && first.find_first_of(".:") == std::string_view::npos &&
        isPunct(b + 1, "=")) {
      a.key = first;
      a.range.begin = b + 2;
    }
    args.push_back(a);
  };
  size_t start = open + 1;
  for (size_t j = open + 1; j < close; ++j) {
    if (match_[j] != kNone) {
      j = match_[j];
    } else if (isPunct(j, ",")) {
      add(start, j);
      start = j + 1;
    }
  }
  if (start < close) add(start, close);
  return args;
}

// A keyword argument named `key`, or else the positional one at `position`.
const Arg* Reader::argument(const std::vector<Arg>& args, size_t position, std::string_view key) {
  for (const Arg& a : args)
    if (!key.empty() && a.key == key) return &a;
  size_t k = 0;
  for (const Arg& a : args) {
    if (!a.key.empty()) continue;
    if (k++ == position) return &a;
  }
  return nullptr;
}

bool Reader::checkArity(std::string_view f, size_t at, const std::vector<Arg>& args, size_t least, size_t most,
                        const char* signature) {
  if (args.size() >= least && args.size() <= most) return true;
  return fail(at, msg::rotationArguments, showable(f) ? f : "", static_cast<double>(least), static_cast<double>(most),
              static_cast<double>(args.size()), signature);
}

// A positional or keyword argument that must be there (R.from_euler(x=1)).
bool Reader::required(const Arg* a, size_t at, int expected) {
  return a != nullptr || failExpected(at, expected, Found{token_rotationSeen::kOther, ""});
}

// An argument that is a rotation: a call, a variable, a product, a matrix
// written as a nested list.
Got Reader::rotationArg(const Arg* a, size_t at, RotationInput& out) {
  if (a == nullptr || a->range.empty()) {
    failExpected(at, token_rotationExpected::kRotation, Found{token_rotationSeen::kOther, ""});
    return Got::Failed;
  }
  size_t j = a->range.begin;
  const Got g = product(j, a->range.end, out);
  if (g == Got::Rotation && j < a->range.end) {
    failAtToken(j, token_rotationExpected::kArgumentEnd);
    return Got::Failed;
  }
  return g;
}

// from_matrix(m): a rotation, or else the text of a 3x3 matrix.
Got Reader::matrixArg(const Arg* a, size_t at, RotationInput& out) {
  const Got g = rotationArg(a, at, out);
  if (g != Got::None) return g;
  Mat3 m;
  if (!matrixText(a->range, AngleUnit::Rad, m)) return Got::Failed;
  out = matrixInput(m);
  return Got::Rotation;
}

// A variable whose value is text to read (a list, a number, a string).
const Variable* Reader::variable(Range r) {
  if (r.end != r.begin + 1 || toks_[r.begin].kind != K::Name) return nullptr;
  const auto v = vars_.find(tokText(r.begin));
  if (v == vars_.end() || v->second.isRotation || v->second.end <= v->second.begin) return nullptr;
  return &v->second;
}

bool Reader::number(Range r, bool angle, AngleUnit unit, double& out) {
  const Level level(depth_);
  if (level.tooDeep()) return failTooDeep(offsetOfTok(r.begin));
  if (r.empty()) return failAtToken(r.begin, token_rotationExpected::kNumber);
  if (const Variable* v = variable(r)) return number(Range{v->begin, v->end}, angle, unit, out);
  Rewritten rw;
  rewrite(r, rw, 0);
  rw.from.push_back(toks_[r.end - 1].end);
  // Code computes in its language, whose functions take and give radians as
  // plain numbers (np.sin(30) is the sine of 30 radians, np.arctan2(1, 1) is
  // 0.785...), and only then does degrees=True read the number in degrees;
  // so not v1.2's units inside expressions, which would read sin(30) as
  // sin 30 degrees and arctan2(1, 1) as 45 degrees. In radians the two
  // agree. x / 180 * pi is the parser's own conversion of degrees.
  const bool degrees = angle && unit == AngleUnit::Deg;
  const Result<double> x = angle && !degrees ? angleNumber(rw.text, unit) : plainNumber(rw.text, AngleUnit::Rad);
  if (!x.ok()) return failFromParser(x.error, rw.text, [&rw](size_t o) { return rw.from[o]; });
  out = degrees ? x.value / 180 * kPi : x.value;
  return true;
}

bool Reader::matrixText(Range r, AngleUnit unit, Mat3& out) {
  const Level level(depth_);
  if (level.tooDeep()) return failTooDeep(offsetOfTok(r.begin));
  if (r.empty()) return failAtToken(r.begin, token_rotationExpected::kMatrix);
  if (const Variable* v = variable(r)) return matrixText(Range{v->begin, v->end}, unit, out);
  Rewritten rw;
  rewrite(r, rw, 0);
  rw.from.push_back(toks_[r.end - 1].end);
  const Result<Mat3> m = plainMatrix(rw.text, unit);
  if (!m.ok()) return failFromParser(m.error, rw.text, [&rw](size_t o) { return rw.from[o]; });
  out = m.value;
  return true;
}

// Between `least` and `most` numbers.
bool Reader::numbers(Range r, size_t least, size_t most, bool angles, AngleUnit unit, int items,
                     std::vector<double>& out) {
  out.clear();
  if (!listItems(r, angles, unit, out)) return false;
  if (out.size() >= least && out.size() <= most) return true;
  return fail(offsetOfTok(r.begin), msg::rotationCount, static_cast<double>(least), static_cast<double>(most),
              static_cast<double>(out.size()), items);
}

bool Reader::vec3(Range r, bool angles, AngleUnit unit, Vec3& out) {
  std::vector<double> v;
  const int items = angles ? token_rotationItems::kAngles : token_rotationItems::kNumbers;
  if (!numbers(r, 3, 3, angles, unit, items, v)) return false;
  out = Vec3(v[0], v[1], v[2]);
  return true;
}

// The numbers of a list as code writes one: a, b, c; [a, b, c]; (a, b, c);
// np.array([..]); np.deg2rad([..]) (its numbers in degrees);
// glm::dvec3(..), Eigen::Vector3d(..), new THREE.Vector3(..);
// Eigen::Vector3d::UnitZ(); v.normalized(); a variable; or one number.
bool Reader::listItems(Range r, bool angles, AngleUnit unit, std::vector<double>& out) {
  const Level level(depth_);
  if (level.tooDeep()) return failTooDeep(offsetOfTok(r.begin));
  if (r.empty()) return failAtToken(r.begin, token_rotationExpected::kList);
  if (const Variable* v = variable(r)) return listItems(Range{v->begin, v->end}, angles, unit, out);
  std::vector<Range> items;
  size_t start = r.begin;
  for (size_t j = r.begin; j < r.end; ++j) {
    if (match_[j] != kNone && match_[j] < r.end) {
      j = match_[j];
    } else if (isPunct(j, ",")) {
      items.push_back(Range{start, j});
      start = j + 1;
    }
  }
  if (!items.empty()) {
    if (start < r.end) items.push_back(Range{start, r.end});
    for (const Range& item : items) {
      double x;
      if (!number(item, angles, unit, x)) return false;
      out.push_back(x);
    }
    return true;
  }
  const size_t b = r.begin, e = r.end;
  if ((isPunct(b, "[") || isPunct(b, "(")) && closing(b, e) == e - 1)
    return b + 1 == e - 1 || listItems(Range{b + 1, e - 1}, angles, unit, out);
  // v.normalized(): the direction is what counts
  if (e - b >= 4 && isPunct(e - 4, ".") && (tokText(e - 3) == "normalized" || tokText(e - 3) == "normalize") &&
      isPunct(e - 2, "(") && isPunct(e - 1, ")"))
    return listItems(Range{b, e - 4}, angles, unit, out);
  if (toks_[b].kind == K::Name) return listCall(r, angles, unit, out);
  double x;
  if (!number(r, angles, unit, x)) return false;
  out.push_back(x);
  return true;
}

bool Reader::listCall(Range r, bool angles, AngleUnit unit, std::vector<double>& out) {
  size_t k = r.begin;
  if (tokText(k) == "new" && k + 1 < r.end) ++k;
  const std::string_view qn = tokText(k), last = lastPart(qn);
  const size_t open = skipTemplate(k + 1, r.end);
  const bool call = isPunct(open, "(") && closing(open, r.end) == r.end - 1;
  const auto v = vars_.find(qn.substr(0, qn.size() - last.size() - 1));
  if (call && open == r.end - 2 && (last == "UnitX" || last == "UnitY" || last == "UnitZ")) {
    const Vec3 u = basis(last.back() - 'X');
    out.insert(out.end(), {u.x, u.y, u.z});
    return true;
  }
  if (call && (last == "normalized" || last == "normalize") && last.size() < qn.size() && v != vars_.end() &&
      !v->second.isRotation)
    return listItems(Range{v->second.begin, v->second.end}, angles, unit, out);
  if (call) {
    const std::vector<Arg> args = arguments(open);
    const bool wrapper = isArrayName(qn) || last == "normalize" || last == "tuple" || last == "list";
    if ((wrapper || isDegToRad(qn)) && !args.empty()) {
      if (isDegToRad(qn)) return listItems(args[0].range, true, AngleUnit::Deg, out);
      return listItems(args[0].range, angles, unit, out);
    }
    if (isVectorName(last)) return open + 1 == r.end - 1 || listItems(Range{open + 1, r.end - 1}, angles, unit, out);
  }
  double x;
  if (!number(r, angles, unit, x)) return false;
  out.push_back(x);
  return true;
}

bool Reader::string(Range r, std::string_view& out) {
  const Level level(depth_);
  if (!level.tooDeep() && r.end == r.begin + 1 && toks_[r.begin].kind == K::String) {
    const std::string_view s = tokText(r.begin);
    const size_t q = s.size() >= 6 && s[1] == s[0] && s[2] == s[0] ? 3 : 1;
    out = s.substr(q, s.size() - 2 * q);
    return true;
  }
  if (!level.tooDeep())
    if (const Variable* v = variable(r)) return string(Range{v->begin, v->end}, out);
  return failAtToken(r.begin, token_rotationExpected::kString);
}

bool Reader::flag(const Arg* a, bool& out) {
  if (a == nullptr) return true;
  const std::string_view s = a->range.end == a->range.begin + 1 ? tokText(a->range.begin) : "";
  if (s == "True" || s == "true" || s == "1") {
    out = true;
  } else if (s == "False" || s == "false" || s == "0") {
    out = false;
  } else {
    return failAtToken(a->range.begin, token_rotationExpected::kFlag);
  }
  return true;
}

// Copies the tokens of r with library spellings turned into the grammar's:
// np.pi -> pi, np.arctan2 -> atan2, glm::radians(x) -> (x)deg, 1.0f -> 1.0,
// ** -> ^. White space between tokens is kept: in a matrix it separates
// entries.
void Reader::rewrite(Range r, Rewritten& out, int depth) {
  if (r.empty()) return;
  size_t pos = toks_[r.begin].begin;
  for (size_t j = r.begin; j < r.end; ++j) {
    const Tok& t = toks_[j];
    out.copy(clean_, pos, t.begin);
    pos = t.end;
    const std::string_view s = tokText(j);
    if (t.kind == K::Name) {
      if (const char* c = constantFor(s)) {
        out.add(c, t.begin);
        const size_t k = skipTemplate(j + 1, r.end);  // glm::pi<double>()
        if (k > j + 1 && k + 1 < r.end && isPunct(k, "(") && isPunct(k + 1, ")")) {
          j = k + 1;
          pos = toks_[j].end;
        }
        continue;
      }
      const size_t close = isPunct(j + 1, "(") ? closing(j + 1, r.end) : kNone;
      if (isDegToRad(s) && close != kNone && depth < kMaxDepth) {
        // As the language computes it, on the number whatever it came from
        // (glm::radians(atan2(1.0, 1.0)) is fine): not a deg suffix, which
        // v1.2 refuses on what is already an angle. x / 180 * pi is the
        // parser's own conversion of degrees, bit for bit.
        out.add("(", t.begin);
        rewrite(Range{j + 2, close}, out, depth + 1);
        out.add(")/180*pi", toks_[close].begin);
        j = close;
        pos = toks_[close].end;
        continue;
      }
      if (const char* f = functionFor(s)) {
        out.add(f, t.begin);
        continue;
      }
    } else if (t.kind == K::Number && isLetter(clean_[t.end - 1])) {
      out.copy(clean_, t.begin, t.end - 1);
      continue;
    } else if (s == "**") {
      out.add("^", t.begin);
      continue;
    }
    out.copy(clean_, t.begin, t.end);
  }
}

size_t Reader::closing(size_t open, size_t end) {
  const size_t m = open < match_.size() ? match_[open] : kNone;
  return m != kNone && m < end ? m : kNone;
}

// After a name, template arguments such as <double> or <double, 3, 3>.
size_t Reader::skipTemplate(size_t i, size_t end) {
  if (!isPunct(i, "<")) return i;
  for (size_t k = i + 1; k < end && k < i + 16; ++k) {
    if (isPunct(k, ">")) return k + 1;
    if (!(toks_[k].kind == K::Name || toks_[k].kind == K::Number || isPunct(k, ","))) return i;
  }
  return i;
}

// ---------------------------------------------------------------- entry

Result<RotationText> Reader::read() {
  // A link's head: a word, then ':' that is not '::'.
  const size_t headBegin = skipBlanks(text_, 0, text_.size());
  size_t headEnd = headBegin;
  while (headEnd < text_.size() && (isLetter(text_[headEnd]) || isDigit(text_[headEnd]))) ++headEnd;
  size_t colon = headEnd;
  while (colon < text_.size() && (text_[colon] == ' ' || text_[colon] == '\t')) ++colon;
  const bool head = headEnd > headBegin && isLetter(text_[headBegin]) && colon < text_.size() && text_[colon] == ':' &&
                    text_.compare(colon, 2, "::") != 0;
  bool ok;
  if (head) {
    const std::string_view word = text_.substr(headBegin, headEnd - headBegin);
    if (isAxisLetters(word) || isLinkWord(word)) {
      ok = link(headBegin, headEnd, colon);
    } else if (text_.find_first_of("(=", colon) == std::string_view::npos) {
      ok = fail(headBegin, msg::rotationBadHead, showable(word) ? word : "");
    } else {
      ok = code();
    }
  } else {
    ok = code();
  }
  if (!ok) return Result<RotationText>::fail(error_);
  return Result<RotationText>::of(result_);
}

}  // namespace

Result<RotationText> parseRotation(std::string_view text, AngleUnit unit, QuatOrder order) {
  return Reader(text, unit, order).read();
}

}  // namespace rotlab
