// The banded Cholesky solve against Eigen's dense one.
#include "banded.h"

#include <doctest/doctest.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <random>

TEST_CASE("a banded positive definite system is solved as Eigen's dense Cholesky solves it") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> entry(-1, 1);
  for (int n : {1, 2, 6, 40, 301})
    for (int p : {0, 1, 5}) {
      // B B^T + n I with B banded (lower, bandwidth p) is banded with half bandwidth p.
      Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - p); j <= i; ++j) b(i, j) = entry(rng);
      const Eigen::MatrixXd h = b * b.transpose() + Eigen::MatrixXd::Identity(n, n);
      Eigen::VectorXd rhs(n);
      for (int i = 0; i < n; ++i) rhs(i) = entry(rng);
      std::vector<double> band(n * (2 * p + 1), 0.0), x(rhs.data(), rhs.data() + n);
      const int q = 2 * p;  // B B^T has half bandwidth 2 p
      for (int i = 0; i < n; ++i)
        for (int d = 0; d <= q && d <= i; ++d) band[i * (q + 1) + d] = h(i, i - d);
      samba::solveBandedPositiveDefinite(band, n, q, x);
      const Eigen::VectorXd expected = h.llt().solve(rhs);
      for (int i = 0; i < n; ++i) CHECK(x[i] == doctest::Approx(expected(i)).epsilon(1e-12));
    }
}

TEST_CASE("the half bandwidth of the path solves (5, its loops fixed when compiling) is solved alike") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> entry(-1, 1);
  constexpr int p = 5;
  for (int n : {1, 3, 5, 6, 7, 64, 200}) {
    // A symmetric band with a dominant diagonal is positive definite.
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - p); j < i; ++j) h(i, j) = h(j, i) = entry(rng);
    for (int i = 0; i < n; ++i) h(i, i) = 2 * p + 1 + entry(rng);
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) rhs(i) = entry(rng);
    std::vector<double> band(n * (p + 1), 0.0), x(rhs.data(), rhs.data() + n);
    for (int i = 0; i < n; ++i)
      for (int d = 0; d <= p && d <= i; ++d) band[i * (p + 1) + d] = h(i, i - d);
    samba::solveBandedPositiveDefinite(band, n, p, x);
    const Eigen::VectorXd expected = h.llt().solve(rhs);
    for (int i = 0; i < n; ++i) CHECK(x[i] == doctest::Approx(expected(i)).epsilon(1e-12));
  }
}
