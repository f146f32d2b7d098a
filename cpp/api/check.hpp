// Validation at the boundary, once: every public function checks its
// arguments here. A failure is a Message (rotlab/message.hpp) whose params
// name the function and the argument; the sentence is written in
// JavaScript. The math below this layer assumes valid input.
//
// Argument names are built only on failure: the checks cost a few
// comparisons on the success path of every call.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotlab/axis_angle.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/interpolation.hpp"
#include "rotlab/kernels.hpp"
#include "rotlab/lecture.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/messages.gen.hpp"
#include "rotlab/parse.hpp"
#include "rotlab/result.hpp"
#include "rotlab/rotvec_paths.hpp"
#include "rotlab/sequences.hpp"
#include "rotlab/vector.hpp"

namespace rotlab::api {

// x - x is 0 for every finite x and NaN otherwise: one comparison for a
// whole vector, and no call (std::isfinite is one in wasm's libc).
inline bool finite3(double a, double b, double c) { return (a - a) + (b - b) + (c - c) == 0; }
inline bool finite4(double a, double b, double c, double d) { return (a - a) + (b - b) + (c - c) + (d - d) == 0; }

// Clearly a rotation: ||m^T m - I||^2 a little below the tolerance squared
// (so that the square root checkMatrix takes cannot round across it) and
// det > 0, by the same kernels as checkMatrix. Only what is near the border
// or fails pays for the whole check.
inline bool clearlyRotation(const Mat3& m) {
  double e[9], g[6];
  kernel::toRowMajor(m, e);
  kernel::gram(e, g);
  constexpr double kClearly = kRotationTolerance * kRotationTolerance * (1 - 1e-9);
  return kernel::squaredDistanceFromIdentity(g) <= kClearly && kernel::det(e) > 0;
}

class Check {
 public:
  explicit Check(const char* function) : function_(function) {}

  // The checks are inline, a few comparisons for the common case (all is
  // well); the messages of what is wrong are made out of line (cold), so
  // that the checks stay small enough to inline into every function.
  Check& finite(double x, const char* name) {
    if (!(x - x == 0)) notFinite(name);
    return *this;
  }
  Check& finite(const Vec3& v, const char* name) {  // names v[0]..v[2]
    if (!finite3(v.x, v.y, v.z)) notFinite(v, name);
    return *this;
  }
  Check& finite(const Quat& q, const char* name) {  // names q.w..q.z
    if (!finite4(q.w, q.x, q.y, q.z)) notFinite(q, name);
    return *this;
  }
  Check& finite(const Mat3& m, const char* name) {  // names m[i][j], row-major
    if (!allFinite(m)) notFinite(m, name);
    return *this;
  }
  // Finite and non-zero (a quaternion that is not finite is not zero either).
  Check& rotation(const Quat& q, const char* name) {
    finite(q, name);
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) zeroQuaternion(name);
    return *this;
  }
  Check& direction(const Vec3& v, const char* name) {  // finite, non-zero
    finite(v, name);
    if (v.x == 0 && v.y == 0 && v.z == 0) zeroDirection(name);
    return *this;
  }
  Check& rotation(const Mat3& m, const char* name) {  // finite, a rotation
    finite(m, name);
    if (ok() && !clearlyRotation(m)) notClearlyRotation(m, name);
    return *this;
  }
  Check& rotvec(const Vec3& v, const char* name);  // finite, of finite length
  std::optional<EulerSeq> seq(std::string_view s, const char* name) {
    auto seq = parseEulerSeq(s);
    if (!seq) unknownSequence(s, name);
    return seq;
  }
  std::optional<Method> method(std::string_view s, const char* name);
  std::optional<AngleUnit> unit(std::string_view s, const char* name);
  // The first failure is kept; later ones are ignored.
  void fail(Message m) {
    if (ok()) error_ = std::move(m);
  }

  bool ok() const { return error_.code == Code::None; }
  const char* function() const { return function_; }

  // The value, or the first problem found; a result that overflowed is a
  // problem too.
  template <typename T>
  Result<T> result(const T& value) {
    if (!allFinite(value)) resultOverflow();
    return ok() ? Result<T>::of(value) : failure<T>();
  }
  // The Check is done with: its message moves into the result.
  template <typename T>
  Result<T> failure() {
    return Result<T>::fail(std::move(error_));
  }

 private:
  [[gnu::cold]] void notFinite(const char* name);
  [[gnu::cold]] void notFinite(const Vec3& v, const char* name);
  [[gnu::cold]] void notFinite(const Quat& q, const char* name);
  [[gnu::cold]] void notFinite(const Mat3& m, const char* name);
  [[gnu::cold]] void zeroQuaternion(const char* name);
  [[gnu::cold]] void zeroDirection(const char* name);
  // checkMatrix's rule, for what is not clearly a rotation.
  [[gnu::cold]] void notClearlyRotation(const Mat3& m, const char* name);
  [[gnu::cold]] void unknownSequence(std::string_view s, const char* name);
  [[gnu::cold]] void resultOverflow();

  static bool allFinite(double x) { return x - x == 0; }
  static bool allFinite(const Vec3& v) { return finite3(v.x, v.y, v.z); }
  static bool allFinite(const Quat& q) { return finite4(q.w, q.x, q.y, q.z); }
  static bool allFinite(const Mat3& m) { return allFinite(m[0]) && allFinite(m[1]) && allFinite(m[2]); }
  static bool allFinite(const EulerAngles& e) { return allFinite(e.angles); }
  static bool allFinite(const AxisAngle& a) { return allFinite(a.axis) && allFinite(a.angle); }
  // A finite matrix can have a determinant or an error beyond the double
  // range; checkMatrix then reports it as infinite rather than failing.
  static bool allFinite(const MatrixCheck&) { return true; }
  static bool allFinite(const Interpolated& i) { return allFinite(i.matrix) && allFinite(i.norm); }
  static bool allFinite(const RodriguesSteps& s) {
    return allFinite(s.parallel) && allFinite(s.turned) && allFinite(s.result);
  }
  template <typename T>
  static bool allFinite(const std::vector<T>& v) {
    for (const auto& x : v)
      if (!allFinite(x)) return false;
    return true;
  }
  static bool allFinite(const CurveSample& s) {
    return allFinite(s.at) && allFinite(s.point) && allFinite(s.angularSpeed) && allFinite(s.determinant);
  }
  static bool allFinite(const VectorInfo& v) {
    return allFinite(v.dot) && allFinite(v.cross) && allFinite(v.crossNorm) && allFinite(v.normA) &&
           allFinite(v.normB) && allFinite(v.angle) && allFinite(v.projection) && allFinite(v.rejection);
  }
  static bool allFinite(const SkewAxis& s) {
    return allFinite(s.skew) && allFinite(s.vector) && allFinite(s.sinAngle) && allFinite(s.cosAngle) &&
           allFinite(s.angle) && allFinite(s.axis);
  }
  static bool allFinite(const So3Log& l) { return allFinite(l.rotvec) && allFinite(l.hat); }
  static bool allFinite(const AngularVelocity& v) {
    return allFinite(v.world) && allFinite(v.body) && allFinite(v.angle);
  }
  static bool allFinite(const SwingTwist& s) {
    return allFinite(s.swing) && allFinite(s.twist) && allFinite(s.twistAngle) && allFinite(s.swingAngle);
  }
  static bool allFinite(const RotvecLerp& r) {
    return allFinite(r.componentWise) && allFinite(r.offset) && allFinite(r.apart);
  }
  static bool allFinite(const RotvecPath& p) {
    return allFinite(p.turned) && allFinite(p.speedMin) && allFinite(p.speedMax) && allFinite(p.points);
  }
  static bool allFinite(const RotvecPaths& p) {
    return allFinite(p.probe) && allFinite(p.componentWise) && allFinite(p.offset);
  }

  const char* function_;
  Message error_;
};

}  // namespace rotlab::api
