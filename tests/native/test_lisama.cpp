// LISAMA (paper, section 4): the local fit of eq. 7, its regularisation and its prediction.
#include "lisama.h"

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

TEST_CASE("neighbours outside the radius are not seen; alone, a dancer moves linearly") {
  const Formation a{Point(0, 0), Point(200, 0)}, c{Point(10, 10), Point(250, 80)};
  const LocalFit fit = fitLocal(a, a, c, 0, 150);
  CHECK_FALSE(fit.hasNeighbours);
  CHECK((predict(fit, a[0], c[0], 0.25) - Point(2.5, 2.5)).norm() < 1e-15);
}

TEST_CASE("the prediction is continuous where the fit loses its real steady power") {
  LocalFit fit;
  fit.hasNeighbours = true;
  fit.similarity = Matrix2d::Identity();
  auto at = [&](double eps) {
    fit.affine << 1, 0.3, 0, eps;  // det = eps: the fit flips orientation at eps = 0
    return predict(fit, Point(0, 0), Point(30, 40), 0.5);
  };
  CHECK((at(1e-9) - at(-1e-9)).norm() < 1e-6);
  CHECK((at(0.5) - at(0.4)).norm() < 5);
  fit.affine << 1, 0.3, 0, 1.1;  // far from the boundary: the fit's own power, untouched
  fit.similarity = 2 * Matrix2d::Identity();
  const Point own = predict(fit, Point(0, 0), Point(30, 40), 0.5);
  fit.similarity = 0.5 * Matrix2d::Identity();
  CHECK(predict(fit, Point(0, 0), Point(30, 40), 0.5) == own);
}
