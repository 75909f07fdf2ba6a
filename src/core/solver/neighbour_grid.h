// SPDX-License-Identifier: MIT
// neighbour_grid.h: one dancer's neighbours in a formation (neighbours.h), in time proportional to
// its neighbours. NeighbourGrid sorts a formation's dancers into cells r wide, in rows over the
// formation's box where that takes at most about 4 n cells, else hashed into 2 n to 4 n buckets: a
// stage many radii across for its dancers, or a few dancers thrown far out by a wandering pass
// (cells widened to fit the box instead were up to 5.8 radii wide in the random crowd of 10,000, so
// its queries weighed up to 34 times the dancers). A query looks at the 3 x 3 cells about the
// dancer: the same neighbours, with the same weights in the same order as findNeighbours. It weighs
// the cells' dancers from a copy of their places in cell order (memory read in sequence) and sorts
// only those kept into dancer order. build reuses the grid's storage. Averaged weights (SAMBA's
// first pass) are those of two formations, (w_a + w_c) / 2, over the dancers within the radius in
// either.
#pragma once

#include "paper/neighbours.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace samba {

class NeighbourGrid {
 public:
  void build(const Formation& formation, double radius);
  // The dancer's neighbours in the formation built with.
  void find(int dancer, Neighbours& out) const;
  // Averaged over this grid's formation and other's (built over the same dancers and radius).
  void findAveraged(const NeighbourGrid& other, int dancer, Neighbours& out) const;

 private:
  // Calls visit(s) for every slot s (an index into dancers_ and places_) of the 3 x 3 cells about p.
  template <class Visit>
  void forEachNear(const Point& p, Visit visit) const;
  // The cell of a coordinate offset from the origin.
  std::int64_t cellIndex(double offset) const;
  // hashed_ grids hash blocks of 3 x 3 cells, each to a group of kBlockCells buckets, one bucket for
  // each place in the block: the 3 x 3 cells about any cell lie at nine different places in their
  // blocks, so in nine different buckets, and a query needs no check for a bucket seen twice (that
  // check was 3% of the instructions of a pass of the random crowd of 10,000 while some of its
  // dancers were far out).
  static constexpr int kBlockCells = 9;
  struct BlockCoordinate {
    std::uint64_t block;  // the cell's block along the axis
    int within;           // the cell's place in it, 0 to 2
  };
  static BlockCoordinate blockOf(std::int64_t cell);
  int bucketOf(const BlockCoordinate& column, const BlockCoordinate& row) const;
  // Weighs the dancers of the 3 x 3 cells about the dancer, calling write(at, k, w) for each with
  // at from count on; at moves past those kept (w > 0, not the dancer itself), written branch-free
  // (whether a dancer is kept is as good as random to a branch predictor). Returns where at ended.
  template <class Write>
  int weighNear(int dancer, int count, Write write) const;
  // Writes the first count (dancer, weight) pairs of kept_, sorted by dancer and without repeats,
  // to out.
  void writeKept(int count, Neighbours& out) const;

  const Formation* formation_ = nullptr;
  double radiusSquared_ = 0, inverseRadiusSquared_ = 0, cell_ = 1;
  Point origin_ = Point::Zero();
  int columns_ = 1, rows_ = 1;  // of a grid in rows (0 when hashed_)
  bool hashed_ = false;
  std::uint64_t groupMask_ = 0;  // groups of buckets, a power of 2, less 1
  std::vector<int> cellStart_, dancers_;
  std::vector<Point> places_;  // places_[s] = formation[dancers_[s]]
  std::vector<int> next_;      // build's counting sort
  mutable std::vector<std::pair<int, double>> kept_;
  friend class FormationNeighbours;  // reads the cells' counts
};

// The templates FormationNeighbours uses too.

template <class Visit>
void NeighbourGrid::forEachNear(const Point& p, Visit visit) const {
  const std::int64_t column = cellIndex(p.x() - origin_.x()), row = cellIndex(p.y() - origin_.y());
  if (hashed_) {
    // The 3 x 3 cells' buckets: nine different ones, so each is visited once.
    const BlockCoordinate columns[3] = {blockOf(column - 1), blockOf(column), blockOf(column + 1)};
    const BlockCoordinate rows[3] = {blockOf(row - 1), blockOf(row), blockOf(row + 1)};
    for (const BlockCoordinate& r : rows)
      for (const BlockCoordinate& c : columns) {
        const int bucket = bucketOf(c, r);
        for (int s = cellStart_[bucket]; s < cellStart_[bucket + 1]; ++s) visit(s);
      }
    return;
  }
  // Only a place that is not finite lies outside the rows (its cell clamped far out).
  const int atRow = static_cast<int>(std::clamp<std::int64_t>(row, -1, rows_));
  const int atColumn = static_cast<int>(std::clamp<std::int64_t>(column, -1, columns_));
  for (int r = std::max(0, atRow - 1); r <= std::min(rows_ - 1, atRow + 1); ++r) {
    // The three cells of a row are adjacent slots.
    const int first = r * columns_ + std::max(0, atColumn - 1);
    const int last = r * columns_ + std::min(columns_ - 1, atColumn + 1);
    for (int s = cellStart_[first]; s < cellStart_[last + 1]; ++s) visit(s);
  }
}

template <class Write>
int NeighbourGrid::weighNear(int dancer, int count, Write write) const {
  const Point center = (*formation_)[dancer];
  forEachNear(center, [&](int s) {
    const int k = dancers_[s];
    const double w = kernelWeight(center, places_[s], radiusSquared_, inverseRadiusSquared_);
    write(count, k, w);
    count += (w > 0) & (k != dancer);
  });
  return count;
}

}  // namespace samba
