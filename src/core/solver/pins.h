// SPDX-License-Identifier: MIT
// pins.h: a dancer's path made smooth through its pins (paper, section 6.1).
//
// The paper smooths the unconstrained samples by gradient descent. Here a pinned dancer's path
// becomes a shape-preserving Hermite cubic in time through its held places (start, key formations,
// end) and its pins (pins.cpp): smooth, meeting every pin exactly, its tangents built from the
// places' differences alone, so that the path turns, scales and moves with the input (a cubic per
// coordinate, as Fritsch and Carlson's monotone one is, depends on the floor's axes: turned by 10
// degrees, such a path moved by a third of the stage). On places along a line it is the monotone
// cubic, which never passes its knots; elsewhere it stays near the chords between them. A natural
// spline of least curvature (tried first, on the first pass's path) swung paths by up to the
// stage's size past a pin near t = 0 or 1. SAMBA's passes then steady the path among its neighbours
// (anchored.h).
// Input: the frames (one formation per time), their times, the held frames (increasing frame
// indices, first 0 and last the end frame) and, for one dancer, its pinned frames and places.
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

struct PinnedSample {
  int frame;
  Point at;
};

// The tangent (velocity) of a shape-preserving path at a place it passes between the velocity
// `before` (over an interval h0 up to it) and `after` (over h1 from it): H(|a|, |b|) (a / |a| + b / |b|)
// / 2, H the weighted harmonic mean of Fritsch and Butland (weights 2 h1 + h0 and h1 + 2 h0). Along
// the bisector of the turn, at most three times the slower speed, shrinking as the path turns more
// sharply, 0 where it turns straight back or stands still on either side; it turns and scales with
// the input. On a line it is Fritsch and Butland's tangent, which keeps a cubic monotone.
Point turningTangent(const Point& before, const Point& after, double h0, double h1);
// That tangent's H: the weighted harmonic mean of the two speeds, 0 where either stands.
double turningSpeed(const Point& before, const Point& after, double h0, double h1);

void bendThroughPins(std::vector<Formation>& frames, const std::vector<double>& times,
                     const std::vector<int>& heldFrames, int dancer,
                     std::vector<PinnedSample> pins);

}  // namespace samba
