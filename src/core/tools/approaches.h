// SPDX-License-Identifier: MIT
// approaches.h: every pair of dancers that comes within a distance of each other between two
// frames, with the dancers moving in a straight line at constant speed between frames.
//
// forEachCloseApproach(frames, limit, visit) calls visit(k, a, b, squaredDistance, s) once for each
// frame interval k (frames k and k + 1) and each pair a < b whose closest approach on it is under
// `limit` (file units, > 0): the squared distance at that approach and its place s in [0, 1] along
// the interval. The closest approach is exact for straight-line motion: the pair's relative
// position r + s (r' - r) is nearest the origin at s = -r.(r' - r) / |r' - r|^2, clamped. A step
// longer than the limit is cut into equal parts no longer than it (at most 1000), and pairs are
// found with a uniform grid (neighbour_grid.h) of each part's midpoints with cells of the limit
// plus the part's longest step, so the cost grows with the dancers times their paths' length over
// the limit, not with the pairs; a pair whose closest approach falls in two parts is visited for
// the nearer. The visits come in an order that depends on the frames alone: the same on every
// platform. frames: m >= 2 formations of n finite points.
#pragma once

#include "model/choreography.h"

#include <functional>
#include <vector>

namespace samba {

using ApproachVisitor = std::function<void(int interval, int a, int b, double squaredDistance, double along)>;

struct CloseApproach {
  double squared;  // the squared distance at the closest approach
  double along;    // its place along the interval, in [0, 1]
};

// The longest step of any dancer from frame `from` to frame `to`.
double largestStep(const Formation& from, const Formation& to);

// How many equal parts forEachCloseApproach cuts the interval from frame `from` to `to` into at this
// limit (each dancer's step no longer than it, at most 1000).
int approachParts(const Formation& from, const Formation& to, double limit);

// The closest approach of dancers a < b between from and to, the interval cut into `parts`, as
// forEachCloseApproach measures it (the same bits): for a caller that keeps its own list of pairs.
CloseApproach closestApproach(const Formation& from, const Formation& to, int a, int b, int parts);

// changed (optional, frame-major, one per sample): only the pairs with a dancer whose sample changed
// at either end of the interval are visited, and intervals with none are skipped.
void forEachCloseApproach(const std::vector<Formation>& frames, double limit, const ApproachVisitor& visit,
                          const std::vector<char>* changed = nullptr);

}  // namespace samba
