// SPDX-License-Identifier: MIT
#include "paper/steadiness.h"

#include "model/timeline.h"
#include "paper/lisama.h"
#include "paper/motions.h"

namespace samba {

double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius, std::vector<Formation>& predictions) {
  const int m = static_cast<int>(frames.size()) - 1;
  predictions.resize(frames.size());
  if (m < 2) return 0;
  const int n = static_cast<int>(frames[0].size());
  double sum = 0;
  FitScratch scratch;
  for (int b = 1; b < m; ++b) {
    const double u = fractionBetween(times, b - 1, b, b + 1);
    predictFormation(frames[b - 1], frames[b], frames[b + 1], u, radius, scratch, predictions[b]);
    // Each frame's sum on its own, then added in order: the solver sums its frames in parallel so.
    double frameSum = 0;
    for (int i = 0; i < n; ++i) frameSum += (predictions[b][i] - frames[b][i]).squaredNorm();
    sum += frameSum;
  }
  return sum / (static_cast<double>(m - 1) * n);
}

double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius) {
  std::vector<Formation> predictions;
  return steadinessError(frames, times, radius, predictions);
}

double steadinessError(const std::vector<Formation>& frames, double radius) {
  return steadinessError(frames, uniformTimes(static_cast<int>(frames.size()) - 2), radius);
}

}  // namespace samba
