// SPDX-License-Identifier: MIT
#include "solver/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace samba {

namespace {

// Cells at least this many times r wide: a pair closer than r then lies in neighbouring cells even
// after the rounding of (x - origin) / cell.
constexpr double kCellMargin = 1 + 1e-9;
// Cell coordinates are clamped to this (2^62) before they become integers: far beyond any offset on
// a valid stage over the least radius (kMaxCorner / kMinRadius = 2e13, validation.h), so only a dancer thrown more than 4.6e18
// radii from the first is clamped (with any others as far, into one row or column).
constexpr double kFarthestCell = 4611686018427387904.0;

}  // namespace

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

}  // namespace samba
