// SPDX-License-Identifier: MIT
// neighbours.h: each dancer's neighbours in a formation and their kernel weights (eq. 3 of the
// paper): w = (1 - (d / r)^2)^3 for the dancers at a distance d < r, none beyond.
//
// A Neighbours list holds neighbour[j] with weight weight[j] > 0 for j < count, in increasing dancer
// order, the dancer itself left out; its storage is reused, so a frame's fits allocate nothing after
// the first. findNeighbours weighs every dancer (n per query: the reference). NeighbourGrid sorts a
// formation's dancers into cells r wide, in rows over the formation's box where that takes at most
// about 4 n cells, else hashed into 2 n to 4 n buckets: a stage many radii across for its dancers,
// or a few dancers thrown far out by a wandering pass (cells widened to fit the box instead were up
// to 5.8 radii wide in the random crowd of 10,000, so its queries weighed up to 34 times the
// dancers). A query looks at the 3 x 3 cells about the dancer: the same neighbours, with the same
// weights in the same order (so the fits sum the same terms in the same order: the same bits), in
// time proportional to the neighbours. It weighs the cells' dancers from a copy of their places in
// cell order (memory read in sequence) and sorts only those kept into dancer order. build reuses
// the grid's storage. Averaged weights (SAMBA's first pass) are those of two formations,
// (w_a + w_c) / 2, over the dancers within the radius in either.
// FormationNeighbours answers every dancer's query of one formation, for fits that take them all:
// where the grid's 3 x 3 cells would weigh at least half of all the pairs (a stage a few radii
// across), it weighs every dancer in dancer order as findNeighbours does, with no sort of those
// kept, and for at most kPairTableDancers dancers weighs each pair once instead (w is symmetric to
// the bit: d^2 is the same either way round) into every dancer's list when built. Else it lists
// every dancer's neighbours when built, with no sort: it weighs each dancer j's 3 x 3 cells in
// increasing j and adds j, with its weight, to the list of each neighbour found, so that every
// list fills in increasing dancer order (sorting each query's kept neighbours was a quarter of a
// pass of the crowds); where they would hold more than kMostListedPerDancer neighbours a dancer on
// average (a few thousand dancers bunched on a large stage), it queries the grid instead, so that
// its memory stays proportional to the dancers. The same lists every way.
// ReusedNeighbours keeps a formation's lists from pass to pass of the steady solver, whose places
// move little from one pass to the next: it lists each dancer's candidates, the dancers within
// (1 + kSkin) r, and while no dancer has moved kSkin r / 2 since, every dancer now within r of
// another was within (1 + kSkin) r of it then, so weighing the candidates at the current places,
// in their dancer order, gives the same lists and weights (the same bits). Else, and where the
// candidates would be more than kMostReusedPerDancer a dancer on average (a small stage, where every
// dancer is weighed anyway), it lists them anew.
#pragma once

#include "choreography.h"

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
