// The 24 Euler sequences as the playground lists them, each with its kinds:
// Tait-Bryan (three different axes, XYZ) or proper Euler (first and third
// axis the same, ZXZ), intrinsic (upper case, the axes move with the object)
// or extrinsic (lower case, fixed world axes), and where its second angle
// locks. The conventions themselves are stated once, in euler.hpp.
#pragma once

#include <vector>

#include "euler.hpp"

namespace rotlab {

struct SequenceInfo {
  EulerSeq seq;
  bool intrinsic;
  bool properEuler;
  // The singular values of the second angle, where the first and third axes
  // lie along one line: +-pi/2 (Tait-Bryan) or 0 and pi (proper Euler).
  // lockAngle is the one a "Gimbal lock" button sets (pi/2 or 0), otherLock
  // the other (-pi/2 or pi).
  double lockAngle, otherLock;
  // The range of the second angle the core returns: [-pi/2, pi/2] or [0, pi].
  double secondMin, secondMax;
};

SequenceInfo sequenceInfo(const EulerSeq& seq);

// Intrinsic XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ, then the same
// twelve extrinsic: the order of the wire's sequence numbers.
std::vector<SequenceInfo> eulerSequences();

}  // namespace rotlab
