// SPDX-License-Identifier: MIT
// algorithm1.h: the passes of the paper's Algorithm 1 (section 5), as the paper writes them.
//
// Each pass visits the intermediate frames b in order; every dancer's sample of frame b is predicted
// by the paper's LISAMA (lisama.h, paperPredictionFactor) from frames a = b - d and c = b + d (never
// across a key formation), weights from frame b, frames before b already moved in this pass, and then
// moves by `step` of the way towards its prediction; held samples stay. The spread d starts at
// `spread` and, on the halving schedule, halves after every pass down to 1. The passes stop once a
// pass at the final spread leaves a steadiness error (steadiness.h) of at most tolerance * size^2 (the
// paper's error threshold), or after maxPasses passes in all (counting the first pass).
// frames.positions holds the result; history[p] is the steadiness error after pass p + 1.
//
// This is the paper's behaviour, kept to compare with (its figure 6): it is not what SAMBA Studio
// returns by default (anchored.h), as it depends on where the threshold happens to stop it, swings
// lines beside circles between loops on small edits and diverges on some formations
// (docs/history.md).
#pragma once

#include "solver/frames.h"

#include <vector>

namespace samba {

struct PaperPasses {
  int passes = 1;
  std::vector<double> history;
};

// onPass is told each entry of history as it is made.
PaperPasses runAlgorithm1(Frames& frames, const Settings& settings, double size,
                          const PassObserver& onPass = {});

}  // namespace samba
