// The batch loops. Ordinary pairs of items go through the kernels
// (rotlab/kernels.hpp) two at a time in SIMD lanes (wasm f64x2 when built
// with -msimd128, SSE2 natively);
// any pair with something unusual in it (a value that is not finite, a
// quaternion far from unit length, an argument outside the kernels' range,
// a non-rotation matrix, ...) goes item by item through the single-item
// functions, which also word the errors. Both paths compute the same
// operations, so every item's result is bit for bit the single-item
// function's (tests/js/batch.test.js checks it). Natively every item takes
// the single-item path.
#include "batch.hpp"

#include "check.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/interpolation.hpp"
#include "rotlab/kernels.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/messages.gen.hpp"
#include "rotlab/quaternion.hpp"

namespace rotlab::api::batch {

namespace {

// x - x is 0 for every finite x and NaN otherwise, so one comparison tests a
// whole item without a branch per number.
template <int N>
bool allFinite(const double* p) {
  double z = 0;
  for (int i = 0; i < N; ++i) z += p[i] - p[i];
  return z == 0;
}

Quat readQuat(const double* p) { return Quat(p[0], p[1], p[2], p[3]); }
// + 0.0 turns -0 into +0, as the single-item functions' results do.
void write(const Quat& q, double* p) {
  p[0] = q.w + 0.0;
  p[1] = q.x + 0.0;
  p[2] = q.y + 0.0;
  p[3] = q.z + 0.0;
}
void write(const Vec3& v, double* p) {
  p[0] = v.x + 0.0;
  p[1] = v.y + 0.0;
  p[2] = v.z + 0.0;
}
void write(const Mat3& m, double* p) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p[3 * i + j] = at(m, i, j) + 0.0;
}

std::string named(const char* fn) { return std::string("batch.") + fn; }

bool usableQuat(const double* p) { return allFinite<4>(p) && (p[0] != 0 || p[1] != 0 || p[2] != 0 || p[3] != 0); }

// Why quaternion item i is not usable (only called when it is not).
Message badQuat(const char* fn, const char* array, const double* p, std::size_t i) {
  if (!allFinite<4>(p)) return msg::batchItemNotFinite(named(fn), array, i);
  return msg::batchItemZeroQuaternion(named(fn), array, i);
}

// Items 0 .. n-1: pairs (i, i + 1) by `pair` where it can (true when done),
// the rest by `one`, which returns the first error. Steps of two pairs
// (Unroll = 2) give the memory-bound loops more independent work per
// iteration; the compute-bound ones were slower so (more registers spilled).
template <int Unroll = 1, class Pair, class One>
Message loop(std::size_t n, Pair pair, One one) {
  auto ones = [&](std::size_t k) -> Message {
    for (std::size_t j = k; j < k + 2; ++j) {
      Message err = one(j);
      if (err) return err;
    }
    return {};
  };
  std::size_t i = 0;
  if (Unroll == 2)
    for (; i + 3 < n; i += 4) {
      if (pair(i) && pair(i + 2)) continue;
      // A pair needs the general path: the two again, in order (a pair
      // already written is written again, with the same numbers).
      for (std::size_t k = i; k < i + 4; k += 2) {
        if (pair(k)) continue;
        Message err = ones(k);
        if (err) return err;
      }
    }
  for (; i + 1 < n; i += 2) {
    if (pair(i)) continue;
    Message err = ones(i);
    if (err) return err;
  }
  for (; i < n; ++i) {
    Message err = one(i);
    if (err) return err;
  }
  return {};
}

#ifdef ROTLAB_LANES2
// ---- two items in lanes: loads and stores of the flat layouts ------------------
using lanes::F64x2;
using lanes::M64x2;
using Q2 = kernel::Q4<F64x2>;
using V2 = kernel::V3<F64x2>;

#ifdef __wasm_simd128__
inline F64x2 lo(F64x2 a, F64x2 b) { return F64x2(wasm_i64x2_shuffle(a.v, b.v, 0, 2)); }  // (a0, b0)
inline F64x2 hi(F64x2 a, F64x2 b) { return F64x2(wasm_i64x2_shuffle(a.v, b.v, 1, 3)); }  // (a1, b1)
inline F64x2 ab(F64x2 a, F64x2 b) { return F64x2(wasm_i64x2_shuffle(a.v, b.v, 0, 3)); }  // (a0, b1)
inline F64x2 ba(F64x2 a, F64x2 b) { return F64x2(wasm_i64x2_shuffle(a.v, b.v, 1, 2)); }  // (a1, b0)
inline F64x2 load(const double* p) { return F64x2(wasm_v128_load(p)); }
inline void store(double* p, F64x2 a) { wasm_v128_store(p, a.v); }
#else
inline F64x2 lo(F64x2 a, F64x2 b) { return F64x2(_mm_unpacklo_pd(a.v, b.v)); }
inline F64x2 hi(F64x2 a, F64x2 b) { return F64x2(_mm_unpackhi_pd(a.v, b.v)); }
inline F64x2 ab(F64x2 a, F64x2 b) { return F64x2(_mm_shuffle_pd(a.v, b.v, 2)); }
inline F64x2 ba(F64x2 a, F64x2 b) { return F64x2(_mm_shuffle_pd(a.v, b.v, 1)); }
inline F64x2 load(const double* p) { return F64x2(_mm_loadu_pd(p)); }
inline void store(double* p, F64x2 a) { _mm_storeu_pd(p, a.v); }
#endif
// x - x is 0 for finite x, NaN otherwise.
inline M64x2 finite(F64x2 x) { return x - x == F64x2(0); }

// 4 numbers an item: (w0 x0) (y0 z0) (w1 x1) (y1 z1) -> lanes (item 0, item 1).
inline Q2 loadQ2(const double* p) {
  const F64x2 a = load(p), b = load(p + 2), c = load(p + 4), d = load(p + 6);
  return {lo(a, c), hi(a, c), lo(b, d), hi(b, d)};
}
// A canonical quaternion (kernel::canonical) has no -0 already.
inline void storeCanonicalQ2(Q2 q, double* p) {
  store(p, lo(q.w, q.x));
  store(p + 2, lo(q.y, q.z));
  store(p + 4, hi(q.w, q.x));
  store(p + 6, hi(q.y, q.z));
}
// + 0 turns -0 into +0, as the single-item results are written.
inline void storeQ2(Q2 q, double* p) {
  const F64x2 z(0);
  storeCanonicalQ2({q.w + z, q.x + z, q.y + z, q.z + z}, p);
}
// 3 numbers an item: (x0 y0) (z0 x1) (y1 z1).
inline V2 loadV2(const double* p) {
  const F64x2 a = load(p), b = load(p + 2), c = load(p + 4);
  return {ab(a, b), ba(a, c), ab(b, c)};
}
inline void storeV2(V2 v, double* p) {
  const F64x2 z(0);
  v = {v.x + z, v.y + z, v.z + z};
  store(p, lo(v.x, v.y));
  store(p + 2, ab(v.z, v.x));
  store(p + 4, hi(v.y, v.z));
}
// 9 numbers an item, row-major: entry k of item 0 is p[k], of item 1 p[9 + k].
inline void loadM2(const double* p, F64x2 m[9]) {
  F64x2 raw[9];
  for (int k = 0; k < 9; ++k) raw[k] = load(p + 2 * k);
  for (int k = 0; k < 9; ++k) m[k] = k % 2 == 0 ? ab(raw[k / 2], raw[(k + 9) / 2]) : ba(raw[k / 2], raw[(k + 9) / 2]);
}
// Of a rotation matrix 1 + d: its diagonal 1 + d_ii is never -0 (a sum is
// -0 only when both terms are), so only the off-diagonal entries get the + 0.
inline void storeRotation2(F64x2 m[9], double* p) {
  for (int k : {1, 2, 3, 5, 6, 7}) m[k] = m[k] + F64x2(0);
  for (int k = 0; k < 4; ++k) store(p + 2 * k, lo(m[2 * k], m[2 * k + 1]));
  store(p + 8, ab(m[8], m[0]));
  for (int k = 0; k < 4; ++k) store(p + 10 + 2 * k, hi(m[2 * k + 1], m[2 * k + 2]));
}

// ---- the pairs: false (nothing written) when either item needs the general path
bool quatFromEulerPair(const int axes[3], const int angleIndex[3], const double* angles, double* quats) {
  const V2 a = loadV2(angles);
  const F64x2 byIndex[3] = {a.x, a.y, a.z};
  const F64x2 ordered[3] = {byIndex[angleIndex[0]], byIndex[angleIndex[1]], byIndex[angleIndex[2]]};
  Q2 q;
  if (!lanes::all(kernel::quatFromEuler(axes, ordered, q))) return false;
  storeCanonicalQ2(q, quats);
  return true;
}

// s = kernel::twoOverSquaredNorm(n) for n = |q|^2, false (s not set) when n
// is outside the normal range (also not finite, or zero). For unit q (within
// 2^-32: every rounded unit quaternion) one test settles both.
bool scaleOf(F64x2 n, F64x2& s) {
  const F64x2 one(1), two(2);
  if (lanes::all(lanes::abs(n - one) <= F64x2(0x1p-32))) {
    s = two * (two - n);
    return true;
  }
  if (!lanes::all(kernel::normalRange(n))) return false;
  s = kernel::twoOverSquaredNorm(n);
  return true;
}

bool matrixFromQuatPair(const double* quats, double* matrices) {
  const Q2 q = loadQ2(quats);
  F64x2 s, m[9];
  if (!scaleOf(kernel::sumSquares(q), s)) return false;
  kernel::matrixFromQuat(q, s, m);
  storeRotation2(m, matrices);
  return true;
}

bool quatFromMatrixPair(const double* matrices, double* quats) {
  F64x2 m[9], g[6];
  loadM2(matrices, m);
  kernel::gram(m, g);
  // Clearly a rotation: the squared distance 1% inside the tolerance's square
  // (no square root, and no rounding can put its root above the tolerance).
  // A pair nearer the boundary goes item by item, through checkMatrix itself.
  const M64x2 isRotation =
      lanes::both(kernel::squaredDistanceFromIdentity(g) <= F64x2(0.99 * kRotationTolerance * kRotationTolerance),
                  kernel::det(m) > F64x2(0));
  if (!lanes::all(isRotation)) return false;
  // The pivot is at least 1 (the four pivots sum to 4), so |q|^2 >= 1/4 and
  // q needs no range check.
  storeCanonicalQ2(kernel::canonical(kernel::unit(kernel::pivotQuat(m))), quats);
  return true;
}

bool slerpPair(const double* q0s, const double* q1s, const double* ts, double t1, double* quats) {
  const Q2 q0 = loadQ2(q0s), q1 = loadQ2(q1s);
  const F64x2 t = ts ? load(ts) : F64x2(t1);
  M64x2 ok = lanes::both(
      lanes::both(kernel::normalRange(kernel::sumSquares(q0)), kernel::normalRange(kernel::sumSquares(q1))), finite(t));
  if (!lanes::all(ok)) return false;
  // chooseArc (interpolation.cpp): both unit, b onto a's hemisphere.
  const Q2 a = kernel::unit(q0), b0 = kernel::unit(q1);
  const M64x2 flip = kernel::dot(a, b0) < F64x2(0);
  const Q2 b = {lanes::flipSign(flip, b0.w), lanes::flipSign(flip, b0.x), lanes::flipSign(flip, b0.y),
                lanes::flipSign(flip, b0.z)};
  const F64x2 d2 = kernel::sumSquares(Q2{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z});
  const F64x2 p2 = kernel::sumSquares(Q2{a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z});
  ok = lanes::both(kernel::normalRange(d2), kernel::normalRange(p2));
  if (!lanes::all(ok)) return false;
  Q2 q;
  if (!lanes::all(kernel::slerpFromNorms(a, b, lanes::sqrt(d2), lanes::sqrt(p2), t, q))) return false;
  storeQ2(q, quats);
  return true;
}

bool rotateVectorPair(const double* quats, const double* vectors, double* out) {
  const Q2 q = loadQ2(quats);
  const V2 v = loadV2(vectors);
  const F64x2 n = kernel::sumSquares(q), one(1), two(2);
  const M64x2 finiteV = finite(v.x + v.y + v.z);
  F64x2 s = two * (two - n);
  // The common case in one test: v finite and q unit (as in scaleOf).
  if (!lanes::all(lanes::both(finiteV, lanes::abs(n - one) <= F64x2(0x1p-32))))
    if (!lanes::all(finiteV) || !scaleOf(n, s)) return false;
  storeV2(kernel::rotate(q, n, s, v), out);
  return true;
}
#else
// Without SIMD lanes (wasm without -msimd128, or not x86-64) there are no
// pairs: every item takes the single-item path.
bool quatFromEulerPair(const int*, const int*, const double*, double*) { return false; }
bool matrixFromQuatPair(const double*, double*) { return false; }
bool quatFromMatrixPair(const double*, double*) { return false; }
bool slerpPair(const double*, const double*, const double*, double, double*) { return false; }
bool rotateVectorPair(const double*, const double*, double*) { return false; }
#endif  // ROTLAB_LANES2

}  // namespace

Message quatFromEuler(std::string_view seq, const double* angles, double* quats, std::size_t n) {
  Check c("batch.quatFromEuler");
  const auto s = c.seq(seq, "seq");
  if (!c.ok()) return c.failure<int>().error;
  // The axes in the order they apply in the object's frame, and which angle
  // goes with each (euler.cpp: intrinsicOrder, intrinsicAngles).
  int axes[3], angleIndex[3];
  for (int k = 0; k < 3; ++k) {
    axes[k] = s->intrinsic ? s->axes[k] : s->axes[2 - k];
    angleIndex[k] = s->intrinsic ? k : 2 - k;
  }
  return loop(
      n, [&](std::size_t i) { return quatFromEulerPair(axes, angleIndex, angles + 3 * i, quats + 4 * i); },
      [&](std::size_t i) -> Message {
        const double* a = angles + 3 * i;
        if (!allFinite<3>(a)) return msg::batchItemNotFinite(named("quatFromEuler"), "angles", i);
        write(rotlab::quatFromEuler(*s, Vec3(a[0], a[1], a[2])), quats + 4 * i);
        return {};
      });
}

Message eulerFromQuat(const double* quats, std::string_view seq, double* angles, std::size_t n) {
  Check c("batch.eulerFromQuat");
  const auto s = c.seq(seq, "seq");
  if (!c.ok()) return c.failure<int>().error;
  for (std::size_t i = 0; i < n; ++i, quats += 4, angles += 3) {
    if (!usableQuat(quats)) return badQuat("eulerFromQuat", "quats", quats, i);
    write(rotlab::eulerFromQuat(readQuat(quats), *s).angles, angles);
  }
  return {};
}

Message matrixFromQuat(const double* quats, double* matrices, std::size_t n) {
  return loop(
      n, [&](std::size_t i) { return matrixFromQuatPair(quats + 4 * i, matrices + 9 * i); },
      [&](std::size_t i) -> Message {
        const double* q = quats + 4 * i;
        if (!usableQuat(q)) return badQuat("matrixFromQuat", "quats", q, i);
        write(rotlab::matrixFromQuat(readQuat(q)), matrices + 9 * i);
        return {};
      });
}

Message quatFromMatrix(const double* matrices, double* quats, std::size_t n) {
  return loop(
      n, [&](std::size_t i) { return quatFromMatrixPair(matrices + 9 * i, quats + 4 * i); },
      [&](std::size_t i) -> Message {
        const double* p = matrices + 9 * i;
        if (!allFinite<9>(p)) return msg::batchItemNotFinite(named("quatFromMatrix"), "matrices", i);
        const Mat3 m = fromRowMajor(p);
        const MatrixCheck c = checkMatrix(m);
        if (!c.isRotation)
          return msg::batchItemNotARotation(named("quatFromMatrix"), "matrices", i, c.orthogonalityError,
                                            kRotationTolerance, c.determinant);
        write(rotlab::quatFromMatrix(m), quats + 4 * i);
        return {};
      });
}

Message slerp(const double* q0s, const double* q1s, const double* ts, double t, double* quats, std::size_t n) {
  if (!ts && !allFinite<1>(&t)) return msg::notFinite("batch.slerp", "t");
  return loop(
      n, [&](std::size_t i) { return slerpPair(q0s + 4 * i, q1s + 4 * i, ts ? ts + i : nullptr, t, quats + 4 * i); },
      [&](std::size_t i) -> Message {
        const double *a = q0s + 4 * i, *b = q1s + 4 * i;
        if (!usableQuat(a)) return badQuat("slerp", "q0s", a, i);
        if (!usableQuat(b)) return badQuat("slerp", "q1s", b, i);
        const double ti = ts ? ts[i] : t;
        if (!allFinite<1>(&ti)) return msg::batchItemNotFinite(named("slerp"), "t", i);
        write(rotlab::slerp(readQuat(a), readQuat(b), ti), quats + 4 * i);
        return {};
      });
}

Message rotateVectors(const double* quats, const double* vectors, double* out, std::size_t n) {
  return loop<2>(
      n, [&](std::size_t i) { return rotateVectorPair(quats + 4 * i, vectors + 3 * i, out + 3 * i); },
      [&](std::size_t i) -> Message {
        const double *q = quats + 4 * i, *v = vectors + 3 * i;
        if (!usableQuat(q)) return badQuat("rotateVectors", "quats", q, i);
        if (!allFinite<3>(v)) return msg::batchItemNotFinite(named("rotateVectors"), "vectors", i);
        write(rotlab::rotateVector(readQuat(q), Vec3(v[0], v[1], v[2])), out + 3 * i);
        return {};
      });
}

}  // namespace rotlab::api::batch
