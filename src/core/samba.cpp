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

// A pass adds this fraction of each sample's move in the previous pass to its own (heavy-ball
// momentum, not in the paper), between passes of the same spread only: the fixed points stay the
// same, and the smooth part of the error, which passes at step 0.5 remove a little at a time, goes
// about twice as fast (bench: 0.3 to 0.8 tried, 0.5 best; 0.8 overshot and took more passes).
constexpr double kMomentum = 0.5;

// A dance with held samples inside stops after this many passes without a better choreography: the
// dances through key formations of `samba-choreo bench formations` found their best within 10 to
// 40 passes (three of four) and then wandered to the 1000-pass cap; stopped at 50 they end with
// the same turns at the formations, or smaller.
constexpr int kStallPasses = 50;

// The diameter of the circle about the centroid of the start and end points that holds them all:
// the scale of the stopping tolerance, the same for a rotated input (a bounding box is not).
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

// The frames and which of their samples stay where they are: start, end, key formations and pins.
struct Frames {
  std::vector<Formation> positions;
  std::vector<double> times;
  std::vector<char> held;  // frame-major, one per dancer and frame
  int dancers = 0;
  // Per frame b, the nearest held formation (start, key formation, end) before b and after b.
  std::vector<int> formationBefore, formationAfter;

  bool isHeld(int frame, int dancer) const { return held[frame * dancers + dancer] != 0; }
  // The frames a pass at spread d predicts frame b from: b - d and b + d, but never beyond the
  // held formations on either side, so each transition is steadied on its own, as its first pass
  // was (windows across a key formation raised the error twentyfold, measured).
  int frameBefore(int b, int spread) const { return std::max(formationBefore[b], b - spread); }
  int frameAfter(int b, int spread) const { return std::min(formationAfter[b], b + spread); }
};

// The predictions of every intermediate frame b from frames a = b - d and c = b + d (as clamped by
// Frames), weights from frame b, all taken from the same choreography.
void predictAtSpread(const Frames& frames, int spread, double radius,
                     std::vector<Formation>& predictions) {
  const std::vector<Formation>& p = frames.positions;
  const int last = static_cast<int>(p.size()) - 1;
  predictions.resize(p.size());
  Neighbours scratch;
  for (int b = 1; b < last; ++b) {
    const int a = frames.frameBefore(b, spread), c = frames.frameAfter(b, spread);
    predictFormation(p[a], p[b], p[c], fractionBetween(frames.times, a, b, c), radius, scratch,
                     predictions[b]);
  }
}

void clearMoves(std::vector<Formation>& moves) {
  for (Formation& frame : moves) std::fill(frame.begin(), frame.end(), Point::Zero());
}

// Moves every sample by step towards its prediction (made at this spread), plus kMomentum times
// its move in the previous pass (moves: in, the previous pass's, all zero for none; out, this
// pass's); held samples stay. Returns the largest move of a dancer.
double moveTowards(Frames& frames, const std::vector<Formation>& predictions, int spread,
                   double step, std::vector<Formation>& moves) {
  std::vector<Formation>& p = frames.positions;
  const int last = static_cast<int>(p.size()) - 1;
  const int n = frames.dancers;
  for (Formation& frame : moves)
    for (Point& move : frame) move *= kMomentum;
  for (int b = 1; b < last; ++b) {
    const int a = frames.frameBefore(b, spread), c = frames.frameAfter(b, spread);
    const double u = fractionBetween(frames.times, a, b, c);
    for (int i = 0; i < n; ++i) {
      Point q = predictions[b][i];
      if (frames.isHeld(b, i)) {
        // A held sample (pin, key formation) cannot move towards its prediction, so its neighbours
        // move by its misprediction instead, which shifts the prediction onto the held place: the
        // path flows through it instead of turning there (docs/benchmarks.md). Not by step times
        // it: their own pull towards their predictions takes part of it back in the same pass, and
        // the turns at a key formation stayed twice as large.
        const Point residual = p[b][i] - q;
        if (!frames.isHeld(a, i)) moves[a][i] += residual;
        if (!frames.isHeld(c, i)) moves[c][i] += residual;
        continue;
      }
      const Point& pa = p[a][i];
      const Point& pc = p[c][i];
      const Point chordPoint = (1 - u) * pa + u * pc;
      const double limit = kDeviation * (pc - pa).norm();
      const double deviation = (q - chordPoint).norm();
      if (deviation > limit) q = chordPoint + (q - chordPoint) * (limit / deviation);
      moves[b][i] += step * (q - p[b][i]);
    }
  }
  double largestMove = 0;
  for (int b = 1; b < last; ++b) {
    for (int i = 0; i < n; ++i) {
      p[b][i] += moves[b][i];
      largestMove = std::max(largestMove, moves[b][i].norm());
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
  frames.formationBefore.assign(last + 1, 0);
  frames.formationAfter.assign(last + 1, last);
  for (size_t s = 0; s + 1 < heldFrames.size(); ++s) {
    for (int k = heldFrames[s] + 1; k <= heldFrames[s + 1]; ++k) frames.formationBefore[k] = heldFrames[s];
    for (int k = heldFrames[s]; k < heldFrames[s + 1]; ++k) frames.formationAfter[k] = heldFrames[s + 1];
  }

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
  // A spread-1 pass moves each sample towards the very prediction the steadiness error measures it
  // against, so one computation gives the error of a choreography and the next pass's predictions.
  std::vector<Formation> predictions;
  Result result;
  result.error = steadinessError(frames.positions, frames.times, s.radius, predictions);
  if (!passes || s.maxPasses == 0) return finish(std::move(frames), result);

  result.passes = 1;
  result.history.push_back(result.error);
  if (s.motion == Motion::Samba) {
    // The paper's stop (section 5): the steadiness error reaches the threshold, here tolerance *
    // size^2 (an RMS misprediction of sqrt(tolerance) * size: 1/1000 of the size at 1e-6), so a
    // scaled input stops at the same pass. A choreography that cannot get there (held samples keep
    // some error) stops once no dancer moves by more than tolerance * size in a pass.
    const double size = stageSize(choreography.start, choreography.end);
    const double errorThreshold = s.tolerance * size * size, moveThreshold = s.tolerance * size;
    // A safeguard the paper lacks: a pass that leaves the error above kGrowth times the best seen is
    // undone and the step halved, and the result is the best choreography seen, so no setting can
    // make SAMBA diverge (step 1 on a line to a circle reached 1e22 without it).
    std::vector<Formation> best = frames.positions;
    std::vector<Formation> moves(frames.positions.size(), Formation(frames.dancers, Point::Zero()));
    double error = result.error, step = s.step, largestMove = 0;
    int spread = s.spread, lastSpread = 0;
    bool spreadSettled = false;  // the last pass had the final spread
    // Held samples inside the dance (pins, key formations) keep an error the passes cannot remove,
    // and passes wander instead of settling, so such a dance also stops once kStallPasses passes
    // in a row found no better choreography.
    const bool holdsSamples = !choreography.pins.empty() || !choreography.formations.empty();
    int sinceBest = 0;
    while (result.passes < s.maxPasses && !(holdsSamples && sinceBest >= kStallPasses) &&
           !(spreadSettled && (error <= errorThreshold || largestMove <= moveThreshold))) {
      if (spread != 1) predictAtSpread(frames, spread, s.radius, predictions);
      if (spread != lastSpread) clearMoves(moves);
      largestMove = moveTowards(frames, predictions, spread, step, moves);
      lastSpread = spread;
      ++result.passes;
      spreadSettled = s.schedule == Schedule::Fixed || spread == 1;
      if (s.schedule == Schedule::Halving) spread = std::max(1, spread / 2);
      error = steadinessError(frames.positions, frames.times, s.radius, predictions);
      ++sinceBest;
      if (error <= result.error) {
        best = frames.positions;
        result.error = error;
        sinceBest = 0;
      } else if (!(error <= kGrowth * result.error)) {
        frames.positions = best;
        error = steadinessError(frames.positions, frames.times, s.radius, predictions);
        step /= 2;
        clearMoves(moves);
      }
      result.history.push_back(error);
    }
    frames.positions = std::move(best);
  }
  return finish(std::move(frames), result);
}

}  // namespace samba
