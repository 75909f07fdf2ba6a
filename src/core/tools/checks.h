// SPDX-License-Identifier: MIT
// checks.h: the spacing, speed and acceleration checks of a computed choreography, over the whole
// dance.
//
// checkDance(c, frames, times) measures the motion a result gives (frames: m >= 2 formations of n
// points, file units; times: each frame's time in [0, 1], increasing, as a Result holds them),
// with dancers moving in a straight line at constant speed between frames (the app draws a smooth
// curve through the frames, within a small part of a frame's step of that line).
// Metres come from c.stage (metresPerFileUnit, stage.h), seconds from c.timing (secondsPerTime).
//   spacing: every pair of dancers whose closest approach over the whole dance is under
//            c.limits.spacing metres, once each at its closest: {a < b, distance in metres, t}, t the
//            time of the closest approach (the first, if they stay that close), sorted by (a, b);
//   speed:   every dancer whose fastest speed between two frames is over c.limits.speed metres per
//            second, at its fastest: {dancer, speed in m/s, metres per count, t0 and t1: the times of
//            the two frames}, sorted by dancer;
//   fastest: the fastest dancer of all, as a speed warning (dancer 0 at speed 0 when nobody moves);
//   acceleration: every dancer whose largest acceleration is over c.limits.acceleration metres per
//            second squared, at its largest: {dancer, acceleration in m/s^2, t0, t and t1: the
//            times of the frames of its two steps}, sorted by dancer. A dancer's acceleration at
//            frame k (0 < k < m - 1) is the change of its velocity from the step before the frame
//            to the step after it, over the mean of the two steps' durations:
//              |(p[k+1] - p[k]) / d2 - (p[k] - p[k-1]) / d1| / ((d1 + d2) / 2),
//            d1 and d2 the steps' durations in seconds: exact for motion at a constant
//            acceleration (a parabola in time, whatever the two durations), and within a part
//            (w d)^2 / 12 of r w^2 on a circle of radius r at angular speed w, frames d apart. Where
//            a path turns at a frame (straight lines at a key formation), it is the turn's change
//            of velocity spread over a step, as fast as the frames say;
//   largestAcceleration: the dancer of the largest acceleration of all, as an acceleration warning
//            (dancer 0 at 0 when nobody's velocity changes, as with fewer than three frames);
//   offStage: every dancer that leaves c.stage's rectangle by more than a micrometre, once each at
//            its farthest from it: {dancer, distance in metres, t, the place (file units), the edge
//            it is past as drawn (the one it is farthest past, where it is beyond a corner)}, sorted
//            by dancer. The rectangle is convex, so a path straight between frames is farthest from
//            it at a frame: frames are all there is to look at.
// The closest approach between two frames is exact for the straight-line motion, and pairs are
// found as approaches.h finds them, so the cost grows with the dancers times their paths' length
// over the limit (for a crowd at a bounded density), not with the pairs.
// Inputs must be valid (validation.h: checkChoreography, and frames and times as checkFrames
// takes them, with c's n dancers); nothing is thrown.
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

struct SpacingWarning {
  int a = 0, b = 0;
  double distance = 0;  // metres
  double t = 0;
};

struct SpeedWarning {
  int dancer = 0;
  double speed = 0;          // metres per second
  double metresPerCount = 0;
  double t0 = 0, t1 = 0;     // between the frames at these times
};

struct AccelerationWarning {
  int dancer = 0;
  double acceleration = 0;      // metres per second squared
  double t0 = 0, t = 0, t1 = 0;  // the steps from the frame at t0 to the one at t and on to t1
};

enum class Edge { Left, Right, Top, Bottom };

struct OffStageWarning {
  int dancer = 0;
  double distance = 0;  // metres
  double t = 0;
  Point at = Point::Zero();
  Edge edge = Edge::Left;
};

struct DanceChecks {
  std::vector<SpacingWarning> spacing;
  std::vector<SpeedWarning> speed;
  SpeedWarning fastest;
  std::vector<AccelerationWarning> acceleration;
  AccelerationWarning largestAcceleration;
  std::vector<OffStageWarning> offStage;
};

DanceChecks checkDance(const Choreography& choreography, const std::vector<Formation>& frames,
                       const std::vector<double>& times);

}  // namespace samba
