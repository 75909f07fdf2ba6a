#include "solve_cost.h"

#include "timeline.h"

namespace samba {
namespace {

// Bytes of the bookkeeping around the frames, as samba.cpp allocates it: per frame a formation's own
// header and allocation overhead, its time, held formations before and after (8 bytes each, with
// room for the allocator's rounding); per dancer the neighbour search's scratch and the pins' lists;
// and a fixed part for the small vectors of a solve.
constexpr double kPerFrame = 32 + 3 * 8;
constexpr double kPerDancer = 64;
constexpr double kFixed = 4096;

}  // namespace

SolveCost estimateSolveCost(const Choreography& c) {
  const Settings& s = c.settings;
  const double n = static_cast<double>(c.start.size());
  const double frames = static_cast<double>(buildTimeline(c).times.size());
  const double intermediate = frames - 2;
  const bool firstPass = s.motion == Motion::Lisama || s.motion == Motion::Samba;
  const bool passes = s.motion == Motion::Samba && s.maxPasses > 1;
  const bool sambaCopies = s.motion == Motion::Samba && s.maxPasses > 0;

  SolveCost cost;
  cost.frames = frames;
  const double copies = sambaCopies ? 4 : 2;
  // Each copy of the frames, plus one byte per sample saying whether it is held.
  cost.bytes = copies * frames * (n * sizeof(Point) + kPerFrame) + frames * n + n * kPerDancer + kFixed;
  const double transitions = static_cast<double>(c.formations.size()) + 1;
  cost.pairsBeforePasses =
      (firstPass && s.maxPasses > 0 ? transitions * n * n : 0) + intermediate * n * n;
  cost.pairsPerPass = passes ? 2 * intermediate * n * n : 0;
  cost.passCap = passes ? s.maxPasses - 1 : 0;
  return cost;
}

}  // namespace samba
