// SPDX-License-Identifier: MIT
// What a performer can dance (docs/solver.md, "A pace a performer can dance"): formations going to
// straight lines and back at an even pace, continuous and invariant as a place leaves the line, rigid
// turns exact up to a half turn either way, pins and key formations that turn with the dance, and
// mirrored groups that converge. The families are src/samples' (samba-choreo bench lines), at fixed
// sizes and at random ones; the measures are src/samples/measures.h's.
#include "core/solver/anchored.h"
#include "core/solver/frames.h"
#include "core/solver/samba.h"
#include "core/solver/tuning.h"
#include "formations.h"
#include "run_size.h"
#include "samples/measures.h"
#include "samples/samples.h"

#include <doctest/doctest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace samba;
using namespace samba::testing;

namespace {

Choreography straight(Choreography c) {
  c.settings.motion = Motion::Linear;
  return c;
}

// The choreography moved by x -> scale R(angle) x + shift, its radius scaled alike.
Choreography moved(Choreography c, double angle, double scale, const Point& shift) {
  auto move = [&](Point& p) { p = scale * rotated(p, angle) + shift; };
  for (Point& p : c.start) move(p);
  for (Point& p : c.end) move(p);
  for (Pin& pin : c.pins) move(pin.at);
  for (KeyFormation& formation : c.formations)
    for (Point& p : formation.at) move(p);
  c.settings.radius *= scale;
  c.stage.scale *= scale;
  return c;
}

// The largest distance between the moved result of c and the result of the moved c, over the
// samples the stage's box can have bent in neither (its box is square to the floor), in units of
// the moved size; and how many samples that left out.
struct Invariance {
  double shift = 0;
  size_t leftOut = 0, samples = 0;
};

Invariance invariance(const Choreography& c, double angle, double scale, const Point& shift) {
  const Choreography m = moved(c, angle, scale, shift);
  const Result a = steady(c), b = steady(m);
  Invariance result;
  for (size_t k = 0; k < a.frames.size(); ++k)
    for (size_t i = 0; i < a.frames[k].size(); ++i) {
      ++result.samples;
      if (mayBeBent(c, a.frames[k][i]) || mayBeBent(m, b.frames[k][i])) {
        ++result.leftOut;
        continue;
      }
      result.shift = std::max(result.shift, (scale * rotated(a.frames[k][i], angle) + shift - b.frames[k][i]).norm());
    }
  result.shift /= size(m);
  return result;
}

// The families of bench lines at their fixed sizes, and those of a few random seeds (every eighth in
// a reduced run).
std::vector<NamedChoreography> lines() {
  std::vector<NamedChoreography> all = lineFamilies();
  for (std::uint64_t seed : {11u, 12u})
    for (NamedChoreography& family : lineVariants(seed)) all.push_back(std::move(family));
  std::vector<NamedChoreography> kept;
  for (size_t index = 0; index < all.size(); ++index)
    if (runs(index, 8)) kept.push_back(std::move(all[index]));
  return kept;
}

}  // namespace

TEST_CASE("blocks, circles and squares going to straight lines and back: every dancer at an even pace") {
  for (const NamedChoreography& family : lines()) {
    const Choreography& c = family.choreography;
    const Result r = steady(c), linear = steady(straight(c));
    CAPTURE(family.name);
    CHECK(unevenPace(r.frames, r.times, 1e-9 * size(c)) <= 3);
    CHECK(fastestSpeed(r.frames, r.times) <= 3 * fastestSpeed(linear.frames, linear.times));
  }
}

TEST_CASE("a place lifted off a straight line, or the input turned, moves the paths by about as much") {
  for (const NamedChoreography& family : lines()) {
    const Choreography& c = family.choreography;
    CAPTURE(family.name);
    const Result r = steady(c);
    // The line is the formation whose places all have one y.
    Choreography lifted = c;
    Formation& line = std::all_of(c.end.begin(), c.end.end(), [&](const Point& p) { return p.y() == c.end[0].y(); })
                          ? lifted.end
                          : lifted.start;
    line[line.size() / 2].y() += 1e-9 * size(c);
    CHECK(largestDistance(r.frames, steady(lifted).frames) <= 1e-5 * size(c));
    const Invariance tiny = invariance(c, 1e-12, 1, Point::Zero());
    CHECK(tiny.shift <= 1e-6);
    const Invariance turned = invariance(c, 37 * M_PI / 180, 2.7, Point(-130, 75));
    CHECK(turned.shift <= 1e-6);
    CHECK(turned.leftOut <= turned.samples / 4);
  }
}

TEST_CASE("a rigid group turned by any angle short of a half turn follows the rotation; at a half turn one of the two") {
  for (const RigidShape shape : {RigidShape::Circle, RigidShape::Triangle, RigidShape::Random}) {
    for (const int dancers : {5, 6, 16}) {
      if (shape == RigidShape::Triangle && dancers != 5) continue;
      for (const double degrees : {30.0, 150.0, 170.0, 171.0, 175.0, 179.0, 179.9, -171.0, -179.0, -179.9, 180.0}) {
        const Choreography c = rigidTurn(shape, dancers, degrees, 3);
        const Result r = steady(c);
        CAPTURE(dancers);
        CAPTURE(degrees);
        // The rigid motion about its fixed point: x -> p + R(theta t) (x - p), held on the stage.
        const Point p0 = c.start[0], p1 = c.start[1], q0 = c.end[0];
        const double angle = degrees * M_PI / 180;
        const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
        const Point translation = q0 - R * p0;
        const Point fixed = (Eigen::Matrix2d::Identity() - R).inverse() * translation;
        REQUIRE((R * p1 + translation - c.end[1]).norm() < 1e-9);
        double nearest = INFINITY;
        for (const double way : {angle, angle > 0 ? angle - 2 * M_PI : angle + 2 * M_PI}) {
          std::vector<Formation> rotation = r.frames;
          for (size_t k = 0; k < r.frames.size(); ++k)
            for (size_t i = 0; i < c.start.size(); ++i)
              rotation[k][i] = fixed + Eigen::Rotation2Dd(way * r.times[k]).toRotationMatrix() * (c.start[i] - fixed);
          const double off = largestDistance(r.frames, onStage(c, rotation)) / size(c);
          if (std::abs(degrees) < 180) CHECK((way == angle) == (off <= 1e-9));
          nearest = std::min(nearest, off);
        }
        CHECK(nearest <= 1e-9);
      }
    }
  }
}

TEST_CASE("pins and key formations turn, scale and move with the dance") {
  std::vector<NamedChoreography> dances;
  Choreography one = lineToCircle(1);
  one.end[0] = Point(330, 120);
  one.pins.push_back({0, 0.02, Point(150, 260)});
  dances.push_back({"one dancer, a pin at t = 0.02", one});
  Choreography eight = randomPair(8, 21);
  eight.pins = {{2, 0.3, Point(120, 90)}, {5, 0.7, Point(310, 330)}};
  dances.push_back({"eight dancers, two pins", eight});
  Choreography formation = lineToCircle(10);
  formation.formations.push_back({0.45, randomPair(10, 4).end});
  dances.push_back({"a line to a circle through a random key formation", formation});
  Choreography both = formation;
  both.pins.push_back({3, 0.7, Point(60, 320)});
  dances.push_back({"a key formation and a pin", both});
  for (const NamedChoreography& dance : dances) {
    CAPTURE(dance.name);
    for (const double degrees : {10.0, 37.0, -120.0}) {
      CAPTURE(degrees);
      const Invariance turned = invariance(dance.choreography, degrees * M_PI / 180, 2.7, Point(-130, 75));
      CHECK(turned.shift <= 1e-6);
      CHECK(turned.leftOut <= turned.samples / 4);
    }
  }
}

namespace {

// A rigid group about `fixed`, turned by `first` degrees from t = 0 to `at` and by `second` more from
// there to t = 1, each transition at its own steady rate, through the key formation at `at`; and
// where each sample of it is at the result's times.
struct TwoTurns {
  Choreography dance;
  Point fixed;
  double at, first, second;

  TwoTurns(double at_, double first_, double second_) : fixed(215, 190), at(at_), first(first_), second(second_) {
    dance = rigidTurn(RigidShape::Random, 6, 0, 3);
    dance.end = place(1);
    dance.formations.push_back({at, place(at)});
  }
  double degrees(double t) const { return t <= at ? first * t / at : first + second * (t - at) / (1 - at); }
  Formation place(double t) const {
    Formation f;
    const Formation& start = dance.start;
    for (const Point& p : start) f.push_back(fixed + rotated(p - fixed, degrees(t) * M_PI / 180));
    return f;
  }
  double off(const Result& r) const {
    std::vector<Formation> expected;
    for (double t : r.times) expected.push_back(place(t));
    return largestDistance(r.frames, expected) / size(dance);
  }
};

}  // namespace

TEST_CASE("paths pass key formations and pins as one steady motion ((K), docs/solver.md \"Pins and key formations\")") {
  SUBCASE("the line through a circle to a V: at most 60 degrees near the circle, no step back") {
    for (const BenchCase& dance : formationDances()) {
      if (dance.name != "line-circle-v") continue;
      const Choreography& c = dance.choreography;
      CAPTURE(c.start.size());
      const Result r = steady(c);
      const int k = static_cast<int>(std::find(r.times.begin(), r.times.end(), c.formations[0].t) - r.times.begin());
      for (int i = 0; i < static_cast<int>(c.start.size()); ++i) {
        CAPTURE(i);
        CHECK(throughPlace(r.frames, k, i, 2).turn <= 60);
        CHECK(throughPlace(r.frames, k, i, 3).backtrack <= 1e-9 * size(c));
      }
    }
  }
  SUBCASE("a pin off a dancer's way from a line to a circle: at most 60 degrees near it, no step back") {
    // Without (K) at the pin these turned by up to 68 degrees (at 10 dancers, t = 0.3).
    for (const int n : {10, 16})
      for (const double t : {0.3, 0.45, 0.6})
        for (const Point& off : {Point(-40, -40), Point(-40, 40), Point(40, -40), Point(40, 40)}) {
          Choreography c = lineToCircle(n);
          const int dancer = n / 3;
          c.pins.push_back({dancer, t, c.start[dancer] + t * (c.end[dancer] - c.start[dancer]) + off});
          CAPTURE(n);
          CAPTURE(t);
          CAPTURE(off.x());
          CAPTURE(off.y());
          const Result r = steady(c);
          const int k = static_cast<int>(std::find(r.times.begin(), r.times.end(), t) - r.times.begin());
          CHECK(throughPlace(r.frames, k, dancer, 2).turn <= 60);
          CHECK(throughPlace(r.frames, k, dancer, 3).backtrack <= 1e-9 * size(c));
        }
  }
  // Both sides of the band of kThroughFullCosine..kThroughNoneCosine (tuning.h). Where (K) holds
  // fully, a rigid turn through a key formation on it stays on the rotation to within what the C1
  // first pass bends it (about the step's turn, here 1e-3 to 4e-3 of the size, so not to the bit);
  // where it holds not at all (back the way it came), the dancers stop at their places and go on with
  // no step back; nearly stopping on one side, (K) holds fully at the dancers' pace.
  SUBCASE("a rigid turn through a key formation on it: (K) fully, the rotation kept") {
    for (const std::pair<double, double>& atAndTotal : {std::pair{0.4, 100.0}, {0.5, -150.0}, {0.27, 60.0}}) {
      // Named copies: a structured binding cannot be captured by CAPTURE's lambda in C++17.
      const double at = atAndTotal.first, total = atAndTotal.second;
      const TwoTurns turn(at, total * at, total * (1 - at));
      CAPTURE(at);
      CAPTURE(total);
      const Frames frames = initialFrames(turn.dance, Motion::Samba);
      const int k = frames.formationAfter[0];
      for (int i = 0; i < 6; ++i) CHECK(frames.through[k * 6 + i] == 1);
      Choreography firstPass = turn.dance;
      firstPass.settings.motion = Motion::Lisama;
      const double bent = turn.off(steady(firstPass));
      CHECK(bent <= 5e-3);
      CHECK(turn.off(steady(turn.dance)) <= bent);
    }
  }
  SUBCASE("turned and back: (K) not at all; nearly stopping on one side: (K) fully, no kink; no step back") {
    // With (K) at the frames' own pace a dancer nearly stopping on one side was pulled past its place
    // and back, and (K) was let go where one speed was under a tenth of the other: 66 of bench
    // formations' 300 dances then turned by more than 60 degrees near the place, 36 at the dancers'
    // pace. {first turn, second turn, how fully (K) holds}.
    struct Case {
      double first, second, through;
    };
    for (const Case& c : {Case{80, -80, 0}, {60, -70, 0}, {90, 3, 1}, {-4, -70, 1}, {120, 1, 1}, {2, 100, 1}}) {
      const TwoTurns turn(0.5, c.first, c.second);
      CAPTURE(c.first);
      CAPTURE(c.second);
      const Frames frames = initialFrames(turn.dance, Motion::Samba);
      const int k = frames.formationAfter[0];
      const Result r = steady(turn.dance);
      for (int i = 0; i < 6; ++i) {
        CHECK(frames.through[k * 6 + i] == c.through);
        if (c.through == 1) CHECK(throughPlace(r.frames, k, i, 2).turn <= 30);
        CHECK(throughPlace(r.frames, k, i, 3).backtrack <= 1e-9 * size(turn.dance));
      }
    }
  }
  SUBCASE("a hold (a key formation on the start's places, or the end's) keeps the dancers still") {
    // Four dancers from a line to a diamond, the start held to t = 0.25 and the end from 0.625: (K)
    // holds at each hold's end (a dancer standing on one side of its place), at a pace that weighs
    // the standing side not at all. With a pace that counted it at kThroughStill radii per unit time
    // the dancers crept by 0.001 units in the hold.
    Choreography c = choreography({Point(100, 300), Point(200, 300), Point(300, 300), Point(400, 300)},
                                  {Point(250, 100), Point(350, 200), Point(250, 300), Point(150, 200)});
    c.settings.radius = 150;
    c.formations = {{0.25, c.start}, {0.625, c.end}};
    const Result r = steady(c);
    for (size_t b = 0; b < r.times.size(); ++b)
      for (int i = 0; i < 4; ++i) {
        if (r.times[b] <= 0.25) CHECK((r.frames[b][i] - c.start[i]).norm() <= 1e-9 * size(c));
        if (r.times[b] >= 0.625) CHECK((r.frames[b][i] - c.end[i]).norm() <= 1e-9 * size(c));
      }
  }
  SUBCASE("a line much slower on one side of its key formation, turning there: no kink, no step back") {
    // A line of 8 coming up slowly to its key formation and leaving it 10 or 20 times as fast at 90
    // degrees to its way in, and the same dance backwards in time. With (K) let go there (before
    // the pace) these turned by 59 to 75 degrees near the place; at the pace, 35 to 50.
    for (const double ratio : {0.05, 0.1})
      for (const double at : {0.3, 0.5, 0.7})
        for (const bool backwards : {false, true}) {
          Choreography c;
          Formation key;
          for (int i = 0; i < 8; ++i) {
            key.emplace_back(60 + 40 * i, 250);
            c.start.push_back(key.back() + Point(0, 300 * ratio * at));
            c.end.push_back(key.back() + Point(300 * (1 - at), 0));
          }
          c.settings.radius = 150;
          c.formations.push_back({at, key});
          if (backwards) {
            std::swap(c.start, c.end);
            c.formations[0].t = 1 - at;
          }
          CAPTURE(ratio);
          CAPTURE(at);
          CAPTURE(backwards);
          const Result r = steady(c);
          const int k = static_cast<int>(std::find(r.times.begin(), r.times.end(), c.formations[0].t) - r.times.begin());
          for (int i = 0; i < 8; ++i) {
            CHECK(throughPlace(r.frames, k, i, 2).turn <= 50);
            CHECK(throughPlace(r.frames, k, i, 3).backtrack <= 1e-9 * size(c));
          }
        }
  }
  SUBCASE("the first pass rounds a sharp turn at a key formation: H c (2 - c) along the bisector") {
    // One dancer alone (on straight lines at 200 per unit time, the other out of reach) turning by
    // `degrees` at its key place at t = 0.5: its first pass's steps into the place and out of it go
    // at the C1 step's speed to within the steps' own curvature (H = 200). The turning tangent alone
    // (H c) gave a third of H at 140 degrees; H c (2 - c) more than half. Up to 120 degrees that is
    // all; past it the rounding term adds speed, and since a lone dancer's steady motions are its
    // straight lines, which turn back as sharply, it adds little: never beyond H (a turn straight
    // back, where it adds none, is "turned and back" above).
    for (const double degrees : {0.0, 60.0, 100.0, 120.0, 140.0, 160.0, 175.0}) {
      CAPTURE(degrees);
      Choreography c = choreography({Point(0, 0), Point(5000, 5000)}, {Point(0, 0), Point(5000, 5000)});
      c.settings.radius = 150;
      c.formations.push_back({0.5, {Point(100, 0), Point(5000, 5000)}});
      const double turn = degrees * M_PI / 180;
      c.end[0] = Point(100, 0) + 100 * Point(std::cos(turn), std::sin(turn));
      const Frames frames = initialFrames(c, Motion::Samba);
      const int k = frames.formationAfter[0];
      const std::vector<Formation>& p = frames.positions;
      const double in = (p[k][0] - p[k - 1][0]).norm() / (frames.times[k] - frames.times[k - 1]);
      const double out = (p[k + 1][0] - p[k][0]).norm() / (frames.times[k + 1] - frames.times[k]);
      const double half = std::cos(turn / 2);
      if (degrees <= 120) {
        CHECK(in == doctest::Approx(200 * half * (2 - half)).epsilon(0.05));
        CHECK(out == doctest::Approx(200 * half * (2 - half)).epsilon(0.05));
      } else {
        CHECK(in >= 0.95 * 200 * half * (2 - half));
        CHECK(in <= 1.05 * 200);
        CHECK(out >= 0.95 * 200 * half * (2 - half));
        CHECK(out <= 1.05 * 200);
      }
    }
  }
  SUBCASE("steady motions that meet a key place head on: carried round it, at most 60 degrees, no step back") {
    // Lines, circles, blocks and V's facing the front through a key formation of another shape
    // (samba-choreo bench formations), where some dancers' steady motions on either side meet the
    // place turned by 150 to 180 degrees while their straight lines turn by less than 120: with the
    // C1 step alone they all but stopped there and turned by 61 to 180 degrees between two frames.
    // Nor do they rush round: the steps beside the place are at most twice the longest of the steps
    // three and four frames from it (here 1.71 at most; 2.74 with the rounding term at 4 H).
    const std::set<std::string> names = {"block-circle-V of 12 at 0.5", "block-circle-V of 12 at 0.7",
                                         "line-circle-block of 25 at 0.5", "line-circle-block of 25 at 0.7",
                                         "circle-line-circle of 25 at 0.5", "circle-line-circle of 25 at 0.7",
                                         "block-V-circle of 25 at 0.3", "block-V-circle of 25 at 0.5",
                                         "block-V-circle of 25 at 0.7", "block-line-circle of 25 at 0.5",
                                         "block-line-circle of 25 at 0.7"};
    int checked = 0;
    for (const NamedChoreography& dance : frontFormationDances()) {
      if (!names.count(dance.name)) continue;
      ++checked;
      CAPTURE(dance.name);
      const Choreography& c = dance.choreography;
      Choreography straight = c;
      straight.settings.motion = Motion::Linear;
      const Result r = steady(c), lines = steady(straight);
      const int k = static_cast<int>(std::find(r.times.begin(), r.times.end(), c.formations[0].t) - r.times.begin());
      for (int i = 0; i < static_cast<int>(c.start.size()); ++i) {
        CAPTURE(i);
        if (throughPlace(lines.frames, k, i, 0).turn < 120) CHECK(throughPlace(r.frames, k, i, 2).turn <= 60);
        CHECK(throughPlace(r.frames, k, i, 3).backtrack <= 1e-9 * size(c));
        auto step = [&](int j) { return (r.frames[j + 1][i] - r.frames[j][i]).norm(); };
        const double around = std::max({step(k - 4), step(k - 3), step(k + 2), step(k + 3)});
        CHECK(std::max(step(k - 1), step(k)) <= 2 * around + 1e-9 * size(c));
      }
    }
    CHECK(checked == static_cast<int>(names.size()));
  }
  SUBCASE("the pull is stiffened within kNearKnotTime of a place (K) holds, and nowhere else") {
    const TwoTurns through(0.4, 40, 60), back(0.5, 80, -80);
    for (const TwoTurns* turn : {&through, &back}) {
      const Frames frames = initialFrames(turn->dance, Motion::Samba);
      const int k = frames.formationAfter[0];
      std::vector<double> stiffened(frames.positions.size() * 6, 1.0);
      stiffenNearKnots(frames, stiffened);
      for (int b = 0; b <= frames.last(); ++b) {
        const double near = std::abs(frames.times[b] - frames.times[k]);
        CAPTURE(b);
        for (int i = 0; i < 6; ++i) {
          const double stiffness = stiffened[b * 6 + i];
          if (turn == &back || near >= kNearKnotTime) CHECK(stiffness == 1);
          else CHECK(stiffness > 1);
          CHECK(stiffness <= 1 + kNearKnotPull);
        }
      }
      // Beside the place, nearly the whole stiffening (the frame is 1/31 of the dance from it).
      if (turn == &through) CHECK(stiffened[(k + 1) * 6] > 1 + 0.9 * kNearKnotPull);
    }
  }
  SUBCASE("how fully (K) holds moves from 1 to 0 across the band, and turns with the dance; its pace") {
    auto through = [](const Choreography& c, int dancer) {
      const Frames frames = initialFrames(c, Motion::Samba);
      return frames.through[frames.formationAfter[0] * static_cast<int>(c.start.size()) + dancer];
    };
    // One dancer from (0, 0) to (100, 0) by t = 0.5 and on by `speed` times as fast at `degrees` to
    // its way in (another dancer far off, standing).
    auto dance = [](double degrees, double speed) {
      Choreography c = choreography({Point(0, 0), Point(5000, 5000)}, {Point(0, 0), Point(5000, 5000)});
      c.settings.radius = 150;
      c.formations.push_back({0.5, {Point(100, 0), Point(5000, 5000)}});
      c.end[0] = Point(100, 0) + 100 * speed * Point(std::cos(degrees * M_PI / 180), std::sin(degrees * M_PI / 180));
      return c;
    };
    CHECK(through(dance(119, 1), 0) == 1);
    CHECK(through(dance(135, 1), 0) > 0);
    CHECK(through(dance(135, 1), 0) < 1);
    CHECK(through(dance(151, 1), 0) == 0);
    // Whatever the speeds on either side; (K) predicts the place at the dancer's pace: the frame
    // intervals on either side weighed by its speeds there, 200 and 200 speed per unit time (on its
    // straight lines: the other dancer is out of reach). Standing after the place (speed 0, as at the
    // end of a hold run backwards) the place is predicted at the sample before it, exactly.
    for (const double speed : {1.0, 0.09, 1 / 0.09, 0.0}) {
      CAPTURE(speed);
      const Choreography c = dance(30, speed);
      CHECK(through(c, 0) == 1);
      const Frames frames = initialFrames(c, Motion::Samba);
      const int k = frames.formationAfter[0];
      const double in = (frames.times[k] - frames.times[k - 1]) * 200;
      const double out = (frames.times[k + 1] - frames.times[k]) * 200 * speed;
      CHECK(frames.pace[k * 2] == doctest::Approx(in / (in + out)).epsilon(1e-9));
      if (speed == 0) CHECK(frames.pace[k * 2] == 1);
      // A standing dancer (its straight lines of no length meet at a right angle, in effect): fully,
      // at the frames' own time of the place.
      CHECK(frames.through[k * 2 + 1] == 1);
      const double own = (frames.times[k] - frames.times[k - 1]) / (frames.times[k + 1] - frames.times[k - 1]);
      CHECK(frames.pace[k * 2 + 1] == doctest::Approx(own).epsilon(1e-12));
    }
    const Choreography band = dance(135, 1);
    CHECK(through(moved(band, 0.7, 2.7, Point(-130, 75)), 0) == doctest::Approx(through(band, 0)).epsilon(1e-12));
  }
}

TEST_CASE("mirrored groups converge: a 100 times finer tolerance moves nothing by 1% of the size") {
  for (const int dancers : {3, 4, 6, 12})
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      Choreography c = mirroredGroup(dancers, 30.0 * static_cast<double>(seed), 40.0 * (seed % 3), seed);
      c.settings.frames = seed % 2 ? 30 : 60;
      Choreography finer = c;
      finer.settings.tolerance /= 100;
      CAPTURE(dancers);
      CAPTURE(seed);
      CHECK(largestDistance(steady(c).frames, steady(finer).frames) <= 0.01 * size(c));
    }
}

TEST_CASE("dragging an end place of lines, blocks, circles, mirrored groups and near half turns: at most one jump") {
  std::vector<NamedChoreography> families{
      {"block 3x3 to a line by rows", blockToLine(3, 3, 40, 40, LineOrder::Rows, false)},
      {"block 6x6 to a line by snake, half spaced", blockToLine(6, 6, 40, 20, LineOrder::Snake, false)},
      {"block 4x4 from a line by columns", blockToLine(4, 4, 40, 40, LineOrder::Columns, true)},
      {"circle of 24 to a line", circleToLine(24, 20 * 24 / M_PI, 40, false)},
      {"line of 4 reversed in place", reversedLine(4, 0)},
      {"two lines of 4 passing", linesPassing(4, 60)},
      {"mirrored group of 12", mirroredGroup(12, 20, 60, 5)},
      {"circle of 16 turned by 178 degrees", rigidTurn(RigidShape::Circle, 16, 178, 1)}};
  const Point drag(0.5, 0.25);
  for (const NamedChoreography& family : families) {
    CAPTURE(family.name);
    Choreography c = family.choreography;
    Result previous = steady(c);
    Choreography finer = c;
    finer.settings.tolerance /= 100;
    CHECK(largestDistance(previous.frames, steady(finer).frames) <= 0.01 * size(c));
    int jumps = 0;
    for (int k = 0; k < 19; ++k) {
      c.end[0] += drag;
      const Result next = steady(c);
      if (largestDistance(previous.frames, next.frames, 0) > 10 * drag.norm()) ++jumps;
      previous = next;
    }
    CHECK(jumps <= 1);
  }
}
