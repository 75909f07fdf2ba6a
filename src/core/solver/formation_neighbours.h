// SPDX-License-Identifier: MIT
// formation_neighbours.h: every dancer's neighbours in one formation (neighbours.h), for fits that
// take them all. Where the grid's 3 x 3 cells (neighbour_grid.h) would weigh at least half of all
// the pairs (a stage a few radii across), FormationNeighbours weighs every dancer in dancer order as
// findNeighbours does, with no sort of those kept, and for at most kPairTableDancers dancers weighs
// each pair once instead (w is symmetric to the bit: d^2 is the same either way round) into every
// dancer's list when built. Else it lists every dancer's neighbours when built, with no sort: it
// weighs each dancer j's 3 x 3 cells in increasing j and adds j, with its weight, to the list of
// each neighbour found, so that every list fills in increasing dancer order (sorting each query's
// kept neighbours was a quarter of a pass of the crowds); where they would hold more than
// kMostListedPerDancer neighbours a dancer on average (a few thousand dancers bunched on a large
// stage), it queries the grid instead, so that its memory stays proportional to the dancers. The
// same lists every way.
#pragma once

#include "solver/neighbour_grid.h"

#include <vector>

namespace samba {

// Up to this many dancers on a small stage FormationNeighbours keeps every dancer's list, n^2
// entries of 12 bytes (48 KB): weighing each pair once took 7% off a pass of the random 30-dancer
// bench case. On a stage 50 radii across the grid is faster (a random 64-dancer pair: 38 ms by the
// grid, 48 ms by the table, best of 15 solves), so the table is kept to the small stages.
constexpr int kPairTableDancers = 64;

// At most this many neighbours a dancer on average in the lists FormationNeighbours builds: 24
// bytes each while built, 31 MB for 10,000 dancers (the crowds have 10 to 40).
constexpr int kMostListedPerDancer = 128;

class FormationNeighbours {
 public:
  void build(const Formation& formation, double radius);
  // The dancer's neighbours in the formation built with.
  void find(int dancer, Neighbours& out) const;

 private:
  void buildTable(const Formation& formation, double radius);
  // Whether the lists were built (not over kMostListedPerDancer).
  bool buildLists(const Formation& formation);

  NeighbourGrid grid_;
  const Formation* formation_ = nullptr;
  double radius_ = 0;
  bool byAll_ = false, byTable_ = false, byLists_ = false;
  // With byTable_ or byLists_: dancer i's list at listed_ / listedWeight_[listFrom_[i],
  // listFrom_[i] + listedCount_[i]) (the table's at i * n).
  std::vector<int> listed_, listedCount_, listFrom_;
  std::vector<double> listedWeight_;
  // buildLists' neighbours of each dancer j in the order its cells give them, at rowStart_[j] on.
  std::vector<int> rowNeighbour_, rowStart_;
  std::vector<double> rowWeight_;
};

}  // namespace samba
