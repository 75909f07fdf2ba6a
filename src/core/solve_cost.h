// solve_cost.h: what solving a choreography will take, known before solving it, so that a caller can
// refuse or confirm a large dance instead of running out of memory or time.
//
// estimateSolveCost(c), for a choreography that passed checkChoreography (validation.h), returns:
//   frames             the frames of the result: f + 2, and one more for each pin or key formation time
//                      that found its nearest frame taken (timeline.h); exact.
//   bytes              the most memory steady() (samba.h) holds at once, result included: an upper
//                      estimate (tests/memory measures it within 1.5x). SAMBA keeps four copies of the
//                      frames (the frames, the best seen, the moves, the predictions), the other motions
//                      two, 16 bytes a point. A caller that copies the result (a text writer, the
//                      WebAssembly bindings) needs its copies on top.
//   pairsBeforePasses  dancer pairs weighed by the kernel (eq. 3) before any SAMBA pass: the first pass
//                      (n^2 per transition between held formations, lisama and samba only) and the
//                      steadiness error of the frames (n^2 per intermediate frame, every motion).
//   pairsPerPass       pairs weighed by each further SAMBA pass, at most: a prediction and the error,
//                      each n^2 per intermediate frame (a spread-1 pass reuses the error's predictions
//                      and weighs half as many). 0 for the other motions.
//   passCap            further passes at most: settings.maxPasses - 1 for samba, else 0.
// Time grows with the pairs: 8 to 22 ns a pair natively on the project's busy 2-core machine
// (docs/benchmarks.md), so an upper bound of the time is (pairsBeforePasses + passCap *
// pairsPerPass) times that; SAMBA usually stops long before its cap. Numbers are doubles (exact
// below 2^53, far above any valid input's).
#pragma once

#include "choreography.h"

namespace samba {

struct SolveCost {
  double frames = 0;
  double bytes = 0;
  double pairsBeforePasses = 0;
  double pairsPerPass = 0;
  double passCap = 0;
};

SolveCost estimateSolveCost(const Choreography& choreography);

}  // namespace samba
