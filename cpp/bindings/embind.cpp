// rl.batch over embind (js/batch.cjs); its errors travel as the single
// functions' do (bindings/wire.hpp: wire::fail), so js/wire.cjs reads them.
#include <emscripten/bind.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "api/batch.hpp"
#include "bindings/wire.hpp"

namespace js {

namespace api = rotlab::api;

// rl.batch: pointers into wasm memory and item counts; js/batch.cjs copies
// plain arrays in and out, zero-copy buffers are used where they lie.
const double* in(uintptr_t p) { return reinterpret_cast<const double*>(p); }
double* out(uintptr_t p) { return reinterpret_cast<double*>(p); }
int status(const rotlab::Message& error) { return error ? wire::fail(error) : 0; }
int batchQuatFromEuler(std::string seq, uintptr_t a, uintptr_t q, double n) {
  return status(api::batch::quatFromEuler(seq, in(a), out(q), n));
}
int batchEulerFromQuat(uintptr_t q, std::string seq, uintptr_t a, double n) {
  return status(api::batch::eulerFromQuat(in(q), seq, out(a), n));
}
int batchMatrixFromQuat(uintptr_t q, uintptr_t m, double n) { return status(api::batch::matrixFromQuat(in(q), out(m), n)); }
int batchQuatFromMatrix(uintptr_t m, uintptr_t q, double n) { return status(api::batch::quatFromMatrix(in(m), out(q), n)); }
int batchSlerp(uintptr_t q0, uintptr_t q1, uintptr_t ts, double t, uintptr_t q, double n) {
  return status(api::batch::slerp(in(q0), in(q1), ts ? in(ts) : nullptr, t, out(q), n));
}
int batchRotateVectors(uintptr_t q, uintptr_t v, uintptr_t o, double n) {
  return status(api::batch::rotateVectors(in(q), in(v), out(o), n));
}
// 0 when n doubles do not fit in wasm32's address space (n * 8 would wrap).
uintptr_t allocDoubles(double n) {
  if (!(n >= 0 && n <= static_cast<double>(SIZE_MAX / sizeof(double)))) return 0;
  return reinterpret_cast<uintptr_t>(std::malloc(static_cast<std::size_t>(n) * sizeof(double)));
}
void freeDoubles(uintptr_t p) { std::free(reinterpret_cast<void*>(p)); }

}  // namespace js

EMSCRIPTEN_BINDINGS(rotlab) {
  using emscripten::function;
#define RL_BIND(name) function(#name, &js::name)
  RL_BIND(batchQuatFromEuler);
  RL_BIND(batchEulerFromQuat);
  RL_BIND(batchMatrixFromQuat);
  RL_BIND(batchQuatFromMatrix);
  RL_BIND(batchSlerp);
  RL_BIND(batchRotateVectors);
  RL_BIND(allocDoubles);
  RL_BIND(freeDoubles);
#undef RL_BIND
}
