#include "banded.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace samba {

namespace {

// The inverse of the pivot, kept in place of L(i, i): the factor's divisions become products (the
// divisions' latency was half the solve's time).
double inversePivot(double sum) { return 1 / std::sqrt(std::max(sum, std::numeric_limits<double>::min())); }

// The solve for a half bandwidth P known when compiling: rows past the first P have fixed loop
// counts. Every sum is taken in the order of the general loops below, so the bits are the same.
template <int P>
void solveFixedBand(std::vector<double>& band, int n, std::vector<double>& x) {
  constexpr int kRow = P + 1;
  double* const L = band.data();
  // Row i holds L(i, i - d) at L[i * kRow + d] for d > 0, 1 / L(i, i) at d = 0.
  for (int i = 0; i < std::min(n, P); ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = L[i * kRow + (i - j)];
      for (int k = 0; k < j; ++k) sum -= L[i * kRow + (i - k)] * L[j * kRow + (j - k)];
      L[i * kRow + (i - j)] = i == j ? inversePivot(sum) : sum * L[j * kRow];
    }
  for (int i = P; i < n; ++i) {
    double* const row = L + i * kRow;
#pragma GCC unroll 8
    for (int dj = P; dj >= 0; --dj) {  // j = i - dj, in increasing order
      const double* const rowJ = row - dj * kRow;
      double sum = row[dj];
#pragma GCC unroll 8
      for (int dk = P; dk > dj; --dk) sum -= row[dk] * rowJ[dk - dj];  // k = i - dk, increasing
      row[dj] = dj == 0 ? inversePivot(sum) : sum * rowJ[0];
    }
  }
  for (int i = 0; i < n; ++i) {
    double sum = x[i];
    const double* const row = L + i * kRow;
    for (int d = std::min(i, P); d >= 1; --d) sum -= row[d] * x[i - d];
    x[i] = sum * row[0];
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = x[i];
    const int reach = std::min(n - 1 - i, P);
    for (int d = 1; d <= reach; ++d) sum -= L[(i + d) * kRow + d] * x[i + d];
    x[i] = sum * L[i * kRow];
  }
}

}  // namespace

void solveBandedPositiveDefinite(std::vector<double>& band, int n, int p, std::vector<double>& x) {
  if (p == 5) return solveFixedBand<5>(band, n, x);
  auto at = [&](int i, int j) -> double& { return band[i * (p + 1) + (i - j)]; };
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - p); j <= i; ++j) {
      double sum = at(i, j);
      for (int k = std::max(0, i - p); k < j; ++k) sum -= at(i, k) * at(j, k);
      if (i == j)
        at(i, i) = inversePivot(sum);
      else
        at(i, j) = sum * at(j, j);
    }
  }
  for (int i = 0; i < n; ++i) {
    double sum = x[i];
    for (int k = std::max(0, i - p); k < i; ++k) sum -= at(i, k) * x[k];
    x[i] = sum * at(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = x[i];
    for (int k = i + 1; k <= std::min(n - 1, i + p); ++k) sum -= at(k, i) * x[k];
    x[i] = sum * at(i, i);
  }
}

}  // namespace samba
