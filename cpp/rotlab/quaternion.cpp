#include "quaternion.hpp"

#include <cmath>

#include "kernels.hpp"
#include "scaling.hpp"

namespace rotlab {

double norm(const Quat& q) {
  const double a[4] = {q.w, q.x, q.y, q.z};
  return norm4(a);
}

Quat normalized(const Quat& q) {
  double a[4] = {q.w, q.x, q.y, q.z};
  unitInPlace(a, 4);
  return Quat(a[0], a[1], a[2], a[3]);
}

Quat canonical(const Quat& q) { return kernel::toQuat(kernel::canonical(kernel::fromQuat(q))); }

Quat multiply(const Quat& a, const Quat& b) { return a * b; }

Quat conjugate(const Quat& q) { return Quat(q.w, -q.x, -q.y, -q.z); }

Quat inverse(const Quat& q) {
  // With q = 2^e p (exact), q* / |q|^2 = 2^-e p* / |p|^2, and |p|^2 is near 1:
  // it overflows only when the answer does.
  Quat p = q;
  const int e = scaling::exponent(&p.x, 4);
  scaling::scale(&p.x, 4, e);
  const double k = std::ldexp(1 / scaling::sumOfSquares(&p.x, 4), -e);
  return Quat(p.w * k, -p.x * k, -p.y * k, -p.z * k);
}

namespace {

// q itself, or normalised outside the normal range of |q|^2 (where the
// kernels' 2 / |q|^2 would overflow or lose digits).
kernel::Q4<double> usable(const Quat& q0) {
  const kernel::Q4<double> q = kernel::fromQuat(q0);
  return kernel::normalRange(kernel::sumSquares(q)) ? q : kernel::fromQuat(normalized(q0));
}

}  // namespace

Mat3 matrixFromQuat(const Quat& q) {
  double m[9];
  kernel::matrixFromQuat(usable(q), m);
  return fromRowMajor(m);
}

Quat quatFromMatrix(const Mat3& m) {
  double e[9];
  kernel::toRowMajor(m, e);
  return canonical(normalized(kernel::toQuat(kernel::pivotQuat(e))));
}

void quatOfMatrixDD(const Mat3& m, dd::DD q[4]) {
  using dd::DD;
  auto r = [&](int i, int j) { return at(m, i, j); };
  const double d[3] = {r(0, 0), r(1, 1), r(2, 2)};
  // The pivot as kernel::pivotQuat chooses it: 0 the trace, 1 + n m_nn.
  bool cases[4];
  kernel::pivotCases(d[0], d[1], d[2], cases);
  int n = 0;
  while (!cases[n]) ++n;
  // 4 q_n^2 = 1 +- m00 +- m11 +- m22, summed without rounding (to 2^-106).
  DD rr = {1, 0};
  for (int i = 0; i < 3; ++i) rr = dd::add(rr, {n == 0 || n == i + 1 ? d[i] : -d[i], 0});
  const DD root = dd::sqrt(rr), s = dd::div({0.5, 0}, root);
  q[n] = dd::mul(root, 0.5);
  // The others from the sums and differences of opposite entries (exact in
  // double-double), times 1 / (4 q_n).
  auto pair = [&](int i, int j, double sign) { return dd::mul(dd::twoSum(r(i, j), sign * r(j, i)), s); };
  const DD sx = pair(2, 1, -1), sy = pair(0, 2, -1), sz = pair(1, 0, -1);
  const DD xy = pair(0, 1, 1), xz = pair(0, 2, 1), yz = pair(1, 2, 1);
  if (n == 0) q[1] = sx, q[2] = sy, q[3] = sz;
  if (n == 1) q[0] = sx, q[2] = xy, q[3] = xz;
  if (n == 2) q[0] = sy, q[1] = xy, q[3] = yz;
  if (n == 3) q[0] = sz, q[1] = xz, q[2] = yz;
  // canonical(): w >= 0, and at w = 0 the first non-zero of x, y, z positive.
  bool flip = q[0].hi < 0;
  if (q[0].hi == 0)
    for (int i = 1; i < 4; ++i)
      if (q[i].hi != 0) {
        flip = q[i].hi < 0;
        break;
      }
  if (flip)
    for (int i = 0; i < 4; ++i) q[i] = {-q[i].hi, -q[i].lo};
}

Vec3 rotateVector(const Quat& q, const Vec3& v) {
  const kernel::V3<double> r = kernel::rotate(usable(q), {v.x, v.y, v.z});
  return Vec3(r.x, r.y, r.z);
}

Vec3 objectToWorld(const Quat& r, const Vec3& t, const Vec3& p) { return rotateVector(r, p) + t; }

Vec3 worldToObject(const Quat& r, const Vec3& t, const Vec3& p) { return rotateVector(conjugate(r), p - t); }

}  // namespace rotlab
