// The closing note's numbers: every accuracy probe (accuracy.hpp), worst
// error per function, on random rotations and next to singularities, printed
// as a table and recorded as test properties. It asserts nothing; the
// concept tests (quaternion_test.cpp, euler_test.cpp, ...) assert the targets.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "accuracy.hpp"

namespace {

using acc::Regime;

std::string cell(double e, double target) {
  char b[48];
  std::snprintf(b, sizeof b, "%9.3g %s", e, e <= target ? "  " : "!!");
  return b;
}

std::string propertyName(const std::string& function, Regime r) {
  return function + (r == Regime::Random ? "_random" : "_near_singular");
}

TEST(AccuracyReport, Table) {
  std::ostringstream out, misses;
  char line[256];
  std::snprintf(line, sizeof line, "%-20s %-28s | %-12s %-12s %7s | %-12s %7s\n", "function", "compared", "random",
                "(absolute)", "cases", "near-sing.", "cases");
  out << "\nWorst error against the quad reference on the rounded input.\n"
      << "random: |error| / max(1, |truth|) (absolute for unit quantities), target " << acc::kUnitTarget
      << "; near-singular: absolute, target " << acc::kSingularTarget << "; !! = target missed.\n\n"
      << line << std::string(112, '-') << "\n";
  for (const acc::Row& row : acc::table()) {
    const acc::Worst& r = acc::measure(row.function, Regime::Random);
    const acc::Worst& s = acc::measure(row.function, Regime::NearSingular);
    std::snprintf(line, sizeof line, "%-20s %-28s | %s %9.3g    %7d | %s %7d\n", row.function, row.compared,
                  cell(r.scaled, acc::kUnitTarget).c_str(), r.error, r.cases,
                  cell(s.error, acc::kSingularTarget).c_str(), s.cases);
    out << line;
    RecordProperty(propertyName(row.function, Regime::Random), acc::fmt(r.scaled));
    RecordProperty(propertyName(row.function, Regime::NearSingular), acc::fmt(s.error));
    if (!(r.scaled <= acc::kUnitTarget))
      misses << "  " << row.function << " random " << r.scaled << ": " << r.whereScaled << "\n";
    if (!(s.error <= acc::kSingularTarget))
      misses << "  " << row.function << " near-singular " << s.error << ": " << s.where << "\n";
  }
  if (!misses.str().empty()) out << "\nWorst inputs where a target is missed:\n" << misses.str();
  out << "\nEuler conversions per sequence (random: scaled, near-singular: absolute).\n\n";
  std::snprintf(line, sizeof line, "%-5s | %-21s | %-21s | %-21s | %-21s\n", "seq", "eulerFromMatrix", "eulerFromQuat",
                "matrixFromEuler", "quatFromEuler");
  out << line << std::string(104, '-') << "\n";
  for (const char* s : ref::kSequences) {
    std::string cells;
    for (const char* f : {"eulerFromMatrix", "eulerFromQuat", "matrixFromEuler", "quatFromEuler"}) {
      const acc::Worst& r = acc::measure(f, s, Regime::Random);
      const acc::Worst& n = acc::measure(f, s, Regime::NearSingular);
      char c[64];
      std::snprintf(c, sizeof c, "| %9.3g %9.3g  ", r.scaled, n.error);
      cells += c;
    }
    std::snprintf(line, sizeof line, "%-6s%s\n", s, cells.c_str());
    out << line;
  }
  std::cout << out.str() << std::endl;
}

}  // namespace
