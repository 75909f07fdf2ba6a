// SPDX-License-Identifier: MIT
// proof.h: whether a computed choreography keeps every pair of dancers at least the spacing limit
// apart over the whole dance, by how much, and what the input itself allows.
//
// proveSeparation(c, frames, times) takes a result's motion as checks.h does (frames: m >= 2
// formations of n points, file units; times: each frame's time in [0, 1], increasing), the dancers
// moving in a straight line at constant speed between frames, so that the closest approach of a
// pair between two frames is exact (approaches.h). Distances are in metres (metresPerFileUnit).
//   closest:  the closest approach of any pair over the whole dance: {a < b, distance, t}, the
//             least distance first, then the earliest time, then the least (a, b); none (found
//             false) with fewer than two dancers;
//   straight: the same for straight lines at constant speed between the held formations (c's
//             frames with motion linear, frames.h: a pinned dancer's path bent through its pins, as
//             motion linear draws it; the paths the solver's separation, separation.h, measures
//             itself against);
//   kept:     closest.distance >= c.limits.spacing (true with fewer than two dancers);
//   margin:   closest.distance - c.limits.spacing, negative when a pair comes closer (0 with fewer
//             than two dancers);
//   forbidding: every pair of places the input holds at one time closer than c.limits.spacing: two
//             dancers of the start, of the end or of a key formation, or two pins at one time (a
//             pin at a key formation's time is that formation's place). No motion keeps those
//             apart; sorted by time, then (a, b).
// The search for the closest pair looks first within the limit (or a sixteenth of the start's
// closest pair, where that is farther), so where a pair comes closer it costs what the spacing check
// does; where none does, it looks again within the closest pair of the start formation, a distance
// the dance reaches, so the cost stays that of a check at the dance's own spacing.
// Inputs must be valid (validation.h: checkChoreography; frames and times as checkFrames takes
// them, with c's n dancers); nothing is thrown.
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

struct ClosestPair {
  bool found = false;
  int a = 0, b = 0;
  double distance = 0;  // metres
  double t = 0;
};

enum class Held { Start, Formation, Pins, End };

struct HeldTooClose {
  int a = 0, b = 0;
  double distance = 0;  // metres
  double t = 0;
  Held held = Held::Start;
  int formation = -1;  // the key formation's index where held is Formation
};

struct SeparationProof {
  ClosestPair closest;
  ClosestPair straight;
  bool kept = true;
  double margin = 0;  // metres
  std::vector<HeldTooClose> forbidding;
};

SeparationProof proveSeparation(const Choreography& c, const std::vector<Formation>& frames,
                                const std::vector<double>& times);

// The closest approach of any pair of the frames (dancers straight between frames), as
// SeparationProof's closest, in file units; searched first within `limit` (file units, > 0) as
// above.
ClosestPair closestApproach(const std::vector<Formation>& frames, const std::vector<double>& times, double limit);

}  // namespace samba
