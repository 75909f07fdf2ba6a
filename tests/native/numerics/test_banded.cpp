// SPDX-License-Identifier: MIT
// The banded LU solve against Eigen's dense LU with partial pivoting.
#include "core/numerics/banded.h"

#include <doctest/doctest.h>
#include <Eigen/Core>
#include <Eigen/LU>

#include <random>

namespace {

struct Solved {
  double fromEigen;  // the largest difference from Eigen's solution, relative to its size
  double residual;   // |A x - b| relative to |A| |x| + |b| (backward error), largest entry
  double eigenResidual;  // the same of Eigen's solution
};

// A random banded matrix (kl below, ku above) with its diagonal scaled by `diagonal` (a small one
// leaves the pivots to the row exchanges), solved both ways.
Solved solveBoth(std::mt19937_64& rng, int n, int kl, int ku, double diagonal) {
  std::uniform_real_distribution<double> entry(-1, 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) a(i, j) = entry(rng);
  for (int i = 0; i < n; ++i) a(i, i) = diagonal * (a(i, i) >= 0 ? 1 + a(i, i) : a(i, i) - 1);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) rhs(i) = entry(rng);
  const int width = samba::bandRowWidth(kl, ku);
  std::vector<double> band(n * width, 0.0), x(rhs.data(), rhs.data() + n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) band[i * width + (j - i + kl)] = a(i, j);
  samba::solveBanded(band, n, kl, ku, x);
  const Eigen::Map<const Eigen::VectorXd> solution(x.data(), n);
  const Eigen::VectorXd expected = a.partialPivLu().solve(rhs);
  auto backwardError = [&](const Eigen::VectorXd& v) {
    const Eigen::VectorXd scale = a.cwiseAbs() * v.cwiseAbs() + rhs.cwiseAbs();
    return ((a * v - rhs).cwiseAbs().array() / scale.array()).maxCoeff();
  };
  return {(solution - expected).cwiseAbs().maxCoeff() / std::max(1.0, expected.cwiseAbs().maxCoeff()),
          backwardError(solution), backwardError(expected)};
}

}  // namespace

TEST_CASE("a banded system is solved as Eigen's dense LU solves it, with rows exchanged or not") {
  std::mt19937_64 rng(3);
  // 3 and 3 are the path solves' widths (their loops fixed when compiling), the others take the
  // general loops.
  for (int n : {1, 2, 3, 6, 7, 40, 64, 301})
    for (const std::pair<int, int>& widths : {std::pair{0, 0}, {1, 1}, {3, 3}, {2, 5}, {4, 1}})
      for (double diagonal : {10.0, 1.0, 1e-3}) {
        // Plain variables: CAPTURE's lambda may not name a structured binding before C++20.
        const int kl = widths.first, ku = widths.second;
        CAPTURE(n);
        CAPTURE(kl);
        CAPTURE(ku);
        CAPTURE(diagonal);
        const Solved solved = solveBoth(rng, n, kl, ku, diagonal);
        // Backward stable as Eigen's LU: a few roundings, where Eigen's is (some small diagonals
        // make the matrix singular to rounding, condition 1e25, and both miss by their size).
        CHECK(solved.residual <= 10 * solved.eigenResidual + 1e-15);
        // A dominant diagonal is well conditioned: the solutions agree closely.
        if (diagonal == 10) CHECK(solved.fromEigen < 1e-13);
      }
}

TEST_CASE("a singular banded system gives finite numbers") {
  // Two equal rows: the second pivot is 0.
  const int kl = 1, ku = 1, width = samba::bandRowWidth(kl, ku);
  std::vector<double> band(3 * width, 0.0), x = {1, 1, 1};
  auto set = [&](int i, int j, double v) { band[i * width + (j - i + kl)] = v; };
  set(0, 0, 1);
  set(0, 1, 2);
  set(1, 0, 1);
  set(1, 1, 2);
  set(2, 1, 1);
  set(2, 2, 1);
  samba::solveBanded(band, 3, kl, ku, x);
  for (double v : x) CHECK(std::isfinite(v));
  // Two equal rows with right-hand sides far apart: the zero pivot's inverse multiplies their
  // difference, 1e4, which the smallest normal double as a pivot would take past the largest double.
  std::vector<double> pair(2 * width, 0.0), y = {1, 1e4 + 1};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) pair[i * width + (j - i + kl)] = 1;
  samba::solveBanded(pair, 2, kl, ku, y);
  for (double v : y) CHECK(std::isfinite(v));
}
