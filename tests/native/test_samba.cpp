// SAMBA (paper, section 5): its closed-form cases, invariance, stability and determinism.
#include "formations.h"
#include "motions.h"
#include "samba.h"

#include <doctest/doctest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cstring>

using namespace samba;
using namespace samba::testing;

namespace {

Result solve(Choreography c, Motion motion = Motion::Samba) {
  c.settings.motion = motion;
  return steady(c);
}

}  // namespace

TEST_CASE("two dancers: SAMBA gives SPIRAL") {
  const Choreography pair = choreography({Point(100, 200), Point(220, 150)},
                                         {Point(300, 260), Point(280, 380)});
  const Result samba = solve(pair);
  const auto spiral = spiralMotion(pair.start, pair.end, uniformTimes(pair.settings.frames), 150);
  CHECK(largestDistance(samba.frames, spiral) < 1e-9 * 280);
  CHECK(samba.error < 1e-18);
  SUBCASE("a circular arc when the distance is unchanged") {
    const Choreography same = choreography({Point(100, 100), Point(200, 100)},
                                           {Point(300, 300), Point(300, 400)});
    const Result arc = solve(same);
    for (const Formation& frame : arc.frames) CHECK((frame[1] - frame[0]).norm() == doctest::Approx(100));
    CHECK(largestDistance(arc.frames, spiralMotion(same.start, same.end, uniformTimes(30), 150)) < 1e-9 * 300);
  }
  SUBCASE("a dancer whose start equals its end stays put") {
    const Choreography still = choreography({Point(200, 200), Point(300, 220)},
                                            {Point(200, 200), Point(150, 280)});
    for (const Formation& frame : solve(still).frames) CHECK((frame[0] - still.start[0]).norm() < 1e-9);
  }
}

TEST_CASE("three dancers within the radius: SAMBA gives SAM") {
  const Choreography trio = choreography({Point(100, 100), Point(200, 110), Point(130, 190)},
                                         {Point(300, 140), Point(380, 220), Point(260, 250)});
  const Result samba = solve(trio);
  CHECK(largestDistance(samba.frames, samMotion(trio.start, trio.end, uniformTimes(30), 150)) < 1e-9 * 300);
}

TEST_CASE("a group moved by one affinity follows that affinity's steady power") {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a.topLeftCorner<2, 2>() << 0.9, -0.5, 0.6, 1.2;
  a.topRightCorner<2, 1>() << 250, -40;
  Choreography group = gridToTurnedGrid();
  for (size_t i = 0; i < group.start.size(); ++i)
    group.end[i] = a.topLeftCorner<2, 2>() * group.start[i] + a.topRightCorner<2, 1>();
  const Result samba = solve(group);
  Eigen::MatrixPower<Eigen::Matrix3d> power(a);
  const int f = group.settings.frames;
  for (int k = 1; k <= f; ++k) {
    const Eigen::Matrix3d at = power(static_cast<double>(k) / (f + 1));
    for (size_t i = 0; i < group.start.size(); ++i) {
      const Point expected = at.topLeftCorner<2, 2>() * group.start[i] + at.topRightCorner<2, 1>();
      CHECK((samba.frames[k][i] - expected).norm() < 1e-9 * 400);
    }
  }
}

TEST_CASE("a rotated, translated and scaled input gives the same transform of the output") {
  const double angle = 0.7, scale = 2.5;
  const Point shift(-130, 75);
  auto transform = [&](const Point& p) { return Point(scale * rotated(p, angle) + shift); };
  // Not the line to a circle of 12: there one dancer's fit is a half turn to rounding, where the
  // paper's steady power is discontinuous (a turn by +pi or -pi), so rounding picks the side.
  for (const Choreography& original : {randomPair(14, 5), twoClusters(), gridToTurnedGrid()}) {
    Choreography moved = original;
    for (Point& p : moved.start) p = transform(p);
    for (Point& p : moved.end) p = transform(p);
    moved.settings.radius = original.settings.radius * scale;
    const Result a = steady(original), b = steady(moved);
    REQUIRE(a.passes == b.passes);
    double size = 0;
    for (const Formation& frame : b.frames)
      for (const Point& p : frame) size = std::max(size, p.norm());
    for (size_t k = 0; k < a.frames.size(); ++k)
      for (size_t i = 0; i < a.frames[k].size(); ++i)
        CHECK((transform(a.frames[k][i]) - b.frames[k][i]).norm() < 1e-9 * size);
  }
}

TEST_CASE("stability on the paper's fragile cases") {
  for (const Choreography& c : {lineToCircle(12), twoClusters(), gridToTurnedGrid()}) {
    const Result r = steady(c);
    CAPTURE(c.start.size());
    CHECK(r.error <= r.history.front());
    CHECK(largestTurnDegrees(r.frames) <= 60);
    CHECK(allFinite(r.frames));
  }
}

TEST_CASE("stability on random formations of 10 to 50 dancers") {
  int lower = 0;
  const int cases = 20;
  for (int seed = 1; seed <= cases; ++seed) {
    const Result r = steady(randomPair(10 + (seed * 7) % 41, seed));
    CAPTURE(seed);
    CHECK(largestTurnDegrees(r.frames) <= 90);
    CHECK(allFinite(r.frames));
    if (r.error < r.history.front()) ++lower;
  }
  CHECK(lower >= cases * 9 / 10);
}

TEST_CASE("passes, history and the schedule") {
  Choreography c = randomPair(12, 9);
  c.settings.maxPasses = 7;
  const Result capped = steady(c);
  CHECK(capped.passes == 7);
  CHECK(capped.history.size() == 7);
  // The result is the best choreography the passes reached.
  CHECK(capped.error == *std::min_element(capped.history.begin(), capped.history.end()));
  c.settings.motion = Motion::Lisama;
  const Result lisama = steady(c);
  CHECK(lisama.passes == 1);
  CHECK(largestDistance(lisama.frames, firstPassMotion(c.start, c.end, uniformTimes(30), 150)) == 0);
  c.settings.motion = Motion::Samba;
  c.settings.schedule = Schedule::Fixed;
  c.settings.spread = 1;
  c.settings.maxPasses = 50;
  const Result fixed = steady(c);
  CHECK(fixed.history.back() < fixed.history.front());
  c.settings.maxPasses = 0;
  const Result none = steady(c);
  CHECK(none.passes == 0);
  CHECK(largestDistance(none.frames, linearMotion(c.start, c.end, uniformTimes(30))) == 0);
}

TEST_CASE("SAMBA stops at the paper's error threshold, tolerance * size^2") {
  for (const Choreography& c : {lineToCircle(30), randomPair(30, 2), twoClusters()}) {
    // size: the diameter of the circle about the centroid of start and end that holds them all.
    Point centroid = Point::Zero();
    for (const Formation* f : {&c.start, &c.end})
      for (const Point& p : *f) centroid += p / (2.0 * c.start.size());
    double size = 0;
    for (const Formation* f : {&c.start, &c.end})
      for (const Point& p : *f) size = std::max(size, 2 * (p - centroid).norm());
    const double threshold = c.settings.tolerance * size * size;
    const Result r = steady(c);
    CAPTURE(c.start.size());
    REQUIRE(r.passes < c.settings.maxPasses);
    CHECK(r.history.back() <= threshold * (1 + 1e-12));
    CHECK(r.error <= threshold * (1 + 1e-12));
    // It did not stop earlier: the passes with the final spread (from the fifth: 8, 4, 2, 1) were
    // all above it.
    for (int k = 4; k + 1 < r.passes; ++k) CHECK(r.history[k] > threshold * (1 - 1e-12));
    // A tenth of the tolerance takes more passes and ends steadier.
    Choreography tighter = c;
    tighter.settings.tolerance /= 10;
    const Result t = steady(tighter);
    CHECK(t.passes > r.passes);
    CHECK(t.error < r.error);
  }
}

TEST_CASE("degenerate input is solved with finite output and exact ends") {
  const std::vector<Choreography> cases{
      choreography({Point(10, 10), Point(10, 10), Point(50, 60)},
                   {Point(90, 10), Point(90, 10), Point(20, 30)}),                    // coincident
      choreography({Point(10, 10)}, {Point(300, 200)}),                              // one dancer
      choreography({Point(10, 10), Point(60, 10), Point(10, 70)},
                   {Point(10, 10), Point(60, 10), Point(10, 70)}),                    // nobody moves
      choreography({Point(10, 10), Point(60, 10), Point(10, 70), Point(90, 90)},
                   {Point(200, 200), Point(200, 200), Point(200, 200), Point(200, 200)}),  // one spot
      lineToCircle(8),
      choreography({Point(0, 0), Point(50, 0), Point(100, 0), Point(150, 0)},
                   {Point(0, 100), Point(50, 100), Point(100, 100), Point(150, 100)}),  // a line
  };
  for (const Choreography& c : cases) {
    for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
      const Result r = solve(c, motion);
      CHECK(allFinite(r.frames));
      CHECK(std::isfinite(r.error));
      CHECK(r.frames.front() == c.start);
      CHECK(r.frames.back() == c.end);
    }
  }
}

TEST_CASE("the same input gives the same output, bit for bit") {
  const Choreography c = randomPair(25, 17);
  const Result a = steady(c), b = steady(c);
  REQUIRE(a.frames.size() == b.frames.size());
  for (size_t k = 0; k < a.frames.size(); ++k)
    CHECK(std::memcmp(a.frames[k].data(), b.frames[k].data(), a.frames[k].size() * sizeof(Point)) == 0);
  CHECK(std::memcmp(a.history.data(), b.history.data(), a.history.size() * sizeof(double)) == 0);
}

TEST_CASE("pins are met exactly, at their own time, and nothing diverges") {
  Choreography c = randomPair(14, 23);
  c.pins = {{3, 0.5, Point(200, 200)}, {3, 0.8, Point(250, 120)}, {7, 0.33, Point(60, 300)}};
  for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
    const Result r = solve(c, motion);
    CHECK(allFinite(r.frames));
    REQUIRE(r.times.size() == r.frames.size());
    for (const Pin& pin : c.pins) {
      const auto k = std::find(r.times.begin(), r.times.end(), pin.t) - r.times.begin();
      REQUIRE(k < static_cast<long>(r.times.size()));
      CHECK(r.frames[k][pin.dancer] == pin.at);
    }
    CHECK(r.frames.front() == c.start);
    CHECK(r.frames.back() == c.end);
    if (motion == Motion::Samba) CHECK(r.error <= r.history.front());
  }
}

TEST_CASE("a pair far from a pinned group still spirals") {
  Choreography c = choreography({Point(0, 0), Point(60, 0), Point(30, 50), Point(1000, 1000),
                                 Point(1100, 1000)},
                                {Point(100, 20), Point(160, 60), Point(90, 90), Point(1200, 1100),
                                 Point(1150, 1200)});
  c.pins = {{0, 0.41, Point(40, 80)}};
  const Result r = steady(c);
  const Formation pairStart{c.start[3], c.start[4]}, pairEnd{c.end[3], c.end[4]};
  const auto spiral = spiralMotion(pairStart, pairEnd, r.times, 150);
  for (size_t k = 0; k < r.frames.size(); ++k) {
    CHECK((r.frames[k][3] - spiral[k][0]).norm() < 1e-9 * 1200);
    CHECK((r.frames[k][4] - spiral[k][1]).norm() < 1e-9 * 1200);
  }
}

TEST_CASE("key formations are met and motion flows through them") {
  Choreography dance = lineToCircle(10);
  Formation v;
  for (int i = 0; i < 10; ++i) v.emplace_back(100 + 60 * i, 150 + std::abs(i - 4.5) * 30);
  dance.formations = {{0.5, dance.end}};
  dance.end = v;
  const Result samba = steady(dance), linear = solve(dance, Motion::Linear);
  const auto k = std::find(samba.times.begin(), samba.times.end(), 0.5) - samba.times.begin();
  REQUIRE(k < static_cast<long>(samba.times.size()));
  CHECK(samba.frames[k] == dance.formations[0].at);
  CHECK(linear.frames[k] == dance.formations[0].at);
  CHECK(allFinite(samba.frames));
  CHECK(samba.error <= samba.history.front());
  // The turn of each path at the formation, between the frames before and after it.
  auto turnAt = [&](const Result& r) {
    double sum = 0;
    for (int i = 0; i < 10; ++i) {
      const Point a = r.frames[k][i] - r.frames[k - 1][i], b = r.frames[k + 1][i] - r.frames[k][i];
      sum += std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
    }
    return sum / 10;
  };
  CHECK(turnAt(samba) < 0.5 * turnAt(linear));
  // The formation keeps an error the passes cannot remove: the dance stops 50 passes after its best.
  REQUIRE(samba.passes < dance.settings.maxPasses);
  REQUIRE(samba.passes > 51);
  CHECK(samba.history[samba.passes - 51] == samba.error);
  for (int k = samba.passes - 50; k < samba.passes; ++k) CHECK(samba.history[k] > samba.error);
}
