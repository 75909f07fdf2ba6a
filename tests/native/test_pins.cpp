// Bending a path through its pins: the natural cubic spline correction.
#include "motions.h"
#include "pins.h"

#include <doctest/doctest.h>

using namespace samba;

TEST_CASE("one pin in the middle bends a line by the natural spline r (3t - 4t^3)") {
  const Times times = uniformTimes(19);
  auto frames = linearMotion({Point(0, 0)}, {Point(200, 0)}, times);
  const auto straight = frames;
  bendThroughPins(frames, times, {0, 20}, 0, {{10, Point(100, 40)}});
  CHECK(frames[10][0] == Point(100, 40));
  CHECK(frames[0][0] == Point(0, 0));
  CHECK(frames[20][0] == Point(200, 0));
  for (int k = 1; k < 20; ++k) {
    const double t = times[k] <= 0.5 ? times[k] : 1 - times[k];
    const Point expected = straight[k][0] + Point(0, 40) * (3 * t - 4 * t * t * t);
    CHECK((frames[k][0] - expected).norm() < 1e-12);
  }
}

TEST_CASE("held frames stay, pins are met exactly, other dancers are untouched") {
  const Times times = uniformTimes(11);
  auto frames = linearMotion({Point(0, 0), Point(50, 50)}, {Point(120, 0), Point(90, 10)}, times);
  const auto before = frames;
  bendThroughPins(frames, times, {0, 4, 12}, 0, {{2, Point(30, 30)}, {9, Point(70, -20)}});
  CHECK(frames[2][0] == Point(30, 30));
  CHECK(frames[9][0] == Point(70, -20));
  CHECK(frames[4][0] == before[4][0]);
  for (size_t k = 0; k < frames.size(); ++k) CHECK(frames[k][1] == before[k][1]);
}
