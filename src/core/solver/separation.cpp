// SPDX-License-Identifier: MIT
// separation.cpp: see separation.h.
#include "solver/separation.h"

#include "model/stage.h"
#include "numerics/smooth_step.h"
#include "solver/tuning.h"
#include "tools/approaches.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace samba {

double spacingLimit(const Choreography& c) { return c.limits.spacing / metresPerFileUnit(c.stage); }

namespace {

// A pair's target, min(limit, its straight lines' closest approach over the whole dance) as a scan
// of the straight frames measures it, measured once for each pair that comes near on the steadied
// frames, and only for those (a scan of every straight pair of the random crowd of 10,000 cost as
// much as all its rounds).
class StraightTargets {
 public:
  StraightTargets(const std::vector<Formation>& straight, double limit)
      : straight_(straight), limit_(limit), parts_(straight.size() - 1), far_(straight.size() - 1) {
    for (size_t k = 0; k + 1 < straight.size(); ++k) {
      parts_[k] = approachParts(straight[k], straight[k + 1], limit);
      // A pair farther apart than this at both ends of the interval is farther than the limit all
      // along it: their relative place lies within half its own step, so within the largest step,
      // of one end (some room for rounding).
      const double reach = (limit + largestStep(straight[k], straight[k + 1])) * (1 + 1e-9);
      far_[k] = reach * reach;
    }
  }

  double operator()(int a, int b) {
    const auto [entry, added] = measured_.try_emplace(static_cast<long long>(a) * straight_.front().size() + b, 0.0);
    if (added) entry->second = measure(a, b);
    return entry->second;
  }

 private:
  double measure(int a, int b) const {
    double nearest = limit_ * limit_;
    bool near = false;
    for (size_t k = 0; k < parts_.size(); ++k) {
      const Formation& from = straight_[k];
      const Formation& to = straight_[k + 1];
      if (std::min((from[b] - from[a]).squaredNorm(), (to[b] - to[a]).squaredNorm()) > far_[k]) continue;
      const double squared = closestApproach(from, to, a, b, parts_[k]).squared;
      if (squared < nearest) {
        nearest = squared;
        near = true;
      }
    }
    return near ? std::min(limit_, std::sqrt(nearest)) : limit_;
  }

  const std::vector<Formation>& straight_;
  double limit_;
  std::vector<int> parts_;
  std::vector<double> far_;
  std::unordered_map<long long, double> measured_;
};

struct NearPair {
  int a, b;       // a < b
  double target;  // measured once
  bool operator<(const NearPair& other) const { return a != other.a ? a < other.a : b < other.b; }
  bool operator==(const NearPair& other) const { return a == other.a && b == other.b; }
};

// The pairs within limit + margin of each other on each interval, found with the grid at the frames
// before any round, and again for a dancer on an interval where it has moved by kSeparationRelist of
// the margin since (then anchored where it is). Two dancers not listed together on an interval have
// moved by less than three quarters of the margin between them since they were last measured, so
// the listed pairs include every pair within the limit: a round measures only them, with the same
// visits as a scan of every pair and a small share of its work where a round moves few dancers far.
class NearPairs {
 public:
  NearPairs(const std::vector<Formation>& frames, double reach, StraightTargets& target)
      : reach_(reach), listed_(frames.size() - 1), anchorFrom_(frames.begin(), frames.end() - 1),
        anchorTo_(frames.begin() + 1, frames.end()), drifted_(2 * frames.front().size()) {
    forEachCloseApproach(frames, reach, [&](int k, int a, int b, double, double) { listed_[k].push_back({a, b, target(a, b)}); });
  }

  // Interval k's pairs at the frames as they are now.
  const std::vector<NearPair>& on(int k, const std::vector<Formation>& frames, StraightTargets& target,
                                  double drift) {
    const int n = static_cast<int>(drifted_.size() / 2);
    bool any = false;
    for (int i = 0; i < n; ++i) {
      const bool far =
          std::max((frames[k][i] - anchorFrom_[k][i]).norm(), (frames[k + 1][i] - anchorTo_[k][i]).norm()) >= drift;
      drifted_[i] = drifted_[n + i] = far;
      any = any || far;
    }
    std::vector<NearPair>& interval = listed_[k];
    if (!any) return interval;
    forEachCloseApproach({frames[k], frames[k + 1]}, reach_,
                         [&](int, int a, int b, double, double) { interval.push_back({a, b, target(a, b)}); }, &drifted_);
    std::sort(interval.begin(), interval.end());
    interval.erase(std::unique(interval.begin(), interval.end()), interval.end());
    for (int i = 0; i < n; ++i)
      if (drifted_[i]) {
        anchorFrom_[k][i] = frames[k][i];
        anchorTo_[k][i] = frames[k + 1][i];
      }
    return interval;
  }

 private:
  double reach_;
  std::vector<std::vector<NearPair>> listed_;
  // Each interval's dancers' places where their pairs were last listed, at its two ends.
  std::vector<Formation> anchorFrom_, anchorTo_;
  std::vector<char> drifted_;  // the two frames' flags of forEachCloseApproach
};

}  // namespace

Separation keepApart(const Choreography& c, const std::vector<Formation>& straight, const std::vector<double>& times,
                     std::vector<Formation>& frames) {
  Separation result;
  const int n = static_cast<int>(c.start.size());
  const int last = static_cast<int>(frames.size()) - 1;
  const double limit = spacingLimit(c);
  if (n < 2 || last < 1 || !(limit > 0)) return result;
  const double limitSquared = limit * limit;
  StraightTargets target(straight, limit);
  const std::vector<Formation> steadied = frames;
  const size_t samples = (last + 1) * static_cast<size_t>(n);
  std::vector<double> beta(samples, 0.0), raised(samples, 0.0);
  std::vector<char> allStraight(n, 0), closeDancers(n, 0), changed(samples, 1);
  const double margin = kSeparationListMargin * limit;
  NearPairs near(frames, limit + margin, target);
  auto changedOn = [&](int k, int i) {
    return changed[static_cast<size_t>(k) * n + i] || changed[static_cast<size_t>(k + 1) * n + i];
  };
  while (true) {
    bool tooClose = false;
    double largestRaise = 0;
    std::fill(closeDancers.begin(), closeDancers.end(), 0);
    raised = beta;
    auto raiseFor = [&](int k, int a, int b, double wanted, double squared, double along) {
      if (!(wanted > 0)) return;
      const double shortfall = 1 - std::sqrt(squared) / wanted;
      if (!(shortfall > kSeparationSlack)) return;
      if (shortfall > kSeparationShort) {
        tooClose = true;
        closeDancers[a] = closeDancers[b] = 1;
      }
      const double raise =
          kSeparationGain * shortfall * smoothStep((shortfall - kSeparationSlack) / (kSeparationShort - kSeparationSlack));
      const double t = times[k] + along * (times[k + 1] - times[k]);
      for (const int i : {a, b})
        for (int f = 0; f <= last; ++f) {
          const double gap = std::fabs(times[f] - t);
          if (!(gap < kSeparationWindow)) continue;
          const size_t j = static_cast<size_t>(f) * n + i;
          raised[j] = std::max(raised[j], std::min(1.0, beta[j] + raise * smoothStep(1 - gap / kSeparationWindow)));
          largestRaise = std::max(largestRaise, raised[j] - beta[j]);
        }
    };
    // A pair none of whose samples moved in the last round is as far apart as then, where no round
    // raised its beta: only pairs with a moved sample can raise one now.
    for (int k = 0; k < last; ++k) {
      int parts = 0;
      for (const NearPair& pair : near.on(k, frames, target, kSeparationRelist * margin)) {
        if (!changedOn(k, pair.a) && !changedOn(k, pair.b)) continue;
        if (parts == 0) parts = approachParts(frames[k], frames[k + 1], limit);
        const CloseApproach approach = closestApproach(frames[k], frames[k + 1], pair.a, pair.b, parts);
        if (approach.squared < limitSquared) raiseFor(k, pair.a, pair.b, pair.target, approach.squared, approach.along);
      }
    }
    if (!(largestRaise > 0) || (!tooClose && result.rounds >= kSeparationRounds)) break;
    ++result.rounds;
    beta.swap(raised);
    if (result.rounds > kSeparationRounds)
      for (int i = 0; i < n; ++i)
        if (closeDancers[i] && !allStraight[i]) {
          allStraight[i] = 1;
          for (int k = 0; k <= last; ++k) beta[static_cast<size_t>(k) * n + i] = 1;
        }
    for (int k = 0; k <= last; ++k)
      for (int i = 0; i < n; ++i) {
        const size_t j = static_cast<size_t>(k) * n + i;
        const double b = beta[j];
        const Point moved = b == 0 ? steadied[k][i] : b == 1 ? straight[k][i] : steadied[k][i] + b * (straight[k][i] - steadied[k][i]);
        changed[j] = moved != frames[k][i];
        frames[k][i] = moved;
      }
  }
  for (const double b : beta) result.moved += b > 0;
  return result;
}

}  // namespace samba
