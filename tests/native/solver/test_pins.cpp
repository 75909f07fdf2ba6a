// SPDX-License-Identifier: MIT
// A pinned dancer's path through its pins: the shape-preserving cubic of pins.h.
#include "core/paper/motions.h"
#include "core/solver/pins.h"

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
    // x runs on, symmetric about the pin.
    CHECK(frames[k][0].x() < frames[k + 1][0].x());
    CHECK(frames[k][0].x() + frames[20 - k][0].x() == doctest::Approx(200).epsilon(1e-12));
  }
}

namespace {

// The distance from p to the segment from a to b.
double toSegment(const Point& p, const Point& a, const Point& b) {
  const Point d = b - a;
  const double along = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
  return (p - (a + along * d)).norm();
}

// A dancer's path from a random start to a random end through up to three random pins, over 31
// frames: its frames after bendThroughPins, and its knots (start, pins and end) in time order.
struct PinnedPath {
  std::vector<Formation> frames;
  std::vector<PinnedSample> knots;
};

PinnedPath randomPinnedPath(std::mt19937_64& rng, int pinCount) {
  std::uniform_real_distribution<double> place(0, 400), time(0.02, 0.98);
  const Times times = uniformTimes(30);
  PinnedPath path{linearMotion({Point(place(rng), place(rng))}, {Point(place(rng), place(rng))}, times), {}};
  std::vector<PinnedSample> pins;
  for (int p = 0; p < pinCount; ++p) {
    const int frame = 1 + static_cast<int>(time(rng) * 30);
    if (std::none_of(pins.begin(), pins.end(), [&](const PinnedSample& s) { return s.frame == frame; }))
      pins.push_back({frame, Point(place(rng), place(rng))});
  }
  path.knots = pins;
  path.knots.push_back({0, path.frames[0][0]});
  path.knots.push_back({31, path.frames[31][0]});
  std::sort(path.knots.begin(), path.knots.end(), [](const PinnedSample& a, const PinnedSample& b) { return a.frame < b.frame; });
  bendThroughPins(path.frames, times, {0, 31}, 0, pins);
  return path;
}

}  // namespace

TEST_CASE("random pins anywhere, near the ends too: the path keeps near the chords between its knots") {
  // A natural spline through such knots swung paths by hundreds of units past a pin; a cubic per
  // coordinate kept within their box but turned with the floor's axes, not the dance.
  std::mt19937_64 rng(5);
  double farthest = 0, outside = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const PinnedPath path = randomPinnedPath(rng, 1 + trial % 3);
    Point low = path.knots[0].at, high = low;
    for (const PinnedSample& knot : path.knots) {
      low = low.cwiseMin(knot.at);
      high = high.cwiseMax(knot.at);
      CHECK(path.frames[knot.frame][0] == knot.at);
    }
    for (size_t j = 0; j + 1 < path.knots.size(); ++j) {
      const Point &a = path.knots[j].at, &b = path.knots[j + 1].at;
      for (int k = path.knots[j].frame; k <= path.knots[j + 1].frame; ++k) {
        const Point& p = path.frames[k][0];
        farthest = std::max(farthest, toSegment(p, a, b) / std::max((b - a).norm(), 1e-300));
        outside = std::max(outside, (p - p.cwiseMax(low).cwiseMin(high)).norm() / (high - low).norm());
      }
    }
  }
  MESSAGE("farthest from a chord " << farthest << " of its length, outside the knots' box " << outside << " of its diagonal");
  CHECK(farthest < 0.34);
  CHECK(outside < 0.2);
}

TEST_CASE("knots on a line: the path is the monotone cubic, between each two knots' coordinates") {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> along(-200, 200), time(0.02, 0.98), unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Point origin(400 * unit(rng), 400 * unit(rng)), direction = Point(unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    const Times times = uniformTimes(30);
    auto frames = linearMotion({origin + along(rng) * direction}, {origin + along(rng) * direction}, times);
    std::vector<PinnedSample> pins;
    for (int p = 0; p < 3; ++p) {
      const int frame = 1 + static_cast<int>(time(rng) * 30);
      if (std::none_of(pins.begin(), pins.end(), [&](const PinnedSample& s) { return s.frame == frame; }))
        pins.push_back({frame, origin + along(rng) * direction});
    }
    std::vector<PinnedSample> knots = pins;
    knots.push_back({0, frames[0][0]});
    knots.push_back({31, frames[31][0]});
    bendThroughPins(frames, times, {0, 31}, 0, pins);
    std::sort(knots.begin(), knots.end(), [](const PinnedSample& a, const PinnedSample& b) { return a.frame < b.frame; });
    for (size_t j = 0; j + 1 < knots.size(); ++j) {
      const double from = (knots[j].at - origin).dot(direction), to = (knots[j + 1].at - origin).dot(direction);
      for (int k = knots[j].frame; k <= knots[j + 1].frame; ++k) {
        const double at = (frames[k][0] - origin).dot(direction);
        CHECK(at >= std::min(from, to) - 1e-9);
        CHECK(at <= std::max(from, to) + 1e-9);
        CHECK(std::abs((frames[k][0] - origin).dot(Point(-direction.y(), direction.x()))) < 1e-9);
      }
    }
  }
}

TEST_CASE("the path turns, scales and moves with its pins") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const PinnedPath path = randomPinnedPath(rng, 1 + trial % 3);
    for (const double degrees : {10.0, 37.0, -130.0}) {
      const double angle = degrees * M_PI / 180, scale = 2.7;
      const Point shift(-130, 75);
      auto transform = [&](const Point& p) {
        return Point(scale * Point(std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y()) +
                     shift);
      };
      const Times times = uniformTimes(30);
      auto frames = linearMotion({transform(path.knots.front().at)}, {transform(path.knots.back().at)}, times);
      std::vector<PinnedSample> pins;
      for (size_t j = 1; j + 1 < path.knots.size(); ++j) pins.push_back({path.knots[j].frame, transform(path.knots[j].at)});
      bendThroughPins(frames, times, {0, 31}, 0, pins);
      for (size_t k = 0; k < frames.size(); ++k) CHECK((frames[k][0] - transform(path.frames[k][0])).norm() < 1e-10 * 400 * scale);
    }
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
