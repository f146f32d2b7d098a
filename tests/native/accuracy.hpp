// Accuracy probes: for one function and one regime, the worst error of the
// core against the quad reference (reference.hpp) evaluated on the same,
// already rounded, input.
//
// Regimes
//   Random        10^4 uniformly random rotations (or inputs) per case.
//   NearSingular  rotations of angle 0, 1e-12, 1e-8, pi - 1e-8, pi - 1e-12
//                 and exactly pi about random axes; for Euler angles also the
//                 second angle exactly at each singular value, 1e-10 from it
//                 (locked) and 2e-7 .. 1e-2 from it (not locked), both sides;
//                 for slerp q1 1e-12 and 1e-8 from q0, with q0.q1 < 0 too;
//                 for rotationBetween nearly parallel and nearly opposite
//                 directions; for nearestRotation perturbed rotations and
//                 rank-deficient matrices.
//
// The concept tests assert the targets; AccuracyReport prints every probe.
// Results are memoised, so a whole-binary run measures each probe once.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "reference.hpp"
#include "rotlab/axis_angle.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/interpolation.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/quaternion.hpp"
#include "rotlab/vector.hpp"

namespace acc {

using ref::Q;
using rotlab::Mat3;
using rotlab::Quat;
using rotlab::Vec3;

// The project's targets (absolute): unit quantities (matrix entries,
// quaternion components, unit axes, rotated unit vectors) on random
// rotations, 4.4e-16 = 2^-51, two ulps of 1; and anything next to a
// singularity.
constexpr double kUnitTarget = 0x1p-51;
constexpr double kSingularTarget = 1e-15;
constexpr int kRandomCases = 10000;
constexpr int kCasesPerSingularity = 200;

enum class Regime { Random, NearSingular };
inline const char* name(Regime r) { return r == Regime::Random ? "random" : "near-singular"; }

// ---- bookkeeping -----------------------------------------------------------

// An error measured two ways: absolute, and scaled by the size of the
// answer, |error| / max(1, |truth|). They agree for unit quantities; for
// angles and rotation vectors (up to pi) the scaled one is the unit target's
// natural extension (the same number of ulps), and that is what the random
// regime asserts. Next to singularities the absolute error is asserted.
struct Err {
  double abs = 0, scaled = 0;
};
inline Err unitErr(double e) { return {e, e}; }
inline Err maxErr(Err a, Err b) { return {std::fmax(a.abs, b.abs), std::fmax(a.scaled, b.scaled)}; }
inline Err angleErr(double x, Q truth) {
  const double e = ref::angleError(x, truth);
  return {e, e / std::fmax(1, double(fabsq(truth)))};
}
inline Err vectorErr(double e, const ref::V3& truth) { return {e, e / std::fmax(1, double(ref::norm(truth)))}; }

struct Worst {
  double error = 0, scaled = 0;
  int cases = 0;
  std::string where, whereScaled;  // the inputs of the worst cases
  template <typename Describe>
  void add(Err e, Describe describe) {
    ++cases;
    keep(error, where, e.abs, describe);
    keep(scaled, whereScaled, e.scaled, describe);
  }
  template <typename Describe>
  void add(double unitError, Describe describe) {
    add(unitErr(unitError), describe);
  }
  void merge(const Worst& o, const std::string& label) {
    cases += o.cases;
    keep(error, where, o.error, [&] { return label + ": " + o.where; });
    keep(scaled, whereScaled, o.scaled, [&] { return label + ": " + o.whereScaled; });
  }

 private:
  // A NaN is the worst error and stays.
  template <typename Describe>
  static void keep(double& worst, std::string& where, double e, Describe describe) {
    if (std::isnan(worst)) return;
    if (std::isnan(e) || e > worst) {
      worst = e;
      where = describe();
    }
  }
};

inline std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
inline std::string fmt(const Vec3& v) { return "[" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + "]"; }
inline std::string fmt(const Quat& q) {
  return "{w: " + fmt(q.w) + ", x: " + fmt(q.x) + ", y: " + fmt(q.y) + ", z: " + fmt(q.z) + "}";
}
inline std::string fmt(const Mat3& m) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    Vec3 r(rotlab::at(m, i, 0), rotlab::at(m, i, 1), rotlab::at(m, i, 2));
    s += (i ? ", " : "") + fmt(r);
  }
  return s + "]";
}

inline std::map<std::string, Worst>& memo() {
  static std::map<std::string, Worst> m;
  return m;
}
inline const Worst& measured(const std::string& key, const std::function<Worst()>& run) {
  auto it = memo().find(key);
  if (it == memo().end()) it = memo().emplace(key, run()).first;
  return it->second;
}

// ---- inputs ----------------------------------------------------------------

// The angles next to the singularities of the axis-angle family.
inline const Q kSingularAngles[] = {0, 1e-12Q, 1e-8Q, ref::kPi - 1e-8Q, ref::kPi - 1e-12Q, ref::kPi};

inline ref::Qt scaled(ref::Rng& rng, const ref::Qt& q) {
  // Half the cases not of unit length: functions that use a quaternion as a
  // rotation normalise it.
  return rng.uniform(0, 1) < 0.5 ? q : ref::scale(q, rng.uniform(0.25, 4));
}

// Rounded quaternions for a regime (unit, or scaled).
inline std::vector<Quat> quats(Regime r, unsigned long long seed, bool allowScale = true) {
  ref::Rng rng(seed);
  std::vector<Quat> out;
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n) {
      const ref::Qt q = rng.unitQuat();
      out.push_back(ref::round(allowScale ? scaled(rng, q) : q));
    }
    return out;
  }
  for (Q t : kSingularAngles)
    for (int n = 0; n < kCasesPerSingularity; ++n) {
      const ref::Qt q = ref::quatFromAxisAngle(rng.unitVector(), t);
      out.push_back(ref::round(allowScale ? scaled(rng, q) : q));
    }
  return out;
}

// Rounded rotation matrices for a regime.
inline std::vector<Mat3> matrices(Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<Mat3> out;
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n) out.push_back(ref::round(ref::matrixFromQuat(rng.unitQuat())));
    return out;
  }
  for (Q t : kSingularAngles)
    for (int n = 0; n < kCasesPerSingularity; ++n)
      out.push_back(ref::round(ref::matrixFromAxisAngle(rng.unitVector(), t)));
  return out;
}

// ---- quaternions and matrices -----------------------------------------------

inline Worst matrixFromQuat(Regime r) {
  Worst w;
  for (const Quat& q : quats(r, 11)) {
    const Mat3 m = rotlab::matrixFromQuat(q);
    w.add(ref::maxError(m, ref::matrixFromQuat(ref::quad(q))), [&] { return "q = " + fmt(q); });
  }
  return w;
}

inline Worst quatFromMatrix(Regime r) {
  Worst w;
  for (const Mat3& m : matrices(r, 12)) {
    const Quat q = rotlab::quatFromMatrix(m);
    w.add(ref::maxErrorEitherSign(q, ref::quatFromMatrix(ref::quad(m))), [&] { return "m = " + fmt(m); });
  }
  return w;
}

inline Worst rotateVector(Regime r) {
  Worst w;
  ref::Rng rng(13);
  for (const Quat& q : quats(r, 14)) {
    const Vec3 v = ref::round(rng.unitVector());
    w.add(ref::maxError(rotlab::rotateVector(q, v), ref::rotate(ref::quad(q), ref::quad(v))),
          [&] { return "q = " + fmt(q) + ", v = " + fmt(v); });
  }
  return w;
}

inline Worst multiply(Regime r) {
  Worst w;
  const auto a = quats(r, 15, false), b = quats(r, 16, false);
  for (size_t n = 0; n < a.size(); ++n)
    w.add(ref::maxError(rotlab::multiply(a[n], b[n]), ref::mul(ref::quad(a[n]), ref::quad(b[n]))),
          [&] { return "a = " + fmt(a[n]) + ", b = " + fmt(b[n]); });
  return w;
}

// ---- Euler angles ----------------------------------------------------------

struct EulerCase {
  Vec3 angles;     // the input angles (doubles)
  ref::Qt quat;    // their rotation in quad
  ref::M3 matrix;  // its matrix, exactly locked when the case is
};

// Second angles next to each singular value of the sequence: exactly at it,
// 1e-10 from it (locked), and 2e-7, 1e-6, 1e-4, 1e-2 from it (not locked:
// there the first and third angles are defined, and each keeps full
// precision from a rotation given to full precision). Both sides.
inline std::vector<Q> secondAnglesNearLock(const ref::Seq& s) {
  std::vector<Q> out;
  const std::vector<Q> singular =
      s.proper() ? std::vector<Q>{0, ref::kPi} : std::vector<Q>{-ref::kPi / 2, ref::kPi / 2};
  for (Q b : singular) {
    out.push_back(b);
    for (Q d : {1e-10Q, 2e-7Q, 1e-6Q, 1e-4Q, 1e-2Q}) out.push_back(b + d), out.push_back(b - d);
  }
  return out;
}

inline EulerCase eulerCase(const ref::Seq& s, const Q a[3]) {
  ref::M3 m = ref::matrixFromEuler(s, a);
  // Entries that are 0 in exact arithmetic (exactly at lock) come out as 0
  // from sincosExact products, or as ~1e-35 from sums of products; make them 0.
  for (auto& row : m.a)
    for (Q& x : row)
      if (fabsq(x) < 1e-30Q) x = 0;
  return {Vec3(double(a[0]), double(a[1]), double(a[2])), ref::quatFromEuler(s, a), m};
}

// Angles to convert (doubles). Random: first and third angle in (-pi, pi),
// second over its range. Near-singular: the second angle from
// secondAnglesNearLock (rounded: the double nearest pi/2 is a locked input),
// the others random, and every first and third angle also at +-pi and 0.
inline std::vector<Vec3> eulerAngles(const ref::Seq& s, Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<Vec3> out;
  auto any = [&] { return rng.uniform(-rotlab::kPi, rotlab::kPi); };
  if (r == Regime::Random) {
    const double lo = s.proper() ? 0 : -rotlab::kPi / 2, hi = s.proper() ? rotlab::kPi : rotlab::kPi / 2;
    for (int n = 0; n < kRandomCases; ++n) out.push_back({any(), rng.uniform(lo, hi), any()});
    return out;
  }
  for (Q b : secondAnglesNearLock(s)) {
    for (int n = 0; n < kCasesPerSingularity / 2; ++n) out.push_back({any(), double(b), any()});
    for (double a : {-rotlab::kPi, 0.0, rotlab::kPi})
      for (double c : {-rotlab::kPi, 0.0, rotlab::kPi}) out.push_back({a, double(b), c});
  }
  return out;
}

// Near-singular rotations built in quad (exactly locked where the second
// angle is exactly singular), to read Euler angles from.
inline std::vector<EulerCase> eulerCases(const ref::Seq& s, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<EulerCase> out;
  for (Q b : secondAnglesNearLock(s))
    for (int n = 0; n < kCasesPerSingularity / 2; ++n) {
      const Q a[3] = {rng.uniform(-rotlab::kPi, rotlab::kPi), b, rng.uniform(-rotlab::kPi, rotlab::kPi)};
      out.push_back(eulerCase(s, a));
    }
  return out;
}

// Near-singular inputs to read Euler angles from: the cases above and the
// rotations of kSingularAngles (near identity, near and at half turns).
inline std::vector<Mat3> eulerInputMatrices(const ref::Seq& s, Regime r, unsigned long long seed) {
  std::vector<Mat3> out = matrices(r, seed);
  if (r == Regime::NearSingular)
    for (const EulerCase& c : eulerCases(s, seed + 1)) out.push_back(ref::round(c.matrix));
  return out;
}
inline std::vector<Quat> eulerInputQuats(const ref::Seq& s, Regime r, unsigned long long seed) {
  std::vector<Quat> out = quats(r, seed);
  ref::Rng rng(seed + 2);
  if (r == Regime::NearSingular)
    for (const EulerCase& c : eulerCases(s, seed + 1)) out.push_back(ref::round(scaled(rng, c.quat)));
  return out;
}

// Where the lock decision of the core and of the reference may differ by
// rounding (the second angle within a factor 2 of the 1e-7 threshold, or of
// the 2^-50 within which the third angle is 0: contract v1.2), the answer is
// legitimately either; those inputs are left out. Everywhere else the answer
// is determined by the (rounded) input.
inline bool decided(const ref::Seq& s, Q b) {
  const Q d = ref::distanceFromGimbalLock(s, b);
  const bool zeroThirdDecided = d <= 0x1p-51Q || d >= 0x1p-49Q;
  return zeroThirdDecided && (d <= 5e-8Q || d >= 2e-7Q * 0.99Q);
}

inline Err eulerErr(const rotlab::EulerAngles& e, const ref::Euler& t) {
  if (e.gimbalLock != t.gimbalLock) return {1, 1};  // a wrong lock decision is a gross error
  Err m;
  for (int n = 0; n < 3; ++n) m = maxErr(m, angleErr(e.angles[n], t.angles[n]));
  return m;
}

// The truth for a matrix is read off its entries (reference.hpp): near
// Tait-Bryan lock the first and third angles are atan2s of entries of size
// cos b, known to full relative precision, so the rounded matrix determines
// them to a few ulps (reference_test.cpp checks this).
inline Worst eulerFromMatrix(const std::string& name, Regime r) {
  const ref::Seq s = ref::seq(name);
  const rotlab::EulerSeq seq = *rotlab::parseEulerSeq(name);
  Worst w;
  for (const Mat3& m : eulerInputMatrices(s, r, 21)) {
    const ref::Euler t = ref::eulerFromMatrix(ref::quad(m), s);
    if (!decided(s, t.angles[1])) continue;
    w.add(eulerErr(rotlab::eulerFromMatrix(m, seq), t), [&] { return name + " m = " + fmt(m); });
  }
  return w;
}

inline Worst eulerFromQuat(const std::string& name, Regime r) {
  const ref::Seq s = ref::seq(name);
  const rotlab::EulerSeq seq = *rotlab::parseEulerSeq(name);
  Worst w;
  for (const Quat& q : eulerInputQuats(s, r, 22)) {
    const ref::Euler t = ref::eulerFromMatrix(ref::matrixFromQuat(ref::quad(q)), s);
    if (!decided(s, t.angles[1])) continue;
    w.add(eulerErr(rotlab::eulerFromQuat(q, seq), t), [&] { return name + " q = " + fmt(q); });
  }
  return w;
}

inline Worst matrixFromEuler(const std::string& name, Regime r) {
  const ref::Seq s = ref::seq(name);
  const rotlab::EulerSeq seq = *rotlab::parseEulerSeq(name);
  Worst w;
  for (const Vec3& v : eulerAngles(s, r, 24)) {
    const Q a[3] = {v.x, v.y, v.z};
    w.add(ref::maxError(rotlab::matrixFromEuler(seq, v), ref::matrixFromEuler(s, a)),
          [&] { return name + " angles = " + fmt(v); });
  }
  return w;
}

inline Worst quatFromEuler(const std::string& name, Regime r) {
  const ref::Seq s = ref::seq(name);
  const rotlab::EulerSeq seq = *rotlab::parseEulerSeq(name);
  Worst w;
  for (const Vec3& v : eulerAngles(s, r, 25)) {
    const Q a[3] = {v.x, v.y, v.z};
    w.add(ref::maxErrorEitherSign(rotlab::quatFromEuler(seq, v), ref::quatFromEuler(s, a)),
          [&] { return name + " angles = " + fmt(v); });
  }
  return w;
}

// ---- axis-angle and rotation vectors ----------------------------------------

// Axis-angle arguments: random axes of random length with angles in
// (-4 pi, 4 pi), or the singular angles (as doubles) and their negatives.
struct AxisAngleArg {
  Vec3 axis;
  double angle;
};
inline std::vector<AxisAngleArg> axisAngleArgs(Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<AxisAngleArg> out;
  auto axis = [&] { return ref::round(ref::scale(rng.unitVector(), rng.uniform(0.25, 4))); };
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n) out.push_back({axis(), rng.uniform(-4 * rotlab::kPi, 4 * rotlab::kPi)});
    return out;
  }
  for (Q t : kSingularAngles)
    for (int n = 0; n < kCasesPerSingularity; ++n) out.push_back({axis(), (n % 2 ? -1 : 1) * double(t)});
  for (int n = 0; n < kCasesPerSingularity; ++n) out.push_back({axis(), 2 * rotlab::kPi});
  return out;
}

inline Err axisAngleErr(const rotlab::AxisAngle& a, const ref::AxisAngle& t, bool signFree) {
  const double axis = signFree ? ref::maxErrorEitherSign(a.axis, t.axis) : ref::maxError(a.axis, t.axis);
  return maxErr(unitErr(axis), angleErr(a.angle, t.angle));
}

inline Worst quatFromAxisAngle(Regime r) {
  Worst w;
  for (const auto& c : axisAngleArgs(r, 31))
    w.add(ref::maxErrorEitherSign(rotlab::quatFromAxisAngle(c.axis, c.angle),
                                  ref::quatFromAxisAngle(ref::quad(c.axis), c.angle)),
          [&] { return "axis = " + fmt(c.axis) + ", angle = " + fmt(c.angle); });
  return w;
}

inline Worst matrixFromAxisAngle(Regime r) {
  Worst w;
  for (const auto& c : axisAngleArgs(r, 32))
    w.add(ref::maxError(rotlab::matrixFromAxisAngle(c.axis, c.angle),
                        ref::matrixFromAxisAngle(ref::quad(c.axis), c.angle)),
          [&] { return "axis = " + fmt(c.axis) + ", angle = " + fmt(c.angle); });
  return w;
}

inline Worst axisAngleFromQuat(Regime r) {
  Worst w;
  for (const Quat& q : quats(r, 33)) {
    // At w = 0 exactly the sign of the axis is free.
    w.add(axisAngleErr(rotlab::axisAngleFromQuat(q), ref::axisAngleFromQuat(ref::quad(q)), q.w == 0),
          [&] { return "q = " + fmt(q); });
  }
  return w;
}

inline Worst axisAngleFromMatrix(Regime r) {
  Worst w;
  for (const Mat3& m : matrices(r, 34)) {
    const ref::Qt t = ref::quatFromMatrix(ref::quad(m));
    w.add(axisAngleErr(rotlab::axisAngleFromMatrix(m), ref::axisAngleFromQuat(t), fabsq(t.w) < 1e-30Q),
          [&] { return "m = " + fmt(m); });
  }
  return w;
}

// Rotation vectors of random rotations (length up to pi), or of length
// kSingularAngles. (A longer argument is allowed, but then the rounding of
// its length alone moves the rotation by eps |v|; axis_angle_test.cpp checks
// those against the equivalent short vector instead.)
inline std::vector<Vec3> rotvecs(Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<Vec3> out;
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n) out.push_back(ref::round(ref::rotvecFromQuat(rng.unitQuat())));
    return out;
  }
  for (Q t : kSingularAngles)
    for (int n = 0; n < kCasesPerSingularity; ++n) out.push_back(ref::round(ref::scale(rng.unitVector(), t)));
  return out;
}

inline Worst quatFromRotvec(Regime r) {
  Worst w;
  for (const Vec3& v : rotvecs(r, 35))
    w.add(ref::maxErrorEitherSign(rotlab::quatFromRotvec(v), ref::quatFromRotvec(ref::quad(v))),
          [&] { return "v = " + fmt(v); });
  return w;
}

inline Worst matrixFromRotvec(Regime r) {
  Worst w;
  for (const Vec3& v : rotvecs(r, 36))
    w.add(ref::maxError(rotlab::matrixFromRotvec(v), ref::matrixFromRotvec(ref::quad(v))),
          [&] { return "v = " + fmt(v); });
  return w;
}

inline Worst rotvecFromQuat(Regime r) {
  Worst w;
  for (const Quat& q : quats(r, 37)) {
    const ref::V3 t = ref::rotvecFromQuat(ref::quad(q));
    const Vec3 v = rotlab::rotvecFromQuat(q);
    w.add(vectorErr(q.w == 0 ? ref::maxErrorEitherSign(v, t) : ref::maxError(v, t), t),
          [&] { return "q = " + fmt(q); });
  }
  return w;
}

inline Worst rotvecFromMatrix(Regime r) {
  Worst w;
  for (const Mat3& m : matrices(r, 38)) {
    const ref::Qt q = ref::quatFromMatrix(ref::quad(m));
    const ref::V3 t = ref::rotvecFromQuat(q);
    const Vec3 v = rotlab::rotvecFromMatrix(m);
    w.add(vectorErr(fabsq(q.w) < 1e-30Q ? ref::maxErrorEitherSign(v, t) : ref::maxError(v, t), t),
          [&] { return "m = " + fmt(m); });
  }
  return w;
}

// ---- vectors -------------------------------------------------------------

struct VectorPair {
  Vec3 a, b;
};
// Random pairs of random lengths, or b at an angle of 1e-12, 1e-8 (nearly
// parallel) or pi - 1e-8, pi - 1e-12 (nearly opposite) from a.
inline std::vector<VectorPair> vectorPairs(Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<VectorPair> out;
  auto len = [&] { return Q(rng.uniform(0.25, 4)); };
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n)
      out.push_back({ref::round(ref::scale(rng.unitVector(), len())), ref::round(ref::scale(rng.unitVector(), len()))});
    return out;
  }
  for (Q t : {1e-12Q, 1e-8Q, ref::kPi - 1e-8Q, ref::kPi - 1e-12Q})
    for (int n = 0; n < kCasesPerSingularity; ++n) {
      const ref::V3 a = rng.unitVector(), axis = rng.perpendicularTo(a);
      const ref::V3 b = ref::mul(ref::matrixFromAxisAngle(axis, t), a);
      out.push_back({ref::round(ref::scale(a, len())), ref::round(ref::scale(b, len()))});
    }
  return out;
}

inline Worst rotationBetween(Regime r) {
  Worst w;
  for (const auto& p : vectorPairs(r, 41))
    w.add(ref::maxError(rotlab::rotationBetween(p.a, p.b), ref::rotationBetween(ref::quad(p.a), ref::quad(p.b))),
          [&] { return "a = " + fmt(p.a) + ", b = " + fmt(p.b); });
  return w;
}

inline Worst rodrigues(Regime r) {
  Worst w;
  ref::Rng rng(42);
  for (const auto& c : axisAngleArgs(r, 43)) {
    const Vec3 v = ref::round(rng.unitVector());
    w.add(
        ref::maxError(rotlab::rodrigues(c.axis, c.angle, v), ref::rodrigues(ref::quad(c.axis), c.angle, ref::quad(v))),
        [&] { return "axis = " + fmt(c.axis) + ", angle = " + fmt(c.angle) + ", v = " + fmt(v); });
  }
  return w;
}

// ---- interpolation -------------------------------------------------------

struct QuatPair {
  Quat q0, q1;
  double t;
};
// Random pairs and t in [0, 1]; or q1 a rotation of 1e-12 or 1e-8 away from
// q0, with either sign (q0.q1 < 0), and q1 = -q0 exactly; t in {0, 1, 0.5}
// or random.
inline std::vector<QuatPair> quatPairs(Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<QuatPair> out;
  auto t = [&](int n) { return n % 4 == 0 ? 0.0 : n % 4 == 1 ? 1.0 : n % 4 == 2 ? 0.5 : rng.uniform(0, 1); };
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n) {
      const ref::Qt a = scaled(rng, rng.unitQuat()), b = scaled(rng, rng.unitQuat());
      out.push_back({ref::round(a), ref::round(b), rng.uniform(0, 1)});
    }
    return out;
  }
  for (Q angle : {0.0Q, 1e-12Q, 1e-8Q})
    for (Q sign : {1.0Q, -1.0Q})
      for (int n = 0; n < kCasesPerSingularity; ++n) {
        const ref::Qt a = rng.unitQuat();
        const ref::Qt b = ref::scale(ref::mul(ref::quatFromAxisAngle(rng.unitVector(), angle), a), sign);
        out.push_back({ref::round(a), ref::round(b), t(n)});
      }
  return out;
}

inline Worst slerp(Regime r) {
  Worst w;
  for (const auto& p : quatPairs(r, 51))
    w.add(ref::maxError(rotlab::slerp(p.q0, p.q1, p.t), ref::slerp(ref::quad(p.q0), ref::quad(p.q1), p.t)),
          [&] { return "q0 = " + fmt(p.q0) + ", q1 = " + fmt(p.q1) + ", t = " + fmt(p.t); });
  return w;
}

inline Worst nlerp(Regime r) {
  Worst w;
  for (const auto& p : quatPairs(r, 52))
    w.add(ref::maxError(rotlab::nlerp(p.q0, p.q1, p.t), ref::nlerp(ref::quad(p.q0), ref::quad(p.q1), p.t)),
          [&] { return "q0 = " + fmt(p.q0) + ", q1 = " + fmt(p.q1) + ", t = " + fmt(p.t); });
  return w;
}

// ---- nearest rotation ------------------------------------------------------

// m = U diag(s) V^T with U, V random rotations, |s_3| the strictly smallest
// of |s| and every polar factor well conditioned (s_i + s_j and s_i - |s_3|
// at least 0.5). Random: s_1, s_2 in [1, 2], s_3 in [0.1, 0.5] or
// [-0.5, -0.1] (det < 0). Near-singular: perturbed rotations (s = 1 + 1e-8 ..
// 1e-4), rank 2 (s_3 = 0, rounded to a tiny s_3 of either sign), s_3 = +-1e-12,
// and s = (1, 1, -0.5). (An orthogonal reflection, s = (1, 1, -1), has no
// unique nearest rotation, and beside one the answer is ill-conditioned.)
// The truth is ref::nearestRotation of the rounded matrix.
inline std::vector<Mat3> polarInputs(Regime r, unsigned long long seed) {
  ref::Rng rng(seed);
  std::vector<Mat3> out;
  auto push = [&](Q s1, Q s2, Q s3) {
    const ref::M3 u = ref::matrixFromQuat(rng.unitQuat()), v = ref::matrixFromQuat(rng.unitQuat());
    const ref::M3 d = {{{s1, 0, 0}, {0, s2, 0}, {0, 0, s3}}};
    out.push_back(ref::round(ref::mul(ref::mul(u, d), ref::transpose(v))));
  };
  if (r == Regime::Random) {
    for (int n = 0; n < kRandomCases; ++n)
      push(rng.uniform(1, 2), rng.uniform(1, 2), (n % 2 ? 1 : -1) * rng.uniform(0.1, 0.5));
    return out;
  }
  for (int n = 0; n < kCasesPerSingularity; ++n) {
    for (double e : {1e-8, 1e-6, 1e-4})
      push(1 + e * rng.uniform(-1, 1), 1 + e * rng.uniform(-1, 1), 1 + e * rng.uniform(-1, 1));
    push(rng.uniform(1, 2), rng.uniform(1, 2), 0);
    push(rng.uniform(1, 2), rng.uniform(1, 2), 1e-12Q);
    push(rng.uniform(1, 2), rng.uniform(1, 2), -1e-12Q);
    push(1, 1, -0.5Q);
  }
  return out;
}

inline Worst nearestRotation(Regime r) {
  Worst w;
  for (const Mat3& m : polarInputs(r, 61))
    w.add(ref::maxError(rotlab::nearestRotation(m), ref::nearestRotation(ref::quad(m))),
          [&] { return "m = " + fmt(m); });
  return w;
}

// ---- the table -----------------------------------------------------------

// One row per core function: what is compared, and the probe.
struct Row {
  const char* function;
  const char* compared;
  Worst (*run)(Regime) = nullptr;
  Worst (*runSeq)(const std::string&, Regime) = nullptr;  // per Euler sequence
};

inline const std::vector<Row>& table() {
  static const std::vector<Row> rows = {
      {"matrixFromQuat", "matrix entries", matrixFromQuat},
      {"quatFromMatrix", "quaternion (either sign)", quatFromMatrix},
      {"rotateVector", "rotated unit vector", rotateVector},
      {"multiply", "product of unit quaternions", multiply},
      {"matrixFromEuler", "matrix entries", nullptr, matrixFromEuler},
      {"quatFromEuler", "quaternion (either sign)", nullptr, quatFromEuler},
      {"eulerFromMatrix", "three angles", nullptr, eulerFromMatrix},
      {"eulerFromQuat", "three angles", nullptr, eulerFromQuat},
      {"quatFromAxisAngle", "quaternion (either sign)", quatFromAxisAngle},
      {"matrixFromAxisAngle", "matrix entries", matrixFromAxisAngle},
      {"axisAngleFromQuat", "unit axis and angle", axisAngleFromQuat},
      {"axisAngleFromMatrix", "unit axis and angle", axisAngleFromMatrix},
      {"quatFromRotvec", "quaternion (either sign)", quatFromRotvec},
      {"matrixFromRotvec", "matrix entries", matrixFromRotvec},
      {"rotvecFromQuat", "rotation vector", rotvecFromQuat},
      {"rotvecFromMatrix", "rotation vector", rotvecFromMatrix},
      {"rotationBetween", "quaternion", rotationBetween},
      {"rodrigues", "rotated unit vector", rodrigues},
      {"nearestRotation", "matrix entries", nearestRotation},
      {"slerp", "quaternion", slerp},
      {"nlerp", "quaternion", nlerp},
  };
  return rows;
}

inline const Row& row(const std::string& function) {
  for (const Row& r : table())
    if (function == r.function) return r;
  std::fprintf(stderr, "no accuracy probe for %s\n", function.c_str());
  std::abort();
}

// Memoised: a run of the whole binary measures each probe once.
inline const Worst& measure(const std::string& function, const std::string& seq, Regime r) {
  const Row& p = row(function);
  return measured(function + "[" + seq + "]/" + name(r), [&] { return p.runSeq(seq, r); });
}
inline const Worst& measure(const std::string& function, Regime r) {
  const Row& p = row(function);
  return measured(function + "/" + name(r), [&] {
    if (p.run) return p.run(r);
    Worst w;  // the worst over the 24 sequences
    for (const char* s : ref::kSequences) w.merge(measure(function, s, r), s);
    return w;
  });
}

// The target of a regime, on the error it asserts.
inline double target(Regime r) { return r == Regime::Random ? kUnitTarget : kSingularTarget; }
inline double asserted(const Worst& w, Regime r) { return r == Regime::Random ? w.scaled : w.error; }
inline const std::string& assertedWhere(const Worst& w, Regime r) {
  return r == Regime::Random ? w.whereScaled : w.where;
}

}  // namespace acc
