// The RotLab core compiled natively (g++ -O3, the same sources and flags as
// the wasm build), timed on the same batch functions the wasm module exports:
// the limit the wasm numbers are measured against.
//
// Usage: native_bench N   -> one JSON line {"op": {"cpu": ns, "wall": ns}, ...}
// Each op runs once untimed (page faults, caches) and once timed; bench/run.cjs
// starts this program once per repetition, so native runs interleave with the
// JavaScript measurements.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "api/batch.hpp"

namespace {

// splitmix64: small, fast, good enough for test data.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return (next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double gauss() {
    const double u = 1 - uniform(), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * 3.14159265358979323846 * v);
  }
};

void randomQuats(Rng& r, std::vector<double>& q, std::size_t n) {
  q.resize(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    double a[4], s = 0;
    for (double& x : a) {
      x = r.gauss();
      s += x * x;
    }
    s = std::sqrt(s);
    for (int k = 0; k < 4; ++k) q[4 * i + k] = a[k] / s;
  }
}

double cpuNow() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

// CPU time (the primary measure, as in bench/run.cjs) and wall time, ns per item.
struct Time {
  double cpu, wall;
};

template <class F>
Time timeNs(F&& f, std::size_t n) {
  f();  // warm-up
  const double c0 = cpuNow();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = cpuNow();
  return {(c1 - c0) / n, std::chrono::duration<double, std::nano>(t1 - t0).count() / n};
}

void check(const rotlab::Message& e) {
  if (e) {
    std::fprintf(stderr, "native_bench: %s\n", std::string(rotlab::codeName(e.code)).c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  namespace b = rotlab::api::batch;
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  Rng r{12345};
  std::vector<double> euler(3 * n), q0, q1, t(n), m(9 * n), v(3 * n), outQ(4 * n), outM(9 * n), outV(3 * n);
  for (double& x : euler) x = (2 * r.uniform() - 1) * 3.14159265358979323846;
  randomQuats(r, q0, n);
  randomQuats(r, q1, n);
  for (double& x : t) x = r.uniform();
  for (double& x : v) x = r.gauss();
  check(b::matrixFromQuat(q0.data(), m.data(), n));

  const Time eq = timeNs([&] { check(b::quatFromEuler("XYZ", euler.data(), outQ.data(), n)); }, n);
  const Time qm = timeNs([&] { check(b::matrixFromQuat(q0.data(), outM.data(), n)); }, n);
  const Time mq = timeNs([&] { check(b::quatFromMatrix(m.data(), outQ.data(), n)); }, n);
  const Time sl = timeNs([&] { check(b::slerp(q0.data(), q1.data(), t.data(), 0, outQ.data(), n)); }, n);
  const Time rv = timeNs([&] { check(b::rotateVectors(q0.data(), v.data(), outV.data(), n)); }, n);
  // Something depends on the outputs, so nothing is optimised away.
  double sink = 0;
  for (std::size_t i = 0; i < n; i += 997) sink += outQ[4 * i] + outM[9 * i] + outV[3 * i];
  auto js = [](const char* name, Time t) {
    std::printf("\"%s\": {\"cpu\": %.4f, \"wall\": %.4f}, ", name, t.cpu, t.wall);
  };
  std::printf("{");
  js("eulerToQuat", eq);
  js("quatToMatrix", qm);
  js("matrixToQuat", mq);
  js("slerp", sl);
  js("rotateVectors", rv);
  std::printf("\"sink\": %.17g}\n", sink);
  return 0;
}
