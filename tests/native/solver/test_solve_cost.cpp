// SPDX-License-Identifier: MIT
// test_solve_cost.cpp: estimateSolveCost, against what steady() does: the frames it returns, and
// no pass where the motion runs none. Its memory figure is measured in tests/memory.
#include "core/solver/samba.h"
#include "core/solver/solve_cost.h"
#include "formations.h"

#include <doctest/doctest.h>

using namespace samba;
using namespace samba::testing;

TEST_CASE("the frame count is the result's, with pins and key formations adding frames") {
  Choreography c = randomPair(6, 4);
  c.settings.frames = 9;
  c.settings.maxPasses = 3;
  struct Case {
    const char* name;
    std::vector<Pin> pins;
    std::vector<double> formationTimes;
  };
  const Case cases[] = {
      {"none", {}, {}},
      {"a pin at a frame's time", {{1, 0.5, Point(1, 2)}}, {}},
      {"a pin between frames", {{1, 0.52, Point(1, 2)}}, {}},
      {"two pins nearest the same frame", {{1, 0.52, Point(1, 2)}, {2, 0.49, Point(3, 4)}}, {}},
      {"two dancers pinned at one time", {{1, 0.3, Point(1, 2)}, {2, 0.3, Point(3, 4)}}, {}},
      {"key formations and pins", {{1, 0.12, Point(1, 2)}}, {0.11, 0.6, 0.62, 0.63}},
  };
  for (const Case& test : cases) {
    CAPTURE(test.name);
    Choreography dance = c;
    dance.pins = test.pins;
    for (double t : test.formationTimes) dance.formations.push_back({t, dance.start});
    for (Pin& pin : dance.pins)
      for (const KeyFormation& formation : dance.formations)
        if (formation.t == pin.t) pin.at = formation.at[pin.dancer];
    CHECK(estimateSolveCost(dance).frames == static_cast<double>(steady(dance).frames.size()));
  }
}

TEST_CASE("motions without passes cost no pass") {
  Choreography c = randomPair(3, 8);
  for (Motion motion : {Motion::Linear, Motion::Sam, Motion::Lisama}) {
    c.settings.motion = motion;
    CHECK(steady(c).passes <= 1);
    CHECK(estimateSolveCost(c).pairsPerPass == 0);
    CHECK(estimateSolveCost(c).passCap == 0);
  }
  c.settings.motion = Motion::Samba;
  c.settings.maxPasses = 1;
  CHECK(steady(c).passes == 1);
  CHECK(estimateSolveCost(c).passCap == 0);
  c.settings.maxPasses = 7;
  CHECK(steady(c).passes <= 7);
  CHECK(estimateSolveCost(c).passCap == 6);
  CHECK(estimateSolveCost(c).pairsPerPass > 0);
}
