// SPDX-License-Identifier: MIT
// samba.h: the solver entry point: computes a choreography's frames with its settings.motion.
//
// Input: a choreography that passed checkChoreography (validation.h). Output: a Result (choreography.h)
// with a frame at every time of timeline.h (f + 2 frames unless pins or key formations add some),
// the first == start and the last == end bit for bit, and each key formation and pin met exactly at
// its time. Each transition between held formations (start, key formations, end) follows the motion:
// LINEAR, DYNAMIC, SPIRAL and SAM are closed-form (motions.h) and run no pass; LISAMA is SAMBA's
// first pass alone (maxPasses 0: linear motion). Pinned dancers are then bent through their pins
// (pins.h). SAMBA goes on from there with settings.solver: by default the solution of the anchored
// steadiness problem (anchored.h, docs/solver.md), converged until no sample moves by more than
// tolerance * size in a pass; or the paper's Algorithm 1 (algorithm1.h), stopped at the paper's error
// threshold tolerance * size^2. size is the diameter of the circle about the centroid of the start
// and end points that holds them all, so a scaled or turned input stops at the same pass.
// `error` is the paper's steadiness error of the frames returned (steadiness.h).
#pragma once

#include "model/choreography.h"

namespace samba {

// threads: how many share the passes (0: one for a small dance, else the machine's cores, parallel.h
// threadsFor); the same bits for any number. onPass (frames.h) is told each entry of history as the
// passes make it (the converged last pass's entry is made after them, and comes only with the result).
Result steady(const Choreography& choreography, int threads = 0, const PassObserver& onPass = {});

// The diameter of the circle about the centroid of the start and end points that holds them all.
double stageSize(const Formation& start, const Formation& end);

}  // namespace samba
