#include "banded.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace samba {

void solveBandedPositiveDefinite(std::vector<double>& band, int n, int p, std::vector<double>& x) {
  auto at = [&](int i, int j) -> double& { return band[i * (p + 1) + (i - j)]; };
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - p); j <= i; ++j) {
      double sum = at(i, j);
      for (int k = std::max(0, i - p); k < j; ++k) sum -= at(i, k) * at(j, k);
      if (i == j)
        at(i, i) = std::sqrt(std::max(sum, std::numeric_limits<double>::min()));
      else
        at(i, j) = sum / at(j, j);
    }
  }
  for (int i = 0; i < n; ++i) {
    double sum = x[i];
    for (int k = std::max(0, i - p); k < i; ++k) sum -= at(i, k) * x[k];
    x[i] = sum / at(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = x[i];
    for (int k = i + 1; k <= std::min(n - 1, i + p); ++k) sum -= at(k, i) * x[k];
    x[i] = sum / at(i, i);
  }
}

}  // namespace samba
