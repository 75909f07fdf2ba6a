// SPDX-License-Identifier: MIT
// test_frames.cpp: a dancer kept straight (Dancer::straight): on straight lines at constant speed
// between its held places and pins, to the bit, in every motion and solver, with the others still
// steadied around it.
#include "core/paper/motions.h"
#include "core/solver/frames.h"
#include "core/solver/samba.h"
#include "formations.h"

#include <doctest/doctest.h>

#include <cstring>
#include <vector>

using namespace samba;
using samba::testing::largestDistance;

namespace {

bool sameBits(const Point& a, const Point& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0; }

// Dancer i's place at time t on straight lines at constant speed through the knots (time, place),
// written out from the knots alone.
Point onStraightLines(const std::vector<std::pair<double, Point>>& knots, double t) {
  for (size_t s = 0; s + 1 < knots.size(); ++s) {
    const auto& [t0, a] = knots[s];
    const auto& [t1, b] = knots[s + 1];
    if (t >= t0 && t <= t1) {
      const double u = (t - t0) / (t1 - t0);
      return (1 - u) * a + u * b;
    }
  }
  return knots.back().second;
}

}  // namespace

TEST_CASE("a straight dancer without pins moves as the linear motion does, to the bit") {
  for (std::uint64_t seed : {3u, 11u, 29u}) {
    Choreography c = randomPair(9, seed);
    c.dancers.assign(9, Dancer{});
    c.dancers[4].straight = true;
    const std::vector<Formation> linear = linearMotion(c.start, c.end, uniformTimes(c.settings.frames));
    for (Solver solver : {Solver::Steady, Solver::Paper}) {
      for (Motion motion : {Motion::Samba, Motion::Lisama}) {
        c.settings.solver = solver;
        c.settings.motion = motion;
        const Result result = steady(c);
        for (size_t k = 0; k < result.frames.size(); ++k) CHECK(sameBits(result.frames[k][4], linear[k][4]));
        // The others are not straight: the steadied paths of a random dance bend.
        CHECK(largestDistance(result.frames, linear, 4) > 1);
      }
    }
  }
}

TEST_CASE("a straight dancer with pins and a key formation: straight between each two knots") {
  Choreography c = randomPair(7, 5);
  c.dancers.assign(7, Dancer{});
  c.dancers[2].straight = true;
  KeyFormation key;
  key.t = 0.6;
  for (size_t i = 0; i < c.start.size(); ++i) key.at.push_back((c.start[i] + c.end[i]) / 2 + Point(40, -30));
  c.formations.push_back(key);
  c.pins.push_back({2, 0.25, Point(10, 400)});
  c.pins.push_back({2, 0.8, Point(-60, 120)});
  const std::vector<std::pair<double, Point>> knots = {
      {0, c.start[2]}, {0.25, c.pins[0].at}, {0.6, key.at[2]}, {0.8, c.pins[1].at}, {1, c.end[2]}};
  const Result result = steady(c);
  REQUIRE(result.times.size() == result.frames.size());
  for (size_t k = 0; k < result.frames.size(); ++k) {
    const Point expected = onStraightLines(knots, result.times[k]);
    CHECK((result.frames[k][2] - expected).norm() <= 1e-12 * (1 + expected.norm()));
  }
  // Met exactly at each knot's frame.
  for (const auto& [t, at] : knots) {
    const auto frame = std::find(result.times.begin(), result.times.end(), t) - result.times.begin();
    REQUIRE(frame < static_cast<long>(result.times.size()));
    CHECK(sameBits(result.frames[frame][2], at));
  }
}

TEST_CASE("every dancer straight is the linear motion of the whole piece") {
  Choreography c = randomPair(6, 8);
  c.dancers.assign(6, Dancer{"", "", true});
  const Result straight = steady(c);
  c.dancers.assign(6, Dancer{});
  c.settings.motion = Motion::Linear;
  const Result linear = steady(c);
  REQUIRE(straight.frames.size() == linear.frames.size());
  for (size_t k = 0; k < linear.frames.size(); ++k)
    for (size_t i = 0; i < 6; ++i) CHECK(sameBits(straight.frames[k][i], linear.frames[k][i]));
}

TEST_CASE("the frames hold every sample of a straight dancer and no more") {
  Choreography c = randomPair(5, 2);
  c.dancers.assign(5, Dancer{});
  c.dancers[1].straight = true;
  const Frames frames = initialFrames(c, Motion::Samba);
  for (int k = 0; k <= frames.last(); ++k) {
    CHECK(frames.isHeld(k, 1));
    const bool ends = k == 0 || k == frames.last();
    CHECK(frames.isHeld(k, 0) == ends);
  }
}
