// A pinned dancer's path through its pins: the shape-preserving (monotone cubic) interpolant.
#include "motions.h"
#include "pins.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

using namespace samba;

TEST_CASE("one pin in the middle of a line: the path rises to it and falls back, never beyond it") {
  const Times times = uniformTimes(19);
  auto frames = linearMotion({Point(0, 0)}, {Point(200, 0)}, times);
  bendThroughPins(frames, times, {0, 20}, 0, {{10, Point(100, 40)}});
  CHECK(frames[10][0] == Point(100, 40));
  CHECK(frames[0][0] == Point(0, 0));
  CHECK(frames[20][0] == Point(200, 0));
  for (int k = 1; k < 20; ++k) {
    CHECK(frames[k][0].y() >= 0);
    CHECK(frames[k][0].y() <= 40);
    CHECK((k < 10) == (frames[k][0].y() < frames[k + 1][0].y()));
    CHECK(frames[k][0].y() == doctest::Approx(frames[20 - k][0].y()).epsilon(1e-12));
    // x runs evenly: the three knots are evenly spaced on a line.
    CHECK(frames[k][0].x() == doctest::Approx(10.0 * k).epsilon(1e-12));
  }
}

TEST_CASE("random pins anywhere, near the ends too: each coordinate stays between its knots") {
  // A natural spline through such knots swung paths by hundreds of units past a pin.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> place(0, 400), time(0.02, 0.98);
  for (int trial = 0; trial < 200; ++trial) {
    const Times times = uniformTimes(30);
    auto frames = linearMotion({Point(place(rng), place(rng))}, {Point(place(rng), place(rng))}, times);
    std::vector<PinnedSample> pins;
    for (int p = 0; p < 3; ++p) {
      const int frame = 1 + static_cast<int>(time(rng) * 30);
      if (std::none_of(pins.begin(), pins.end(), [&](const PinnedSample& s) { return s.frame == frame; }))
        pins.push_back({frame, Point(place(rng), place(rng))});
    }
    std::vector<PinnedSample> knots = pins;
    knots.push_back({0, frames[0][0]});
    knots.push_back({31, frames[31][0]});
    bendThroughPins(frames, times, {0, 31}, 0, pins);
    std::sort(knots.begin(), knots.end(), [](const PinnedSample& a, const PinnedSample& b) { return a.frame < b.frame; });
    for (size_t j = 0; j + 1 < knots.size(); ++j)
      for (int k = knots[j].frame; k <= knots[j + 1].frame; ++k)
        for (int c = 0; c < 2; ++c) {
          CHECK(frames[k][0][c] >= std::min(knots[j].at[c], knots[j + 1].at[c]) - 1e-9);
          CHECK(frames[k][0][c] <= std::max(knots[j].at[c], knots[j + 1].at[c]) + 1e-9);
        }
    for (const PinnedSample& pin : pins) CHECK(frames[pin.frame][0] == pin.at);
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
  CHECK(frames[0][0] == before[0][0]);
  CHECK(frames[12][0] == before[12][0]);
  for (size_t k = 0; k < frames.size(); ++k) CHECK(frames[k][1] == before[k][1]);
}
