#include "checks.h"

#include "neighbours.h"
#include "stage.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace samba {
namespace {

// At most this many parts of one step between frames (a step of 1000 limits is not a dance).
constexpr int kMaxParts = 1000;

// Closer to the stage than this (metres) is on it: a place put on its edge may land a rounding
// error past it.
constexpr double kOffStageMetres = 1e-6;

// Each dancer that leaves the stage, at its farthest from it.
std::vector<OffStageWarning> offStage(const Stage& stage, const std::vector<Formation>& frames,
                                      const std::vector<double>& times) {
  const double metres = metresPerFileUnit(stage);
  const Point low = stage.corner;
  const Point high = stage.corner + Point(stage.width, stage.depth) * stage.scale;
  const int n = static_cast<int>(frames[0].size());
  std::vector<OffStageWarning> warnings;
  for (int i = 0; i < n; ++i) {
    OffStageWarning farthest{i, 0, 0, Point::Zero(), Edge::Left};
    for (size_t k = 0; k < frames.size(); ++k) {
      const Point& p = frames[k][i];
      const double dx = p.x() < low.x() ? p.x() - low.x() : p.x() > high.x() ? p.x() - high.x() : 0;
      const double dy = p.y() < low.y() ? p.y() - low.y() : p.y() > high.y() ? p.y() - high.y() : 0;
      const double distance = std::sqrt(dx * dx + dy * dy) * metres;
      if (!(distance > farthest.distance)) continue;
      const Edge edge = std::fabs(dx) >= std::fabs(dy) ? (dx < 0 ? Edge::Left : Edge::Right)
                                                       : (dy < 0 ? Edge::Top : Edge::Bottom);
      farthest = {i, distance, times[k], p, edge};
    }
    if (farthest.distance > kOffStageMetres) warnings.push_back(farthest);
  }
  return warnings;
}

}  // namespace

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
  Formation middle(n), partFrom(n), partTo(n);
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
    }
    // Steps longer than the limit are cut into equal parts no longer than it, so the grid's cells
    // stay within twice the limit however fast the dancers go: the work grows with the length of
    // the paths over the limit, not with the pairs.
    const int parts = std::max(1, static_cast<int>(std::min(std::ceil(largestStep / limit), double{kMaxParts})));
    const double partStep = largestStep / parts;
    for (int part = 0; part < parts; ++part) {
      const double u0 = static_cast<double>(part) / parts;
      const double u1 = static_cast<double>(part + 1) / parts;
      for (int i = 0; i < n; ++i) {
        partFrom[i] = from[i] + u0 * (to[i] - from[i]);
        partTo[i] = part + 1 == parts ? to[i] : from[i] + u1 * (to[i] - from[i]);
        middle[i] = (partFrom[i] + partTo[i]) / 2;
      }
      const double p0 = t0 + u0 * (t1 - t0), p1 = t0 + u1 * (t1 - t0);
      // A point of a path between the two lies within half its step of the midpoint, so a pair that
      // comes within the limit has midpoints within limit + partStep (a hair more for rounding).
      grid.build(middle, (limit + partStep) * (1 + 1e-9) + 1e-300);
      for (int i = 0; i < n; ++i) {
        grid.find(i, neighbours);
        for (int m = 0; m < neighbours.count; ++m) {
          const int j = neighbours.neighbour[m];
          if (j < i) continue;
          const Point a = partFrom[j] - partFrom[i];
          const Point d = (partTo[j] - partTo[i]) - a;
          const double dd = d.squaredNorm();
          const double s = dd > 0 ? std::min(std::max(-a.dot(d) / dd, 0.0), 1.0) : 0.0;
          const double squared = (a + s * d).squaredNorm();
          if (!(squared < limitSquared)) continue;
          const double distance = std::sqrt(squared) * metres;
          const double t = p0 + s * (p1 - p0);
          auto [entry, added] = closest.try_emplace(static_cast<long long>(i) * n + j,
                                                    SpacingWarning{i, j, distance, t});
          if (!added && distance < entry->second.distance) entry->second = {i, j, distance, t};
        }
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
  checks.offStage = offStage(c.stage, frames, times);
  return checks;
}

}  // namespace samba
