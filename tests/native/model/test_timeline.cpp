// SPDX-License-Identifier: MIT
// Frame times: uniform, with a frame at every pin and key formation time.
#include "core/model/timeline.h"

#include <doctest/doctest.h>

using namespace samba;

namespace {

Choreography threeDancers() {
  Choreography c;
  c.start = {Point(0, 0), Point(100, 0), Point(200, 0)};
  c.end = {Point(0, 100), Point(100, 100), Point(200, 100)};
  c.settings.frames = 9;
  return c;
}

}  // namespace

TEST_CASE("without pins or formations the frames are uniform") {
  const Timeline timeline = buildTimeline(threeDancers());
  REQUIRE(timeline.times.size() == 11);
  for (int k = 0; k <= 10; ++k) CHECK(timeline.times[k] == k / 10.0);
}

TEST_CASE("a pin between frames moves the nearest frame to its time") {
  Choreography c = threeDancers();
  c.pins.push_back({1, 0.52, Point(160, 20)});
  c.formations.push_back({0.27, c.start});
  const Timeline timeline = buildTimeline(c);
  REQUIRE(timeline.times.size() == 11);
  CHECK(timeline.times[5] == 0.52);
  CHECK(timeline.times[3] == 0.27);
  CHECK(timeline.pinFrames == std::vector<int>{5});
  CHECK(timeline.formationFrames == std::vector<int>{3});
  CHECK(timeline.times[4] == 0.4);
}

TEST_CASE("two times nearest one frame get a frame each, in order") {
  Choreography c = threeDancers();
  c.pins.push_back({0, 0.53, Point(10, 50)});
  c.pins.push_back({1, 0.48, Point(110, 50)});
  c.pins.push_back({2, 0.53, Point(210, 50)});
  const Timeline timeline = buildTimeline(c);
  REQUIRE(timeline.times.size() == 12);
  for (size_t k = 1; k < timeline.times.size(); ++k) CHECK(timeline.times[k] > timeline.times[k - 1]);
  CHECK(timeline.times[timeline.pinFrames[0]] == 0.53);
  CHECK(timeline.times[timeline.pinFrames[1]] == 0.48);
  CHECK(timeline.pinFrames[0] == timeline.pinFrames[2]);
  CHECK(timeline.times.front() == 0);
  CHECK(timeline.times.back() == 1);
}

TEST_CASE("the fraction of a frame between two others is exact on uniform frames") {
  const Timeline uniform = buildTimeline(threeDancers());
  for (int b = 1; b < 10; ++b) CHECK(fractionBetween(uniform.times, b - 1, b, b + 1) == 0.5);
  CHECK(fractionBetween(uniform.times, 0, 3, 8) == 3.0 / 8);
  Choreography c = threeDancers();
  c.pins.push_back({1, 0.52, Point(160, 20)});
  const Timeline moved = buildTimeline(c);
  CHECK(fractionBetween(moved.times, 4, 5, 6) == doctest::Approx(0.6));
}
