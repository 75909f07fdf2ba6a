// SPDX-License-Identifier: MIT
// same_choreography.h: the native tests' check that two choreographies are the same, every number
// bit for bit.
#pragma once

#include "core/model/choreography.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>

namespace samba::testing {

inline std::uint64_t bitsOf(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

inline void checkSameBits(const Formation& a, const Formation& b) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (int j = 0; j < 2; ++j) CHECK(bitsOf(a[i][j]) == bitsOf(b[i][j]));
}

inline void checkSameChoreography(const Choreography& a, const Choreography& b) {
  CHECK(a.title == b.title);
  checkSameBits(a.start, b.start);
  checkSameBits(a.end, b.end);
  REQUIRE(a.dancers.size() == b.dancers.size());
  for (size_t i = 0; i < a.dancers.size(); ++i) {
    CHECK(a.dancers[i].name == b.dancers[i].name);
    CHECK(a.dancers[i].color == b.dancers[i].color);
    CHECK(a.dancers[i].straight == b.dancers[i].straight);
  }
  CHECK(a.links == b.links);
  REQUIRE(a.pins.size() == b.pins.size());
  for (size_t k = 0; k < a.pins.size(); ++k) {
    CHECK(a.pins[k].dancer == b.pins[k].dancer);
    CHECK(bitsOf(a.pins[k].t) == bitsOf(b.pins[k].t));
    checkSameBits({a.pins[k].at}, {b.pins[k].at});
  }
  REQUIRE(a.formations.size() == b.formations.size());
  for (size_t k = 0; k < a.formations.size(); ++k) {
    CHECK(bitsOf(a.formations[k].t) == bitsOf(b.formations[k].t));
    checkSameBits(a.formations[k].at, b.formations[k].at);
  }
  CHECK(a.settings.motion == b.settings.motion);
  CHECK(a.settings.frames == b.settings.frames);
  CHECK(bitsOf(a.settings.radius) == bitsOf(b.settings.radius));
  CHECK(a.settings.spread == b.settings.spread);
  CHECK(a.settings.schedule == b.settings.schedule);
  CHECK(bitsOf(a.settings.step) == bitsOf(b.settings.step));
  CHECK(a.settings.maxPasses == b.settings.maxPasses);
  CHECK(bitsOf(a.settings.tolerance) == bitsOf(b.settings.tolerance));
  CHECK(bitsOf(a.stage.width) == bitsOf(b.stage.width));
  CHECK(bitsOf(a.stage.depth) == bitsOf(b.stage.depth));
  CHECK(a.stage.unit == b.stage.unit);
  CHECK(a.stage.audience == b.stage.audience);
  CHECK(bitsOf(a.stage.scale) == bitsOf(b.stage.scale));
  checkSameBits({a.stage.corner}, {b.stage.corner});
  CHECK(a.stage.hashes == b.stage.hashes);
  CHECK(bitsOf(a.timing.tempo) == bitsOf(b.timing.tempo));
  CHECK(a.timing.counts == b.timing.counts);
  CHECK(bitsOf(a.timing.offset) == bitsOf(b.timing.offset));
  CHECK(a.timing.audio == b.timing.audio);
  CHECK(bitsOf(a.limits.spacing) == bitsOf(b.limits.spacing));
  CHECK(bitsOf(a.limits.speed) == bitsOf(b.limits.speed));
  CHECK(bitsOf(a.limits.acceleration) == bitsOf(b.limits.acceleration));
}

}  // namespace samba::testing
