// libFuzzer target for every text entry point (parse.hpp), built with ASan and
// UBSan by `bash scripts/build.sh fuzz` and run by scripts/fuzz.sh. The
// promises it checks are in parse_invariants.hpp; a broken one prints which
// and aborts, and libFuzzer saves the input (keep it in
// tests/native/parse_regressions/, where the native tests replay it).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "parse_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const char* problem = rotlab::fuzz::violatedInvariant(text)) {
    std::fprintf(stderr, "parse invariant broken: %s\n", problem);
    std::abort();
  }
  return 0;
}
