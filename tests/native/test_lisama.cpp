// LISAMA (paper, section 4): the local fit of eq. 7, its regularisation and its prediction.
#include "lisama.h"

#include "affine.h"

#include <Eigen/LU>
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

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
  CHECK((predict(fit, a[0], c[0], 0.25, 1) - Point(2.5, 2.5)).norm() < 1e-15);
}

TEST_CASE("the prediction is continuous where the fit loses its real steady power") {
  LocalFit fit;
  fit.hasNeighbours = true;
  fit.similarity = Matrix2d::Identity();
  auto at = [&](double eps) {
    fit.affine << 1, 0.3, 0, eps;  // det = eps: the fit flips orientation at eps = 0
    return predict(fit, Point(0, 0), Point(30, 40), 0.5, 1);
  };
  CHECK((at(1e-9) - at(-1e-9)).norm() < 1e-6);
  CHECK((at(0.5) - at(0.4)).norm() < 5);
  fit.affine << 1, 0.3, 0, 1.1;  // far from the boundary: the fit's own power, untouched
  fit.similarity = 2 * Matrix2d::Identity();
  const Point own = predict(fit, Point(0, 0), Point(30, 40), 0.5, 1);
  fit.similarity = 0.5 * Matrix2d::Identity();
  CHECK(predict(fit, Point(0, 0), Point(30, 40), 0.5, 1) == own);
}

TEST_CASE("a loose fit near a half turn is not steep where its complex eigenvalues become real") {
  // The fit that held the random crowd of 2000 (docs/benchmarks.md): two eigenvalues near -0.41,
  // complex or real by the sign of D = ((L00 - L11) / 2)^2 + L01 L10, which crosses 0 at
  // L10 = -0.006925. Explaining 74% of its neighbours' motion, its factor changes by at most a few
  // times the change of L across the switch; an exact fit keeps its power up to the narrow margin.
  auto steepest = [](double explains) {
    double steepest = 0, previousEntry = 0;
    Matrix2d previous = Matrix2d::Zero();
    for (int k = 0; k <= 2000; ++k) {
      const double entry = -0.0075 + 0.0011 * k / 2000;
      LocalFit fit;
      fit.hasNeighbours = true;
      fit.affine << -0.465, 0.383, entry, -0.362;
      fit.paperAffine = fit.affine;
      const double scale = (fit.affine(0, 0) + fit.affine(1, 1)) / 2;
      const double turn = (fit.affine(1, 0) - fit.affine(0, 1)) / 2;
      fit.similarity << scale, -turn, turn, scale;
      fit.similarityExplains = 0.6;
      fit.affineExplains = explains;
      fit.weight = 3;
      fit.effectiveNeighbours = 7;
      const Matrix2d G = predictionFactor(fit, 0.5, 1);
      REQUIRE(G.allFinite());
      if (k > 0) steepest = std::max(steepest, (G - previous).norm() / (entry - previousEntry));
      previous = G;
      previousEntry = entry;
    }
    return steepest;
  };
  CHECK(steepest(0.74) < 5);
  CHECK(steepest(0.9) < 100);
  CHECK(steepest(1) > 1000);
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

TEST_CASE("where the fit falls back on the similarity, a loose one barely strays from linear motion") {
  // The neighbours are mirrored and squashed, L = diag(1, -0.8): no real steady power. The
  // similarity fit is 0.1 I and explains 400 * 0.01 / 328 of their motion.
  const Formation a{Point(0, 0), Point(10, 0), Point(0, 10), Point(-10, 0), Point(0, -10)};
  Formation c;
  for (const Point& p : a) c.push_back(Point(p.x(), -0.8 * p.y()) + Point(30, 40));
  const LocalFit fit = fitLocal(a, a, c, 0, 150);
  REQUIRE(fit.hasNeighbours);
  CHECK(fit.similarityExplains == doctest::Approx(4.0 / 328).epsilon(1e-12));
  // The similarity's own steady power would go 1 / (sqrt(0.1) + 1) = 76% of the way at u = 1/2;
  // the prediction stays within a hundredth of the chord of the midpoint.
  CHECK((predict(fit, a[0], c[0], 0.5, 1) - 0.5 * c[0]).norm() < 0.01 * c[0].norm());
  // The paper takes the similarity's power all the same.
  CHECK((a[0] + paperPredictionFactor(fit, 0.5) * c[0] - c[0] / (std::sqrt(0.1) + 1)).norm() < 1e-12);
  // Neighbours that follow one similarity are fully explained, and followed exactly.
  Formation turned;
  for (const Point& p : a) turned.push_back(Point(0.6 * p.x() - 0.8 * p.y(), 0.8 * p.x() + 0.6 * p.y()));
  const LocalFit exact = fitLocal(a, a, turned, 0, 150);
  CHECK(exact.similarityExplains == doctest::Approx(1).epsilon(1e-12));
  CHECK(exact.affineExplains == doctest::Approx(1).epsilon(1e-12));
}

namespace {

// Six neighbours about the origin, moved by the linear map L (and translated).
LocalFit affineNeighbourhood(const Matrix2d& L) {
  const Formation a{Point(0, 0), Point(40, 5), Point(-12, 35), Point(-30, -20), Point(25, -33), Point(5, 60), Point(-50, 8)};
  Formation c;
  for (const Point& p : a) c.push_back(L * p + Point(70, -20));
  return fitLocal(a, a, c, 0, 150);
}

Matrix2d turn(double angle, double scale) {
  Matrix2d m;
  m << scale * std::cos(angle), -scale * std::sin(angle), scale * std::sin(angle), scale * std::cos(angle);
  return m;
}

}  // namespace

TEST_CASE("a fit collapsing onto a line keeps its own power, and folding over blends to the similarity") {
  // L = V diag(0.8, lambda2) V^-1 with a well-explained fit: lambda2 > 0 is the paper's power all
  // the way to the collapse, lambda2 < 0 (no real power) the folded factor at first, the
  // similarity's power (explaining all) from lambda2 = -0.4 on.
  Matrix2d V;
  V << 1, 0.3, -0.2, 1;
  LocalFit fit;
  fit.hasNeighbours = true;
  fit.weight = 1;
  fit.similarity = turn(0.3, 0.7);
  auto withSecond = [&](double lambda2) {
    fit.affine = V * Eigen::Vector2d(0.8, lambda2).asDiagonal() * V.inverse();
    return predictionFactor(fit, 0.5, 1);
  };
  for (const double lambda2 : {0.3, 1e-3, 1e-8}) {
    const Matrix2d own = withSecond(lambda2);
    CHECK((own - steadyPowerFactors(fit.affine, 0.5)->translation).norm() < 1e-12);
  }
  for (const double lambda2 : {-1e-8, -1e-3, -0.02}) {
    const Matrix2d folding = withSecond(lambda2);
    CHECK((folding - *foldedTranslationFactor(fit.affine, 0.5)).norm() < 0.02);
  }
  const Matrix2d similar = steadyPowerFactors(fit.similarity, 0.5)->translation;
  CHECK((withSecond(-0.4) - similar).norm() < 1e-12);
  CHECK((withSecond(-2.0) - similar).norm() < 1e-12);
  // Continuous throughout: no step of 1e-4 in lambda2 moves G by more than sqrt(1e-4), the steady
  // power's own slope at the collapse (g = 1 - |lambda|^(1/2) + O(lambda)).
  double largest = 0;
  Matrix2d previous = withSecond(0.05);
  for (int k = 1; k <= 5000; ++k) {
    const Matrix2d next = withSecond(0.05 - 1e-4 * k);
    largest = std::max(largest, (next - previous).norm());
    previous = next;
  }
  CHECK(largest < 0.015);
}

TEST_CASE("neighbours moved by an exact affinity are predicted by its steady power") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // A stretch up to 5:1, a shear up to 2, a turn up to 170 degrees with a scale of 0.05 to 8.
    const double stretch = std::exp((2 * unit(rng) - 1) * std::log(5.0)), shear = 4 * unit(rng) - 2;
    const double angle = (2 * unit(rng) - 1) * 170 * M_PI / 180;
    const double scale = std::exp(std::log(0.05) + unit(rng) * std::log(8 / 0.05));
    Matrix2d s, h;
    s << stretch, 0, 0, 1 / stretch;
    h << 1, shear, 0, 1;
    const Matrix2d L = turn(angle, scale) * h * s;
    const Turn t = turnOf(L);
    if (t.sense != 0 && t.cosine < std::cos(170 * M_PI / 180)) continue;
    const LocalFit fit = affineNeighbourhood(L);
    for (double u : {0.5, 0.2, 0.9}) {
      const auto power = steadyPowerFactors(L, u);
      if (!power) continue;
      CHECK((predictionFactor(fit, u, 1) - power->translation).norm() < 1e-9);
      CHECK((predictionFactor(fit, u, -1) - power->translation).norm() < 1e-9);
      ++checked;
    }
  }
  CHECK(checked > 500);
}

TEST_CASE("a fit of two neighbours counts half, of three or more fully, of the whole group fully") {
  // Neighbours at equal distances (equal weights) moved by a stretch, which the similarity cannot
  // follow; the last dancer is outside the radius, so the neighbours are not the whole group.
  Matrix2d L;
  L << 1.5, 0, 0, 0.7;
  auto fitOf = [&](const Formation& a) {
    Formation c;
    for (const Point& p : a) c.push_back(L * p + Point(30, -20));
    return fitLocal(a, a, c, 0, 150);
  };
  const Matrix2d power = steadyPowerFactors(L, 0.5)->translation;
  const Point far(1000, 1000);
  const LocalFit two = fitOf({Point(0, 0), Point(40, 0), Point(0, 40), far});
  CHECK(two.effectiveNeighbours == doctest::Approx(2).epsilon(1e-12));
  CHECK((two.affine - L).norm() < 1e-12);  // two neighbours determine L exactly
  // Half the affine's power, half what the fit gives without it (the similarity's share of it).
  LocalFit withoutAffine = two;
  withoutAffine.affineExplains = 0;
  const Matrix2d half = predictionFactor(two, 0.5, 1);
  CHECK((half - (power + predictionFactor(withoutAffine, 0.5, 1)) / 2).norm() < 1e-12);
  CHECK((half - power).norm() > 0.01);
  // Four alike, or the two as the whole group (SAM): the affine's power itself.
  const LocalFit four = fitOf({Point(0, 0), Point(40, 0), Point(0, 40), Point(-40, 0), Point(0, -40), far});
  CHECK(four.effectiveNeighbours == doctest::Approx(4).epsilon(1e-12));
  CHECK((predictionFactor(four, 0.5, 1) - power).norm() < 1e-12);
  const LocalFit trio = fitOf({Point(0, 0), Point(40, 0), Point(0, 40)});
  CHECK((predictionFactor(trio, 0.5, 1) - power).norm() < 1e-12);
}

TEST_CASE("across a half turn the prediction changes continuously, the group's way round") {
  const Point pa(0, 0), pc(30, 40);
  auto at = [&](double degrees, int sense) {
    return predict(affineNeighbourhood(turn(degrees * M_PI / 180, 1.3)), pa, pc, 0.5, sense);
  };
  for (int sense : {1, -1}) {
    double largestStep = 0;
    for (double degrees = 150; degrees < 210; degrees += 0.01)
      largestStep = std::max(largestStep, (at(degrees + 0.01, sense) - at(degrees, sense)).norm());
    // A turn by 0.01 degree moves the prediction by well under 1% of the chord of 50.
    CHECK(largestStep < 0.1);
  }
  // Turns up to 170 degrees either way keep the principal power exactly.
  for (double degrees : {100.0, 169.9, -169.9}) {
    const auto power = halfwayTranslationFactor(turn(degrees * M_PI / 180, 1.3));
    CHECK((at(degrees, 1) - (pa + *power * (pc - pa))).norm() < 1e-9);
  }
  // At the half turn itself both senses lean their own way round: mirror images about the chord.
  const Point up = at(180, 1), down = at(180, -1), mid = (pa + pc) / 2;
  const Point normal(-0.8, 0.6);
  CHECK((up - mid).dot(normal) == doctest::Approx(-(down - mid).dot(normal)).epsilon(1e-9));
  CHECK(std::abs((up - mid).dot(normal)) > 1);
}

TEST_CASE("a lone neighbour entering the radius moves the prediction continuously") {
  const Point pa(0, 0), pc(40, 0);
  auto at = [&](double distance) {
    const Formation a{pa, Point(0, distance)}, c{pc, pc + Point(-30, 0)};
    return predict(fitLocal(a, a, c, 0, 150), pa, pc, 0.5, 1);
  };
  CHECK((at(149.999) - at(150.001)).norm() < 1e-6);
  CHECK((at(150.001) - Point(20, 0)).norm() == 0);
  double largestStep = 0;
  for (double d = 120; d < 150; d += 0.01) largestStep = std::max(largestStep, (at(d + 0.01) - at(d)).norm());
  CHECK(largestStep < 0.5);
}

TEST_CASE("the group turns the way of the least-squares rotation about the centroids") {
  const Formation a{Point(0, 0), Point(100, 0), Point(50, 80)};
  Formation left, right;
  for (const Point& p : a) {
    left.push_back(turn(0.4, 1) * p + Point(300, 0));
    right.push_back(turn(-0.4, 2) * p);
  }
  CHECK(groupSense(a, left) == 1);
  CHECK(groupSense(a, right) == -1);
  // A line reversed about its middle turns by exactly pi: towards +y by convention.
  const Formation line{Point(0, 0), Point(10, 0), Point(20, 0)}, reversed{Point(20, 0), Point(10, 0), Point(0, 0)};
  CHECK(groupSense(line, reversed) == 1);
}
