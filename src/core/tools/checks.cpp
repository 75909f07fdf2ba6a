// SPDX-License-Identifier: MIT
#include "tools/checks.h"

#include "model/stage.h"
#include "tools/approaches.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace samba {
namespace {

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

  std::vector<SpeedWarning> fastest(n);
  for (int i = 0; i < n; ++i) fastest[i].dancer = i;
  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    const double t0 = times[k], t1 = times[k + 1];
    const double duration = (t1 - t0) * seconds;
    for (int i = 0; i < n; ++i) {
      const double speed = (frames[k + 1][i] - frames[k][i]).norm() * metres / duration;
      if (speed > fastest[i].speed) fastest[i] = {i, speed, speed * secondsPerCount, t0, t1};
    }
  }
  // Each dancer's largest change of velocity at a frame, over the mean of its two steps' durations.
  std::vector<AccelerationWarning> largest(n);
  for (int i = 0; i < n; ++i) largest[i].dancer = i;
  for (size_t k = 1; k + 1 < frames.size(); ++k) {
    const double before = (times[k] - times[k - 1]) * seconds;
    const double after = (times[k + 1] - times[k]) * seconds;
    const double meanDuration = (before + after) / 2;
    for (int i = 0; i < n; ++i) {
      const Point change = (frames[k + 1][i] - frames[k][i]) / after - (frames[k][i] - frames[k - 1][i]) / before;
      const double acceleration = change.norm() * metres / meanDuration;
      if (acceleration > largest[i].acceleration) largest[i] = {i, acceleration, times[k - 1], times[k], times[k + 1]};
    }
  }
  // The closest approach of each pair under the limit, keyed by a * n + b.
  std::unordered_map<long long, SpacingWarning> closest;
  forEachCloseApproach(frames, c.limits.spacing / metres, [&](int k, int a, int b, double squared, double along) {
    const double distance = std::sqrt(squared) * metres;
    const double t = times[k] + along * (times[k + 1] - times[k]);
    auto [entry, added] = closest.try_emplace(static_cast<long long>(a) * n + b, SpacingWarning{a, b, distance, t});
    if (!added && distance < entry->second.distance) entry->second = {a, b, distance, t};
  });

  for (const auto& entry : closest) checks.spacing.push_back(entry.second);
  std::sort(checks.spacing.begin(), checks.spacing.end(), [](const SpacingWarning& x, const SpacingWarning& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  for (const SpeedWarning& dancer : fastest) {
    if (dancer.speed > c.limits.speed) checks.speed.push_back(dancer);
    if (dancer.speed > checks.fastest.speed) checks.fastest = dancer;
  }
  for (const AccelerationWarning& dancer : largest) {
    if (dancer.acceleration > c.limits.acceleration) checks.acceleration.push_back(dancer);
    if (dancer.acceleration > checks.largestAcceleration.acceleration) checks.largestAcceleration = dancer;
  }
  checks.offStage = offStage(c.stage, frames, times);
  return checks;
}

}  // namespace samba
