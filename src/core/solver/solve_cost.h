// SPDX-License-Identifier: MIT
// solve_cost.h: what solving a choreography will take, known before solving it, so that a caller can
// refuse or confirm a large dance instead of running out of memory or time.
//
// estimateSolveCost(c), for a choreography that passed checkChoreography (validation.h), returns:
//   frames             the frames of the result: f + 2, and one more for each pin or key formation time
//                      that found its nearest frame taken (timeline.h); exact.
//   bytes              the most memory steady() (samba.h) holds at once on one thread, result
//                      included (each further thread adds about 80 bytes a dancer, and 12 n
//                      more for n of at most 64 dancers on a small stage): an upper
//                      estimate (tests/memory measures it within 1.5x). The steady solver keeps 20
//                      copies of the frames (solve_cost.cpp lists them), the paper's Algorithm 1
//                      four, the other motions two, 16 bytes a point. A caller that copies the result
//                      (a text writer, the WebAssembly bindings) needs its copies on top.
//   pairsBeforePasses  dancer pairs weighed by the kernel (eq. 3) before any SAMBA pass: the first pass
//                      (a frame's pairs per transition between held formations, lisama and samba only)
//                      and the steadiness error of the frames (a frame's pairs per intermediate frame,
//                      every motion). A frame's pairs are those within r of each other (the kernel is
//                      zero beyond), taken as the most of the held formations' and the halfway one's:
//                      an estimate, n^2 at most.
//   pairsPerPass       pairs weighed by each further SAMBA pass: the steady solver's fits, whose sums
//                      are also the error, a frame's pairs per intermediate frame; the paper's passes a
//                      prediction and the error, twice that. 0 for the other motions.
//   passCap            further passes at most: settings.maxPasses - 1 for samba, else 0.
// Time grows with the pairs: 8 to 22 ns a pair natively on the project's busy 2-core machine
// (docs/history.md), so an upper bound of the time is (pairsBeforePasses + passCap *
// pairsPerPass) times that; SAMBA usually stops long before its cap. Numbers are doubles (exact
// below 2^53, far above any valid input's).
#pragma once

#include "model/choreography.h"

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
