// SPDX-License-Identifier: MIT
// test_samples.cpp: the sample choreographies (bench cases, drag families, random dances) are the
// documented shapes, valid, and built from the core's own elementary functions, so every platform
// builds the same bits.
#include "core/model/validation.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace samba;

TEST_CASE("unit interval mapping uses the top 53 bits") {
  CHECK(unitInterval(0) == 0);
  CHECK(unitInterval(~std::uint64_t{0}) == 1 - 0x1.0p-53);
  CHECK(unitInterval(std::uint64_t{1} << 63) == 0.5);
  CHECK(unitInterval((std::uint64_t{1} << 11) - 1) == 0);
}

TEST_CASE("the cases: sizes, settings, order") {
  std::vector<BenchCase> cases = benchCases();
  REQUIRE(cases.size() == 8);
  const int sizes[] = {10, 30, 100, 300};
  for (size_t k = 0; k < cases.size(); ++k) {
    const Choreography& c = cases[k].choreography;
    CHECK(cases[k].name == (k % 2 ? "random" : "line-circle"));
    CHECK(c.start.size() == static_cast<size_t>(sizes[k / 2]));
    CHECK(c.settings.frames == 30);
    CHECK(c.settings.radius == 150);
    CHECK(c.settings.motion == Motion::Samba);
    CHECK(c.links.size() == c.start.size() - 1);
    CHECK(checkChoreography(c) == "");
  }
}

TEST_CASE("line-circle: evenly on the line y = 200, evenly on the circle") {
  Choreography c = lineToCircle(30);
  for (int i = 0; i < 30; ++i) {
    CHECK(c.start[i].y() == 200);
    CHECK(c.start[i].x() == doctest::Approx(40 + 320.0 * i / 29));
    CHECK((c.end[i] - Point(200, 200)).norm() == doctest::Approx(150).epsilon(1e-12));
    double angle = std::atan2(c.end[i].y() - 200, c.end[i].x() - 200);
    double expected = 2 * M_PI * i / 30;
    CHECK(std::fabs(std::remainder(angle - expected, 2 * M_PI)) < 1e-12);
  }
  CHECK(lineToCircle(1).start[0] == Point(200, 200));
}

TEST_CASE("random: the seeded draws on the stage, reproducible") {
  Choreography c = randomPair(100, kBenchSeed);
  std::mt19937_64 bits(kBenchSeed);
  CHECK(c.start[0].x() == 400 * unitInterval(bits()));
  CHECK(c.start[0].y() == 400 * unitInterval(bits()));
  for (const Formation* formation : {&c.start, &c.end})
    for (const Point& p : *formation) {
      CHECK(p.x() >= 0);
      CHECK(p.x() < 400);
      CHECK(p.y() >= 0);
      CHECK(p.y() < 400);
    }
  CHECK(randomPair(100, kBenchSeed).end == c.end);
  CHECK(randomPair(100, kBenchSeed + 1).end != c.end);
}

TEST_CASE("the drag families and random dances are valid and built the same every time") {
  for (const NamedChoreography& family : dragFamilies()) {
    CAPTURE(family.name);
    CHECK(checkChoreography(family.choreography) == "");
  }
  const Choreography below = dragFamilies().front().choreography;
  CHECK(below.start.size() == 11);
  CHECK(below.start[10] == Point(360, 70));
  CHECK((below.end[0] - Point(305, 270)).norm() < 1e-12);
  const Choreography reversed = reversedLine(5, 30);
  for (int i = 0; i < 5; ++i) CHECK(reversed.end[i] == reversed.start[4 - i] + Point(0, 30));
  int pinned = 0, sizes = 0;
  std::vector<bool> seen(61, false);
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Choreography dance = randomDance(seed);
    CAPTURE(seed);
    CHECK(checkChoreography(dance) == "");
    CHECK(randomDance(seed).end == dance.end);
    pinned += !dance.pins.empty();
    if (!seen[dance.start.size()]) ++sizes, seen[dance.start.size()] = true;
  }
  CHECK(pinned > 60);
  CHECK(pinned < 150);
  CHECK(sizes > 40);
}
