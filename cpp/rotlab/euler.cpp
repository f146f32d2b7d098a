#include "euler.hpp"

#include <cmath>

#include "atan2.hpp"
#include "kernels.hpp"
#include "quaternion.hpp"
#include "scaling.hpp"

namespace rotlab {

namespace {

using dd::DD;

// Every angle is atan2 correctly rounded, by Ziv's method (atan2.hpp):
// the fast path decides all but about 1 call in 1700 (measured on random
// arguments), the double-double atan2 the rest; or (Rounding::SlowAtan2Only)
// the double-double atan2 alone.
double atan2Rounded(DD y, DD x, Rounding rounding) {
  return rounding == Rounding::Ziv ? dd::atan2Rounded(y, x) : dd::atan2(y, x).hi;
}
double atan2Rounded(double y, double x, Rounding rounding) { return atan2Rounded(DD{y, 0}, DD{x, 0}, rounding); }

// Ziv's first step, if the rounding takes it (its second: dd::atan2Rounded
// of its result).
ROTLAB_DD_INLINE bool atan2Fast(DD y, DD x, Rounding rounding, dd::Approx& out) {
  return rounding == Rounding::Ziv && dd::atan2Fast(y, x, out);
}

// Complex numbers in double-double: the quaternion path's P and Q and
// their products, rounded only once, in the atan2.
struct Complex {
  dd::DD re, im;
};
dd::DD neg(dd::DD a) { return {-a.hi, -a.lo}; }
dd::DD sub(dd::DD a, dd::DD b) { return dd::add(a, neg(b)); }
Complex mul(Complex a, Complex b) {
  return {sub(dd::mul(a.re, b.re), dd::mul(a.im, b.im)), dd::add(dd::mul(a.re, b.im), dd::mul(a.im, b.re))};
}
Complex conj(Complex a) { return {a.re, neg(a.im)}; }
double arg(Complex a, Rounding rounding) { return atan2Rounded(a.im, a.re, rounding); }
ROTLAB_DD_INLINE dd::DD norm2(Complex a) { return dd::add(dd::mul(a.re, a.re), dd::mul(a.im, a.im)); }
ROTLAB_DD_INLINE dd::DD abs(Complex a) { return dd::sqrt(norm2(a)); }

// arg(x y) (sign +1) or arg(x conj y) (sign -1) in (-pi, pi]: arg x + sign
// arg y from the fast atan2s when the rounding test decides the sum (away
// from +-pi, where the wrap could go either way), the product's arg
// otherwise; the same double either way (but for hard cases).
double argOfProduct(Complex x, Complex y, double sign, bool fast, const dd::Approx& ax, const dd::Approx& ay,
                    Rounding rounding) {
  double out;
  if (fast) {
    const dd::Approx s = dd::wrapAngle(dd::sum(ax, {sign * ay.hi, sign * ay.lo, ay.err}));
    if (std::fabs(s.hi) < 3.14159 && dd::rounded(s, out)) return out;
  }
  return arg(mul(x, sign > 0 ? y : conj(y)), rounding);
}

// The distance from lock, atan2(vanishing part, other part) in [0, pi/2]:
// a few ulps are plenty for a distance (musl's atan, kernels.hpp).
ROTLAB_DD_INLINE double lockDistanceOf(double vanishing, double other) {
  return kernel::atan2OrLibm(std::fabs(vanishing), std::fabs(other));
}

// (-pi, pi]: atan2 may return -pi, and negating an angle may make one.
double wrap(double a) { return (a <= -kPi ? a + 2 * kPi : a) + 0.0; }

// +1 when (i, j, k) is a cyclic order of (x, y, z), -1 otherwise.
int parity(int i, int j, int k) { return (i - j) * (j - k) * (k - i) / 2; }

// The axes in the order they are applied to the object's own frame.
void intrinsicOrder(const EulerSeq& s, int out[3]) {
  for (int n = 0; n < 3; ++n) out[n] = s.intrinsic ? s.axes[n] : s.axes[2 - n];
}

Vec3 intrinsicAngles(const EulerSeq& s, const Vec3& a) { return s.intrinsic ? a : Vec3(a.z, a.y, a.x); }

// A 3x3 matrix in double-double (doubledouble.hpp).
struct MatDD {
  dd::DD e[3][3];
};

// R_axis(angle) with cos in double-double: 1 - 2 sin^2(angle / 2) while
// cos >= 1/2 (next to 0 that keeps every digit of the small 1 - cos, which
// cos rounded to an ulp of 1 would lose), -1 + 2 cos^2(angle / 2) while
// cos <= -1/2 (the same next to pi), cos itself between.
MatDD elementary(int axis, double angle) {
  double s, c, h, g;
  kernel::sincosOrLibm(angle, s, c);
  kernel::sincosOrLibm(0.5 * angle, h, g);
  const dd::DD hh = dd::twoProd(h, h), gg = dd::twoProd(g, g);
  const dd::DD cos = c >= 0.5    ? dd::add({1, 0}, {-2 * hh.hi, -2 * hh.lo})
                     : c <= -0.5 ? dd::add({-1, 0}, {2 * gg.hi, 2 * gg.lo})
                                 : dd::DD{c, 0};
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  MatDD m{};
  m.e[axis][axis] = {1, 0};
  m.e[j][j] = m.e[k][k] = cos;
  m.e[k][j] = {s, 0};
  m.e[j][k] = {-s, 0};
  return m;
}

MatDD multiply(const MatDD& a, const MatDD& b) {
  MatDD m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m.e[i][j] = dd::add(m.e[i][j], dd::mul(a.e[i][k], b.e[k][j]));
  return m;
}

double component(const Quat& q, int axis) { return axis == 0 ? q.x : axis == 1 ? q.y : q.z; }

// Every formula below is invariant under a positive scale of q, so q is not
// normalised (rounding its components would be amplified near gimbal lock);
// outside the normal range it is scaled by a power of two (exact) against
// overflow and underflow.
Quat scaledToUnitRange(Quat q) {
  if (!scaling::safe(scaling::sumOfSquares(&q.x, 4))) scaling::scale(&q.x, 4, scaling::exponent(&q.x, 4));
  return q;
}

// The contract's result from intrinsic angles (a, b, c): wrapped into
// (-pi, pi], reversed for an extrinsic sequence, with the lock flag.
EulerAngles result(const EulerSeq& seq, double a, double b, double c, double lockDistance) {
  a = wrap(a);
  c = wrap(c);
  b += 0.0;
  return {seq.intrinsic ? Vec3(a, b, c) : Vec3(c, b, a), lockDistance <= kGimbalLockTolerance, lockDistance};
}

// The middle angle at gimbal lock. With the third angle returned as 0 (the
// contract), the rotation left to match is R_i(a) R_j(b) (intrinsic) or
// R_j(b) R_k(c) (extrinsic: the intrinsic first angle is 0), and no b
// reproduces m exactly; the b of m itself misses by up to twice its distance
// from lock. The b that makes row i (intrinsic) or column k, column i for
// proper sequences (extrinsic), of that product nearest to m's is
//   Tait-Bryan  b = atan2(e R_ik, R_ii) intrinsic, atan2(e R_ik, R_kk) extrinsic
//   proper      b = atan2(e R_ik, R_ii) intrinsic, atan2(-e R_ki, R_ii) extrinsic,
// kept in the contract's range, [-pi/2, pi/2] (cosine part >= 0) or [0, pi]
// (sine part >= 0). At 1e-10 from lock the rotation's error falls from up to
// 1e-10 to 5e-11 |sin| of the dropped third angle (half the angle between).
// For a rotation it lies between m's own b and lock; a matrix accepted as a
// rotation but off it by up to 1e-6 could move it out of the lock band, and
// then m's own b (the lock's condition, and the flag's) is kept.
double lockedMiddleAngle(const EulerSeq& seq, double b, dd::DD sine, dd::DD cosine) {
  const bool proper = seq.proper();
  // Kept in range; a -0 part made +0, so that atan2 gives 0 and pi, never -pi.
  if (proper && !(sine.hi > 0)) sine = {0, 0};
  if (!proper && !(cosine.hi > 0)) cosine = {0, 0};
  const double fitted = dd::atan2(sine, cosine).hi;
  return distanceFromGimbalLock(seq, fitted) <= kGimbalLockTolerance ? fitted : b;
}

}  // namespace

std::string EulerSeq::name() const {
  std::string s;
  for (int a : axes) s += static_cast<char>((intrinsic ? 'X' : 'x') + a);
  return s;
}

std::optional<EulerSeq> parseEulerSeq(std::string_view s) {
  if (s.size() != 3) return std::nullopt;
  const bool upper = s[0] >= 'X' && s[0] <= 'Z';
  const char base = upper ? 'X' : 'x';
  EulerSeq seq{{0, 0, 0}, upper};
  for (int n = 0; n < 3; ++n) {
    const int a = s[n] - base;
    if (a < 0 || a > 2) return std::nullopt;
    seq.axes[n] = a;
  }
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) return std::nullopt;
  return seq;
}

// The product of the three elementary rotations in double-double, each
// entry rounded once: the only other errors are those of the sines and
// cosines (next to the identity, of 1 - cos as 2 sin^2 of the half angle).
Mat3 matrixFromEuler(const EulerSeq& seq, const Vec3& angles) {
  int ax[3];
  intrinsicOrder(seq, ax);
  const Vec3 a = intrinsicAngles(seq, angles);
  const MatDD p = multiply(multiply(elementary(ax[0], a.x), elementary(ax[1], a.y)), elementary(ax[2], a.z));
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) at(m, i, j) = p.e[i][j].hi + 0.0;
  return m;
}

Quat quatFromEuler(const EulerSeq& seq, const Vec3& angles) {
  int ax[3];
  intrinsicOrder(seq, ax);
  const Vec3 a = intrinsicAngles(seq, angles);
  const double angle[3] = {a.x, a.y, a.z};
  kernel::Q4<double> q;
  kernel::quatFromEuler(ax, angle, q);
  return kernel::toQuat(q);
}

double distanceFromGimbalLock(const EulerSeq& seq, double b) {
  return seq.proper() ? std::fmin(b, kPi - b) : 0.5 * kPi - std::fabs(b);
}

char axisLetter(const EulerSeq& seq, int index) { return seq.name()[index]; }

// For q = q_i(a) q_j(b) q_k(c), let e be the parity of (i, j, k) (k the
// remaining axis for proper sequences). Multiplying out gives two complex
// numbers P and Q whose arguments are half the sum and half the difference of
// a and c, and whose lengths are cos and sin of half the "proper" middle
// angle beta (beta = b for proper sequences, b + pi/2 for Tait-Bryan):
//   proper:      P = w + i q_i,               Q = q_j + i e q_k
//                arg P = (a + c)/2,            arg Q = (a - c)/2
//   Tait-Bryan:  P = (w - q_j) + i(q_i - e q_k), Q = (w + q_j) + i(q_i + e q_k)
//                arg P = (a - e c)/2,          arg Q = (a + e c)/2
// So a = arg(PQ) and c = arg(P conj Q) (proper) or e arg(Q conj P)
// (Tait-Bryan): one atan2 each, already in (-pi, pi]. At gimbal lock one of P
// and Q vanishes and only the other's argument is defined; the distance from
// lock is 2 atan2 of the shorter length over the longer.
namespace {

struct QuatParts {
  int i, j, k;
  double e;
  Complex p, r;  // P and Q
  dd::DD twice;  // 2 (w q_j + e q_i q_k) = |q|^2 sin b / 2 (Tait-Bryan)
};

QuatParts quatParts(const Quat& q0, const EulerSeq& seq) {
  const Quat q = scaledToUnitRange(q0);
  int ax[3];
  intrinsicOrder(seq, ax);
  QuatParts s;
  s.i = ax[0], s.j = ax[1], s.k = seq.proper() ? 3 - s.i - s.j : ax[2];
  s.e = parity(s.i, s.j, s.k);
  const double w = q.w, qi = component(q, s.i), qj = component(q, s.j), qk = s.e * component(q, s.k);
  // sin b = 2 (w q_j + e q_i q_k) (Tait-Bryan): full relative precision near
  // b = 0; cos b = |P||Q| near b = +-pi/2.
  s.twice = dd::mul(dd::add(dd::twoProd(w, qj), dd::twoProd(qi, qk)), 2.0);
  if (seq.proper()) {
    s.p = {{w, 0}, {qi, 0}};
    s.r = {{qj, 0}, {qk, 0}};
  } else {
    // Sums and differences held exactly.
    s.p = {dd::twoSum(w, -qj), dd::twoSum(qi, -qk)};
    s.r = {dd::twoSum(w, qj), dd::twoSum(qi, qk)};
  }
  return s;
}

// Within kZeroThirdAngleDistance of lock: the sum or difference that is
// still defined goes into the angle that is kept; the one returned as 0 is
// the contract's third, which for an extrinsic sequence is the intrinsic
// first. The middle angle is lockedMiddleAngle's, from q (times |q|^2), each
// part a product with the factor that vanished, so an exactly locked q gives
// b exactly singular: Tait-Bryan e R_ik = 2 (w q_j + q_i e q_k),
// R_ii = Re(P conj Q), R_kk = Re(P Q); proper e R_ik = 2 Re(conj(P) Q),
// -e R_ki = 2 Re(P Q), R_ii = |P|^2 - |Q|^2.
void lockedFromQuat(const EulerSeq& seq, const QuatParts& s, Rounding rounding, double& a, double& b, double& c) {
  // Which of P, Q vanished: Q when beta is near 0.
  const bool qVanished = seq.proper() ? b < 0.5 * kPi : b < 0;
  const double pp = arg(mul(s.p, s.p), rounding), rr = arg(mul(s.r, s.r), rounding);
  if (seq.intrinsic) {
    a = qVanished ? pp : rr;
    c = 0;
  } else {
    a = 0;
    c = seq.proper() ? (qVanished ? pp : -rr) : s.e * (qVanished ? -pp : rr);
  }
  if (seq.proper()) {
    const Complex pr = seq.intrinsic ? mul(conj(s.p), s.r) : mul(s.p, s.r);
    b = lockedMiddleAngle(seq, b, dd::mul(pr.re, 2.0), sub(norm2(s.p), norm2(s.r)));
  } else {
    b = lockedMiddleAngle(seq, b, s.twice, (seq.intrinsic ? mul(s.p, conj(s.r)) : mul(s.p, s.r)).re);
  }
}

}  // namespace

EulerAngles eulerFromQuat(const Quat& q, const EulerSeq& seq, Rounding rounding) {
  const QuatParts s = quatParts(q, seq);
  const dd::DD np = abs(s.p), nr = abs(s.r);
  const double delta = 2 * lockDistanceOf(np.hi < nr.hi ? np.hi : nr.hi, np.hi < nr.hi ? nr.hi : np.hi);
  const bool proper = seq.proper();
  const dd::DD by = proper ? nr : s.twice, bx = proper ? np : dd::mul(np, nr);
  // Ziv's first step for the middle angle and for arg P and arg Q together
  // (atan2.hpp); arg(PQ) = arg P + arg Q and arg(P conj Q) = arg P - arg Q
  // give the other two angles (argOfProduct).
  dd::Approx fb, ap, ar;
  const bool fastB = atan2Fast(by, bx, rounding, fb);
  const bool fastP = atan2Fast(s.p.im, s.p.re, rounding, ap);
  const bool fastR = atan2Fast(s.r.im, s.r.re, rounding, ar);
  double a, c, b = (proper ? 2 : 1) * dd::atan2Rounded(fastB, fb, by, bx);
  if (delta <= kZeroThirdAngleDistance) {
    lockedFromQuat(seq, s, rounding, a, b, c);
  } else {
    const bool fast = fastP && fastR;
    a = argOfProduct(s.p, s.r, 1, fast, ap, ar, rounding);
    c = proper ? argOfProduct(s.p, s.r, -1, fast, ap, ar, rounding)
               : s.e * argOfProduct(s.r, s.p, -1, fast, ar, ap, rounding);
  }
  return result(seq, a, b, c, delta);
}

namespace {

// Within this of lock the combination of first and third angle that lock
// keeps comes from the 2x2 block. Farther out the direct a and c reproduce m
// as well, and each is closer to its own exact value.
constexpr double kNearLockCombination = 0.01;

// Replaces a by the one that gives the combination, a + c or a - c, that the
// 2x2 block (rows and columns j, k) determines well. Near lock a and c are
// each only known to about eps / delta when m's small entries carry absolute
// rather than relative errors (a matrix computed in double), but that
// combination is known to eps. In the axes relabelled to (i, j, k) the matrix
// is Rx(A) Ry(B) Rz(C) (Tait-Bryan) or Rx(A) Ry(B) Rx(C) (proper) with
// (A, B, C) = e (a, b, c), and
//   Tait-Bryan  M10 + M21 = (1 + sin B) sin(A + C), M11 - M20 = (1 + sin B) cos(A + C),
//               M21 - M10 = (1 - sin B) sin(A - C), M11 + M20 = (1 - sin B) cos(A - C);
//   proper      M21 - M12 = (1 + cos B) sin(A + C), M11 + M22 = (1 + cos B) cos(A + C),
//               M21 + M12 = (1 - cos B) sin(A - C), M11 - M22 = (1 - cos B) cos(A - C);
// the factor that is near 2 says which one to use. The combination stays in
// double-double until a = combination -+ c (c the direct one, as returned)
// is wrapped and rounded, once: a + c or a - c is then off by half an ulp of
// a at most.
void fixCombination(const Mat3& m, const EulerSeq& seq, int i, int j, int k, double e, double b, double& a, double c) {
  const int ax[3] = {i, j, k};
  auto M = [&](int p, int q) { return at(m, ax[p], ax[q]); };
  const bool isSum = seq.proper() ? b < 0.5 * kPi : e * b > 0;
  DD y, x;
  if (seq.proper()) {
    y = isSum ? dd::twoSum(M(2, 1), -M(1, 2)) : dd::twoSum(M(2, 1), M(1, 2));
    x = isSum ? dd::twoSum(M(1, 1), M(2, 2)) : dd::twoSum(M(1, 1), -M(2, 2));
  } else {
    y = isSum ? dd::twoSum(M(1, 0), M(2, 1)) : dd::twoSum(M(2, 1), -M(1, 0));
    x = isSum ? dd::twoSum(M(1, 1), -M(2, 0)) : dd::twoSum(M(1, 1), M(2, 0));
  }
  const DD combination = dd::mul(dd::atan2(y, x), e);
  DD first = dd::add(combination, {isSum ? -c : c, 0});
  // Into [-pi, pi] (result() makes a rounded -pi pi).
  if (first.hi > kPi)
    first = dd::add(first, {-2 * dd::kPi.hi, -2 * dd::kPi.lo});
  else if (first.hi < -kPi)
    first = dd::add(first, {2 * dd::kPi.hi, 2 * dd::kPi.lo});
  a = first.hi;
}

// Within kZeroThirdAngleDistance of lock the rotation is taken as
// R_i(a') R_j(b) (intrinsic, third angle 0), whose column j is
// cos a' e_j + e sin a' e_k; or R_j(b) R_k(c') (extrinsic: the intrinsic
// first angle is 0), whose row j gives c'. The middle angle is
// lockedMiddleAngle's.
void lockedFromMatrix(const Mat3& m, const EulerSeq& seq, int i, int j, int k, double e, Rounding rounding, double& a,
                      double& b, double& c) {
  auto r = [&](int row, int col) { return at(m, row, col); };
  if (seq.intrinsic) {
    a = atan2Rounded(e * r(k, j), r(j, j), rounding);
    c = 0;
  } else {
    a = 0;
    c = seq.proper() ? atan2Rounded(-e * r(j, k), r(j, j), rounding) : atan2Rounded(e * r(j, i), r(j, j), rounding);
  }
  if (seq.proper())
    b = lockedMiddleAngle(seq, b, {seq.intrinsic ? e * r(i, k) : -e * r(k, i), 0}, {r(i, i), 0});
  else
    b = lockedMiddleAngle(seq, b, {e * r(i, k), 0}, {seq.intrinsic ? r(i, i) : r(k, k), 0});
}

}  // namespace

// Straight from the entries, one atan2 each (the general form of Shoemake's
// Graphics Gems IV extraction): each angle's sine and cosine parts are matrix
// entries as given, so nothing computed on the way (such as a quaternion's
// w - q_j, which cancels near gimbal lock) can be amplified. With intrinsic
// axes (i, j, k) of parity e:
//   Tait-Bryan  R_ik = e sin b;  R_jk = -e sin a cos b, R_kk = cos a cos b;
//               R_ij = -e cos b sin c, R_ii = cos b cos c
//   proper      R_ii = cos b;  R_ji = sin a sin b, R_ki = -e cos a sin b;
//               R_ij = sin b sin c, R_ik = e sin b cos c
// The part of b that vanishes at lock (cos b, sin b) is the length of the two
// entries beside b's other part, and gives the distance from lock.
EulerAngles eulerFromMatrix(const Mat3& m, const EulerSeq& seq, Rounding rounding) {
  int ax[3];
  intrinsicOrder(seq, ax);
  const bool proper = seq.proper();
  const int i = ax[0], j = ax[1], k = proper ? 3 - i - j : ax[2];
  const double e = parity(i, j, k);
  auto r = [&](int row, int col) { return at(m, row, col); };

  // Each angle's sine part y and cosine part x.
  const DD vanishing = proper ? dd::length(r(j, i), r(k, i)) : dd::length(r(i, i), r(i, j));
  const double other = proper ? r(i, i) : e * r(i, k);
  const DD by = proper ? vanishing : DD{other, 0}, bx = proper ? DD{other, 0} : vanishing;
  const DD ay = {proper ? r(j, i) : -e * r(j, k), 0}, axc = {proper ? -e * r(k, i) : r(k, k), 0};
  const DD cy = {proper ? r(i, j) : -e * r(i, j), 0}, cx = {proper ? e * r(i, k) : r(i, i), 0};
  const double delta = lockDistanceOf(vanishing.hi, other);
  // Ziv's first step for the three angles together, then each one's test
  // (atan2.hpp).
  dd::Approx fa, fb, fc;
  const bool fastA = atan2Fast(ay, axc, rounding, fa);
  const bool fastB = atan2Fast(by, bx, rounding, fb);
  const bool fastC = atan2Fast(cy, cx, rounding, fc);
  double a, b = dd::atan2Rounded(fastB, fb, by, bx), c;
  if (delta <= kZeroThirdAngleDistance) {
    lockedFromMatrix(m, seq, i, j, k, e, rounding, a, b, c);
  } else {
    a = dd::atan2Rounded(fastA, fa, ay, axc);
    c = dd::atan2Rounded(fastC, fc, cy, cx);
    if (delta < kNearLockCombination) fixCombination(m, seq, i, j, k, e, b, a, wrap(c));
  }
  return result(seq, a, b, c, delta);
}

}  // namespace rotlab
