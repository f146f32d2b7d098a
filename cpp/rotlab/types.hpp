// The three GLM types the core is written in, and the one place where the
// contract's row-major Mat3 meets GLM's column-major storage.
//
// GLM stores m[col][row]; the JavaScript contract's Mat3 is m[row][col].
// Everything inside the core is GLM; at() and fromRowMajor are the only
// bridges to the row-major layout, used at the boundary.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rotlab {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Quat = glm::dquat;  // constructor order (w, x, y, z); Hamilton product

constexpr double kPi = 3.14159265358979323846;

// Entry at row i, column j, whatever GLM's storage order.
inline double at(const Mat3& m, int i, int j) { return m[j][i]; }
inline double& at(Mat3& m, int i, int j) { return m[j][i]; }

// Row-major 9 doubles -> GLM.
inline Mat3 fromRowMajor(const double* a) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) at(m, i, j) = a[3 * i + j];
  return m;
}

}  // namespace rotlab
