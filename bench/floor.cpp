// The streaming floor of the bulk benchmark: for each batch operation, one
// pass over the same bytes that operation reads and writes, with as little
// arithmetic as can keep every load alive, in wasm SIMD (v128 loads and
// stores, two items at a time, as the batch kernels move them). Nothing
// faster can read its inputs and write its outputs, so a memory-bound
// kernel is judged by its time over this one (bench/run.cjs, "floor").
//
// Built by bench/setup.sh with emcc -O3 -msimd128 as a standalone module
// (its own memory; bench/run.cjs lays out the buffers in it).
#include <wasm_simd128.h>

#include <cstddef>

namespace {

// Per pair of items: A, B, C registers (16 bytes each) read from a, b, c,
// and O registers written to out. Output k is the sum of the inputs j with
// j % O == k (every load feeds a store), or a copy of input k % (A + B + C)
// where no input maps to it.
template <int A, int B, int C, int O>
void stream(const double* a, const double* b, const double* c, double* out, std::size_t n) {
  constexpr int kIn = A + B + C;
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    v128_t x[kIn];
    for (int k = 0; k < A; ++k) x[k] = wasm_v128_load(a + 2 * (A * (i / 2) + k));
    for (int k = 0; k < B; ++k) x[A + k] = wasm_v128_load(b + 2 * (B * (i / 2) + k));
    for (int k = 0; k < C; ++k) x[A + B + k] = wasm_v128_load(c + 2 * (C * (i / 2) + k));
    for (int k = 0; k < O; ++k) {
      v128_t s = x[k % kIn];
      for (int j = k + O; j < kIn; j += O) s = wasm_f64x2_add(s, x[j]);
      wasm_v128_store(out + 2 * (O * (i / 2) + k), s);
    }
  }
}

}  // namespace

// Registers per pair of items: Euler angles 3, quaternions 4, matrices 9,
// vectors 3, one t per item 1.
extern "C" {
__attribute__((export_name("eulerToQuat"))) void eulerToQuat(const double* e, double* q, std::size_t n) {
  stream<3, 0, 0, 4>(e, nullptr, nullptr, q, n);
}
__attribute__((export_name("quatToMatrix"))) void quatToMatrix(const double* q, double* m, std::size_t n) {
  stream<4, 0, 0, 9>(q, nullptr, nullptr, m, n);
}
__attribute__((export_name("matrixToQuat"))) void matrixToQuat(const double* m, double* q, std::size_t n) {
  stream<9, 0, 0, 4>(m, nullptr, nullptr, q, n);
}
__attribute__((export_name("slerp"))) void slerp(const double* q0, const double* q1, const double* t, double* q,
                                                 std::size_t n) {
  stream<4, 4, 1, 4>(q0, q1, t, q, n);
}
__attribute__((export_name("rotateVectors"))) void rotateVectors(const double* q, const double* v, double* out,
                                                                 std::size_t n) {
  stream<4, 3, 0, 3>(q, v, nullptr, out, n);
}
}
