#include "checks.h"

#include "neighbours.h"
#include "stage.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace samba {

DanceChecks checkDance(const Choreography& c, const std::vector<Formation>& frames,
                       const std::vector<double>& times) {
  DanceChecks checks;
  const int n = static_cast<int>(frames[0].size());
  const double metres = metresPerFileUnit(c.stage);
  const double seconds = secondsPerTime(c.timing);
  const double secondsPerCount = 60.0 / c.timing.tempo;
  const double limit = c.limits.spacing / metres;  // in file units
  const double limitSquared = limit * limit;

  std::vector<SpeedWarning> fastest(n);
  for (int i = 0; i < n; ++i) fastest[i].dancer = i;
  // The closest approach of each pair under the limit, keyed by a * n + b.
  std::unordered_map<long long, SpacingWarning> closest;
  Formation middle(n);
  NeighbourGrid grid;
  Neighbours neighbours;

  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    const Formation& from = frames[k];
    const Formation& to = frames[k + 1];
    const double t0 = times[k], t1 = times[k + 1];
    const double duration = (t1 - t0) * seconds;
    double largestStep = 0;
    for (int i = 0; i < n; ++i) {
      const double step = (to[i] - from[i]).norm();
      largestStep = std::max(largestStep, step);
      const double speed = step * metres / duration;
      if (speed > fastest[i].speed) fastest[i] = {i, speed, speed * secondsPerCount, t0, t1};
      middle[i] = (from[i] + to[i]) / 2;
    }
    // A point of a path between the frames lies within half its step of the midpoint, so a pair
    // that comes within the limit has midpoints within limit + largestStep (a hair more for rounding).
    grid.build(middle, (limit + largestStep) * (1 + 1e-9) + 1e-300);
    for (int i = 0; i < n; ++i) {
      grid.find(i, neighbours);
      for (int m = 0; m < neighbours.count; ++m) {
        const int j = neighbours.neighbour[m];
        if (j < i) continue;
        const Point a = from[j] - from[i];
        const Point d = (to[j] - to[i]) - a;
        const double dd = d.squaredNorm();
        const double s = dd > 0 ? std::min(std::max(-a.dot(d) / dd, 0.0), 1.0) : 0.0;
        const double squared = (a + s * d).squaredNorm();
        if (!(squared < limitSquared)) continue;
        const double distance = std::sqrt(squared) * metres;
        const double t = t0 + s * (t1 - t0);
        auto [entry, added] = closest.try_emplace(static_cast<long long>(i) * n + j,
                                                  SpacingWarning{i, j, distance, t});
        if (!added && distance < entry->second.distance) entry->second = {i, j, distance, t};
      }
    }
  }

  for (const auto& entry : closest) checks.spacing.push_back(entry.second);
  std::sort(checks.spacing.begin(), checks.spacing.end(), [](const SpacingWarning& x, const SpacingWarning& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  for (const SpeedWarning& dancer : fastest) {
    if (dancer.speed > c.limits.speed) checks.speed.push_back(dancer);
    if (dancer.speed > checks.fastest.speed) checks.fastest = dancer;
  }
  return checks;
}

}  // namespace samba
