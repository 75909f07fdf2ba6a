// SPDX-License-Identifier: MIT
// test_separation.cpp: settings.apart (separation.h). Every pair of dancers keeps at least 0.9 of
// min(spacing limit, the closest approach of its straight lines at constant speed), measured here
// pair by pair and frame interval by frame interval in closed form (not by approaches.h, which the
// solver uses); the held places stay exact; where every pair is already apart nothing moves, so the
// paper's closed forms stay exact; similar inputs (the stage's scale, and so the limit in file units,
// scaled as the dance) give similar outputs.
#include "core/model/stage.h"
#include "core/solver/samba.h"
#include "formations.h"
#include "run_size.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace samba;
using namespace samba::testing;

namespace {

// The closest approach of a and b on every frame interval, both moving straight within it.
double closestApproach(const std::vector<Formation>& frames, size_t a, size_t b) {
  double closest = INFINITY;
  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    const Point from = frames[k][b] - frames[k][a], to = frames[k + 1][b] - frames[k + 1][a];
    const Point step = to - from;
    const double length = step.squaredNorm();
    const double s = length > 0 ? std::clamp(-from.dot(step) / length, 0.0, 1.0) : 0.0;
    closest = std::min({closest, (from + s * step).norm(), to.norm()});
  }
  return closest;
}

struct Kept {
  double worst = INFINITY;  // the smallest closest approach over the pair's target
  std::string pair;
};

// How well the steadied frames of c keep every pair's target min(limit, straight closest approach).
Kept kept(const Choreography& c, const Result& r) {
  Choreography straightLines = c;
  straightLines.settings.motion = Motion::Linear;
  const Result straight = steady(straightLines);
  const double limit = c.limits.spacing / metresPerFileUnit(c.stage);
  Kept result;
  for (size_t a = 0; a < c.start.size(); ++a)
    for (size_t b = a + 1; b < c.start.size(); ++b) {
      const double target = std::min(limit, closestApproach(straight.frames, a, b));
      if (!(target > 1e-9 * size(c))) continue;
      const double ratio = closestApproach(r.frames, a, b) / target;
      if (ratio < result.worst) {
        result.worst = ratio;
        result.pair = std::to_string(a) + "-" + std::to_string(b);
      }
    }
  return result;
}

Choreography apart(Choreography c, double spacing = 0.75) {
  c.settings.apart = true;
  c.limits.spacing = spacing;
  return c;
}

// Every start, end, key formation place and pin exactly where it is held.
bool heldExactly(const Choreography& c, const Result& r) {
  auto frameAt = [&](double t) {
    for (size_t k = 0; k < r.times.size(); ++k)
      if (r.times[k] == t) return static_cast<int>(k);
    return -1;
  };
  if (r.frames.front() != c.start || r.frames.back() != c.end) return false;
  for (const KeyFormation& formation : c.formations) {
    const int k = frameAt(formation.t);
    if (k < 0 || r.frames[k] != formation.at) return false;
  }
  for (const Pin& pin : c.pins) {
    const int k = frameAt(pin.t);
    if (k < 0 || r.frames[k][pin.dancer] != pin.at) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("apart: random dances, blocks and circles to lines, turns, mirrors, pins and key formations") {
  std::vector<NamedChoreography> dances;
  // About 450 of each of randomDance's seven kinds (in a reduced run 80 in all, and every fifth
  // structured case).
  for (int seed = 1; seed <= sized(3200, 80); ++seed)
    dances.push_back({"random " + std::to_string(seed), randomDance(static_cast<std::uint64_t>(seed))});
  std::vector<NamedChoreography> structured = lineFamilies();
  for (BenchCase& dance : formationDances()) structured.push_back({dance.name, std::move(dance.choreography)});
  for (size_t index = 0; index < structured.size(); ++index)
    if (runs(index, 5)) dances.push_back(std::move(structured[index]));
  // Solving a dance without apart as well, to see it change, doubles the cost: the first dance it
  // changes is enough to show that it acts.
  std::string firstMoved;
  for (size_t index = 0; index < dances.size(); ++index) {
    const Choreography c = apart(dances[index].choreography);
    const Result r = steady(c);
    CAPTURE(dances[index].name);
    const Kept k = kept(c, r);
    CAPTURE(k.pair);
    CHECK(k.worst >= 0.9);
    CHECK(heldExactly(c, r));
    if (firstMoved.empty()) {
      Choreography free = c;
      free.settings.apart = false;
      if (steady(free).frames != r.frames) firstMoved = dances[index].name;
    }
  }
  MESSAGE("the first dance kept apart by moving: " << firstMoved);
  CHECK(!firstMoved.empty());
}

TEST_CASE("apart at limits of 1, 2 and 3 metres") {
  for (const double spacing : {1.0, 2.0, 3.0})
    for (int seed = 1; seed <= sized(400, 16); ++seed) {
      const Choreography c = apart(randomDance(static_cast<std::uint64_t>(seed) + 5000), spacing);
      CAPTURE(spacing);
      CAPTURE(seed);
      CHECK(kept(c, steady(c)).worst >= 0.9);
    }
}

TEST_CASE("apart: lines beside circles, where the steadied paths alone bring pairs together") {
  // A line of 24 beside a circle: the steadied paths bring some pair to a fiftieth of what straight
  // lines keep; a line through a circle, to a thousandth.
  for (const Choreography& dance : {lineBesideCircle(24, 70, 200, 300, 130), lineBesideCircle(12, 200, 200, 200, 150)}) {
    const Choreography c = apart(dance);
    Choreography free = c;
    free.settings.apart = false;
    CHECK(kept(free, steady(free)).worst < 0.05);
    CHECK(kept(c, steady(c)).worst >= 0.9);
  }
}

TEST_CASE("apart changes nothing where every pair keeps its target: spirals, SAM, turns") {
  // Two dancers spiral (the paper's SPIRAL), three follow the steady affine power (SAM), a circle
  // turns rigidly: their distances change monotonically from start to end, never below either.
  std::vector<Choreography> exact;
  exact.push_back(choreography({Point(100, 100), Point(200, 120)}, {Point(300, 260), Point(250, 400)}));
  exact.push_back(choreography({Point(100, 100), Point(220, 110), Point(150, 210)},
                               {Point(400, 150), Point(420, 290), Point(300, 230)}));
  exact.push_back(rigidTurn(RigidShape::Circle, 16, 150, 1));
  exact.push_back(rigidTurn(RigidShape::Triangle, 3, -120, 2));
  for (const Choreography& c : exact) {
    Choreography free = c;
    free.settings.apart = false;
    CAPTURE(c.start.size());
    CHECK(steady(apart(c)).frames == steady(free).frames);
  }
}

TEST_CASE("apart: a turned, moved and scaled dance on a stage scaled alike gives the same transform") {
  const double angle = 0.7, scale = 2.5;
  const Point shift(-130, 75);
  auto transform = [&](const Point& p) { return Point(scale * rotated(p, angle) + shift); };
  for (const Choreography& original : {apart(squareToLine(3, 40, 30, false)), apart(randomDance(7)),
                                       apart(randomDance(19)), apart(linesPassing(6, 30))}) {
    Choreography moved = original;
    for (Point& p : moved.start) p = transform(p);
    for (Point& p : moved.end) p = transform(p);
    for (Pin& pin : moved.pins) pin.at = transform(pin.at);
    for (KeyFormation& formation : moved.formations)
      for (Point& p : formation.at) p = transform(p);
    moved.settings.radius *= scale;
    moved.stage.scale *= scale;
    const Result a = steady(original), b = steady(moved);
    size_t compared = 0, samples = 0;
    double worst = 0;
    for (size_t k = 0; k < a.frames.size(); ++k)
      for (size_t i = 0; i < a.frames[k].size(); ++i) {
        ++samples;
        if (mayBeBent(original, a.frames[k][i]) || mayBeBent(moved, b.frames[k][i])) continue;
        worst = std::max(worst, (transform(a.frames[k][i]) - b.frames[k][i]).norm());
        ++compared;
      }
    CHECK(worst < 1e-9 * size(moved));
    CHECK(compared > samples / 2);
  }
}

TEST_CASE("apart: the same input gives the same bits") {
  const Choreography c = apart(randomDance(23));
  CHECK(steady(c).frames == steady(c).frames);
}
