// SPDX-License-Identifier: MIT
// measures.cpp: see measures.h.
#include "measures.h"

#include "core/tools/approaches.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace samba {

double unevenPace(const std::vector<Formation>& frames, const std::vector<double>& times, double still) {
  double worst = 0;
  const size_t n = frames.empty() ? 0 : frames[0].size();
  for (size_t i = 0; i < n; ++i) {
    double length = 0, fastest = 0;
    for (size_t k = 1; k < frames.size(); ++k) {
      const double step = (frames[k][i] - frames[k - 1][i]).norm();
      length += step;
      fastest = std::max(fastest, step / (times[k] - times[k - 1]));
    }
    const double span = times.back() - times.front();
    if (length > still) worst = std::max(worst, fastest / (length / span));
  }
  return worst;
}

double fastestSpeed(const std::vector<Formation>& frames, const std::vector<double>& times) {
  double fastest = 0;
  for (size_t k = 1; k < frames.size(); ++k)
    for (size_t i = 0; i < frames[k].size(); ++i)
      fastest = std::max(fastest, (frames[k][i] - frames[k - 1][i]).norm() / (times[k] - times[k - 1]));
  return fastest;
}

double largestShift(const std::vector<Formation>& a, const std::vector<Formation>& b) {
  double worst = 0;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k)
    for (size_t i = 0; i < a[k].size() && i < b[k].size(); ++i) worst = std::max(worst, (a[k][i] - b[k][i]).norm());
  return worst;
}

double keptApart(const std::vector<Formation>& frames, const std::vector<Formation>& straight, double limit) {
  std::map<std::pair<int, int>, double> straightClosest, closest;
  auto record = [](std::map<std::pair<int, int>, double>& into) {
    return [&into](int, int a, int b, double squared, double) {
      auto [entry, added] = into.try_emplace({a, b}, squared);
      if (!added) entry->second = std::min(entry->second, squared);
    };
  };
  forEachCloseApproach(straight, limit, record(straightClosest));
  forEachCloseApproach(frames, limit, record(closest));
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& [pair, squared] : closest) {
    const auto found = straightClosest.find(pair);
    const double target = found == straightClosest.end() ? limit : std::min(limit, std::sqrt(found->second));
    if (target > 0) worst = std::min(worst, std::sqrt(squared) / target);
  }
  return worst;
}

double turnBetween(const Point& a, const Point& b) {
  const double norms = a.norm() * b.norm();
  if (!(norms > 0)) return 0;
  return std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0)) * 180 / 3.14159265358979323846;
}

ThroughPlace throughPlace(const std::vector<Formation>& frames, int k, int dancer, int reach) {
  const int last = static_cast<int>(frames.size()) - 1;
  const Point place = frames[k][dancer];
  auto step = [&](int j) { return frames[j + 1][dancer] - frames[j][dancer]; };
  auto distance = [&](int j) { return (frames[j][dancer] - place).norm(); };
  ThroughPlace through;
  for (int j = std::max(1, k - reach); j <= std::min(last - 1, k + reach); ++j) {
    through.turn = std::max(through.turn, turnBetween(step(j - 1), step(j)));
  }
  for (int j = std::max(0, k - reach - 1); j < k; ++j)
    through.backtrack = std::max(through.backtrack, distance(j + 1) - distance(j));
  for (int j = k; j < std::min(last, k + reach + 1); ++j)
    through.backtrack = std::max(through.backtrack, distance(j) - distance(j + 1));
  return through;
}

}  // namespace samba
