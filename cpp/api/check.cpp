#include "check.hpp"

#include <cmath>
#include <string>

#include "rotlab/quaternion.hpp"
#include "rotlab/vector.hpp"

namespace rotlab::api {

namespace {

std::string component(const char* name, int i) { return std::string(name) + "[" + std::to_string(i) + "]"; }
bool finite1(double x) { return x - x == 0; }

}  // namespace

// Each records the first failure only (fail()).

void Check::notFinite(const char* name) { fail(msg::notFinite(function_, name)); }

void Check::notFinite(const Vec3& v, const char* name) {
  for (int i = 0; i < 3; ++i)
    if (!finite1(v[i])) return fail(msg::notFinite(function_, component(name, i)));
}

void Check::notFinite(const Quat& q, const char* name) {
  const double parts[] = {q.w, q.x, q.y, q.z};
  for (int i = 0; i < 4; ++i)
    if (!finite1(parts[i])) return fail(msg::notFinite(function_, std::string(name) + "." + "wxyz"[i]));
}

void Check::notFinite(const Mat3& m, const char* name) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!finite1(at(m, i, j)))
        return fail(msg::notFinite(function_, component(name, i) + "[" + std::to_string(j) + "]"));
}

void Check::zeroQuaternion(const char* name) { fail(msg::zeroQuaternion(function_, name)); }

void Check::zeroDirection(const char* name) { fail(msg::zeroDirection(function_, name)); }

void Check::notClearlyRotation(const Mat3& m, const char* name) {
  const MatrixCheck c = checkMatrix(m);
  if (!(c.orthogonalityError <= kRotationTolerance) || !(c.determinant > 0))
    fail(msg::notARotation(function_, name, c.orthogonalityError, kRotationTolerance, c.determinant));
}

void Check::unknownSequence(std::string_view s, const char* name) { fail(msg::unknownSequence(function_, name, s)); }

void Check::resultOverflow() { fail(msg::resultOverflow(function_)); }

Check& Check::rotvec(const Vec3& v, const char* name) {
  finite(v, name);
  if (ok() && !std::isfinite(norm(v))) fail(msg::vectorTooLong(function_, name));
  return *this;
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
