// An independent reference for the rotation core, in __float128 (113-bit
// significand, about 1e-34 relative), written from the textbook formulas and
// not from our double code:
//   - elementary rotations written out entry by entry (Rx, Ry, Rz), Euler
//     rotations as their products (intrinsic left to right, extrinsic right to
//     left), quaternions as products of elementary quaternions;
//   - axis-angle matrices by Rodrigues' matrix formula I + sin t K + (1-cos t) K^2;
//   - Euler angles read off the matrix by one atan2 formula per entry pair,
//     derived below for any axis triple (i, j, k) and checked against the
//     forward product in reference_test.cpp;
//   - rotationBetween by the half-vector (|a||b| + a.b, a x b), not by atan2.
//
// The truth of a test is this reference evaluated on the double input the
// core sees: inputs are generated in quad and rounded, and the reference is
// run again on the rounded value, so that an error measures the core and not
// the rounding of the input ("the exactly rounded answer").
#pragma once

#include <quadmath.h>

#include <cmath>
#include <random>
#include <string>

#include "rotlab/types.hpp"

namespace ref {

using Q = __float128;

inline const Q kPi = M_PIq;

// Row-major matrices, plain vectors and (w, x, y, z) quaternions in quad.
struct V3 {
  Q v[3];
  Q& operator[](int i) { return v[i]; }
  Q operator[](int i) const { return v[i]; }
};
struct M3 {
  Q a[3][3];
};
struct Qt {
  Q w, x, y, z;
  Q c(int axis) const { return axis == 0 ? x : axis == 1 ? y : z; }
};

inline std::string str(Q x, int digits = 20) {
  char buf[64];
  quadmath_snprintf(buf, sizeof buf, "%.*Qg", digits, x);
  return buf;
}

// ---- double <-> quad -----------------------------------------------------

inline V3 quad(const rotlab::Vec3& v) { return {{v.x, v.y, v.z}}; }
inline Qt quad(const rotlab::Quat& q) { return {q.w, q.x, q.y, q.z}; }
inline M3 quad(const rotlab::Mat3& m) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = rotlab::at(m, i, j);
  return r;
}
// Conversion of __float128 to double rounds to nearest.
inline rotlab::Vec3 round(const V3& v) { return {double(v[0]), double(v[1]), double(v[2])}; }
inline rotlab::Quat round(const Qt& q) { return rotlab::Quat(double(q.w), double(q.x), double(q.y), double(q.z)); }
inline rotlab::Mat3 round(const M3& m) {
  rotlab::Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotlab::at(r, i, j) = double(m.a[i][j]);
  return r;
}

// ---- vectors ---------------------------------------------------------------

inline Q dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
// Products of doubles are exact in quad (106 <= 113 bits), so for double
// inputs every component here is correctly rounded to 113 bits.
inline V3 cross(const V3& a, const V3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline Q norm(const V3& a) { return sqrtq(dot(a, a)); }
inline V3 scale(const V3& a, Q s) { return {{a[0] * s, a[1] * s, a[2] * s}}; }
inline V3 add(const V3& a, const V3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline V3 normalize(const V3& a) { return scale(a, 1 / norm(a)); }

// ---- quaternions -----------------------------------------------------------

inline Qt mul(const Qt& a, const Qt& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Q dot(const Qt& a, const Qt& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline Q norm(const Qt& q) { return sqrtq(dot(q, q)); }
inline Qt scale(const Qt& q, Q s) { return {q.w * s, q.x * s, q.y * s, q.z * s}; }
inline Qt neg(const Qt& q) { return scale(q, -1); }
inline Qt normalize(const Qt& q) { return scale(q, 1 / norm(q)); }
inline Qt conj(const Qt& q) { return {q.w, -q.x, -q.y, -q.z}; }
// The w >= 0 representative; at w = 0 the first non-zero of x, y, z positive.
inline Qt canonical(const Qt& q) {
  bool flip = q.w < 0;
  if (q.w == 0) flip = q.x < 0 || (q.x == 0 && (q.y < 0 || (q.y == 0 && q.z < 0)));
  return flip ? neg(q) : q;
}

// ---- sines and cosines, exact at the singular values -----------------------

// A double is never a multiple of pi/2 (other than 0), but a quad test case
// "exactly at gimbal lock" or "an exact half turn" is: there the sine and
// cosine are returned exactly, so that a rotation built at the singular value
// is exactly singular.
inline void sincosExact(Q t, Q& s, Q& c) {
  if (t == 0) {
    s = 0, c = 1;
  } else if (t == kPi / 2 || t == -kPi / 2) {
    s = t > 0 ? 1 : -1, c = 0;
  } else if (t == kPi || t == -kPi) {
    s = 0, c = -1;
  } else if (t == kPi / 4 || t == -kPi / 4) {
    s = (t > 0 ? 1 : -1) * sqrtq(0.5Q), c = sqrtq(0.5Q);
  } else {
    sincosq(t, &s, &c);
  }
}

// ---- matrices --------------------------------------------------------------

inline M3 identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }
inline M3 mul(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = a.a[i][0] * b.a[0][j] + a.a[i][1] * b.a[1][j] + a.a[i][2] * b.a[2][j];
  return r;
}
inline V3 mul(const M3& m, const V3& v) {
  V3 r;
  for (int i = 0; i < 3; ++i) r[i] = m.a[i][0] * v[0] + m.a[i][1] * v[1] + m.a[i][2] * v[2];
  return r;
}
inline M3 transpose(const M3& m) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = m.a[j][i];
  return r;
}
inline Q det(const M3& m) {
  const auto& a = m.a;
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}
// ||m^T m - I||_F
inline Q orthogonalityError(const M3& m) {
  const M3 g = mul(transpose(m), m);
  Q s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Q e = g.a[i][j] - (i == j ? 1 : 0);
      s += e * e;
    }
  return sqrtq(s);
}
inline Q frobeniusDistance(const M3& a, const M3& b) {
  Q s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += (a.a[i][j] - b.a[i][j]) * (a.a[i][j] - b.a[i][j]);
  return sqrtq(s);
}

// The textbook elementary rotations, written out (right-handed, active).
inline M3 rotationAbout(int axis, Q t) {
  Q s, c;
  sincosExact(t, s, c);
  if (axis == 0) return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 1) return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}
inline Qt quatAbout(int axis, Q t) {
  Q s, c;
  sincosExact(t / 2, s, c);
  Qt q{c, 0, 0, 0};
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

// The rotation matrix of a quaternion (normalised here), textbook form.
inline M3 matrixFromQuat(const Qt& q0) {
  const Qt q = normalize(q0);
  const Q w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

// Quaternion of a (near-)rotation matrix, textbook: 4 q_n^2 are 1 + tr and
// 1 + 2 m_nn - tr; the largest gives one component, the off-diagonal sums and
// differences the others. Normalised and made canonical.
inline Qt quatFromMatrix(const M3& m) {
  const auto& a = m.a;
  const Q t = a[0][0] + a[1][1] + a[2][2];
  const Q f[4] = {1 + t, 1 + 2 * a[0][0] - t, 1 + 2 * a[1][1] - t, 1 + 2 * a[2][2] - t};
  int n = 0;
  for (int i = 1; i < 4; ++i)
    if (f[i] > f[n]) n = i;
  const Q r = sqrtq(f[n]) / 2, d = 1 / (4 * r);
  const Q sx = (a[2][1] - a[1][2]) * d, sy = (a[0][2] - a[2][0]) * d, sz = (a[1][0] - a[0][1]) * d;
  const Q xy = (a[0][1] + a[1][0]) * d, xz = (a[0][2] + a[2][0]) * d, yz = (a[1][2] + a[2][1]) * d;
  Qt q;
  if (n == 0) q = {r, sx, sy, sz};
  if (n == 1) q = {sx, r, xy, xz};
  if (n == 2) q = {sy, xy, r, yz};
  if (n == 3) q = {sz, xz, yz, r};
  return canonical(normalize(q));
}

inline V3 rotate(const Qt& q, const V3& v) { return mul(matrixFromQuat(q), v); }

inline M3 inverse(const M3& m) {
  const auto& a = m.a;
  const Q d = det(m);
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      // cofactor of a[j][i]
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      r.a[i][j] = (a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]) / d;
    }
  return r;
}
inline Q frobenius(const M3& m) {
  Q s = 0;
  for (const auto& row : m.a)
    for (Q x : row) s += x * x;
  return sqrtq(s);
}

// The eigenvector of the smallest eigenvalue of a symmetric 3x3 s, which must
// be simple: the eigenvalue by the trigonometric solution of the
// characteristic cubic (Smith 1961), the vector as the largest cross product
// of two rows of s - lambda I.
inline V3 smallestEigenvector(const M3& s) {
  const auto& a = s.a;
  const Q q = (a[0][0] + a[1][1] + a[2][2]) / 3;
  const Q p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  const Q p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) + 2 * p1;
  const Q p = sqrtq(p2 / 6);
  M3 b = s;
  for (int i = 0; i < 3; ++i) b.a[i][i] -= q;
  Q r = det(b) / (2 * p * p * p);
  r = fmaxq(-1, fminq(1, r));
  const Q lambda = q + 2 * p * cosq(acosq(r) / 3 + 2 * kPi / 3);
  M3 t = s;
  for (int i = 0; i < 3; ++i) t.a[i][i] -= lambda;
  const V3 r0{{t.a[0][0], t.a[0][1], t.a[0][2]}}, r1{{t.a[1][0], t.a[1][1], t.a[1][2]}},
      r2{{t.a[2][0], t.a[2][1], t.a[2][2]}};
  V3 best = cross(r0, r1);
  for (const V3& c : {cross(r0, r2), cross(r1, r2)})
    if (norm(c) > norm(best)) best = c;
  return normalize(best);
}

// The rotation nearest to a non-singular m in the Frobenius norm. First the
// orthogonal polar factor W of m by scaled Newton iteration
// X <- (g X + X^-T / g) / 2, g = sqrt(|X^-1| / |X|) (Higham 1986), which
// converges quadratically. If det W < 0, the nearest rotation is
// W (I - 2 v v^T), v the eigenvector of the smallest eigenvalue of the
// symmetric S = W^T m: with m = U diag(s) V^T that is U V^T (Umeyama 1991).
inline M3 nearestRotation(const M3& m) {
  M3 x = m;
  Q change = 1;
  for (int k = 0; k < 100 && change > 1e-33Q; ++k) {
    const M3 inv = inverse(x);
    const Q g = change > 1e-3Q ? sqrtq(frobenius(inv) / frobenius(x)) : 1;
    M3 next;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) next.a[i][j] = (g * x.a[i][j] + inv.a[j][i] / g) / 2;
    change = frobeniusDistance(next, x);
    x = next;
  }
  if (det(x) > 0) return x;
  const V3 v = smallestEigenvector(mul(transpose(x), m));
  M3 h = identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) h.a[i][j] -= 2 * v[i] * v[j];
  return mul(x, h);
}

// ---- axis-angle and rotation vectors ---------------------------------------

// Rodrigues: R = I + sin t K + (1 - cos t) K^2, K the cross-product matrix of
// the unit axis, 1 - cos t written 2 sin^2(t/2).
inline M3 matrixFromAxisAngle(const V3& axis, Q t) {
  const V3 k = normalize(axis);
  Q s, c, sh, ch;
  sincosExact(t, s, c);
  sincosExact(t / 2, sh, ch);
  const Q omc = 2 * sh * sh;
  const Q K[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
  M3 r = identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Q k2 = 0;
      for (int n = 0; n < 3; ++n) k2 += K[i][n] * K[n][j];
      r.a[i][j] += s * K[i][j] + omc * k2;
    }
  return r;
}
inline Qt quatFromAxisAngle(const V3& axis, Q t) {
  const V3 k = normalize(axis);
  Q s, c;
  sincosExact(t / 2, s, c);
  return canonical({c, s * k[0], s * k[1], s * k[2]});
}
struct AxisAngle {
  V3 axis;
  Q angle;
};
// angle = 2 atan2(|v|, w) of the w >= 0 representative.
inline AxisAngle axisAngleFromQuat(const Qt& q0) {
  const Qt q = canonical(q0);
  const V3 v{{q.x, q.y, q.z}};
  const Q s = norm(v);
  if (s == 0) return {{{1, 0, 0}}, 0};
  return {scale(v, 1 / s), 2 * atan2q(s, q.w)};
}
inline Qt quatFromRotvec(const V3& v) {
  const Q t = norm(v);
  if (t == 0) return {1, 0, 0, 0};
  return quatFromAxisAngle(v, t);
}
inline V3 rotvecFromQuat(const Qt& q) {
  const AxisAngle a = axisAngleFromQuat(q);
  return scale(a.axis, a.angle);
}
inline M3 matrixFromRotvec(const V3& v) {
  const Q t = norm(v);
  if (t == 0) return identity();
  return matrixFromAxisAngle(v, t);
}
inline V3 rodrigues(const V3& axis, Q t, const V3& v) { return mul(matrixFromAxisAngle(axis, t), v); }

// The minimal rotation taking direction a to direction b, from the half
// vector: q ~ (|a||b| + a.b, a x b). Accurate for double inputs near parallel
// and near opposite: a x b is exact, and |a||b| + a.b only cancels to a value
// whose error (1e-34) is tiny next to |a x b|.
inline Qt rotationBetween(const V3& a, const V3& b) {
  const V3 c = cross(a, b);
  const Q w = norm(a) * norm(b) + dot(a, b);
  return normalize(Qt{w, c[0], c[1], c[2]});
}

// ---- interpolation -------------------------------------------------------

// Slerp in quad: the angle between the (shorter-arc) unit quaternions from
// 2 asin(|a - b| / 2), which keeps full precision when they are close.
inline Qt slerp(const Qt& q0, const Qt& q1, Q t) {
  const Qt a = normalize(q0);
  Qt b = normalize(q1);
  if (dot(a, b) < 0) b = neg(b);
  const Qt d{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
  const Q omega = 2 * asinq(norm(d) / 2);
  if (omega == 0) return a;
  const Q ka = sinq((1 - t) * omega) / sinq(omega), kb = sinq(t * omega) / sinq(omega);
  return {ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z};
}
inline Qt nlerp(const Qt& q0, const Qt& q1, Q t) {
  const Qt a = normalize(q0);
  Qt b = normalize(q1);
  if (dot(a, b) < 0) b = neg(b);
  return normalize(
      {(1 - t) * a.w + t * b.w, (1 - t) * a.x + t * b.x, (1 - t) * a.y + t * b.y, (1 - t) * a.z + t * b.z});
}

// ---- Euler angles ----------------------------------------------------------

struct Seq {
  int axes[3];
  bool intrinsic;
  bool proper() const { return axes[0] == axes[2]; }
};

// The 24 contract strings, listed here rather than generated by the core.
inline const char* const kSequences[24] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX",
                                           "YXY", "YZY", "ZXZ", "ZYZ", "xyz", "xzy", "yxz", "yzx",
                                           "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

inline Seq seq(const std::string& s) {
  const bool up = s[0] >= 'X' && s[0] <= 'Z';
  Seq r{{0, 0, 0}, up};
  for (int n = 0; n < 3; ++n) r.axes[n] = s[n] - (up ? 'X' : 'x');
  return r;
}

// intrinsic "ABC" [a, b, c] = R_A(a) R_B(b) R_C(c); extrinsic "abc" [a, b, c]
// = R_C(c) R_B(b) R_A(a).
inline M3 matrixFromEuler(const Seq& s, const Q a[3]) {
  const M3 r0 = rotationAbout(s.axes[0], a[0]), r1 = rotationAbout(s.axes[1], a[1]),
           r2 = rotationAbout(s.axes[2], a[2]);
  return s.intrinsic ? mul(mul(r0, r1), r2) : mul(mul(r2, r1), r0);
}
inline Qt quatFromEuler(const Seq& s, const Q a[3]) {
  const Qt q0 = quatAbout(s.axes[0], a[0]), q1 = quatAbout(s.axes[1], a[1]), q2 = quatAbout(s.axes[2], a[2]);
  return canonical(s.intrinsic ? mul(mul(q0, q1), q2) : mul(mul(q2, q1), q0));
}

inline int parity(int i, int j, int k) { return (i - j) * (j - k) * (k - i) / 2; }

// (-pi, pi]
inline Q wrap(Q a) { return a <= -kPi ? a + 2 * kPi : a > kPi ? a - 2 * kPi : a; }

inline Q distanceFromGimbalLock(const Seq& s, Q b) {
  return s.proper() ? fminq(fabsq(b), fabsq(kPi - b)) : fabsq(kPi / 2 - fabsq(b));
}

struct Euler {
  Q angles[3];
  bool gimbalLock;
  Q lockDistance;  // of the rotation's own middle angle, from its singular value
};

// Euler angles of R for sequence s, by direct atan2 formulas. An extrinsic
// sequence is the intrinsic one read backwards with reversed angles, so we
// solve R = R_i(a) R_j(b) R_k(c) (k = i for proper sequences; then let k be
// the remaining axis in the formulas) with e the parity of (i, j, k):
//   Tait-Bryan: R_ik = e sin b, R_jk = -e sin a cos b, R_kk = cos a cos b,
//               R_ij = -e cos b sin c, R_ii = cos b cos c;
//   proper:     R_ii = cos b, R_ji = sin a sin b, R_ki = -e cos a sin b,
//               R_ij = sin b sin c, R_ik = e sin b cos c.
// Contract v1.2: locked (the flag) when the second angle is within 1e-7 of
// singular; the third angle is 0 only within 2^-50 of it (where the split is
// not unique to working precision), with the middle angle that then
// reproduces R best. Intrinsic: c = 0, R = R_i(a) R_j(b), column j gives
// a = atan2(e R_kj, R_jj). Extrinsic: the intrinsic first is 0,
// R = R_j(b) R_k(c), row j gives c = atan2(e R_ji, R_jj) (Tait-Bryan) or
// atan2(-e R_jk, R_jj) (proper). Elsewhere, in the lock band too, the direct
// formulas: the split that reproduces R.
inline Euler eulerFromMatrix(const M3& m, const Seq& s, Q lockTolerance = 1e-7Q, Q zeroThirdTolerance = 0x1p-50Q) {
  const auto& R = m.a;
  int ax[3];
  for (int n = 0; n < 3; ++n) ax[n] = s.intrinsic ? s.axes[n] : s.axes[2 - n];
  const int i = ax[0], j = ax[1], k = s.proper() ? 3 - i - j : ax[2];
  const Q e = parity(i, j, k);
  Q a, b, c;
  if (s.proper()) {
    b = atan2q(hypotq(R[i][j], R[i][k]), R[i][i]);
  } else {
    b = atan2q(e * R[i][k], hypotq(R[i][i], R[i][j]));
  }
  const Q delta = distanceFromGimbalLock(s, b);
  const bool locked = delta <= lockTolerance, lock = delta <= zeroThirdTolerance;
  // Within 2^-50, the middle angle is the one that best reproduces R with the
  // contract's third angle 0: R_j(b)'s row i (intrinsic) or column k / i
  // (extrinsic, Tait-Bryan / proper) nearest to R's, within the range.
  if (lock && s.proper())
    b = atan2q(fmaxq(s.intrinsic ? e * R[i][k] : -e * R[k][i], 0), R[i][i]);
  else if (lock)
    b = atan2q(e * R[i][k], fmaxq(s.intrinsic ? R[i][i] : R[k][k], 0));
  if (lock && s.intrinsic) {
    a = atan2q(e * R[k][j], R[j][j]);
    c = 0;
  } else if (lock) {
    a = 0;
    c = s.proper() ? atan2q(-e * R[j][k], R[j][j]) : atan2q(e * R[j][i], R[j][j]);
  } else if (s.proper()) {
    a = atan2q(R[j][i], -e * R[k][i]);
    c = atan2q(R[i][j], e * R[i][k]);
  } else {
    a = atan2q(-e * R[j][k], R[k][k]);
    c = atan2q(-e * R[i][j], R[i][i]);
  }
  a = wrap(a), c = wrap(c);
  if (s.intrinsic) return {{a, b, c}, locked, delta};
  return {{c, b, a}, locked, delta};
}

// ---- errors ----------------------------------------------------------------

// |x - y| of an angle, modulo 2 pi (so pi and -pi + 1e-17 are 1e-17 apart).
inline double angleError(double x, Q y) {
  Q d = fmodq(Q(x) - y, 2 * kPi);
  if (d > kPi) d -= 2 * kPi;
  if (d < -kPi) d += 2 * kPi;
  return double(fabsq(d));
}
inline double maxError(const rotlab::Mat3& m, const M3& t) {
  double e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = std::fmax(e, double(fabsq(Q(rotlab::at(m, i, j)) - t.a[i][j])));
  if (!std::isfinite(m[0][0] + m[0][1] + m[0][2] + m[1][0] + m[1][1] + m[1][2] + m[2][0] + m[2][1] + m[2][2]))
    return NAN;
  return e;
}
inline double maxError(const rotlab::Vec3& v, const V3& t) {
  double e = 0;
  for (int i = 0; i < 3; ++i) e = std::fmax(e, double(fabsq(Q(v[i]) - t[i])));
  return std::isfinite(v.x + v.y + v.z) ? e : NAN;
}
inline double maxError(const rotlab::Quat& q, const Qt& t) {
  const double e = double(fmaxq(fmaxq(fabsq(q.w - t.w), fabsq(q.x - t.x)), fmaxq(fabsq(q.y - t.y), fabsq(q.z - t.z))));
  return std::isfinite(q.w + q.x + q.y + q.z) ? e : NAN;
}
// q and -q are the same rotation.
inline double maxErrorEitherSign(const rotlab::Quat& q, const Qt& t) {
  return std::fmin(maxError(q, t), maxError(q, neg(t)));
}
inline double maxErrorEitherSign(const rotlab::Vec3& v, const V3& t) {
  return std::fmin(maxError(v, t), maxError(v, scale(t, -1)));
}

// ---- random inputs ---------------------------------------------------------

class Rng {
 public:
  explicit Rng(unsigned long long seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  double normal() { return std::normal_distribution<double>(0, 1)(gen_); }
  // Uniform on the sphere / on rotations (normalised Gaussians), in quad.
  V3 unitVector() { return normalize(V3{{normal(), normal(), normal()}}); }
  Qt unitQuat() { return normalize(Qt{normal(), normal(), normal(), normal()}); }
  // A unit vector perpendicular to u.
  V3 perpendicularTo(const V3& u) {
    const V3 r = unitVector();
    return normalize(add(r, scale(u, -dot(r, u))));
  }
  std::mt19937_64& engine() { return gen_; }

 private:
  std::mt19937_64 gen_;
};

}  // namespace ref
