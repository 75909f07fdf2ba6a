#include "steadiness.h"

#include "lisama.h"
#include "motions.h"
#include "timeline.h"

namespace samba {

double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius) {
  const int m = static_cast<int>(frames.size()) - 1;
  if (m < 2) return 0;
  const int n = static_cast<int>(frames[0].size());
  double sum = 0;
  for (int b = 1; b < m; ++b) {
    const double u = fractionBetween(times, b - 1, b, b + 1);
    for (int i = 0; i < n; ++i) {
      const LocalFit fit = fitLocal(frames[b - 1], frames[b], frames[b + 1], i, radius);
      const Point q = predict(fit, frames[b - 1][i], frames[b + 1][i], u);
      sum += (q - frames[b][i]).squaredNorm();
    }
  }
  return sum / (static_cast<double>(m - 1) * n);
}

double steadinessError(const std::vector<Formation>& frames, double radius) {
  return steadinessError(frames, uniformTimes(static_cast<int>(frames.size()) - 2), radius);
}

}  // namespace samba
