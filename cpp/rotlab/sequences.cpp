#include "sequences.hpp"

#include <string_view>

namespace rotlab {

SequenceInfo sequenceInfo(const EulerSeq& seq) {
  const bool proper = seq.proper();
  const double half = kPi / 2;
  return {
      seq, seq.intrinsic, proper, proper ? 0.0 : half, proper ? kPi : -half, proper ? 0.0 : -half, proper ? kPi : half};
}

std::vector<SequenceInfo> eulerSequences() {
  static constexpr std::string_view kNames[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX",
                                                "YXY", "YZY", "ZXZ", "ZYZ", "xyz", "xzy", "yxz", "yzx",
                                                "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  std::vector<SequenceInfo> out;
  out.reserve(std::size(kNames));
  for (const auto name : kNames) out.push_back(sequenceInfo(*parseEulerSeq(name)));
  return out;
}

}  // namespace rotlab
