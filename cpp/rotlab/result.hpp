// Result<T>: a value or a Message, never an exception.
//
// Emscripten 3.1.6 leaks wasm stack and heap on every C++ exception that
// reaches JavaScript, so the core reports failure by value; the JavaScript
// wrapper turns the message's code and params into an Error.
#pragma once

#include <utility>

#include "message.hpp"

namespace rotlab {

template <typename T>
struct Result {
  T value{};
  Message error;  // code None on success

  bool ok() const { return error.code == Code::None; }
  static Result fail(Message message) {
    Result r;
    r.error = std::move(message);
    return r;
  }
  static Result of(T v) {
    Result r;
    r.value = std::move(v);
    return r;
  }
};

}  // namespace rotlab
