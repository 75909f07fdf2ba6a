#include "frames.h"

#include "motions.h"
#include "pins.h"
#include "timeline.h"

#include <algorithm>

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

  std::vector<std::vector<PinnedSample>> pinsOf(frames.dancers);
  for (size_t k = 0; k < c.pins.size(); ++k) {
    pinsOf[c.pins[k].dancer].push_back({timeline.pinFrames[k], c.pins[k].at});
    frames.held[timeline.pinFrames[k] * frames.dancers + c.pins[k].dancer] = 1;
  }
  for (int i = 0; i < frames.dancers; ++i)
    bendThroughPins(frames.positions, frames.times, heldFrames, i, pinsOf[i]);
  return frames;
}

}  // namespace samba
