// SPDX-License-Identifier: MIT
#include "solver/solve_cost.h"

#include "model/timeline.h"
#include "solver/reused_neighbours.h"

#include <algorithm>

namespace samba {
namespace {

// Bytes of the bookkeeping around the frames, as samba.cpp allocates it: per frame a formation's own
// header and allocation overhead, its time, held formations before and after (8 bytes each, with
// room for the allocator's rounding); per dancer the neighbour search's scratch and the pins' lists;
// and a fixed part for the small vectors of a solve.
constexpr double kPerFrame = 32 + 3 * 8;
constexpr double kPerDancer = 64;
constexpr double kFixed = 4096;

// The steady solver (anchored.cpp) holds 20 copies of the frames: the frames and the first pass, the
// fitted factors (two points' worth), the unknowns, their images and the next iterate, Anderson's
// 5 + 5 differences and the last iterate and image, and the result; per sample whether it is held
// and the passing stiffness of its pull, per dancer the travel stiffness; per worker a path, its
// band and the neighbour grid's cells and lists.
constexpr double kSteadyCopies = 20;
constexpr double kSteadyWorkerPerFrame = 64;
constexpr double kSteadyWorkerPerDancer = 80;
// A neighbour listed by FormationNeighbours while it lists them (formation_neighbours.h).
constexpr double kListedBytes = 24;

// Ordered pairs (i, j), i itself included, within r of each other in a formation: the kernel's work
// for one frame like it.
double pairsWithin(const Formation& formation, double radius) {
  NeighbourGrid grid;
  grid.build(formation, radius);
  Neighbours neighbours;
  double pairs = 0;
  for (int i = 0; i < static_cast<int>(formation.size()); ++i) {
    grid.find(i, neighbours);
    pairs += neighbours.count;
  }
  return pairs;
}

}  // namespace

SolveCost estimateSolveCost(const Choreography& c) {
  const Settings& s = c.settings;
  const double n = static_cast<double>(c.start.size());
  const double frames = static_cast<double>(buildTimeline(c).times.size());
  const double intermediate = frames - 2;
  const bool firstPass = s.motion == Motion::Lisama || s.motion == Motion::Samba;
  const bool passes = s.motion == Motion::Samba && s.maxPasses > 1;
  const bool sambaCopies = s.motion == Motion::Samba && s.maxPasses > 0;
  const bool anchored = sambaCopies && s.solver == Solver::Steady;

  SolveCost cost;
  cost.frames = frames;
  const double copies = sambaCopies ? 4 : 2;
  // Each copy of the frames, plus one byte per sample saying whether it is held.
  cost.bytes = copies * frames * (n * sizeof(Point) + kPerFrame) + frames * n + n * kPerDancer + kFixed;
  if (anchored) {
    // One worker: the figure is the same for every build (WebAssembly has one thread); each further
    // thread holds another path, band and grid, a few kilobytes beside the frames.
    cost.bytes = kSteadyCopies * frames * (n * sizeof(Point) + kPerFrame) + frames * n * (1 + sizeof(double)) +
                 n * (kPerDancer + sizeof(double)) + frames * kSteadyWorkerPerFrame +
                 n * kSteadyWorkerPerDancer + kFixed;
  }
  // With key formations or pins, how fully each held place is passed as one motion and at what pace
  // (frames.h), two doubles per sample, and the steady solver's wider band ((K), anchored.h): six
  // more diagonals of a path's two rows per frame.
  if (!c.formations.empty() || !c.pins.empty()) {
    cost.bytes += 2 * frames * n * sizeof(double);
    if (anchored) cost.bytes += frames * 2 * 6 * sizeof(double);
  }
  // Every motion's fits (its steadiness error at least) may keep a small formation's lists of every
  // dancer (formation_neighbours.h).
  if (n <= kPairTableDancers) cost.bytes += n * n * (sizeof(int) + sizeof(double)) + n * sizeof(int);
  // The kernel weighs only dancers within r (neighbours.h): the pairs of a frame are taken as the
  // most of the held formations' and of the halfway formation's, where a crowd that shrinks is
  // densest.
  Formation halfway(c.start.size());
  for (size_t i = 0; i < c.start.size(); ++i) halfway[i] = (c.start[i] + c.end[i]) / 2;
  auto mostPairs = [&](double radius) {
    double pairs = std::max({pairsWithin(c.start, radius), pairsWithin(c.end, radius), pairsWithin(halfway, radius)});
    for (const KeyFormation& formation : c.formations) pairs = std::max(pairs, pairsWithin(formation.at, radius));
    return pairs;
  };
  const double framePairs = mostPairs(s.radius);
  if (anchored && n > kPairTableDancers) {
    // The lists kept from pass to pass (neighbours.h ReusedNeighbours) where the candidates are not
    // too many: each intermediate frame's places and candidates, and the one worker's lists of them
    // while they are listed.
    const double candidates = mostPairs((1 + kSkin) * s.radius);
    if (candidates <= kMostReusedPerDancer * n)
      cost.bytes += intermediate * (n * (sizeof(Point) + sizeof(int)) + candidates * sizeof(int)) +
                    candidates * kListedBytes;
  }
  const double transitions = static_cast<double>(c.formations.size()) + 1;
  cost.pairsBeforePasses =
      (firstPass && s.maxPasses > 0 ? transitions * framePairs : 0) + intermediate * framePairs;
  cost.pairsPerPass = passes ? (anchored ? 1 : 2) * intermediate * framePairs : 0;
  cost.passCap = passes ? s.maxPasses - 1 : 0;
  return cost;
}

}  // namespace samba
