// libFuzzer target for text input: any bytes must give a Result, never a
// crash, hang or unbounded recursion; an accepted value is finite and a
// message is valid UTF-8 that never says NaN or Infinity.
//
//   clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -Icpp \
//     cpp/rotlab/parse.cpp cpp/fuzz/parse_fuzzer.cpp -o parse_fuzzer
//   ./parse_fuzzer tests/native/parse_corpus -max_len=4096
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "rotlab/parse.hpp"
#include "../../tests/native/utf8.hpp"

namespace {

using rotlab::Result;


bool mentionsNonFinite(const std::string& message) {
  std::string lower;
  for (char c : message) lower += (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c;
  return lower.find("nan") != std::string::npos ||
         lower.find("inf") != std::string::npos;
}

void check(bool condition) {
  if (!condition) std::abort();
}

template <typename T>
void checkMessage(const Result<T>& r) {
  if (r.ok()) return;
  for (const std::string& text : r.error.texts()) {
    check(isValidUtf8(text));
    check(!mentionsNonFinite(text));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  const Result<double> n = rotlab::parseNumber(text);
  checkMessage(n);
  if (n.ok()) check(std::isfinite(n.value));

  for (rotlab::AngleUnit unit :
       {rotlab::AngleUnit::Deg, rotlab::AngleUnit::Rad}) {
    const Result<double> a = rotlab::parseAngle(text, unit);
    checkMessage(a);
    check(a.ok() == n.ok());  // the same grammar, only the unit differs
    if (a.ok()) check(std::isfinite(a.value));
  }

  const Result<rotlab::Vec3> v = rotlab::parseVector(text);
  checkMessage(v);
  if (v.ok())
    for (int i = 0; i < 3; ++i) check(std::isfinite(v.value[i]));

  const Result<rotlab::Mat3> m = rotlab::parseMatrix(text);
  checkMessage(m);
  if (m.ok())
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        check(std::isfinite(rotlab::at(m.value, i, j)));
  return 0;
}
