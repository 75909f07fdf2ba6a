// SPDX-License-Identifier: MIT
// frames.h: the discretised choreography that SAMBA steadies, before and during its passes.
//
// positions[k] is the formation (n points) at times[k] (frame 0 at 0, the last at 1, see
// timeline.h). A sample (frame k, dancer i) is held when the choreography fixes it: every sample of
// the first and last frames and of a key formation's frame, and each pin's. Each transition between
// two held formations turns one way as a whole (sense[k] for its frames, lisama.h's groupSense);
// formationBefore[k] and formationAfter[k] are the held formations' frames around frame k.
//
// initialFrames builds the frames before any pass: each transition by the choreography's motion
// (motions.h; LISAMA's first pass for lisama and samba), then every pinned dancer's path bent
// through its pins (pins.h). A straight dancer (Dancer::straight) is put on straight lines at
// constant speed between its held places and pins instead, and every sample of it is held: the
// passes steady the others around it and leave it on its lines.
#pragma once

#include "model/choreography.h"
#include "solver/continuous_prediction.h"

#include <vector>

namespace samba {

struct Frames {
  std::vector<Formation> positions;
  std::vector<double> times;
  std::vector<char> held;  // frame-major, one per sample
  int dancers = 0;
  std::vector<int> sense;
  std::vector<int> formationBefore, formationAfter;
  // frame-major, one per sample (empty when no dancer has a held place between its first and last):
  // at a key formation's or a pin's sample, how fully the dancer's path is held to pass the place as
  // one steady motion ((K) of anchored.h), from 0 to 1: 1 where its straight lines into the place and
  // out of it turn by up to 120 degrees, 0 from 150 degrees on (tuning.h), 1 for a dancer that
  // stands; 0 at every other sample.
  std::vector<double> through;
  // frame-major, beside through: at such a sample, the time u between the samples beside it at which
  // (K) predicts the place, h_in s_in / (h_in s_in + h_out s_out), h the frame intervals into the
  // place and out of it and s the dancer's speeds there: at a key formation those of its steady
  // motions on either side (the first pass's steps before they are made C1), at a pin those of its
  // straight lines from the knot before and to the knot after. The frames' own fraction where the
  // two speeds agree, and, smoothly, where both are under kThroughStill radii per unit time.
  std::vector<double> pace;

  int last() const { return static_cast<int>(positions.size()) - 1; }
  bool isHeld(int frame, int dancer) const { return held[frame * dancers + dancer] != 0; }
};

// firstPass: how LISAMA's first pass predicts (lisama.h).
Frames initialFrames(const Choreography& choreography, Motion motion,
                     Prediction firstPass = Prediction::Continuous);

}  // namespace samba
