// rl.batch's exports (js/batch.cjs): plain C functions like the wire's, so
// that the module needs no embind (its runtime, type names and RTTI were a
// fifth of the module and half of the glue). Pointers into wasm memory and
// item counts travel as arguments; a sequence, as the single functions'
// choices do, through io (js/wire.cjs `choice` at io[0]); errors as the
// single functions' (wire::fail), so js/wire.cjs reads them.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "api/batch.hpp"
#include "bindings/wire.hpp"

namespace {

namespace batch = rotlab::api::batch;

const double* in(std::uintptr_t p) { return reinterpret_cast<const double*>(p); }
double* out(std::uintptr_t p) { return reinterpret_cast<double*>(p); }
int status(const rotlab::Message& error) { return error ? wire::fail(error) : 0; }
std::string_view sequence() { return wire::Reader{}.choice(wire::kSequences); }

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int rl_batchQuatFromEuler(std::uintptr_t a, std::uintptr_t q, double n) {
  return status(batch::quatFromEuler(sequence(), in(a), out(q), n));
}
EMSCRIPTEN_KEEPALIVE int rl_batchEulerFromQuat(std::uintptr_t q, std::uintptr_t a, double n) {
  return status(batch::eulerFromQuat(in(q), sequence(), out(a), n));
}
EMSCRIPTEN_KEEPALIVE int rl_batchMatrixFromQuat(std::uintptr_t q, std::uintptr_t m, double n) {
  return status(batch::matrixFromQuat(in(q), out(m), n));
}
EMSCRIPTEN_KEEPALIVE int rl_batchQuatFromMatrix(std::uintptr_t m, std::uintptr_t q, double n) {
  return status(batch::quatFromMatrix(in(m), out(q), n));
}
EMSCRIPTEN_KEEPALIVE int rl_batchSlerp(std::uintptr_t q0, std::uintptr_t q1, std::uintptr_t ts, double t,
                                       std::uintptr_t q, double n) {
  return status(batch::slerp(in(q0), in(q1), ts ? in(ts) : nullptr, t, out(q), n));
}
EMSCRIPTEN_KEEPALIVE int rl_batchRotateVectors(std::uintptr_t q, std::uintptr_t v, std::uintptr_t o, double n) {
  return status(batch::rotateVectors(in(q), in(v), out(o), n));
}
// 0 when n doubles do not fit in wasm32's address space (n * 8 would wrap).
EMSCRIPTEN_KEEPALIVE std::uintptr_t rl_allocDoubles(double n) {
  if (!(n >= 0 && n <= static_cast<double>(SIZE_MAX / sizeof(double)))) return 0;
  return reinterpret_cast<std::uintptr_t>(std::malloc(static_cast<std::size_t>(n) * sizeof(double)));
}
EMSCRIPTEN_KEEPALIVE void rl_freeDoubles(std::uintptr_t p) { std::free(reinterpret_cast<void*>(p)); }

}  // extern "C"
