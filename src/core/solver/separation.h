// SPDX-License-Identifier: MIT
// separation.h: keeps a steadied choreography's dancers at least as far apart as straight lines
// would keep them (docs/solver.md, "Apart").
//
// Every pair of dancers a, b keeps, over the whole dance (the dancers moving straight between
// frames, as approaches.h measures them), at least
//     target_ab = min(d, c_ab),
// d the piece's spacing limit (c.limits.spacing metres, in file units by c.stage: stage.h), c_ab the
// closest approach of the pair on its straight lines at constant speed (motion LINEAR through the
// same held places and frame times; frames.h). Straight lines meet it by definition, so it can
// always be met. keepApart moves each dancer's samples towards its straight line,
//     P = S + beta (L - S),  beta in [0, 1] per sample,
// S the steadied frames and L the straight ones, where and as much as a pair needs: beta starts at 0
// (S untouched wherever every pair keeps within a few percent of its target) and, in rounds, is raised
// for both dancers of each pair that comes too close on a frame interval, in proportion to how much
// too close, over a window of the dance's time about that moment, falling off smoothly (constants and
// their measurements in tuning.h). A dancer still too close after 30 rounds goes straight for
// the whole dance; on straight lines every pair keeps its target. Held samples are their own straight
// lines (S = L there) and never move. The result keeps every pair at least 0.91 of its target.
// Where every pair keeps at least 0.94 of its target, nothing moves.
//
// Inputs: a valid choreography c, `straight` its straight frames and `frames` the steadied ones (the
// same times, `times`). Output: frames moved in place; how many samples moved and the rounds.
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

struct Separation {
  long moved = 0;  // samples moved towards their straight lines
  int rounds = 0;  // rounds of raising beta (0: every pair was apart)
};

Separation keepApart(const Choreography& c, const std::vector<Formation>& straight, const std::vector<double>& times,
                     std::vector<Formation>& frames);

// The spacing limit of c in file units (c.limits.spacing metres on c.stage).
double spacingLimit(const Choreography& c);

}  // namespace samba
