// SPDX-License-Identifier: MIT
#include "paper/steadiness.h"

#include "model/timeline.h"
#include "numerics/parallel.h"
#include "paper/lisama.h"
#include "paper/motions.h"

#include <algorithm>
#include <vector>

namespace samba {

double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius, std::vector<Formation>& predictions, int threads) {
  const int m = static_cast<int>(frames.size()) - 1;
  predictions.resize(frames.size());
  if (m < 2) return 0;
  const int n = static_cast<int>(frames[0].size());
  const int workers = std::min(threadsFor(threads, static_cast<double>(n) * (m + 1)), m - 1);
  WorkerPool pool(workers);
  std::vector<FitScratch> scratch(pool.threads());
  std::vector<double> frameSums(m + 1, 0.0);
  pool.forEachChunk(m - 1, [&](int begin, int end, int worker) {
    for (int b = begin + 1; b < end + 1; ++b) {
      const double u = fractionBetween(times, b - 1, b, b + 1);
      predictFormation(frames[b - 1], frames[b], frames[b + 1], u, radius, scratch[worker], predictions[b]);
      double frameSum = 0;
      for (int i = 0; i < n; ++i) frameSum += (predictions[b][i] - frames[b][i]).squaredNorm();
      frameSums[b] = frameSum;
    }
  });
  // Each frame's sum on its own, then added in order: the same bits for any number of threads, and
  // the solver's (which sums its frames so too).
  double sum = 0;
  for (int b = 1; b < m; ++b) sum += frameSums[b];
  return sum / (static_cast<double>(m - 1) * n);
}

double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius, int threads) {
  std::vector<Formation> predictions;
  return steadinessError(frames, times, radius, predictions, threads);
}

double steadinessError(const std::vector<Formation>& frames, double radius) {
  return steadinessError(frames, uniformTimes(static_cast<int>(frames.size()) - 2), radius);
}

}  // namespace samba
