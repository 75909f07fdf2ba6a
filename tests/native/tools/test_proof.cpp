// SPDX-License-Identifier: MIT
// test_proof.cpp: the separation proof of a whole dance, against closed forms (dancers crossing in
// straight lines at constant speed), against every pair's exact approach computed pair by pair, and
// the held places that forbid it.
#include "core/tools/proof.h"

#include "core/model/stage.h"
#include "core/solver/samba.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace samba;

namespace {

// On a 12 x 8 m stage at 50 file units to the metre, 8 counts at 120 bpm: 4 s.
Choreography onStage(Formation start, Formation end, Motion motion = Motion::Linear) {
  Choreography c;
  c.start = std::move(start);
  c.end = std::move(end);
  c.settings.motion = motion;
  c.stage.width = 12;
  c.stage.depth = 8;
  return c;
}

SeparationProof proofOf(const Choreography& c) {
  const Result result = steady(c);
  return proveSeparation(c, result.frames, result.times);
}

// A walks from (-100, 0) to (100, 0) while B walks from (h, -100) to (h, 100): with u = 200 t - 100
// their squared distance is (u - h)^2 + u^2, least at u = h / 2: h / sqrt(2) apart at
// t = (100 + h / 2) / 200. A third dancer stands far off.
Choreography crossing(double h) {
  return onStage({Point(-100, 0), Point(h, -100), Point(2000, 2000)},
                 {Point(100, 0), Point(h, 100), Point(2000, 2000)});
}

// The oracle: every pair's exact closest approach on every interval, in closed form, pair by pair
// (no grid): relative position r0 + s (r1 - r0), least at s = -r0.(r1 - r0) / |r1 - r0|^2 clamped.
// Only the pair (onlyA, onlyB) where given.
ClosestPair everyPair(const std::vector<Formation>& frames, const std::vector<double>& times, int onlyA = -1,
                      int onlyB = -1) {
  ClosestPair best;
  const int n = static_cast<int>(frames[0].size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (size_t k = 0; k + 1 < frames.size(); ++k) {
        if (onlyA >= 0 && (a != onlyA || b != onlyB)) continue;
        const Point r0 = frames[k][a] - frames[k][b];
        const Point r1 = frames[k + 1][a] - frames[k + 1][b];
        const Point d = r1 - r0;
        const double s = d.squaredNorm() > 0 ? std::clamp(-r0.dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
        const double distance = (r0 + s * d).norm();
        if (!best.found || distance < best.distance) best = {true, a, b, distance, times[k] + s * (times[k + 1] - times[k])};
      }
  return best;
}

}  // namespace

TEST_CASE("the proof of two dancers crossing: closest pair, time and margin in closed form") {
  for (double h : {10.0, 30.0, 36.0, 150.0, 200.0}) {
    CAPTURE(h);
    Choreography c = crossing(h);
    const double apart = h / std::sqrt(2.0) / 50;  // metres
    const double t = (100 + h / 2) / 200;
    SeparationProof proof = proofOf(c);
    REQUIRE(proof.closest.found);
    CHECK(proof.closest.a == 0);
    CHECK(proof.closest.b == 1);
    CHECK(proof.closest.distance == doctest::Approx(apart).epsilon(1e-12));
    CHECK(proof.closest.t == doctest::Approx(t).epsilon(1e-12));
    // Straight lines are what linear motion draws.
    CHECK(proof.straight.distance == doctest::Approx(apart).epsilon(1e-12));
    CHECK(proof.straight.t == doctest::Approx(t).epsilon(1e-12));
    CHECK(proof.kept == (apart >= 0.75));
    CHECK(proof.margin == doctest::Approx(apart - 0.75).epsilon(1e-12));
    CHECK(proof.forbidding.empty());  // their places are apart: only the motion brings them close

    // Both sides of the limit: a hair under the closest approach is kept, a hair over it is not.
    c.limits.spacing = apart * (1 - 1e-9);
    proof = proofOf(c);
    CHECK(proof.kept);
    CHECK(proof.margin > 0);
    c.limits.spacing = apart * (1 + 1e-9);
    proof = proofOf(c);
    CHECK(!proof.kept);
    CHECK(proof.margin < 0);
    CHECK(proof.closest.distance == doctest::Approx(apart).epsilon(1e-12));
  }
}

TEST_CASE("the closest pair is found far beyond the limit, and not at the start") {
  // h = 150: 2.12 m apart at their closest, at t = 0.875, where they start 5.39 m apart and the
  // third dancer is far off: the limit of 0.75 m finds nobody within it.
  const SeparationProof proof = proofOf(crossing(150));
  REQUIRE(proof.closest.found);
  CHECK(proof.kept);
  CHECK(proof.closest.distance == doctest::Approx(150 / std::sqrt(2.0) / 50).epsilon(1e-12));
  CHECK(proof.closest.t == doctest::Approx(0.875).epsilon(1e-12));
  CHECK(proof.margin == doctest::Approx(150 / std::sqrt(2.0) / 50 - 0.75).epsilon(1e-12));
  // Beyond the end of their lines (h = 300, u = 150 > 100): closest at the end, sqrt(200^2 + 100^2).
  const SeparationProof atEnd = proofOf(crossing(300));
  CHECK(atEnd.closest.distance == doctest::Approx(std::sqrt(50000.0) / 50).epsilon(1e-12));
  CHECK(atEnd.closest.t == 1);
}

TEST_CASE("the proof's closest pair and the straight lines' match every pair's exact approach") {
  // Steadied dances, random ones (pins among them) and ones through key formations: the closest
  // approach of the result and of straight lines through the held places (start, key formations,
  // end), both against the pair-by-pair oracle.
  std::vector<NamedChoreography> dances;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) dances.push_back({"random " + std::to_string(seed), randomDance(seed)});
  for (const BenchCase& keyed : formationDances()) dances.push_back({keyed.name, keyed.choreography});
  for (const NamedChoreography& dance : dances) {
    Choreography c = dance.choreography;
    if (c.start.size() > 80) continue;
    CAPTURE(dance.name);
    const Result result = steady(c);
    const double metres = metresPerFileUnit(c.stage);
    const ClosestPair oracle = everyPair(result.frames, result.times);
    // Whatever the limit: one far under every distance, the default, one over most of them.
    SeparationProof proof;
    for (double limit : {1e-6, 50.0, 0.75}) {
      CAPTURE(limit);
      c.limits.spacing = limit;
      proof = proveSeparation(c, result.frames, result.times);
      REQUIRE(proof.closest.found);
      CHECK(proof.closest.distance == doctest::Approx(oracle.distance * metres).epsilon(1e-9));
      // The pair named is one at that distance (dancers in a line of equal spacing tie).
      const ClosestPair named = everyPair(result.frames, result.times, proof.closest.a, proof.closest.b);
      CHECK(named.distance == doctest::Approx(oracle.distance).epsilon(1e-9));
      CHECK(proof.closest.t == doctest::Approx(named.t).epsilon(1e-6));
    }
    // Straight lines at constant speed between the held formations: frames at the same times, each
    // dancer's place interpolated between its held places (start, key formations, end). A pinned
    // dancer's path is bent through its pins as motion linear bends it: the oracle then measures
    // motion linear's frames.
    std::vector<Formation> lines;
    if (!c.pins.empty()) {
      Choreography linear = c;
      linear.settings.motion = Motion::Linear;
      lines = steady(linear).frames;
    }
    for (double t : c.pins.empty() ? result.times : std::vector<double>{}) {
      Formation at(c.start.size());
      for (size_t i = 0; i < c.start.size(); ++i) {
        std::vector<std::pair<double, Point>> knots = {{0, c.start[i]}};
        for (const KeyFormation& f : c.formations) knots.push_back({f.t, f.at[i]});
        knots.push_back({1, c.end[i]});
        std::sort(knots.begin(), knots.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        size_t j = 0;
        while (j + 2 < knots.size() && knots[j + 1].first <= t) ++j;
        const double u = (t - knots[j].first) / (knots[j + 1].first - knots[j].first);
        at[i] = knots[j].second + std::clamp(u, 0.0, 1.0) * (knots[j + 1].second - knots[j].second);
      }
      lines.push_back(at);
    }
    const ClosestPair straight = everyPair(lines, result.times);
    CHECK(proof.straight.distance == doctest::Approx(straight.distance * metres).epsilon(1e-9));
  }
}

TEST_CASE("held places closer than the limit forbid it, and the proof names them") {
  // Dancers 0 and 1 start 0.4 m apart; in the key formation at t = 0.5 dancers 1 and 2 are 0.6 m
  // apart; pins at t = 0.25 put 0 and 2 0.3 m apart; the end is apart; a pin at another time is not
  // held with anyone.
  Choreography c = onStage({Point(0, 0), Point(20, 0), Point(300, 0)}, {Point(0, 300), Point(200, 300), Point(400, 300)},
                           Motion::Samba);
  c.formations.push_back({0.5, {Point(0, 150), Point(200, 150), Point(230, 150)}});
  c.pins.push_back({0, 0.25, Point(100, 100)});
  c.pins.push_back({2, 0.25, Point(115, 100)});
  c.pins.push_back({1, 0.75, Point(100, 100.5)});
  const SeparationProof proof = proofOf(c);
  REQUIRE(proof.forbidding.size() == 3);
  CHECK(proof.forbidding[0].held == Held::Start);
  CHECK(proof.forbidding[0].a == 0);
  CHECK(proof.forbidding[0].b == 1);
  CHECK(proof.forbidding[0].distance == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(proof.forbidding[0].t == 0);
  CHECK(proof.forbidding[1].held == Held::Pins);
  CHECK(proof.forbidding[1].a == 0);
  CHECK(proof.forbidding[1].b == 2);
  CHECK(proof.forbidding[1].distance == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(proof.forbidding[1].t == 0.25);
  CHECK(proof.forbidding[2].held == Held::Formation);
  CHECK(proof.forbidding[2].formation == 0);
  CHECK(proof.forbidding[2].a == 1);
  CHECK(proof.forbidding[2].b == 2);
  CHECK(proof.forbidding[2].distance == doctest::Approx(0.6).epsilon(1e-12));
  CHECK(!proof.kept);
  CHECK(proof.closest.distance <= 0.3 + 1e-12);  // the pins are met exactly

  // A pin at a key formation's time is the formation's place, named once as the formation's.
  c.pins = {{1, 0.5, Point(200, 150)}};
  const SeparationProof atFormation = proofOf(c);
  REQUIRE(atFormation.forbidding.size() == 2);
  CHECK(atFormation.forbidding[1].held == Held::Formation);

  // Apart by a hair more than the limit: nothing forbids it.
  c = onStage({Point(0, 0), Point(37.5 * (1 + 1e-9), 0)}, {Point(0, 300), Point(37.5 * (1 + 1e-9), 300)});
  CHECK(proofOf(c).forbidding.empty());
  CHECK(proofOf(c).kept);
  c.start[1].x() = 37.5 * (1 - 1e-9);
  CHECK(proofOf(c).forbidding.size() == 1);
}

TEST_CASE("one dancer is kept apart from nobody") {
  const SeparationProof proof = proofOf(onStage({Point(0, 0)}, {Point(100, 0)}));
  CHECK(!proof.closest.found);
  CHECK(!proof.straight.found);
  CHECK(proof.kept);
  CHECK(proof.forbidding.empty());
}

TEST_CASE("a tiny limit still finds the closest pair in a few looks") {
  Choreography c = crossing(150);
  c.limits.spacing = 1e-200;
  const SeparationProof proof = proofOf(c);
  REQUIRE(proof.closest.found);
  CHECK(proof.closest.distance == doctest::Approx(150 / std::sqrt(2.0) / 50).epsilon(1e-12));
  CHECK(proof.kept);
}
