// SPDX-License-Identifier: MIT
#include "numerics/banded.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace samba {

namespace {

// sqrt of the least normal double: 1 / kLeastPivot is about 7e153, and its product with another
// such entry still finite.
const double kLeastPivot = std::sqrt(std::numeric_limits<double>::min());

// The LU solve for band widths known when compiling (KL = KU = 0 for ones known only when running):
// columns far enough from the end have fixed loop counts. The same operations in the same order
// either way, so the same bits.
template <int KL, int KU>
void solveFixedLU(std::vector<double>& band, int n, int kl, int ku, std::vector<double>& x) {
  if (KL > 0) kl = KL, ku = KU;
  const int width = bandRowWidth(kl, ku), reach = kl + ku;
  double* const A = band.data();
  auto at = [&](int i, int j) -> double& { return A[i * width + (j - i + kl)]; };
  auto column = [&](int c, int rows, int columns) {
    int pivotRow = c;
    for (int r = c + 1; r <= c + rows; ++r)
      if (std::abs(at(r, c)) > std::abs(at(pivotRow, c))) pivotRow = r;
    // Both rows are zero left of column c (eliminated), and within the band from it on.
    if (pivotRow != c) {
      for (int j = c; j <= c + columns; ++j) std::swap(at(c, j), at(pivotRow, j));
      std::swap(x[c], x[pivotRow]);
    }
    // Kept as its inverse (the eliminations and the back substitution multiply by it), at least
    // kLeastPivot in size so that the inverse and the products with it stay finite.
    double& pivot = at(c, c);
    if (!(std::abs(pivot) >= kLeastPivot)) pivot = std::copysign(kLeastPivot, pivot);
    pivot = 1 / pivot;
    for (int r = c + 1; r <= c + rows; ++r) {
      const double factor = at(r, c) * pivot;
      at(r, c) = 0;
      for (int j = c + 1; j <= c + columns; ++j) at(r, j) -= factor * at(c, j);
      x[r] -= factor * x[c];
    }
  };
  const int whole = KL > 0 ? n - reach : 0;
  for (int c = 0; c < whole; ++c) column(c, KL, KL + KU);
  for (int c = std::max(whole, 0); c < n; ++c) column(c, std::min(n - 1, c + kl) - c, std::min(n - 1, c + reach) - c);
  for (int i = n - 1; i >= 0; --i) {
    double sum = x[i];
    for (int j = i + 1; j <= std::min(n - 1, i + reach); ++j) sum -= at(i, j) * x[j];
    x[i] = sum * at(i, i);
  }
}

}  // namespace

void solveBanded(std::vector<double>& band, int n, int kl, int ku, std::vector<double>& x) {
  if (kl == 3 && ku == 3) return solveFixedLU<3, 3>(band, n, kl, ku, x);
  solveFixedLU<0, 0>(band, n, kl, ku, x);
}

}  // namespace samba
