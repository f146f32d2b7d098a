// The hot paths of the core, written once for one item (F = double) and for
// two items at a time (F = lanes::F64x2, the wasm SIMD batch loops):
// quaternion -> matrix, matrix -> quaternion (largest pivot), the rotation
// matrix test, Euler -> quaternion, slerp, rotating a vector, and the sin/cos
// and atan2 they need.
//
// The single-item functions (quaternion.cpp, matrix.cpp, euler.cpp,
// interpolation.cpp) call these with F = double; the batch loops
// (cpp/api/batch.cpp) with F64x2 for pairs of ordinary items, and the
// single-item functions for the rest. Since each lane does the scalar code's
// operations in the same order, rl.batch returns exactly, bit for bit, what
// the single-item functions return.
//
// Each kernel assumes ordinary inputs (finite, |q|^2 in the normal range:
// scaling::safe) or says where it does not hold through a mask ("ok"); the
// callers keep the general paths (scaling, libm) for the rest.
#pragma once

#include <cmath>

#include "lanes.hpp"
#include "scaling.hpp"
#include "types.hpp"

namespace rotlab::kernel {

using lanes::Mask;

template <class F>
struct Q4 {
  F w, x, y, z;
};
template <class F>
struct V3 {
  F x, y, z;
};

template <class F>
Mask<F> allTrue() {
  return F(0) == F(0);
}

// ---- quaternions -------------------------------------------------------------

// w^2 + x^2 + y^2 + z^2, in that order.
template <class F>
F sumSquares(const Q4<F>& q) {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

// A sum of squares in (kSafeLow, kSafeHigh): nothing overflowed or was lost.
template <class F>
Mask<F> normalRange(F s) {
  return lanes::both(s > F(scaling::kSafeLow), s < F(scaling::kSafeHigh));
}

// GLM's quaternion dot product, in GLM's order.
template <class F>
F dot(const Q4<F>& a, const Q4<F>& b) {
  return (a.w * b.w + a.x * b.x) + (a.y * b.y + a.z * b.z);
}

// q / |q| for |q|^2 in the normal range, with unitInPlace's rule
// (vector.cpp): a q unit to working precision (scaling::kUnitAsIs) is kept.
template <class F>
Q4<F> unit(const Q4<F>& q) {
  const F sum = sumSquares(q);
  const auto keep = lanes::abs(sum - F(1)) <= F(scaling::kUnitAsIs);
  if (lanes::all(keep)) return q;  // the common case: no division at all
  const F len = lanes::sqrt(sum);
  return {lanes::select(keep, q.w, q.w / len), lanes::select(keep, q.x, q.x / len), lanes::select(keep, q.y, q.y / len),
          lanes::select(keep, q.z, q.z / len)};
}

// The contract's representative of {q, -q}: w >= 0, and at w = 0 the first
// non-zero of x, y, z positive; -0 made +0.
template <class F>
Q4<F> canonical(const Q4<F>& q) {
  using lanes::both, lanes::either, lanes::flipSign;
  const F zero(0);
  const auto flip = either(
      q.w < zero,
      both(q.w == zero, either(q.x < zero, both(q.x == zero, either(q.y < zero, both(q.y == zero, q.z < zero))))));
  // Adding +0 turns a -0 into +0 and leaves every other value alone.
  return {flipSign(flip, q.w) + zero, flipSign(flip, q.x) + zero, flipSign(flip, q.y) + zero,
          flipSign(flip, q.z) + zero};
}

// The Hamilton product p q, in GLM's order of operations.
template <class F>
Q4<F> multiply(const Q4<F>& p, const Q4<F>& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y + p.y * q.w + p.z * q.x - p.x * q.z, p.w * q.z + p.z * q.w + p.x * q.y - p.y * q.x};
}

// ---- matrices (9 entries, row-major) -------------------------------------------

// 2 / n for n = |q|^2. Within 2^-32 of 1 (every rounded unit quaternion)
// as 2 (2 - n): 1 / (1 + d) = 1 - d to d^2 <= 2^-64, and 2 - n is exact for
// n >= 1 (rounded once below), so the factor is exact to 2^-63 or rounded
// once where the division always rounds, and needs no division; farther out
// 2 / n.
template <class F>
F twoOverSquaredNorm(const F& n) {
  const F one(1), two(2);
  const auto near = lanes::abs(n - one) <= F(0x1p-32);
  if (lanes::all(near)) return two * (two - n);
  return lanes::select(near, two * (two - n), two / n);
}

// R(q) - I, row-major: s (...) with s = 2 / |q|^2, so q need not be unit and
// is not normalised (that would only add a rounding to every component).
// The diagonal is -diag[k] (diag[k] >= 0): the callers subtract diag from 1
// (or 0) instead of adding its negation, the same numbers without the
// negations (1 + -x is 1 - x exactly, and 0 - x is -x + 0).
// s = twoOverSquaredNorm(sumSquares(q)), passed in by callers that have it.
template <class F>
void rotationMinusIdentity(const Q4<F>& q, const F& s, F d[9], F diag[3]) {
  const F xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const F xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const F wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  diag[0] = s * (yy + zz);
  d[1] = s * (xy - wz);
  d[2] = s * (xz + wy);
  d[3] = s * (xy + wz);
  diag[1] = s * (xx + zz);
  d[5] = s * (yz - wx);
  d[6] = s * (xz - wy);
  d[7] = s * (yz + wx);
  diag[2] = s * (xx + yy);
}

// R(q) = I + (R(q) - I), with s as in rotationMinusIdentity.
template <class F>
void matrixFromQuat(const Q4<F>& q, const F& s, F m[9]) {
  F diag[3];
  rotationMinusIdentity(q, s, m, diag);
  m[0] = F(1) - diag[0];
  m[4] = F(1) - diag[1];
  m[8] = F(1) - diag[2];
}
template <class F>
void matrixFromQuat(const Q4<F>& q, F m[9]) {
  matrixFromQuat(q, twoOverSquaredNorm(sumSquares(q)), m);
}

// R(q) v. Within 90 degrees of the identity (w^2 >= |q|^2 / 2) as
// v + (R - I) v: the turn's change to v is then small and keeps its full
// relative precision, where the rows of R (1 - ..., rounded) would add an
// ulp of 1 to each product (at 1e-5 rad: 1.0e-16 instead of 2.4e-16).
// Farther out as R v, whose rows are accurate to an ulp or two (about half
// the error of the nested cross products v + 2w (u x v) + 2 u x (u x v)).
// Both are one product, chosen lane by lane: the diagonal is 0 + d_ii (near)
// or 1 + d_ii (far), and v (near) or +0 (far) is added to the product. Each
// lane thus does its own formula's operations, except that a -0 may come out
// as +0 (x + 0 = x for every other x): a zero's sign, which every result
// written to JavaScript or to a batch loses anyway (+ 0 there).
// n = sumSquares(q) and s = twoOverSquaredNorm(n), passed in by callers that have them.
template <class F>
V3<F> rotate(const Q4<F>& q, const F& n, const F& s, const V3<F>& v) {
  using lanes::onlyWhere;
  F d[9], diag[3];
  rotationMinusIdentity(q, s, d, diag);
  const auto near = F(2) * (q.w * q.w) >= n;
  const F one = onlyWhere(lanes::negate(near), F(1));
  const F c0 = one - diag[0], c4 = one - diag[1], c8 = one - diag[2];
  return {((c0 * v.x + d[1] * v.y) + d[2] * v.z) + onlyWhere(near, v.x),
          ((d[3] * v.x + c4 * v.y) + d[5] * v.z) + onlyWhere(near, v.y),
          ((d[6] * v.x + d[7] * v.y) + c8 * v.z) + onlyWhere(near, v.z)};
}
template <class F>
V3<F> rotate(const Q4<F>& q, const V3<F>& v) {
  const F n = sumSquares(q);
  return rotate(q, n, twoOverSquaredNorm(n), v);
}

// Shepperd's method: the quaternion of a rotation matrix from its largest
// pivot among 1 + trace, 1 + m00 - m11 - m22, ... (4 times the square of the
// largest component, a number >= 1, so no cancellation), before
// normalisation. The four cases are chosen lane by lane; each lane computes
// only its own case's formulas.
// Next to the identity the trace pivot is written 4 + d with d = sum of
// (m_ii - 1): every m_ii - 1 is then exact and d keeps all its digits, where
// 1 + trace, a number near 4, would round them to 4.4e-16. Within about 15
// degrees of the identity (d >= -1/4) w = sqrt(4 + d) / 2 then takes one
// Newton step on w^2 = 1 + d / 4, its residual computed without rounding
// 1 + d / 4 ((w - 1) is exact for w in [0.5, 1], and the residual's other
// roundings are of a small number), so w is rounded about once instead of
// three times: at 1e-7 rad its error falls from 8.2e-17 (an ulp) to 2.9e-17
// (half of one), as scipy's. Farther out the residual's roundings would be
// as large as the step, and w is the plain root.
// Which pivot: c[0] the trace (w largest), c[1..3] the diagonal entry of x,
// y, z; exactly one set per lane. Shared with quatOfMatrixDD.
template <class F>
void pivotCases(const F& m00, const F& m11, const F& m22, lanes::Mask<F> c[4]) {
  using lanes::both, lanes::either, lanes::negate;
  const F trace = m00 + m11 + m22;
  c[0] = both(both(trace >= m00, trace >= m11), trace >= m22);
  c[1] = both(negate(c[0]), both(m00 >= m11, m00 >= m22));
  c[2] = both(negate(either(c[0], c[1])), m11 >= m22);
  c[3] = negate(either(either(c[0], c[1]), c[2]));
}

template <class F>
Q4<F> pivotQuat(const F m[9]) {
  using lanes::both, lanes::either, lanes::negate, lanes::select;
  const F m00 = m[0], m11 = m[4], m22 = m[8], one(1);
  const F trace = m00 + m11 + m22;
  lanes::Mask<F> cases[4];
  pivotCases(m00, m11, m22, cases);
  const auto c0 = cases[0], c1 = cases[1], c2 = cases[2], c3 = cases[3];
  // The pivot's signs of m00, m11, m22: c0 +++, c1 +--, c2 -+-, c3 --+.
  const F p0 = lanes::flipSign(either(c2, c3), m00), p1 = lanes::flipSign(either(c1, c3), m11),
          p2 = lanes::flipSign(either(c1, c2), m22);
  // The signed diagonals summed first and the 1 last (as 1 + trace): with
  // the 1 first every term is rounded to an ulp of a number near 1 to 4
  // (random rotations: worst 2.8e-16 -> 2.1e-16, half turns 2.3e-16 -> 1.7e-16).
  const F rr = select(c0, one + trace, ((p0 + p1) + p2) + one);
  const F r = lanes::sqrt(rr);
  F s = F(0.5) / r, big = F(0.5) * r;
  // Within about 15 degrees of the identity (1 + trace >= 3.75), rare among
  // arbitrary rotations, so taken as a branch: w from 4 + d and its Newton
  // step, replacing the plain root in those lanes.
  const auto nearIdentity = both(c0, trace >= F(2.75));
  if (lanes::any(nearIdentity)) {
    const F d = ((m00 - one) + (m11 - one)) + (m22 - one);
    const F rn = lanes::sqrt(F(4) + d), sn = F(0.5) / rn, guess = F(0.5) * rn;
    // guess + (1 + d/4 - guess^2) / (2 guess), as 1 / (2 guess) = 2 s and r = 2 guess.
    s = select(nearIdentity, sn, s);
    big = select(nearIdentity, guess + sn * (F(0.5) * d - (guess - one) * (rn + F(2))), big);
  }
  const F a = m[7] - m[5], b = m[2] - m[6], c = m[3] - m[1];  // m21 - m12, m02 - m20, m10 - m01
  const F e = m[1] + m[3], f = m[2] + m[6], g = m[5] + m[7];  // m01 + m10, m02 + m20, m12 + m21
  return {select(c0, big, select(c1, a, select(c2, b, c)) * s), select(c1, big, select(c0, a, select(c2, e, f)) * s),
          select(c2, big, select(c0, b, select(c1, e, g)) * s), select(c3, big, select(c0, c, select(c1, f, g)) * s)};
}

template <class F>
F det(const F m[9]) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// ||m^T m - I||_F from the six distinct entries of the symmetric m^T m
// (g_ij = sum over k of m_ki m_kj), each off-diagonal one counted twice.
template <class F>
void gram(const F m[9], F g[6]) {
  auto entry = [&](int i, int j) { return m[i] * m[j] + m[3 + i] * m[3 + j] + m[6 + i] * m[6 + j]; };
  g[0] = entry(0, 0);
  g[1] = entry(1, 1);
  g[2] = entry(2, 2);
  g[3] = entry(0, 1);
  g[4] = entry(0, 2);
  g[5] = entry(1, 2);
}
template <class F>
F squaredDistanceFromIdentity(const F g[6]) {
  const F d0 = g[0] - F(1), d1 = g[1] - F(1), d2 = g[2] - F(1);
  return (d0 * d0 + d1 * d1 + d2 * d2) + F(2) * (g[3] * g[3] + g[4] * g[4] + g[5] * g[5]);
}
template <class F>
F distanceFromIdentity(const F g[6]) {
  return lanes::sqrt(squaredDistanceFromIdentity(g));
}

// ---- sin, cos, atan2 -------------------------------------------------------------

// sin x and cos x for |x| <= 1e5; ok is false elsewhere (and for NaN), where
// the caller uses libm. The argument is reduced by the nearest multiple of
// pi/2 with pi/2 in three parts (musl's __rem_pio2, both of its rounds, good
// to about 118 bits), then musl's (FreeBSD's) __sin and __cos polynomials,
// within an ulp like libm's own sin and cos.
template <class F>
Mask<F> sincos(F x, F& s, F& c) {
  using lanes::either, lanes::select;
  const F toInt(0x1.8p52);
  const F fn = (x * F(6.36619772367581382433e-01) + toInt) - toInt;  // nearest integer to x / (pi/2)
  const F r1 = x - fn * F(1.57079632673412561417e+00);               // pio2_1: exact
  const F w1 = fn * F(6.07710050630396597660e-11);                   // pio2_2: exact
  const F r2 = r1 - w1;
  const F w2 = fn * F(2.02226624879595063154e-21) - ((r1 - r2) - w1);  // pio2_2t
  const F y0 = r2 - w2, y1 = (r2 - y0) - w2;
  // __sin(y0, y1, 1) and __cos(y0, y1)
  const F z = y0 * y0, w = z * z;
  const F rs = F(8.33333333332248946124e-03) +
               z * (F(-1.98412698298579493134e-04) + z * F(2.75573137070700676789e-06)) +
               z * w * (F(-2.50507602534068634195e-08) + z * F(1.58969099521155010221e-10));
  const F v = z * y0;
  const F sn = y0 - ((z * (F(0.5) * y1 - v * rs) - y1) - v * F(-1.66666666666666324348e-01));
  const F rc =
      z * (F(4.16666666666666019037e-02) + z * (F(-1.38888888888741095749e-03) + z * F(2.48015872894767294178e-05))) +
      w * w *
          (F(-2.75573143513906633035e-07) + z * (F(2.08757232129817482790e-09) + z * F(-1.13596475577881948265e-11)));
  const F hz = F(0.5) * z, wc = F(1) - hz;
  const F cs = wc + (((F(1) - wc) - hz) + (z * rc - y0 * y1));
  // The quadrant fn mod 4, as n = fn - 4 round(fn / 4) in {-2, ..., 2}:
  // sin, cos = (s, c), (c, -s), (-s, -c), (-c, s) for quadrants 0, 1, 2, 3
  // (n = 0, 1, +-2, -1).
  const F n = fn - F(4) * ((fn * F(0.25) + toInt) - toInt);
  const auto odd = either(n == F(1), n == F(-1));
  const auto two = either(n == F(2), n == F(-2));
  const F sv = select(odd, cs, sn), cv = select(odd, sn, cs);
  s = lanes::flipSign(either(two, n == F(-1)), sv);
  c = lanes::flipSign(either(two, n == F(1)), cv);
  return lanes::abs(x) <= F(1e5);
}

// atan r for 0 <= r <= 1 (musl's atan: its argument reductions around 1/2
// and 1, and its polynomial).
template <class F>
F atanUnit(F r) {
  using lanes::select;
  const auto id0 = r >= F(0.4375), id1 = r >= F(0.6875);
  // One division for both reductions (the same quotient as either's own).
  const F reduced = select(id1, r - F(1), F(2) * r - F(1)) / select(id1, r + F(1), F(2) + r);
  const F x = select(id0, reduced, r);
  const F z = x * x, w = z * z;
  const F s1 = z * (F(3.33333333333329318027e-01) +
                    w * (F(1.42857142725034663711e-01) +
                         w * (F(9.09088713343650656196e-02) +
                              w * (F(6.66107313738753120669e-02) +
                                   w * (F(4.97687799461593236017e-02) + w * F(1.62858201153657823623e-02))))));
  const F s2 = w * (F(-1.99999999998764832476e-01) +
                    w * (F(-1.11111104054623557880e-01) +
                         w * (F(-7.69187620504482999495e-02) +
                              w * (F(-5.83357013379057348645e-02) + w * F(-3.65315727442169155270e-02)))));
  const F hi = select(id1, F(7.85398163397448278999e-01), F(4.63647609000806093515e-01));
  const F lo = select(id1, F(3.06161699786838301793e-17), F(2.26987774529616870924e-17));
  return select(id0, hi - ((x * (s1 + s2) - lo) - x), x - x * (s1 + s2));
}

// atan2(y, x) for finite y >= 0 and x > 0, in [0, pi/2]; ok is false for
// any other arguments, where the caller uses libm.
template <class F>
Mask<F> atan2Quadrant1(F y, F x, F& out) {
  using lanes::both, lanes::select;
  const auto swap = y > x;
  const F a = atanUnit(select(swap, x, y) / select(swap, y, x));  // one division for both
  // pi/2 - a, with pi/2 in two parts
  out = select(swap, F(1.57079632679489655800e+00) - (a - F(6.12323399573676603587e-17)), a);
  return both(both(y >= F(0), x > F(0)), both(y <= F(1.7976931348623157e308), x <= F(1.7976931348623157e308)));
}

// The scalar forms never fail: outside the kernels' range they use libm.
inline bool sincosOrLibm(double x, double& s, double& c) {
  if (!sincos(x, s, c)) {
    s = std::sin(x);
    c = std::cos(x);
  }
  return true;
}
inline double atan2OrLibm(double y, double x) {
  double a;
  return atan2Quadrant1(y, x, a) ? a : std::atan2(y, x);
}
#ifdef ROTLAB_LANES2
inline lanes::M64x2 sincosOrLibm(lanes::F64x2 x, lanes::F64x2& s, lanes::F64x2& c) { return sincos(x, s, c); }
#endif

// ---- Euler angles, slerp -------------------------------------------------------------

// The quaternion of intrinsic rotations about axes[0], axes[1], axes[2]
// (0 = x, 1 = y, 2 = z) by angles a[0], a[1], a[2]: the product of the three
// elementary quaternions (cos a/2, sin a/2 e_axis), canonical.
template <class F>
Mask<F> quatFromEuler(const int axes[3], const F a[3], Q4<F>& out) {
  auto ok = allTrue<F>();
  Q4<F> e[3];
  const F zero(0);
  for (int k = 0; k < 3; ++k) {
    F s, c;
    ok = lanes::both(ok, sincosOrLibm(F(0.5) * a[k], s, c));
    e[k] = {c, axes[k] == 0 ? s : zero, axes[k] == 1 ? s : zero, axes[k] == 2 ? s : zero};
  }
  out = canonical(multiply(multiply(e[0], e[1]), e[2]));
  return ok;
}

// slerp from a to b (both unit, b already on the chosen arc) given
// dn = |a - b| > 0 and pn = |a + b|: omega = 2 atan2(dn, pn) (full precision
// at small and large angles), and with one sincos, of t omega,
//   kb = sin(t omega) / sin omega,
//   ka = sin((1 - t) omega) / sin omega = cos(t omega) - cos omega kb.
// sin omega and cos omega need no sincos of their own: with r^2 = dn^2 +
// pn^2, the half angle's sine and cosine are dn / r and pn / r, so
//   sin omega = 2 dn pn / r^2,  cos omega = (pn - dn)(pn + dn) / r^2,
// and r^2 cancels from cos omega kb; each is a few roundings of numbers
// that keep their digits at every angle (omega is at most pi / 2 on the
// shorter arc). The ends come back exactly: t = 0 gives (ka, kb) = (1, 0)
// and t = 1 is (0, 1) by choice.
template <class F>
Mask<F> slerpFromNorms(const Q4<F>& a, const Q4<F>& b, F dn, F pn, F t, Q4<F>& out) {
  F half;
  auto ok = atan2Quadrant1(dn, pn, half);
  const F omega = F(2) * half;
  F st, ct;
  ok = lanes::both(ok, sincosOrLibm(t * omega, st, ct));
  const F twice = F(2) * (dn * pn);  // 2 dn pn = r^2 sin omega
  const auto end = t == F(1);
  const F kb = lanes::select(end, F(1), (st * (dn * dn + pn * pn)) / twice);
  const F ka = lanes::select(end, F(0), ct - (((pn - dn) * (pn + dn)) * st) / twice);
  out = {ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z};
  return ok;
}

// ---- the single-item functions' bridges to GLM ---------------------------------
inline Q4<double> fromQuat(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
inline Quat toQuat(const Q4<double>& q) { return Quat(q.w, q.x, q.y, q.z); }
inline void toRowMajor(const Mat3& m, double e[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e[3 * i + j] = at(m, i, j);
}

}  // namespace rotlab::kernel
