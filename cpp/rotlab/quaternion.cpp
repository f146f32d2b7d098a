#include "quaternion.hpp"

#include <cmath>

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

Quat canonical(const Quat& q) {
  bool flip = q.w < 0;
  if (q.w == 0) flip = q.x < 0 || (q.x == 0 && (q.y < 0 || (q.y == 0 && q.z < 0)));
  // Adding +0 turns a -0 into +0 and leaves every other value alone.
  if (flip) return Quat(-q.w + 0.0, -q.x + 0.0, -q.y + 0.0, -q.z + 0.0);
  return Quat(q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0);
}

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

Mat3 matrixFromQuat(const Quat& q0) {
  // R = I + s (...) with s = 2 / |q|^2 needs no normalised q: dividing q by
  // its length first would only add a rounding to every component. Outside
  // the normal range of |q|^2, normalise first.
  const Quat q = scaling::safe(scaling::sumOfSquares(&q0.x, 4)) ? q0 : normalized(q0);
  const double s = 2 / (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat3 m;
  at(m, 0, 0) = 1 - s * (yy + zz);
  at(m, 0, 1) = s * (xy - wz);
  at(m, 0, 2) = s * (xz + wy);
  at(m, 1, 0) = s * (xy + wz);
  at(m, 1, 1) = 1 - s * (xx + zz);
  at(m, 1, 2) = s * (yz - wx);
  at(m, 2, 0) = s * (xz - wy);
  at(m, 2, 1) = s * (yz + wx);
  at(m, 2, 2) = 1 - s * (xx + yy);
  return m;
}

Quat quatFromMatrix(const Mat3& m) {
  const double m00 = at(m, 0, 0), m11 = at(m, 1, 1), m22 = at(m, 2, 2);
  const double trace = m00 + m11 + m22;
  double w, x, y, z;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const double r = std::sqrt(1 + trace), s = 0.5 / r;
    w = 0.5 * r;
    x = (at(m, 2, 1) - at(m, 1, 2)) * s;
    y = (at(m, 0, 2) - at(m, 2, 0)) * s;
    z = (at(m, 1, 0) - at(m, 0, 1)) * s;
  } else if (m00 >= m11 && m00 >= m22) {
    const double r = std::sqrt(1 + m00 - m11 - m22), s = 0.5 / r;
    x = 0.5 * r;
    w = (at(m, 2, 1) - at(m, 1, 2)) * s;
    y = (at(m, 0, 1) + at(m, 1, 0)) * s;
    z = (at(m, 0, 2) + at(m, 2, 0)) * s;
  } else if (m11 >= m22) {
    const double r = std::sqrt(1 - m00 + m11 - m22), s = 0.5 / r;
    y = 0.5 * r;
    w = (at(m, 0, 2) - at(m, 2, 0)) * s;
    x = (at(m, 0, 1) + at(m, 1, 0)) * s;
    z = (at(m, 1, 2) + at(m, 2, 1)) * s;
  } else {
    const double r = std::sqrt(1 - m00 - m11 + m22), s = 0.5 / r;
    z = 0.5 * r;
    w = (at(m, 1, 0) - at(m, 0, 1)) * s;
    x = (at(m, 0, 2) + at(m, 2, 0)) * s;
    y = (at(m, 1, 2) + at(m, 2, 1)) * s;
  }
  return canonical(normalized(Quat(w, x, y, z)));
}

Vec3 rotateVector(const Quat& q, const Vec3& v) {
  // Through the matrix: each component is then one dot product of v with a
  // row that is accurate to an ulp or two, about half the error of the
  // nested cross products v + 2w (u x v) + 2 u x (u x v).
  return matrixFromQuat(q) * v;
}

Vec3 objectToWorld(const Quat& r, const Vec3& t, const Vec3& p) { return rotateVector(r, p) + t; }

Vec3 worldToObject(const Quat& r, const Vec3& t, const Vec3& p) { return rotateVector(conjugate(r), p - t); }

}  // namespace rotlab
