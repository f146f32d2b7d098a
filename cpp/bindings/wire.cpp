// The wire's hand-written exports and the parts of wire.hpp that are not
// inline. See wire.hpp for the layout of io.
#include "bindings/wire.hpp"

#include <cstdlib>

#include "api/batch.hpp"

namespace wire {

double io[kIoSize];
std::vector<char> textArena(256);
std::deque<std::vector<double>> lists;
double scratch[kIoSize];

const std::string_view kSequences[24] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX",
                                         "YXY", "YZY", "ZXZ", "ZYZ", "xyz", "xzy", "yxz", "yzx",
                                         "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
const std::string_view kMethods[7] = {"matrix-lerp", "euler-lerp", "rotvec-lerp", "rotvec-offset",
                                      "quat-lerp",   "nlerp",      "slerp"};
const std::string_view kUnits[2] = {"deg", "rad"};
const std::string_view kOrders[2] = {"wxyz", "xyzw"};
const std::string_view kArcs[2] = {"shorter", "longer"};

TypedInput Reader::input() {
  using Kind = rotlab::RotationInput::Kind;
  TypedInput in{rotlab::RotationInput{static_cast<Kind>(static_cast<int>(num()))}, {}};
  const double* numbers = p;
  p += 9;
  auto& v = in.value;
  switch (v.kind) {
    case Kind::Matrix:
      v.matrix = rotlab::fromRowMajor(numbers);
      break;
    case Kind::Quat:
      v.quat = Quat(numbers[0], numbers[1], numbers[2], numbers[3]);
      break;
    case Kind::AxisAngle:
      v.vec = Vec3(numbers[0], numbers[1], numbers[2]);
      v.angle = numbers[3];
      break;
    default:
      v.vec = Vec3(numbers[0], numbers[1], numbers[2]);
      break;
  }
  in.seq = choice(kSequences);
  return in;
}

void put(Writer& w, const std::vector<rotlab::Message>& messages) {
  w.put(static_cast<double>(messages.size()));
  for (const auto& m : messages) {
    w.put(static_cast<double>(m.code));
    w.put(static_cast<double>(m.count()));
    for (int i = 0; i < m.count(); ++i) w.put(m.number(i));
  }
}

void put(Writer& w, const rotlab::RotationInput& in) {
  using Kind = rotlab::RotationInput::Kind;
  w.put(static_cast<double>(static_cast<int>(in.kind)));
  double numbers[9] = {};
  switch (in.kind) {
    case Kind::Matrix:
      for (int i = 0; i < 9; ++i) numbers[i] = rotlab::at(in.matrix, i / 3, i % 3);
      break;
    case Kind::Quat:
      numbers[0] = in.quat.w, numbers[1] = in.quat.x, numbers[2] = in.quat.y, numbers[3] = in.quat.z;
      break;
    default:
      numbers[0] = in.vec.x, numbers[1] = in.vec.y, numbers[2] = in.vec.z, numbers[3] = in.angle;
      break;
  }
  for (double x : numbers) w.put(x);
  w.put(in.seq);
}

namespace {
std::vector<std::string> failureTexts;
}

int fail(const rotlab::Message& error) {
  failureTexts = error.texts();
  double* p = io;
  *p++ = static_cast<double>(error.code);
  *p++ = error.count();
  for (int i = 0; i < error.count(); ++i) *p++ = error.number(i) + 0.0;  // no -0 in params either
  *p++ = static_cast<double>(failureTexts.size());
  for (const auto& t : failureTexts) {
    *p++ = static_cast<double>(reinterpret_cast<std::uintptr_t>(t.data()));
    *p++ = static_cast<double>(t.size());
  }
  return 1;
}

}  // namespace wire

extern "C" {

// Where io starts (a byte address).
EMSCRIPTEN_KEEPALIVE std::uintptr_t rl_io() { return reinterpret_cast<std::uintptr_t>(wire::io); }

// Room for n bytes of text arguments, at the address returned: it moves
// when it grows (keeping what is written), so the arguments give offsets.
EMSCRIPTEN_KEEPALIVE std::uintptr_t rl_textArena(double n) {
  auto& arena = wire::textArena;
  if (n > static_cast<double>(arena.size())) {
    if (!(n <= 1 << 30)) return 0;
    arena.resize(static_cast<std::size_t>(n));
  }
  return reinterpret_cast<std::uintptr_t>(arena.data());
}

}  // extern "C"
