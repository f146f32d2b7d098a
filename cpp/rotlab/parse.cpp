#include "parse.hpp"

#include "messages.gen.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace rotlab {

namespace {

// Every recursive path of the grammar goes through unary(), which counts
// levels: a pasted "((((..." or "----...1" cannot overflow the wasm stack.
constexpr int kMaxDepth = 200;
constexpr double kE = 2.71828182845904523536;
constexpr char32_t kNotUtf8 = 0xFFFFFFFF;

// ---------------------------------------------------------------- characters

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

// The code point at s[i] and its length in bytes. A byte that does not start a
// valid shortest-form sequence is one character of its own (kNotUtf8), so any
// byte string can be walked and every byte has a column.
size_t decodeUtf8(std::string_view s, size_t i, char32_t& cp) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  cp = kNotUtf8;
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  size_t length = 0;
  char32_t value = 0;
  unsigned char low = 0x80, high = 0xBF;  // range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
    value = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    value = b0 & 0x0F;
    if (b0 == 0xE0) low = 0xA0;   // overlong
    if (b0 == 0xED) high = 0x9F;  // surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    value = b0 & 0x07;
    if (b0 == 0xF0) low = 0x90;   // overlong
    if (b0 == 0xF4) high = 0x8F;  // above U+10FFFF
  } else {
    return 1;
  }
  if (i + length > s.size()) return 1;
  for (size_t k = 1; k < length; ++k) {
    const unsigned char b = byte(i + k);
    if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return 1;
    value = (value << 6) | (b & 0x3F);
  }
  cp = value;
  return length;
}

// Pasted text brings no-break and thin spaces and a byte order mark.
bool isSpace(char32_t c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == 0xA0 ||
         (c >= 0x2000 && c <= 0x200B) || c == 0x202F || c == 0x205F ||
         c == 0x3000 || c == 0xFEFF;
}

// CRLF, LF or a lone CR: the length of the line break at s[i], or 0.
size_t lineBreakAt(std::string_view s, size_t i) {
  if (i >= s.size()) return 0;
  if (s[i] == '\r') return i + 1 < s.size() && s[i + 1] == '\n' ? 2 : 1;
  return s[i] == '\n' ? 1 : 0;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) {
      return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool containsIgnoreCase(std::string_view text, std::string_view word) {
  for (size_t i = 0; i + word.size() <= text.size(); ++i)
    if (equalsIgnoreCase(text.substr(i, word.size()), word)) return true;
  return false;
}

std::string hex(unsigned value, int digits) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%0*X", digits, value);
  return buffer;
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
  bool spaceAfter = false;   // white space or a line break just after it
};

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}
  Token next();

 private:
  char byteAt(size_t ahead) const {
    const size_t i = offset_ + ahead;
    return i < text_.size() ? text_[i] : '\0';
  }
  size_t spaceLength() const;
  void scanNumber();
  Tok scanSymbol();

  std::string_view text_;
  size_t offset_ = 0;
  bool afterSpace_ = false;
};

size_t Lexer::spaceLength() const {
  if (offset_ >= text_.size()) return 0;
  char32_t cp;
  const size_t length = decodeUtf8(text_, offset_, cp);
  return isSpace(cp) ? length : 0;
}

Token Lexer::next() {
  Token t;
  t.spaceBefore = afterSpace_;
  afterSpace_ = false;
  while (const size_t n = spaceLength()) {
    offset_ += n;
    t.spaceBefore = true;
  }
  t.offset = offset_;
  if (offset_ >= text_.size()) return t;
  if (lineBreakAt(text_, offset_) > 0) {
    // One token for the whole run, so blank lines between rows are no rows.
    for (;;) {
      if (const size_t lineBreak = lineBreakAt(text_, offset_)) {
        offset_ += lineBreak;
      } else if (const size_t space = spaceLength()) {
        offset_ += space;
      } else {
        break;
      }
    }
    t.kind = Tok::Newline;
    afterSpace_ = true;
  } else if (isDigit(byteAt(0)) || (byteAt(0) == '.' && isDigit(byteAt(1)))) {
    scanNumber();
    t.kind = Tok::Number;
  } else if (isLetter(byteAt(0))) {
    while (isLetter(byteAt(0)) || isDigit(byteAt(0))) ++offset_;
    t.kind = Tok::Name;
  } else {
    t.kind = scanSymbol();
  }
  t.text = text_.substr(t.offset, offset_ - t.offset);
  t.spaceAfter = spaceLength() > 0 || lineBreakAt(text_, offset_) > 0;
  return t;
}

void Lexer::scanNumber() {
  while (isDigit(byteAt(0))) ++offset_;
  if (byteAt(0) == '.') ++offset_;
  while (isDigit(byteAt(0))) ++offset_;
  // Only an exponent with digits is one: "2e" is 2 times e, "2e-3" is 0.002.
  const char e = byteAt(0);
  if (e != 'e' && e != 'E') return;
  const bool sign = byteAt(1) == '+' || byteAt(1) == '-';
  if (!isDigit(byteAt(sign ? 2 : 1))) return;
  offset_ += sign ? 2 : 1;
  while (isDigit(byteAt(0))) ++offset_;
}

Tok Lexer::scanSymbol() {
  char32_t cp;
  offset_ += decodeUtf8(text_, offset_, cp);
  switch (cp) {
    case '+':
      return Tok::Plus;
    case '-':
    case 0x2212:  // −
      return Tok::Minus;
    case '*':
    case 0xD7:    // ×
    case 0xB7:    // ·
    case 0x22C5:  // ⋅
      return Tok::Star;
    case '/':
    case 0xF7:  // ÷
      return Tok::Slash;
    case '^':
      return Tok::Caret;
    case '(':
      return Tok::LParen;
    case ')':
      return Tok::RParen;
    case '[':
      return Tok::LBracket;
    case ']':
      return Tok::RBracket;
    case ',':
      return Tok::Comma;
    case ';':
      return Tok::Semicolon;
    case '.':
      return Tok::Dot;
    case 0xB0:  // °
      return Tok::Degree;
    case 0x3C0:   // π
    case 0x221E:  // ∞
      return Tok::Name;
    default:
      return Tok::Bad;
  }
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

// ---------------------------------------------------------------- names

const std::string_view kPiSign = "\xCF\x80";            // π
const std::string_view kInfinitySign = "\xE2\x88\x9E";  // ∞

bool isUnit(const Token& t) {
  return t.kind == Tok::Degree ||
         (t.kind == Tok::Name &&
          (equalsIgnoreCase(t.text, "deg") || equalsIgnoreCase(t.text, "rad")));
}

bool isDegrees(const Token& t) {
  return t.kind == Tok::Degree || equalsIgnoreCase(t.text, "deg");
}

// Names that mean a value JavaScript would print as NaN or Infinity.
bool isNonFiniteName(std::string_view name) {
  return equalsIgnoreCase(name, "nan") || equalsIgnoreCase(name, "inf") ||
         equalsIgnoreCase(name, "infinity") || name == kInfinitySign;
}

enum class Fn { Sqrt, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Abs };

struct Function {
  const char* name;
  Fn fn;
  size_t arity;
};

constexpr Function kFunctions[] = {
    {"sqrt", Fn::Sqrt, 1}, {"sin", Fn::Sin, 1},     {"cos", Fn::Cos, 1},
    {"tan", Fn::Tan, 1},   {"asin", Fn::Asin, 1},   {"acos", Fn::Acos, 1},
    {"atan", Fn::Atan, 1}, {"atan2", Fn::Atan2, 2}, {"abs", Fn::Abs, 1},
};

const Function* findFunction(std::string_view name) {
  for (const Function& f : kFunctions)
    if (equalsIgnoreCase(name, f.name)) return &f;
  return nullptr;
}

// ---------------------------------------------------------------- messages

// Text from the input is quoted only when it is short and cannot read as NaN
// or Infinity; "" means "do not quote it".
std::string quoteText(std::string_view text) {
  constexpr size_t kLongest = 24;  // names and numbers are ASCII
  std::string shown(text.substr(0, kLongest));
  if (text.size() > kLongest) shown += "...";
  if (containsIgnoreCase(shown, "nan") || containsIgnoreCase(shown, "inf"))
    return "";
  return "'" + shown + "'";
}

// Only whole, visible characters are quoted, so a message is always valid
// UTF-8 and reads the right way round.
std::string describeCharacter(std::string_view text) {
  char32_t cp;
  decodeUtf8(text, 0, cp);
  if (cp == kNotUtf8)
    return "a byte that is not UTF-8 text (0x" +
           hex(static_cast<unsigned char>(text[0]), 2) + ")";
  if (cp < 0x20 || (cp >= 0x7F && cp < 0xA0))
    return "a control character (U+" + hex(cp, 4) + ")";
  // Combining marks, direction overrides and the like would garble the text
  // around them.
  const bool invisible = (cp >= 0x300 && cp <= 0x36F) ||
                         (cp >= 0x2000 && cp <= 0x206F) ||
                         (cp >= 0xFE00 && cp <= 0xFE0F) || cp >= 0xE000;
  if (invisible) return "the character U+" + hex(cp, 4);
  return "'" + std::string(text) + "'";
}

std::string formatValue(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

// Out of line, so that the copy stays out of the recursive rules' frames.
// The lexeme is digits, '.', e and a sign only, so strtod reads no hex, "inf"
// or "nan"; wasm's C locale has '.' as its decimal point.
[[gnu::noinline]] double toDouble(std::string_view lexeme) {
  return std::strtod(std::string(lexeme).c_str(), nullptr);
}

// ---------------------------------------------------------------- parser

// Recursive descent over one text. Failure is by value: each rule returns
// false after a fail...() has recorded the message, and callers pass it up.
//
//   expression := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := ('+' | '-') unary | power
//   power      := postfix ('^' unary)?
//   postfix    := primary unit?
//   primary    := number (power if directly against a name or '(')?
//               | constant | function '(' expression (',' expression)* ')'
//               | '(' expression ')'
class Parser {
 public:
  // newlinesEndRows: a line break outside parentheses and row brackets ends a
  // matrix row; otherwise line breaks are white space.
  Parser(std::string_view text, bool newlinesEndRows);

  bool number(double& out);
  // enclosed: the row is in brackets (or parentheses) of its own.
  bool vector(Vec3& out, bool enclosed);
  // enclosed: the rows are inside one outer pair of brackets.
  bool matrix(Mat3& out, bool enclosed);

  bool sawUnit() const { return sawUnit_; }
  // parseAngle in degrees: a sum that mixes terms with a unit and terms
  // without one reads the plain terms in degrees ("45 + 45deg" is 90
  // degrees), as a person means it.
  void plainTermsInDegrees() { plainDegrees_ = true; }
  const std::string& error() const { return error_; }
  size_t errorOffset() const { return errorOffset_; }

 private:
  const Token& peek();
  void advance() { tok_ = lexer_.next(); }
  void skipNewlines();
  void openGroup();
  bool close(Tok kind, size_t opener, bool group);
  bool expectEnd(const char* expected = "the end of the text");
  bool wrapper(size_t& open);

  bool expression(double& out, bool rowEntry);
  bool term(double& out);
  bool unary(double& out);
  bool power(double& out);
  bool raise(double& base, double exponent, size_t op);
  bool postfix(double& out);
  bool primary(double& out);
  bool numberLiteral(double& out);
  bool name(double& out);
  bool call(const Function& f, double& out);
  bool evaluate(const Function& f, const double* args, size_t at, double& out);
  bool finite(double v, size_t at) {
    return std::isfinite(v) ||
           failAt(at, "the result", " is too large (not a finite number)");
  }

  bool row(Vec3& out, size_t& count, size_t& extra);
  bool rows(Mat3& out, size_t& count, size_t& extra);

  // Messages are built out of line, so that the recursive rules keep no
  // strings in their frames: 200 levels then fit in a 64 KiB wasm stack
  // (optimised build; measured with emscripten 3.1.6).
  std::string where(size_t offset) const;
  std::string describe(const Token& t) const;
  bool fail(size_t offset, std::string message);
  [[gnu::noinline]] bool failAt(size_t offset, const char* before,
                                const char* after);
  [[gnu::noinline]] bool failFound(const Token& t, const char* expected,
                                   const char* more = "");
  [[gnu::noinline]] bool failToken(const Token& t, const char* before,
                                   const char* after);
  [[gnu::noinline]] bool failClose(const Token& t, Tok kind, size_t opener);
  [[gnu::noinline]] bool failName(const Token& t);
  [[gnu::noinline]] bool failArity(const Function& f, size_t at, size_t count);
  [[gnu::noinline]] bool failDomain(const Function& f, size_t at, double value);
  bool failEntries(size_t count, size_t rowNumber, size_t end, size_t extra);
  bool failRows(size_t count, size_t end, size_t extra);

  std::string_view text_;
  Lexer lexer_;
  Token tok_;
  bool newlinesEndRows_;
  bool multiline_ = false;
  bool empty_ = true;
  bool sawUnit_ = false;
  bool plainDegrees_ = false;
  int unitsSeen_ = 0;
  int depth_ = 0;       // recursion, bounded by kMaxDepth
  int groupDepth_ = 0;  // open parentheses and row brackets
  std::string error_;
  size_t errorOffset_ = 0;
};

Parser::Parser(std::string_view text, bool newlinesEndRows)
    : text_(text), lexer_(text), newlinesEndRows_(newlinesEndRows) {
  // Positions name the line only when more than one line has content, so a
  // trailing newline does not turn "column 3" into "line 1, column 3".
  Lexer scan(text);
  size_t lines = 0;
  bool lineHasContent = false;
  for (Token t = scan.next(); t.kind != Tok::End; t = scan.next()) {
    if (t.kind == Tok::Newline) {
      lineHasContent = false;
    } else if (!lineHasContent) {
      lineHasContent = true;
      ++lines;
    }
  }
  empty_ = lines == 0;
  multiline_ = lines > 1;
  advance();
}

const Token& Parser::peek() {
  while (tok_.kind == Tok::Newline && !(newlinesEndRows_ && groupDepth_ == 0))
    advance();
  return tok_;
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
  if (peek().kind != kind) return failClose(tok_, kind, opener);
  if (group) --groupDepth_;
  advance();
  return true;
}

bool Parser::expectEnd(const char* expected) {
  skipNewlines();
  const Token& t = peek();
  if (t.kind == Tok::End) return true;
  if (t.kind == Tok::RParen || t.kind == Tok::RBracket)
    return failToken(t, "found ", ", which closes nothing that was opened");
  return failFound(t, expected);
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
  if (equalsIgnoreCase(name.text, "np") ||
      equalsIgnoreCase(name.text, "numpy")) {
    if (nextToken().kind != Tok::Dot) return false;
    name = nextToken();
  }
  const bool known =
      name.kind == Tok::Name && (equalsIgnoreCase(name.text, "array") ||
                                 equalsIgnoreCase(name.text, "asarray") ||
                                 equalsIgnoreCase(name.text, "matrix"));
  if (!known) return false;
  const Token paren = nextToken();
  if (paren.kind != Tok::LParen) return false;
  open = paren.offset;
  lexer_ = ahead;
  advance();
  return true;
}

// ---------------------------------------------------------------- messages

std::string Parser::where(size_t offset) const {
  const LineColumn p = locate(text_, offset);
  if (multiline_)
    return "at line " + std::to_string(p.line) + ", column " +
           std::to_string(p.column);
  return "at column " + std::to_string(p.column);
}

std::string Parser::describe(const Token& t) const {
  switch (t.kind) {
    case Tok::End:
      return "the end of the text";
    case Tok::Newline:
      return "the end of line " + std::to_string(locate(text_, t.offset).line);
    case Tok::Name:
    case Tok::Number: {
      const std::string quoted = quoteText(t.text);
      return quoted.empty() ? "a name" : quoted;
    }
    case Tok::Bad:
      return describeCharacter(t.text);
    default:
      return "'" + std::string(t.text) + "'";
  }
}

bool Parser::fail(size_t offset, std::string message) {
  error_ = std::move(message);
  errorOffset_ = offset;
  return false;
}

bool Parser::failAt(size_t offset, const char* before, const char* after) {
  return fail(offset, before + (" " + where(offset)) + after);
}

bool Parser::failFound(const Token& t, const char* expected, const char* more) {
  return fail(t.offset, std::string("expected ") + expected + more + " " +
                            where(t.offset) + ", found " + describe(t));
}

bool Parser::failToken(const Token& t, const char* before, const char* after) {
  return fail(t.offset, before + describe(t) + " " + where(t.offset) + after);
}

bool Parser::failClose(const Token& t, Tok kind, size_t opener) {
  const bool paren = kind == Tok::RParen;
  return fail(t.offset, std::string("expected ") + (paren ? "')' " : "']' ") +
                            where(t.offset) + " to close the " +
                            (paren ? "'(' " : "'[' ") + where(opener) +
                            ", found " + describe(t));
}

bool Parser::failName(const Token& t) {
  if (isNonFiniteName(t.text))
    return failAt(t.offset, "not a finite number",
                  ": only finite values can be used");
  const std::string quoted = quoteText(t.text);
  return fail(t.offset,
              "unknown name " + (quoted.empty() ? "" : quoted + " ") +
                  where(t.offset) +
                  "; the known names are pi, e, deg, rad, sqrt, sin, cos, "
                  "tan, asin, acos, atan, atan2 and abs");
}

bool Parser::failArity(const Function& f, size_t at, size_t count) {
  return fail(at, f.name + (" " + where(at)) + " takes " +
                      (f.arity == 1 ? "1 value" : "2 values (y, x)") +
                      ", found " + std::to_string(count));
}

bool Parser::failDomain(const Function& f, size_t at, double value) {
  const std::string found = " (found " + formatValue(value) + ")";
  if (f.fn == Fn::Sqrt)
    return fail(at, "sqrt of a negative number " + where(at) + found);
  return fail(at, f.name + std::string(" needs a value between -1 and 1 ") +
                      where(at) + found);
}

// count > 3: extra is where entry 4 starts; otherwise end is where the row
// ended.
bool Parser::failEntries(size_t count, size_t rowNumber, size_t end,
                         size_t extra) {
  std::string m = "expected 3 entries";
  if (rowNumber > 0) m += " in row " + std::to_string(rowNumber);
  m += ", found " + std::to_string(count) + " (";
  if (count > 3) {
    m += "entry 4 starts " + where(extra);
    if (rowNumber > 0) m += "; separate rows with ';' or a new line";
  } else {
    m += std::string(rowNumber > 0 ? "the row" : "the vector") + " ends " +
         where(end);
  }
  return fail(count > 3 ? extra : end, m + ")");
}

bool Parser::failRows(size_t count, size_t end, size_t extra) {
  const std::string detail = count > 3 ? "row 4 starts " + where(extra)
                                       : "the matrix ends " + where(end);
  return fail(
      count > 3 ? extra : end,
      "expected 3 rows, found " + std::to_string(count) + " (" + detail + ")");
}

// ---------------------------------------------------------------- scalars

bool Parser::number(double& out) {
  if (empty_) return fail(0, "expected a number, but the text is empty");
  if (!expression(out, false)) return false;
  return expectEnd("an operator or the end of the text");
}

bool Parser::expression(double& out, bool rowEntry) {
  // Terms with a unit and plain terms are summed apart, so that a mixed sum
  // can read its plain terms in degrees (plainTermsInDegrees).
  double withUnit = 0, plain = 0;
  bool mixed[2] = {false, false};  // some term with a unit / some plain term
  auto add = [&](double v, int unitsBefore, bool plus) {
    const bool hasUnit = unitsSeen_ > unitsBefore;
    double& sum = hasUnit ? withUnit : plain;
    sum = plus ? sum + v : sum - v;
    mixed[hasUnit ? 0 : 1] = true;
  };
  int before = unitsSeen_;
  if (!term(out)) return false;
  add(out, before, true);
  for (;;) {
    const Token& op = peek();
    if (op.kind != Tok::Plus && op.kind != Tok::Minus) break;
    // In a row "0 -1 0" is three entries: a sign after white space and
    // directly against its operand starts the next entry.
    if (rowEntry && op.spaceBefore && !op.spaceAfter) break;
    const bool plus = op.kind == Tok::Plus;
    const size_t at = op.offset;
    advance();
    double rhs;
    before = unitsSeen_;
    if (!term(rhs)) return false;
    add(rhs, before, plus);
    if (!finite(withUnit + plain, at)) return false;
  }
  if (plainDegrees_ && mixed[0] && mixed[1]) plain = plain / 180 * kPi;
  out = mixed[0] && mixed[1] ? withUnit + plain : (mixed[0] ? withUnit : plain);
  return true;
}

bool Parser::term(double& out) {
  if (!unary(out)) return false;
  for (;;) {
    const Tok kind = peek().kind;
    if (kind != Tok::Star && kind != Tok::Slash) return true;
    const size_t at = tok_.offset;
    advance();
    double rhs;
    if (!unary(rhs)) return false;
    if (kind == Tok::Star) {
      out *= rhs;
    } else if (rhs == 0) {
      return failAt(at, "division by zero", "");
    } else {
      out /= rhs;
    }
    if (!finite(out, at)) return false;
  }
}

bool Parser::unary(double& out) {
  const Tok kind = peek().kind;
  static_assert(kMaxDepth == 200, "the message names the limit");
  if (depth_ >= kMaxDepth)
    return failAt(tok_.offset, "too many nested parentheses, signs or powers",
                  " (at most 200)");
  struct Level {
    int& depth;
    explicit Level(int& d) : depth(++d) {}
    ~Level() { --depth; }
  } level(depth_);
  if (kind != Tok::Plus && kind != Tok::Minus) return power(out);
  advance();
  if (!unary(out)) return false;
  if (kind == Tok::Minus) out = -out;
  return true;
}

bool Parser::power(double& out) {
  if (!postfix(out)) return false;
  if (peek().kind != Tok::Caret) return true;
  const size_t at = tok_.offset;
  advance();
  double exponent;
  if (!unary(exponent)) return false;  // right-associative; 2^-1 allowed
  return raise(out, exponent, at);
}

bool Parser::raise(double& base, double exponent, size_t op) {
  if (base == 0 && exponent < 0)
    return failAt(op, "0 raised to a negative power", " is a division by zero");
  if (base < 0 && exponent != std::floor(exponent))
    return failAt(op, "a negative number raised to a fractional power",
                  " has no real value");
  base = std::pow(base, exponent);
  return finite(base, op);
}

bool Parser::postfix(double& out) {
  if (!primary(out)) return false;
  if (!isUnit(peek())) return true;
  const bool degrees = isDegrees(tok_);
  advance();
  sawUnit_ = true;
  ++unitsSeen_;
  // Divide first: 90 / 180 is exactly 0.5, so 90deg is exactly the double
  // pi/2 (and 45deg, 180deg are exact too).
  if (degrees) out = out / 180 * kPi;
  if (isUnit(peek()))
    return failToken(tok_, "found a second unit ",
                     ": one unit may follow a value");
  return true;
}

bool Parser::primary(double& out) {
  const Token& t = peek();
  if (isUnit(t))
    return failToken(t, "the unit ", " must follow a number or a ')'");
  switch (t.kind) {
    case Tok::Number:
      return numberLiteral(out);
    case Tok::Name:
      return name(out);
    case Tok::LParen: {
      const size_t open = t.offset;
      openGroup();
      if (!expression(out, false)) return false;
      return close(Tok::RParen, open, true);
    }
    default:
      return failFound(t, "a number, a name or '('");
  }
}

bool Parser::numberLiteral(double& out) {
  const size_t at = peek().offset;
  out = toDouble(tok_.text);
  advance();
  if (!std::isfinite(out))
    return failAt(at, "the number", " is too large (not a finite number)");
  // A coefficient written against its factor binds like one number, as on
  // paper: 2pi^2 is 2(pi^2) and 1/2pi is 1/(2pi).
  const Token& next = peek();
  const bool coefficient =
      !next.spaceBefore &&
      (next.kind == Tok::LParen || (next.kind == Tok::Name && !isUnit(next)));
  if (!coefficient) return true;
  double factor;
  if (!power(factor)) return false;
  out *= factor;
  return finite(out, at);
}

bool Parser::name(double& out) {
  const Token& t = peek();
  if (equalsIgnoreCase(t.text, "pi") || t.text == kPiSign) {
    advance();
    out = kPi;
    return true;
  }
  if (equalsIgnoreCase(t.text, "e")) {
    advance();
    out = kE;
    return true;
  }
  if (const Function* f = findFunction(t.text)) return call(*f, out);
  return failName(t);
}

bool Parser::call(const Function& f, double& out) {
  const size_t at = peek().offset;
  advance();
  if (peek().kind != Tok::LParen) return failFound(tok_, "'(' after ", f.name);
  const size_t open = tok_.offset;
  openGroup();
  double args[2] = {0, 0};
  size_t count = 0;
  for (;;) {
    double v;
    if (!expression(v, false)) return false;
    if (count < 2) args[count] = v;
    ++count;
    if (peek().kind != Tok::Comma) break;
    advance();
  }
  if (!close(Tok::RParen, open, true)) return false;
  if (count != f.arity) return failArity(f, at, count);
  return evaluate(f, args, at, out);
}

bool Parser::evaluate(const Function& f, const double* args, size_t at,
                      double& out) {
  const double a = args[0];
  switch (f.fn) {
    case Fn::Sqrt:
      if (a < 0) return failDomain(f, at, a);
      out = std::sqrt(a);
      break;
    case Fn::Asin:
    case Fn::Acos:
      if (a < -1 || a > 1) return failDomain(f, at, a);
      out = f.fn == Fn::Asin ? std::asin(a) : std::acos(a);
      break;
    case Fn::Sin:
      out = std::sin(a);
      break;
    case Fn::Cos:
      out = std::cos(a);
      break;
    case Fn::Tan:
      out = std::tan(a);
      break;
    case Fn::Atan:
      out = std::atan(a);
      break;
    case Fn::Atan2:
      out = std::atan2(a, args[1]);
      break;
    case Fn::Abs:
      out = std::fabs(a);
      break;
  }
  return finite(out, at);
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
        if (count > 0 && !tok_.spaceBefore)
          return failFound(tok_, "an operator, ',' or a space");
    }
    if (count == 3) extra = peek().offset;
    double v;
    if (!expression(v, true)) return false;
    if (count < 3) out[static_cast<int>(count)] = v;
    ++count;
  }
}

bool Parser::vector(Vec3& out, bool enclosed) {
  if (empty_)
    return fail(0,
                "expected a vector of 3 numbers such as 1, 0, 0, but the text "
                "is empty");
  size_t wrap = 0;
  const bool wrapped = wrapper(wrap);
  const Tok opener = peek().kind;
  const size_t open = tok_.offset;
  if (wrapped || enclosed) {
    if (opener != Tok::LBracket && (wrapped || opener != Tok::LParen))
      return failFound(tok_, "'['");
    openGroup();
  }
  size_t count, extra = 0;
  if (!row(out, count, extra)) return false;
  const size_t end = peek().offset;
  if (tok_.kind == Tok::Semicolon)
    return failAt(end, "found ';'",
                  ", but a vector is one row: separate its 3 entries with "
                  "commas or spaces");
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
    if (first == Tok::End || first == Tok::RBracket || first == Tok::RParen)
      return true;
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
  if (empty_)
    return fail(0,
                "expected a matrix of 3 rows of 3 numbers such as "
                "1 0 0; 0 1 0; 0 0 1, but the text is empty");
  skipNewlines();
  size_t wrap = 0;
  const bool wrapped = wrapper(wrap);
  skipNewlines();
  const size_t open = peek().offset;
  if (wrapped || enclosed) {
    if (tok_.kind != Tok::LBracket) return failFound(tok_, "'['");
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

// ---------------------------------------------------------------- readings

Tok firstToken(std::string_view text) {
  Lexer lexer(text);
  Token t = lexer.next();
  while (t.kind == Tok::Newline) t = lexer.next();
  return t.kind;
}

// Text that opens with a bracket can be read two ways: "(1 2 3)" is an
// enclosed row, "(1+2) 3 4" a row whose first entry has parentheses;
// "[[1,0,0],...]" and "[1 0 0; ...]" have outer brackets, "[1,0,0]\n[0,1,0]..."
// has none. At most one reading succeeds; when neither does, the one that got
// further has the more useful message.
template <typename T, typename Read>
Result<T> eitherReading(std::string_view text, bool newlinesEndRows,
                        Read read) {
  Parser a(text, newlinesEndRows);
  T value{};
  if (read(a, value, true)) return Result<T>::of(value);
  Parser b(text, newlinesEndRows);
  if (read(b, value, false)) return Result<T>::of(value);
  return Result<T>::fail(msg::parseFailed("", "", b.errorOffset() > a.errorOffset() ? b.error()
                                                           : a.error()));
}

}  // namespace

Result<double> parseNumber(std::string_view text) {
  Parser parser(text, false);
  double value = 0;
  if (!parser.number(value)) return Result<double>::fail(msg::parseFailed("", "", parser.error()));
  return Result<double>::of(value);
}

Result<double> parseAngle(std::string_view text, AngleUnit unit) {
  Parser parser(text, false);
  if (unit == AngleUnit::Deg) parser.plainTermsInDegrees();
  double value = 0;
  if (!parser.number(value)) return Result<double>::fail(msg::parseFailed("", "", parser.error()));
  if (unit == AngleUnit::Deg && !parser.sawUnit()) value = value / 180 * kPi;
  return Result<double>::of(value);
}

Result<Vec3> parseVector(std::string_view text) {
  const auto read = [](Parser& p, Vec3& v, bool enclosed) {
    return p.vector(v, enclosed);
  };
  const Tok first = firstToken(text);
  if (first == Tok::LParen) return eitherReading<Vec3>(text, false, read);
  Parser parser(text, false);
  Vec3 value{};
  if (!parser.vector(value, first == Tok::LBracket))
    return Result<Vec3>::fail(msg::parseFailed("", "", parser.error()));
  return Result<Vec3>::of(value);
}

Result<Mat3> parseMatrix(std::string_view text) {
  const auto read = [](Parser& p, Mat3& m, bool enclosed) {
    return p.matrix(m, enclosed);
  };
  if (firstToken(text) == Tok::LBracket)
    return eitherReading<Mat3>(text, true, read);
  Parser parser(text, true);
  Mat3 value{};
  if (!parser.matrix(value, false)) return Result<Mat3>::fail(msg::parseFailed("", "", parser.error()));
  return Result<Mat3>::of(value);
}

}  // namespace rotlab
