// SPDX-License-Identifier: MIT
// approaches.cpp: see approaches.h.
#include "tools/approaches.h"

#include "solver/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace samba {
namespace {

// At most this many parts of one step between frames (a step of 1000 limits is not a dance).
constexpr int kMaxParts = 1000;

struct Nearest {
  double squared;
  double along;
};

}  // namespace

void forEachCloseApproach(const std::vector<Formation>& frames, double limit, const ApproachVisitor& visit,
                          const std::vector<char>* changed) {
  const int n = frames.empty() ? 0 : static_cast<int>(frames[0].size());
  const double limitSquared = limit * limit;
  Formation middle(n), partFrom(n), partTo(n);
  NeighbourGrid grid;
  Neighbours neighbours;
  std::vector<char> moved(n, 1);
  // The interval's nearest approach of each pair under the limit where a step is cut into parts,
  // keyed by a * n + b.
  std::unordered_map<long long, Nearest> nearest;
  std::vector<std::pair<long long, Nearest>> found;
  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    if (changed) {
      bool any = false;
      for (int i = 0; i < n; ++i) {
        moved[i] = (*changed)[k * n + i] || (*changed)[(k + 1) * n + i];
        any = any || moved[i];
      }
      if (!any) continue;
    }
    const Formation& from = frames[k];
    const Formation& to = frames[k + 1];
    double largestStep = 0;
    for (int i = 0; i < n; ++i) largestStep = std::max(largestStep, (to[i] - from[i]).norm());
    // Steps longer than the limit are cut into equal parts no longer than it, so the grid's cells
    // stay within twice the limit however fast the dancers go.
    const int parts = std::max(1, static_cast<int>(std::min(std::ceil(largestStep / limit), double{kMaxParts})));
    const double partStep = largestStep / parts;
    nearest.clear();
    for (int part = 0; part < parts; ++part) {
      const double u0 = static_cast<double>(part) / parts;
      const double u1 = static_cast<double>(part + 1) / parts;
      for (int i = 0; i < n; ++i) {
        partFrom[i] = from[i] + u0 * (to[i] - from[i]);
        partTo[i] = part + 1 == parts ? to[i] : from[i] + u1 * (to[i] - from[i]);
        middle[i] = (partFrom[i] + partTo[i]) / 2;
      }
      // A point of a path between the two lies within half its step of the midpoint, so a pair that
      // comes within the limit has midpoints within limit + partStep (a hair more for rounding).
      grid.build(middle, (limit + partStep) * (1 + 1e-9) + 1e-300);
      for (int i = 0; i < n; ++i) {
        if (!moved[i]) continue;
        grid.find(i, neighbours);
        for (int m = 0; m < neighbours.count; ++m) {
          const int j = neighbours.neighbour[m];
          // Each pair once: from its first dancer, or from the one that moved.
          if (j == i || (moved[j] && j < i)) continue;
          const int a = std::min(i, j), b = std::max(i, j);
          const Point r = partFrom[b] - partFrom[a];
          const Point d = (partTo[b] - partTo[a]) - r;
          const double dd = d.squaredNorm();
          const double s = dd > 0 ? std::min(std::max(-r.dot(d) / dd, 0.0), 1.0) : 0.0;
          const double squared = (r + s * d).squaredNorm();
          if (!(squared < limitSquared)) continue;
          const double along = u0 + s * (u1 - u0);
          if (parts == 1) {
            visit(static_cast<int>(k), a, b, squared, along);
            continue;
          }
          auto [entry, added] = nearest.try_emplace(static_cast<long long>(a) * n + b, Nearest{squared, along});
          if (!added && squared < entry->second.squared) entry->second = {squared, along};
        }
      }
    }
    if (parts == 1) continue;
    // In the order of the pairs, so that the visits are the same on every platform.
    found.assign(nearest.begin(), nearest.end());
    std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [key, approach] : found)
      visit(static_cast<int>(k), static_cast<int>(key / n), static_cast<int>(key % n), approach.squared, approach.along);
  }
}

}  // namespace samba
