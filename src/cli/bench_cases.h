// bench_cases.h: the choreographies `samba-choreo bench` times, built the same way on every platform.
//
// Every case is n dancers on a 400 x 400 stage (coordinates in [0, 400]) with 30 intermediate frames,
// radius 150 and the other settings at their defaults (SAMBA, halving spread from 8, step 0.5,
// tolerance 1e-6, at most 1000 passes); links are the default chain.
//   "line-circle": dancer i from evenly spaced on the horizontal line y = 200, x in [40, 360], to
//                  evenly spaced on the circle of radius 150 about (200, 200), at angle 2 pi i / n.
//   "random":      start and end drawn uniformly on the stage from std::mt19937_64 seeded with
//                  kBenchSeed (all n start points, then all n end points, x before y).
// The circle uses the core's own sin and cos (core/elementary.h; glibc's and Emscripten's differ in
// the last bit), so the native and the WebAssembly builds time bit-identical inputs. No timing and no
// I/O here: the caller runs and times the cases.
#pragma once

#include "core/choreography.h"

#include <cstdint>
#include <string>
#include <vector>

namespace samba {

constexpr std::uint64_t kBenchSeed = 20120101;

struct BenchCase {
  std::string name;  // "line-circle" or "random"
  Choreography choreography;
};

// Maps 64 random bits to [0, 1) with the top 53 bits, the same on every platform (unlike
// std::uniform_real_distribution, whose algorithm the standard leaves open).
double unitInterval(std::uint64_t bits);


// Dances through key formations, for the turn measurement of `samba-choreo bench formations`:
//   "line-circle-v": n dancers from a line (y = 400) to the circle (t = 0.5) to a V above the stage
//                    (y from -200 to -120), 30 frames.
//   "random-3":      n dancers through three random key formations (t = 0.25, 0.5, 0.75).
std::vector<BenchCase> formationDances();

Choreography lineToCircle(int dancers);
Choreography randomPair(int dancers, std::uint64_t seed);

// The cases in the order bench prints them: for 10, 30, 100 and 300 dancers, line-circle then random.
std::vector<BenchCase> benchCases();

}  // namespace samba
