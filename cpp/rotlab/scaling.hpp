// Power-of-two scaling against overflow and underflow, written once.
//
// Multiplying by 2^-e is exact, so a scaled vector, quaternion or matrix has
// exactly the digits of the original (LAPACK's dnrm2 does the same). A sum of
// squares inside (kSafeLow, kSafeHigh) needs no scaling: no square has
// overflowed, and one lost to underflow is below a rounding error of the sum.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace rotlab::scaling {

constexpr double kSafeLow = 1e-280, kSafeHigh = 1e280;

// A vector or quaternion whose |x|^2 is within this of 1 is unit to working
// precision (as a rounded unit vector is) and is normalised by keeping it as
// it is: dividing by its computed length would only round once more.
constexpr double kUnitAsIs = 0x1p-51;

inline double sumOfSquares(const double* x, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += x[i] * x[i];
  return s;
}

inline bool safe(double sumOfSquares) { return sumOfSquares > kSafeLow && sumOfSquares < kSafeHigh; }

// x 2^e, as std::ldexp: while 2^e is a normal double one multiplication
// (exact, or rounded once into the subnormals, as ldexp rounds), which in
// WebAssembly saves a call into musl's scalbn; ldexp beyond.
inline double timesPowerOfTwo(double x, int e) {
  if (e < -1022 || e > 1023) return std::ldexp(x, e);
  const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
  double p;
  std::memcpy(&p, &bits, sizeof p);
  return x * p;
}

// e such that the largest |x_i| / 2^e is in [1, 2); 0 when all are zero.
// From the exponent field for a normal largest, std::ilogb for a subnormal
// or an infinite one.
inline int exponent(const double* x, int n) {
  double big = 0;
  for (int i = 0; i < n; ++i) big = std::fabs(x[i]) > big ? std::fabs(x[i]) : big;
  std::uint64_t bits;
  std::memcpy(&bits, &big, sizeof bits);
  const int field = static_cast<int>(bits >> 52);
  return big == 0 ? 0 : field != 0 && field != 2047 ? field - 1023 : std::ilogb(big);
}

// x / 2^e in place, exactly.
inline void scale(double* x, int n, int e) {
  for (int i = 0; i < n; ++i) x[i] = timesPowerOfTwo(x[i], -e);
}

}  // namespace rotlab::scaling
