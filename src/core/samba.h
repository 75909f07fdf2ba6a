// samba.h: the solver entry point: computes a choreography's frames with its settings.motion.
//
// Input: a choreography that passed checkChoreography (validation.h). Output: a Result (choreography.h)
// with a frame at every time of timeline.h (f + 2 frames unless pins or key formations add some),
// the first == start and the last == end bit for bit, and each key formation and pin met exactly at
// its time. Each transition between held formations (start, key formations, end) follows the motion:
// LINEAR, DYNAMIC, SPIRAL and SAM are closed-form (motions.h) and run no pass; LISAMA is SAMBA's
// first pass alone. Pinned dancers are then bent through their pins (pins.h). SAMBA goes on with the
// passes of Algorithm 1 of the paper (section 5), held samples staying put, until the steadiness
// error is at most tolerance * size^2 (the paper's error threshold; size is the diameter of the
// circle about the centroid of the start and end points that holds them all), no dancer moves by
// more than tolerance * size in a pass, or maxPasses passes have run (a dance with pins or key
// formations also stops after 50 passes without a better choreography), and returns the best (least
// steadiness error) choreography its passes reached. Where it departs from Algorithm 1 (samba.cpp,
// measured in docs/benchmarks.md): every frame of a pass is predicted from the same choreography
// before any moves (so the spread-1 predictions are the steadiness error's own, computed once);
// a pass adds half of each sample's previous move (momentum); a window never reaches across a key
// formation; a held sample's neighbours move by its misprediction; a prediction strays at most
// 0.29 of the chord from the chord point; and a pass that raises the error more than a hundredfold
// is undone and the step halved.
#pragma once

#include "choreography.h"

namespace samba {

Result steady(const Choreography& choreography);

}  // namespace samba
