// One rotation as text (contract v1.2, parseRotation): the notation of the
// page's links, and code as people paste it or as "Copy as code" writes it.
// Every number is an expression of the text grammar (parse.hpp), read by the
// parser's own functions: there is one grammar, not one per form.
//
// Link notation (the head's word in any case; white space around the parts
// is free; a list may be enclosed in [ ] or ( )):
//   ZYX:72,45,60          Euler angles, any of the 24 sequences (upper case
//                         intrinsic, lower case extrinsic, mixed an error)
//   quat:w,x,y,z          a quaternion in `order`; wxyz: and xyzw: name it
//   rotvec:0,0,90         a rotation vector whose components are angles
//   axis:0,0,1:90         an axis (any parseVector form) and an angle
//   matrix:1,0,0;0,1,0;0,0,1   any parseMatrix form, rows as typed
//   Angles are in `unit` (a deg / ° / rad suffix overrides it); commas inside
//   a call do not split a list (ZYX:atan2(1,1),0,0).
//
// Code (each library's own units and quaternion order; `unit` and `order`
// do not apply). Comments (#, //, /* */) are skipped; statements end at ';'
// or at a line break that does not continue the expression; the rotation is
// that of the last statement that makes one. Variables assigned earlier are
// read where a list, a number or a rotation is expected.
//   scipy    R.from_euler('zyx', [..], degrees=True) (1 to 3 axes),
//            from_quat([x, y, z, w]) (scalar_first=True: w first),
//            from_matrix, from_dcm, from_rotvec (degrees=), identity()
//   three.js new THREE.Quaternion(x, y, z, w), new THREE.Euler(x, y, z,
//            'ZXY') (the order is intrinsic, the angles are about x, y and
//            z whatever the order), setFromEuler, setFromAxisAngle(axis,
//            angle), set(..), new THREE.Matrix3().set(row-major 9)
//   GLM      glm::dquat(w, x, y, z) (also as a declaration q(..)),
//            glm::dquat(dvec3(x, y, z)) (GLM's extrinsic x, y, z),
//            glm::angleAxis(angle, axis), glm::eulerAngleYXZ(..) and every
//            other eulerAngle* (intrinsic, angles in the name's order),
//            glm::yawPitchRoll, glm::rotate(m, angle, axis), glm::dmat3 of
//            columns, mat3_cast / toMat3 / quat_cast / toQuat
//   Eigen    Quaterniond(w, x, y, z), AngleAxisd(angle, axis), Matrix3d m;
//            m << row-major 9, Vector3d::UnitZ(), .toRotationMatrix()
//   numpy    array([[..]]), MATLAB [1 0 0; 0 1 0; 0 0 1], nested lists:
//            a matrix (the whole text, a statement or an argument)
//   Inside numbers: np.pi, math.pi, Math.PI, M_PI, EIGEN_PI,
//   glm::pi<double>(), np.sqrt / std::cos / Math.atan2 / np.arctan2 ..., and
//   glm::radians, np.deg2rad, np.radians, THREE.MathUtils.degToRad.
//   A product of rotations (A * B) composes them; three elementary rotations
//   about axes that form a sequence (Rz(a) * Ry(b) * Rx(c), as GLM and Eigen
//   snippets write Euler angles) are read as those Euler angles, intrinsic.
//
// Errors: a failure names the line (when the text has content on several
// lines) and the column, from 1 in code points, where reading stopped and
// what was expected; errors inside a number are the parser's, at their place
// in the whole text. Any byte string gives a Result.
#pragma once

#include <string_view>

#include "analysis.hpp"
#include "parse.hpp"
#include "result.hpp"

namespace rotlab {

// The order of a quaternion's four components in the link notation.
enum class QuatOrder { Wxyz, Xyzw };

// What analyze() takes: one form of the rotation, angles in radians. The
// value is valid input for analyze (finite; quaternion and axis non-zero).
using RotationText = RotationInput;

Result<RotationText> parseRotation(std::string_view text, AngleUnit unit, QuatOrder order);

}  // namespace rotlab
