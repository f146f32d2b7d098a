// The whole paths of the lecture's two ways of interpolating rotation
// vectors (lecture.hpp rotvecLerp, one t at a time), for the playground's
// rotvecinterp widget: how far each turns, how fast, and where it takes a
// point, so that the page only draws and prints.
#pragma once

#include <vector>

#include "types.hpp"

namespace rotlab {

// One way from r0 to r1, sampled at t = i / (samples - 1).
//   turned: the angle turned in total, the sum of the angles between
//     neighbouring samples (their relative rotations, in [0, pi] each);
//   speedMin, speedMax: the least and greatest of those angles over their
//     t distance, an angle per unit of t (equal, to rounding, for a path of
//     constant speed: the offset path);
//   points: R_t p, the path of the probe p.
struct RotvecPath {
  double turned, speedMin, speedMax;
  std::vector<Vec3> points;
};

// probe: the unit vector p both paths carry, perpendicular to the axis of
// R1 R0^T (the part of e_x perpendicular to it, or of e_y when e_x lies
// within about 17 degrees of the axis), so that along the offset path its
// tip moves on a great circle and both paths show in a sketch. When R1 R0^T
// is the identity its axis is axisAngleFromQuat's placeholder.
struct RotvecPaths {
  Vec3 probe;
  RotvecPath componentWise, offset;
};

// r0, r1 finite and of finite length; samples >= 2.
RotvecPaths rotvecPaths(const Vec3& r0, const Vec3& r1, int samples);

}  // namespace rotlab
