// SPDX-License-Identifier: MIT
#include "model/stage.h"

#include "model/validation.h"
#include "solver/containment.h"

#include <algorithm>
#include <cmath>

namespace samba {

Stage fittedStage(const Choreography& c) {
  const HeldBox box = heldBox(c);
  const double left = box.low.x(), right = box.high.x(), top = box.low.y(), bottom = box.high.y();

  Stage stage;
  stage.scale = kFittedScale;
  // In metres, a metre to spare on each side, rounded out to whole metres.
  const double x0 = std::floor(left / kFittedScale - 1), x1 = std::ceil(right / kFittedScale + 1);
  const double y0 = std::floor(top / kFittedScale - 1), y1 = std::ceil(bottom / kFittedScale + 1);
  stage.corner = Point(x0 * kFittedScale, y0 * kFittedScale);
  stage.width = std::min(std::max(x1 - x0, 2.0), kMaxStageSize);
  stage.depth = std::min(std::max(y1 - y0, 2.0), kMaxStageSize);
  return stage;
}

}  // namespace samba
