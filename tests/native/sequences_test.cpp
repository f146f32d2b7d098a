// The sequence list of the playground's gimbal (rotlab/sequences.hpp): all
// 24 sequences in the wire's order, each with its kinds and its lock.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "expect.hpp"
#include "rotlab/euler.hpp"
#include "rotlab/message.hpp"
#include "rotlab/sequences.hpp"

namespace {

using rotlab::kPi;

TEST(EulerSequences, ListsAll24InTheWiresOrder) {
  const auto list = rotlab::eulerSequences();
  ASSERT_EQ(list.size(), 24u);
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(rotlab::sequenceNumber(list[i].seq), static_cast<int>(i)) << list[i].seq.name();
    names.insert(list[i].seq.name());
  }
  EXPECT_EQ(names.size(), 24u);
  EXPECT_EQ(list.front().seq.name(), "XYZ");
  EXPECT_EQ(list.back().seq.name(), "zyz");
}

class SequenceKinds : public ::testing::TestWithParam<std::string> {};

TEST_P(SequenceKinds, SayWhatTheStringSays) {
  const std::string s = GetParam();
  const auto info = rotlab::sequenceInfo(*rotlab::parseEulerSeq(s));
  EXPECT_EQ(info.intrinsic, std::isupper(static_cast<unsigned char>(s[0])) != 0);
  EXPECT_EQ(info.properEuler, s[0] == s[2]);
  EXPECT_EQ(info.seq.name(), s);
}

// The lock angles are where the core's own lock test says the second angle
// is locked, and the second angle's range is the one eulerFromMatrix
// returns: its ends are the two lock angles for both kinds.
TEST_P(SequenceKinds, LockWhereTheEulerFunctionsLock) {
  const auto seq = *rotlab::parseEulerSeq(GetParam());
  const auto info = rotlab::sequenceInfo(seq);
  EXPECT_EQ(rotlab::distanceFromGimbalLock(seq, info.lockAngle), 0.0);
  EXPECT_EQ(rotlab::distanceFromGimbalLock(seq, info.otherLock), 0.0);
  EXPECT_EQ(info.lockAngle, info.properEuler ? 0.0 : kPi / 2);
  EXPECT_EQ(std::min(info.lockAngle, info.otherLock), info.secondMin);
  EXPECT_EQ(std::max(info.lockAngle, info.otherLock), info.secondMax);
  const rotlab::Vec3 locked(0.3, info.lockAngle, 0.2);
  EXPECT_TRUE(rotlab::eulerFromMatrix(rotlab::matrixFromEuler(seq, locked), seq).gimbalLock);
  const rotlab::Vec3 free(0.3, (info.secondMin + info.secondMax) / 2, 0.2);
  const auto back = rotlab::eulerFromMatrix(rotlab::matrixFromEuler(seq, free), seq);
  EXPECT_FALSE(back.gimbalLock);
  EXPECT_GE(back.angles[1], info.secondMin);
  EXPECT_LE(back.angles[1], info.secondMax);
}

INSTANTIATE_TEST_SUITE_P(AllSequences, SequenceKinds, ::testing::ValuesIn(expect::allSequences()),
                         expect::SequenceName());

}  // namespace
