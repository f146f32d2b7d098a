// Message: what the core says to a person — an error of a call or a warning
// of a result — as data: a code and its params, never a sentence. The
// sentences, in every language, are written in JavaScript from the code and
// the params (js/messages/), so that no sentence is written twice and the
// core holds no prose.
//
// Params travel in the order wire/codes lists them: numbers (angles in
// radians, sequences as their wire number) by put(), strings by text(). Make a message with the maker of its code
// (messages.gen.hpp), which takes the params in that order.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "codes.gen.hpp"

namespace rotlab {

struct EulerSeq;

// A sequence's number on the wire: its place in wire/schema.cjs's list.
int sequenceNumber(const EulerSeq& seq);

struct Message {
  Code code = Code::None;

  Message() = default;
  explicit Message(Code c) : code(c) {}
  Message(const Message& other) : code(other.code), params_(other.params_ ? new Params(*other.params_) : nullptr) {}
  Message(Message&&) noexcept = default;
  Message& operator=(const Message& other) {
    if (this != &other) *this = Message(other);
    return *this;
  }
  Message& operator=(Message&&) noexcept = default;

  Message& put(double x) {
    Params& p = params();
    p.numbers[p.count++] = x;
    return *this;
  }
  Message& text(std::string_view s) {
    params().texts.emplace_back(s);
    return *this;
  }
  Message& sequence(const EulerSeq& seq) { return put(sequenceNumber(seq)); }

  // Moves a number param (parseRotation moves the parser's positions to the
  // whole text).
  void setNumber(int i, double x) { params().numbers[i] = x; }

  int count() const { return params_ ? params_->count : 0; }
  double number(int i) const { return params_->numbers[i]; }
  // The texts, in order; the api layer fills in the function and the
  // argument of a message that starts with them (the parser's).
  const std::vector<std::string>& texts() const { return params_ ? params_->texts : kNoTexts; }
  std::vector<std::string>& texts() { return params().texts; }

  explicit operator bool() const { return code != Code::None; }

 private:
  // The params live apart, so that a Message with none — the one inside
  // every successful Result — is two words, built and moved for free.
  // Its destructor is out of line (message.cpp), so that the many places a
  // Message may be destroyed or replaced stay a test for null.
  struct Params {
    int count = 0;
    std::array<double, kMessageNumbers> numbers{};
    std::vector<std::string> texts;
    Params() = default;
    Params(const Params&) = default;
    ~Params();
  };
  Params& params() {
    if (!params_) params_.reset(new Params);
    return *params_;
  }
  static const std::vector<std::string> kNoTexts;
  std::unique_ptr<Params> params_;
};

}  // namespace rotlab
