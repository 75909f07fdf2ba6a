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

// The place of a dancer at the start (u = part / parts) or end of a part of the interval.
Point partStart(const Point& from, const Point& to, int part, int parts) {
  return from + (static_cast<double>(part) / parts) * (to - from);
}
Point partEnd(const Point& from, const Point& to, int part, int parts) {
  return part + 1 == parts ? to : from + (static_cast<double>(part + 1) / parts) * (to - from);
}

// The closest approach of a pair on one part of the interval, from their places at its start and end.
CloseApproach approachOnPart(const Point& fromA, const Point& toA, const Point& fromB, const Point& toB, int part,
                             int parts) {
  const Point r = fromB - fromA;
  const Point d = (toB - toA) - r;
  const double dd = d.squaredNorm();
  const double s = dd > 0 ? std::min(std::max(-r.dot(d) / dd, 0.0), 1.0) : 0.0;
  const double u0 = static_cast<double>(part) / parts;
  const double u1 = static_cast<double>(part + 1) / parts;
  return {(r + s * d).squaredNorm(), u0 + s * (u1 - u0)};
}

// Steps longer than the limit are cut into equal parts no longer than it, so the grid's cells stay
// within twice the limit however fast the dancers go.
int partsOf(double largestStep, double limit) {
  return std::max(1, static_cast<int>(std::min(std::ceil(largestStep / limit), double{kMaxParts})));
}

}  // namespace

double largestStep(const Formation& from, const Formation& to) {
  double largest = 0;
  for (size_t i = 0; i < from.size(); ++i) largest = std::max(largest, (to[i] - from[i]).norm());
  return largest;
}

int approachParts(const Formation& from, const Formation& to, double limit) {
  return partsOf(largestStep(from, to), limit);
}

CloseApproach closestApproach(const Formation& from, const Formation& to, int a, int b, int parts) {
  CloseApproach nearest{};
  for (int part = 0; part < parts; ++part) {
    const CloseApproach approach =
        approachOnPart(partStart(from[a], to[a], part, parts), partEnd(from[a], to[a], part, parts),
                       partStart(from[b], to[b], part, parts), partEnd(from[b], to[b], part, parts), part, parts);
    // The earlier part where two are as near, as forEachCloseApproach keeps it.
    if (part == 0 || approach.squared < nearest.squared) nearest = approach;
  }
  return nearest;
}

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
  std::unordered_map<long long, CloseApproach> nearest;
  std::vector<std::pair<long long, CloseApproach>> found;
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
    const double step = largestStep(from, to);
    const int parts = partsOf(step, limit);
    const double partStep = step / parts;
    nearest.clear();
    for (int part = 0; part < parts; ++part) {
      for (int i = 0; i < n; ++i) {
        partFrom[i] = partStart(from[i], to[i], part, parts);
        partTo[i] = partEnd(from[i], to[i], part, parts);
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
          const CloseApproach approach = approachOnPart(partFrom[a], partTo[a], partFrom[b], partTo[b], part, parts);
          const double squared = approach.squared;
          if (!(squared < limitSquared)) continue;
          const double along = approach.along;
          if (parts == 1) {
            visit(static_cast<int>(k), a, b, squared, along);
            continue;
          }
          auto [entry, added] = nearest.try_emplace(static_cast<long long>(a) * n + b, CloseApproach{squared, along});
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
