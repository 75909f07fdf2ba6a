#include "steadiness.h"

#include "lisama.h"

namespace samba {

double steadinessError(const std::vector<Formation>& frames, double radius) {
  const int m = static_cast<int>(frames.size()) - 1;
  if (m < 2) return 0;
  const int n = static_cast<int>(frames[0].size());
  double sum = 0;
  for (int b = 1; b < m; ++b) {
    for (int i = 0; i < n; ++i) {
      const LocalFit fit = fitLocal(frames[b - 1], frames[b], frames[b + 1], i, radius);
      const Point q = predict(fit, frames[b - 1][i], frames[b + 1][i], 0.5);
      sum += (q - frames[b][i]).squaredNorm();
    }
  }
  return sum / (static_cast<double>(m - 1) * n);
}

}  // namespace samba
