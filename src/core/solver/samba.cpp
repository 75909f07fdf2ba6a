// SPDX-License-Identifier: MIT
#include "solver/samba.h"

#include "paper/algorithm1.h"
#include "paper/steadiness.h"
#include "solver/anchored.h"
#include "solver/containment.h"
#include "solver/frames.h"
#include "solver/separation.h"

#include <algorithm>

namespace samba {

double stageSize(const Formation& start, const Formation& end) {
  Point centroid = Point::Zero();
  for (const Formation* formation : {&start, &end})
    for (const Point& p : *formation) centroid += p;
  centroid /= static_cast<double>(start.size() + end.size());
  double farthest = 0;
  for (const Formation* formation : {&start, &end})
    for (const Point& p : *formation) farthest = std::max(farthest, (p - centroid).norm());
  return 2 * farthest;
}

Result steady(const Choreography& choreography, int threads, const PassObserver& onPass) {
  const Settings& s = choreography.settings;
  const bool passes = s.motion == Motion::Lisama || s.motion == Motion::Samba;
  const bool paper = s.motion == Motion::Samba && s.solver == Solver::Paper;
  Frames frames = initialFrames(choreography, passes && s.maxPasses == 0 ? Motion::Linear : s.motion,
                                paper ? Prediction::Paper : Prediction::Continuous);
  Result result;
  if (passes && s.maxPasses > 0) {
    result.passes = 1;
    if (s.motion == Motion::Samba) {
      const double size = stageSize(choreography.start, choreography.end);
      if (paper) {
        PaperPasses run = runAlgorithm1(frames, s, size, onPass);
        result.passes = run.passes;
        result.history = std::move(run.history);
      } else {
        AnchoredSolve solve = solveAnchored(frames, s.radius, s.tolerance, s.maxPasses, size, threads, onPass);
        result.passes = solve.passes;
        result.history = std::move(solve.history);
        result.threads = solve.threads;
        contain(heldBox(choreography), frames.positions);
        if (s.apart) {
          const Frames straight = initialFrames(choreography, Motion::Linear);
          keepApart(choreography, straight.positions, frames.times, frames.positions);
        }
      }
    }
  }
  result.error = steadinessError(frames.positions, frames.times, s.radius, threads);
  if (result.passes > 0 && static_cast<int>(result.history.size()) < result.passes)
    result.history.push_back(result.error);
  result.frames = std::move(frames.positions);
  result.times = std::move(frames.times);
  return result;
}

}  // namespace samba
