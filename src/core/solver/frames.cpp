// SPDX-License-Identifier: MIT
#include "solver/frames.h"

#include "model/timeline.h"
#include "numerics/smooth_step.h"
#include "paper/motions.h"
#include "solver/pins.h"
#include "solver/tuning.h"

#include <algorithm>
#include <cmath>

namespace samba {

namespace {

// The motion of one transition between held formations, on its own times rescaled to [0, 1].
std::vector<Formation> transition(Motion motion, const Formation& from, const Formation& to,
                                  const Times& times, double radius, Prediction firstPass) {
  switch (motion) {
    case Motion::Linear: return linearMotion(from, to, times);
    case Motion::Dynamic: return dynamicMotion(from, to, times);
    case Motion::Spiral: return spiralMotion(from, to, times, radius);
    case Motion::Sam: return samMotion(from, to, times, radius);
    case Motion::Lisama:
    case Motion::Samba: break;
  }
  return firstPassMotion(from, to, times, radius, firstPass);
}

// The time between the samples beside a held place at which (K) predicts it (Frames::pace), from the
// dancer's velocities into the place and out of it and the frame intervals on either side: the
// intervals weighed by the speeds, going over to the frames' own fraction as both speeds fall under
// kThroughStill radii per unit time (continuous where both stand). A side where the dancer stands
// (a hold) weighs exactly nothing while the other moves: (K) then leaks nothing of the other side's
// motion into the hold.
double paceThrough(const Point& in, const Point& out, double before, double after, double radius) {
  const double still = kThroughStill * radius;
  const double into = before * in.norm(), outOf = after * out.norm();
  const double standing = smoothStep(1 - std::max(in.norm(), out.norm()) / still) * (before + after) * still;
  return (into + standing * before / (before + after)) / (into + outOf + standing);
}

// The cosine of half the turn from a to b, |a / |a| + b / |b|| / 2: 1 going straight on, 0 turning
// straight back; 1 where either is zero.
double halfTurnCosine(const Point& a, const Point& b) {
  return a.norm() > 0 && b.norm() > 0 ? (a / a.norm() + b / b.norm()).norm() / 2 : 1;
}

// The part of a key place's C1 tangent that carries a dancer round where its steady motions meet the
// place nearly head on (velocities a into it and b out of it, c the cosine of half their turn), and
// (2 - c) g alone all but stops it: kRoundingSpeed H (e . n) n, H their weighted harmonic speed
// (turningSpeed, pins.h), n the unit normal of their axis a / |a| - b / |b| (along their bisector
// wherever they have one), e the unit bisector of the dancer's straight lines into the place and out
// of it (the chords from the held place before and to the one after): the dancer goes round at about
// its speed, to the side its straight lines pass the place. The sign of n cancels, so the term is
// continuous through an exact reversal, where the steady motions' bisector has no side and the
// chords choose it. In full at c = 0, nothing from c = kRoundingCosine on, and fading likewise as the
// chords themselves turn straight back (their half-turn cosine from kRoundingCosine down to 0).
Point roundingTangent(const Point& in, const Point& out, double c, const Point& chordIn, const Point& chordOut,
                      double before, double after) {
  if (!(in.norm() > 0) || !(out.norm() > 0) || !(chordIn.norm() > 0) || !(chordOut.norm() > 0)) return Point::Zero();
  const double share =
      (1 - smoothStep(c / kRoundingCosine)) * smoothStep(halfTurnCosine(chordIn, chordOut) / kRoundingCosine);
  const Point axis = in / in.norm() - out / out.norm();
  if (!(share > 0) || !(axis.norm() > 0)) return Point::Zero();
  const Point across = Point(-axis.y(), axis.x()) / axis.norm();
  const Point bisector = chordIn / chordIn.norm() + chordOut / chordOut.norm();
  return kRoundingSpeed * share * turningSpeed(in, out, before, after) * (bisector.dot(across) / bisector.norm()) *
         across;
}

// Each transition's first pass meets the key formation at its own velocity, so a path kinks there.
// Each dancer's path is made C1 through every key formation: the velocities a and b of the last step
// into it and the first step out of it are replaced by m = (2 - c) g, g their turning tangent
// (pins.h, c = |a / |a| + b / |b|| / 2 the cosine of half their turn, so that |g| = H c), by adding
// to the transition before it T (m - a) h11 and to the one after it T (m - b) h10 (Hermite's cubics
// of an end tangent, which move neither end nor the other end's tangent; T the transition's length),
// so that the path neither kinks nor runs past the place and back. |m| = H c (2 - c) is H where the
// path goes straight on and falls to 0 where it turns straight back, as |g| does, but more slowly: a
// dancer whose steady motions turn sharply at the place rounds the turn instead of almost stopping
// to make it; where they meet it nearly head on, roundingTangent carries it round (docs/solver.md).
// The two velocities also give the place's pace (frames.h).
void smoothThroughFormations(Frames& frames, const std::vector<int>& heldFrames, double radius) {
  const std::vector<double>& t = frames.times;
  std::vector<Formation> first = frames.positions;
  if (heldFrames.size() > 2) frames.pace.assign(first.size() * frames.dancers, 0.5);
  for (size_t s = 1; s + 1 < heldFrames.size(); ++s) {
    const int from = heldFrames[s - 1], k = heldFrames[s], to = heldFrames[s + 1];
    const double before = t[k] - t[from], after = t[to] - t[k];
    for (int i = 0; i < frames.dancers; ++i) {
      const Point in = (first[k][i] - first[k - 1][i]) / (t[k] - t[k - 1]);
      const Point out = (first[k + 1][i] - first[k][i]) / (t[k + 1] - t[k]);
      const Point turning = turningTangent(in, out, before, after);
      const double c = halfTurnCosine(in, out);
      const Point chordIn = first[k][i] - first[from][i], chordOut = first[to][i] - first[k][i];
      const Point tangent = (2 - c) * turning + roundingTangent(in, out, c, chordIn, chordOut, before, after);
      frames.pace[k * frames.dancers + i] = paceThrough(in, out, t[k] - t[k - 1], t[k + 1] - t[k], radius);
      for (int b = from + 1; b < k; ++b) {
        const double u = (t[b] - t[from]) / before;
        frames.positions[b][i] += before * (u * u * (u - 1)) * (tangent - in);
      }
      for (int b = k + 1; b < to; ++b) {
        const double u = (t[b] - t[k]) / after;
        frames.positions[b][i] += after * (u * (1 - u) * (1 - u)) * (tangent - out);
      }
    }
  }
}

// through (frames.h), left empty for a piece with no key formation and no pin, of every dancer's held
// places between its first and last (key formations and pins), from its straight lines into the
// place and out of it (velocities a and b: the chords from the knot before and to the knot after,
// held places and pins alike, over their times): the smooth step from kThroughNoneCosine to
// kThroughFullCosine of a . b / sqrt((|a|^2 + s^2) (|b|^2 + s^2)) (the cosine of their turn where
// the dancer moves; 0, a right angle, where it stands), s = kThroughStill radii per unit time:
// continuous in the places, a standing dancer included. A pin's pace (frames.h) comes from a and b;
// a key formation's is smoothThroughFormations'.
void weighThroughKnots(Frames& frames, const std::vector<int>& heldFrames,
                       const std::vector<std::vector<PinnedSample>>& pinsOf, double radius) {
  const std::vector<double>& t = frames.times;
  const std::vector<Formation>& p = frames.positions;
  const double still = kThroughStill * radius;
  const bool anyPin = std::any_of(pinsOf.begin(), pinsOf.end(), [](const auto& pins) { return !pins.empty(); });
  if (heldFrames.size() <= 2 && !anyPin) return;
  frames.through.assign(p.size() * frames.dancers, 0.0);
  if (frames.pace.empty()) frames.pace.assign(p.size() * frames.dancers, 0.5);
  for (int i = 0; i < frames.dancers; ++i) {
    std::vector<int> knots = heldFrames;
    for (const PinnedSample& pin : pinsOf[i]) knots.push_back(pin.frame);
    std::sort(knots.begin(), knots.end());
    knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    for (size_t s = 1; s + 1 < knots.size(); ++s) {
      const int from = knots[s - 1], k = knots[s], to = knots[s + 1];
      const Point in = (p[k][i] - p[from][i]) / (t[k] - t[from]);
      const Point out = (p[to][i] - p[k][i]) / (t[to] - t[k]);
      const double cosine =
          in.dot(out) / std::sqrt((in.squaredNorm() + still * still) * (out.squaredNorm() + still * still));
      frames.through[k * frames.dancers + i] =
          smoothStep((cosine - kThroughNoneCosine) / (kThroughFullCosine - kThroughNoneCosine));
      if (!std::binary_search(heldFrames.begin(), heldFrames.end(), k))
        frames.pace[k * frames.dancers + i] = paceThrough(in, out, t[k] - t[k - 1], t[k + 1] - t[k], radius);
    }
  }
}

// A straight dancer's path: straight lines at constant speed between its knots (held formations and
// pins, by frame), each line as the linear motion makes it ((1 - u) a + u b), and every one of its
// samples held, so that no pass moves it and its neighbours steady around it.
void holdStraight(Frames& frames, const std::vector<int>& heldFrames, int dancer,
                  std::vector<PinnedSample> knots) {
  for (int frame : heldFrames) knots.push_back({frame, frames.positions[frame][dancer]});
  std::stable_sort(knots.begin(), knots.end(),
                   [](const PinnedSample& a, const PinnedSample& b) { return a.frame < b.frame; });
  knots.erase(std::unique(knots.begin(), knots.end(),
                          [](const PinnedSample& a, const PinnedSample& b) { return a.frame == b.frame; }),
              knots.end());
  for (size_t s = 0; s + 1 < knots.size(); ++s) {
    const PinnedSample& a = knots[s];
    const PinnedSample& b = knots[s + 1];
    const double t0 = frames.times[a.frame], span = frames.times[b.frame] - t0;
    frames.positions[a.frame][dancer] = a.at;
    for (int k = a.frame + 1; k < b.frame; ++k) {
      const double u = (frames.times[k] - t0) / span;
      frames.positions[k][dancer] = (1 - u) * a.at + u * b.at;
    }
    frames.positions[b.frame][dancer] = b.at;
  }
  for (int k = 0; k <= frames.last(); ++k) frames.held[k * frames.dancers + dancer] = 1;
}

}  // namespace

Frames initialFrames(const Choreography& c, Motion motion, Prediction firstPass) {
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

  frames.sense.assign(last + 1, 1);
  frames.formationBefore.assign(last + 1, 0);
  frames.formationAfter.assign(last + 1, last);
  for (size_t s = 0; s + 1 < heldFrames.size(); ++s) {
    const int from = heldFrames[s], to = heldFrames[s + 1];
    const double t0 = frames.times[from], span = frames.times[to] - t0;
    Times local;
    for (int k = from; k <= to; ++k) local.push_back(k == to ? 1.0 : (frames.times[k] - t0) / span);
    const auto segment = transition(motion, *heldFormations[s], *heldFormations[s + 1], local,
                                    c.settings.radius, firstPass);
    for (int k = from; k <= to; ++k) frames.positions[k] = segment[k - from];
    const int sense = groupSense(*heldFormations[s], *heldFormations[s + 1]);
    for (int k = from + 1; k <= to; ++k) {
      frames.sense[k] = sense;
      frames.formationBefore[k] = from;
    }
    for (int k = from; k < to; ++k) frames.formationAfter[k] = to;
  }
  for (int frame : heldFrames)
    std::fill_n(frames.held.begin() + frame * frames.dancers, frames.dancers, 1);
  if (motion == Motion::Lisama || motion == Motion::Samba) smoothThroughFormations(frames, heldFrames, c.settings.radius);

  std::vector<std::vector<PinnedSample>> pinsOf(frames.dancers);
  for (size_t k = 0; k < c.pins.size(); ++k) {
    pinsOf[c.pins[k].dancer].push_back({timeline.pinFrames[k], c.pins[k].at});
    frames.held[timeline.pinFrames[k] * frames.dancers + c.pins[k].dancer] = 1;
  }
  for (int i = 0; i < frames.dancers; ++i) {
    if (i < static_cast<int>(c.dancers.size()) && c.dancers[i].straight)
      holdStraight(frames, heldFrames, i, pinsOf[i]);
    else
      bendThroughPins(frames.positions, frames.times, heldFrames, i, pinsOf[i]);
  }
  weighThroughKnots(frames, heldFrames, pinsOf, c.settings.radius);
  return frames;
}

}  // namespace samba
