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

class Check {
 public:
  explicit Check(const char* function) : function_(function) {}

  // The checks are inline for the common case (all is well); the names of
  // what is wrong are worked out out of line.
  Check& finite(double x, const char* name) { return x - x == 0 ? *this : notFinite(&x, 1, name); }
  Check& finite(const Vec3& v, const char* name) {  // names v[0]..v[2]
    return finite3(v.x, v.y, v.z) ? *this : notFinite(v, name);
  }
  Check& finite(const Quat& q, const char* name) {  // names q.w..q.z
    return finite4(q.w, q.x, q.y, q.z) ? *this : notFinite(q, name);
  }
  Check& finite(const Mat3& m, const char* name) {  // names m[i][j], row-major
    return allFinite(m) ? *this : notFinite(m, name);
  }
  Check& rotation(const Quat& q, const char* name);   // finite, non-zero
  Check& direction(const Vec3& v, const char* name);  // finite, non-zero
  Check& rotation(const Mat3& m, const char* name);   // finite, a rotation
  Check& rotvec(const Vec3& v, const char* name);     // finite, of finite length
  std::optional<EulerSeq> seq(std::string_view s, const char* name);
  std::optional<Method> method(std::string_view s, const char* name);
  std::optional<AngleUnit> unit(std::string_view s, const char* name);
  // The first failure is kept; later ones are ignored.
  void fail(Message m);

  bool ok() const { return error_.code == Code::None; }
  const char* function() const { return function_; }

  // The value, or the first problem found; a result that overflowed is a
  // problem too.
  template <typename T>
  Result<T> result(const T& value) {
    if (ok() && !allFinite(value)) fail(msg::resultOverflow(function_));
    return ok() ? Result<T>::of(value) : Result<T>::fail(error_);
  }
  template <typename T>
  Result<T> failure() {
    return Result<T>::fail(error_);
  }

 private:
  Check& notFinite(const double* x, int n, const char* name);
  Check& notFinite(const Vec3& v, const char* name);
  Check& notFinite(const Quat& q, const char* name);
  Check& notFinite(const Mat3& m, const char* name);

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
  static bool allFinite(const RodriguesSteps& s) { return allFinite(s.parallel) && allFinite(s.turned) && allFinite(s.result); }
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
    return allFinite(v.dot) && allFinite(v.cross) && allFinite(v.crossNorm) && allFinite(v.normA) && allFinite(v.normB) &&
           allFinite(v.angle) && allFinite(v.projection) && allFinite(v.rejection);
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
