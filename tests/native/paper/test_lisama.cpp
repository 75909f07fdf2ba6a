// SPDX-License-Identifier: MIT
// LISAMA (paper, section 4): the local fit of eq. 7 and the paper's prediction (lisama.h).
#include "core/paper/lisama.h"

#include <doctest/doctest.h>

using namespace samba;
using Eigen::Matrix2d;

TEST_CASE("neighbours moved by one affinity give that affinity's linear part") {
  Matrix2d L;
  L << 1.2, -0.4, 0.3, 0.8;
  const Formation a{Point(0, 0), Point(50, 5), Point(-10, 40), Point(30, -35)};
  Formation c;
  for (const Point& p : a) c.push_back(L * p + Point(7, -3));
  const LocalFit fit = fitLocal(a, a, c, 0, 150);
  REQUIRE(fit.hasNeighbours);
  CHECK((fit.affine - L).norm() < 1e-12);
}

TEST_CASE("a single neighbour gives exactly the similarity fit") {
  const Formation a{Point(0, 0), Point(40, 10)}, c{Point(5, 5), Point(20, 60)};
  const LocalFit fit = fitLocal(a, a, c, 0, 150);
  REQUIRE(fit.hasNeighbours);
  CHECK((fit.affine - fit.similarity).norm() < 1e-14);
  CHECK((fit.similarity * (a[1] - a[0]) - (c[1] - c[0])).norm() < 1e-12);
}

TEST_CASE("a formation's predictions are its dancers' own fits and predictions") {
  const Formation a{Point(0, 0), Point(50, 5), Point(-10, 40), Point(30, -35), Point(400, 0)};
  const Formation b{Point(5, 3), Point(60, 10), Point(-5, 50), Point(40, -30), Point(420, 10)};
  const Formation c{Point(12, 1), Point(70, 30), Point(-3, 62), Point(44, -20), Point(430, 40)};
  FitScratch scratch;
  Formation predictions;
  for (double u : {0.5, 0.3}) {
    predictFormation(a, b, c, u, 150, scratch, predictions);
    REQUIRE(predictions.size() == a.size());
    for (int i = 0; i < 5; ++i)
      CHECK(predictions[i] == a[i] + paperPredictionFactor(fitLocal(a, b, c, i, 150), u) * (c[i] - a[i]));
  }
}
