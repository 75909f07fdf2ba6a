// SPDX-License-Identifier: MIT
#include "model/timeline.h"

#include "paper/motions.h"

#include <algorithm>
#include <cmath>

namespace samba {

namespace {

int frameAt(const std::vector<double>& times, double t) {
  return static_cast<int>(std::lower_bound(times.begin(), times.end(), t) - times.begin());
}

}  // namespace

Timeline buildTimeline(const Choreography& choreography) {
  const int f = choreography.settings.frames;
  std::vector<double> keys;
  for (const KeyFormation& formation : choreography.formations) keys.push_back(formation.t);
  for (const Pin& pin : choreography.pins) keys.push_back(pin.t);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  Timeline timeline;
  timeline.times = uniformTimes(f);
  std::vector<bool> taken(f + 2, false);
  std::vector<double> added;
  for (double t : keys) {
    const int k = std::clamp(static_cast<int>(std::lround(t * (f + 1))), 1, f);
    if (taken[k]) {
      added.push_back(t);
    } else {
      taken[k] = true;
      timeline.times[k] = t;
    }
  }
  // A key that found its frame taken lies between that frame's (smaller) key and the next frame.
  timeline.times.insert(timeline.times.end(), added.begin(), added.end());
  std::sort(timeline.times.begin(), timeline.times.end());

  for (const KeyFormation& formation : choreography.formations)
    timeline.formationFrames.push_back(frameAt(timeline.times, formation.t));
  for (const Pin& pin : choreography.pins)
    timeline.pinFrames.push_back(frameAt(timeline.times, pin.t));
  return timeline;
}

double fractionBetween(const std::vector<double>& times, int a, int b, int c) {
  const double m = static_cast<double>(times.size() - 1);
  if (times[a] == a / m && times[b] == b / m && times[c] == c / m)
    return static_cast<double>(b - a) / (c - a);
  return (times[b] - times[a]) / (times[c] - times[a]);
}

}  // namespace samba
