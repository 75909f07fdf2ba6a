// SPDX-License-Identifier: MIT
#include "solver/containment.h"

#include "solver/tuning.h"

#include <algorithm>

namespace samba {
namespace {

Point nearestInBox(const HeldBox& box, const Point& p) { return p.cwiseMax(box.low).cwiseMin(box.high); }

}  // namespace

HeldBox heldBox(const Choreography& c) {
  HeldBox box{c.start[0], c.start[0]};
  auto add = [&box](const Point& p) {
    box.low = box.low.cwiseMin(p);
    box.high = box.high.cwiseMax(p);
  };
  for (const Point& p : c.start) add(p);
  for (const Point& p : c.end) add(p);
  for (const KeyFormation& formation : c.formations)
    for (const Point& p : formation.at) add(p);
  for (const Pin& pin : c.pins) add(pin.at);
  return box;
}

long contain(const HeldBox& box, std::vector<Formation>& frames) {
  const double size = box.diagonal();
  const double onset = kContainmentOnset * size, width = (kContainmentLimit - kContainmentOnset) * size;
  long moved = 0;
  for (Formation& formation : frames)
    for (Point& p : formation) {
      const Point nearest = nearestInBox(box, p);
      const double distance = (p - nearest).norm();
      if (!(distance > onset)) continue;
      // f(d) with s / (1 + s) written so that places on one spot (D = 0) give the spot, not 0 / 0.
      const double beyond = distance - onset;
      p = nearest + (onset + width * beyond / (width + beyond)) / distance * (p - nearest);
      ++moved;
    }
  return moved;
}

double farthestOutside(const HeldBox& box, const std::vector<Formation>& frames) {
  double farthest = 0;
  for (const Formation& formation : frames)
    for (const Point& p : formation) farthest = std::max(farthest, (p - nearestInBox(box, p)).norm());
  const double size = box.diagonal();
  return size > 0 ? farthest / size : farthest;
}

}  // namespace samba
