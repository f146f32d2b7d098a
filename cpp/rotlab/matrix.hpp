// Rotation matrices: how far a 3x3 matrix is from a rotation, and the rotation
// nearest to it.
#pragma once

#include "types.hpp"

namespace rotlab {

// The contract's rule: a matrix is used as a rotation when ||m^T m - I||_F is
// at most this and det m > 0.
constexpr double kRotationTolerance = 1e-6;

struct MatrixCheck {
  double determinant;
  double orthogonalityError;  // ||m^T m - I||_F
  bool isRotation;
};

// Any finite m; a determinant or error beyond the double range is infinite.
MatrixCheck checkMatrix(const Mat3& m);

// The rotation closest to m in the Frobenius norm, for any m (det <= 0 too).
//
// ||R - M||^2 = 3 + ||M||^2 - 2 tr(R^T M), and tr(R(q)^T M) = q^T B q for a
// symmetric 4x4 B built from M (Bar-Itzhack 2000, "New method for extracting
// the quaternion from a rotation matrix"; Horn 1987). So the nearest rotation
// is the one of B's eigenvector for its largest eigenvalue. Unlike
// Gram-Schmidt it is the true Frobenius optimum, and unlike SVD with a
// determinant fix it needs no sign bookkeeping: every unit quaternion is a
// proper rotation. Where several rotations are equally close (M = -I), the
// eigenvalue is repeated and any of them is returned.
Mat3 nearestRotation(const Mat3& m);

}  // namespace rotlab
