// SPDX-License-Identifier: MIT
#include "paper/algorithm1.h"

#include "model/timeline.h"
#include "paper/lisama.h"
#include "paper/steadiness.h"

#include <algorithm>

namespace samba {

PaperPasses runAlgorithm1(Frames& frames, const Settings& s, double size,
                          const PassObserver& onPass) {
  std::vector<Formation>& p = frames.positions;
  const int last = frames.last(), n = frames.dancers;
  const double threshold = s.tolerance * size * size;
  PaperPasses run;
  run.history.push_back(steadinessError(p, frames.times, s.radius));
  if (onPass) onPass(run.passes, run.history.back());
  FitScratch scratch;
  Formation predictions;
  int spread = s.spread;
  while (run.passes < s.maxPasses) {
    const bool settled = s.schedule == Schedule::Fixed || spread == 1;
    for (int b = 1; b < last; ++b) {
      const int a = std::max(frames.formationBefore[b], b - spread);
      const int c = std::min(frames.formationAfter[b], b + spread);
      predictFormation(p[a], p[b], p[c], fractionBetween(frames.times, a, b, c), s.radius, scratch,
                       predictions);
      for (int i = 0; i < n; ++i)
        if (!frames.isHeld(b, i)) p[b][i] += s.step * (predictions[i] - p[b][i]);
    }
    ++run.passes;
    run.history.push_back(steadinessError(p, frames.times, s.radius));
    if (onPass) onPass(run.passes, run.history.back());
    if (s.schedule == Schedule::Halving) spread = std::max(1, spread / 2);
    if (settled && run.history.back() <= threshold) break;
  }
  return run;
}

}  // namespace samba
