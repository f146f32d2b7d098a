#include "check.hpp"

#include <cmath>
#include <string>

#include "rotlab/quaternion.hpp"
#include "rotlab/vector.hpp"

namespace rotlab::api {

namespace {

std::string component(const char* name, int i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

}  // namespace

void Check::fail(Message m) {
  if (ok()) error_ = std::move(m);
}

Check& Check::notFinite(const double*, int, const char* name) {
  fail(msg::notFinite(function_, name));
  return *this;
}

Check& Check::notFinite(const Vec3& v, const char* name) {
  for (int i = 0; i < 3; ++i)
    if (!allFinite(v[i])) fail(msg::notFinite(function_, component(name, i)));
  return *this;
}

Check& Check::notFinite(const Quat& q, const char* name) {
  const double parts[] = {q.w, q.x, q.y, q.z};
  for (int i = 0; i < 4; ++i)
    if (!allFinite(parts[i])) fail(msg::notFinite(function_, std::string(name) + "." + "wxyz"[i]));
  return *this;
}

Check& Check::notFinite(const Mat3& m, const char* name) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!allFinite(at(m, i, j))) fail(msg::notFinite(function_, component(name, i) + "[" + std::to_string(j) + "]"));
  return *this;
}

Check& Check::rotation(const Quat& q, const char* name) {
  finite(q, name);
  if (ok() && q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) fail(msg::zeroQuaternion(function_, name));
  return *this;
}

Check& Check::direction(const Vec3& v, const char* name) {
  finite(v, name);
  if (ok() && v.x == 0 && v.y == 0 && v.z == 0) fail(msg::zeroDirection(function_, name));
  return *this;
}

Check& Check::rotation(const Mat3& m, const char* name) {
  finite(m, name);
  if (!ok()) return *this;
  const MatrixCheck c = checkMatrix(m);
  if (!(c.orthogonalityError <= kRotationTolerance) || !(c.determinant > 0))
    fail(msg::notARotation(function_, name, c.orthogonalityError, kRotationTolerance, c.determinant));
  return *this;
}

Check& Check::rotvec(const Vec3& v, const char* name) {
  finite(v, name);
  if (ok() && !std::isfinite(norm(v))) fail(msg::vectorTooLong(function_, name));
  return *this;
}

std::optional<EulerSeq> Check::seq(std::string_view s, const char* name) {
  auto seq = parseEulerSeq(s);
  if (!seq) fail(msg::unknownSequence(function_, name, s));
  return seq;
}

std::optional<Method> Check::method(std::string_view s, const char* name) {
  auto m = parseMethod(s);
  if (!m) fail(msg::unknownMethod(function_, name, s));
  return m;
}

std::optional<AngleUnit> Check::unit(std::string_view s, const char* name) {
  if (s == "deg") return AngleUnit::Deg;
  if (s == "rad") return AngleUnit::Rad;
  fail(msg::unknownUnit(function_, name, s));
  return std::nullopt;
}

}  // namespace rotlab::api
