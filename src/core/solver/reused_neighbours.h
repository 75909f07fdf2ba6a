// SPDX-License-Identifier: MIT
// reused_neighbours.h: a formation's neighbour lists (neighbours.h) kept from pass to pass of the
// steady solver, whose places move little from one pass to the next. ReusedNeighbours lists each
// dancer's candidates, the dancers within (1 + kSkin) r, and while no dancer has moved kSkin r / 2
// since, every dancer now within r of another was within (1 + kSkin) r of it then, so weighing the
// candidates at the current places, in their dancer order, gives the same lists and weights (the
// same bits). Else, and where the candidates would be more than kMostReusedPerDancer a dancer on
// average (a small stage, where every dancer is weighed anyway), it lists them anew.
#pragma once

#include "solver/formation_neighbours.h"

#include <vector>

namespace samba {

// How far beyond r ReusedNeighbours lists candidates, in radii (a quarter, not tuned): a dancer then
// weighs about (1 + kSkin)^2 = 1.6 times its neighbours, and (by a counter beside the solver) the
// turned 10,000 lists them anew only at its first pass (30 of 420 frame passes), the random 1000 in
// 205 of 3900 (each attempt starts again from the first pass).
constexpr double kSkin = 0.25;
// At most this many candidates a dancer on average in ReusedNeighbours' lists (the crowds have
// about 16).
constexpr int kMostReusedPerDancer = 64;

class ReusedNeighbours {
 public:
  // The lists of formation, of the same dancers as the last call's (or any on the first) and with
  // the same radius; builder (overwritten) lists the candidates, or the neighbours where there are
  // too many candidates, and scratch is overwritten. formation and builder are read by find until
  // the next update. Returns whether the candidates were kept (not listed anew).
  bool update(const Formation& formation, double radius, FormationNeighbours& builder, Neighbours& scratch);
  // The dancer's neighbours in the formation of the last update.
  void find(int dancer, Neighbours& out) const;

 private:
  const Formation* formation_ = nullptr;
  const FormationNeighbours* builder_ = nullptr;  // answers find where reused_ is false
  double radiusSquared_ = 0, inverseRadiusSquared_ = 0;
  bool reused_ = false;  // whether find weighs the candidates
  bool dense_ = false;   // the candidates were too many once: listed anew every pass from then on
  Formation builtAt_;    // the places the candidates were listed at
  std::vector<int> candidates_, from_;  // dancer i's at [from_[i], from_[i + 1])
};

}  // namespace samba
