#include "rotvec_paths.hpp"

#include <algorithm>

#include "axis_angle.hpp"
#include "lecture.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace rotlab {

namespace {

// The angle of the rotation taking a to b, in [0, pi].
double angleBetween(const Quat& a, const Quat& b) { return axisAngleFromQuat(multiply(b, conjugate(a))).angle; }

// The part of v perpendicular to the unit axis, through vectorInfo's
// rejection (b x (v x b) / b.b, which keeps its precision next to the axis).
Vec3 rejection(const Vec3& v, const Vec3& axis) { return vectorInfo(v, axis).rejection; }

Vec3 probeFor(const Quat& q0, const Quat& q1) {
  const Vec3 axis = axisAngleFromQuat(multiply(q1, conjugate(q0))).axis;
  Vec3 p = rejection(Vec3(1, 0, 0), axis);
  // |rejection of e_x| = sin of its angle to the axis: below 0.3 (about 17
  // degrees) e_y, at least 0.95 from any axis e_x is that close to, is used.
  if (norm(p) < 0.3) p = rejection(Vec3(0, 1, 0), axis);
  return unit(p);
}

// Fills the path's statistics from its rotations, sampled evenly in t.
void summarise(RotvecPath& path, const std::vector<Quat>& rotations) {
  const double perT = static_cast<double>(rotations.size() - 1);
  path.turned = 0;
  path.speedMin = 0;
  path.speedMax = 0;
  for (std::size_t i = 1; i < rotations.size(); ++i) {
    const double step = angleBetween(rotations[i - 1], rotations[i]);
    path.turned += step;
    path.speedMin = i == 1 ? step * perT : std::min(path.speedMin, step * perT);
    path.speedMax = std::max(path.speedMax, step * perT);
  }
}

}  // namespace

RotvecPaths rotvecPaths(const Vec3& r0, const Vec3& r1, int samples) {
  RotvecPaths out;
  out.probe = probeFor(quatFromRotvec(r0), quatFromRotvec(r1));
  std::vector<Quat> componentWise(samples), offset(samples);
  for (int i = 0; i < samples; ++i) {
    const RotvecLerp s = rotvecLerp(r0, r1, static_cast<double>(i) / (samples - 1));
    componentWise[i] = quatFromRotvec(s.componentWise);
    offset[i] = quatFromRotvec(s.offset);
    out.componentWise.points.push_back(rotateVector(componentWise[i], out.probe));
    out.offset.points.push_back(rotateVector(offset[i], out.probe));
  }
  summarise(out.componentWise, componentWise);
  summarise(out.offset, offset);
  return out;
}

}  // namespace rotlab
