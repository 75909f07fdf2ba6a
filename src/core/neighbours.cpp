// SPDX-License-Identifier: MIT
#include "neighbours.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace samba {

namespace {

// Dancer i's neighbours with weightOf(k) > 0 among the increasing dancers k of `order` (count of
// them), written branch-free: every dancer is written at the end of the list, which moves past it
// only if it has a weight (whether a pair is inside the radius is as good as random to a branch
// predictor).
template <class Weight>
void listNeighbours(const int* order, int count, int i, Weight weightOf, Neighbours& out) {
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

// Cells at least this many times r wide: a pair closer than r then lies in neighbouring cells even
// after the rounding of (x - origin) / cell.
constexpr double kCellMargin = 1 + 1e-9;
// Cell coordinates are clamped to this (2^62) before they become integers: far beyond any offset on
// a valid stage over the least radius (kMaxCorner / kMinRadius = 2e13, validation.h), so only a dancer thrown more than 4.6e18
// radii from the first is clamped (with any others as far, into one row or column).
constexpr double kFarthestCell = 4611686018427387904.0;

// FormationNeighbours weighs every dancer where the grid's queries would weigh at least 1 / kAllFactor
// of all the pairs. By instruction counts of whole solves (the bench cases, the crowds of 250 and
// 500, random pairs of 100 and 300 dancers with radii of 75, 45 and 30 on the 400-unit stage), with
// the lists built without a sort: 1.5 and 2 chose alike, 3 took 1.1% more, 4 2.3% and 1 2.7%.
constexpr double kAllFactor = 2;

}  // namespace

void findNeighbours(const Formation& b, int dancer, double radius, Neighbours& out) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  listNeighbours(nullptr, static_cast<int>(b.size()), dancer,
                 [&](int k) { return kernelWeight(b[dancer], b[k], r2, inverseR2); }, out);
}

void NeighbourGrid::build(const Formation& formation, double radius) {
  formation_ = &formation;
  radiusSquared_ = radius * radius;
  inverseRadiusSquared_ = 1 / radiusSquared_;
  const int n = static_cast<int>(formation.size());
  // The box and the first place of the finite places only (none in an empty formation): a place
  // that is not finite is no one's neighbour (its weights are 0), and its cell is the clamp's.
  const double infinity = std::numeric_limits<double>::infinity();
  Point low(infinity, infinity), high(-infinity, -infinity), firstFinite = Point::Zero();
  bool anyFinite = false;
  for (const Point& p : formation) {
    if (!p.allFinite()) continue;
    if (!anyFinite) firstFinite = p;
    anyFinite = true;
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  if (!anyFinite) low = high = Point::Zero();
  cell_ = radius * kCellMargin;
  // Cells r wide in rows over the formation's box while they are at most about 4 n; else (a stage
  // many radii across for its dancers, or a few dancers far out) hashed into 2 n to 4 n buckets.
  const double cellsAcross = 2 * std::ceil(std::sqrt(static_cast<double>(n)));
  const double columns = std::floor((high.x() - low.x()) / cell_) + 1;
  const double rows = std::floor((high.y() - low.y()) / cell_) + 1;
  hashed_ = columns * rows > cellsAcross * cellsAcross;
  // Rows start at the box's corner; hashed cells about the first finite place, so that one dancer
  // far out does not move the others' cells out to the clamp.
  origin_ = hashed_ ? firstFinite : low;
  size_t buckets = 1;
  if (hashed_) {
    size_t groups = 1;
    while (kBlockCells * groups < 2 * static_cast<size_t>(n)) groups *= 2;
    groupMask_ = groups - 1;
    buckets = kBlockCells * groups;
    columns_ = rows_ = 0;
  } else {
    columns_ = static_cast<int>(columns);
    rows_ = static_cast<int>(rows);
    buckets = static_cast<size_t>(columns_) * rows_;
  }
  cellStart_.assign(buckets + 1, 0);
  dancers_.resize(n);
  auto cellOf = [&](const Point& p) {
    const std::int64_t column = cellIndex(p.x() - origin_.x()), row = cellIndex(p.y() - origin_.y());
    if (hashed_) return bucketOf(blockOf(column), blockOf(row));
    // Clamped to the rows (only a place that is not finite lies outside them).
    return static_cast<int>(std::clamp<std::int64_t>(row, 0, rows_ - 1) * columns_ +
                            std::clamp<std::int64_t>(column, 0, columns_ - 1));
  };
  for (const Point& p : formation) ++cellStart_[cellOf(p) + 1];
  for (size_t cell = 1; cell < cellStart_.size(); ++cell) cellStart_[cell] += cellStart_[cell - 1];
  // Counting sort: each cell lists its dancers in increasing order.
  next_.assign(cellStart_.begin(), cellStart_.end() - 1);
  places_.resize(n);
  // Room for every dancer weighed by a query, twice over for an averaged one: each is written, and
  // counted only when kept (no branch, as listNeighbours).
  if (kept_.size() < 2 * static_cast<size_t>(n)) kept_.resize(2 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int s = next_[cellOf(formation[i])]++;
    dancers_[s] = i;
    places_[s] = formation[i];
  }
}

std::int64_t NeighbourGrid::cellIndex(double offset) const {
  // Clamped far out (kFarthestCell either way, NaN to the far end): clamping keeps the cells of a
  // pair within r adjacent, and the cast (and a neighbouring cell's index) defined.
  const double at = offset / cell_;
  const double clamped = std::isnan(at) ? kFarthestCell : std::clamp(at, -kFarthestCell, kFarthestCell);
  return static_cast<std::int64_t>(std::floor(clamped));
}

NeighbourGrid::BlockCoordinate NeighbourGrid::blockOf(std::int64_t cell) {
  // Offset to be positive for every clamped cell and its neighbours (from -2^62 - 1), so that the
  // division by 3 is unsigned (a multiplication by the compiler).
  const std::uint64_t shifted = static_cast<std::uint64_t>(cell) + (std::uint64_t{1} << 62) + 3;
  return {shifted / 3, static_cast<int>(shifted % 3)};
}

int NeighbourGrid::bucketOf(const BlockCoordinate& column, const BlockCoordinate& row) const {
  // Integer arithmetic modulo 2^64 (the same on every platform); multipliers from the golden ratio
  // and a prime, the high bits folded in.
  std::uint64_t h = column.block * 0x9E3779B97F4A7C15ull + row.block * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 31;
  return static_cast<int>(h & groupMask_) * kBlockCells + 3 * row.within + column.within;
}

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

void NeighbourGrid::writeKept(int count, Neighbours& out) const {
  std::sort(kept_.begin(), kept_.begin() + count,
            [](const std::pair<int, double>& x, const std::pair<int, double>& y) { return x.first < y.first; });
  if (static_cast<int>(out.neighbour.size()) < count) {
    out.neighbour.resize(count);
    out.weight.resize(count);
  }
  int written = 0;
  for (int j = 0; j < count; ++j) {
    // A dancer near both places of an averaged query comes twice, with the same weight.
    if (written > 0 && out.neighbour[written - 1] == kept_[j].first) continue;
    out.neighbour[written] = kept_[j].first;
    out.weight[written] = kept_[j].second;
    ++written;
  }
  out.count = written;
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

void NeighbourGrid::find(int dancer, Neighbours& out) const {
  writeKept(weighNear(dancer, 0, [&](int at, int k, double w) { kept_[at] = {k, w}; }), out);
}

void NeighbourGrid::findAveraged(const NeighbourGrid& other, int dancer, Neighbours& out) const {
  const Formation& a = *formation_;
  const Formation& c = *other.formation_;
  int count = 0;
  auto weigh = [&](int k) {
    const double w = (kernelWeight(a[dancer], a[k], radiusSquared_, inverseRadiusSquared_) +
                      kernelWeight(c[dancer], c[k], radiusSquared_, inverseRadiusSquared_)) / 2;
    kept_[count] = {k, w};
    count += (w > 0) & (k != dancer);
  };
  forEachNear(a[dancer], [&](int s) { weigh(dancers_[s]); });
  other.forEachNear(c[dancer], [&](int s) { weigh(other.dancers_[s]); });
  writeKept(count, out);
}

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

bool ReusedNeighbours::update(const Formation& formation, double radius, FormationNeighbours& builder,
                              Neighbours& scratch) {
  formation_ = &formation;
  builder_ = &builder;
  radiusSquared_ = radius * radius;
  inverseRadiusSquared_ = 1 / radiusSquared_;
  const int n = static_cast<int>(formation.size());
  // Kept while every dancer is less than kSkin r / 2 from where the candidates were listed (a
  // margin below it for the rounding of the distances; a place that is not finite lists anew).
  const double most = kSkin * radius / 2 * (1 - 1e-9), mostSquared = most * most;
  bool keep = reused_ && builtAt_.size() == formation.size();
  for (int i = 0; keep && i < n; ++i) keep = (formation[i] - builtAt_[i]).squaredNorm() < mostSquared;
  if (keep) return true;
  reused_ = false;
  if (!dense_ && n > kPairTableDancers) {
    // Counted before they are stored, so that too many are never held.
    builder.build(formation, (1 + kSkin) * radius);
    const size_t limit = static_cast<size_t>(kMostReusedPerDancer) * n;
    size_t count = 0;
    for (int i = 0; i < n && count <= limit; ++i) {
      builder.find(i, scratch);
      count += scratch.count;
    }
    dense_ = count > limit;
    if (!dense_) {
      candidates_.resize(count);
      from_.resize(n + 1);
      from_[0] = 0;
      for (int i = 0; i < n; ++i) {
        builder.find(i, scratch);
        std::copy_n(scratch.neighbour.begin(), scratch.count, candidates_.begin() + from_[i]);
        from_[i + 1] = from_[i] + scratch.count;
      }
      builtAt_ = formation;
      reused_ = true;
      return false;
    }
  }
  // The table or every dancer weighed (as cheap as the candidates would be), or too many of them.
  candidates_ = std::vector<int>();
  from_ = std::vector<int>();
  builtAt_ = Formation();
  builder.build(formation, radius);
  return false;
}

void ReusedNeighbours::find(int dancer, Neighbours& out) const {
  if (!reused_) {
    builder_->find(dancer, out);
    return;
  }
  const Formation& places = *formation_;
  listNeighbours(candidates_.data() + from_[dancer], from_[dancer + 1] - from_[dancer], dancer, [&](int k) {
    return kernelWeight(places[dancer], places[k], radiusSquared_, inverseRadiusSquared_);
  }, out);
}

}  // namespace samba
