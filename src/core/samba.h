// samba.h: the solver entry point: computes a choreography's frames with its settings.motion.
//
// Input: a choreography that passed checkChoreography (validation.h). Output: a Result (choreography.h)
// with a frame at every time of timeline.h (f + 2 frames unless pins or key formations add some),
// the first == start and the last == end bit for bit, and each key formation and pin met exactly at
// its time. Each transition between held formations (start, key formations, end) follows the motion:
// LINEAR, DYNAMIC, SPIRAL and SAM are closed-form (motions.h) and run no pass; LISAMA is SAMBA's
// first pass alone. Pinned dancers are then bent through their pins (pins.h). SAMBA goes on with
// Algorithm 1 of the paper (section 5), held samples staying put, until no dancer moves by more than
// tolerance * stage size in a pass or maxPasses passes have run, and returns the best (least
// steadiness error) choreography its passes reached; a pass that raises the error more than a
// hundredfold is undone and the step halved (samba.cpp).
#pragma once

#include "choreography.h"

namespace samba {

Result steady(const Choreography& choreography);

}  // namespace samba
