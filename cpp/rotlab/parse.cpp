#include "parse.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "doubledouble.hpp"
#include "messages.gen.hpp"
#include "text_chars.hpp"

namespace rotlab {

namespace {

// Every recursive path of the grammar goes through unary(), which counts
// levels: a pasted "((((..." or "----...1" cannot overflow the wasm stack.
constexpr int kMaxDepth = 200;
constexpr double kE = 2.71828182845904523536;
using text::kNotUtf8;

// ---------------------------------------------------------------- characters

bool isDigit(char c) { return c >= '0' && c <= '9'; }

using text::decodeUtf8;
using text::isSpace;
using text::lineBreakAt;

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

bool containsIgnoreCase(std::string_view text, std::string_view word) {
  for (size_t i = 0; i + word.size() <= text.size(); ++i)
    if (equalsIgnoreCase(text.substr(i, word.size()), word)) return true;
  return false;
}

// At least `digits` upper-case hex digits, as printf's "%0*X" writes them
// (printf itself would bring all its formatting, floats too, into the wasm).
std::string hex(unsigned value, int digits) {
  std::string out;
  for (int i = 0; value != 0 || i < digits; ++i, value >>= 4) out.insert(out.begin(), "0123456789ABCDEF"[value & 15]);
  return out;
}

// ---------------------------------------------------------------- tokens

enum class Tok {
  Number,
  Name,  // ASCII letters, digits and '_'; also π and ∞ alone
  Plus,
  Minus,
  Star,
  Slash,
  Caret,
  LParen,
  RParen,
  LBracket,
  RBracket,
  Comma,
  Semicolon,
  Dot,
  Degree,
  Newline,  // a run of line breaks and blank lines
  End,
  Bad,  // a character that has no place in the grammar
};

// A position is a byte offset; its line and column are worked out only for a
// message (locate), which keeps positions one machine word on the hot path.
struct Token {
  Tok kind = Tok::End;
  std::string_view text;
  size_t offset = 0;
  bool spaceBefore = false;  // white space or a line break just before it
  // White space or a line break just after it; worked out for + and - only
  // (a sign against its operand after a space starts a row's entry).
  bool spaceAfter = false;
  // A Number the lexer read exactly on the way (Clinger's fast path, see
  // Lexer::scanNumber), and its value; otherwise numberLiteral converts the
  // text.
  bool exact = false;
  double value = 0;
};

// What a byte starts, looked up once per token rather than by a chain of
// comparisons. Other: an ASCII byte the grammar has no place for; Utf8: a
// byte from 0x80 on, which starts a UTF-8 sequence (decoded off the hot
// path: Unicode spaces, −, ×, π, ...).
enum class Start : unsigned char { Other, Utf8, Space, LineBreak, Digit, Letter, Dot, Symbol };

struct ByteTable {
  Start start[256];
  Tok symbol[256];  // the token of a Start::Symbol byte
};

constexpr ByteTable makeByteTable() {
  ByteTable t{};
  for (int c = 0; c < 256; ++c) {
    t.start[c] = c < 0x80 ? Start::Other : Start::Utf8;
    t.symbol[c] = Tok::Bad;
  }
  for (const char c : {' ', '\t', '\v', '\f'}) t.start[int{c}] = Start::Space;
  t.start[int{'\r'}] = t.start[int{'\n'}] = Start::LineBreak;
  for (int c = '0'; c <= '9'; ++c) t.start[c] = Start::Digit;
  for (int c = 'a'; c <= 'z'; ++c) t.start[c] = t.start[c - 'a' + 'A'] = Start::Letter;
  t.start[int{'_'}] = Start::Letter;
  t.start[int{'.'}] = Start::Dot;
  const char symbols[] = "+-*/^()[],;";
  const Tok tokens[] = {Tok::Plus,   Tok::Minus,    Tok::Star,     Tok::Slash, Tok::Caret,    Tok::LParen,
                        Tok::RParen, Tok::LBracket, Tok::RBracket, Tok::Comma, Tok::Semicolon};
  for (int i = 0; symbols[i] != '\0'; ++i) {
    t.start[int{symbols[i]}] = Start::Symbol;
    t.symbol[int{symbols[i]}] = tokens[i];
  }
  return t;
}

constexpr ByteTable kBytes = makeByteTable();

inline Start startOf(char c) { return kBytes.start[static_cast<unsigned char>(c)]; }

// The hot path works on locals (the text's bytes, its size and a position)
// rather than on members, which every store into a Token could alias.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}
  // Reads the next token into t (in place: the parser's hot loop).
  void next(Token& t);
  Token next() {
    Token t;
    next(t);
    return t;
  }

 private:
  std::string_view text_;
  size_t offset_ = 0;
  bool afterSpace_ = false;
};

// Unicode white space at s[i]: its length in bytes, or 0.
[[gnu::noinline]] size_t unicodeSpaceLength(std::string_view s, size_t i) {
  char32_t cp;
  const size_t length = decodeUtf8(s, i, cp);
  return isSpace(cp) ? length : 0;
}

// White space at s[i]: its length in bytes, or 0.
inline size_t spaceLength(std::string_view s, size_t i) {
  if (i >= s.size()) return 0;
  const Start start = startOf(s[i]);
  if (start == Start::Space) return 1;
  return start == Start::Utf8 ? unicodeSpaceLength(s, i) : 0;
}

// Past the white space from s[i]: ASCII inline, Unicode out of line.
inline size_t skipSpace(std::string_view s, size_t i) {
  for (;;) {
    while (i < s.size() && startOf(s[i]) == Start::Space) ++i;
    if (i >= s.size() || startOf(s[i]) != Start::Utf8) return i;
    const size_t n = unicodeSpaceLength(s, i);
    if (n == 0) return i;
    i += n;
  }
}

// Past a run of line breaks and blank lines: one token for the whole run,
// so blank lines between rows are no rows.
[[gnu::noinline]] size_t skipLineBreaks(std::string_view s, size_t i) {
  for (;;) {
    if (const size_t lineBreak = lineBreakAt(s, i)) {
      i += lineBreak;
    } else if (const size_t space = spaceLength(s, i)) {
      i += space;
    } else {
      return i;
    }
  }
}

// The symbol of a byte that is not one of the ASCII ones in the table: a
// UTF-8 sequence or an ASCII byte out of place. Returns its length.
[[gnu::noinline]] size_t scanSymbol(std::string_view s, size_t i, Tok& kind) {
  char32_t cp = static_cast<unsigned char>(s[i]);
  const size_t length = cp < 0x80 ? 1 : decodeUtf8(s, i, cp);
  switch (cp) {
    case 0x2212:  // −
      kind = Tok::Minus;
      break;
    case 0xD7:    // ×
    case 0xB7:    // ·
    case 0x22C5:  // ⋅
      kind = Tok::Star;
      break;
    case 0xF7:  // ÷
      kind = Tok::Slash;
      break;
    case 0xB0:  // °
      kind = Tok::Degree;
      break;
    case 0x3C0:   // π
    case 0x221E:  // ∞
      kind = Tok::Name;
      break;
    default:
      kind = Tok::Bad;
  }
  return length;
}

// Digits, '.', digits, and an exponent only if it has digits ("2e" is 2
// times e, "2e-3" is 0.002); nothing else, so no hex, "inf" or "nan".
// Returns where it ends.
//
// The value is read on the way when it can be read exactly: up to 15
// significant digits and a power of ten up to 22 are both exact doubles, so
// one rounded multiplication or division is the correctly rounded value
// (Clinger's fast path; Clinger, "How to Read Floating Point Numbers
// Accurately", PLDI 1990). That is what people type, read without strtod's
// copy and its big-number code (musl's, in wasm, computes in software quad
// precision); anything else is left to strtod (numberLiteral).
size_t scanNumber(std::string_view s, size_t i, Token& t) {
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const size_t n = s.size();
  const auto digitAt = [&](size_t k) { return k < n && isDigit(s[k]); };
  // The significant digits run from the first nonzero one; past 15 the
  // value is strtod's (and the mantissa, unsigned, may wrap: unused then).
  uint64_t mantissa = 0;
  size_t digits = 0;
  int scale = 0;  // the power of ten the digits are multiplied by
  const auto leadingZeros = [&] {
    const size_t from = i;
    if (digits == 0)
      while (i < n && s[i] == '0') ++i;
    return i - from;
  };
  const auto significant = [&] {
    const size_t from = i;
    for (; digitAt(i); ++i) mantissa = mantissa * 10 + static_cast<uint64_t>(s[i] - '0');
    digits += i - from;
    return i - from;
  };
  leadingZeros();
  significant();
  if (i < n && s[i] == '.') {
    ++i;
    scale -= static_cast<int>(leadingZeros());
    scale -= static_cast<int>(significant());
  }
  bool huge = false;  // an exponent past 1000: strtod's
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    const bool sign = i + 1 < n && (s[i + 1] == '+' || s[i + 1] == '-');
    if (digitAt(i + (sign ? 2 : 1))) {
      const bool negative = s[i + 1] == '-';
      int exponent = 0;
      for (i += sign ? 2 : 1; digitAt(i); ++i) {
        if (exponent > 1000)
          huge = true;
        else
          exponent = exponent * 10 + (s[i] - '0');
      }
      scale += negative ? -exponent : exponent;
    }
  }
  t.kind = Tok::Number;
  if (huge) return i;
  if (digits == 0) {
    t.exact = true;
    t.value = 0;
  } else if (digits <= 15 && scale >= -22 && scale <= 22) {
    const double m = static_cast<double>(mantissa);
    t.exact = true;
    t.value = scale < 0 ? m / kPowers[-scale] : m * kPowers[scale];
  }
  return i;
}

void Lexer::next(Token& t) {
  const std::string_view s = text_;
  const size_t start = offset_;
  size_t i = skipSpace(s, start);
  t.spaceBefore = afterSpace_ || i != start;
  t.offset = i;
  t.spaceAfter = false;
  t.exact = false;
  afterSpace_ = false;
  if (i >= s.size()) {
    t.kind = Tok::End;
    t.text = {};
    offset_ = i;
    return;
  }
  const char c = s[i];
  switch (startOf(c)) {
    case Start::Symbol:
      t.kind = kBytes.symbol[static_cast<unsigned char>(c)];
      ++i;
      break;
    case Start::Digit:
      i = scanNumber(s, i, t);
      break;
    case Start::Letter:
      for (++i; i < s.size() && (startOf(s[i]) == Start::Letter || startOf(s[i]) == Start::Digit);) ++i;
      t.kind = Tok::Name;
      break;
    case Start::LineBreak:
      i = skipLineBreaks(s, i);
      t.kind = Tok::Newline;
      afterSpace_ = true;
      break;
    case Start::Dot:
      if (i + 1 < s.size() && isDigit(s[i + 1])) {
        i = scanNumber(s, i, t);
      } else {
        t.kind = Tok::Dot;
        ++i;
      }
      break;
    default:
      i += scanSymbol(s, i, t.kind);
  }
  t.text = s.substr(t.offset, i - t.offset);
  if (t.kind == Tok::Plus || t.kind == Tok::Minus) t.spaceAfter = spaceLength(s, i) > 0 || lineBreakAt(s, i) > 0;
  offset_ = i;
}

struct LineColumn {
  size_t line = 1;
  size_t column = 1;
};

// Line and column (from 1; columns in code points) of a token's offset, with
// line breaks read as the lexer reads them.
LineColumn locate(std::string_view text, size_t offset) {
  LineColumn p;
  for (size_t i = 0; i < offset && i < text.size();) {
    if (const size_t lineBreak = lineBreakAt(text, i)) {
      i += lineBreak;
      ++p.line;
      p.column = 1;
    } else {
      char32_t cp;
      i += decodeUtf8(text, i, cp);
      ++p.column;
    }
  }
  return p;
}

// Positions name the line only when more than one line has content, so a
// trailing newline does not turn "column 3" into "line 1, column 3".
bool hasSeveralLines(std::string_view text) {
  Lexer scan(text);
  size_t lines = 0;
  bool lineHasContent = false;
  for (Token t = scan.next(); t.kind != Tok::End; t = scan.next()) {
    if (t.kind == Tok::Newline) {
      lineHasContent = false;
    } else if (!lineHasContent) {
      lineHasContent = true;
      if (++lines > 1) return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------- names

const std::string_view kPiSign = "\xCF\x80";            // π
const std::string_view kInfinitySign = "\xE2\x88\x9E";  // ∞

bool isUnitName(std::string_view name) { return equalsIgnoreCase(name, "deg") || equalsIgnoreCase(name, "rad"); }

// Asked after every operand, so the common "no" is decided inline.
[[gnu::always_inline]] inline bool isUnit(const Token& t) {
  return t.kind == Tok::Degree || (t.kind == Tok::Name && t.text.size() == 3 && isUnitName(t.text));
}

bool isDegrees(const Token& t) { return t.kind == Tok::Degree || equalsIgnoreCase(t.text, "deg"); }

// Names that mean a value JavaScript would print as NaN or Infinity.
bool isNonFiniteName(std::string_view name) {
  return equalsIgnoreCase(name, "nan") || equalsIgnoreCase(name, "inf") || equalsIgnoreCase(name, "infinity") ||
         name == kInfinitySign;
}

enum class Fn { Sqrt, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Abs };

struct Function {
  std::string_view name;
  Fn fn;
  size_t arity;
};

constexpr Function kFunctions[] = {
    {"sqrt", Fn::Sqrt, 1}, {"sin", Fn::Sin, 1},   {"cos", Fn::Cos, 1},     {"tan", Fn::Tan, 1}, {"asin", Fn::Asin, 1},
    {"acos", Fn::Acos, 1}, {"atan", Fn::Atan, 1}, {"atan2", Fn::Atan2, 2}, {"abs", Fn::Abs, 1},
};

const Function* findFunction(std::string_view name) {
  for (const Function& f : kFunctions)
    if (equalsIgnoreCase(name, f.name)) return &f;
  return nullptr;
}

// ---------------------------------------------------------------- numbers

// A number the lexer could not read exactly (Lexer::scanNumber): strtod,
// from a copy on the stack when short; wasm's C locale has '.' as its
// decimal point. Out of line, so that the copy stays out of the recursive
// rules' frames.
[[gnu::noinline]] double strtodOf(std::string_view lexeme) {
  char buffer[64];
  if (lexeme.size() < sizeof buffer) {
    std::memcpy(buffer, lexeme.data(), lexeme.size());
    buffer[lexeme.size()] = '\0';
    return std::strtod(buffer, nullptr);
  }
  return std::strtod(std::string(lexeme).c_str(), nullptr);
}

// ---------------------------------------------------------------- degrees

// pi/180 as a double-double (hi + lo to about 106 bits).
constexpr dd::DD kRadiansPerDegree = {0x1.1df46a2529d39p-6, 0x1.5c1d8becdd291p-62};

struct SinCos {
  double sin, cos;
};

// sin and cos of an angle in degrees, as a calculator in degree mode gives
// them: the angle is reduced exactly (fmod, then by a multiple of 90°, exact
// by Sterbenz's lemma as |x - 90q| <= 45 <= |90q|/2 for q != 0) to
// x in [-45°, 45°]. There 0°, ±30° and ±45° are the correctly rounded
// 0, 1, ±1/2, sqrt(3)/2 and sqrt(1/2) (the sine of the double nearest π/6
// is 0.49999999999999994), so multiples of 30° and 45° give what the
// lecture's tables say, tan 45° is exactly 1 and cos 90° exactly 0. Other
// angles: x·π/180 in double-double, applied to first order
// (sin(h + l) = sin h + l cos h), within about an ulp.
SinCos sinCosOctant(double x) {
  const double size = std::fabs(x);
  if (size == 30) return {std::copysign(0.5, x), std::sqrt(3.0) / 2};
  if (size == 45) return {std::copysign(std::sqrt(0.5), x), std::sqrt(0.5)};
  const dd::DD t = dd::mul(kRadiansPerDegree, x);
  const double s = std::sin(t.hi), c = std::cos(t.hi);
  return {s + c * t.lo, c - s * t.lo};
}

SinCos sinCosDegrees(double degrees) {
  const double r = std::fmod(degrees, 360.0);
  const double q = std::round(r / 90);
  const double x = r - 90 * q;
  const SinCos octant = sinCosOctant(x);
  // + 0.0 turns the -0 of sin(-0) or -sin(0) into 0.
  const double s = octant.sin + 0.0, c = octant.cos;
  switch ((static_cast<int>(q) % 4 + 4) % 4) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s + 0.0};
    case 2:
      return {-s + 0.0, -c + 0.0};
    default:
      return {-c + 0.0, s};
  }
}

// Divide first: 90 / 180 is exactly 0.5, so 90° is exactly the double pi/2
// (and 45°, 180° are exact too).
double degreesToRadians(double degrees) { return degrees / 180 * kPi; }

// ---------------------------------------------------------------- values

// A value is a plain number or an angle (contract v1.2). An angle is kept in
// the unit it came in: degrees stay degrees until they meet radians, so that
// (45+45)deg is exactly pi/2 and cos(90deg) exactly 0.
enum class Kind : unsigned char { Plain, Deg, Rad };

struct Value {
  double v = 0;
  Kind kind = Kind::Plain;
  // Made an angle by a suffix on the number or group just before it (kept
  // through a sign and a juxtaposed coefficient: -2deg, 2pi rad). Only such
  // an angle may be a divisor of a plain number: pi/2 rad is (pi/2) rad.
  bool suffix = false;

  bool isAngle() const { return kind != Kind::Plain; }
  double radians() const { return kind == Kind::Deg ? degreesToRadians(v) : v; }
};

// ---------------------------------------------------------------- failures

// What went wrong, recorded as data while parsing; the sentence is written
// only when the Result is returned (so a reading that fails and is followed
// by one that succeeds costs no string).
enum class Problem : unsigned char {
  Empty,
  Unexpected,     // expected, found
  Unclosed,       // expected, other = the opener, found
  ClosesNothing,  // found
  NumberTooLarge,
  ResultTooLarge,
  NonFiniteName,
  DivisionByZero,
  ZeroToNegativePower,
  NegativeToFractionalPower,
  TooDeep,
  UnknownName,  // found
  Arity,        // function, count
  SqrtOfNegative,
  OutsideUnitRange,  // function, value
  UnitFirst,         // found
  SecondUnit,        // found
  UnitOnAngle,       // found
  AngleExponent,
  AnglePower,
  AngleProduct,
  DivideByAngle,
  AngleArgument,  // function
  EntryCount,     // count, row (0 in a vector), other: 1 if too many
  RowCount,       // count, other: 1 if too many
  SemicolonInVector,
};

enum class Expected : unsigned char {
  End,
  OperatorOrEnd,
  Operand,
  OpenParenAfterFunction,
  Separator,
  OpenBracket,
  CloseParen,
  CloseBracket,
};

enum class Reading : unsigned char { Number, Vector, Matrix };

struct Failure {
  Problem problem = Problem::Empty;
  Expected expected = Expected::End;
  size_t offset = 0;  // where; also how far the reading got
  size_t other = 0;
  Token found;
  const Function* function = nullptr;
  double value = 0;
  size_t count = 0, row = 0;
};

Message message(const Failure& f, std::string_view text, Reading reading);

// ---------------------------------------------------------------- parser

// Recursive descent over one text. Failure is by value: each rule returns
// false after a fail...() has recorded what went wrong, and callers pass it
// up.
//
//   expression := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := ('+' | '-') unary | juxtaposed
//   juxtaposed := power power?    the second only after a number (raised to
//                                 a power or not) directly against a name
//                                 or '(', and not inside an exponent
//   power      := postfix ('^' unary)?
//   postfix    := primary unit?
//   primary    := number | constant | function '(' expression (',' ...)* ')'
//               | '(' expression ')'
class Parser {
 public:
  // newlinesEndRows: a line break outside parentheses and row brackets ends a
  // matrix row; otherwise line breaks are white space. plainIsAngle: the
  // result, or each entry, is an angle, and a plain one is in `unit`
  // (parseAngle).
  Parser(std::string_view text, bool newlinesEndRows, AngleUnit unit, bool plainIsAngle = false)
      : lexer_(text), unit_(unit), newlinesEndRows_(newlinesEndRows), plainIsAngle_(plainIsAngle) {
    advance();
  }

  bool number(double& out);
  // enclosed: the row is in brackets (or parentheses) of its own.
  bool vector(Vec3& out, bool enclosed);
  // enclosed: the rows are inside one outer pair of brackets.
  bool matrix(Mat3& out, bool enclosed);

  const Failure& failure() const { return failure_; }

 private:
  // Inline: the rules ask for the next token far more often than they
  // move on.
  const Token& peek() {
    if (tok_.kind == Tok::Newline) skipSoftNewlines();
    return tok_;
  }
  void skipSoftNewlines();
  void advance() { lexer_.next(tok_); }
  bool empty();
  void skipNewlines();
  void openGroup();
  bool close(Tok kind, size_t opener, bool group);
  bool expectEnd(Expected expected = Expected::End);
  bool wrapper(size_t& open);

  bool expression(Value& out, bool rowEntry);
  bool term(Value& out);
  bool unary(Value& out, bool juxtapose);
  bool juxtaposed(Value& out, bool juxtapose);
  bool power(Value& out);
  bool postfix(Value& out);
  // What may follow an operand, each asked inline and read out of line: a
  // factor written against a coefficient, '^' and its exponent, a unit.
  bool factorAfter(Value& out, bool coefficient) {
    if (!coefficient || out.isAngle()) return true;
    const Token& next = peek();
    return next.spaceBefore || !(next.kind == Tok::LParen || (next.kind == Tok::Name && !isUnit(next))) ||
           readFactor(out);
  }
  bool exponentAfter(Value& out) { return peek().kind != Tok::Caret || readExponent(out); }
  bool unitAfter(Value& out) { return !isUnit(peek()) || readUnit(out); }
  bool readFactor(Value& out);
  bool readExponent(Value& out);
  bool readUnit(Value& out);
  bool primary(Value& out);
  bool numberLiteral(Value& out);
  bool name(Value& out);
  bool call(const Function& f, Value& out);
  bool evaluate(const Function& f, const Value* args, size_t at, Value& out);
  bool trigonometry(Fn fn, const Value& angle, size_t at, Value& out);

  Value asAngle(const Value& x) const;
  bool add(Value& sum, const Value& rhs, bool plus, size_t at);
  bool multiply(Value& product, const Value& rhs, size_t at);
  bool divide(Value& quotient, const Value& rhs, size_t at);
  bool raise(Value& base, const Value& exponent, size_t op, size_t exponentAt);
  double result(const Value& x) const;
  bool finite(double v, size_t at) { return std::isfinite(v) || fail(Problem::ResultTooLarge, at); }

  bool row(Vec3& out, size_t& count, size_t& extra);
  bool rows(Mat3& out, size_t& count, size_t& extra);

  // Out of line and string-free, so that the recursive rules' frames stay
  // small: 200 levels then fit in a 64 KiB wasm stack.
  [[gnu::noinline]] bool fail(Problem problem, size_t offset);
  [[gnu::noinline]] bool failFound(Problem problem, const Token& t, Expected expected = Expected::End);
  // value: the argument a domain error names; count: how many arguments
  // an arity error found.
  [[gnu::noinline]] bool failFunction(Problem problem, const Function& f, size_t at, double value = 0,
                                      size_t count = 0);
  bool failEntries(size_t count, size_t rowNumber, size_t end, size_t extra);
  bool failRows(size_t count, size_t end, size_t extra);

  Lexer lexer_;
  Token tok_;
  AngleUnit unit_;
  bool newlinesEndRows_;
  bool plainIsAngle_;
  int depth_ = 0;       // recursion, bounded by kMaxDepth
  int groupDepth_ = 0;  // open parentheses and row brackets
  Failure failure_;
};

// Line breaks are white space except where they end matrix rows.
void Parser::skipSoftNewlines() {
  while (tok_.kind == Tok::Newline && !(newlinesEndRows_ && groupDepth_ == 0)) advance();
}

// Only white space and line breaks (called before anything is read).
bool Parser::empty() {
  Lexer ahead = lexer_;
  Token t = tok_;
  while (t.kind == Tok::Newline) t = ahead.next();
  return t.kind == Tok::End;
}

void Parser::skipNewlines() {
  while (peek().kind == Tok::Newline) advance();
}

// The depth changes before the next token is read, so that a line break just
// inside or after the group is judged with the right depth.
void Parser::openGroup() {
  ++groupDepth_;
  advance();
}

// opener: where the bracket or parenthesis that this closes was opened.
bool Parser::close(Tok kind, size_t opener, bool group) {
  if (peek().kind != kind) {
    failFound(Problem::Unclosed, tok_, kind == Tok::RParen ? Expected::CloseParen : Expected::CloseBracket);
    failure_.other = opener;
    return false;
  }
  if (group) --groupDepth_;
  advance();
  return true;
}

bool Parser::expectEnd(Expected expected) {
  skipNewlines();
  const Token& t = peek();
  if (t.kind == Tok::End) return true;
  if (t.kind == Tok::RParen || t.kind == Tok::RBracket) return failFound(Problem::ClosesNothing, t);
  return failFound(Problem::Unexpected, t, expected);
}

// numpy and sympy output pasted as it is: np.array(...), numpy.array(...),
// array(...), asarray(...), matrix(...), Matrix(...).
bool Parser::wrapper(size_t& open) {
  if (peek().kind != Tok::Name) return false;
  Lexer ahead = lexer_;
  const auto nextToken = [&ahead]() {
    Token t = ahead.next();
    while (t.kind == Tok::Newline) t = ahead.next();
    return t;
  };
  Token name = tok_;
  if (equalsIgnoreCase(name.text, "np") || equalsIgnoreCase(name.text, "numpy")) {
    if (nextToken().kind != Tok::Dot) return false;
    name = nextToken();
  }
  const bool known =
      name.kind == Tok::Name && (equalsIgnoreCase(name.text, "array") || equalsIgnoreCase(name.text, "asarray") ||
                                 equalsIgnoreCase(name.text, "matrix"));
  if (!known) return false;
  const Token paren = nextToken();
  if (paren.kind != Tok::LParen) return false;
  open = paren.offset;
  lexer_ = ahead;
  advance();
  return true;
}

bool Parser::fail(Problem problem, size_t offset) {
  failure_ = Failure{};
  failure_.problem = problem;
  failure_.offset = offset;
  return false;
}

bool Parser::failFound(Problem problem, const Token& t, Expected expected) {
  fail(problem, t.offset);
  failure_.found = t;
  failure_.expected = expected;
  return false;
}

bool Parser::failFunction(Problem problem, const Function& f, size_t at, double value, size_t count) {
  fail(problem, at);
  failure_.function = &f;
  failure_.value = value;
  failure_.count = count;
  return false;
}

// count > 3: extra is where entry 4 starts; otherwise end is where the row
// ended.
bool Parser::failEntries(size_t count, size_t rowNumber, size_t end, size_t extra) {
  fail(Problem::EntryCount, count > 3 ? extra : end);
  failure_.count = count;
  failure_.row = rowNumber;
  return false;
}

bool Parser::failRows(size_t count, size_t end, size_t extra) {
  fail(Problem::RowCount, count > 3 ? extra : end);
  failure_.count = count;
  return false;
}

// ---------------------------------------------------------------- scalars

double Parser::result(const Value& x) const {
  if (x.isAngle()) return x.radians();
  return plainIsAngle_ && unit_ == AngleUnit::Deg ? degreesToRadians(x.v) : x.v;
}

bool Parser::number(double& out) {
  if (empty()) return fail(Problem::Empty, 0);
  Value v;
  if (!expression(v, false)) return false;
  out = result(v);
  return expectEnd(Expected::OperatorOrEnd);
}

// A plain number where an angle is needed is an angle in the unit.
Value Parser::asAngle(const Value& x) const {
  if (x.isAngle()) return x;
  return {x.v, unit_ == AngleUnit::Deg ? Kind::Deg : Kind::Rad, false};
}

bool Parser::add(Value& sum, const Value& rhs, bool plus, size_t at) {
  if (sum.isAngle() || rhs.isAngle()) {
    const Value a = asAngle(sum), b = asAngle(rhs);
    const bool degrees = a.kind == Kind::Deg && b.kind == Kind::Deg;
    const double x = degrees ? a.v : a.radians(), y = degrees ? b.v : b.radians();
    sum = {plus ? x + y : x - y, degrees ? Kind::Deg : Kind::Rad, false};
  } else {
    sum = {plus ? sum.v + rhs.v : sum.v - rhs.v, Kind::Plain, false};
  }
  return finite(sum.v, at);
}

bool Parser::expression(Value& out, bool rowEntry) {
  if (!term(out)) return false;
  for (;;) {
    const Token& op = peek();
    if (op.kind != Tok::Plus && op.kind != Tok::Minus) return true;
    // In a row "0 -1 0" is three entries: a sign after white space and
    // directly against its operand starts the next entry.
    if (rowEntry && op.spaceBefore && !op.spaceAfter) return true;
    const bool plus = op.kind == Tok::Plus;
    const size_t at = op.offset;
    advance();
    Value rhs;
    if (!term(rhs) || !add(out, rhs, plus, at)) return false;
  }
}

bool Parser::multiply(Value& product, const Value& rhs, size_t at) {
  if (product.isAngle() && rhs.isAngle()) return fail(Problem::AngleProduct, at);
  const Kind kind = product.isAngle() ? product.kind : rhs.kind;
  product = {product.v * rhs.v, kind, false};
  return finite(product.v, at);
}

bool Parser::divide(Value& quotient, const Value& rhs, size_t at) {
  if (rhs.v == 0) return fail(Problem::DivisionByZero, at);
  const Value& a = quotient;
  if (!rhs.isAngle()) {
    quotient = {a.v / rhs.v, a.kind, false};
  } else if (a.isAngle()) {  // a ratio of angles is the same in every unit
    const bool degrees = a.kind == Kind::Deg && rhs.kind == Kind::Deg;
    quotient = {degrees ? a.v / rhs.v : a.radians() / rhs.radians(), Kind::Plain, false};
  } else if (rhs.suffix) {  // pi/2 rad is (pi/2) rad
    quotient = {a.v / rhs.v, rhs.kind, false};
  } else {
    return fail(Problem::DivideByAngle, at);
  }
  return finite(quotient.v, at);
}

bool Parser::term(Value& out) {
  if (!unary(out, true)) return false;
  for (;;) {
    const Tok kind = peek().kind;
    if (kind != Tok::Star && kind != Tok::Slash) return true;
    const size_t at = tok_.offset;
    advance();
    Value rhs;
    if (!unary(rhs, true)) return false;
    if (!(kind == Tok::Star ? multiply(out, rhs, at) : divide(out, rhs, at))) return false;
  }
}

bool Parser::unary(Value& out, bool juxtapose) {
  const Tok kind = peek().kind;
  if (depth_ >= kMaxDepth) return fail(Problem::TooDeep, tok_.offset);
  struct Level {
    int& depth;
    explicit Level(int& d) : depth(++d) {}
    ~Level() { --depth; }
  } level(depth_);
  // Most operands typed are numbers: juxtaposed(), without the rules
  // between.
  if (kind == Tok::Number)
    return numberLiteral(out) && unitAfter(out) && exponentAfter(out) && factorAfter(out, juxtapose);
  if (kind != Tok::Plus && kind != Tok::Minus) return juxtaposed(out, juxtapose);
  advance();
  if (!unary(out, juxtapose)) return false;
  if (kind == Tok::Minus) out.v = -out.v;
  return true;
}

// A coefficient written against its factor binds tighter than * and /, and
// looser than ^ (see parse.hpp): 1/2pi is 1/(2pi), 3^2(2) is 3²·2.
bool Parser::juxtaposed(Value& out, bool juxtapose) {
  const bool coefficient = juxtapose && peek().kind == Tok::Number;
  return power(out) && factorAfter(out, coefficient);
}

// A name or '(' directly against a coefficient (factorAfter).
bool Parser::readFactor(Value& out) {
  const size_t at = tok_.offset;
  Value rhs;
  if (!power(rhs) || !multiply(out, rhs, at)) return false;
  out.suffix = rhs.suffix;  // 1/2pi rad is (1/(2pi)) rad
  return true;
}

bool Parser::raise(Value& base, const Value& exponent, size_t op, size_t exponentAt) {
  if (exponent.isAngle()) return fail(Problem::AngleExponent, exponentAt);
  const double b = base.v, e = exponent.v;
  if (b == 0 && e < 0) return fail(Problem::ZeroToNegativePower, op);
  if (b < 0 && e != std::floor(e)) return fail(Problem::NegativeToFractionalPower, op);
  base = {std::pow(b, e), Kind::Plain, false};
  return finite(base.v, op);
}

bool Parser::power(Value& out) { return postfix(out) && exponentAfter(out); }

// '^' and its exponent (exponentAfter).
bool Parser::readExponent(Value& out) {
  const size_t op = tok_.offset;
  if (out.isAngle()) return fail(Problem::AnglePower, op);
  advance();
  const size_t exponentAt = peek().offset;
  Value exponent;
  // Right-associative, 2^-1 allowed; no juxtaposition inside an exponent.
  if (!unary(exponent, false)) return false;
  return raise(out, exponent, op, exponentAt);
}

bool Parser::postfix(Value& out) { return primary(out) && unitAfter(out); }

// A unit suffix (unitAfter).
bool Parser::readUnit(Value& out) {
  if (out.isAngle()) return failFound(Problem::UnitOnAngle, tok_);
  out.kind = isDegrees(tok_) ? Kind::Deg : Kind::Rad;
  out.suffix = true;
  advance();
  if (isUnit(peek())) return failFound(Problem::SecondUnit, tok_);
  return true;
}

bool Parser::primary(Value& out) {
  const Token& t = peek();
  if (isUnit(t)) return failFound(Problem::UnitFirst, t);
  switch (t.kind) {
    case Tok::Number:
      return numberLiteral(out);
    case Tok::Name:
      return name(out);
    case Tok::LParen: {
      const size_t open = t.offset;
      openGroup();
      if (!expression(out, false)) return false;
      out.suffix = false;  // 1/(30deg) divides by an angle
      return close(Tok::RParen, open, true);
    }
    default:
      return failFound(Problem::Unexpected, t, Expected::Operand);
  }
}

bool Parser::numberLiteral(Value& out) {
  const size_t at = peek().offset;
  out = {tok_.exact ? tok_.value : strtodOf(tok_.text), Kind::Plain, false};
  advance();
  return std::isfinite(out.v) || fail(Problem::NumberTooLarge, at);
}

bool Parser::name(Value& out) {
  const Token& t = peek();
  if (equalsIgnoreCase(t.text, "pi") || t.text == kPiSign) {
    advance();
    out = {kPi, Kind::Plain, false};
    return true;
  }
  if (equalsIgnoreCase(t.text, "e")) {
    advance();
    out = {kE, Kind::Plain, false};
    return true;
  }
  if (const Function* f = findFunction(t.text)) return call(*f, out);
  if (isNonFiniteName(t.text)) return fail(Problem::NonFiniteName, t.offset);
  return failFound(Problem::UnknownName, t);
}

bool Parser::call(const Function& f, Value& out) {
  const size_t at = peek().offset;
  advance();
  if (peek().kind != Tok::LParen) {
    failFound(Problem::Unexpected, tok_, Expected::OpenParenAfterFunction);
    failure_.function = &f;
    return false;
  }
  const size_t open = tok_.offset;
  openGroup();
  Value args[2];
  size_t count = 0;
  for (;;) {
    Value v;
    if (!expression(v, false)) return false;
    if (count < 2) args[count] = v;
    ++count;
    if (peek().kind != Tok::Comma) break;
    advance();
  }
  if (!close(Tok::RParen, open, true)) return false;
  if (count != f.arity) return failFunction(Problem::Arity, f, at, 0, count);
  return evaluate(f, args, at, out);
}

// sin, cos, tan of an angle, a plain one in the unit (contract v1.2).
bool Parser::trigonometry(Fn fn, const Value& angle, size_t at, Value& out) {
  const Value a = asAngle(angle);
  double v;
  if (a.kind == Kind::Deg) {
    const SinCos sc = sinCosDegrees(a.v);
    v = fn == Fn::Sin ? sc.sin : fn == Fn::Cos ? sc.cos : sc.sin / sc.cos;
  } else {
    v = fn == Fn::Sin ? std::sin(a.v) : fn == Fn::Cos ? std::cos(a.v) : std::tan(a.v);
  }
  out = {v, Kind::Plain, false};
  return finite(v, at);
}

bool Parser::evaluate(const Function& f, const Value* args, size_t at, Value& out) {
  const Value& a = args[0];
  const bool angleArgument = f.fn == Fn::Atan2 ? a.isAngle() || args[1].isAngle() : a.isAngle();
  switch (f.fn) {
    case Fn::Sin:
    case Fn::Cos:
    case Fn::Tan:
      return trigonometry(f.fn, a, at, out);
    case Fn::Abs:
      out = {std::fabs(a.v), a.kind, false};
      return true;
    default:
      break;
  }
  // The rest take plain numbers: an angle's root, sine ratio or tangent
  // would depend on its unit.
  if (angleArgument) return failFunction(Problem::AngleArgument, f, at);
  const double x = a.v;
  switch (f.fn) {
    case Fn::Sqrt:
      if (x < 0) return failFunction(Problem::SqrtOfNegative, f, at, x);
      out = {std::sqrt(x), Kind::Plain, false};
      return true;
    case Fn::Asin:
    case Fn::Acos:
      if (x < -1 || x > 1) return failFunction(Problem::OutsideUnitRange, f, at, x);
      out = {f.fn == Fn::Asin ? std::asin(x) : std::acos(x), Kind::Rad, false};
      return true;
    case Fn::Atan:
      out = {std::atan(x), Kind::Rad, false};
      return true;
    default:  // atan2
      out = {std::atan2(x, args[1].v), Kind::Rad, false};
      return true;
  }
}

// ---------------------------------------------------------------- rows

// Entries up to the next ';', bracket, end of the text or (where they end
// rows) line break. count may exceed 3; extra is where entry 4 starts.
bool Parser::row(Vec3& out, size_t& count, size_t& extra) {
  count = 0;
  for (;;) {
    switch (peek().kind) {
      case Tok::End:
      case Tok::Newline:
      case Tok::Semicolon:
      case Tok::RBracket:
      case Tok::RParen:
        return true;
      case Tok::Comma:
        if (count > 0) advance();
        break;
      default:
        if (count > 0 && !tok_.spaceBefore) return failFound(Problem::Unexpected, tok_, Expected::Separator);
    }
    if (count == 3) extra = peek().offset;
    Value v;
    if (!expression(v, true)) return false;
    if (count < 3) out[static_cast<int>(count)] = result(v);
    ++count;
  }
}

bool Parser::vector(Vec3& out, bool enclosed) {
  if (empty()) return fail(Problem::Empty, 0);
  size_t wrap = 0;
  const bool wrapped = wrapper(wrap);
  const Tok opener = peek().kind;
  const size_t open = tok_.offset;
  if (wrapped || enclosed) {
    if (opener != Tok::LBracket && (wrapped || opener != Tok::LParen))
      return failFound(Problem::Unexpected, tok_, Expected::OpenBracket);
    openGroup();
  }
  size_t count, extra = 0;
  if (!row(out, count, extra)) return false;
  const size_t end = peek().offset;
  if (tok_.kind == Tok::Semicolon) return fail(Problem::SemicolonInVector, end);
  if (wrapped || enclosed) {
    const Tok closer = opener == Tok::LParen ? Tok::RParen : Tok::RBracket;
    if (!close(closer, open, true)) return false;
  }
  if (wrapped && !close(Tok::RParen, wrap, false)) return false;
  if (!expectEnd()) return false;
  if (count != 3) return failEntries(count, 0, end, extra);
  return true;
}

// Rows, each bare or in brackets of its own, separated by ';', line breaks,
// or (after a bracketed row) a comma or only white space. count may exceed 3;
// extra is where row 4 starts.
bool Parser::rows(Mat3& out, size_t& count, size_t& extra) {
  count = 0;
  skipNewlines();
  for (;;) {
    const Tok first = peek().kind;
    if (first == Tok::End || first == Tok::RBracket || first == Tok::RParen) return true;
    const size_t start = tok_.offset;
    const bool bracketed = first == Tok::LBracket;
    if (bracketed) openGroup();
    Vec3 r;
    size_t entries, extraEntry = 0;
    if (!row(r, entries, extraEntry)) return false;
    const size_t end = peek().offset;
    if (bracketed && !close(Tok::RBracket, start, true)) return false;
    if (entries != 3) return failEntries(entries, count + 1, end, extraEntry);
    if (count < 3) {
      for (int j = 0; j < 3; ++j) at(out, static_cast<int>(count), j) = r[j];
    } else if (count == 3) {
      extra = start;
    }
    ++count;
    skipNewlines();
    const Tok separator = peek().kind;
    if (separator == Tok::Semicolon || (bracketed && separator == Tok::Comma)) {
      advance();
      skipNewlines();
    }
  }
}

bool Parser::matrix(Mat3& out, bool enclosed) {
  if (empty()) return fail(Problem::Empty, 0);
  skipNewlines();
  size_t wrap = 0;
  const bool wrapped = wrapper(wrap);
  skipNewlines();
  const size_t open = peek().offset;
  if (wrapped || enclosed) {
    if (tok_.kind != Tok::LBracket) return failFound(Problem::Unexpected, tok_, Expected::OpenBracket);
    // Not a group: inside the outer bracket a line break still ends a row,
    // as in MATLAB's [1 0 0
    //                 0 1 0 ...].
    advance();
  }
  size_t count, extra = 0;
  if (!rows(out, count, extra)) return false;
  const size_t end = peek().offset;
  if ((wrapped || enclosed) && !close(Tok::RBracket, open, false)) return false;
  skipNewlines();
  if (wrapped && !close(Tok::RParen, wrap, false)) return false;
  if (!expectEnd()) return false;
  if (count != 3) return failRows(count, end, extra);
  return true;
}

// ---------------------------------------------------------------- messages

// A failure as a Message (wire/codes/text.cjs): its code and params, the
// sentences being written from them in js/messages/text.cjs. function and
// argument are left empty for the api layer to fill in.

struct Found {
  int kind;
  std::string text;
};

// What is shown of a character that has no place in the grammar: only
// whole, visible characters are shown as they are, so every text param is
// valid UTF-8 and the sentence around it reads the right way round.
Found describeCharacter(std::string_view text) {
  char32_t cp;
  decodeUtf8(text, 0, cp);
  if (cp == kNotUtf8) return {token_found::kByte, hex(static_cast<unsigned char>(text[0]), 2)};
  if (cp < 0x20 || (cp >= 0x7F && cp < 0xA0)) return {token_found::kControl, hex(cp, 4)};
  // Combining marks, direction overrides and the like would garble the text
  // around them.
  const bool invisible =
      (cp >= 0x300 && cp <= 0x36F) || (cp >= 0x2000 && cp <= 0x206F) || (cp >= 0xFE00 && cp <= 0xFE0F) || cp >= 0xE000;
  if (invisible) return {token_found::kInvisible, hex(cp, 4)};
  return {token_found::kText, std::string(text)};
}

// Names and numbers are ASCII: the first 41 characters are what a sentence
// shows (js/messages/format.cjs's `quoted` cuts at 40 and adds "..."). A
// name that would read as NaN or Infinity (nan, inf, information) is not
// shown, so that no message says either.
Found describe(const Token& t) {
  switch (t.kind) {
    case Tok::End:
      return {token_found::kEnd, ""};
    case Tok::Newline:
      return {token_found::kLineEnd, ""};
    case Tok::Name:
    case Tok::Number: {
      const std::string_view shown = t.text.substr(0, 41);
      if (containsIgnoreCase(shown, "nan") || containsIgnoreCase(shown, "inf")) return {token_found::kHiddenName, ""};
      return {token_found::kText, std::string(shown)};
    }
    case Tok::Bad:
      return describeCharacter(t.text);
    default:
      return {token_found::kText, std::string(t.text)};
  }
}

struct Where {
  double line, column;
  bool multiline;
};

int expectedToken(Expected e) {
  switch (e) {
    case Expected::End:
      return token_expected::kEnd;
    case Expected::OperatorOrEnd:
      return token_expected::kOperatorOrEnd;
    case Expected::Operand:
      return token_expected::kOperand;
    case Expected::Separator:
      return token_expected::kSeparator;
    default:
      return token_expected::kOpenBracket;
  }
}

// The failures that name what was found there.
Message foundMessage(const Failure& f, const Where& w, std::string_view text) {
  const Found found = describe(f.found);
  const auto [l, c, m] = w;
  switch (f.problem) {
    case Problem::Unexpected:
      if (f.expected == Expected::OpenParenAfterFunction)
        return msg::parseCallWithoutParen("", "", l, c, m, f.function->name, found.kind, found.text);
      return msg::parseUnexpected("", "", l, c, m, expectedToken(f.expected), found.kind, found.text);
    case Problem::Unclosed: {
      const LineColumn open = locate(text, f.other);
      const int closer = f.expected == Expected::CloseParen ? token_closer::kCloseParen : token_closer::kCloseBracket;
      return msg::parseUnclosed("", "", l, c, m, closer, static_cast<double>(open.line),
                                static_cast<double>(open.column), found.kind, found.text);
    }
    case Problem::ClosesNothing:
      return msg::parseClosesNothing("", "", l, c, m, found.text);
    case Problem::UnitFirst:
      return msg::parseUnitFirst("", "", l, c, m, found.text);
    case Problem::SecondUnit:
      return msg::parseSecondUnit("", "", l, c, m, found.text);
    case Problem::UnitOnAngle:
      return msg::parseUnitOnAngle("", "", l, c, m, found.text);
    default:  // UnknownName
      return msg::parseUnknownName("", "", l, c, m, found.text);
  }
}

// The failures of a function's arguments and of a row's or matrix's counts.
Message countedMessage(const Failure& f, const Where& w) {
  const auto [l, c, m] = w;
  const auto count = static_cast<double>(f.count);
  switch (f.problem) {
    case Problem::Arity:
      return msg::parseArity("", "", l, c, m, f.function->name, static_cast<double>(f.function->arity), count);
    case Problem::SqrtOfNegative:
      return msg::parseSqrtOfNegative("", "", l, c, m, f.value);
    case Problem::OutsideUnitRange:
      return msg::parseOutsideUnitRange("", "", l, c, m, f.function->name, f.value);
    case Problem::AngleArgument:
      return msg::parseAngleArgument("", "", l, c, m, f.function->name);
    case Problem::EntryCount:
      return msg::parseEntryCount("", "", l, c, m, count, static_cast<double>(f.row));
    default:  // RowCount
      return msg::parseRowCount("", "", l, c, m, count);
  }
}

// The failures that the code and the place say all about.
Message placedMessage(const Failure& f, const Where& w) {
  const auto [l, c, m] = w;
  switch (f.problem) {
    case Problem::NumberTooLarge:
      return msg::parseNumberTooLarge("", "", l, c, m);
    case Problem::ResultTooLarge:
      return msg::parseResultTooLarge("", "", l, c, m);
    case Problem::NonFiniteName:
      return msg::parseNotFiniteName("", "", l, c, m);
    case Problem::DivisionByZero:
      return msg::parseDivisionByZero("", "", l, c, m);
    case Problem::ZeroToNegativePower:
      return msg::parseZeroToNegativePower("", "", l, c, m);
    case Problem::NegativeToFractionalPower:
      return msg::parseNegativeToFractionalPower("", "", l, c, m);
    case Problem::TooDeep:
      return msg::parseTooDeep("", "", l, c, m, kMaxDepth);
    case Problem::AngleExponent:
      return msg::parseAngleExponent("", "", l, c, m);
    case Problem::AnglePower:
      return msg::parseAnglePower("", "", l, c, m);
    case Problem::AngleProduct:
      return msg::parseAngleProduct("", "", l, c, m);
    case Problem::DivideByAngle:
      return msg::parseDivideByAngle("", "", l, c, m);
    default:  // SemicolonInVector
      return msg::parseSemicolonInVector("", "", l, c, m);
  }
}

int readingToken(Reading reading) {
  switch (reading) {
    case Reading::Number:
      return token_reading::kNumber;
    case Reading::Vector:
      return token_reading::kVector;
    default:
      return token_reading::kMatrix;
  }
}

Message message(const Failure& f, std::string_view text, Reading reading) {
  if (f.problem == Problem::Empty) return msg::parseEmpty("", "", readingToken(reading));
  const LineColumn p = locate(text, f.offset);
  const Where w{static_cast<double>(p.line), static_cast<double>(p.column), hasSeveralLines(text)};
  switch (f.problem) {
    case Problem::Unexpected:
    case Problem::Unclosed:
    case Problem::ClosesNothing:
    case Problem::UnitFirst:
    case Problem::SecondUnit:
    case Problem::UnitOnAngle:
    case Problem::UnknownName:
      return foundMessage(f, w, text);
    case Problem::Arity:
    case Problem::SqrtOfNegative:
    case Problem::OutsideUnitRange:
    case Problem::AngleArgument:
    case Problem::EntryCount:
    case Problem::RowCount:
      return countedMessage(f, w);
    default:
      return placedMessage(f, w);
  }
}

// ---------------------------------------------------------------- readings

Tok firstToken(std::string_view text) {
  Lexer lexer(text);
  Token t = lexer.next();
  while (t.kind == Tok::Newline) t = lexer.next();
  return t.kind;
}

template <typename T>
Result<T> failed(const Parser& p, std::string_view text, Reading reading) {
  return Result<T>::fail(message(p.failure(), text, reading));
}

// Text that opens with a bracket can be read two ways: "(1 2 3)" is an
// enclosed row, "(1+2) 3 4" a row whose first entry has parentheses;
// "[[1,0,0],...]" and "[1 0 0; ...]" have outer brackets, "[1,0,0]\n[0,1,0]..."
// has none. At most one reading succeeds; when neither does, the one that got
// further has the more useful message.
template <typename T, typename Read>
Result<T> eitherReading(std::string_view text, bool newlinesEndRows, AngleUnit unit, bool plainIsAngle, Reading reading,
                        Read read) {
  Parser a(text, newlinesEndRows, unit, plainIsAngle);
  T value{};
  if (read(a, value, true)) return Result<T>::of(value);
  Parser b(text, newlinesEndRows, unit, plainIsAngle);
  if (read(b, value, false)) return Result<T>::of(value);
  const bool further = b.failure().offset > a.failure().offset;
  return failed<T>(further ? b : a, text, reading);
}

Result<Vec3> readVector(std::string_view text, AngleUnit unit, bool plainIsAngle) {
  const auto read = [](Parser& p, Vec3& v, bool enclosed) { return p.vector(v, enclosed); };
  const Tok first = firstToken(text);
  if (first == Tok::LParen) return eitherReading<Vec3>(text, false, unit, plainIsAngle, Reading::Vector, read);
  Parser parser(text, false, unit, plainIsAngle);
  Vec3 value{};
  if (!parser.vector(value, first == Tok::LBracket)) return failed<Vec3>(parser, text, Reading::Vector);
  return Result<Vec3>::of(value);
}

Result<double> readNumber(std::string_view text, AngleUnit unit, bool plainIsAngle) {
  Parser parser(text, false, unit, plainIsAngle);
  double value = 0;
  if (!parser.number(value)) return failed<double>(parser, text, Reading::Number);
  return Result<double>::of(value);
}

}  // namespace

Result<double> parseNumber(std::string_view text, AngleUnit unit) { return readNumber(text, unit, false); }

Result<double> parseAngle(std::string_view text, AngleUnit unit) { return readNumber(text, unit, true); }

Result<Vec3> parseVector(std::string_view text, AngleUnit unit) { return readVector(text, unit, false); }

Result<Vec3> parseAngleVector(std::string_view text, AngleUnit unit) { return readVector(text, unit, true); }

Result<Mat3> parseMatrix(std::string_view text, AngleUnit unit) {
  const auto read = [](Parser& p, Mat3& m, bool enclosed) { return p.matrix(m, enclosed); };
  if (firstToken(text) == Tok::LBracket) return eitherReading<Mat3>(text, true, unit, false, Reading::Matrix, read);
  Parser parser(text, true, unit);
  Mat3 value{};
  if (!parser.matrix(value, false)) return failed<Mat3>(parser, text, Reading::Matrix);
  return Result<Mat3>::of(value);
}

}  // namespace rotlab
