#include "samba.h"

#include "lisama.h"
#include "motions.h"
#include "pins.h"
#include "steadiness.h"
#include "timeline.h"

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

// The frames and which of their samples stay where they are: start, end, key formations and pins.
struct Frames {
  std::vector<Formation> positions;
  std::vector<double> times;
  std::vector<char> held;  // frame-major, one per dancer and frame
  int dancers = 0;

  bool isHeld(int frame, int dancer) const { return held[frame * dancers + dancer] != 0; }
};

// One pass of Algorithm 1 with spread d: frames are updated in order, each from its neighbours at
// distance d (the earlier one already updated in this pass); held samples stay. Returns the largest
// move of a dancer.
double steadyingPass(Frames& frames, int spread, double radius, double step) {
  std::vector<Formation>& p = frames.positions;
  const int last = static_cast<int>(p.size()) - 1;
  const int n = frames.dancers;
  Formation targets(n);
  double largestMove = 0;
  for (int b = 1; b < last; ++b) {
    const int a = std::max(0, b - spread), c = std::min(last, b + spread);
    const double u = fractionBetween(frames.times, a, b, c);
    for (int i = 0; i < n; ++i) {
      const LocalFit fit = fitLocal(p[a], p[b], p[c], i, radius);
      if (frames.isHeld(b, i)) {
        // A held sample (pin, key formation) cannot move towards its prediction, so its neighbours
        // move instead, which shifts the prediction by as much: the path flows through the held
        // place instead of turning there (measured in docs/benchmarks.md).
        const Point residual = step * (p[b][i] - predict(fit, p[a][i], p[c][i], u));
        if (!frames.isHeld(a, i)) p[a][i] += residual;
        if (!frames.isHeld(c, i)) p[c][i] += residual;
        continue;
      }
      const Point& pa = p[a][i];
      const Point& pc = p[c][i];
      Point q = predict(fit, pa, pc, u);
      const Point chordPoint = (1 - u) * pa + u * pc;
      const double limit = kDeviation * (pc - pa).norm();
      const double deviation = (q - chordPoint).norm();
      if (deviation > limit) q = chordPoint + (q - chordPoint) * (limit / deviation);
      targets[i] = q;
    }
    for (int i = 0; i < n; ++i) {
      if (frames.isHeld(b, i)) continue;
      const Point move = step * (targets[i] - p[b][i]);
      p[b][i] += move;
      largestMove = std::max(largestMove, move.norm());
    }
  }
  return largestMove;
}

// The motion of one transition between held formations, on its own times rescaled to [0, 1].
std::vector<Formation> transition(Motion motion, const Formation& from, const Formation& to,
                                  const Times& times, double radius) {
  switch (motion) {
    case Motion::Linear: return linearMotion(from, to, times);
    case Motion::Dynamic: return dynamicMotion(from, to, times);
    case Motion::Spiral: return spiralMotion(from, to, times, radius);
    case Motion::Sam: return samMotion(from, to, times, radius);
    case Motion::Lisama:
    case Motion::Samba: break;
  }
  return firstPassMotion(from, to, times, radius);
}

// The frames before any SAMBA pass: each transition between held formations by the motion (SAMBA's
// first pass for lisama and samba, linear when no pass may run), then every pinned dancer bent
// through its pins.
Frames initialFrames(const Choreography& c, Motion motion) {
  const Timeline timeline = buildTimeline(c);
  Frames frames;
  frames.times = timeline.times;
  frames.dancers = static_cast<int>(c.start.size());
  const int last = static_cast<int>(frames.times.size()) - 1;
  frames.positions.assign(last + 1, Formation());
  frames.held.assign((last + 1) * frames.dancers, 0);

  std::vector<int> heldFrames{0};
  std::vector<const Formation*> heldFormations{&c.start};
  for (size_t k = 0; k < c.formations.size(); ++k) {
    heldFrames.push_back(timeline.formationFrames[k]);
    heldFormations.push_back(&c.formations[k].at);
  }
  heldFrames.push_back(last);
  heldFormations.push_back(&c.end);

  for (size_t s = 0; s + 1 < heldFrames.size(); ++s) {
    const int from = heldFrames[s], to = heldFrames[s + 1];
    const double t0 = frames.times[from], span = frames.times[to] - t0;
    Times local;
    for (int k = from; k <= to; ++k) local.push_back(k == to ? 1.0 : (frames.times[k] - t0) / span);
    const auto segment =
        transition(motion, *heldFormations[s], *heldFormations[s + 1], local, c.settings.radius);
    for (int k = from; k <= to; ++k) frames.positions[k] = segment[k - from];
  }
  for (int frame : heldFrames)
    std::fill_n(frames.held.begin() + frame * frames.dancers, frames.dancers, 1);

  std::vector<std::vector<PinnedSample>> pinsOf(frames.dancers);
  for (size_t k = 0; k < c.pins.size(); ++k) {
    pinsOf[c.pins[k].dancer].push_back({timeline.pinFrames[k], c.pins[k].at});
    frames.held[timeline.pinFrames[k] * frames.dancers + c.pins[k].dancer] = 1;
  }
  for (int i = 0; i < frames.dancers; ++i)
    bendThroughPins(frames.positions, frames.times, heldFrames, i, pinsOf[i]);
  return frames;
}

Result finish(Frames&& frames, Result result) {
  result.frames = std::move(frames.positions);
  result.times = std::move(frames.times);
  return result;
}

}  // namespace

Result steady(const Choreography& choreography) {
  const Settings& s = choreography.settings;
  const bool passes = s.motion == Motion::Lisama || s.motion == Motion::Samba;
  Frames frames = initialFrames(choreography, passes && s.maxPasses == 0 ? Motion::Linear : s.motion);
  Result result;
  result.error = steadinessError(frames.positions, frames.times, s.radius);
  if (!passes || s.maxPasses == 0) return finish(std::move(frames), result);

  result.passes = 1;
  result.history.push_back(result.error);
  if (s.motion == Motion::Samba) {
    const double tolerance = s.tolerance * stageSize(choreography.start, choreography.end);
    // A safeguard the paper lacks: a pass that leaves the error above kGrowth times the best seen is
    // undone and the step halved, and the result is the best choreography seen, so no setting can
    // make SAMBA diverge (step 1 on a line to a circle reached 1e22 without it).
    std::vector<Formation> best = frames.positions;
    double step = s.step;
    int spread = s.spread;
    while (result.passes < s.maxPasses) {
      const double largestMove = steadyingPass(frames, spread, s.radius, step);
      ++result.passes;
      double error = steadinessError(frames.positions, frames.times, s.radius);
      if (error <= result.error) {
        best = frames.positions;
        result.error = error;
      } else if (!(error <= kGrowth * result.error)) {
        frames.positions = best;
        error = result.error;
        step /= 2;
      }
      result.history.push_back(error);
      const bool spreadSettled = s.schedule == Schedule::Fixed || spread == 1;
      if (spreadSettled && largestMove <= tolerance) break;
      if (s.schedule == Schedule::Halving) spread = std::max(1, spread / 2);
    }
    frames.positions = std::move(best);
  }
  return finish(std::move(frames), result);
}

}  // namespace samba
