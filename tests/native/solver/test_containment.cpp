// SPDX-License-Identifier: MIT
// containment.h: samples near the held places' box untouched, every other one brought within a
// quarter of its diagonal, along the line to its nearest point of the box, continuously; and the
// solver's result on a pair whose exact SPIRAL swings off the stage.
#include "core/paper/motions.h"
#include "core/solver/containment.h"
#include "core/solver/samba.h"
#include "formations.h"

#include <doctest/doctest.h>

#include <random>

using namespace samba;
using namespace samba::testing;

namespace {

const HeldBox kBox{Point(100, 50), Point(400, 450)};  // diagonal 500

double distanceToBox(const HeldBox& box, const Point& p) {
  return (box.low - p).cwiseMax(p - box.high).cwiseMax(Point::Zero()).norm();
}

Point contained(const HeldBox& box, const Point& p) {
  std::vector<Formation> frames{{p}};
  contain(box, frames);
  return frames[0][0];
}

}  // namespace

TEST_CASE("containment: farthestOutside measures in the box's diagonal") {
  const HeldBox box{Point(0, 0), Point(3, 4)};
  CHECK(farthestOutside(box, {{Point(1, 1), Point(3, 4)}}) == 0);
  CHECK(farthestOutside(box, {{Point(6, 4)}, {Point(1, 2)}}) == doctest::Approx(3.0 / 5));
  CHECK(farthestOutside(box, {{Point(-3, -4)}}) == doctest::Approx(1.0));
}

TEST_CASE("containment: samples within a fifth of the diagonal of the box are left bit for bit") {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Formation> frames(1);
  for (int k = 0; k < 2000; ++k) {
    const Point p(-100 + 600 * unit(rng), -100 + 650 * unit(rng));
    if (distanceToBox(kBox, p) <= 0.2 * 500) frames[0].push_back(p);
  }
  REQUIRE(frames[0].size() > 1000);
  const std::vector<Formation> before = frames;
  CHECK(contain(kBox, frames) == 0);
  CHECK(frames == before);
}

TEST_CASE("containment: every sample ends within a quarter of the diagonal, towards its nearest point of the box") {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 2000; ++k) {
    const double angle = 2 * M_PI * unit(rng), far = std::pow(10.0, 7 * unit(rng));
    const Point p = Point(250, 250) + far * Point(std::cos(angle), std::sin(angle));
    const Point q = contained(kBox, p);
    CHECK(std::isfinite(q.x()));
    CHECK(distanceToBox(kBox, q) < 0.25 * 500);
    // On the segment from the nearest point of the box to p.
    const Point nearest = p.cwiseMax(kBox.low).cwiseMin(kBox.high);
    const Point along = p - nearest, moved = q - nearest;
    CHECK(std::abs(along.x() * moved.y() - along.y() * moved.x()) <= 1e-9 * along.norm() * moved.norm() + 1e-9);
    CHECK(moved.norm() <= along.norm() * (1 + 1e-12));
  }
}

TEST_CASE("containment: continuous, monotone and never stretching along a ray") {
  // Out of the right side of the box: the distance in against the distance out.
  double previousIn = 0, previousOut = 0;
  double steepest = 0;
  for (int k = 1; k <= 4000; ++k) {
    const double in = 0.5 * k;  // up to 4 diagonals
    const Point q = contained(kBox, Point(400 + in, 200));
    const double out = q.x() - 400;
    CHECK(q.y() == 200);
    CHECK(out > previousOut);
    steepest = std::max(steepest, (out - previousOut) / (in - previousIn));
    previousIn = in;
    previousOut = out;
  }
  CHECK(steepest <= 1 + 1e-9);
  CHECK(previousOut < 125);
  CHECK(previousOut > 120);
}

TEST_CASE("containment: places on one spot hold every sample there") {
  const HeldBox spot{Point(7, -3), Point(7, -3)};
  std::vector<Formation> frames{{Point(7, -3), Point(10, 1), Point(-1e6, 2e6)}};
  CHECK(contain(spot, frames) == 2);
  for (const Point& p : frames[0]) CHECK(p == Point(7, -3));
}

TEST_CASE("containment: a scaled and moved choreography is contained the same way") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0, 1);
  const double scale = 37.5;
  const Point shift(-1e4, 3e3);
  const HeldBox moved{scale * kBox.low + shift, scale * kBox.high + shift};
  for (int k = 0; k < 500; ++k) {
    const Point p(-2000 + 4500 * unit(rng), -2000 + 4500 * unit(rng));
    const Point expected = scale * contained(kBox, p) + shift;
    CHECK((contained(moved, scale * p + shift) - expected).norm() <= 1e-9 * scale * 500);
  }
}

TEST_CASE("containment: a pair whose SPIRAL swings off the stage stays on it, the same spiral elsewhere") {
  // A pair that turns by 160 degrees while it grows 3 times (start (-40, 0) apart, end 120 apart):
  // its exact spiral passes more than a quarter of the diagonal outside the box of its places.
  const Point v1 = 120 * Point(std::cos(-20 * M_PI / 180), std::sin(-20 * M_PI / 180));
  Choreography pair = choreography({Point(100, 100), Point(60, 100)}, {Point(150, 200), Point(150, 200) + v1});
  pair.settings.radius = 1000;  // each within the other's kernel all the way
  const auto spiral = spiralMotion(pair.start, pair.end, uniformTimes(pair.settings.frames), pair.settings.radius);
  REQUIRE(outsideHeldBox(pair, spiral) > 0.25);
  const Result r = steady(pair);
  CHECK(outsideHeldBox(pair, r.frames) < 0.25);
  const HeldBox box = heldBox(pair);
  int same = 0;
  for (size_t k = 0; k < spiral.size(); ++k)
    for (size_t i = 0; i < 2; ++i)
      if (distanceToBox(box, spiral[k][i]) <= 0.2 * box.diagonal()) {
        CHECK((r.frames[k][i] - spiral[k][i]).norm() < 1e-9 * box.diagonal());
        ++same;
      }
  CHECK(same > 40);
}
