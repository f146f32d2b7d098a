// libFuzzer target for parseRotation (rotlab/rotation_text.hpp): any bytes,
// in either unit and quaternion order, give a Result, never a crash, hang or
// unbounded recursion. An accepted rotation is valid input for analyze
// (finite; quaternion and axis non-zero; a sequence that is one) and
// analyze takes it; a failure is a ROTATION_ code, or the parser's PARSE_
// code about a number in the text (never PARSE_EMPTY), with a line and a
// column from 1 that lie in the whole text (and, for PARSE_UNCLOSED, an
// opening bracket there too, before where reading stopped), and texts that
// are valid UTF-8 and never say NaN or Infinity.
//
//   bash scripts/build.sh fuzz   (or: cmake --build build/fuzz --target rotation_text_fuzzer)
//   build/fuzz/rotation_text_fuzzer build/fuzz/rotation_corpus tests/native/rotation_text_corpus \
//     -max_len=4096 -timeout=5
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "../../tests/native/utf8.hpp"
#include "rotlab/analysis.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/rotation_text.hpp"

namespace {

using rotlab::Result;
using rotlab::RotationText;
using Kind = rotlab::RotationInput::Kind;

void check(bool condition) {
  if (!condition) std::abort();
}

bool finite(const rotlab::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool mentionsNonFinite(const std::string& text) {
  std::string lower;
  for (char c : text) lower += (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c;
  return lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
}

void checkValue(const RotationText& r) {
  switch (r.kind) {
    case Kind::Matrix:
      for (int j = 0; j < 3; ++j) check(finite(r.matrix[j]));
      break;
    case Kind::Quat:
      check(std::isfinite(r.quat.w) && finite(rotlab::Vec3(r.quat.x, r.quat.y, r.quat.z)));
      check(r.quat.w != 0 || r.quat.x != 0 || r.quat.y != 0 || r.quat.z != 0);
      break;
    case Kind::Euler:
      check(finite(r.vec));
      check(rotlab::parseEulerSeq(r.seq.name()).has_value());
      break;
    case Kind::AxisAngle:
      check(finite(r.vec) && std::isfinite(r.angle));
      check(r.vec.x != 0 || r.vec.y != 0 || r.vec.z != 0);
      break;
    case Kind::Rotvec:
      check(finite(r.vec));
      break;
  }
  const rotlab::Analysis a = rotlab::analyze(r, *rotlab::parseEulerSeq("XYZ"));
  check(std::isfinite(a.quat.w) && std::isfinite(a.quat.x) && std::isfinite(a.quat.y) && std::isfinite(a.quat.z));
}

// Is (line, column) inside text, or just after the end of a line of it?
// Columns count code points, so at most one per byte.
bool inText(std::string_view text, double line, double column) {
  size_t lines = 1, length = 0;  // of the line `line`, in bytes
  for (size_t i = 0; i < text.size(); ++i) {
    const bool crlf = text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n';
    if (text[i] == '\n' || text[i] == '\r') {
      if (crlf) ++i;
      ++lines;
    } else if (static_cast<double>(lines) == line) {
      ++length;
    }
  }
  return line >= 1 && line <= static_cast<double>(lines) && column >= 1 && column <= static_cast<double>(length) + 1;
}

void checkError(std::string_view text, const rotlab::Message& m) {
  const std::string_view code = rotlab::codeName(m.code);
  const bool parser = code.rfind("PARSE_", 0) == 0;
  check(code.rfind("ROTATION_", 0) == 0 || (parser && code != "PARSE_EMPTY"));
  check(m.count() >= 2 && m.number(0) >= 1 && m.number(1) >= 1);
  if (parser) {
    check(m.count() >= 3 && (m.number(2) == 0 || m.number(2) == 1));
    check(inText(text, m.number(0), m.number(1)));
    if (m.code == rotlab::Code::PARSE_UNCLOSED) {
      check(m.count() >= 6 && inText(text, m.number(4), m.number(5)));
      check(m.number(4) < m.number(0) || (m.number(4) == m.number(0) && m.number(5) < m.number(1)));
    }
  }
  for (const std::string& t : m.texts()) {
    check(isValidUtf8(t));
    check(!mentionsNonFinite(t));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (rotlab::AngleUnit unit : {rotlab::AngleUnit::Deg, rotlab::AngleUnit::Rad}) {
    const auto order = unit == rotlab::AngleUnit::Deg ? rotlab::QuatOrder::Wxyz : rotlab::QuatOrder::Xyzw;
    const Result<RotationText> r = rotlab::parseRotation(text, unit, order);
    if (r.ok())
      checkValue(r.value);
    else
      checkError(text, r.error);
  }
  return 0;
}
