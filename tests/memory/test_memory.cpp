// SPDX-License-Identifier: MIT
// test_memory.cpp: how much memory the reader and the solver hold, measured by counting every
// allocation of this program (operator new, which the standard containers, Eigen's fixed-size
// vectors and nlohmann's values all go through): estimateSolveCost's figure against steady()'s
// peak, and inputs over the limits refused while holding little.
#include "core/model/choreography_json.h"
#include "core/solver/samba.h"
#include "core/solver/solve_cost.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <malloc.h>

#include <cstdlib>
#include <new>
#include <random>
#include <string>

namespace {

size_t heldBytes = 0, peakBytes = 0;

// The most bytes held at once while `work` runs, beyond those held before it.
template <class Work>
size_t peakOf(Work&& work) {
  const size_t before = heldBytes;
  peakBytes = heldBytes;
  work();
  return peakBytes - before;
}

}  // namespace

// Every replaceable form but the over-aligned ones (nothing here asks for more than 16 bytes'
// alignment), so that no allocation escapes the count and each block is freed by its own kind.
void* operator new(size_t size) {
  void* block = std::malloc(size == 0 ? 1 : size);
  if (block == nullptr) throw std::bad_alloc();
  heldBytes += malloc_usable_size(block);
  if (heldBytes > peakBytes) peakBytes = heldBytes;
  return block;
}
void* operator new[](size_t size) { return operator new(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept { return operator new(size, std::nothrow); }
void operator delete(void* block) noexcept {
  if (block != nullptr) heldBytes -= malloc_usable_size(block);
  std::free(block);
}
void operator delete[](void* block) noexcept { operator delete(block); }
void operator delete(void* block, size_t) noexcept { operator delete(block); }
void operator delete[](void* block, size_t) noexcept { operator delete(block); }
void operator delete(void* block, const std::nothrow_t&) noexcept { operator delete(block); }
void operator delete[](void* block, const std::nothrow_t&) noexcept { operator delete(block); }

using namespace samba;

namespace {

// `item` written `count` times, built by doubling (a few appends, even unoptimised).
std::string repeated(const std::string& item, size_t count) {
  std::string text;
  std::string power = item;
  for (; count > 0; count /= 2, power += power)
    if (count % 2 == 1) text += power;
  return text;
}

Choreography randomDance(int n, int frames, Motion motion, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(0, 400);
  Choreography c;
  for (int i = 0; i < n; ++i) {
    c.start.emplace_back(coordinate(random), coordinate(random));
    c.end.emplace_back(coordinate(random), coordinate(random));
  }
  c.settings.frames = frames;
  c.settings.motion = motion;
  c.settings.maxPasses = 4;
  return c;
}

}  // namespace

TEST_CASE("estimateSolveCost's bytes bound steady()'s peak, within 1.5 times it") {
  struct Case {
    int dancers, frames;
    Motion motion;
    bool pinsAndFormations;
  };
  const Case cases[] = {{1, 1, Motion::Samba, false},     {3, 1, Motion::Sam, false},
                        {10, 30, Motion::Samba, false},   {200, 30, Motion::Samba, false},
                        {40, 400, Motion::Samba, false},  {1000, 4, Motion::Samba, false},
                        {200, 30, Motion::Lisama, false}, {200, 30, Motion::Linear, false},
                        {60, 40, Motion::Samba, true},    {60, 40, Motion::Lisama, true}};
  for (const Case& test : cases) {
    Choreography c = randomDance(test.dancers, test.frames, test.motion, 3);
    if (test.pinsAndFormations) {
      c.formations.push_back({0.3, c.end});
      c.pins.push_back({0, 0.55, Point(200, 200)});
      c.pins.push_back({1, 0.551, Point(100, 200)});
    }
    // One thread, as the estimate (and the counters above are not shared between threads).
    const SolveCost cost = estimateSolveCost(c);
    const double peak = static_cast<double>(peakOf([&] { steady(c, 1); }));
    CAPTURE(test.dancers);
    CAPTURE(test.frames);
    CAPTURE(static_cast<int>(test.motion));
    CHECK(cost.bytes >= peak);
    CHECK(cost.bytes <= 1.5 * peak + 8192);
  }
}

TEST_CASE("estimateSolveCost's bytes bound a crowd's peak, within 1.5 times it") {
  // Crowds at the bench's density: the grid's lists, and the lists kept from pass to pass.
  for (const bool turned : {true, false}) {
    Choreography c = crowd(1000, turned, 3);
    if (!turned) c.settings.maxPasses = 40;
    const SolveCost cost = estimateSolveCost(c);
    const double peak = static_cast<double>(peakOf([&] { steady(c, 1); }));
    CAPTURE(turned);
    CHECK(cost.bytes >= peak);
    CHECK(cost.bytes <= 1.5 * peak + 8192);
  }
}

TEST_CASE("an input over the limits is refused holding little memory") {
  // 5 million dancers (about 30 MiB of text): refused at the 10,001st, about 0.5 MiB read.
  const std::string start = "{\"start\": [[0,0]" + repeated(",[0,0]", 4999999) + "], \"end\": []}";
  std::string error;
  size_t peak = peakOf([&] { error = parseChoreography(start).error; });
  CHECK(error == "start: at most 10000 dancers");
  CHECK(peak < (size_t{4} << 20));

  // 10,000 dancers and 2001 frames: refused by validation before a frame is allocated (a solve of
  // 2000 frames would hold 1.2 GiB).
  const std::string points = "[[0,0]" + repeated(",[0,0]", 9999) + "]";
  const std::string longDance =
      "{\"start\": " + points + ", \"end\": " + points + ", \"settings\": {\"frames\": 2001}}";
  peak = peakOf([&] { error = parseChoreography(longDance).error; });
  CHECK(error == "settings.frames: must be 1..2000");
  CHECK(peak < (size_t{4} << 20));

  // A field the format does not have, holding 30 MiB of numbers: refused at its name.
  const std::string unknown =
      "{\"start\": [[0,0]], \"end\": [[0,0]], \"notes\": [0" + repeated(",0", 9999999) + "]}";
  peak = peakOf([&] { error = parseChoreography(unknown).error; });
  CHECK(error == "input: unknown field \"notes\"");
  CHECK(peak < (size_t{1} << 20));

  // A result's frames are not built when it is read as a choreography.
  const std::string result =
      "{\"start\": [[0,0]], \"end\": [[0,0]], \"frames\": [[[0,0]]" + repeated(",[[0,0]]", 1999999) + "]}";
  peak = peakOf([&] { error = parseChoreography(result).error; });
  CHECK(error == "");
  CHECK(peak < (size_t{1} << 20));

  // 200,000 frames for a steadiness measurement: refused at the 12,103rd, holding the 12,102 before
  // it (about 2 MiB for frames of one point).
  const std::string frames = "{\"frames\": [[[0,0]]" + repeated(",[[0,0]]", 199999) + "]}";
  peak = peakOf([&] { error = parseFrames(frames).error; });
  CHECK(error == "frames: at most 12102 frames");
  CHECK(peak < (size_t{4} << 20));
}
