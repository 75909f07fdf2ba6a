// SPDX-License-Identifier: MIT
// containment.h: keeps a choreography on its stage. The paper's motions can swing far outside the
// places a choreographer gave: two dancers whose pair turns by nearly a half turn while it grows
// spiral out by up to half their distance (the exact SPIRAL), and a group whose fits come near a
// half turn does the same. SAMBA Studio's result stays within a quarter of the held places' size of
// the box that holds them.
//
// Inputs: the held places (start, end, key formations and pins; any number >= 1 of points) and the
// frames (any number of formations). Let B be the box of the held places, square to the axes as the
// stage is to its audience (stage.h), D its diagonal and d(p) the distance from p to B. contain moves
// each sample p with d(p) > a = 0.2 D straight towards its nearest point b(p) of B, to the distance
//     f(d) = a + w s / (1 + s),  s = (d - a) / w,  w = 0.05 D,
// so that every sample ends within a + w = D / 4 of B. f is the identity up to a and has slope 1
// there, so the map is continuous with its first derivative, and it leaves untouched (bit for bit)
// every sample within a of B: every held sample, and every choreography that keeps near its places.
// A scaled or moved choreography is contained the same way; a turned one meets a different box, so
// where the map moves samples, turning the input does not simply turn the output. It uses no
// elementary function beyond the square root, so it gives the same bits in every build.
//
// contain returns how many samples it moved. farthestOutside is how far outside B the farthest
// sample of frames lies, in units of D (the distance itself when D = 0; 0 when all are inside).
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

struct HeldBox {
  Point low, high;
  double diagonal() const { return (high - low).norm(); }
};

// The box of c's start, end, key formations and pins (also the box fittedStage grows, stage.h).
HeldBox heldBox(const Choreography& c);

long contain(const HeldBox& box, std::vector<Formation>& frames);

double farthestOutside(const HeldBox& box, const std::vector<Formation>& frames);

}  // namespace samba
