// SPDX-License-Identifier: MIT
// measures.h: what a performer feels of a computed choreography, measured on its frames (the
// dancers moving straight between frames): how evenly each dancer paces its path and how much the
// fastest step exceeds straight lines' at constant speed. `samba-choreo bench lines` and the tests
// measure with these.
//
// Input: frames, a list of formations of n points each (the result's frames, at the result's
// times). A step is a dancer's move from one frame to the next.
#pragma once

#include "core/model/choreography.h"

#include <vector>

namespace samba {

// The largest, over the dancers that move (a path longer than `still`), of a dancer's fastest step
// over its mean step per unit time: 1 for a dancer at constant speed along its path; frames at
// uneven times are taken at their speeds.
double unevenPace(const std::vector<Formation>& frames, const std::vector<double>& times, double still);

// The fastest step of any dancer per unit time.
double fastestSpeed(const std::vector<Formation>& frames, const std::vector<double>& times);

// The largest distance between the same sample of two results of the same shape.
double largestShift(const std::vector<Formation>& a, const std::vector<Formation>& b);

// How well `frames` keep every pair of dancers apart: the least, over the pairs, of their closest
// approach in `frames` over min(limit, their closest approach in `straight`, the same dance on
// straight lines at constant speed), pairs whose target is 0 left out; infinity when none is
// within the limit (settings.apart, separation.h, promises at least 0.9).
double keptApart(const std::vector<Formation>& frames, const std::vector<Formation>& straight, double limit);

// The angle, in degrees, between two steps (of no length: 0).
double turnBetween(const Point& a, const Point& b);

// Dancer i's path about its held place at frame k (a key formation's or a pin's), from frame
// k - reach - 1 to k + reach + 1: the largest turn, in degrees, between two steps in a row that meet
// within reach frames of k (steps of no length left out), and the largest step away from the place
// on the way in or back towards it on the way out (0 when the distance to the place falls at every
// step in and rises at every step out).
struct ThroughPlace {
  double turn = 0, backtrack = 0;
};
ThroughPlace throughPlace(const std::vector<Formation>& frames, int k, int dancer, int reach);

}  // namespace samba
