// Result<T>: a value or a message for a person, never an exception.
//
// Emscripten 3.1.6 leaks wasm stack and heap on every C++ exception that
// reaches JavaScript, so the core reports failure by value; the JavaScript
// wrapper turns a message into an Error.
#pragma once

#include <string>
#include <utility>

namespace rotlab {

template <typename T>
struct Result {
  T value{};
  std::string error;  // empty on success

  bool ok() const { return error.empty(); }
  static Result fail(std::string message) {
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
