// SPDX-License-Identifier: MIT
// proof.cpp: see proof.h.
#include "tools/proof.h"

#include "model/stage.h"
#include "solver/frames.h"
#include "tools/approaches.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace samba {
namespace {

// The least squared distance, then the earliest time, then the least pair: the same answer
// whatever order the pairs come in.
bool before(double squared, double t, int a, int b, double bestSquared, const ClosestPair& best) {
  return std::tie(squared, t, a, b) < std::tie(bestSquared, best.t, best.a, best.b);
}

ClosestPair closestWithin(const std::vector<Formation>& frames, const std::vector<double>& times, double limit) {
  ClosestPair best;
  double bestSquared = 0;
  forEachCloseApproach(frames, limit, [&](int k, int a, int b, double squared, double along) {
    const double t = times[k] + along * (times[k + 1] - times[k]);
    if (best.found && !before(squared, t, a, b, bestSquared, best)) return;
    best = {true, a, b, 0, t};
    bestSquared = squared;
  });
  best.distance = std::sqrt(bestSquared);
  return best;
}

// The distance of the closest pair of one formation: searched within `limit`, then within four
// times as much until a pair is found (a formation's distances are at most 4e7 file units).
double closestInFormation(const Formation& places, double limit) {
  const std::vector<Formation> still = {places, places};
  const std::vector<double> times = {0, 1};
  for (double within = limit;; within *= 4) {
    const ClosestPair pair = closestWithin(still, times, within);
    if (pair.found) return pair.distance;
  }
}

// The pairs of places held at one time closer than `limit` (file units), as forbidding entries
// (distance in file units); dancers[j] is the dancer at places[j].
void heldPairs(const Formation& places, const std::vector<int>& dancers, double limit, double t, Held held,
               int formation, std::vector<HeldTooClose>& out) {
  if (places.size() < 2) return;
  forEachCloseApproach({places, places}, limit, [&](int, int j, int l, double squared, double) {
    const int a = std::min(dancers[j], dancers[l]), b = std::max(dancers[j], dancers[l]);
    out.push_back({a, b, std::sqrt(squared), t, held, formation});
  });
}

std::vector<HeldTooClose> forbiddingPairs(const Choreography& c, double limit) {
  const int n = static_cast<int>(c.start.size());
  std::vector<int> everyone(n);
  for (int i = 0; i < n; ++i) everyone[i] = i;
  std::vector<HeldTooClose> out;
  heldPairs(c.start, everyone, limit, 0, Held::Start, -1, out);
  for (size_t k = 0; k < c.formations.size(); ++k)
    heldPairs(c.formations[k].at, everyone, limit, c.formations[k].t, Held::Formation, static_cast<int>(k), out);
  heldPairs(c.end, everyone, limit, 1, Held::End, -1, out);
  // Pins by time, each dancer once (two pins of a dancer at one time agree, validation.h); a key
  // formation's time is the formation's.
  std::map<double, std::map<int, Point>> pinned;
  for (const Pin& pin : c.pins) {
    const bool atFormation = std::any_of(c.formations.begin(), c.formations.end(),
                                         [&](const KeyFormation& f) { return f.t == pin.t; });
    if (!atFormation) pinned[pin.t].emplace(pin.dancer, pin.at);
  }
  for (const auto& [t, places] : pinned) {
    Formation at;
    std::vector<int> dancers;
    for (const auto& [dancer, place] : places) {
      dancers.push_back(dancer);
      at.push_back(place);
    }
    heldPairs(at, dancers, limit, t, Held::Pins, -1, out);
  }
  std::sort(out.begin(), out.end(), [](const HeldTooClose& x, const HeldTooClose& y) {
    return std::tie(x.t, x.a, x.b) < std::tie(y.t, y.a, y.b);
  });
  return out;
}

}  // namespace

ClosestPair closestApproach(const std::vector<Formation>& frames, const std::vector<double>& times, double limit) {
  if (frames[0].size() < 2) return {};
  // The start formation is part of the dance: its closest pair bounds the dance's closest approach.
  // The first look goes no farther than the limit (where a crowd bunched up, the pairs within the
  // start's spacing could be most of them), and no nearer than a sixteenth of that bound (a limit far
  // under the dancers' spacing would cut every step into a thousand parts).
  const double bound = closestInFormation(frames[0], limit);
  ClosestPair pair = closestWithin(frames, times, std::max(limit, bound / 16));
  if (pair.found) return pair;
  return closestWithin(frames, times, bound * (1 + 1e-9) + limit * 1e-9);
}

SeparationProof proveSeparation(const Choreography& c, const std::vector<Formation>& frames,
                                const std::vector<double>& times) {
  const double metres = metresPerFileUnit(c.stage);
  const double limit = c.limits.spacing / metres;
  SeparationProof proof;
  const auto inMetres = [&](ClosestPair pair) {
    pair.distance *= metres;
    return pair;
  };
  proof.closest = inMetres(closestApproach(frames, times, limit));
  // The straight lines the solver's separation measures itself against (separation.h), as the page's
  // Straight lines draws them: motion linear through the same held places, at the same times.
  const Frames lines = initialFrames(c, Motion::Linear);
  proof.straight = inMetres(closestApproach(lines.positions, lines.times, limit));
  if (proof.closest.found) {
    proof.kept = proof.closest.distance >= c.limits.spacing;
    proof.margin = proof.closest.distance - c.limits.spacing;
  }
  proof.forbidding = forbiddingPairs(c, limit);
  for (HeldTooClose& pair : proof.forbidding) pair.distance *= metres;
  return proof;
}

}  // namespace samba
