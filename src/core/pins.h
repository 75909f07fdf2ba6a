// pins.h: a dancer's path made smooth through its pins (paper, section 6.1).
//
// The paper smooths the unconstrained samples by gradient descent. Here a pinned dancer's path
// becomes Fritsch and Carlson's monotone cubic in time through its held places (start, key
// formations, end) and its pins, per coordinate: smooth, meeting every pin exactly, and between two
// of them each coordinate stays between their values, so the path never leaves the box of its held
// places. A natural spline of least curvature (tried first, on the first pass's path) swung paths by
// up to the stage's size past a pin near t = 0 or 1, and bending the first pass by a monotone
// correction still left 1 in 300 random dances a third of the stage off it. SAMBA's passes then
// steady the path among its neighbours (anchored.h).
// Input: the frames (one formation per time), their times, the held frames (increasing frame
// indices, first 0 and last the end frame) and, for one dancer, its pinned frames and places.
#pragma once

#include "choreography.h"

#include <vector>

namespace samba {

struct PinnedSample {
  int frame;
  Point at;
};

void bendThroughPins(std::vector<Formation>& frames, const std::vector<double>& times,
                     const std::vector<int>& heldFrames, int dancer,
                     std::vector<PinnedSample> pins);

}  // namespace samba
