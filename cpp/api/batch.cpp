#include "batch.hpp"

#include "check.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/interpolation.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/quaternion.hpp"

namespace rotlab::api::batch {

namespace {

// x - x is 0 for every finite x and NaN otherwise, so one comparison tests a
// whole item without a branch per number.
template <int N>
bool allFinite(const double* p) {
  double z = 0;
  for (int i = 0; i < N; ++i) z += p[i] - p[i];
  return z == 0;
}

Quat readQuat(const double* p) { return Quat(p[0], p[1], p[2], p[3]); }
// + 0.0 turns -0 into +0, as the single-item functions' results do.
void write(const Quat& q, double* p) {
  p[0] = q.w + 0.0;
  p[1] = q.x + 0.0;
  p[2] = q.y + 0.0;
  p[3] = q.z + 0.0;
}
void write(const Vec3& v, double* p) {
  p[0] = v.x + 0.0;
  p[1] = v.y + 0.0;
  p[2] = v.z + 0.0;
}
void write(const Mat3& m, double* p) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p[3 * i + j] = at(m, i, j) + 0.0;
}

std::string item(const char* fn, const char* array, std::size_t i, const std::string& problem) {
  return std::string("batch.") + fn + ": " + array + " item " + std::to_string(i) + " " + problem;
}

bool usableQuat(const double* p) { return allFinite<4>(p) && (p[0] != 0 || p[1] != 0 || p[2] != 0 || p[3] != 0); }

// Why quaternion item i is not usable (only called when it is not).
std::string badQuat(const char* fn, const char* array, const double* p, std::size_t i) {
  if (!allFinite<4>(p)) return item(fn, array, i, "has a value that is not a finite number");
  return item(fn, array, i, "is the zero quaternion, which is not a rotation");
}

}  // namespace

std::string quatFromEuler(std::string_view seq, const double* angles, double* quats, std::size_t n) {
  Check c("batch.quatFromEuler");
  const auto s = c.seq(seq, "seq");
  if (!c.ok()) return c.failure<int>().error;
  for (std::size_t i = 0; i < n; ++i, angles += 3, quats += 4) {
    if (!allFinite<3>(angles)) return item("quatFromEuler", "angles", i, "has a value that is not a finite number");
    write(rotlab::quatFromEuler(*s, Vec3(angles[0], angles[1], angles[2])), quats);
  }
  return "";
}

std::string eulerFromQuat(const double* quats, std::string_view seq, double* angles, std::size_t n) {
  Check c("batch.eulerFromQuat");
  const auto s = c.seq(seq, "seq");
  if (!c.ok()) return c.failure<int>().error;
  for (std::size_t i = 0; i < n; ++i, quats += 4, angles += 3) {
    if (!usableQuat(quats)) return badQuat("eulerFromQuat", "quats", quats, i);
    write(rotlab::eulerFromQuat(readQuat(quats), *s).angles, angles);
  }
  return "";
}

std::string matrixFromQuat(const double* quats, double* matrices, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i, quats += 4, matrices += 9) {
    if (!usableQuat(quats)) return badQuat("matrixFromQuat", "quats", quats, i);
    write(rotlab::matrixFromQuat(readQuat(quats)), matrices);
  }
  return "";
}

std::string quatFromMatrix(const double* matrices, double* quats, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i, matrices += 9, quats += 4) {
    if (!allFinite<9>(matrices)) return item("quatFromMatrix", "matrices", i, "has a value that is not a finite number");
    const Mat3 m = fromRowMajor(matrices);
    if (!checkMatrix(m).isRotation)
      return item("quatFromMatrix", "matrices", i, "is not a rotation matrix (it needs ‖mᵀm − I‖ ≤ 1e-6 and det > 0)");
    write(rotlab::quatFromMatrix(m), quats);
  }
  return "";
}

std::string slerp(const double* q0s, const double* q1s, const double* ts, double t, double* quats, std::size_t n) {
  if (!ts && !allFinite<1>(&t)) return "batch.slerp: t is not a finite number";
  for (std::size_t i = 0; i < n; ++i, q0s += 4, q1s += 4, quats += 4) {
    if (!usableQuat(q0s)) return badQuat("slerp", "q0s", q0s, i);
    if (!usableQuat(q1s)) return badQuat("slerp", "q1s", q1s, i);
    const double ti = ts ? ts[i] : t;
    if (!allFinite<1>(&ti)) return item("slerp", "t", i, "is not a finite number");
    write(rotlab::slerp(readQuat(q0s), readQuat(q1s), ti), quats);
  }
  return "";
}

std::string rotateVectors(const double* quats, const double* vectors, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i, quats += 4, vectors += 3, out += 3) {
    if (!usableQuat(quats)) return badQuat("rotateVectors", "quats", quats, i);
    if (!allFinite<3>(vectors)) return item("rotateVectors", "vectors", i, "has a value that is not a finite number");
    write(rotlab::rotateVector(readQuat(quats), Vec3(vectors[0], vectors[1], vectors[2])), out);
  }
  return "";
}

}  // namespace rotlab::api::batch
