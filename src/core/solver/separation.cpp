// SPDX-License-Identifier: MIT
// separation.cpp: see separation.h.
#include "solver/separation.h"

#include "model/stage.h"
#include "numerics/smooth_step.h"
#include "solver/tuning.h"
#include "tools/approaches.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace samba {

double spacingLimit(const Choreography& c) { return c.limits.spacing / metresPerFileUnit(c.stage); }

Separation keepApart(const Choreography& c, const std::vector<Formation>& straight, const std::vector<double>& times,
                     std::vector<Formation>& frames) {
  Separation result;
  const int n = static_cast<int>(c.start.size());
  const int last = static_cast<int>(frames.size()) - 1;
  const double limit = spacingLimit(c);
  if (n < 2 || last < 1 || !(limit > 0)) return result;
  std::unordered_map<long long, double> straightNearest;
  forEachCloseApproach(straight, limit, [&](int, int a, int b, double squared, double) {
    auto [entry, added] = straightNearest.try_emplace(static_cast<long long>(a) * n + b, squared);
    if (!added) entry->second = std::min(entry->second, squared);
  });
  auto target = [&](int a, int b) {
    const auto found = straightNearest.find(static_cast<long long>(a) * n + b);
    return found == straightNearest.end() ? limit : std::min(limit, std::sqrt(found->second));
  };
  const std::vector<Formation> steadied = frames;
  const size_t samples = (last + 1) * static_cast<size_t>(n);
  std::vector<double> beta(samples, 0.0), raised(samples, 0.0);
  std::vector<char> allStraight(n, 0), closeDancers(n, 0), changed(samples, 1);
  while (true) {
    bool tooClose = false;
    double largestRaise = 0;
    std::fill(closeDancers.begin(), closeDancers.end(), 0);
    raised = beta;
    // A pair none of whose samples moved in the last round is as far apart as then, where no round
    // raised its beta: only pairs with a moved sample can raise one now.
    forEachCloseApproach(frames, limit, [&](int k, int a, int b, double squared, double along) {
      const double wanted = target(a, b);
      if (!(wanted > 0)) return;
      const double shortfall = 1 - std::sqrt(squared) / wanted;
      if (!(shortfall > kSeparationSlack)) return;
      if (shortfall > kSeparationShort) {
        tooClose = true;
        closeDancers[a] = closeDancers[b] = 1;
      }
      const double raise =
          kSeparationGain * shortfall * smoothStep((shortfall - kSeparationSlack) / (kSeparationShort - kSeparationSlack));
      const double t = times[k] + along * (times[k + 1] - times[k]);
      for (const int i : {a, b})
        for (int f = 0; f <= last; ++f) {
          const double gap = std::fabs(times[f] - t);
          if (!(gap < kSeparationWindow)) continue;
          const size_t j = static_cast<size_t>(f) * n + i;
          raised[j] = std::max(raised[j], std::min(1.0, beta[j] + raise * smoothStep(1 - gap / kSeparationWindow)));
          largestRaise = std::max(largestRaise, raised[j] - beta[j]);
        }
    }, &changed);
    if (!(largestRaise > 0) || (!tooClose && result.rounds >= kSeparationRounds)) break;
    ++result.rounds;
    beta.swap(raised);
    if (result.rounds > kSeparationRounds)
      for (int i = 0; i < n; ++i)
        if (closeDancers[i] && !allStraight[i]) {
          allStraight[i] = 1;
          for (int k = 0; k <= last; ++k) beta[static_cast<size_t>(k) * n + i] = 1;
        }
    for (int k = 0; k <= last; ++k)
      for (int i = 0; i < n; ++i) {
        const size_t j = static_cast<size_t>(k) * n + i;
        const double b = beta[j];
        const Point moved = b == 0 ? steadied[k][i] : b == 1 ? straight[k][i] : steadied[k][i] + b * (straight[k][i] - steadied[k][i]);
        changed[j] = moved != frames[k][i];
        frames[k][i] = moved;
      }
  }
  for (const double b : beta) result.moved += b > 0;
  return result;
}

}  // namespace samba
