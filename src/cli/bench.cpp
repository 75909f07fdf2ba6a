// SPDX-License-Identifier: MIT
// bench.cpp: see bench.h.
#include "bench.h"

#include "output.h"
#include "samples/measures.h"
#include "samples/samples.h"

#include "core/model/choreography_json.h"
#include "core/model/stage.h"
#include "core/model/validation.h"
#include "core/numerics/parallel.h"
#include "core/solver/containment.h"
#include "core/solver/samba.h"
#include "core/tools/assignment.h"
#include "core/tools/checks.h"
#include "core/tools/proof.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace samba::cli {

namespace {

// Rounds to 1 / scale (scale a power of ten). Dividing the integer by the exact scale gives the double
// nearest to the decimal, which the JSON writer then prints short (58419 * 1e-5 would not be).
double rounded(double value, double scale) { return std::round(value * scale) / scale; }

// Median wall time of a whole solve over repeated runs: at least 5 runs and about 0.5 s.
double medianMilliseconds(const samba::Choreography& choreography, samba::Result& result) {
  using Clock = std::chrono::steady_clock;
  constexpr int kMinRuns = 5;
  constexpr double kMinSeconds = 0.5;
  std::vector<double> milliseconds;
  double totalSeconds = 0;
  while (static_cast<int>(milliseconds.size()) < kMinRuns || totalSeconds < kMinSeconds) {
    Clock::time_point begin = Clock::now();
    result = samba::steady(choreography);
    std::chrono::duration<double> elapsed = Clock::now() - begin;
    milliseconds.push_back(elapsed.count() * 1000);
    totalSeconds += elapsed.count();
  }
  std::sort(milliseconds.begin(), milliseconds.end());
  size_t middle = milliseconds.size() / 2;
  return milliseconds.size() % 2 ? milliseconds[middle]
                                 : (milliseconds[middle - 1] + milliseconds[middle]) / 2;
}

// Each bench case to convergence with the default solver, and with the paper's Algorithm 1 beside
// it (the same case, settings.solver paper).
int runBench() {
  for (const samba::BenchCase& benchCase : samba::benchCases()) {
    samba::Result result, paper;
    const double median = medianMilliseconds(benchCase.choreography, result);
    samba::Choreography paperCase = benchCase.choreography;
    paperCase.settings.solver = samba::Solver::Paper;
    const double paperMedian = medianMilliseconds(paperCase, paper);
    nlohmann::ordered_json line = {
        {"case", benchCase.name},
        {"dancers", benchCase.choreography.start.size()},
        {"frames", benchCase.choreography.settings.frames},
        {"passes", result.passes},
        {"error", result.error},
        {"ms", rounded(median, 1e3)},
        {"msPerPass", rounded(median / std::max(result.passes, 1), 1e5)},
        {"paperPasses", paper.passes},
        {"paperError", paper.error},
        {"paperMs", rounded(paperMedian, 1e3)}};
    int written = writeOutput(line.dump());
    if (written != 0) return written;
  }
  return 0;
}

// Line to circle and random pairs of 10 to 100 dancers solved on one thread and on two by turns,
// 21 times each: the median times, from which parallel.h's kThreadedSamples is chosen.
int runThreadsBench() {
  for (int dancers : {10, 15, 20, 30, 100})
    for (const bool random : {false, true}) {
      const samba::Choreography c = random ? samba::randomPair(dancers, samba::kBenchSeed) : samba::lineToCircle(dancers);
      std::vector<double> one, two;
      int passes = 0;
      for (int run = 0; run < 21; ++run)
        for (int threads : {1, 2}) {
          using Clock = std::chrono::steady_clock;
          const Clock::time_point begin = Clock::now();
          passes = samba::steady(c, threads).passes;
          (threads == 1 ? one : two).push_back(std::chrono::duration<double, std::milli>(Clock::now() - begin).count());
        }
      std::sort(one.begin(), one.end());
      std::sort(two.begin(), two.end());
      const nlohmann::ordered_json line = {{"case", random ? "random" : "line-circle"},
                                           {"dancers", dancers},
                                           {"samples", dancers * (c.settings.frames + 2)},
                                           {"passes", passes},
                                           {"ms", rounded(one[10], 1e3)},
                                           {"msThreads2", rounded(two[10], 1e3)},
                                           {"ratio", rounded(two[10] / one[10], 100)}};
      if (int written = writeOutput(line.dump()); written != 0) return written;
    }
  return 0;
}

// One crowd solved to convergence on one thread and on `threads` (0: every core), written as a line
// with the time per pass.
int writeCrowdLine(nlohmann::ordered_json line, const samba::Choreography& crowd, int threads) {
  const int many = samba::threadsToUse(threads);
  line["dancers"] = crowd.start.size();
  line["frames"] = crowd.settings.frames;
  for (int t : {1, many}) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point begin = Clock::now();
    const samba::Result result = samba::steady(crowd, t);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
    const std::string suffix = t == 1 ? "" : "Threads" + std::to_string(t);
    line["passes"] = result.passes;
    line["ms" + suffix] = rounded(ms, 10);
    line["msPerPass" + suffix] = rounded(ms / std::max(result.passes, 1), 100);
    if (many == 1) break;
  }
  return writeOutput(line.dump());
}

// The crowd cases (samples.h) to convergence, a line each (docs/history.md fits the log-log slope
// of the time per pass against the dancers).
int runCrowdBench(int threads) {
  for (const samba::BenchCase& crowdCase : samba::crowdCases()) {
    const int written = writeCrowdLine({{"case", crowdCase.name}}, crowdCase.choreography, threads);
    if (written != 0) return written;
  }
  return 0;
}

// The cost of a pass on the crowd cases apart from a solve's setup and first pass (which cost about
// four later passes at every size, so that time over passes depends on how many passes a case
// takes): each case on one thread capped at 2 and at 8 passes in all, the median of five runs of
// each, and their difference over the 6 passes between. The tolerance is 0, so that no case
// converges before its cap: a converged solve skips its last pass's fits (the random 4000, which
// converged at 8 passes, was measured with a sixth of its fits missing).
int runPassCostBench() {
  constexpr int kFewer = 2, kMore = 8, kRuns = 5;
  for (const samba::BenchCase& crowdCase : samba::crowdCases()) {
    auto medianMs = [&](int passes, int& taken) {
      samba::Choreography capped = crowdCase.choreography;
      capped.settings.maxPasses = passes;
      capped.settings.tolerance = 0;
      std::vector<double> ms;
      for (int run = 0; run < kRuns; ++run) {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point begin = Clock::now();
        taken = samba::steady(capped, 1).passes;
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - begin).count());
      }
      std::sort(ms.begin(), ms.end());
      return ms[kRuns / 2];
    };
    int fewerTaken = 0, moreTaken = 0;
    const double fewer = medianMs(kFewer, fewerTaken), more = medianMs(kMore, moreTaken);
    nlohmann::ordered_json line = {{"case", crowdCase.name},
                                   {"dancers", crowdCase.choreography.start.size()},
                                   {"passes", moreTaken},
                                   {"msFewer", rounded(fewer, 10)},
                                   {"msMore", rounded(more, 10)},
                                   {"msPerPass", rounded((more - fewer) / std::max(moreTaken - fewerTaken, 1), 100)}};
    if (int written = writeOutput(line.dump()); written != 0) return written;
  }
  return 0;
}

// A crowd as the crowd bench draws its cases (samba::crowd; the cases' seeds are kBenchSeed + dancers),
// timed as they are, so that a crowd at any size and seed can be measured again; or, with `write`,
// written as a choreography file, for a whole process or the browser's build to be timed on.
int runOneCrowdBench(const std::string& kind, int dancers, std::uint64_t seed, int threads, bool write) {
  const samba::Choreography crowd = samba::crowd(dancers, kind == "turn", seed);
  if (write) return writeOutput(samba::writeChoreography(crowd));
  return writeCrowdLine({{"case", "crowd-" + kind}, {"seed", seed}}, crowd, threads);
}

// The spacing and speed checks and the separation proof on the crowd cases moved in straight lines
// (the motion is not what is timed): the checks' time and the proof's (its straight lines solved
// too), medians of five runs, the warnings found and the closest approach, per crowd size.
int runChecksBench() {
  for (const samba::BenchCase& crowdCase : samba::crowdCases()) {
    samba::Choreography c = crowdCase.choreography;
    c.settings.motion = samba::Motion::Linear;
    const samba::Result result = samba::steady(c);
    std::vector<double> times, proofTimes;
    samba::DanceChecks checks;
    samba::SeparationProof proof;
    using Clock = std::chrono::steady_clock;
    const auto since = [](Clock::time_point begin) {
      return std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
    };
    for (int run = 0; run < 5; ++run) {
      Clock::time_point begin = Clock::now();
      checks = samba::checkDance(c, result.frames, result.times);
      times.push_back(since(begin));
      begin = Clock::now();
      proof = samba::proveSeparation(c, result.frames, result.times);
      proofTimes.push_back(since(begin));
    }
    std::sort(times.begin(), times.end());
    std::sort(proofTimes.begin(), proofTimes.end());
    nlohmann::ordered_json line = {{"case", crowdCase.name},
                                   {"dancers", c.start.size()},
                                   {"frames", result.frames.size()},
                                   {"ms", rounded(times[2], 100)},
                                   {"tooClose", checks.spacing.size()},
                                   {"tooFast", checks.speed.size()},
                                   {"proofMs", rounded(proofTimes[2], 100)},
                                   {"closest", rounded(proof.closest.distance, 1e6)}};
    if (int written = writeOutput(line.dump()); written != 0) return written;
  }
  return 0;
}

// FNV-1a over the bytes of every double of every bench case's result (frames, times, history,
// error) and its pass count: the same bits give the same digest on every platform.
int runDigest() {
  std::uint64_t hash = 14695981039346656037ull;
  auto mix = [&](const void* data, size_t size) {
    const unsigned char* bytes = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < size; ++k) hash = (hash ^ bytes[k]) * 1099511628211ull;
  };
  for (const samba::BenchCase& benchCase : samba::benchCases()) {
    const samba::Result result = samba::steady(benchCase.choreography);
    for (const samba::Formation& frame : result.frames)
      for (const samba::Point& p : frame) {
        const double xy[2] = {p.x(), p.y()};
        mix(xy, sizeof xy);
      }
    mix(result.times.data(), result.times.size() * sizeof(double));
    mix(result.history.data(), result.history.size() * sizeof(double));
    mix(&result.error, sizeof result.error);
    const std::int64_t passes = result.passes;
    mix(&passes, sizeof passes);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return writeOutput(nlohmann::json{{"digest", hex}}.dump());
}

// The dancers' paths at the key formations (measures.h's throughPlace): the mean and largest turn
// at each key formation's frame (between the frame before and the frame after it), the largest
// within two frames of it among the dancers whose straight lines into and out of the place (in
// `straight`) turn by less than 120 degrees, and the largest step back within three frames, in
// units of the stage's size.
struct TurnsAtFormations {
  double mean = 0, largest = 0, largestNear = 0, backtrack = 0;
};

TurnsAtFormations turnsAtFormations(const samba::Choreography& dance, const samba::Result& result,
                                    const samba::Result& straight) {
  TurnsAtFormations turns;
  double sum = 0;
  int count = 0;
  for (const samba::KeyFormation& formation : dance.formations) {
    const int k = static_cast<int>(std::find(result.times.begin(), result.times.end(), formation.t) - result.times.begin());
    for (int i = 0; i < static_cast<int>(dance.start.size()); ++i) {
      const double at = samba::throughPlace(result.frames, k, i, 0).turn;
      sum += at;
      ++count;
      turns.largest = std::max(turns.largest, at);
      if (samba::throughPlace(straight.frames, k, i, 0).turn < 120)
        turns.largestNear = std::max(turns.largestNear, samba::throughPlace(result.frames, k, i, 2).turn);
      turns.backtrack = std::max(turns.backtrack, samba::throughPlace(result.frames, k, i, 3).backtrack);
    }
  }
  turns.mean = count ? sum / count : 0;
  turns.backtrack /= samba::stageSize(dance.start, dance.end);
  return turns;
}

// The transitions on either side of the dance's one key formation, each as a dance of its own, its
// first pass alone (no C1 step), with `before` and `after` intermediate frames (settings.frames).
std::pair<std::vector<samba::Formation>, std::vector<samba::Formation>> transitionsAlone(
    const samba::Choreography& dance, int before, int after) {
  samba::Choreography into = dance, outOf = dance;
  into.formations.clear();
  outOf.formations.clear();
  into.end = outOf.start = dance.formations[0].at;
  into.settings.frames = before;
  outOf.settings.frames = after;
  into.settings.maxPasses = outOf.settings.maxPasses = 1;
  return {samba::steady(into).frames, samba::steady(outOf).frames};
}

// The turn, in degrees, of each dancer's steady motions at the dance's one key formation: between
// the last step into it of the transition before it and the first step out of it of the transition
// after it (transitionsAlone at 200 frames each).
std::vector<double> steadyTurnsAtFormation(const samba::Choreography& dance) {
  const auto [before, after] = transitionsAlone(dance, 200, 200);
  std::vector<double> turns;
  for (size_t i = 0; i < dance.start.size(); ++i)
    turns.push_back(samba::turnBetween(before.back()[i] - before[before.size() - 2][i], after[1][i] - after[0][i]));
  return turns;
}

// The largest turn, in degrees, of each dancer within two frames of the key formation in the
// transitions on either side of it alone (transitionsAlone over as many frame intervals as the dance
// has, k before the place at frame k and last - k after it): the turn the steady motions themselves
// make next to the place.
std::vector<double> ownTurnsNearFormation(const samba::Choreography& dance, int k, int last) {
  const auto [before, after] = transitionsAlone(dance, k - 1, last - k - 1);
  std::vector<double> turns;
  for (int i = 0; i < static_cast<int>(dance.start.size()); ++i)
    turns.push_back(std::max(samba::throughPlace(before, k, i, 2).turn, samba::throughPlace(after, 0, i, 2).turn));
  return turns;
}

double outsideHeldBox(const samba::Choreography& c, const std::vector<samba::Formation>& frames) {
  return samba::farthestOutside(samba::heldBox(c), frames);
}

double largestShift(const samba::Result& a, const samba::Result& b, int except = -1) {
  double worst = 0;
  for (size_t k = 0; k < a.frames.size() && k < b.frames.size(); ++k)
    for (size_t i = 0; i < a.frames[k].size(); ++i)
      if (static_cast<int>(i) != except) worst = std::max(worst, (a.frames[k][i] - b.frames[k][i]).norm());
  return worst;
}

// What 19 drags of dancer 0's end by (0.5, 0.25) do to a family with a solver: how many of them
// moved another dancer's path by more than ten times the drag and the largest such move; the
// farthest sample outside the box of the held places; the largest move of a sample when the
// tolerance is 100 times tighter (in units of the stage's size); the most passes a solve took.
struct DragMeasure {
  int jumps = 0, passes = 0;
  double largest = 0, outside = 0, converged = 0;
};

DragMeasure measureDrags(samba::Choreography c) {
  const samba::Point drag(0.5, 0.25);
  DragMeasure m;
  samba::Result previous = samba::steady(c);
  samba::Choreography tighter = c;
  tighter.settings.tolerance /= 100;
  m.converged = largestShift(previous, samba::steady(tighter)) / samba::stageSize(c.start, c.end);
  m.passes = previous.passes;
  m.outside = outsideHeldBox(c, previous.frames);
  for (int k = 0; k < 19; ++k) {
    c.end[0] += drag;
    const samba::Result next = samba::steady(c);
    const double moved = largestShift(previous, next, 0);
    m.jumps += moved > 10 * drag.norm();
    m.largest = std::max(m.largest, moved);
    m.outside = std::max(m.outside, outsideHeldBox(c, next.frames));
    m.passes = std::max(m.passes, next.passes);
    previous = next;
  }
  return m;
}

int writeDragLine(const std::string& family, const char* solver, const DragMeasure& m) {
  const nlohmann::ordered_json line = {{"family", family},
                                       {"solver", solver},
                                       {"jumps", m.jumps},
                                       {"largestMove", rounded(m.largest, 100)},
                                       {"outsideBox", rounded(m.outside, 1e3)},
                                       {"tighterMove", rounded(m.converged, 1e6)},
                                       {"mostPasses", m.passes}};
  return writeOutput(line.dump());
}

// Each drag family (samples.h) with both solvers.
int runDragBench() {
  for (const samba::NamedChoreography& family : samba::dragFamilies()) {
    for (samba::Solver solver : {samba::Solver::Steady, samba::Solver::Paper}) {
      samba::Choreography c = family.choreography;
      c.settings.solver = solver;
      const int written = writeDragLine(family.name, solver == samba::Solver::Paper ? "paper" : "steady", measureDrags(c));
      if (written != 0) return written;
    }
  }
  return 0;
}

// The drag variants of seeds 1..seeds (samples.h) with the default solver, a line each, then how
// many of them broke a promise of the drag families: more than one jump, a sample more than a
// quarter of the held box's diagonal outside it, a move of more than 1% of the size under a 100
// times tighter tolerance, a solve at the pass cap.
int runDragVariantsBench(int seeds) {
  int families = 0, jumpy = 0, offStage = 0, unconverged = 0, capped = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const samba::NamedChoreography& family : samba::dragVariants(seed)) {
      const DragMeasure m = measureDrags(family.choreography);
      ++families;
      jumpy += m.jumps > 1;
      offStage += m.outside > 0.25;
      unconverged += m.converged > 0.01;
      capped += m.passes >= family.choreography.settings.maxPasses;
      const int written = writeDragLine(family.name, "steady", m);
      if (written != 0) return written;
    }
  }
  const nlohmann::ordered_json line = {{"families", families}, {"moreThanOneJump", jumpy}, {"offStage", offStage},
                                       {"unconverged", unconverged}, {"capped", capped}};
  return writeOutput(line.dump());
}

// The property run: `count` random dances of every kind (samples.h, randomDance), each solved with
// the default settings: how many reached the pass cap, left the box of the held places by more than
// a quarter of its diagonal, moved by more than 1% of the size under a 100 times tighter tolerance
// (every tenth dance), or gave a non-finite number; the passes, mean and most.
int runRandomBench(int count) {
  int capped = 0, outside = 0, unconverged = 0, nonFinite = 0, mostPasses = 0;
  double passes = 0, farthest = 0;
  for (int seed = 1; seed <= count; ++seed) {
    const samba::Choreography c = samba::randomDance(seed);
    const samba::Result r = samba::steady(c);
    nonFinite += !allFinite(r);
    capped += r.passes >= c.settings.maxPasses;
    const double out = outsideHeldBox(c, r.frames);
    farthest = std::max(farthest, out);
    outside += out > 0.25;
    passes += r.passes;
    mostPasses = std::max(mostPasses, r.passes);
    if (seed % 10 == 0) {
      samba::Choreography tighter = c;
      tighter.settings.tolerance /= 100;
      unconverged += largestShift(r, samba::steady(tighter)) > 0.01 * samba::stageSize(c.start, c.end);
    }
  }
  nlohmann::ordered_json line = {{"dances", count},          {"capped", capped},
                                 {"outsideBox", outside},     {"farthestOutside", rounded(farthest, 1e3)},
                                 {"unconverged", unconverged}, {"nonFinite", nonFinite},
                                 {"meanPasses", rounded(passes / count, 10)}, {"mostPasses", mostPasses}};
  return writeOutput(line.dump());
}

// settings.apart (separation.h) on `count` random dances of every kind (samples.h, randomDance), the
// drag families and the crowd cases of 1000 and 10,000 dancers: how many dances keep every pair at
// least 0.9 of its target without and with it (measures.h, keptApart), the worst share kept, the
// solve time of all the random dances without and with it, the drag families with more than one
// jump with it, and each crowd's solve (every core) without and with it, medians of three.
int runApartBench(int count) {
  using Clock = std::chrono::steady_clock;
  auto solveMs = [](const samba::Choreography& c, samba::Result& result) {
    const Clock::time_point begin = Clock::now();
    result = samba::steady(c);
    return std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
  };
  auto straightFrames = [](samba::Choreography c) {
    c.settings.motion = samba::Motion::Linear;
    c.settings.apart = false;
    return samba::steady(c).frames;
  };
  auto limitOf = [](const samba::Choreography& c) { return c.limits.spacing / samba::metresPerFileUnit(c.stage); };
  int keptFree = 0, keptApart = 0;
  double worstFree = std::numeric_limits<double>::infinity(), worstApart = worstFree, freeMs = 0, apartMs = 0;
  for (int seed = 1; seed <= count; ++seed) {
    samba::Choreography c = samba::randomDance(seed);
    const std::vector<samba::Formation> straight = straightFrames(c);
    samba::Result r;
    c.settings.apart = false;
    freeMs += solveMs(c, r);
    const double free = samba::keptApart(r.frames, straight, limitOf(c));
    c.settings.apart = true;
    apartMs += solveMs(c, r);
    const double apart = samba::keptApart(r.frames, straight, limitOf(c));
    keptFree += free >= 0.9;
    keptApart += apart >= 0.9;
    worstFree = std::min(worstFree, free);
    worstApart = std::min(worstApart, apart);
  }
  int families = 0, jumpy = 0;
  for (samba::NamedChoreography& family : samba::dragFamilies()) {
    family.choreography.settings.apart = true;
    ++families;
    jumpy += measureDrags(family.choreography).jumps > 1;
  }
  nlohmann::ordered_json line = {{"dances", count},
                                 {"keptWithout", keptFree},
                                 {"keptWith", keptApart},
                                 {"worstWithout", rounded(worstFree, 1e3)},
                                 {"worstWith", rounded(worstApart, 1e3)},
                                 {"solveMsWithout", rounded(freeMs, 10)},
                                 {"solveMsWith", rounded(apartMs, 10)},
                                 {"dragFamilies", families},
                                 {"moreThanOneJumpWith", jumpy}};
  int written = writeOutput(line.dump());
  for (const samba::BenchCase& crowdCase : samba::crowdCases()) {
    samba::Choreography c = crowdCase.choreography;
    if (written != 0) return written;
    if (crowdCase.name != "crowd-random" || (c.start.size() != 1000 && c.start.size() != 10000)) continue;
    double milliseconds[2][3];
    samba::Result r;
    for (int run = 0; run < 3; ++run)
      for (int apart = 0; apart < 2; ++apart) {
        c.settings.apart = apart == 1;
        milliseconds[apart][run] = solveMs(c, r);
      }
    for (auto& runs : milliseconds) std::sort(runs, runs + 3);
    written = writeOutput(nlohmann::ordered_json{{"case", crowdCase.name},
                                                 {"dancers", c.start.size()},
                                                 {"solveMsWithout", rounded(milliseconds[0][1], 10)},
                                                 {"solveMsWith", rounded(milliseconds[1][1], 10)}}
                              .dump());
  }
  return written;
}

// The least distance between two dancers over the frames of a result.
double closestApproach(const samba::Result& result) {
  double closest = std::numeric_limits<double>::infinity();
  for (const samba::Formation& frame : result.frames)
    for (size_t i = 0; i < frame.size(); ++i)
      for (size_t j = i + 1; j < frame.size(); ++j) closest = std::min(closest, (frame[i] - frame[j]).squaredNorm());
  return std::sqrt(closest);
}

// The assignment's median time on the random crowds of the crowd bench (samples.h) of 250 to 2000
// dancers, and the assigned crowd's solve on one thread (passes, time); then for lines to circles
// and random pairs the solve before and after assignment: passes, steadiness error, closest
// approach of two dancers, total squared travel.
int runAssignBench() {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point begin) {
    return std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
  };
  for (const samba::BenchCase& crowdCase : samba::crowdCases()) {
    const samba::Choreography& c = crowdCase.choreography;
    if (crowdCase.name != "crowd-random" || c.start.size() > 2000) continue;
    std::vector<double> milliseconds;
    samba::AssignedChoreography assigned;
    for (int run = 0; run < 5; ++run) {
      const Clock::time_point begin = Clock::now();
      assigned = samba::assignEndPlaces(c, {});
      milliseconds.push_back(since(begin));
      if (!assigned.error.empty()) return fail(kFailure, "internal error: " + assigned.error);
    }
    std::sort(milliseconds.begin(), milliseconds.end());
    const Clock::time_point begin = Clock::now();
    const samba::Result solved = samba::steady(assigned.value, 1);
    const double solveMs = since(begin);
    const int written = writeOutput(nlohmann::ordered_json{{"case", "crowd-random"},
                                                           {"dancers", c.start.size()},
                                                           {"assignMs", rounded(milliseconds[2], 10)},
                                                           {"assignedPasses", solved.passes},
                                                           {"assignedSolveMs", rounded(solveMs, 10)}}
                                        .dump());
    if (written != 0) return written;
  }
  std::vector<samba::NamedChoreography> dances;
  for (int n : {8, 12, 30, 100}) dances.push_back({"line-circle", samba::lineToCircle(n)});
  for (int n : {10, 30, 100})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) dances.push_back({"random", samba::randomPair(n, seed)});
  for (const samba::NamedChoreography& dance : dances) {
    const samba::Choreography& before = dance.choreography;
    const samba::Choreography after = samba::assignEndPlaces(before, {}).value;
    const samba::Result solvedBefore = samba::steady(before), solvedAfter = samba::steady(after);
    nlohmann::ordered_json line = {{"case", dance.name}, {"dancers", before.start.size()}};
    struct Side {
      const char* name;
      const samba::Choreography* dance;
      const samba::Result* result;
    };
    for (const Side& side : {Side{"before", &before, &solvedBefore}, Side{"after", &after, &solvedAfter}})
      line[side.name] = {{"passes", side.result->passes},
                         {"error", rounded(side.result->error, 1e6)},
                         {"closest", rounded(closestApproach(*side.result), 100)},
                         {"travel", rounded(samba::totalSquaredTravel(*side.dance), 1)}};
    const int written = writeOutput(line.dump());
    if (written != 0) return written;
  }
  return 0;
}

// The pins of randomDance's first 600: how many the pinned dancer turns by more than 60 degrees near
// (within two frames, where its straight lines from the knot before and to the knot after turn by
// less than 120 degrees at speeds within 5 times of each other), how many it steps back near
// (within three frames, by more than 1e-9 of the held places' box's diagonal), the largest of each.
int runPinTurns() {
  constexpr int kDances = 600;
  int pins = 0, turning = 0, backtracking = 0;
  double largestTurn = 0, largestBacktrack = 0;
  for (int seed = 0; seed < kDances; ++seed) {
    const samba::Choreography dance = samba::randomDance(seed);
    if (dance.pins.empty()) continue;
    const samba::Result result = samba::steady(dance);
    const double diagonal = samba::heldBox(dance).diagonal();
    for (const samba::Pin& pin : dance.pins) {
      std::vector<std::pair<double, samba::Point>> knots{{0.0, dance.start[pin.dancer]}, {1.0, dance.end[pin.dancer]}};
      for (const samba::Pin& other : dance.pins)
        if (other.dancer == pin.dancer) knots.push_back({other.t, other.at});
      std::sort(knots.begin(), knots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      const size_t j = std::find_if(knots.begin(), knots.end(), [&](const auto& knot) { return knot.first == pin.t; }) - knots.begin();
      const int k = static_cast<int>(std::find(result.times.begin(), result.times.end(), pin.t) - result.times.begin());
      if (j == 0 || j + 1 >= knots.size() || k <= 0 || k + 1 >= static_cast<int>(result.times.size())) continue;
      const samba::Point in = (knots[j].second - knots[j - 1].second) / (knots[j].first - knots[j - 1].first);
      const samba::Point out = (knots[j + 1].second - knots[j].second) / (knots[j + 1].first - knots[j].first);
      ++pins;
      const double faster = std::max(in.norm(), out.norm()), slower = std::min(in.norm(), out.norm());
      const bool through = slower > 0 && slower >= faster / 5 && in.dot(out) > -0.5 * in.norm() * out.norm();
      const double turn = samba::throughPlace(result.frames, k, pin.dancer, 2).turn;
      const double back = samba::throughPlace(result.frames, k, pin.dancer, 3).backtrack / diagonal;
      if (through) {
        turning += turn > 60;
        largestTurn = std::max(largestTurn, turn);
      }
      backtracking += back > 1e-9;
      largestBacktrack = std::max(largestBacktrack, back);
    }
  }
  return writeOutput(nlohmann::ordered_json{{"case", "random-dance-pins"},
                                            {"pins", pins},
                                            {"turnOver60", turning},
                                            {"largestTurnNear", rounded(largestTurn, 10)},
                                            {"backtracked", backtracking},
                                            {"largestBacktrack", largestBacktrack}}
                         .dump());
}

int runFormationBench() {
  auto straightOf = [](samba::Choreography c) {
    c.settings.motion = samba::Motion::Linear;
    return samba::steady(c);
  };
  for (const samba::BenchCase& dance : samba::formationDances()) {
    const samba::Result steadied = samba::steady(dance.choreography);
    const samba::Result straight = straightOf(dance.choreography);
    const TurnsAtFormations steadiedTurns = turnsAtFormations(dance.choreography, steadied, straight);
    const TurnsAtFormations straightTurns = turnsAtFormations(dance.choreography, straight, straight);
    nlohmann::ordered_json line = {
        {"case", dance.name},
        {"dancers", dance.choreography.start.size()},
        {"formations", dance.choreography.formations.size()},
        {"passes", steadied.passes},
        {"sambaMeanTurn", rounded(steadiedTurns.mean, 10)},
        {"sambaMaxTurn", rounded(steadiedTurns.largest, 10)},
        {"sambaMaxTurnNear", rounded(steadiedTurns.largestNear, 10)},
        {"sambaBacktrack", steadiedTurns.backtrack},
        {"linearMeanTurn", rounded(straightTurns.mean, 10)},
        {"linearMaxTurn", rounded(straightTurns.largest, 10)}};
    int written = writeOutput(line.dump());
    if (written != 0) return written;
  }
  // keyFormationDance's and frontFormationDances': how many turn by more than 60 degrees near the key
  // formation (among the dancers whose straight lines turn there by less than 120), how many of those
  // where the dancer's steady motions on either side turn there by less than 120 as well, how many
  // where the transitions alone turn by at most 60 within two frames of it (so that neither steady
  // motion implies the turn), how many step back near it by more than 1e-9 of the size, and the
  // largest of each.
  std::vector<samba::Choreography> random, front;
  for (int seed = 0; seed < 300; ++seed) random.push_back(samba::keyFormationDance(seed));
  for (samba::NamedChoreography& dance : samba::frontFormationDances()) front.push_back(std::move(dance.choreography));
  for (const auto& [name, dances] : {std::pair{"key-formation-dances", &random}, {"front-formation-dances", &front}}) {
    int turning = 0, turningSteadyUnder120 = 0, turningOwnUnder60 = 0, backtracking = 0;
    double largestTurn = 0, largestSteadyUnder120 = 0, largestOwnUnder60 = 0, largestBacktrack = 0;
    for (const samba::Choreography& dance : *dances) {
      const samba::Result steadied = samba::steady(dance), straight = straightOf(dance);
      const TurnsAtFormations turns = turnsAtFormations(dance, steadied, straight);
      turning += turns.largestNear > 60;
      backtracking += turns.backtrack > 1e-9;
      largestTurn = std::max(largestTurn, turns.largestNear);
      largestBacktrack = std::max(largestBacktrack, turns.backtrack);
      const int k = static_cast<int>(std::find(steadied.times.begin(), steadied.times.end(), dance.formations[0].t) -
                                     steadied.times.begin());
      const std::vector<double> steadyTurns = steadyTurnsAtFormation(dance);
      const std::vector<double> ownTurns = ownTurnsNearFormation(dance, k, static_cast<int>(steadied.frames.size()) - 1);
      double largest = 0, largestOwn = 0;
      for (int i = 0; i < static_cast<int>(dance.start.size()); ++i) {
        if (!(samba::throughPlace(straight.frames, k, i, 0).turn < 120)) continue;
        const double turn = samba::throughPlace(steadied.frames, k, i, 2).turn;
        if (steadyTurns[i] < 120) largest = std::max(largest, turn);
        if (ownTurns[i] <= 60) largestOwn = std::max(largestOwn, turn);
      }
      turningSteadyUnder120 += largest > 60;
      largestSteadyUnder120 = std::max(largestSteadyUnder120, largest);
      turningOwnUnder60 += largestOwn > 60;
      largestOwnUnder60 = std::max(largestOwnUnder60, largestOwn);
    }
    int written = writeOutput(nlohmann::ordered_json{{"case", name},
                                                     {"dances", dances->size()},
                                                     {"turnOver60", turning},
                                                     {"largestTurnNear", rounded(largestTurn, 10)},
                                                     {"turnOver60SteadyUnder120", turningSteadyUnder120},
                                                     {"largestTurnNearSteadyUnder120", rounded(largestSteadyUnder120, 10)},
                                                     {"turnOver60OwnUnder60", turningOwnUnder60},
                                                     {"largestTurnNearOwnUnder60", rounded(largestOwnUnder60, 10)},
                                                     {"backtracked", backtracking},
                                                     {"largestBacktrack", largestBacktrack}}
                                  .dump());
    if (written != 0) return written;
  }
  return runPinTurns();
}

// The choreography moved by x -> scale R(angle) x + shift, its radius scaled alike.
samba::Choreography similar(samba::Choreography c, double angle, double scale, const samba::Point& shift) {
  const double cosine = std::cos(angle), sine = std::sin(angle);
  auto move = [&](samba::Point& p) {
    p = scale * samba::Point(cosine * p.x() - sine * p.y(), sine * p.x() + cosine * p.y()) + shift;
  };
  for (samba::Point& p : c.start) move(p);
  for (samba::Point& p : c.end) move(p);
  for (samba::Pin& pin : c.pins) move(pin.at);
  for (samba::KeyFormation& formation : c.formations)
    for (samba::Point& p : formation.at) move(p);
  c.settings.radius *= scale;
  return c;
}

// How far the result of the moved input is from the moved result, in units of the moved size;
// `bent` says whether the stage's square box bent either (containment.h: it does not turn).
struct Invariance {
  double shift = 0;
  bool bent = false;
};

Invariance invarianceUnder(const samba::Choreography& c, const samba::Result& r, double angle, double scale,
                           const samba::Point& offset) {
  const samba::Choreography moved = similar(c, angle, scale, offset);
  const samba::Result movedResult = samba::steady(moved);
  std::vector<samba::Formation> expected = r.frames;
  const double cosine = std::cos(angle), sine = std::sin(angle);
  for (samba::Formation& frame : expected)
    for (samba::Point& p : frame) p = scale * samba::Point(cosine * p.x() - sine * p.y(), sine * p.x() + cosine * p.y()) + offset;
  constexpr double kContainmentOnset = 0.2;  // containment.h: samples within 0.2 D are never moved
  Invariance result;
  result.shift = samba::largestShift(expected, movedResult.frames) / samba::stageSize(moved.start, moved.end);
  result.bent = outsideHeldBox(c, r.frames) > kContainmentOnset || outsideHeldBox(moved, movedResult.frames) > kContainmentOnset;
  return result;
}

// What a performer and a choreographer see of one family: pace (the least even dancer's fastest
// step over its mean), rush (the fastest step over straight lines' fastest), how far the paths move
// when the middle place of its line is lifted off it by 1e-9 of the size, or the whole input turned
// by 1e-12 rad, or turned by 37 degrees, scaled by 2.7 and moved; under a 100 times tighter
// tolerance; and its drags (measureDrags).
int writeLineFamily(const std::string& family, const samba::Choreography& c) {
  const samba::Result r = samba::steady(c);
  samba::Choreography straight = c;
  straight.settings.motion = samba::Motion::Linear;
  const samba::Result linear = samba::steady(straight);
  const double size = samba::stageSize(c.start, c.end);
  auto isLine = [](const samba::Formation& f) {
    for (const samba::Point& p : f)
      if (p.y() != f[0].y()) return false;
    return true;
  };
  samba::Choreography lifted = c;
  samba::Formation& line = isLine(c.end) ? lifted.end : lifted.start;
  line[line.size() / 2].y() += 1e-9 * size;
  const double lift = samba::largestShift(r.frames, samba::steady(lifted).frames) / size;
  const Invariance turn = invarianceUnder(c, r, 1e-12, 1, samba::Point::Zero());
  const Invariance moved = invarianceUnder(c, r, 37 * 3.14159265358979323846 / 180, 2.7, samba::Point(-130, 75));
  const DragMeasure drags = measureDrags(c);
  const nlohmann::ordered_json out = {{"family", family},
                                      {"dancers", c.start.size()},
                                      {"passes", r.passes},
                                      {"pace", rounded(samba::unevenPace(r.frames, r.times, 1e-9 * size), 100)},
                                      {"rush", rounded(samba::fastestSpeed(r.frames, r.times) /
                                                           samba::fastestSpeed(linear.frames, linear.times), 100)},
                                      {"lift", lift},
                                      {"turn", turn.shift},
                                      {"similar", moved.shift},
                                      {"bent", turn.bent || moved.bent},
                                      {"tighterMove", rounded(drags.converged, 1e6)},
                                      {"jumps", drags.jumps},
                                      {"outsideBox", rounded(drags.outside, 1e3)}};
  return writeOutput(out.dump());
}

int runLinesBench(int seeds) {
  std::vector<samba::NamedChoreography> families = samba::lineFamilies();
  for (int seed = 1; seed <= seeds; ++seed)
    for (samba::NamedChoreography& variant : samba::lineVariants(seed)) families.push_back(std::move(variant));
  for (const samba::NamedChoreography& family : families)
    if (const int written = writeLineFamily(family.name, family.choreography); written != 0) return written;
  return 0;
}

// A count given on the command line: the whole text a decimal integer in [least, most].
std::optional<int> countArgument(const std::string& text, int least, int most) {
  int count = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, count);
  if (error != std::errc() || stop != end || count < least || count > most) return std::nullopt;
  return count;
}

// A seed given on the command line: the whole text a decimal integer that fits 64 bits unsigned.
std::optional<std::uint64_t> seedArgument(const std::string& text) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, seed);
  if (error != std::errc() || stop != end) return std::nullopt;
  return seed;
}

}  // namespace

int runBenchCommand(const std::vector<std::string>& args) {
  if (args.size() == 1 && args[0] == "formations") return runFormationBench();
  if (args.size() == 1 && args[0] == "digest") return runDigest();
  if (args.size() == 1 && args[0] == "assign") return runAssignBench();
  if (args.size() == 1 && args[0] == "checks") return runChecksBench();
  if (args.size() == 1 && args[0] == "drags") return runDragBench();
  if (args.size() == 2 && args[0] == "drags") {
    const std::optional<int> seeds = countArgument(args[1], 1, 100000);
    if (!seeds) return fail(kBadInput, "bench drags takes a count of seeds of 1..100000");
    return runDragVariantsBench(*seeds);
  }
  if ((args.size() == 1 || args.size() == 2) && args[0] == "lines") {
    const std::optional<int> seeds = args.size() == 2 ? countArgument(args[1], 0, 100000) : 0;
    if (!seeds) return fail(kBadInput, "bench lines takes a count of seeds of 0..100000");
    return runLinesBench(*seeds);
  }
  if (args.size() == 1 && args[0] == "threads") return runThreadsBench();
  if (args.size() == 1 && args[0] == "passes") return runPassCostBench();
  if ((args.size() == 1 || args.size() == 2) && args[0] == "crowds") {
    const std::optional<int> threads = args.size() == 2 ? countArgument(args[1], 0, 1024) : 0;
    if (!threads) return fail(kBadInput, "bench crowds takes a count of threads of 0..1024 (0: every core)");
    return runCrowdBench(*threads);
  }
  if ((args.size() == 4 || args.size() == 5) && args[0] == "crowd") {
    const std::optional<int> dancers = countArgument(args[2], 1, samba::kMaxDancers);
    const std::optional<std::uint64_t> seed = seedArgument(args[3]);
    const bool write = args.size() == 5 && args[4] == "--write";
    const std::optional<int> threads = args.size() == 5 && !write ? countArgument(args[4], 0, 1024) : 0;
    if ((args[1] != "turn" && args[1] != "random") || !dancers || !seed || !threads)
      return fail(kBadInput, "bench crowd takes turn or random, a count of dancers of 1.." + std::to_string(samba::kMaxDancers) +
                                 ", a seed of 0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
                                 " and optionally a count of threads of 0..1024 or --write");
    return runOneCrowdBench(args[1], *dancers, *seed, *threads, write);
  }
  if ((args.size() == 1 || args.size() == 2) && args[0] == "random") {
    const std::optional<int> count = args.size() == 2 ? countArgument(args[1], 1, 10000000) : 600;
    if (!count) return fail(kBadInput, "bench random takes a count of 1..10000000");
    return runRandomBench(*count);
  }
  if ((args.size() == 1 || args.size() == 2) && args[0] == "apart") {
    const std::optional<int> count = args.size() == 2 ? countArgument(args[1], 1, 10000000) : 600;
    if (!count) return fail(kBadInput, "bench apart takes a count of 1..10000000");
    return runApartBench(*count);
  }
  if (!args.empty())
    return fail(kBadInput, "bench takes no arguments but apart [COUNT], assign, checks, formations, digest, drags [SEEDS], lines [SEEDS], threads, random [COUNT], crowds [THREADS], passes or crowd KIND DANCERS SEED [THREADS | --write]");
  return runBench();
}

}  // namespace samba::cli
