// SPDX-License-Identifier: MIT
#include "solver/formation_neighbours.h"

#include <algorithm>

namespace samba {

namespace {

// FormationNeighbours weighs every dancer where the grid's queries would weigh at least 1 / kAllFactor
// of all the pairs. By instruction counts of whole solves (the bench cases, the crowds of 250 and
// 500, random pairs of 100 and 300 dancers with radii of 75, 45 and 30 on the 400-unit stage), with
// the lists built without a sort: 1.5 and 2 chose alike, 3 took 1.1% more, 4 2.3% and 1 2.7%.
constexpr double kAllFactor = 2;

}  // namespace

void FormationNeighbours::build(const Formation& formation, double radius) {
  formation_ = &formation;
  radius_ = radius;
  const int n = static_cast<int>(formation.size());
  grid_.build(formation, radius);
  // The dancers the grid's queries would weigh: each cell's dancers, each weighing its 3 x 3 cells'
  // (in hashed buckets, counted query by query).
  double weighed = 0;
  if (grid_.hashed_) {
    // A query weighs at most 9 buckets' dancers: where that bound is already too few, no count.
    int fullest = 0;
    for (size_t b = 0; b + 1 < grid_.cellStart_.size(); ++b)
      fullest = std::max(fullest, grid_.cellStart_[b + 1] - grid_.cellStart_[b]);
    if (static_cast<double>(n) * n <= kAllFactor * 9.0 * n * fullest)
      for (int i = 0; i < n; ++i) grid_.forEachNear(formation[i], [&](int) { ++weighed; });
  }
  for (int row = 0; row < grid_.rows_; ++row)
    for (int column = 0; column < grid_.columns_; ++column) {
      const int cell = row * grid_.columns_ + column;
      const int here = grid_.cellStart_[cell + 1] - grid_.cellStart_[cell];
      if (here == 0) continue;
      for (int r = std::max(0, row - 1); r <= std::min(grid_.rows_ - 1, row + 1); ++r) {
        const int first = r * grid_.columns_ + std::max(0, column - 1);
        const int last = r * grid_.columns_ + std::min(grid_.columns_ - 1, column + 1);
        weighed += static_cast<double>(here) * (grid_.cellStart_[last + 1] - grid_.cellStart_[first]);
      }
    }
  byAll_ = static_cast<double>(n) * n <= kAllFactor * weighed;
  byTable_ = byAll_ && n <= kPairTableDancers;
  if (byTable_) buildTable(formation, radius);
  byLists_ = !byAll_ && buildLists(formation);
}

bool FormationNeighbours::buildLists(const Formation& formation) {
  const int n = static_cast<int>(formation.size());
  const size_t most = static_cast<size_t>(kMostListedPerDancer) * n;
  rowStart_.resize(n + 1);
  rowStart_[0] = 0;
  int used = 0;
  for (int j = 0; j < n; ++j) {
    if (static_cast<size_t>(used) > most) return false;
    // A query visits each slot once, so at most n entries more (weighNear writes one past those kept).
    if (rowNeighbour_.size() < static_cast<size_t>(used) + n) {
      const size_t grown = std::min(std::max(2 * rowNeighbour_.size(), static_cast<size_t>(used) + n), most + n);
      rowNeighbour_.resize(grown);
      rowWeight_.resize(grown);
    }
    used = grid_.weighNear(j, used, [&](int at, int k, double w) {
      rowNeighbour_[at] = k;
      rowWeight_[at] = w;
    });
    rowStart_[j + 1] = used;
  }
  // Dancer k's list takes j from row j, rows in increasing j: in increasing dancer order.
  listedCount_.assign(n, 0);
  for (int e = 0; e < used; ++e) ++listedCount_[rowNeighbour_[e]];
  listFrom_.resize(n);
  int from = 0;
  for (int k = 0; k < n; ++k) {
    listFrom_[k] = from;
    from += listedCount_[k];
  }
  if (listed_.size() < static_cast<size_t>(used)) {
    listed_.resize(used);
    listedWeight_.resize(used);
  }
  std::fill(listedCount_.begin(), listedCount_.end(), 0);
  for (int j = 0; j < n; ++j)
    for (int e = rowStart_[j]; e < rowStart_[j + 1]; ++e) {
      const int k = rowNeighbour_[e];
      const int at = listFrom_[k] + listedCount_[k]++;
      listed_[at] = j;
      listedWeight_[at] = rowWeight_[e];
    }
  return true;
}

void FormationNeighbours::buildTable(const Formation& formation, double radius) {
  const int n = static_cast<int>(formation.size());
  const size_t entries = static_cast<size_t>(n) * n;
  if (listed_.size() < entries) {
    listed_.resize(entries);
    listedWeight_.resize(entries);
  }
  listedCount_.assign(n, 0);
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  // Row i adds the pairs (i, k > i) to both lists, so every list fills in increasing dancer order;
  // branch-free as listNeighbours.
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k) {
      const double w = kernelWeight(formation[i], formation[k], r2, inverseR2);
      const int kept = w > 0;
      const size_t atI = static_cast<size_t>(i) * n + listedCount_[i];
      const size_t atK = static_cast<size_t>(k) * n + listedCount_[k];
      listed_[atI] = k;
      listedWeight_[atI] = w;
      listed_[atK] = i;
      listedWeight_[atK] = w;
      listedCount_[i] += kept;
      listedCount_[k] += kept;
    }
}

void FormationNeighbours::find(int dancer, Neighbours& out) const {
  if (!byTable_ && !byLists_) {
    if (byAll_) {
      findNeighbours(*formation_, dancer, radius_, out);
    } else {
      grid_.find(dancer, out);
    }
    return;
  }
  const int count = listedCount_[dancer];
  if (static_cast<int>(out.neighbour.size()) < count) {
    out.neighbour.resize(count);
    out.weight.resize(count);
  }
  const size_t from = byTable_ ? static_cast<size_t>(dancer) * formation_->size() : listFrom_[dancer];
  std::copy_n(listed_.begin() + from, count, out.neighbour.begin());
  std::copy_n(listedWeight_.begin() + from, count, out.weight.begin());
  out.count = count;
}

}  // namespace samba
