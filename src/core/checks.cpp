#include "checks.h"

#include "approaches.h"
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
  return checks;
}

}  // namespace samba
