#include "samba.h"

#include "lisama.h"
#include "motions.h"
#include "steadiness.h"

#include <algorithm>
#include <cmath>

namespace samba {

namespace {

// A prediction strays from the chord point (1 - u) aP + u cP by at most this fraction of the chord
// |cP - aP|: a trust region that keeps an ill-posed fit from throwing a dancer off (a steady arc over
// the interval stays inside it for turns up to about 120 degrees between frames a and c).
constexpr double kDeviation = 0.29;

// Normal passes raise the error for a while (fourfold undid them, measured: the error stalled 3 to
// 30 times higher); divergence raises it by orders of magnitude.
constexpr double kGrowth = 100;

// The larger side of the bounding box of start and end: the scale of the stopping tolerance.
double stageSize(const Formation& start, const Formation& end) {
  Point lo = start[0], hi = start[0];
  for (const Formation* formation : {&start, &end}) {
    for (const Point& p : *formation) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return (hi - lo).maxCoeff();
}

// One pass of Algorithm 1 with spread d: frames are updated in order, each from its neighbours at
// distance d (the earlier one already updated in this pass). Returns the largest move of a dancer.
double steadyingPass(std::vector<Formation>& frames, int spread, double radius, double step) {
  const int last = static_cast<int>(frames.size()) - 1;
  const int n = static_cast<int>(frames[0].size());
  Formation targets(n);
  double largestMove = 0;
  for (int b = 1; b < last; ++b) {
    const int a = std::max(0, b - spread), c = std::min(last, b + spread);
    const double u = static_cast<double>(b - a) / (c - a);
    for (int i = 0; i < n; ++i) {
      const LocalFit fit = fitLocal(frames[a], frames[b], frames[c], i, radius);
      const Point& pa = frames[a][i];
      const Point& pc = frames[c][i];
      Point q = predict(fit, pa, pc, u);
      const Point chordPoint = (1 - u) * pa + u * pc;
      const double limit = kDeviation * (pc - pa).norm();
      const double deviation = (q - chordPoint).norm();
      if (deviation > limit) q = chordPoint + (q - chordPoint) * (limit / deviation);
      targets[i] = q;
    }
    for (int i = 0; i < n; ++i) {
      const Point move = step * (targets[i] - frames[b][i]);
      frames[b][i] += move;
      largestMove = std::max(largestMove, move.norm());
    }
  }
  return largestMove;
}

Result sambaMotion(const Choreography& choreography) {
  const Settings& s = choreography.settings;
  Result result;
  if (s.maxPasses == 0) {
    result.frames = linearMotion(choreography.start, choreography.end, s.frames);
    result.error = steadinessError(result.frames, s.radius);
    return result;
  }
  result.frames = firstPassMotion(choreography.start, choreography.end, s.frames, s.radius);
  result.passes = 1;
  result.history.push_back(steadinessError(result.frames, s.radius));
  result.error = result.history.back();
  if (s.motion == Motion::Samba) {
    const double tolerance = s.tolerance * stageSize(choreography.start, choreography.end);
    // A safeguard the paper lacks: a pass that leaves the error above kGrowth times the best seen is
    // undone and the step halved, and the result is the best choreography seen, so no setting can
    // make SAMBA diverge (step 1 on a line to a circle reached 1e22 without it).
    std::vector<Formation> best = result.frames;
    double step = s.step;
    int spread = s.spread;
    while (result.passes < s.maxPasses) {
      const double largestMove = steadyingPass(result.frames, spread, s.radius, step);
      ++result.passes;
      double error = steadinessError(result.frames, s.radius);
      if (error <= result.error) {
        best = result.frames;
        result.error = error;
      } else if (!(error <= kGrowth * result.error)) {
        result.frames = best;
        error = result.error;
        step /= 2;
      }
      result.history.push_back(error);
      const bool spreadSettled = s.schedule == Schedule::Fixed || spread == 1;
      if (spreadSettled && largestMove <= tolerance) break;
      if (s.schedule == Schedule::Halving) spread = std::max(1, spread / 2);
    }
    result.frames = std::move(best);
  }
  return result;
}

}  // namespace

Result steady(const Choreography& choreography) {
  const Settings& s = choreography.settings;
  const Formation& start = choreography.start;
  const Formation& end = choreography.end;
  Result result;
  switch (s.motion) {
    case Motion::Linear: result.frames = linearMotion(start, end, s.frames); break;
    case Motion::Dynamic: result.frames = dynamicMotion(start, end, s.frames); break;
    case Motion::Spiral: result.frames = spiralMotion(start, end, s.frames, s.radius); break;
    case Motion::Sam: result.frames = samMotion(start, end, s.frames, s.radius); break;
    case Motion::Lisama:
    case Motion::Samba: return sambaMotion(choreography);
  }
  result.error = steadinessError(result.frames, s.radius);
  return result;
}

}  // namespace samba
