// SPDX-License-Identifier: MIT
#include "solver/reused_neighbours.h"

#include <algorithm>

namespace samba {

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
