// SPDX-License-Identifier: MIT
// SAMBA Studio's LISAMA prediction, continuous in the fit (continuous_prediction.h): equal to the
// paper's steady power where a performer can dance it, an even pace, blends and the group's way
// round elsewhere.
#include "core/solver/continuous_prediction.h"

#include "core/numerics/affine.h"
#include "formations.h"

#include <Eigen/LU>
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace samba;
using samba::testing::danceable;
using Eigen::Matrix2d;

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
  // The fit that held the random crowd of 2000 (docs/history.md): two eigenvalues near -0.41,
  // complex or real by the sign of D = ((L00 - L11) / 2)^2 + L01 L10, which crosses 0 at
  // L10 = -0.006925. Its factor changes by at most a few times the change of L across the switch,
  // loose (74% of its neighbours' motion explained) or exact: it turns by nearly a half turn, where
  // the similarity's power takes over from the fit's.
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
  CHECK(steepest(0.9) < 5);
  CHECK(steepest(1) < 5);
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

namespace {

// A fit that explains its neighbours' motion exactly, with linear part L.
LocalFit exactFit(const Matrix2d& L) {
  LocalFit fit;
  fit.hasNeighbours = true;
  fit.weight = 1;
  fit.affine = L;
  fit.similarity = turn(0.3, 0.7);
  return fit;
}

}  // namespace

TEST_CASE("a fit that collapses a direction moves its dancer at an even pace, one clear of it keeps its steady power") {
  // L = V diag(0.8, lambda2) V^-1: from lambda2 = 0.05 up the steady power itself; from a quarter of
  // it down (and folded over, lambda2 < 0) linear motion, G = u I; continuous between.
  Matrix2d V;
  V << 1, 0.3, -0.2, 1;
  auto withSecond = [&](double lambda2) { return Matrix2d(V * Eigen::Vector2d(0.8, lambda2).asDiagonal() * V.inverse()); };
  for (const double u : {1.0 / 31, 0.5, 30.0 / 31}) {
    for (const double lambda2 : {0.0501, 0.051, 0.3, 2.0}) {
      const Matrix2d L = withSecond(lambda2);
      REQUIRE(danceable(L));
      CHECK((predictionFactor(exactFit(L), u, 1) - steadyPowerFactors(L, u)->translation).norm() < 1e-12);
    }
    for (const double lambda2 : {0.0125, 0.012, 1e-9, 0.0, -1e-9, -0.3, -2.0})
      CHECK(predictionFactor(exactFit(withSecond(lambda2)), u, 1) == u * Matrix2d::Identity());
  }
  // Continuous between: no step of 1e-5 in lambda2 moves G by more than 1e-3 (the band's own
  // slope, 1.5 / log 4 per unit of log lambda, times the power's distance from the even pace).
  double largest = 0;
  Matrix2d previous = predictionFactor(exactFit(withSecond(0.06)), 1.0 / 31, 1);
  for (int k = 1; k <= 5000; ++k) {
    const Matrix2d next = predictionFactor(exactFit(withSecond(0.06 - 1e-5 * k)), 1.0 / 31, 1);
    largest = std::max(largest, (next - previous).norm());
    previous = next;
  }
  CHECK(largest < 1e-3);
}

TEST_CASE("a fit that grows a direction as fast moves its dancer at an even pace too: the collapse run backwards") {
  Matrix2d V;
  V << 1, -0.25, 0.1, 1;
  auto withSecond = [&](double lambda2) { return Matrix2d(V * Eigen::Vector2d(1.1, lambda2).asDiagonal() * V.inverse()); };
  for (const double u : {1.0 / 31, 0.5}) {
    for (const double lambda2 : {8.0, 19.9}) {
      REQUIRE(danceable(withSecond(lambda2)));
      CHECK((predictionFactor(exactFit(withSecond(lambda2)), u, 1) - steadyPowerFactors(withSecond(lambda2), u)->translation).norm() < 1e-12);
    }
    for (const double lambda2 : {80.0, 1e6})
      CHECK(predictionFactor(exactFit(withSecond(lambda2)), u, 1) == u * Matrix2d::Identity());
  }
}

TEST_CASE("a thin fit, one that shears as it collapses, moves its dancer at an even pace") {
  // A block going to a line row by row: its eigenvalues are fine (1 and lambda2), its shear makes it
  // thin (smaller singular value over larger).
  auto sheared = [](double shear) {
    Matrix2d L;
    L << 1, shear, 0, 0.5;
    return L;
  };
  for (const double shear : {0.0, 1.0, 2.0}) {
    const Matrix2d L = sheared(shear);
    REQUIRE(danceable(L));
    CHECK((predictionFactor(exactFit(L), 0.5, 1) - steadyPowerFactors(L, 0.5)->translation).norm() < 1e-12);
  }
  for (const double shear : {100.0, 1e4}) {
    const Matrix2d L = sheared(shear);
    const Eigen::JacobiSVD<Matrix2d> svd(L);
    REQUIRE(svd.singularValues()[1] < 0.0075 * svd.singularValues()[0]);
    CHECK(predictionFactor(exactFit(L), 0.5, 1) == 0.5 * Matrix2d::Identity());
  }
}

TEST_CASE("between nearby frames the pace band is the whole transition's, at the power of the span") {
  // A steady motion with eigenvalue lambda over its transition has lambda^span over a span of it:
  // it keeps its power at every span alike, while a faster local collapse is even-paced.
  for (const double span : {2.0 / 31, 0.25, 0.5}) {
    const PaceBand band = paceBand(span);
    CHECK(band.high == doctest::Approx(std::pow(0.05, span)).epsilon(1e-14));
    CHECK(band.low <= std::pow(0.0125, span) * (1 + 1e-14));
    CHECK(band.low <= band.high / std::exp(1.0) * (1 + 1e-14));
    for (const double lambda : {0.06, 0.5, 0.9}) {
      const Matrix2d L = Eigen::Vector2d(1, std::pow(lambda, span)).asDiagonal();
      CHECK((predictionFactor(exactFit(L), 0.5, 1, band) - steadyPowerFactors(L, 0.5)->translation).norm() < 1e-12);
    }
    const Matrix2d collapsing = Eigen::Vector2d(1, 0.9 * band.low).asDiagonal();
    CHECK(predictionFactor(exactFit(collapsing), 0.5, 1, band) == 0.5 * Matrix2d::Identity());
  }
  CHECK(paceBand(1).low == 0.0125);
  CHECK(paceBand(1).high == 0.05);
}

TEST_CASE("the even pace turns with the input: a turned fit's factor is the factor turned") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 400; ++trial) {
    Matrix2d L;
    L << 2 * unit(rng) - 0.5, 3 * unit(rng) - 1.5, 0.2 * unit(rng) - 0.1, 0.3 * unit(rng);
    const Matrix2d R = turn(2 * M_PI * unit(rng), 1);
    const Matrix2d G = predictionFactor(exactFit(L), 0.5, 0);
    LocalFit turned = exactFit(R * L * R.transpose());
    turned.similarity = R * turned.similarity * R.transpose();
    CHECK((predictionFactor(turned, 0.5, 0) - R * G * R.transpose()).norm() < 1e-9);
  }
}

TEST_CASE("neighbours moved by an exact affinity are predicted by its steady power where a performer can dance it") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0, paced = 0;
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
      if (!danceable(L)) {
        ++paced;
        continue;
      }
      CHECK((predictionFactor(fit, u, 1) - power->translation).norm() < 1e-9);
      CHECK((predictionFactor(fit, u, -1) - power->translation).norm() < 1e-9);
      ++checked;
    }
  }
  MESSAGE(checked << " exact, " << paced << " outside the band");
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

TEST_CASE("a similarity keeps its exact power the group's way up to past the half turn, and changes continuously") {
  const Point pa(0, 0), pc(30, 40);
  auto at = [&](double degrees, int sense) {
    return predict(affineNeighbourhood(turn(degrees * M_PI / 180, 1.3)), pa, pc, 0.5, sense);
  };
  auto power = [&](double degrees, Branch branch) {
    return Point(pa + *halfwayTranslationFactor(turn(degrees * M_PI / 180, 1.3), branch) * (pc - pa));
  };
  for (int sense : {1, -1}) {
    // The group's way: exact up to the half turn and 5 degrees past it; the other way (the shorter)
    // from 10 degrees past it.
    for (double degrees : {100.0, 169.9, 175.0, 179.9, 180.0}) {
      if (degrees != 180) CHECK((at(sense * degrees, sense) - power(sense * degrees, Branch::Principal)).norm() < 1e-9);
      CHECK((at(-sense * degrees, sense) -
             power(-sense * degrees, degrees >= 175 ? Branch::OtherWay : Branch::Principal)).norm() < 1e-9);
    }
    CHECK((at(-sense * 170.0, sense) - power(-sense * 170.0, Branch::Principal)).norm() < 1e-9);
    double largestStep = 0;
    for (double degrees = 150; degrees < 210; degrees += 0.01)
      largestStep = std::max(largestStep, (at(degrees + 0.01, sense) - at(degrees, sense)).norm());
    // A turn by 0.01 degree moves the prediction by well under 1% of the chord of 50.
    CHECK(largestStep < 0.3);
  }
  // At the half turn itself the senses go their own ways round: mirror images about the chord.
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
