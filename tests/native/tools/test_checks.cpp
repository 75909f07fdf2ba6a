// SPDX-License-Identifier: MIT
// test_checks.cpp: the spacing and speed checks over a whole dance, against closed forms (dancers
// crossing in straight lines at constant speed) and against dense sampling of every pair.
#include "core/tools/checks.h"

#include "core/model/stage.h"
#include "core/solver/samba.h"
#include "run_size.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace samba;
using samba::testing::runs;

namespace {

// Linear motion on a 12 x 8 m stage at 50 file units to the metre, 8 counts at 120 bpm: 4 s.
Choreography linearDance(Formation start, Formation end) {
  Choreography c;
  c.start = std::move(start);
  c.end = std::move(end);
  c.settings.motion = Motion::Linear;
  c.stage.width = 12;
  c.stage.depth = 8;
  return c;
}

DanceChecks checksOf(const Choreography& c) {
  const Result result = steady(c);
  return checkDance(c, result.frames, result.times);
}

}  // namespace

TEST_CASE("two dancers crossing: the closest approach and its time in closed form") {
  // A walks from (0, 0) to (200, 0), B from (200, 20) back to (0, 20): they pass 20 units (0.4 m)
  // apart at t = 0.5, halfway through the 4 s: 2 s. Each walks 4 m in 4 s: 1 m/s.
  Choreography c = linearDance({Point(0, 0), Point(200, 20), Point(500, 300)},
                               {Point(200, 0), Point(0, 20), Point(500, 300)});
  DanceChecks checks = checksOf(c);
  REQUIRE(checks.spacing.size() == 1);
  CHECK(checks.spacing[0].a == 0);
  CHECK(checks.spacing[0].b == 1);
  CHECK(checks.spacing[0].distance == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(checks.spacing[0].t == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(checks.speed.empty());
  CHECK(checks.fastest.speed == doctest::Approx(1).epsilon(1e-9));
  CHECK(checks.fastest.metresPerCount == doctest::Approx(0.5).epsilon(1e-9));  // a count is 0.5 s

  // 0.4 m is not under a limit of 0.4 m; twice the tempo is twice the speed.
  c.limits.spacing = 0.4 * (1 - 1e-9);
  c.limits.speed = 1.5;
  c.timing.tempo = 240;
  checks = checksOf(c);
  CHECK(checks.spacing.empty());
  REQUIRE(checks.speed.size() == 2);
  CHECK(checks.speed[0].dancer == 0);
  CHECK(checks.speed[1].dancer == 1);
  CHECK(checks.speed[0].speed == doctest::Approx(2).epsilon(1e-9));
  CHECK(checks.speed[0].t0 < checks.speed[0].t1);
}

TEST_CASE("the stage's unit and scale turn file units into metres") {
  // 10 file units a foot: dancers 30 units apart stand 3 ft = 0.9144 m apart, under a 1 m limit.
  Choreography c = linearDance({Point(0, 0), Point(30, 0)}, {Point(0, 100), Point(30, 100)});
  c.stage.unit = Unit::Foot;
  c.stage.scale = 10;
  c.limits.spacing = 1;
  DanceChecks checks = checksOf(c);
  REQUIRE(checks.spacing.size() == 1);
  CHECK(checks.spacing[0].distance == doctest::Approx(0.9144).epsilon(1e-12));
  CHECK(checks.spacing[0].t == 0);  // as close all along: the first time they are
  // 100 units = 10 ft = 3.048 m in 4 s.
  CHECK(checks.fastest.speed == doctest::Approx(3.048 / 4).epsilon(1e-9));
}

TEST_CASE("a dancer off the stage: once, at its farthest, past the edge it crosses") {
  // A 12 x 8 m stage from (0, 0) to (600, 400). Ana walks from the middle to (700, 200): 2 m past
  // the right edge at the end; Bo stands on the top edge; Cy walks through the corner (-100, -150)
  // and back: farthest at t = 0.5, 2 m left and 3 m past the top, past the top.
  Choreography c = linearDance({Point(300, 200), Point(300, 0), Point(100, 100)},
                               {Point(700, 200), Point(300, 0), Point(100, 100)});
  c.pins.push_back({2, 0.5, Point(-100, -150)});
  c.dancers = {Dancer{}, Dancer{}, Dancer{"Cy", "", true}};
  DanceChecks checks = checksOf(c);
  REQUIRE(checks.offStage.size() == 2);
  CHECK(checks.offStage[0].dancer == 0);
  CHECK(checks.offStage[0].distance == doctest::Approx(2).epsilon(1e-12));
  CHECK(checks.offStage[0].t == 1);
  CHECK(checks.offStage[0].edge == Edge::Right);
  CHECK(checks.offStage[0].at == Point(700, 200));
  CHECK(checks.offStage[1].dancer == 2);
  CHECK(checks.offStage[1].distance == doctest::Approx(std::sqrt(13.0)).epsilon(1e-12));
  CHECK(checks.offStage[1].t == 0.5);
  CHECK(checks.offStage[1].edge == Edge::Top);

  // On a stage in feet the distance is in metres; a dancer a micrometre past the edge is on it.
  c = linearDance({Point(0, 0)}, {Point(-10, 0)});
  c.stage.unit = Unit::Foot;
  c.stage.scale = 10;
  checks = checksOf(c);
  REQUIRE(checks.offStage.size() == 1);
  CHECK(checks.offStage[0].distance == doctest::Approx(0.3048).epsilon(1e-12));
  CHECK(checks.offStage[0].edge == Edge::Left);
  c.end[0] = Point(-0.5e-6 / 0.3048 * 10, 0);
  CHECK(checksOf(c).offStage.empty());
  c.end[0] = Point(-2e-6 / 0.3048 * 10, 0);
  CHECK(checksOf(c).offStage.size() == 1);
}

TEST_CASE("every pair under the limit is found, at its closest, as dense sampling finds it") {
  // Three crowds, the first alone in a reduced run (the oracle weighs every pair 65 times a step).
  const std::uint64_t seeds[] = {3u, 11u, 29u};
  for (size_t index = 0; index < 3; ++index) {
    if (!runs(index, 3)) continue;
    const std::uint64_t seed = seeds[index];
    Choreography c = crowd(150, seed % 2 == 1, seed);
    c.stage.scale = 40;  // about 1.5 m between neighbours
    c.limits.spacing = 1.5;
    c.limits.speed = 2;
    const Result result = steady(c);
    const DanceChecks checks = checkDance(c, result.frames, result.times);
    const int n = static_cast<int>(c.start.size());
    const double metres = metresPerFileUnit(c.stage);
    const double seconds = secondsPerTime(c.timing);
    // The oracle: every pair at 64 samples along each step between frames.
    std::vector<SpacingWarning> sampled;
    double fastest = 0;
    for (int i = 0; i < n; ++i) {
      for (size_t k = 0; k + 1 < result.frames.size(); ++k) {
        const double step = (result.frames[k + 1][i] - result.frames[k][i]).norm() * metres;
        fastest = std::max(fastest, step / ((result.times[k + 1] - result.times[k]) * seconds));
      }
      for (int j = i + 1; j < n; ++j) {
        double least = INFINITY;
        for (size_t k = 0; k + 1 < result.frames.size(); ++k)
          for (int s = 0; s <= 64; ++s) {
            const double u = s / 64.0;
            const Point a = result.frames[k][i] * (1 - u) + result.frames[k + 1][i] * u;
            const Point b = result.frames[k][j] * (1 - u) + result.frames[k + 1][j] * u;
            least = std::min(least, (a - b).norm() * metres);
          }
        if (least < c.limits.spacing) sampled.push_back({i, j, least, 0});
      }
    }
    CAPTURE(seed);
    CHECK(checks.fastest.speed == doctest::Approx(fastest).epsilon(1e-12));
    // Every sampled pair is listed, no closer than the exact closest approach; a listed pair the
    // samples miss is one within a sample's spacing of the limit.
    size_t found = 0;
    for (const SpacingWarning& w : checks.spacing) {
      CHECK(w.distance < c.limits.spacing);
      auto match = std::find_if(sampled.begin(), sampled.end(),
                                [&](const SpacingWarning& s) { return s.a == w.a && s.b == w.b; });
      if (match == sampled.end()) continue;
      ++found;
      CHECK(w.distance <= match->distance + 1e-12);
      CHECK(w.distance >= match->distance - 0.05);
    }
    CHECK(found == sampled.size());
    CHECK(checks.spacing.size() <= sampled.size() + sampled.size() / 10 + 2);
    CHECK(!checks.spacing.empty());
  }
}

namespace {

// m frames at the given times of one dancer at place(seconds) (file units), another standing far away.
std::vector<Formation> framesOf(const std::vector<double>& times, double secondsPerTime,
                                const std::function<Point(double)>& place) {
  std::vector<Formation> frames;
  for (double t : times) frames.push_back({place(t * secondsPerTime), Point(5000, 5000)});
  return frames;
}

Choreography standingPair() {
  Choreography c;
  c.start = {Point(0, 0), Point(5000, 5000)};
  c.end = c.start;
  return c;  // 50 file units to the metre, 8 counts at 120 bpm: 4 s
}

}  // namespace

TEST_CASE("acceleration on a circle: r w^2 as the frames get closer, exactly 4 r sin^2(w d / 2) / d^2") {
  // Round a circle of 3 m (150 units) once in the 4 s: w = pi / 2 per second, r w^2 = 7.40 m/s^2.
  const Choreography c = standingPair();
  const double r = 3, w = M_PI / 2;
  for (int steps : {8, 31, 200}) {
    std::vector<double> times;
    for (int k = 0; k <= steps; ++k) times.push_back(static_cast<double>(k) / steps);
    const auto frames = framesOf(times, 4, [&](double s) -> Point { return Point(std::cos(w * s), std::sin(w * s)) * r * 50; });
    const DanceChecks checks = checkDance(c, frames, times);
    const double d = 4.0 / steps;
    CAPTURE(steps);
    // Every frame turns the velocity by w d; its chord is 2 r sin(w d / 2), so the change of
    // velocity is 4 r sin^2(w d / 2) / d over a mean duration of d.
    CHECK(checks.largestAcceleration.dancer == 0);
    CHECK(checks.largestAcceleration.acceleration ==
          doctest::Approx(4 * r * std::pow(std::sin(w * d / 2), 2) / (d * d)).epsilon(1e-12));
    // Below r w^2 by about r w^2 (w d)^2 / 12.
    const double shortBy = r * w * w - checks.largestAcceleration.acceleration;
    CHECK(shortBy > 0);
    CHECK(shortBy <= r * w * w * std::pow(w * d, 2) / 12 * 1.01);
    CHECK(shortBy >= r * w * w * std::pow(w * d, 2) / 12 * 0.9);
    REQUIRE(checks.acceleration.size() == 1);  // over the 4 m/s^2 default, the other dancer still
    CHECK(checks.acceleration[0].dancer == 0);
    CHECK(checks.acceleration[0].t0 < checks.acceleration[0].t);
    CHECK(checks.acceleration[0].t < checks.acceleration[0].t1);
  }
}

TEST_CASE("acceleration at a constant rate is exact, however uneven the frames") {
  // x = a s^2 / 2 from rest at a = 2.5 m/s^2, y = 3 s: frames at uneven times.
  Choreography c = standingPair();
  const std::vector<double> times = {0, 0.05, 0.3, 0.31, 0.6, 0.9, 1};
  const auto frames = framesOf(times, 4, [](double s) -> Point { return Point(2.5 * s * s / 2, 3 * s) * 50; });
  DanceChecks checks = checkDance(c, frames, times);
  CHECK(checks.largestAcceleration.acceleration == doctest::Approx(2.5).epsilon(1e-12));
  CHECK(checks.acceleration.empty());  // under 4 m/s^2
  // Over a limit of 2.4 m/s^2; not over one of 2.5 m/s^2 (a hair above it: the estimate rounds).
  c.limits.acceleration = 2.4;
  checks = checkDance(c, frames, times);
  REQUIRE(checks.acceleration.size() == 1);
  CHECK(checks.acceleration[0].acceleration == doctest::Approx(2.5).epsilon(1e-12));
  c.limits.acceleration = 2.5 * (1 + 1e-9);
  CHECK(checkDance(c, frames, times).acceleration.empty());

  // Twice the tempo: the same paths in half the time, four times the acceleration.
  c.limits.acceleration = 4;
  c.timing.tempo = 240;
  checks = checkDance(c, frames, times);
  CHECK(checks.largestAcceleration.acceleration == doctest::Approx(10).epsilon(1e-12));
  REQUIRE(checks.acceleration.size() == 1);

  // Straight lines at constant speed: no acceleration but where the path turns, at the key
  // formation: 1 m/s to the right then 1 m/s down, a change of sqrt(2) m/s over 0.5 s.
  c = standingPair();
  c.settings.motion = Motion::Linear;
  c.end = {Point(100, 100), Point(5000, 5000)};
  c.formations.push_back({0.5, {Point(100, 0), Point(5000, 5000)}});
  c.settings.frames = 7;  // frames 0.5 s apart, the key formation on the fourth
  checks = checksOf(c);
  CHECK(checks.largestAcceleration.acceleration == doctest::Approx(std::sqrt(2.0) / 0.5).epsilon(1e-12));
  CHECK(checks.largestAcceleration.t == 0.5);
  c.formations.clear();
  c.end = {Point(100, 0), Point(5000, 5000)};
  CHECK(checksOf(c).largestAcceleration.acceleration < 1e-12);
}
