// SPDX-License-Identifier: MIT
// kappa_search.cpp: see kappa_search.h.
#include "solver/kappa_search.h"

#include "solver/tuning.h"

#include <algorithm>
#include <cmath>

namespace samba {

bool StallTest::stalled(double largestCorrection) {
  corrections_.push_back(largestCorrection);
  const int attempt = static_cast<int>(corrections_.size());
  if (attempt >= kAttemptPasses) return true;
  if (attempt <= kStallPasses) return false;
  const auto lately = corrections_.end() - kStallPasses;
  return *std::min_element(lately, corrections_.end()) > kStallShare * *std::min_element(corrections_.begin(), lately);
}

double KappaSearch::next(double kappa, bool converged) {
  (converged ? keptAnchor : stalledAnchor) = kappa;
  if (converged && stalledAnchor == 0) return 0;
  if (keptAnchor == 0) return 2 * kappa;
  if (refinements == kRefinements) return 0;
  ++refinements;
  return std::sqrt(stalledAnchor * keptAnchor);
}

}  // namespace samba
