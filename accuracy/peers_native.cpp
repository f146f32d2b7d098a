// The native peers of the accuracy report: GLM's own functions and Eigen's,
// on the cases accuracy/report.py writes. Built by bench/setup.sh:
//   g++ -std=c++17 -O3 -I/usr/include/eigen3 accuracy/peers_native.cpp -o build/accuracy/peers_native
// Usage: peers_native CASES OUT
//
// A case line is "id op seq x1 x2 ..." (seq "-" when the op has none), in
// RotLab's conventions: quaternions w,x,y,z, matrices row-major, Euler
// angles as the contract defines them for seq. Each result line is
// "id lib y1 y2 ..." in the same conventions; an op or sequence a library has
// no function for gets no line (N/A in the report). Only layout is converted
// here (exactly); the numbers are the library's.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/quaternion.hpp>

#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::FILE* out;

void emit(long id, const char* lib, const double* v, int n) {
  std::fprintf(out, "%ld %s", id, lib);
  for (int i = 0; i < n; ++i) std::fprintf(out, " %.17g", v[i]);
  std::fprintf(out, "\n");
}

// ---- GLM -------------------------------------------------------------------
// glm::dmat3 is column-major: m[col][row].
glm::dmat3 glmMat(const double* a) {
  glm::dmat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[j][i] = a[3 * i + j];
  return m;
}
void glmPut(long id, const char* lib, const glm::dmat3& m) {
  double a[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[3 * i + j] = m[j][i];
  emit(id, lib, a, 9);
}
void glmPut(long id, const char* lib, const glm::dquat& q) {
  const double a[4] = {q.w, q.x, q.y, q.z};
  emit(id, lib, a, 4);
}
glm::dquat glmQuat(const double* a) { return glm::dquat(a[0], a[1], a[2], a[3]); }

// eulerAngleABC(t1, t2, t3) is our intrinsic "ABC" [t1, t2, t3] (all 12
// sequences); extractEulerAngleABC is its inverse. The quaternion
// constructor from a vec3 and glm::eulerAngles are extrinsic "xyz".
bool glmEulerMatrix(const std::string& s, const double* a, glm::dmat4& m) {
#define RL_GLM(N)                             \
  if (s == #N) {                              \
    m = glm::eulerAngle##N(a[0], a[1], a[2]); \
    return true;                              \
  }
  // clang-format off
  RL_GLM(XYZ)
  RL_GLM(XZY)
  RL_GLM(YXZ)
  RL_GLM(YZX)
  RL_GLM(ZXY)
  RL_GLM(ZYX)
  RL_GLM(XYX)
  RL_GLM(XZX)
  RL_GLM(YXY)
  RL_GLM(YZY)
  RL_GLM(ZXZ)
  RL_GLM(ZYZ)
  // clang-format on
#undef RL_GLM
  return false;
}
bool glmExtract(const std::string& s, const glm::dmat4& m, double* t) {
#define RL_GLM(N)                                   \
  if (s == #N) {                                    \
    glm::extractEulerAngle##N(m, t[0], t[1], t[2]); \
    return true;                                    \
  }
  // clang-format off
  RL_GLM(XYZ)
  RL_GLM(XZY)
  RL_GLM(YXZ)
  RL_GLM(YZX)
  RL_GLM(ZXY)
  RL_GLM(ZYX)
  RL_GLM(XYX)
  RL_GLM(XZX)
  RL_GLM(YXY)
  RL_GLM(YZY)
  RL_GLM(ZXZ)
  RL_GLM(ZYZ)
  // clang-format on
#undef RL_GLM
  return false;
}

void glmCase(long id, const std::string& op, const std::string& seq, const double* x) {
  const char* L = "glm";
  if (op == "quatFromEuler") {
    if (seq == "xyz") glmPut(id, L, glm::dquat(glm::dvec3(x[0], x[1], x[2])));
  } else if (op == "matrixFromEuler") {
    glm::dmat4 m;
    if (glmEulerMatrix(seq, x, m)) glmPut(id, L, glm::dmat3(m));
  } else if (op == "eulerFromQuat") {
    if (seq == "xyz") {
      const glm::dvec3 e = glm::eulerAngles(glmQuat(x));
      const double a[3] = {e.x, e.y, e.z};
      emit(id, L, a, 3);
    }
  } else if (op == "eulerFromMatrix") {
    double t[3];
    if (glmExtract(seq, glm::dmat4(glmMat(x)), t)) emit(id, L, t, 3);
  } else if (op == "matrixFromQuat") {
    glmPut(id, L, glm::mat3_cast(glmQuat(x)));
  } else if (op == "quatFromMatrix") {
    glmPut(id, L, glm::quat_cast(glmMat(x)));
  } else if (op == "quatFromAxisAngle") {
    glmPut(id, L, glm::angleAxis(x[3], glm::dvec3(x[0], x[1], x[2])));
  } else if (op == "matrixFromAxisAngle") {
    glmPut(id, L, glm::dmat3(glm::rotate(glm::dmat4(1.0), x[3], glm::dvec3(x[0], x[1], x[2]))));
  } else if (op == "axisAngleFromQuat") {
    const glm::dquat q = glmQuat(x);
    const glm::dvec3 u = glm::axis(q);
    const double a[4] = {u.x, u.y, u.z, glm::angle(q)};
    emit(id, L, a, 4);
  } else if (op == "slerp") {
    glmPut(id, L, glm::slerp(glmQuat(x), glmQuat(x + 4), x[8]));
    glmPut(id, "glm-mix", glm::mix(glmQuat(x), glmQuat(x + 4), x[8]));
  } else if (op == "rotateVector") {
    const glm::dvec3 v = glmQuat(x) * glm::dvec3(x[4], x[5], x[6]);
    const double a[3] = {v.x, v.y, v.z};
    emit(id, L, a, 3);
  }
}

// ---- Eigen -----------------------------------------------------------------
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Matrix3d eigMat(const double* a) {
  Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a[3 * i + j];
  return m;
}
void eigPut(long id, const Matrix3d& m) {
  double a[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[3 * i + j] = m(i, j);
  emit(id, "eigen", a, 9);
}
void eigPut(long id, const Quaterniond& q) {
  const double a[4] = {q.w(), q.x(), q.y(), q.z()};
  emit(id, "eigen", a, 4);
}
Quaterniond eigQuat(const double* a) { return Quaterniond(a[0], a[1], a[2], a[3]); }

// Intrinsic sequences only (upper case): Eigen's eulerAngles(a0, a1, a2) is
// m = AngleAxis(e0, a0) * AngleAxis(e1, a1) * AngleAxis(e2, a2), and the
// forward direction is written the same way, as Eigen's documentation does.
bool intrinsicAxes(const std::string& s, int ax[3]) {
  if (s.size() != 3 || s[0] < 'X' || s[0] > 'Z') return false;
  for (int i = 0; i < 3; ++i) ax[i] = s[i] - 'X';
  return true;
}
Quaterniond eigEuler(const int ax[3], const double* a) {
  return AngleAxisd(a[0], Vector3d::Unit(ax[0])) * AngleAxisd(a[1], Vector3d::Unit(ax[1])) *
         AngleAxisd(a[2], Vector3d::Unit(ax[2]));
}

void eigenCase(long id, const std::string& op, const std::string& seq, const double* x) {
  int ax[3];
  if (op == "quatFromEuler") {
    if (intrinsicAxes(seq, ax)) eigPut(id, eigEuler(ax, x));
  } else if (op == "matrixFromEuler") {
    if (intrinsicAxes(seq, ax)) {
      const Matrix3d m = eigEuler(ax, x).toRotationMatrix();
      eigPut(id, m);
    }
  } else if (op == "eulerFromQuat") {
    if (intrinsicAxes(seq, ax)) {
      const Vector3d e = eigQuat(x).toRotationMatrix().eulerAngles(ax[0], ax[1], ax[2]);
      emit(id, "eigen", e.data(), 3);
    }
  } else if (op == "eulerFromMatrix") {
    if (intrinsicAxes(seq, ax)) {
      const Vector3d e = eigMat(x).eulerAngles(ax[0], ax[1], ax[2]);
      emit(id, "eigen", e.data(), 3);
    }
  } else if (op == "matrixFromQuat") {
    eigPut(id, eigQuat(x).toRotationMatrix());
  } else if (op == "quatFromMatrix") {
    eigPut(id, Quaterniond(eigMat(x)));
  } else if (op == "quatFromAxisAngle") {
    eigPut(id, Quaterniond(AngleAxisd(x[3], Vector3d(x[0], x[1], x[2]))));
  } else if (op == "matrixFromAxisAngle") {
    eigPut(id, AngleAxisd(x[3], Vector3d(x[0], x[1], x[2])).toRotationMatrix());
  } else if (op == "axisAngleFromQuat" || op == "axisAngleFromMatrix") {
    const AngleAxisd aa = op == "axisAngleFromQuat" ? AngleAxisd(eigQuat(x)) : AngleAxisd(eigMat(x));
    const double a[4] = {aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle()};
    emit(id, "eigen", a, 4);
  } else if (op == "slerp") {
    eigPut(id, eigQuat(x).slerp(x[8], eigQuat(x + 4)));
  } else if (op == "rotateVector") {
    const Vector3d v = eigQuat(x) * Vector3d(x[4], x[5], x[6]);
    emit(id, "eigen", v.data(), 3);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: peers_native CASES OUT\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  out = std::fopen(argv[2], "w");
  if (!in || !out) {
    std::fprintf(stderr, "peers_native: cannot open %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  std::string line;
  std::vector<double> x;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    long id;
    std::string op, seq, tok;
    if (!(s >> id >> op >> seq)) continue;
    x.clear();
    while (s >> tok) x.push_back(std::strtod(tok.c_str(), nullptr));
    glmCase(id, op, seq, x.data());
    eigenCase(id, op, seq, x.data());
  }
  std::fclose(out);
  return 0;
}
