// SPDX-License-Identifier: MIT
// SAMBA (paper, section 5, and docs/solver.md): its closed-form cases, invariance, continuity under
// drags, the stage, convergence, the paper's own Algorithm 1.
#include "core/numerics/affine.h"
#include "core/paper/motions.h"
#include "core/paper/steadiness.h"
#include "core/solver/anchored.h"
#include "core/solver/continuous_prediction.h"
#include "core/solver/samba.h"
#include "formations.h"
#include "matrix_oracle.h"
#include "run_size.h"

#include <doctest/doctest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

using namespace samba;
using namespace samba::testing;

namespace {

Result solve(Choreography c, Motion motion = Motion::Samba) {
  c.settings.motion = motion;
  return steady(c);
}

}  // namespace

TEST_CASE("two dancers: SAMBA gives SPIRAL") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> coordinate(0, 400), offset(-100, 100);
  int checked = 0, exact = 0;
  for (int trial = 0; trial < 400 && checked < 40; ++trial) {
    const Point a(coordinate(rng), coordinate(rng)), b(coordinate(rng), coordinate(rng));
    const Point da(offset(rng), offset(rng)), db(offset(rng), offset(rng));
    const Choreography pair = choreography({a, a + da}, {b, b + db});
    const Point v0 = pair.start[1] - pair.start[0], v1 = pair.end[1] - pair.end[0];
    // Within the radius, at any turn (the group's way round near a half turn, as SPIRAL), and
    // growing or shrinking by at most 20 times (a pace a performer can dance: lisama.h).
    const double growth = v1.norm() / v0.norm();
    if (v0.norm() > 140 || v1.norm() > 140 || growth < 0.05 || growth > 20) continue;
    const Result samba = solve(pair);
    const auto spiral = spiralMotion(pair.start, pair.end, uniformTimes(pair.settings.frames), 150);
    const auto held = onStage(pair, spiral);
    CHECK(largestDistance(samba.frames, held) < 1e-9 * size(pair));
    ++checked;
    exact += held == spiral;
  }
  CHECK(checked == 40);
  // Most pairs spiral within the stage, where SAMBA is SPIRAL itself.
  MESSAGE(exact << " of 40 pairs exact");
  CHECK(exact >= 30);
  SUBCASE("a circular arc when the distance is unchanged") {
    const Choreography same = choreography({Point(100, 100), Point(200, 100)},
                                           {Point(300, 300), Point(300, 400)});
    const Result arc = solve(same);
    for (const Formation& frame : arc.frames) CHECK((frame[1] - frame[0]).norm() == doctest::Approx(100));
  }
  SUBCASE("a dancer whose start equals its end stays put") {
    const Choreography still = choreography({Point(200, 200), Point(300, 220)},
                                            {Point(200, 200), Point(150, 280)});
    for (const Formation& frame : solve(still).frames) CHECK((frame[0] - still.start[0]).norm() < 1e-9);
  }
}

TEST_CASE("three dancers within the radius: SAMBA gives SAM") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coordinate(0, 110);
  int checked = 0, exact = 0;
  for (int trial = 0; trial < 2000 && checked < 40; ++trial) {
    Formation start, end;
    for (int i = 0; i < 3; ++i) start.emplace_back(100 + coordinate(rng), 100 + coordinate(rng));
    for (int i = 0; i < 3; ++i) end.emplace_back(250 + coordinate(rng), 150 + coordinate(rng));
    const Choreography trio = choreography(start, end);
    const Affine b = affineFromTriangle(start[0], start[1], start[2]);
    const Affine c = affineFromTriangle(end[0], end[1], end[2]);
    const auto bInverse = inverse(b);
    if (!bInverse) continue;
    const Eigen::Matrix2d A = compose(c, *bInverse).linear;
    const Turn turn = turnOf(A);
    // Not within 10 degrees of a half turn (where a fit far from a similarity blends both ways
    // round), and a motion a performer can dance at its own pace.
    if (!steadyPowerFactors(A, 0.5) || (turn.sense != 0 && turn.cosine < -std::cos(10 * M_PI / 180)) || !danceable(A)) continue;
    // Triangles far from flat at both ends (a sliver has no well-posed affinity to follow), within
    // the radius all the way (SAM may spread a triangle wider between its ends).
    if (std::abs(b.linear.determinant()) < 2000 || std::abs(c.linear.determinant()) < 2000) continue;
    const auto sam = samMotion(trio.start, trio.end, uniformTimes(30), 150);
    double widest = 0;
    for (const Formation& frame : sam)
      for (int i = 0; i < 3; ++i) widest = std::max(widest, (frame[i] - frame[(i + 1) % 3]).norm());
    if (widest >= 140) continue;
    const Result samba = solve(trio);
    const auto held = onStage(trio, sam);
    CHECK(largestDistance(samba.frames, held) < 1e-9 * size(trio));
    ++checked;
    exact += held == sam;
  }
  CHECK(checked == 40);
  MESSAGE(exact << " of 40 trios exact");
  CHECK(exact >= 30);
}

TEST_CASE("a group moved by an exact affinity follows its steady power, over the whole range") {
  // Stretches up to 5:1 either way, shears up to 2, turns up to 170 degrees with scales from 0.05
  // to 8, and their mixtures, on a 4 x 4 grid all within the radius; oracle: Eigen's MatrixPower
  // of the homogeneous matrix in long double.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0, exact = 0, paced = 0;
  for (int trial = 0; trial < 120; ++trial) {
    Eigen::Matrix2d L = Eigen::Matrix2d::Identity();
    const int parts = 1 + trial % 4;
    int order[4] = {0, 1, 2, 3};
    std::shuffle(order, order + 4, rng);
    for (int p = 0; p < parts; ++p) {
      Eigen::Matrix2d m;
      const double along = unit(rng) * M_PI;
      const Eigen::Matrix2d axes = Eigen::Rotation2Dd(along).toRotationMatrix();
      if (order[p] == 0) {
        const double s = std::exp((2 * unit(rng) - 1) * std::log(5.0));
        m << s, 0, 0, unit(rng) < 0.5 ? 1 / s : 1;
        m = axes * m * axes.transpose();
      } else if (order[p] == 1) {
        m << 1, 4 * unit(rng) - 2, 0, 1;
        m = axes * m * axes.transpose();
      } else if (order[p] == 2) {
        const double scale = std::exp(std::log(0.05) + unit(rng) * std::log(8 / 0.05));
        m = scale * Eigen::Rotation2Dd((2 * unit(rng) - 1) * 170 * M_PI / 180).toRotationMatrix();
      } else {
        m = std::exp(std::log(0.05) + unit(rng) * std::log(8 / 0.05)) * Eigen::Matrix2d::Identity();
      }
      L = m * L;
    }
    const Turn turn = turnOf(L);
    if (!steadyPowerFactors(L, 0.5) || (turn.sense != 0 && turn.cosine < -std::cos(10 * M_PI / 180))) continue;
    if (!danceable(L)) {
      ++paced;
      continue;
    }
    Choreography group = gridToTurnedGrid(0.9);
    const Point shift(250 * unit(rng) - 125, 250 * unit(rng) - 125);
    for (size_t i = 0; i < group.start.size(); ++i) group.end[i] = L * group.start[i] + shift;
    // Every dancer within the radius of every other at both ends, so at every frame between.
    group.settings.radius = std::max(1000.0, 2 * size(group));
    Eigen::Matrix<long double, 3, 3> a = Eigen::Matrix<long double, 3, 3>::Identity();
    a.topLeftCorner<2, 2>() = L.cast<long double>();
    a.topRightCorner<2, 1>() = shift.cast<long double>();
    const Result samba = solve(group);
    const int f = group.settings.frames;
    std::vector<long double> times;
    for (int k = 1; k <= f; ++k) times.push_back(static_cast<long double>(k) / (f + 1));
    const auto powers = matrixPowers(a, times);
    std::vector<Formation> steadyPower(f + 2);
    steadyPower.front() = group.start;
    steadyPower.back() = group.end;
    for (int k = 1; k <= f; ++k) {
      const Eigen::Matrix3d at = powers[k - 1].cast<double>();
      for (size_t i = 0; i < group.start.size(); ++i)
        steadyPower[k].push_back(at.topLeftCorner<2, 2>() * group.start[i] + at.topRightCorner<2, 1>());
    }
    // Where the steady power swings out past the stage (a turn near 170 degrees with a scale far
    // from 1 spirals about a point off the grid), SAMBA Studio holds it on the stage.
    const auto held = onStage(group, steadyPower);
    CAPTURE(L);
    CHECK(largestDistance(samba.frames, held) < 1e-9 * size(group));
    ++checked;
    exact += held == steadyPower;
  }
  CHECK(checked > 80);
  MESSAGE(exact << " of " << checked << " affinities exact, " << paced << " outside the band a performer can dance");
  CHECK(exact >= 0.8 * checked);
}

TEST_CASE("a rotated, translated and scaled input gives the same transform of the output") {
  const double angle = 0.7, scale = 2.5;
  const Point shift(-130, 75);
  auto transform = [&](const Point& p) { return Point(scale * rotated(p, angle) + shift); };
  for (const Choreography& original :
       {lineToCircle(12), randomPair(14, 5), twoClusters(3, 500), gridToTurnedGrid(0.9),
        lineBesideCircle(11, 70, 200, 270, 105), reversedLine(10, 40)}) {
    Choreography moved = original;
    for (Point& p : moved.start) p = transform(p);
    for (Point& p : moved.end) p = transform(p);
    moved.settings.radius = original.settings.radius * scale;
    moved.stage.scale *= scale;
    const Result a = steady(original), b = steady(moved);
    CAPTURE(original.start.size());
    // The stage's box is square to the floor, not to the dance: samples it bends are left out.
    size_t compared = 0, samples = 0;
    for (size_t k = 0; k < a.frames.size(); ++k)
      for (size_t i = 0; i < a.frames[k].size(); ++i) {
        ++samples;
        if (mayBeBent(original, a.frames[k][i]) || mayBeBent(moved, b.frames[k][i])) continue;
        CHECK((transform(a.frames[k][i]) - b.frames[k][i]).norm() < 1e-9 * size(moved));
        ++compared;
      }
    CHECK(compared > samples / 2);
  }
}

namespace {

// Over 19 drags of dancer 0's end by (0.5, 0.25): in how many another dancer's path moved by more
// than ten times the drag.
int jumpsUnderDrags(Choreography c) {
  const Point drag(0.5, 0.25);
  Result previous = steady(c);
  int jumps = 0;
  for (int k = 0; k < 19; ++k) {
    c.end[0] += drag;
    const Result next = steady(c);
    if (largestDistance(previous.frames, next.frames, 0) > 10 * drag.norm()) ++jumps;
    previous = next;
  }
  return jumps;
}

}  // namespace

TEST_CASE("dragging one end moves the others continuously") {
  // In at most one of the drags (a switch of the way round).
  const std::vector<NamedChoreography> families = dragFamilies();
  for (size_t index = 0; index < families.size(); ++index) {
    if (!runs(index, 3)) continue;
    const NamedChoreography& family = families[index];
    CAPTURE(family.name);
    CHECK(jumpsUnderDrags(family.choreography) <= 1);
  }
}

// That the steady solver's frames stay within a quarter of the held box's diagonal is contain()'s
// guarantee (containment.h), checked with the solver in test_containment.cpp: the cases below test
// what containment cannot give, that the passes converge and stay put under drags.
TEST_CASE("dragging and converged: the drag families at random sizes and offsets") {
  // Seed 9 of dragVariants: while kappa was only doubled after a stall (no bisection, anchored.cpp),
  // a line of 8 beside its circle there jumped on 4 of the drags, by up to 14 units.
  const std::vector<NamedChoreography> variants = dragVariants(9);
  for (size_t index = 0; index < variants.size(); ++index) {
    if (!runs(index, 5)) continue;
    const NamedChoreography& family = variants[index];
    const Choreography& c = family.choreography;
    const Result r = steady(c);
    Choreography tighter = c;
    tighter.settings.tolerance /= 100;
    CAPTURE(family.name);
    CHECK(jumpsUnderDrags(c) <= 1);
    CHECK(r.passes < c.settings.maxPasses);
    CHECK(largestDistance(r.frames, steady(tighter).frames) <= 0.01 * heldBox(c).diagonal());
  }
}

TEST_CASE("converged: the drag families") {
  const std::vector<NamedChoreography> families = dragFamilies();
  for (size_t index = 0; index < families.size(); ++index) {
    if (!runs(index, 3)) continue;
    const NamedChoreography& family = families[index];
    const Choreography& c = family.choreography;
    const Result r = steady(c);
    Choreography tighter = c;
    tighter.settings.tolerance /= 100;
    const Result t = steady(tighter);
    CAPTURE(family.name);
    CHECK(r.passes < c.settings.maxPasses);
    CHECK(largestDistance(r.frames, t.frames) <= 0.01 * heldBox(c).diagonal());
    CHECK(t.passes >= r.passes);
  }
}

TEST_CASE("converged: 400 random dances of every kind") {
  int capped = 0, moved = 0;
  const unsigned dances = static_cast<unsigned>(sized(400, 80));
  for (unsigned seed = 1; seed <= dances; ++seed) {
    const Choreography c = randomDance(seed);
    const Result r = steady(c);
    CAPTURE(seed);
    REQUIRE(allFinite(r.frames));
    CHECK(r.frames.front() == c.start);
    CHECK(r.frames.back() == c.end);
    if (r.passes >= c.settings.maxPasses) ++capped;
    if (seed % 4 == 0) {
      Choreography tighter = c;
      tighter.settings.tolerance /= 100;
      if (largestDistance(r.frames, steady(tighter).frames) > 0.01 * heldBox(c).diagonal()) ++moved;
    }
  }
  CHECK(capped == 0);
  CHECK(moved == 0);
}

TEST_CASE("the solution satisfies the anchored equations and is steadier than the first pass") {
  // (A) of anchored.h at the returned frames, each sample against its own spread-1 prediction,
  // written out: (1 + e) P = Q(P) + e F to within the tolerance's scale, e stiffened for a dancer
  // whose first pass travels more than 3 radii (in the clusters 500 apart, every dancer), and for a
  // sample whose first-pass neighbours pass it faster than 1.5 radii per unit time.
  int stiffened = 0, passed = 0;
  for (const Choreography& c : {lineToCircle(12), randomPair(25, 7), twoClusters(3, 500)}) {
    Choreography tight = c;
    tight.settings.tolerance = 1e-10;
    const Result r = steady(tight);
    const auto first = solve(c, Motion::Lisama).frames;
    const int last = static_cast<int>(r.frames.size()) - 1;
    const double h = 1.0 / last;
    const int sense = groupSense(c.start, c.end);
    double worst = 0;
    Neighbours scratch;
    for (int i = 0; i < static_cast<int>(c.start.size()); ++i) {
      double length = 0;
      for (int b = 1; b <= last; ++b) length += (first[b][i] - first[b - 1][i]).norm();
      const double travel = std::max(1.0, std::pow(length / 450, 2));
      if (length > 450) ++stiffened;
      for (int b = 1; b < last; ++b) {
        findNeighbours(first[b], i, 150, scratch);
        double squares = 0, weight = 0;
        for (int j = 0; j < scratch.count; ++j) {
          const int k = scratch.neighbour[j];
          const Point relative = (first[b + 1][k] - first[b - 1][k]) - (first[b + 1][i] - first[b - 1][i]);
          squares += scratch.weight[j] * (relative / (2 * h)).squaredNorm();
          weight += scratch.weight[j];
        }
        const double passing = std::max(1.0, squares / std::max(weight, 1e-3) / (225.0 * 225.0));
        if (passing > 1) ++passed;
        const double e = kAnchor * travel * passing * h * h / 2;
        findNeighbours(r.frames[b], i, 150, scratch);
        const LocalFit fit = fitLocal(r.frames[b - 1], r.frames[b + 1], i, scratch);
        // A fit between neighbouring frames spans 2 / last of the dance (paceBand).
        const Point q = r.frames[b - 1][i] +
                        predictionFactor(fit, 0.5, sense, paceBand(2 * h)) * (r.frames[b + 1][i] - r.frames[b - 1][i]);
        worst = std::max(worst, ((1 + e) * r.frames[b][i] - q - e * first[b][i]).norm());
      }
    }
    CHECK(worst < 1e-7 * size(c));
  }
  CHECK(stiffened == 16);
  CHECK(passed > 0);
  // Measured with the paper's own steadiness error, which the solver's choices do not change.
  int steadier = 0;
  std::vector<Choreography> structured{lineToCircle(12), twoClusters(3, 500), gridToTurnedGrid(0.9)};
  Choreography lineToV = lineToCircle(12);
  for (int i = 0; i < 12; ++i) lineToV.end[i] = Point(40 + 320.0 * i / 11, 100 + std::abs(i - 5.5) * 20);
  structured.push_back(lineToV);
  for (const Choreography& c : structured) {
    const Result first = solve(c, Motion::Lisama), r = steady(c);
    CHECK(steadinessError(r.frames, r.times, 150) <= steadinessError(first.frames, first.times, 150));
  }
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Choreography c = randomPair(10 + (seed * 7) % 41, seed);
    if (steady(c).error < solve(c, Motion::Lisama).error) ++steadier;
  }
  CHECK(steadier >= 18);
}

TEST_CASE("turned crowds converge at the first kappa: far travellers' pull is stiffened") {
  // At a constant density the edge dancers of a turned square travel the farther the larger the
  // crowd; with one pull for every dancer the crowds of 2000 and more stalled at kappa 100 and
  // restarted with a stronger pull for all (docs/solver.md).
  for (const int dancers : {2000, 3000})
    for (const std::uint64_t seed : {3, 4}) {
      if (reducedRun() && seed != 3) continue;
      const Choreography c = crowd(dancers, true, seed);
      Frames frames = initialFrames(c, Motion::Samba, Prediction::Continuous);
      int farTravellers = 0;
      for (int i = 0; i < dancers; ++i) {
        double length = 0;
        for (size_t b = 1; b < frames.positions.size(); ++b)
          length += (frames.positions[b][i] - frames.positions[b - 1][i]).norm();
        farTravellers += length > 3 * c.settings.radius;
      }
      const AnchoredSolve solve =
          solveAnchored(frames, c.settings.radius, c.settings.tolerance, c.settings.maxPasses, size(c));
      CAPTURE(dancers);
      CAPTURE(seed);
      CHECK(farTravellers > dancers / 10);
      CHECK(solve.anchor == kAnchor);
      CHECK(solve.passes < 40);
    }
}

TEST_CASE("random crowds converge at the first kappa: the pull is stiffened where neighbours pass fast") {
  // Start and end drawn independently: the neighbours of a sample pass it at several radii per unit
  // time, and with the travel stiffening alone the crowds of 500 and 1000 converged only after 3 to
  // 6 stalls, in 119 to 152 passes (these four; docs/solver.md). Now the crowds of 1000 converge at
  // kappa 100 (12 seeds of 12), and those of 500 in fewer attempts (9 of 12 at kappa 100, the others
  // in 55 to 61 passes).
  for (const int dancers : {500, 1000})
    for (const std::uint64_t seed : {3, 4}) {
      if (reducedRun() && seed != 3) continue;
      const Choreography c = crowd(dancers, false, seed);
      Frames frames = initialFrames(c, Motion::Samba, Prediction::Continuous);
      const AnchoredSolve solve =
          solveAnchored(frames, c.settings.radius, c.settings.tolerance, c.settings.maxPasses, size(c));
      CAPTURE(dancers);
      CAPTURE(seed);
      if (dancers == 1000) {
        CHECK(solve.anchor == kAnchor);
        CHECK(solve.passes < 40);
      }
      CHECK(solve.passes < 100);
    }
  // The bench's random 2000, whose attempts one loose fit near a half turn held up to kappa 25,600
  // (lisama.cpp, kLooseNormalityMargin).
  const Choreography c = crowd(2000, false, kBenchSeed + 2000);
  Frames frames = initialFrames(c, Motion::Samba, Prediction::Continuous);
  const AnchoredSolve solve =
      solveAnchored(frames, c.settings.radius, c.settings.tolerance, c.settings.maxPasses, size(c));
  CHECK(solve.anchor == kAnchor);
  CHECK(solve.passes < 40);
}

TEST_CASE("the passing stiffening: one for a group turning slower than 1.5 radians per unit time, the square of the neighbours' speed beyond") {
  const double radius = 10, dt = 0.1;
  // A small grid turned about its centre at angular speed omega between two frames dt apart: a
  // neighbour d away passes at the chord's speed 2 sin(omega dt / 2) / dt * d.
  auto turned = [](double angle) {
    Formation f;
    const Eigen::Rotation2Dd rotation(angle);
    for (int x = -2; x <= 2; ++x)
      for (int y = -2; y <= 2; ++y) f.push_back(rotation * Point(2.0 * x, 2.0 * y));
    return f;
  };
  Neighbours neighbours;
  for (const double omega : {1.0, 1.49, 3.0, 6.0}) {
    const Formation before = turned(-omega * dt / 2), now = turned(0), after = turned(omega * dt / 2);
    const double speed = 2 * std::sin(omega * dt / 2) / dt;
    for (int i = 0; i < static_cast<int>(now.size()); ++i) {
      findNeighbours(now, i, radius, neighbours);
      double squares = 0, weight = 0;
      for (int j = 0; j < neighbours.count; ++j) {
        squares += neighbours.weight[j] * (now[neighbours.neighbour[j]] - now[i]).squaredNorm();
        weight += neighbours.weight[j];
      }
      const double expected = std::max(1.0, speed * speed * squares / weight / (1.5 * 1.5 * radius * radius));
      CAPTURE(omega);
      CHECK(passingStiffness(before, after, dt, i, neighbours, radius) == doctest::Approx(expected).epsilon(1e-12));
      if (omega < 1.5) CHECK(passingStiffness(before, after, dt, i, neighbours, radius) == 1);
    }
  }
  // Two dancers crossing head on at 40 radii per unit time: (40 / 1.5)^2 while the other is in
  // the radius with weight over kLeastWeight, then falling continuously to 1 as it leaves.
  double previous = 0;
  for (const double gap : {0.0, 5.0, 9.0, 9.5, 9.8, 9.95, 9.99, 10.0}) {
    const Formation before{Point(0, 0), Point(gap + 20, 0)}, now{Point(0, 0), Point(gap, 0)},
        after{Point(0, 0), Point(gap - 20, 0)};
    const Formation movingBefore{before[0] - Point(10, 0), before[1] - Point(10, 0)};
    const Formation movingAfter{after[0] + Point(10, 0), after[1] + Point(10, 0)};
    findNeighbours(now, 0, radius, neighbours);
    const double weight = neighbours.count ? neighbours.weight[0] : 0;
    const double full = (400.0 * 400.0) / (15.0 * 15.0);
    const double c = passingStiffness(movingBefore, movingAfter, dt, 0, neighbours, radius);
    CAPTURE(gap);
    CHECK(c == doctest::Approx(std::max(1.0, full * weight / std::max(weight, kLeastWeight))).epsilon(1e-12));
    if (weight >= kLeastWeight) CHECK(c == doctest::Approx(full).epsilon(1e-12));
    if (previous > 0) CHECK(c <= previous);
    previous = c;
  }
  CHECK(previous == 1);
  // Scaled, turned and moved with the radius: the same stiffening (time is not scaled).
  Formation before = turned(-0.4), now = turned(0), after = turned(0.4);
  for (Point& p : after) p += Point(0.3 * p.y() * p.y(), 0);
  auto transformed = [](const Formation& f) {
    Formation g;
    for (const Point& p : f) g.push_back(Eigen::Rotation2Dd(2.1) * (7 * p) + Point(-300, 45));
    return g;
  };
  Neighbours moved;
  for (int i = 0; i < static_cast<int>(now.size()); ++i) {
    findNeighbours(now, i, radius, neighbours);
    findNeighbours(transformed(now), i, 7 * radius, moved);
    const double c = passingStiffness(before, after, dt, i, neighbours, radius);
    CHECK(c > 1);
    CHECK(passingStiffness(transformed(before), transformed(after), dt, i, moved, 7 * radius) ==
          doctest::Approx(c).epsilon(1e-9));
  }
}

TEST_CASE("passes, history, the pass cap and the first pass alone") {
  Choreography c = randomPair(12, 9);
  c.settings.maxPasses = 3;
  const Result capped = steady(c);
  CHECK(capped.passes == 3);
  CHECK(capped.history.size() == 3);
  const Result lisama = solve(c, Motion::Lisama);
  CHECK(lisama.passes == 1);
  CHECK(lisama.history.size() == 1);
  CHECK(largestDistance(lisama.frames, firstPassMotion(c.start, c.end, uniformTimes(30), 150)) == 0);
  // The first pass's error opens the history.
  CHECK(capped.history.front() == lisama.error);
  c.settings.maxPasses = 0;
  const Result none = steady(c);
  CHECK(none.passes == 0);
  CHECK(largestDistance(none.frames, linearMotion(c.start, c.end, uniformTimes(30))) == 0);
}

TEST_CASE("the paper's Algorithm 1: halving and fixed spreads, stopped at its error threshold") {
  for (const Choreography& base : {lineToCircle(12), randomPair(20, 3)}) {
    Choreography c = base;
    c.settings.solver = Solver::Paper;
    const double threshold = c.settings.tolerance * size(c) * size(c);
    const Result halving = steady(c);
    CHECK(halving.passes < c.settings.maxPasses);
    CHECK(halving.history.back() <= threshold);
    CHECK(halving.error == halving.history.back());
    // The spread goes 8, 4, 2, 1: the passes from the fifth on, but the last, are above it.
    for (int k = 4; k + 1 < halving.passes; ++k) CHECK(halving.history[k] > threshold);
    c.settings.schedule = Schedule::Fixed;
    c.settings.spread = 1;
    c.settings.maxPasses = 40;
    const Result fixed = steady(c);
    CHECK(fixed.history.back() < fixed.history.front());
    // One pass of Algorithm 1 at spread 1 from the paper's first pass, written out: every frame in
    // turn moves half way towards the paper's prediction from its (already moved) neighbours.
    c.settings.maxPasses = 2;
    const Result one = steady(c);
    auto expected = firstPassMotion(base.start, base.end, uniformTimes(30), 150, Prediction::Paper);
    FitScratch scratch;
    Formation q;
    for (int b = 1; b + 1 < static_cast<int>(expected.size()); ++b) {
      predictFormation(expected[b - 1], expected[b], expected[b + 1], 0.5, 150, scratch, q);
      for (size_t i = 0; i < q.size(); ++i) expected[b][i] += 0.5 * (q[i] - expected[b][i]);
    }
    CHECK(largestDistance(one.frames, expected) == 0);
  }
}

TEST_CASE("the pass observer hears each pass as it ends, with the error history records") {
  for (const Solver solver : {Solver::Steady, Solver::Paper}) {
    Choreography c = lineToCircle(12);
    c.settings.solver = solver;
    std::vector<std::pair<int, double>> heard;
    const Result result = steady(c, 1, [&heard](int pass, double error) { heard.emplace_back(pass, error); });
    REQUIRE(!heard.empty());
    // One call a pass, numbered from the first pass on, each with its entry of the history; the
    // converged last pass's entry may be made after the passes.
    CHECK(heard.size() + 1 >= result.history.size());
    CHECK(heard.size() <= result.history.size());
    for (size_t p = 0; p < heard.size(); ++p) {
      CHECK(heard[p].first == static_cast<int>(p) + 1);
      CHECK(heard[p].second == result.history[p]);
    }
    // Listening changes nothing.
    const Result unheard = steady(c, 1);
    CHECK(unheard.passes == result.passes);
    CHECK(largestDistance(unheard.frames, result.frames) == 0);
  }
}

TEST_CASE("one thread and two give the same bits") {
  for (const Choreography& c : {randomPair(60, 4), lineToCircle(40), randomDance(11)}) {
    const Result one = steady(c, 1), two = steady(c, 2), three = steady(c, 3);
    for (const Result* other : {&two, &three}) {
      REQUIRE(other->frames.size() == one.frames.size());
      for (size_t k = 0; k < one.frames.size(); ++k)
        CHECK(std::memcmp(one.frames[k].data(), other->frames[k].data(), one.frames[k].size() * sizeof(Point)) == 0);
      CHECK(std::memcmp(one.history.data(), other->history.data(), one.history.size() * sizeof(double)) == 0);
      CHECK(one.passes == other->passes);
    }
  }
  // The result says how many shared the passes: as asked, for 60 dancers of 32 frames.
  const Choreography pair = randomPair(60, 4);
  CHECK(steady(pair, 1).threads == 1);
  CHECK(steady(pair, 3).threads == 3);
}

TEST_CASE("degenerate input is solved with finite output and exact ends") {
  const std::vector<Choreography> cases{
      choreography({Point(10, 10), Point(10, 10), Point(50, 60)},
                   {Point(90, 10), Point(90, 10), Point(20, 30)}),                    // coincident
      choreography({Point(10, 10)}, {Point(300, 200)}),                              // one dancer
      choreography({Point(10, 10), Point(60, 10), Point(10, 70)},
                   {Point(10, 10), Point(60, 10), Point(10, 70)}),                    // nobody moves
      choreography({Point(10, 10), Point(60, 10), Point(10, 70), Point(90, 90)},
                   {Point(200, 200), Point(200, 200), Point(200, 200), Point(200, 200)}),  // one spot
      lineToCircle(8),
      choreography({Point(0, 0), Point(50, 0), Point(100, 0), Point(150, 0)},
                   {Point(0, 100), Point(50, 100), Point(100, 100), Point(150, 100)}),  // a line
  };
  for (const Choreography& c : cases) {
    for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
      const Result r = solve(c, motion);
      CHECK(allFinite(r.frames));
      CHECK(std::isfinite(r.error));
      CHECK(r.frames.front() == c.start);
      CHECK(r.frames.back() == c.end);
    }
  }
  // Where the frames are known: nobody who does not move moves, whatever the motion.
  const Choreography& still = cases[2];
  for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
    const Result r = solve(still, motion);
    REQUIRE(r.frames.size() == static_cast<size_t>(still.settings.frames + 2));
    for (const Formation& frame : r.frames) CHECK(largestDistance({frame}, {still.start}) < 1e-12 * size(still));
    // Frames that do not change are as steady as frames can be: the paper's error of them is 0.
    CHECK(r.error < 1e-24 * size(still) * size(still));
  }
  // A line carried across the stage: a translation, which every motion keeps, as steady as still.
  const Choreography& carried = cases[5];
  for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
    const Result r = solve(carried, motion);
    CHECK(largestDistance(r.frames, linearMotion(carried.start, carried.end, uniformTimes(carried.settings.frames))) <
          1e-12 * size(carried));
    CHECK(r.error < 1e-24 * size(carried) * size(carried));
  }
  // Four dancers closing onto one spot: a similarity that shrinks the group to nothing moves each
  // straight to the spot at constant speed, as LINEAR does; SAMBA may bend the paths, and is then
  // the steadier by the paper's measure.
  const Choreography& spot = cases[3];
  const std::vector<double> times = uniformTimes(spot.settings.frames);
  const auto straight = linearMotion(spot.start, spot.end, times);
  for (Motion motion : {Motion::Linear, Motion::Lisama}) {
    const Result r = solve(spot, motion);
    CHECK(largestDistance(r.frames, straight) < 1e-12 * size(spot));
  }
  CHECK(steadinessError(solve(spot).frames, times, 150) <= steadinessError(straight, times, 150));
}

TEST_CASE("pins are met exactly, at their own time, and nothing diverges") {
  Choreography c = randomPair(14, 23);
  c.pins = {{3, 0.5, Point(200, 200)}, {3, 0.8, Point(250, 120)}, {7, 0.33, Point(60, 300)}};
  for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
    const Result r = solve(c, motion);
    CHECK(allFinite(r.frames));
    REQUIRE(r.times.size() == r.frames.size());
    for (const Pin& pin : c.pins) {
      const auto k = std::find(r.times.begin(), r.times.end(), pin.t) - r.times.begin();
      REQUIRE(k < static_cast<long>(r.times.size()));
      CHECK(r.frames[k][pin.dancer] == pin.at);
    }
    CHECK(r.frames.front() == c.start);
    CHECK(r.frames.back() == c.end);
    // The paths keep near the places, where the stage's containment moves nothing (within 0.2 of
    // the held box's diagonal, containment.h): it cannot hide a path thrown off by a pin.
    CHECK(outsideHeldBox(c, r.frames) <= 0.2);
  }
}

TEST_CASE("a pair far from a pinned group still spirals") {
  Choreography c = choreography({Point(0, 0), Point(60, 0), Point(30, 50), Point(1000, 1000),
                                 Point(1100, 1000)},
                                {Point(100, 20), Point(160, 60), Point(90, 90), Point(1200, 1100),
                                 Point(1150, 1200)});
  c.pins = {{0, 0.41, Point(40, 80)}};
  const Result r = steady(c);
  const Formation pairStart{c.start[3], c.start[4]}, pairEnd{c.end[3], c.end[4]};
  const auto spiral = spiralMotion(pairStart, pairEnd, r.times, 150);
  for (size_t k = 0; k < r.frames.size(); ++k) {
    CHECK((r.frames[k][3] - spiral[k][0]).norm() < 1e-9 * 1200);
    CHECK((r.frames[k][4] - spiral[k][1]).norm() < 1e-9 * 1200);
  }
}

TEST_CASE("key formations are met exactly and nothing leaves the stage") {
  Choreography dance = lineToCircle(10);
  Formation v;
  for (int i = 0; i < 10; ++i) v.emplace_back(100 + 60 * i, 150 + std::abs(i - 4.5) * 30);
  dance.formations = {{0.5, dance.end}};
  dance.end = v;
  const Result samba = steady(dance), linear = solve(dance, Motion::Linear);
  const auto k = std::find(samba.times.begin(), samba.times.end(), 0.5) - samba.times.begin();
  REQUIRE(k < static_cast<long>(samba.times.size()));
  CHECK(samba.frames[k] == dance.formations[0].at);
  CHECK(linear.frames[k] == dance.formations[0].at);
  CHECK(allFinite(samba.frames));
  CHECK(samba.passes < dance.settings.maxPasses);
  // Nothing leaves the box of the places by as much as the stage's containment would move.
  CHECK(outsideHeldBox(dance, samba.frames) <= 0.2);
}
