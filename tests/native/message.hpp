// Messages in tests: a Message (rotlab/message.hpp) is a code and params, not
// a sentence, so tests compare a compact description of it — the code, then
// each text and each number — against what they expect:
//   describe(r.error) == "NOT_FINITE vectorInfo a[1]"
#pragma once

#include <cstdio>
#include <ostream>
#include <string>

#include "rotlab/message.hpp"

namespace expect {

inline std::string describe(const rotlab::Message& m) {
  std::string out(rotlab::codeName(m.code));
  for (const auto& t : m.texts()) out += " " + t;
  for (int i = 0; i < m.count(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.6g", m.number(i));
    out += buf;
  }
  return out;
}

// GoogleTest prints a failing Result's message through this.
inline std::ostream& operator<<(std::ostream& os, const rotlab::Message& m) { return os << describe(m); }

}  // namespace expect

namespace rotlab {
inline std::ostream& operator<<(std::ostream& os, const Message& m) { return os << expect::describe(m); }
}  // namespace rotlab
