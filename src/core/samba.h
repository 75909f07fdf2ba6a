// samba.h: the solver entry point: computes a choreography's frames with its settings.motion.
//
// Input: a choreography that passed checkChoreography (validation.h). Output: a Result (choreography.h)
// with f + 2 frames, frame 0 == start and frame f + 1 == end bit for bit. LINEAR, DYNAMIC, SPIRAL and
// SAM are closed-form motions (motions.h) and run no pass; LISAMA is SAMBA's first pass alone; SAMBA
// runs the first pass and then Algorithm 1 of the paper (section 5) until no dancer moves by more than
// tolerance * stage size in a pass, or maxPasses passes have run, and returns the best (least
// steadiness error) choreography its passes reached; a pass that raises the error more than
// hundredfold is undone and the step halved (samba.cpp).
#pragma once

#include "choreography.h"

namespace samba {

Result steady(const Choreography& choreography);

}  // namespace samba
