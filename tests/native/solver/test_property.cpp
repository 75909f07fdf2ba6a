// SPDX-License-Identifier: MIT
// test_property.cpp: the solver over many random dances (samples.h propertyDance: 1 to 200 dancers,
// one spot, lines, reversed orders, near-zero motion, coordinates at the limits and tiny, pins and key
// formations): every dance valid, every result finite, the start, the end, the key formations and
// the pins exact in the result, no sample beyond the box of the held places grown by a quarter of its
// size, the steadiness error finite. A failure names its seed.
//
// SAMBA_PROPERTY_DANCES sets how many (default 100, or 20 in a reduced run, run_size.h; seeds 1..N;
// build-scripts/test.sh --full runs 100,000) and SAMBA_PROPERTY_FIRST the first seed; the run ends
// with one line of figures.
#include "core/model/validation.h"
#include "core/solver/samba.h"
#include "formations.h"
#include "run_size.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace samba;
using namespace samba::testing;

namespace {

long environmentNumber(const char* name, long fallback) {
  const char* text = std::getenv(name);
  return text != nullptr && *text != '\0' ? std::strtol(text, nullptr, 10) : fallback;
}

// The frame at exactly time t, or -1.
int frameAt(const Result& r, double t) {
  for (size_t k = 0; k < r.times.size(); ++k)
    if (r.times[k] == t) return static_cast<int>(k);
  return -1;
}

// "" when every held place is exact in the result, else what is not.
std::string heldPlacesMissed(const Choreography& c, const Result& r) {
  if (r.frames.front() != c.start) return "the start moved";
  if (r.frames.back() != c.end) return "the end moved";
  for (const KeyFormation& formation : c.formations) {
    const int k = frameAt(r, formation.t);
    if (k < 0 || r.frames[k] != formation.at) return "the key formation at t = " + std::to_string(formation.t) + " is not held";
  }
  for (const Pin& pin : c.pins) {
    const int k = frameAt(r, pin.t);
    if (k < 0 || r.frames[k][pin.dancer] != pin.at)
      return "dancer " + std::to_string(pin.dancer) + " misses its pin at t = " + std::to_string(pin.t);
  }
  return "";
}

}  // namespace

TEST_CASE("property: random and degenerate dances give finite results that keep their held places and the stage") {
  const long dances = environmentNumber("SAMBA_PROPERTY_DANCES", sized(100, 20));
  const long first = environmentNumber("SAMBA_PROPERTY_FIRST", 1);
  long failures = 0, dancers = 0, passes = 0, capped = 0;
  double farthest = 0;
  const auto began = std::chrono::steady_clock::now();
  for (long seed = first; seed < first + dances; ++seed) {
    const Choreography c = propertyDance(static_cast<std::uint64_t>(seed));
    const std::string invalid = checkChoreography(c);
    const Result r = steady(c);
    std::string failure = invalid.empty() ? "" : "invalid dance: " + invalid;
    if (failure.empty() && !allFinite(r.frames)) failure = "a sample is not finite";
    if (failure.empty() && !std::isfinite(r.error)) failure = "the steadiness error is not finite";
    if (failure.empty()) failure = heldPlacesMissed(c, r);
    const double outside = failure.empty() ? outsideHeldBox(c, r.frames) : 0;
    if (failure.empty() && outside > 0.25)
      failure = "a sample " + std::to_string(outside) + " of the stage's size beyond the box of the held places";
    if (!failure.empty()) {
      ++failures;
      FAIL_CHECK("seed " << seed << " (" << c.start.size() << " dancers): " << failure);
    }
    dancers += static_cast<long>(c.start.size());
    passes += r.passes;
    capped += r.passes >= c.settings.maxPasses;
    farthest = std::max(farthest, outside);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::printf("property: %ld dances (seeds %ld..%ld), %ld failed, mean %.1f dancers, mean %.1f passes, "
              "%ld at the pass cap, farthest outside %.4f of the stage's size, %.0f s\n",
              dances, first, first + dances - 1, failures, static_cast<double>(dancers) / dances,
              static_cast<double>(passes) / dances, capped, farthest, seconds);
  CHECK(failures == 0);
}
