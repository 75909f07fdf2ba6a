#include "stage.h"

#include "validation.h"

#include <algorithm>
#include <cmath>

namespace samba {

Stage fittedStage(const Choreography& c) {
  double left = c.start[0].x(), right = left, top = c.start[0].y(), bottom = top;
  auto include = [&](const Point& p) {
    left = std::min(left, p.x()), right = std::max(right, p.x());
    top = std::min(top, p.y()), bottom = std::max(bottom, p.y());
  };
  for (const Point& p : c.start) include(p);
  for (const Point& p : c.end) include(p);
  for (const KeyFormation& formation : c.formations)
    for (const Point& p : formation.at) include(p);
  for (const Pin& pin : c.pins) include(pin.at);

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
