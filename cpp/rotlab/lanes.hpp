// Lane types for the hot paths (kernels.hpp), which are written once as
// templates over F:
//   F = double   one item: what every single-item function computes;
//   F = F64x2    two items side by side in one SIMD register, for the batch
//                loops: wasm SIMD (f64x2, when built with -msimd128) or, in
//                the native build, SSE2 (__m128d, every x86-64 has it).
// Each lane of an F64x2 operation is the IEEE double operation of the scalar
// code (wasm has no fused multiply-add, and the core is built with
// -ffp-contract=off), so the two instantiations give bit-identical results.
// Masks are bool for double and M64x2 for F64x2; the kernels combine them
// only with both / either / negate and choose with select, never with if.
#pragma once

#include <cmath>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#define ROTLAB_LANES2 1
#elif defined(__SSE2__)
#include <emmintrin.h>
#define ROTLAB_LANES2 1
#endif

namespace rotlab::lanes {

// ---- one item ----------------------------------------------------------------
inline double select(bool m, double a, double b) { return m ? a : b; }
inline bool both(bool a, bool b) { return a && b; }
inline bool either(bool a, bool b) { return a || b; }
inline bool negate(bool a) { return !a; }
inline bool all(bool m) { return m; }
inline bool any(bool m) { return m; }
inline double sqrt(double x) { return std::sqrt(x); }
inline double abs(double x) { return std::fabs(x); }
// select(m, -x, x) and select(m, x, +0), which lanes do in one or two bit operations.
inline double flipSign(bool m, double x) { return m ? -x : x; }
inline double onlyWhere(bool m, double x) { return m ? x : 0.0; }

#if defined(__wasm_simd128__)
// ---- two items: wasm SIMD ------------------------------------------------------
using Reg = v128_t;
inline Reg splat(double x) { return wasm_f64x2_splat(x); }
inline Reg add(Reg a, Reg b) { return wasm_f64x2_add(a, b); }
inline Reg sub(Reg a, Reg b) { return wasm_f64x2_sub(a, b); }
inline Reg mul(Reg a, Reg b) { return wasm_f64x2_mul(a, b); }
inline Reg div(Reg a, Reg b) { return wasm_f64x2_div(a, b); }
inline Reg neg(Reg a) { return wasm_f64x2_neg(a); }
inline Reg lt(Reg a, Reg b) { return wasm_f64x2_lt(a, b); }
inline Reg le(Reg a, Reg b) { return wasm_f64x2_le(a, b); }
inline Reg eq(Reg a, Reg b) { return wasm_f64x2_eq(a, b); }
inline Reg bitAnd(Reg a, Reg b) { return wasm_v128_and(a, b); }
inline Reg bitOr(Reg a, Reg b) { return wasm_v128_or(a, b); }
inline Reg bitNot(Reg a) { return wasm_v128_not(a); }
inline Reg bitSelect(Reg m, Reg a, Reg b) { return wasm_v128_bitselect(a, b, m); }
inline bool allSet(Reg m) { return wasm_i64x2_all_true(m); }
inline bool anySet(Reg m) { return wasm_v128_any_true(m); }
inline Reg sqrtReg(Reg x) { return wasm_f64x2_sqrt(x); }
inline Reg absReg(Reg x) { return wasm_f64x2_abs(x); }
inline Reg bitXor(Reg a, Reg b) { return wasm_v128_xor(a, b); }
#elif defined(__SSE2__)
// ---- two items: SSE2 (the native build) ------------------------------------------
using Reg = __m128d;
inline Reg splat(double x) { return _mm_set1_pd(x); }
inline Reg add(Reg a, Reg b) { return _mm_add_pd(a, b); }
inline Reg sub(Reg a, Reg b) { return _mm_sub_pd(a, b); }
inline Reg mul(Reg a, Reg b) { return _mm_mul_pd(a, b); }
inline Reg div(Reg a, Reg b) { return _mm_div_pd(a, b); }
inline Reg neg(Reg a) { return _mm_xor_pd(a, _mm_set1_pd(-0.0)); }
inline Reg lt(Reg a, Reg b) { return _mm_cmplt_pd(a, b); }
inline Reg le(Reg a, Reg b) { return _mm_cmple_pd(a, b); }
inline Reg eq(Reg a, Reg b) { return _mm_cmpeq_pd(a, b); }
inline Reg bitAnd(Reg a, Reg b) { return _mm_and_pd(a, b); }
inline Reg bitOr(Reg a, Reg b) { return _mm_or_pd(a, b); }
inline Reg bitNot(Reg a) { return _mm_xor_pd(a, _mm_castsi128_pd(_mm_set1_epi32(-1))); }
inline Reg bitSelect(Reg m, Reg a, Reg b) { return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)); }
inline bool allSet(Reg m) { return _mm_movemask_pd(m) == 3; }
inline bool anySet(Reg m) { return _mm_movemask_pd(m) != 0; }
inline Reg sqrtReg(Reg x) { return _mm_sqrt_pd(x); }
inline Reg absReg(Reg x) { return _mm_andnot_pd(_mm_set1_pd(-0.0), x); }
inline Reg bitXor(Reg a, Reg b) { return _mm_xor_pd(a, b); }
#endif

#ifdef ROTLAB_LANES2
struct M64x2 {
  Reg v;
};
struct F64x2 {
  Reg v;
  F64x2() : v(splat(0)) {}
  // Constants in the kernels (1, 0.5, kPi, ...) become both lanes.
  F64x2(double x) : v(splat(x)) {}  // NOLINT: implicit on purpose
  explicit F64x2(Reg x) : v(x) {}
};
inline F64x2 operator+(F64x2 a, F64x2 b) { return F64x2(add(a.v, b.v)); }
inline F64x2 operator-(F64x2 a, F64x2 b) { return F64x2(sub(a.v, b.v)); }
inline F64x2 operator*(F64x2 a, F64x2 b) { return F64x2(mul(a.v, b.v)); }
inline F64x2 operator/(F64x2 a, F64x2 b) { return F64x2(div(a.v, b.v)); }
inline F64x2 operator-(F64x2 a) { return F64x2(neg(a.v)); }
inline M64x2 operator<(F64x2 a, F64x2 b) { return {lt(a.v, b.v)}; }
inline M64x2 operator<=(F64x2 a, F64x2 b) { return {le(a.v, b.v)}; }
inline M64x2 operator>(F64x2 a, F64x2 b) { return {lt(b.v, a.v)}; }
inline M64x2 operator>=(F64x2 a, F64x2 b) { return {le(b.v, a.v)}; }
inline M64x2 operator==(F64x2 a, F64x2 b) { return {eq(a.v, b.v)}; }
inline F64x2 select(M64x2 m, F64x2 a, F64x2 b) { return F64x2(bitSelect(m.v, a.v, b.v)); }
inline M64x2 both(M64x2 a, M64x2 b) { return {bitAnd(a.v, b.v)}; }
inline M64x2 either(M64x2 a, M64x2 b) { return {bitOr(a.v, b.v)}; }
inline M64x2 negate(M64x2 a) { return {bitNot(a.v)}; }
inline bool all(M64x2 m) { return allSet(m.v); }
inline bool any(M64x2 m) { return anySet(m.v); }
inline F64x2 sqrt(F64x2 x) { return F64x2(sqrtReg(x.v)); }
inline F64x2 abs(F64x2 x) { return F64x2(absReg(x.v)); }
// A mask lane is all ones or all zeros: and-ing it with the sign bit flips
// exactly the chosen lanes' signs (what negation does), and and-ing it with
// x keeps x or makes +0.
inline F64x2 flipSign(M64x2 m, F64x2 x) { return F64x2(bitXor(x.v, bitAnd(m.v, splat(-0.0)))); }
inline F64x2 onlyWhere(M64x2 m, F64x2 x) { return F64x2(bitAnd(m.v, x.v)); }
#endif

// The mask type of F.
template <class F>
using Mask = decltype(F() < F());

}  // namespace rotlab::lanes
