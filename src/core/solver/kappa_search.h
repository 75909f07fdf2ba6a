// SPDX-License-Identifier: MIT
// kappa_search.h: how solveAnchored (anchored.h) chooses the kappa of (A): when an attempt at one
// kappa has stalled, and which kappa to try after an attempt has ended.
//
// StallTest records the largest correction of each pass of an attempt (a double >= 0) and says
// whether the attempt has stalled: it has run kAttemptPasses passes, or its last kStallPasses passes
// have not brought the largest correction below kStallShare of the least before them (tuning.h).
// clear() starts a new attempt.
//
// KappaSearch takes the kappa of each attempt that ended and whether it converged, and gives the
// kappa of the next attempt, or 0 once the search is over; keptAnchor is then the kappa whose
// solution is returned. The first kappa converging ends it at once. Otherwise kappa doubles until an
// attempt converges, then is bisected geometrically (by square roots, which round alike on every
// platform) between the greatest that stalled and the least that converged, kRefinements times: the
// result is the least kappa that converged, to within 2^(1 / 2^kRefinements) of the least that would.
#pragma once

#include <vector>

namespace samba {

class StallTest {
 public:
  bool stalled(double largestCorrection);
  void clear() { corrections_.clear(); }

 private:
  std::vector<double> corrections_;
};

struct KappaSearch {
  double stalledAnchor = 0;  // the greatest kappa whose attempt stalled (0: none yet)
  double keptAnchor = 0;     // the least kappa whose attempt converged (0: none yet)
  int refinements = 0;       // bisections run

  double next(double kappa, bool converged);
};

}  // namespace samba
