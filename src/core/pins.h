// pins.h: a dancer's path made smooth through its pins (paper, section 6.1).
//
// The paper smooths the unconstrained samples by gradient descent; we solve the same smoothing
// exactly: the path is corrected by the natural cubic spline in time (the curve of least integrated
// squared second derivative) that is zero at the held frames (start, end, key formations) and moves
// each pinned frame onto its pin, so the pinned samples are met exactly and the rest of the path
// bends smoothly towards them.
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
