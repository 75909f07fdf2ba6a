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

// FormationNeighbours weighs every dancer where the grid's queries would weigh at least 1 / kAllFactor
// of all the pairs: sorting those kept costs about as much as weighing them (by instruction counts,
// 2 and 3 chose the same on the bench cases, 1 left random-100 on the grid at 40% more).
constexpr double kAllFactor = 2;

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

template <class Visit>
void NeighbourGrid::forEachNear(const Point& p, Visit visit) const {
  const int column = static_cast<int>((p.x() - origin_.x()) / cell_);
  const int row = static_cast<int>((p.y() - origin_.y()) / cell_);
  for (int r = std::max(0, row - 1); r <= std::min(rows_ - 1, row + 1); ++r) {
    // The three cells of a row are adjacent slots.
    const int first = r * columns_ + std::max(0, column - 1);
    const int last = r * columns_ + std::min(columns_ - 1, column + 1);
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

void NeighbourGrid::find(int dancer, Neighbours& out) const {
  const Point center = (*formation_)[dancer];
  int count = 0;
  forEachNear(center, [&](int s) {
    const double w = kernelWeight(center, places_[s], radiusSquared_, inverseRadiusSquared_);
    kept_[count] = {dancers_[s], w};
    count += (w > 0) & (dancers_[s] != dancer);
  });
  writeKept(count, out);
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
  // The dancers the grid's queries would weigh: each cell's dancers, each weighing its 3 x 3 cells'.
  double weighed = 0;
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
  if (byTable_) {
    const int count = listedCount_[dancer];
    if (static_cast<int>(out.neighbour.size()) < count) {
      out.neighbour.resize(count);
      out.weight.resize(count);
    }
    const size_t from = static_cast<size_t>(dancer) * formation_->size();
    std::copy_n(listed_.begin() + from, count, out.neighbour.begin());
    std::copy_n(listedWeight_.begin() + from, count, out.weight.begin());
    out.count = count;
  } else if (byAll_) {
    findNeighbours(*formation_, dancer, radius_, out);
  } else {
    grid_.find(dancer, out);
  }
}

}  // namespace samba
