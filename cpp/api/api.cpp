#include "api.hpp"

#include <cmath>

#include "check.hpp"
#include "rotlab/lie.hpp"
#include "rotlab/parse.hpp"
#include "rotlab/quaternion.hpp"
#include "rotlab/rotation_text.hpp"
#include "rotlab/vector.hpp"

namespace rotlab::api {

namespace rl = ::rotlab;

Result<Mat3> matrixFromQuat(const Quat& q) {
  Check c("matrixFromQuat");
  if (!c.rotation(q, "q").ok()) return c.failure<Mat3>();
  return c.result(rl::matrixFromQuat(q));
}

Result<Quat> quatFromMatrix(const Mat3& m) {
  Check c("quatFromMatrix");
  if (!c.rotation(m, "m").ok()) return c.failure<Quat>();
  return c.result(rl::quatFromMatrix(m));
}

Result<Mat3> matrixFromEuler(std::string_view seq, const Vec3& angles) {
  Check c("matrixFromEuler");
  const auto s = c.seq(seq, "seq");
  if (!c.finite(angles, "angles").ok()) return c.failure<Mat3>();
  return c.result(rl::matrixFromEuler(*s, angles));
}

Result<EulerAngles> eulerFromMatrix(const Mat3& m, std::string_view seq) {
  Check c("eulerFromMatrix");
  c.rotation(m, "m");
  const auto s = c.seq(seq, "seq");
  if (!c.ok()) return c.failure<EulerAngles>();
  return c.result(rl::eulerFromMatrix(m, *s));
}

Result<Quat> quatFromEuler(std::string_view seq, const Vec3& angles) {
  Check c("quatFromEuler");
  const auto s = c.seq(seq, "seq");
  if (!c.finite(angles, "angles").ok()) return c.failure<Quat>();
  return c.result(rl::quatFromEuler(*s, angles));
}

Result<EulerAngles> eulerFromQuat(const Quat& q, std::string_view seq) {
  Check c("eulerFromQuat");
  c.rotation(q, "q");
  const auto s = c.seq(seq, "seq");
  if (!c.ok()) return c.failure<EulerAngles>();
  return c.result(rl::eulerFromQuat(q, *s));
}

Result<Mat3> matrixFromAxisAngle(const Vec3& axis, double angle) {
  Check c("matrixFromAxisAngle");
  if (!c.direction(axis, "axis").finite(angle, "angle").ok()) return c.failure<Mat3>();
  return c.result(rl::matrixFromAxisAngle(axis, angle));
}

Result<AxisAngle> axisAngleFromMatrix(const Mat3& m) {
  Check c("axisAngleFromMatrix");
  if (!c.rotation(m, "m").ok()) return c.failure<AxisAngle>();
  return c.result(rl::axisAngleFromMatrix(m));
}

Result<Quat> quatFromAxisAngle(const Vec3& axis, double angle) {
  Check c("quatFromAxisAngle");
  if (!c.direction(axis, "axis").finite(angle, "angle").ok()) return c.failure<Quat>();
  return c.result(rl::quatFromAxisAngle(axis, angle));
}

Result<AxisAngle> axisAngleFromQuat(const Quat& q) {
  Check c("axisAngleFromQuat");
  if (!c.rotation(q, "q").ok()) return c.failure<AxisAngle>();
  return c.result(rl::axisAngleFromQuat(q));
}

Result<Quat> quatFromRotvec(const Vec3& v) {
  Check c("quatFromRotvec");
  if (!c.finite(v, "v").ok()) return c.failure<Quat>();
  return c.result(rl::quatFromRotvec(v));
}

Result<Vec3> rotvecFromQuat(const Quat& q) {
  Check c("rotvecFromQuat");
  if (!c.rotation(q, "q").ok()) return c.failure<Vec3>();
  return c.result(rl::rotvecFromQuat(q));
}

Result<Mat3> matrixFromRotvec(const Vec3& v) {
  Check c("matrixFromRotvec");
  if (!c.finite(v, "v").ok()) return c.failure<Mat3>();
  return c.result(rl::matrixFromRotvec(v));
}

Result<Vec3> rotvecFromMatrix(const Mat3& m) {
  Check c("rotvecFromMatrix");
  if (!c.rotation(m, "m").ok()) return c.failure<Vec3>();
  return c.result(rl::rotvecFromMatrix(m));
}

Result<Vec3> rotateVector(const Quat& q, const Vec3& v) {
  Check c("rotateVector");
  if (!c.rotation(q, "q").finite(v, "v").ok()) return c.failure<Vec3>();
  return c.result(rl::rotateVector(q, v));
}

Result<Quat> quatMultiply(const Quat& a, const Quat& b) {
  Check c("quatMultiply");
  if (!c.finite(a, "a").finite(b, "b").ok()) return c.failure<Quat>();
  return c.result(rl::multiply(a, b));
}

Result<Quat> quatConjugate(const Quat& q) {
  Check c("quatConjugate");
  if (!c.finite(q, "q").ok()) return c.failure<Quat>();
  return c.result(rl::conjugate(q));
}

Result<Quat> quatInverse(const Quat& q) {
  Check c("quatInverse");
  if (!c.rotation(q, "q").ok()) return c.failure<Quat>();
  return c.result(rl::inverse(q));
}

Result<Quat> quatNormalize(const Quat& q) {
  Check c("quatNormalize");
  if (!c.rotation(q, "q").ok()) return c.failure<Quat>();
  return c.result(rl::normalized(q));
}

Result<Quat> rotationBetween(const Vec3& a, const Vec3& b) {
  Check c("rotationBetween");
  if (!c.direction(a, "a").direction(b, "b").ok()) return c.failure<Quat>();
  return c.result(rl::rotationBetween(a, b));
}

Result<Vec3> rodrigues(const Vec3& axis, double angle, const Vec3& v) {
  Check c("rodrigues");
  if (!c.direction(axis, "axis").finite(angle, "angle").finite(v, "v").ok()) return c.failure<Vec3>();
  return c.result(rl::rodrigues(axis, angle, v));
}

Result<MatrixCheck> checkMatrix(const Mat3& m) {
  Check c("checkMatrix");
  if (!c.finite(m, "m").ok()) return c.failure<MatrixCheck>();
  return c.result(rl::checkMatrix(m));
}

Result<Mat3> nearestRotation(const Mat3& m) {
  Check c("nearestRotation");
  if (!c.finite(m, "m").ok()) return c.failure<Mat3>();
  return c.result(rl::nearestRotation(m));
}

Result<Quat> slerp(const Quat& q0, const Quat& q1, double t) {
  Check c("slerp");
  if (!c.rotation(q0, "q0").rotation(q1, "q1").finite(t, "t").ok()) return c.failure<Quat>();
  return c.result(rl::slerp(q0, q1, t));
}

Result<Quat> nlerp(const Quat& q0, const Quat& q1, double t) {
  Check c("nlerp");
  if (!c.rotation(q0, "q0").rotation(q1, "q1").finite(t, "t").ok()) return c.failure<Quat>();
  return c.result(rl::nlerp(q0, q1, t));
}

Result<Interpolated> interpolate(std::string_view method, const Quat& q0, const Quat& q1, double t,
                                 std::string_view seq, std::string_view arc) {
  Check c("interpolate");
  const auto m = c.method(method, "method");
  c.rotation(q0, "q0").rotation(q1, "q1").finite(t, "t");
  const auto s = c.seq(seq, "seq");
  if (c.ok() && arc != "shorter" && arc != "longer") c.fail(msg::unknownArc("interpolate", "options.arc", arc));
  if (!c.ok()) return c.failure<Interpolated>();
  return c.result(rl::interpolate(*m, q0, q1, t, *s, arc == "longer"));
}

namespace {
// The parser's messages start with the function and the argument, which only
// this layer knows: the parser leaves them empty.
template <typename T>
Result<T> named(const char* function, const char* argument, Result<T> r) {
  if (!r.ok() && r.error.texts().size() >= 2) {
    r.error.texts()[0] = function;
    r.error.texts()[1] = argument;
  }
  return r;
}
}  // namespace

Result<double> parseNumber(std::string_view text, std::string_view unit) {
  Check c("parseNumber");
  const auto u = c.unit(unit, "options.unit");
  if (!c.ok()) return c.failure<double>();
  return named("parseNumber", "text", rl::parseNumber(text, *u));
}

Result<Vec3> parseVector(std::string_view text, std::string_view unit) {
  Check c("parseVector");
  const auto u = c.unit(unit, "options.unit");
  if (!c.ok()) return c.failure<Vec3>();
  return named("parseVector", "text", rl::parseVector(text, *u));
}

Result<Mat3> parseMatrix(std::string_view text, std::string_view unit) {
  Check c("parseMatrix");
  const auto u = c.unit(unit, "options.unit");
  if (!c.ok()) return c.failure<Mat3>();
  return named("parseMatrix", "text", rl::parseMatrix(text, *u));
}

Result<double> parseAngle(std::string_view text, std::string_view unit) {
  Check c("parseAngle");
  const auto u = c.unit(unit, "unit");
  if (!c.ok()) return c.failure<double>();
  return named("parseAngle", "text", rl::parseAngle(text, *u));
}

Result<RotationInput> parseRotation(std::string_view text, std::string_view unit, std::string_view order) {
  Check c("parseRotation");
  const auto u = c.unit(unit, "options.unit");
  if (c.ok() && order != "wxyz" && order != "xyzw") c.fail(msg::unknownOrder("parseRotation", "options.order", order));
  if (!c.ok()) return c.failure<RotationInput>();
  const QuatOrder o = order == "wxyz" ? QuatOrder::Wxyz : QuatOrder::Xyzw;
  return named("parseRotation", "text", rl::parseRotation(text, *u, o));
}

Result<Analysis> analyze(RotationInput in, std::string_view inputSeq, std::string_view report,
                         std::optional<double> digits) {
  Check c("analyze");
  using K = RotationInput::Kind;
  switch (in.kind) {
    case K::Matrix:
      c.finite(in.matrix, "input.matrix");
      break;
    case K::Quat:
      c.rotation(in.quat, "input.quat");
      break;
    case K::Euler:
      if (auto s = c.seq(inputSeq, "input.euler.seq")) in.seq = *s;
      c.finite(in.vec, "input.euler.angles");
      break;
    case K::AxisAngle:
      c.direction(in.vec, "input.axisAngle.axis").finite(in.angle, "input.axisAngle.angle");
      break;
    case K::Rotvec:
      c.finite(in.vec, "input.rotvec");
      break;
  }
  const auto r = c.seq(report, "options.seq");
  if (digits) c.finite(*digits, "options.digits");
  if (c.ok() && digits && !(*digits >= 1 && *digits <= 17 && *digits == std::floor(*digits)))
    c.fail(msg::outOfRange("analyze", "options.digits", *digits, 1, 17));
  if (!c.ok()) return c.failure<Analysis>();
  return Result<Analysis>::of(rl::analyze(in, *r, digits ? static_cast<int>(*digits) : 0));
}

Result<std::vector<CurveSample>> interpolationCurve(std::string_view method, const Quat& q0, const Quat& q1,
                                                    double samples, std::string_view seq, bool longerArc,
                                                    const Vec3& point) {
  Check c("interpolationCurve");
  const auto m = c.method(method, "method");
  c.rotation(q0, "q0").rotation(q1, "q1").finite(point, "options.point");
  const auto s = c.seq(seq, "options.seq");
  c.finite(samples, "options.samples");
  if (c.ok() && !(samples >= 2 && samples <= 100000 && samples == std::floor(samples)))
    c.fail(msg::outOfRange("interpolationCurve", "options.samples", samples, 2, 100000));
  if (!c.ok()) return c.failure<std::vector<CurveSample>>();
  return c.result(rl::interpolationCurve(*m, q0, q1, static_cast<int>(samples), *s, longerArc, point));
}

Result<RodriguesSteps> rodriguesSteps(const Vec3& axis, double angle, const Vec3& v) {
  Check c("rodriguesSteps");
  if (!c.direction(axis, "axis").finite(angle, "angle").finite(v, "v").ok()) return c.failure<RodriguesSteps>();
  return c.result(rl::rodriguesSteps(axis, angle, v));
}

Result<Vec3> objectToWorld(const Quat& r, const Vec3& t, const Vec3& p) {
  Check c("objectToWorld");
  if (!c.rotation(r, "r").finite(t, "t").finite(p, "p").ok()) return c.failure<Vec3>();
  return c.result(rl::objectToWorld(r, t, p));
}

Result<Vec3> worldToObject(const Quat& r, const Vec3& t, const Vec3& p) {
  Check c("worldToObject");
  if (!c.rotation(r, "r").finite(t, "t").finite(p, "p").ok()) return c.failure<Vec3>();
  return c.result(rl::worldToObject(r, t, p));
}

Result<VectorInfo> vectorInfo(const Vec3& a, const Vec3& b) {
  Check c("vectorInfo");
  if (!c.finite(a, "a").finite(b, "b").ok()) return c.failure<VectorInfo>();
  return c.result(rl::vectorInfo(a, b));
}

Result<SkewAxis> skewAxis(const Mat3& m) {
  Check c("skewAxis");
  if (!c.finite(m, "m").ok()) return c.failure<SkewAxis>();
  return c.result(rl::skewAxis(m));
}

Result<Quat> quatExp(const Vec3& v) {
  Check c("quatExp");
  if (!c.rotvec(v, "v").ok()) return c.failure<Quat>();
  return c.result(rl::quatExp(v));
}

Result<Vec3> quatLog(const Quat& q) {
  Check c("quatLog");
  if (!c.rotation(q, "q").ok()) return c.failure<Vec3>();
  return c.result(rl::quatLog(q));
}

Result<Mat3> so3Exp(const Vec3& r) {
  Check c("so3Exp");
  if (!c.rotvec(r, "r").ok()) return c.failure<Mat3>();
  return c.result(rl::matrixFromRotvec(r));
}

Result<So3Log> so3Log(const Mat3& m) {
  Check c("so3Log");
  if (!c.rotation(m, "m").ok()) return c.failure<So3Log>();
  return c.result(rl::so3Log(m));
}

Result<AngularVelocity> angularVelocity(const Quat& q0, const Quat& q1, double dt) {
  Check c("angularVelocity");
  c.rotation(q0, "q0").rotation(q1, "q1").finite(dt, "dt");
  if (c.ok() && !(dt > 0)) c.fail(msg::notPositive("angularVelocity", "dt", dt));
  if (!c.ok()) return c.failure<AngularVelocity>();
  return c.result(rl::angularVelocity(q0, q1, dt));
}

Result<SwingTwist> swingTwist(const Quat& q, const Vec3& axis) {
  Check c("swingTwist");
  if (!c.rotation(q, "q").direction(axis, "axis").ok()) return c.failure<SwingTwist>();
  return c.result(rl::swingTwist(q, axis));
}

Result<RotvecLerp> rotvecLerp(const Vec3& r0, const Vec3& r1, double t) {
  Check c("rotvecLerp");
  if (!c.rotvec(r0, "r0").rotvec(r1, "r1").finite(t, "t").ok()) return c.failure<RotvecLerp>();
  return c.result(rl::rotvecLerp(r0, r1, t));
}

Result<RotvecPaths> rotvecPaths(const Vec3& r0, const Vec3& r1, double samples) {
  Check c("rotvecPaths");
  c.rotvec(r0, "r0").rotvec(r1, "r1").finite(samples, "options.samples");
  if (c.ok() && !(samples >= 2 && samples <= 100000 && samples == std::floor(samples)))
    c.fail(msg::outOfRange("rotvecPaths", "options.samples", samples, 2, 100000));
  if (!c.ok()) return c.failure<RotvecPaths>();
  return c.result(rl::rotvecPaths(r0, r1, static_cast<int>(samples)));
}

Result<std::vector<SequenceInfo>> eulerSequences() {
  return Result<std::vector<SequenceInfo>>::of(rl::eulerSequences());
}

}  // namespace rotlab::api
