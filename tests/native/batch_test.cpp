// The batch loops (cpp/api/batch.cpp) natively, where pairs of items go
// through the kernels in SSE2 lanes: every item bit for bit what the
// single-item function gives, on ordinary and awkward inputs (non-unit and
// tiny or huge quaternions, angles at and beside multiples of pi/2, angles
// too large for the kernels, q0 = +-q1, t outside [0, 1], odd n), and the
// first bad item named. The wasm build's SIMD loops are checked the same
// way by tests/js/batch.test.js.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "api/batch.hpp"
#include "message.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/interpolation.hpp"
#include "rotlab/matrix.hpp"
#include "rotlab/quaternion.hpp"

namespace {

namespace batch = rotlab::api::batch;
using expect::describe;
using rotlab::Quat;
using rotlab::Vec3;

constexpr std::size_t kN = 20001;  // odd: the last item has no pair

struct Inputs {
  std::vector<double> angles, q0, q1, t, v, m;
};

Inputs make(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto pick = [&](int n) { return int(rng() % n); };
  const double pi = rotlab::kPi;
  Inputs in;
  for (std::size_t i = 0; i < kN; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double choices[] = {u(rng) * pi,  pi,    -pi,     pi / 2 + u(rng) * 1e-3, u(rng) * 1e-9, 0.0, -0.0,
                                u(rng) * 1e4, 1e300, 1.5 * pi};
      in.angles.push_back(choices[pick(10)]);
    }
    double q[4], h = 0;
    for (double& x : q) {
      x = u(rng);
      h += x * x;
    }
    const double scales[] = {1, 1, 1, 1, 2, 1e-200, 1e200, 1 + 1e-15};
    const double k = scales[pick(8)] / std::sqrt(h);
    for (double& x : q) in.q0.push_back(x * k);
    const int r = pick(10);
    for (int c = 0; c < 4; ++c) {
      const double a = in.q0[4 * i + c];
      in.q1.push_back(r == 0 ? a : r == 1 ? -a : r == 2 ? a + u(rng) * 1e-9 : u(rng));
    }
    const double ts[] = {u(rng), 0.0, 1.0, -0.5, 1.5};
    in.t.push_back(ts[pick(5)]);
    for (int c = 0; c < 3; ++c) in.v.push_back(u(rng) * (c == 2 ? 1e10 : 1));
    const Quat qm = rotlab::normalized(Quat(in.q1[4 * i], in.q1[4 * i + 1], in.q1[4 * i + 2], in.q1[4 * i + 3]));
    const rotlab::Mat3 mm = rotlab::matrixFromQuat(qm);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) in.m.push_back(rotlab::at(mm, a, b) * (pick(50) == 0 ? 1 + 1e-9 : 1));
  }
  return in;
}

bool sameBits(const double* a, const double* b, int n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }
Quat quat(const double* p) { return Quat(p[0], p[1], p[2], p[3]); }
void put(const Quat& q, double* p) {
  const double a[4] = {q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0};
  std::memcpy(p, a, sizeof a);
}

TEST(BatchNative, EveryItemIsTheSingleItemResult) {
  const Inputs in = make(3);
  std::vector<double> out(9 * kN), one(9);
  for (const char* seq : {"XYZ", "zyx", "ZXZ", "yxy"}) {
    ASSERT_EQ(describe(batch::quatFromEuler(seq, in.angles.data(), out.data(), kN)), "None");
    const auto s = rotlab::parseEulerSeq(seq);
    for (std::size_t i = 0; i < kN; ++i) {
      const double* a = &in.angles[3 * i];
      put(rotlab::quatFromEuler(*s, Vec3(a[0], a[1], a[2])), one.data());
      ASSERT_TRUE(sameBits(&out[4 * i], one.data(), 4)) << seq << " item " << i;
    }
  }
  ASSERT_EQ(describe(batch::matrixFromQuat(in.q0.data(), out.data(), kN)), "None");
  for (std::size_t i = 0; i < kN; ++i) {
    const rotlab::Mat3 m = rotlab::matrixFromQuat(quat(&in.q0[4 * i]));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        ASSERT_EQ(std::memcmp(&out[9 * i + 3 * a + b], &(one[0] = rotlab::at(m, a, b) + 0.0), 8), 0) << i;
  }
  ASSERT_EQ(describe(batch::slerp(in.q0.data(), in.q1.data(), in.t.data(), 0, out.data(), kN)), "None");
  for (std::size_t i = 0; i < kN; ++i) {
    put(rotlab::slerp(quat(&in.q0[4 * i]), quat(&in.q1[4 * i]), in.t[i]), one.data());
    ASSERT_TRUE(sameBits(&out[4 * i], one.data(), 4)) << "slerp item " << i;
  }
  ASSERT_EQ(describe(batch::rotateVectors(in.q0.data(), in.v.data(), out.data(), kN)), "None");
  for (std::size_t i = 0; i < kN; ++i) {
    const Vec3 r = rotlab::rotateVector(quat(&in.q0[4 * i]), Vec3(in.v[3 * i], in.v[3 * i + 1], in.v[3 * i + 2]));
    const double e[3] = {r.x + 0.0, r.y + 0.0, r.z + 0.0};
    ASSERT_TRUE(sameBits(&out[3 * i], e, 3)) << "rotate item " << i;
  }
  // A few matrices are 1e-9 off a rotation: the first of them is the error.
  std::size_t firstBad = kN;
  for (std::size_t i = 0; i < kN && firstBad == kN; ++i)
    if (!rotlab::checkMatrix(rotlab::fromRowMajor(&in.m[9 * i])).isRotation) firstBad = i;
  std::vector<double> good(in.m.begin(), in.m.begin() + 9 * firstBad);
  ASSERT_EQ(describe(batch::quatFromMatrix(good.data(), out.data(), firstBad)), "None");
  for (std::size_t i = 0; i < firstBad; ++i) {
    put(rotlab::quatFromMatrix(rotlab::fromRowMajor(&good[9 * i])), one.data());
    ASSERT_TRUE(sameBits(&out[4 * i], one.data(), 4)) << "quatFromMatrix item " << i;
  }
}

TEST(BatchNative, TheFirstBadItemIsNamed) {
  // The code, then the function, the array and the item's index (and for a
  // matrix its orthogonality error, the tolerance and its determinant).
  std::vector<double> q = {1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, out(36);
  EXPECT_EQ(describe(batch::matrixFromQuat(q.data(), out.data(), 4)),
            "BATCH_ITEM_ZERO_QUATERNION batch.matrixFromQuat quats 2");
  EXPECT_EQ(describe(batch::eulerFromQuat(q.data(), "ZYX", out.data(), 4)),
            "BATCH_ITEM_ZERO_QUATERNION batch.eulerFromQuat quats 2");
  q[5] = NAN;
  EXPECT_EQ(describe(batch::matrixFromQuat(q.data(), out.data(), 4)),
            "BATCH_ITEM_NOT_FINITE batch.matrixFromQuat quats 1");
  std::vector<double> m = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, -1};
  const rotlab::Message reflection = batch::quatFromMatrix(m.data(), out.data(), 2);
  EXPECT_EQ(describe(reflection), "BATCH_ITEM_NOT_A_ROTATION batch.quatFromMatrix matrices 1 0 1e-06 -1");
  EXPECT_EQ(reflection.number(3), -1);  // the determinant, exactly
  m[9] = 1.001;                         // not orthogonal: the error, and det 1.001 * -1
  const rotlab::Message scaled = batch::quatFromMatrix(m.data(), out.data(), 2);
  ASSERT_EQ(describe(scaled).rfind("BATCH_ITEM_NOT_A_ROTATION batch.quatFromMatrix matrices 1 ", 0), 0u) << scaled;
  EXPECT_EQ(scaled.number(1), rotlab::checkMatrix(rotlab::fromRowMajor(&m[9])).orthogonalityError);
  EXPECT_GT(scaled.number(1), scaled.number(2));
  EXPECT_EQ(scaled.number(3), rotlab::checkMatrix(rotlab::fromRowMajor(&m[9])).determinant);
  m[4] = INFINITY;
  EXPECT_EQ(describe(batch::quatFromMatrix(m.data(), out.data(), 2)),
            "BATCH_ITEM_NOT_FINITE batch.quatFromMatrix matrices 0");
  // The second array, and t, are named too.
  const std::vector<double> good = {1, 0, 0, 0, 0, 1, 0, 0}, zero = {1, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(describe(batch::slerp(good.data(), zero.data(), nullptr, 0.5, out.data(), 2)),
            "BATCH_ITEM_ZERO_QUATERNION batch.slerp q1s 1");
  const std::vector<double> ts = {0.5, NAN};
  EXPECT_EQ(describe(batch::slerp(good.data(), good.data(), ts.data(), 0, out.data(), 2)),
            "BATCH_ITEM_NOT_FINITE batch.slerp t 1");
  EXPECT_EQ(describe(batch::slerp(good.data(), good.data(), nullptr, NAN, out.data(), 2)), "NOT_FINITE batch.slerp t");
  const std::vector<double> v = {1, 2, 3, 4, -INFINITY, 6};
  EXPECT_EQ(describe(batch::rotateVectors(good.data(), v.data(), out.data(), 2)),
            "BATCH_ITEM_NOT_FINITE batch.rotateVectors vectors 1");
  const std::vector<double> angles = {0.1, 0.2, 0.3, 0.4, 0.5, NAN};
  EXPECT_EQ(describe(batch::quatFromEuler("xyz", angles.data(), out.data(), 2)),
            "BATCH_ITEM_NOT_FINITE batch.quatFromEuler angles 1");
  EXPECT_EQ(describe(batch::quatFromEuler("xyx ", angles.data(), out.data(), 2)),
            "UNKNOWN_SEQUENCE batch.quatFromEuler seq xyx ");
}

}  // namespace
