// The public functions of contract v1 (../shared/api.md), validated: each
// checks its arguments, then calls the core. Names and argument names are the
// contract's, so that a message like "quatFromMatrix: m is not a rotation
// matrix" points at what the caller wrote.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotlab/analysis.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/interpolation.hpp"
#include "rotlab/lecture.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/result.hpp"
#include "rotlab/rotvec_paths.hpp"
#include "rotlab/sequences.hpp"
#include "rotlab/vector.hpp"

namespace rotlab::api {

Result<Mat3> matrixFromQuat(const Quat& q);
Result<Quat> quatFromMatrix(const Mat3& m);
Result<Mat3> matrixFromEuler(std::string_view seq, const Vec3& angles);
Result<EulerAngles> eulerFromMatrix(const Mat3& m, std::string_view seq);
Result<Quat> quatFromEuler(std::string_view seq, const Vec3& angles);
Result<EulerAngles> eulerFromQuat(const Quat& q, std::string_view seq);
Result<Mat3> matrixFromAxisAngle(const Vec3& axis, double angle);
Result<AxisAngle> axisAngleFromMatrix(const Mat3& m);
Result<Quat> quatFromAxisAngle(const Vec3& axis, double angle);
Result<AxisAngle> axisAngleFromQuat(const Quat& q);
Result<Quat> quatFromRotvec(const Vec3& v);
Result<Vec3> rotvecFromQuat(const Quat& q);
Result<Mat3> matrixFromRotvec(const Vec3& v);
Result<Vec3> rotvecFromMatrix(const Mat3& m);

Result<Vec3> rotateVector(const Quat& q, const Vec3& v);
Result<Quat> quatMultiply(const Quat& a, const Quat& b);
Result<Quat> quatConjugate(const Quat& q);
Result<Quat> quatInverse(const Quat& q);
Result<Quat> quatNormalize(const Quat& q);
Result<Quat> rotationBetween(const Vec3& a, const Vec3& b);
Result<Vec3> rodrigues(const Vec3& axis, double angle, const Vec3& v);

Result<MatrixCheck> checkMatrix(const Mat3& m);
Result<Mat3> nearestRotation(const Mat3& m);

Result<Quat> slerp(const Quat& q0, const Quat& q1, double t);
Result<Quat> nlerp(const Quat& q0, const Quat& q1, double t);
// arc: 'shorter' (the contract's) or 'longer' (the other way round).
Result<Interpolated> interpolate(std::string_view method, const Quat& q0, const Quat& q1, double t,
                                 std::string_view seq = "XYZ", std::string_view arc = "shorter");

// unit: 'deg' or 'rad', the unit of a plain angle inside the text (v1.2).
Result<double> parseNumber(std::string_view text, std::string_view unit = "rad");
Result<Vec3> parseVector(std::string_view text, std::string_view unit = "rad");
Result<Mat3> parseMatrix(std::string_view text, std::string_view unit = "rad");
Result<double> parseAngle(std::string_view text, std::string_view unit);

// Rotation text (contract v1.2): the link notation or pasted code, as the
// input of analyze. unit 'deg' or 'rad' (angles in the text), order 'wxyz'
// or 'xyzw' (a quaternion in the link notation).
Result<RotationInput> parseRotation(std::string_view text, std::string_view unit = "deg",
                                    std::string_view order = "wxyz");

// input.kind says which form was given; the other fields of RotationInput are
// ignored. seq is the input's Euler sequence (Euler input only), report the
// sequence of the Euler angles to report.
// digits: how many significant digits the person typed (the fewest among
// the entries), which decides ROUNDED_ROTATION and NOT_UNIT (contract v1.2).
Result<Analysis> analyze(RotationInput input, std::string_view inputSeq, std::string_view report,
                         std::optional<double> digits = std::nullopt);

// Beyond contract v1: what the playground's widgets need, so that the page
// does no rotation math (exposed in JavaScript as rl.playground).
Result<std::vector<CurveSample>> interpolationCurve(std::string_view method, const Quat& q0, const Quat& q1,
                                                    double samples, std::string_view seq, bool longerArc,
                                                    const Vec3& point);
Result<RodriguesSteps> rodriguesSteps(const Vec3& axis, double angle, const Vec3& v);
Result<Vec3> objectToWorld(const Quat& r, const Vec3& t, const Vec3& p);
Result<Vec3> worldToObject(const Quat& r, const Vec3& t, const Vec3& p);

// The lecture widgets' functions (rotlab/lecture.hpp, rotlab/lie.hpp).
// a, b any finite vectors (zero allowed, with a warning).
Result<VectorInfo> vectorInfo(const Vec3& a, const Vec3& b);
// m any finite matrix (a non-rotation gives the warning NOT_ROTATION).
Result<SkewAxis> skewAxis(const Mat3& m);
// v, r finite and of finite length.
Result<Quat> quatExp(const Vec3& v);
// q non-zero; the log of q itself, not of its w >= 0 representative.
Result<Vec3> quatLog(const Quat& q);
// = matrixFromRotvec.
Result<Mat3> so3Exp(const Vec3& r);
// m a rotation matrix.
Result<So3Log> so3Log(const Mat3& m);
// q0, q1 non-zero; dt finite and > 0.
Result<AngularVelocity> angularVelocity(const Quat& q0, const Quat& q1, double dt);
// q non-zero; axis non-zero.
Result<SwingTwist> swingTwist(const Quat& q, const Vec3& axis);
// r0, r1 finite and of finite length; t finite.
Result<RotvecLerp> rotvecLerp(const Vec3& r0, const Vec3& r1, double t);
// r0, r1 as rotvecLerp's; samples a whole number from 2 to 100000.
Result<RotvecPaths> rotvecPaths(const Vec3& r0, const Vec3& r1, double samples);
// No arguments: the 24 sequences and their kinds (rotlab/sequences.hpp).
Result<std::vector<SequenceInfo>> eulerSequences();

}  // namespace rotlab::api
