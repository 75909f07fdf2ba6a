#include "neighbours.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

void findNeighbours(const Formation& b, int dancer, double radius, Neighbours& out) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  listNeighbours(nullptr, static_cast<int>(b.size()), dancer,
                 [&](int k) { return kernelWeight(b[dancer], b[k], r2, inverseR2); }, out);
}

void findNeighboursAveraged(const Formation& a, const Formation& c, int dancer, double radius,
                            Neighbours& out) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  listNeighbours(nullptr, static_cast<int>(a.size()), dancer, [&](int k) {
    return (kernelWeight(a[dancer], a[k], r2, inverseR2) + kernelWeight(c[dancer], c[k], r2, inverseR2)) / 2;
  }, out);
}

void NeighbourGrid::build(const Formation& formation, double radius) {
  formation_ = &formation;
  radiusSquared_ = radius * radius;
  inverseRadiusSquared_ = 1 / radiusSquared_;
  const int n = static_cast<int>(formation.size());
  Point low = formation[0], high = formation[0];
  for (const Point& p : formation) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  // At most about 4 n cells: wider cells where the radius is small against the formation.
  const double extent = std::max(high.x() - low.x(), high.y() - low.y());
  const double cellsAcross = 2 * std::ceil(std::sqrt(static_cast<double>(n)));
  cell_ = std::max(radius * kCellMargin, extent / cellsAcross);
  origin_ = low;
  columns_ = static_cast<int>((high.x() - low.x()) / cell_) + 1;
  rows_ = static_cast<int>((high.y() - low.y()) / cell_) + 1;
  cellStart_.assign(static_cast<size_t>(columns_) * rows_ + 1, 0);
  dancers_.resize(n);
  auto cellOf = [&](const Point& p) {
    const int column = std::min(columns_ - 1, static_cast<int>((p.x() - origin_.x()) / cell_));
    const int row = std::min(rows_ - 1, static_cast<int>((p.y() - origin_.y()) / cell_));
    return row * columns_ + column;
  };
  for (const Point& p : formation) ++cellStart_[cellOf(p) + 1];
  for (size_t cell = 1; cell < cellStart_.size(); ++cell) cellStart_[cell] += cellStart_[cell - 1];
  // Counting sort: each cell lists its dancers in increasing order.
  std::vector<int>& next = candidates_;
  next.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (int i = 0; i < n; ++i) dancers_[next[cellOf(formation[i])]++] = i;
}

void NeighbourGrid::gather(const Point& p, std::vector<int>& candidates) const {
  const int column = static_cast<int>((p.x() - origin_.x()) / cell_);
  const int row = static_cast<int>((p.y() - origin_.y()) / cell_);
  for (int r = std::max(0, row - 1); r <= std::min(rows_ - 1, row + 1); ++r)
    for (int c = std::max(0, column - 1); c <= std::min(columns_ - 1, column + 1); ++c) {
      const int cell = r * columns_ + c;
      candidates.insert(candidates.end(), dancers_.begin() + cellStart_[cell],
                        dancers_.begin() + cellStart_[cell + 1]);
    }
}

void NeighbourGrid::find(int dancer, Neighbours& out) const {
  const Formation& b = *formation_;
  candidates_.clear();
  gather(b[dancer], candidates_);
  std::sort(candidates_.begin(), candidates_.end());
  listNeighbours(candidates_.data(), static_cast<int>(candidates_.size()), dancer, [&](int k) {
    return kernelWeight(b[dancer], b[k], radiusSquared_, inverseRadiusSquared_);
  }, out);
}

void NeighbourGrid::findAveraged(const NeighbourGrid& other, int dancer, Neighbours& out) const {
  const Formation& a = *formation_;
  const Formation& c = *other.formation_;
  candidates_.clear();
  gather(a[dancer], candidates_);
  other.gather(c[dancer], candidates_);
  std::sort(candidates_.begin(), candidates_.end());
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
  listNeighbours(candidates_.data(), static_cast<int>(candidates_.size()), dancer, [&](int k) {
    return (kernelWeight(a[dancer], a[k], radiusSquared_, inverseRadiusSquared_) +
            kernelWeight(c[dancer], c[k], radiusSquared_, inverseRadiusSquared_)) / 2;
  }, out);
}

}  // namespace samba
