// LISAMA (paper, section 4): the local fit of eq. 7, its regularisation and its prediction.
#include "lisama.h"

#include <doctest/doctest.h>

#include <cmath>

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

TEST_CASE("a dancer's neighbours are those inside the radius, with eq. 3's weights, in order") {
  const Formation b{Point(0, 0), Point(100, 0), Point(0, 149.9), Point(0, 150), Point(60, 80),
                    Point(0, 0)};
  Neighbours found;
  for (int i = 0; i < static_cast<int>(b.size()); ++i) {
    findNeighbours(b, i, 150, found);
    std::vector<int> expected;
    for (int k = 0; k < static_cast<int>(b.size()); ++k)
      if (k != i && (b[k] - b[i]).norm() < 150) expected.push_back(k);
    CAPTURE(i);
    CHECK(std::vector<int>(found.neighbour.begin(), found.neighbour.begin() + found.count) == expected);
    for (int j = 0; j < found.count; ++j) {
      const double x = 1 - (b[found.neighbour[j]] - b[i]).squaredNorm() / (150.0 * 150.0);
      CHECK(found.weight[j] == doctest::Approx(x * x * x).epsilon(1e-14));
    }
  }
  // A coincident dancer has weight 1; one at exactly the radius (dancer 3 from dancer 0) has none.
  findNeighbours(b, 0, 150, found);
  REQUIRE(found.count == 4);  // dancers 1, 2, 4 and 5
  CHECK(found.neighbour[3] == 5);
  CHECK(found.weight[3] == 1);
}

TEST_CASE("a formation's predictions are its dancers' own fits and predictions") {
  const Formation a{Point(0, 0), Point(50, 5), Point(-10, 40), Point(30, -35), Point(400, 0)};
  const Formation b{Point(5, 3), Point(60, 10), Point(-5, 50), Point(40, -30), Point(420, 10)};
  const Formation c{Point(12, 1), Point(70, 30), Point(-3, 62), Point(44, -20), Point(430, 40)};
  Neighbours scratch;
  Formation predictions;
  for (double u : {0.5, 0.3}) {
    predictFormation(a, b, c, u, 150, scratch, predictions);
    REQUIRE(predictions.size() == a.size());
    for (int i = 0; i < 5; ++i)
      CHECK(predictions[i] == predict(fitLocal(a, b, c, i, 150), a[i], c[i], u));
  }
}

TEST_CASE("where the fit falls back on the similarity, it counts as much as it explains") {
  // The neighbours are mirrored and squashed, L = diag(1, -0.8): no real steady power. The
  // similarity fit is 0.1 I and explains 400 * 0.01 / 328 of their motion.
  const Formation a{Point(0, 0), Point(10, 0), Point(0, 10), Point(-10, 0), Point(0, -10)};
  Formation c;
  for (const Point& p : a) c.push_back(Point(p.x(), -0.8 * p.y()) + Point(30, 40));
  const LocalFit fit = fitLocal(a, a, c, 0, 150);
  REQUIRE(fit.hasNeighbours);
  CHECK(fit.similarityExplains == doctest::Approx(4.0 / 328).epsilon(1e-12));
  // The similarity's own steady power would go 1 / (sqrt(0.1) + 1) = 76% of the way at u = 1/2.
  const double share = fit.similarityExplains / (std::sqrt(0.1) + 1) + (1 - fit.similarityExplains) * 0.5;
  CHECK((predict(fit, a[0], c[0], 0.5) - share * c[0]).norm() < 1e-12);
  // Neighbours that follow one similarity are fully explained.
  Formation turned;
  for (const Point& p : a) turned.push_back(Point(0.6 * p.x() - 0.8 * p.y(), 0.8 * p.x() + 0.6 * p.y()));
  CHECK(fitLocal(a, a, turned, 0, 150).similarityExplains == doctest::Approx(1).epsilon(1e-12));
}
