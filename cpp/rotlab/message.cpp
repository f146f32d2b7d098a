#include "message.hpp"

#include "euler.hpp"

namespace rotlab {

// The wire numbers sequences by wire/schema.cjs's list: XYZ XZY YXZ YZX ZXY
// ZYX (Tait-Bryan), then XYX XZX YXY YZY ZXZ ZYZ (proper Euler), intrinsic,
// then the same in lower case. Within each group of six the first axis
// picks a pair and the second axis the one of the pair: the other remaining
// axis 3 - a0 - a1 (the third one for Tait-Bryan) is below or above it.
int sequenceNumber(const EulerSeq& seq) {
  const int a0 = seq.axes[0], a1 = seq.axes[1];
  return (seq.intrinsic ? 0 : 12) + (seq.proper() ? 6 : 0) + 2 * a0 + (a1 > 3 - a0 - a1 ? 1 : 0);
}

const std::vector<std::string> Message::kNoTexts;

Message::Params::~Params() = default;

}  // namespace rotlab
