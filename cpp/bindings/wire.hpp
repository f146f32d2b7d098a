// The wire between JavaScript and rotlab::api, the hand-written half: where
// the numbers travel and how each kind is read and written. The other half
// (one export per function, one writer per result struct) is generated from
// wire/schema.cjs into wire.gen.cpp; js/wire.cjs is the JavaScript side.
//
// Every call goes through `io`, a static buffer of doubles in wasm memory:
// JavaScript writes the arguments there in the schema's order and calls the
// function's export with no arguments; the export writes the result (or the
// error's code and params) back from io[0] and returns 0 (or 1). Nothing
// throws: in Emscripten 3.1.6 a C++ exception or val::throw_ that reaches
// JavaScript leaks wasm stack and heap on every call, so errors travel as
// data and js/wire.cjs throws the Error.
#pragma once

#include <emscripten/emscripten.h>

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/api.hpp"
#include "rotlab/message.hpp"

namespace wire {

using rotlab::Mat3;
using rotlab::Quat;
using rotlab::Vec3;

constexpr int kIoSize = 512;
extern double io[kIoSize];
// The UTF-8 of the call's text arguments, one after the other.
extern std::vector<char> textArena;

// The names of a choice (wire/schema.cjs's lists), by wire number.
extern const std::string_view kSequences[24];
extern const std::string_view kMethods[7];
extern const std::string_view kUnits[2];
extern const std::string_view kOrders[2];
extern const std::string_view kArcs[2];

// analyze's input: the tag says which form (0 matrix, 1 quat, 2 euler,
// 3 axis-angle, 4 rotation vector), then 9 numbers, then the Euler
// sequence as a choice.
struct TypedInput {
  rotlab::RotationInput value;
  std::string_view seq;
};

struct ReportedEuler {
  rotlab::EulerSeq seq;
  rotlab::EulerAngles euler;
};

// Reads the arguments from io in order. Each kind takes a fixed number of
// slots, the same as js/wire.cjs writes (scripts/gen-wire.mjs ARG_SLOTS).
struct Reader {
  const double* p = io;
  double num() { return *p++; }
  bool flag() { return *p++ != 0; }
  Vec3 vec3() {
    const Vec3 v(p[0], p[1], p[2]);
    p += 3;
    return v;
  }
  Quat quat() {
    const Quat q(p[0], p[1], p[2], p[3]);
    p += 4;
    return q;
  }
  Mat3 mat3() {
    const Mat3 m = rotlab::fromRowMajor(p);
    p += 9;
    return m;
  }
  // A wire number (>= 0), or -1 and the string as typed (not one of the
  // names: the api layer says what is wrong with it).
  template <std::size_t N>
  std::string_view choice(const std::string_view (&names)[N]) {
    const double i = p[0];
    p += 1;
    const std::string_view typed = text();
    return i >= 0 && i < N ? names[static_cast<std::size_t>(i)] : typed;
  }
  // Where in the text arena (an offset: the arena may move while later
  // arguments of the same call are written) and how many bytes.
  std::string_view text() {
    const auto offset = static_cast<std::size_t>(p[0]);
    const auto n = static_cast<std::size_t>(p[1]);
    p += 2;
    return {textArena.data() + offset, n};
  }
  // An option without a default: presence, then the value.
  std::optional<double> optionalNum() {
    const bool present = p[0] != 0;
    const double v = p[1];
    p += 2;
    return present ? std::optional<double>(v) : std::nullopt;
  }
  TypedInput input();
};

// Writes a result into io from io[0], in the order js/wire.gen.cjs reads.
struct Writer {
  double* p = io;
  // + 0.0 turns -0 into +0 (and changes nothing else): JavaScript tells them
  // apart (Object.is, Jest's toEqual), and -0 means nothing for a rotation.
  void put(double x) { *p++ = x + 0.0; }
  void put(bool b) { *p++ = b ? 1 : 0; }
  void put(const Vec3& v) {
    for (int i = 0; i < 3; ++i) put(v[i]);
  }
  void put(const Quat& q) {
    put(q.w);
    put(q.x);
    put(q.y);
    put(q.z);
  }
  void put(const Mat3& m) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) put(rotlab::at(m, i, j));
  }
  void put(const rotlab::EulerSeq& s) { *p++ = rotlab::sequenceNumber(s); }
  void present(bool b) { put(b); }
};

// Where the lists of variable length of the last result are kept (until the
// next function with a list in its result: its export clears them first, so
// the other calls pay nothing), and where each list item is written
// before it is appended there. A list item holds no list of its own
// (scripts/gen-wire.mjs checks), so one scratch suffices.
extern std::deque<std::vector<double>> lists;
extern double scratch[kIoSize];

// Every kind is written by put(w, value): the primitives by the Writer, the
// structs by the writers generated from the schema (wire.gen.cpp).
template <typename T>
void put(Writer& w, const T& value) {
  w.put(value);
}
// A count, then each message: code, how many numbers, the numbers.
void put(Writer& w, const std::vector<rotlab::Message>& messages);
// parseRotation's result, in the layout of analyze's input (Reader::input):
// the tag, 9 numbers, the Euler sequence's number.
void put(Writer& w, const rotlab::RotationInput& in);
// A list of any length (kind list:<item> in wire/schema.cjs), as a result
// or a field of one: its items are stored apart, and io gets where they
// start and how many there are.
template <typename T>
void put(Writer& w, const std::vector<T>& items) {
  std::vector<double>& list = lists.emplace_back();
  for (const auto& item : items) {
    Writer each{scratch};
    put(each, item);
    list.insert(list.end(), scratch, each.p);
  }
  w.put(static_cast<double>(reinterpret_cast<std::uintptr_t>(list.data())));
  w.put(static_cast<double>(items.size()));
}

// An error as data: io gets the code, how many numbers, the numbers, how
// many texts, and each text's address and length (kept until the next
// failure).
int fail(const rotlab::Message& error);

template <typename T>
int finish(const rotlab::Result<T>& r) {
  if (!r.ok()) return fail(r.error);
  Writer w;
  put(w, r.value);
  return 0;
}

}  // namespace wire
