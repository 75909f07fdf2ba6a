// SPDX-License-Identifier: MIT
// neighbours.h: each dancer's neighbours in a formation and their kernel weights (eq. 3 of the
// paper): w = (1 - (d / r)^2)^3 for the dancers at a distance d < r, none beyond.
//
// A Neighbours list holds neighbour[j] with weight weight[j] > 0 for j < count, in increasing dancer
// order, the dancer itself left out; its storage is reused, so a frame's fits allocate nothing after
// the first. findNeighbours weighs every dancer (n per query): the reference that the faster
// strategies match bit for bit, the same neighbours with the same weights in the same order (so the
// fits sum the same terms in the same order). The strategies:
// - NeighbourGrid (neighbour_grid.h): one dancer's query in time proportional to its neighbours, by
//   cells r wide;
// - FormationNeighbours (formation_neighbours.h): every dancer's query of one formation, by the
//   cheapest of the grid, every dancer, a table of pairs and lists built at once;
// - ReusedNeighbours (reused_neighbours.h): a formation's lists kept from pass to pass of the steady
//   solver while its places move little.
#pragma once

#include "model/choreography.h"

#include <cstdint>
#include <cstring>

#include <vector>

namespace samba {

struct Neighbours {
  std::vector<int> neighbour;
  std::vector<double> weight;
  int count = 0;
};

// Multiplies by 1 / r^2 (a division per pair was half the time of a pass); never negative, as
// d^2 * (1 / r^2) rounds to at most 1 for d < r.
inline double kernelWeight(const Point& center, const Point& other, double radiusSquared,
                           double inverseRadiusSquared) {
  const double dx = other.x() - center.x(), dy = other.y() - center.y();
  const double d2 = dx * dx + dy * dy;
  // Beyond the radius x is 0: its bits masked to zero rather than chosen, so that no branch is taken
  // (whether a pair is within the radius is as good as random to a branch predictor; compilers turn
  // a choice or a product by 0 or 1 into one).
  double x = 1 - d2 * inverseRadiusSquared;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits &= std::uint64_t{0} - static_cast<std::uint64_t>(d2 < radiusSquared);
  std::memcpy(&x, &bits, sizeof x);
  return x * x * x;
}

void findNeighbours(const Formation& b, int dancer, double radius, Neighbours& out);

// Dancer i's neighbours with weightOf(k) > 0 among the increasing dancers k of `order` (count of
// them), written branch-free: every dancer is written at the end of the list, which moves past it
// only if it has a weight (whether a pair is inside the radius is as good as random to a branch
// predictor).
template <class Weight>
inline void listNeighbours(const int* order, int count, int i, Weight weightOf, Neighbours& out) {
  if (static_cast<int>(out.neighbour.size()) < count) {
    out.neighbour.resize(count);
    out.weight.resize(count);
  }
  int kept = 0;
  for (int j = 0; j < count; ++j) {
    const int k = order ? order[j] : j;
    const double w = weightOf(k);
    out.neighbour[kept] = k;
    out.weight[kept] = w;
    kept += (w > 0) & (k != i);
  }
  out.count = kept;
}

}  // namespace samba
