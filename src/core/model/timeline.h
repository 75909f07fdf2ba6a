// SPDX-License-Identifier: MIT
// timeline.h: when a choreography's frames are, and where its pins and key formations fall.
//
// Frames are uniform in time, k / (f + 1) for k = 0..f + 1, except that every pin or key formation
// time (strictly inside (0, 1)) gets a frame of its own: the nearest intermediate frame moves to it
// (by at most half a frame spacing), or, when an earlier time already took that frame, a frame is
// added there. So a pin between two frames is met at its own time, not at the nearest frame.
// Output: the increasing frame times (0 first, 1 last), the frame of each key formation and the
// frame of each pin, in the choreography's order.
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

struct Timeline {
  std::vector<double> times;
  std::vector<int> formationFrames;
  std::vector<int> pinFrames;
};

Timeline buildTimeline(const Choreography& choreography);

// The time of frame b between frames a < b < c, as a fraction of [t_a, t_c]: exactly
// (b - a) / (c - a) when all three are at their uniform times k / m (m + 1 frames; in floating point
// the times would give 0.5 only to rounding, and 1/2 has the fast exact power, affine.h), from their
// times otherwise.
double fractionBetween(const std::vector<double>& times, int a, int b, int c);

}  // namespace samba
