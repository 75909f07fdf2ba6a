// SPDX-License-Identifier: MIT
// main.cpp: samba-choreo, the command-line tool of SAMBA Studio (usage in kUsage below).
//
// Exit codes: 0 on success; 2 on bad input or bad usage, with exactly one line on standard error
// starting "samba-choreo: "; 1 when the solver fails (a non-finite result, out of memory) or the
// output cannot be written.
#include "bench.h"
#include "output.h"
#include "read_input.h"

#include "core/model/choreography_json.h"
#include "core/model/validation.h"
#include "core/paper/steadiness.h"
#include "core/solver/samba.h"
#include "core/solver/solve_cost.h"
#include "core/tools/assignment.h"
#include "core/tools/checks.h"
#include "core/tools/checks_json.h"
#include "core/tools/proof.h"
#include "samples/samples.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

using samba::cli::allFinite;
using samba::cli::fail;
using samba::cli::kBadInput;
using samba::cli::kFailure;
using samba::cli::runBenchCommand;
using samba::cli::writeOutput;

const char* const kUsage = R"(samba-choreo: steadied group choreographies (SAMBA, Rossignac, Luffel, Vinacua 2012)

Usage:
  samba-choreo steady [FILE]       read a choreography from FILE (or standard input when FILE is
                                   absent or -), write the steadied result as JSON to standard output
  samba-choreo steadiness [FILE]   read {"frames": [formation, ...], "times": [t, ...],
                                   "settings": {"radius": 150}} (2..{kMaxResultFrames} frames of the same
                                   1..{kMaxDancers} points; times optional, each frame's, uniform without;
                                   a result file works as it is) and print {"error": E}, the
                                   paper's steadiness error
  samba-choreo cost [FILE]         read a choreography as steady does and print what solving it
                                   takes, before solving it: {"frames", "bytes" (the solver's peak
                                   memory), "pairsBeforePasses", "pairsPerPass", "passCap"} (dancer
                                   pairs weighed; 8 to 22 ns each, docs/history.md)
  samba-choreo assign [--keep LIST] [FILE]
                                   read a choreography as steady does and write it back as JSON
                                   with the places of end and of every key formation given to the
                                   dancers so that the total squared travel from held formation to
                                   held formation is the least; the start, the dancers, links, pins
                                   and settings stay. LIST: dancer indices (from 0) that keep their
                                   own places, comma-separated, e.g. --keep 0,4; a dancer with a pin
                                   keeps its places too
  samba-choreo check [FILE]        read a choreography as steady does, solve it and print its
                                   spacing, speed and acceleration checks over the whole dance as JSON:
                                   {"limits", "units", "spacing": [pairs closer than limits.spacing metres,
                                   each at its closest: dancers, distance, t, seconds, count],
                                   "speed": [dancers faster than limits.speed m/s, at their fastest:
                                   dancer, speed, perCount, t, seconds, count], "fastest",
                                   "acceleration": [dancers accelerating more than
                                   limits.acceleration m/s^2, at their largest: dancer,
                                   acceleration, t, seconds, count (the frames of its two steps)],
                                   "largestAcceleration",
                                   "offStage": [dancers that leave the stage, at their farthest:
                                   dancer, distance, t, seconds, count, at, edge],
                                   "proof": {limit, kept (every pair at least limits.spacing
                                   apart all dance long), margin (m), closest, straight (the
                                   straight lines' closest pair), forbidding: [held places closer
                                   than the limit: dancers, distance, t, seconds, count, held]}};
                                   exit status 1 when a limit is broken (the proof not kept
                                   among them) or a dancer leaves the stage
  samba-choreo bench               time the solver: one JSON line per case (line-circle and random,
                                   10, 30, 100, 300 dancers, 30 frames, 400 x 400 stage, radius 150)
  samba-choreo bench digest        one hash of every bench case's result bits (tests/data holds the
                                   expected one: a change of the solver's bits is a decision)
  samba-choreo bench drags         drag continuity, the stage and convergence on the drag families
                                   (src/samples/samples.h), the steady solver beside the paper's
  samba-choreo bench drags S       the same, steady solver, on the families at random sizes and
                                   offsets of seeds 1..S, then how many broke a promise
  samba-choreo bench lines [S]     blocks, circles and hollow squares going to straight lines and
                                   back (and the same kinds at random sizes of seeds 1..S): pace,
                                   rush against straight lines, paths moved by a place lifted 1e-9
                                   of the size off the line, by the input turned by 1e-12 rad or by
                                   37 degrees (scaled by 2.7 and moved), a 100 times finer tolerance,
                                   jumps on 19 drags, the stage
  samba-choreo bench threads       line to circle and random pairs of 10 to 100 dancers on one
                                   thread and on two by turns, median of 21 runs each
  samba-choreo bench random [N]    N random dances of every kind (default 600): pass caps, samples
                                   off the stage, convergence, non-finite numbers
  samba-choreo bench apart [N]     settings.apart on N random dances (default 600), the drag
                                   families and crowds of 1000 and 10000: pairs kept apart, drag
                                   jumps and solve time without and with it
  samba-choreo bench checks        the checks' time and the separation proof's on the crowd cases
                                   (250 to 10000 dancers) moved in straight lines, medians of five
                                   runs
  samba-choreo bench crowds [T]    the crowd cases (250 to 10000 dancers at a constant density), on
                                   one thread and on T (default: every core)
  samba-choreo bench passes        the cost of a pass on the crowd cases apart from a solve's setup:
                                   each capped at 2 and at 8 passes (tolerance 0, so that none
                                   converges first), one thread, median of five runs of each, their
                                   difference over 6
  samba-choreo bench crowd K N S [T]
                                   one crowd as those: K turn or random, N dancers, seed S (the
                                   crowd cases' seed is {benchSeed} + N), on one thread and on T
  samba-choreo bench crowd K N S --write
                                   that crowd as a choreography file, to standard output
  samba-choreo bench assign        the assignment's time (250 to 2000 dancers) and what it does to
                                   SAMBA (passes, error, closest approach of two dancers, travel)
                                   on lines to circles and random pairs, before and after
  samba-choreo bench formations    the turn of the paths at key formations (degrees between the
                                   frame before and after, and within two frames), SAMBA against
                                   per-transition LINEAR, steps back near them; 300 random dances
                                   through a key formation; the pins of 600 random dances
  samba-choreo --help | -h         this text

Choreography file (JSON; only start and end are required):
  { "format": "samba", "version": 1,
    "start": [[x, y], ...], "end": [[x, y], ...],          one point per dancer
    "dancers": [{"name": "Ana", "color": "#d33"}, ...],    default: no names, no colours
    "links": [[0, 1], [1, 2]],                             default: a chain in dancer order
    "pins": [{"dancer": 0, "t": 0.5, "at": [x, y]}],       a dancer at a place at 0 < t < 1
    "formations": [{"t": 0.4, "at": [[x, y], ...]}],       every dancer at a place at 0 < t < 1
    "settings": {"motion": "samba", "frames": 30, "radius": 150, "solver": "steady",
                 "spread": 8, "schedule": "halving", "step": 0.5, "maxPasses": 1000,
                 "tolerance": 1e-6},
    "stage": {"width": 12, "depth": 8, "unit": "m", "audience": "bottom",
              "scale": 50, "corner": [0, 0]},                default: the stage that fits
    "timing": {"tempo": 120, "counts": 8, "offset": 0, "audio": ""},
    "limits": {"spacing": 0.75, "speed": 3, "acceleration": 4} }   m, m/s, m/s^2
  stage: file units are scale per metre (m) or foot (ft) from the corner (least x and y);
  audience: bottom, top, left, right or none; time t is count 1 + t * counts at tempo counts a
  minute; motion: linear, dynamic (2 dancers), spiral (2), sam (3), lisama (first pass only) or
  samba; solver: steady (the anchored steadiness problem's solution) or paper (Algorithm 1, which
  spread, schedule (halving or fixed) and step steer).
  The result adds "frames" (frames + 2 formations: the first is start, the last end; a pin or key
  formation between frames moves the nearest frame to its time or adds one), "times" (each frame's
  time), "passes", "error" (the paper's steadiness error of the result) and "history" (the error
  after each pass). The steady solver stops once no sample moves by more than tolerance * size in
  a pass (size: the diameter of the circle about the centroid of the start and end points that
  holds them all); the paper's once the error is at most tolerance * size^2; both at maxPasses.

Limits: a title of at most {kMaxTitleCharacters} characters and a dancer's name of at most {kMaxNameCharacters}, neither with a
  control character; 1 to {kMaxDancers} dancers; |coordinate| <= {kMaxCoordinate}; at most {kMaxLinks} links, {kMaxPins} pins and
  {kMaxFormations} key formations; frames 1..{kMaxIntermediateFrames}; radius in [{kMinRadius}, {kMaxRadius}]; spread 1..{kMaxSpread}; step in (0, 1];
  maxPasses 0..{kMaxPassCap}; tolerance >= 0; stage width and depth {kMinStageSize}..{kMaxStageSize}, scale {kMinStageScale}..{kMaxStageScale},
  |corner| <= {kMaxCorner}; tempo {kMinTempo}..{kMaxTempo}; counts 1..{kMaxCounts}; |offset| <= {kMaxOffsetSeconds} s; audio name at most {kMaxAudioNameBytes}
  bytes; spacing limit in (0, {kMaxSpacingMetres}] m; speed limit in (0, {kMaxSpeedMetresPerSecond}] m/s; acceleration limit in
  (0, {kMaxAcceleration}] m/s^2; input at most {kMaxInputMiB} MiB.

Exit status: 0 on success, 2 on bad input or usage (one line on standard error), 1 on failure.
)";

int runSteady(const std::string& file) {
  samba::InputText input = samba::readInput(file);
  if (!input.error.empty()) return fail(kBadInput, input.error);
  samba::ParsedChoreography parsed = samba::parseChoreography(input.text);
  if (!parsed.error.empty()) return fail(kBadInput, input.source + ": " + parsed.error);
  samba::Result result = samba::steady(parsed.value);
  if (!allFinite(result))
    return fail(kFailure, "internal error: the solver produced a non-finite value");
  return writeOutput(samba::writeResult(parsed.value, result));
}

// Exit 1 when a limit is broken, so a script can stop on it.
int runCheck(const std::string& file) {
  samba::InputText input = samba::readInput(file);
  if (!input.error.empty()) return fail(kBadInput, input.error);
  samba::ParsedChoreography parsed = samba::parseChoreography(input.text);
  if (!parsed.error.empty()) return fail(kBadInput, input.source + ": " + parsed.error);
  samba::Result result = samba::steady(parsed.value);
  if (!allFinite(result))
    return fail(kFailure, "internal error: the solver produced a non-finite value");
  const samba::DanceChecks checks = samba::checkDance(parsed.value, result.frames, result.times);
  const samba::SeparationProof proof = samba::proveSeparation(parsed.value, result.frames, result.times);
  if (int written = writeOutput(samba::writeChecks(parsed.value, checks, proof)); written != 0) return written;
  const bool kept = proof.kept && checks.spacing.empty() && checks.speed.empty() && checks.acceleration.empty();
  return kept && checks.offStage.empty() ? 0 : kFailure;
}

int runCost(const std::string& file) {
  samba::InputText input = samba::readInput(file);
  if (!input.error.empty()) return fail(kBadInput, input.error);
  samba::ParsedChoreography parsed = samba::parseChoreography(input.text);
  if (!parsed.error.empty()) return fail(kBadInput, input.source + ": " + parsed.error);
  const samba::SolveCost cost = samba::estimateSolveCost(parsed.value);
  // Whole numbers, each far below 2^53, written as integers.
  auto whole = [](double x) { return static_cast<std::uint64_t>(x); };
  return writeOutput(nlohmann::ordered_json{{"frames", whole(cost.frames)},
                                            {"bytes", whole(cost.bytes)},
                                            {"pairsBeforePasses", whole(cost.pairsBeforePasses)},
                                            {"pairsPerPass", whole(cost.pairsPerPass)},
                                            {"passCap", whole(cost.passCap)}}
                         .dump());
}

int runSteadiness(const std::string& file) {
  samba::InputText input = samba::readInput(file);
  if (!input.error.empty()) return fail(kBadInput, input.error);
  samba::ParsedFrames parsed = samba::parseFrames(input.text);
  if (!parsed.error.empty()) return fail(kBadInput, input.source + ": " + parsed.error);
  double error = samba::steadinessError(parsed.frames, parsed.times, parsed.radius);
  if (!std::isfinite(error))
    return fail(kFailure, "internal error: the steadiness error is not a finite number");
  return writeOutput(nlohmann::json{{"error", error}}.dump());
}

// Reads "0,4,7" into dancer indices; "" on success, else what is wrong.
std::string parseKeepList(const std::string& list, std::vector<int>& kept) {
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t comma = std::min(list.find(',', begin), list.size());
    const std::string item = list.substr(begin, comma - begin);
    const bool digits = !item.empty() && item.size() <= 9 &&
                        std::all_of(item.begin(), item.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (!digits) return "--keep: \"" + item + "\" is not a dancer index (expected e.g. --keep 0,4)";
    kept.push_back(std::atoi(item.c_str()));
    begin = comma + 1;
  }
  return "";
}

int runAssign(const std::vector<std::string>& args) {
  std::vector<int> kept;
  std::string file;
  bool haveFile = false;
  for (size_t k = 1; k < args.size(); ++k) {
    if (args[k] == "--keep") {
      if (k + 1 == args.size()) return fail(kBadInput, "--keep needs a list of dancer indices, e.g. --keep 0,4");
      const std::string error = parseKeepList(args[++k], kept);
      if (!error.empty()) return fail(kBadInput, error);
    } else if (haveFile || (args[k].size() > 1 && args[k][0] == '-')) {
      return fail(kBadInput, "assign takes [--keep LIST] [FILE], not \"" + args[k] + "\"");
    } else {
      file = args[k];
      haveFile = true;
    }
  }
  samba::InputText input = samba::readInput(file);
  if (!input.error.empty()) return fail(kBadInput, input.error);
  samba::ParsedChoreography parsed = samba::parseChoreography(input.text);
  if (!parsed.error.empty()) return fail(kBadInput, input.source + ": " + parsed.error);
  const samba::AssignedChoreography assigned = samba::assignEndPlaces(parsed.value, kept);
  if (!assigned.error.empty()) return fail(kBadInput, input.source + ": " + assigned.error);
  return writeOutput(samba::writeChoreography(assigned.value));
}

// kUsage with each {name} replaced by its value: the limits by the constants of validation.h and
// choreography_json.h, written as the core's messages write them, and the crowd cases' seed by the
// one the cases are made with, so that the text and the code cannot disagree.
std::string usage() {
  const std::pair<const char*, std::string> values[] = {
      {"{benchSeed}", std::to_string(samba::kBenchSeed)},
      {"{kMaxResultFrames}", samba::writtenLimit(samba::kMaxResultFrames)},
      {"{kMaxTitleCharacters}", samba::writtenLimit(samba::kMaxTitleCharacters)},
      {"{kMaxNameCharacters}", samba::writtenLimit(samba::kMaxNameCharacters)},
      {"{kMaxDancers}", samba::writtenLimit(samba::kMaxDancers)},
      {"{kMaxCoordinate}", samba::writtenLimit(samba::kMaxCoordinate)},
      {"{kMaxLinks}", samba::writtenLimit(samba::kMaxLinks)},
      {"{kMaxPins}", samba::writtenLimit(samba::kMaxPins)},
      {"{kMaxFormations}", samba::writtenLimit(samba::kMaxFormations)},
      {"{kMaxIntermediateFrames}", samba::writtenLimit(samba::kMaxIntermediateFrames)},
      {"{kMinRadius}", samba::writtenLimit(samba::kMinRadius)},
      {"{kMaxRadius}", samba::writtenLimit(samba::kMaxRadius)},
      {"{kMaxSpread}", samba::writtenLimit(samba::kMaxSpread)},
      {"{kMaxPassCap}", samba::writtenLimit(samba::kMaxPassCap)},
      {"{kMinStageSize}", samba::writtenLimit(samba::kMinStageSize)},
      {"{kMaxStageSize}", samba::writtenLimit(samba::kMaxStageSize)},
      {"{kMinStageScale}", samba::writtenLimit(samba::kMinStageScale)},
      {"{kMaxStageScale}", samba::writtenLimit(samba::kMaxStageScale)},
      {"{kMaxCorner}", samba::writtenLimit(samba::kMaxCorner)},
      {"{kMinTempo}", samba::writtenLimit(samba::kMinTempo)},
      {"{kMaxTempo}", samba::writtenLimit(samba::kMaxTempo)},
      {"{kMaxCounts}", samba::writtenLimit(samba::kMaxCounts)},
      {"{kMaxOffsetSeconds}", samba::writtenLimit(samba::kMaxOffsetSeconds)},
      {"{kMaxAudioNameBytes}", samba::writtenLimit(samba::kMaxAudioNameBytes)},
      {"{kMaxSpacingMetres}", samba::writtenLimit(samba::kMaxSpacingMetres)},
      {"{kMaxSpeedMetresPerSecond}", samba::writtenLimit(samba::kMaxSpeedMetresPerSecond)},
      {"{kMaxAcceleration}", samba::writtenLimit(samba::kMaxAccelerationMetresPerSecondSquared)},
      {"{kMaxInputMiB}", samba::writtenLimit(samba::kMaxInputBytes >> 20)},
  };
  std::string text = kUsage;
  for (const auto& [token, value] : values)
    for (size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + value.size()))
      text.replace(at, std::strlen(token), value);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(usage().c_str(), stdout);
    return 0;
  }
  const std::string& command = args[0];
  try {
    if (command == "steady" || command == "steadiness" || command == "cost" || command == "check") {
      if (args.size() > 2) return fail(kBadInput, command + " takes at most one FILE");
      std::string file = args.size() == 2 ? args[1] : "";
      if (command == "steady") return runSteady(file);
      if (command == "check") return runCheck(file);
      return command == "cost" ? runCost(file) : runSteadiness(file);
    }
    if (command == "assign") return runAssign(args);
    if (command == "bench") return runBenchCommand({args.begin() + 1, args.end()});
  } catch (const std::exception& e) {
    return fail(kFailure, std::string("internal error: ") + e.what());
  }
  return fail(kBadInput, "unknown command \"" + command + "\" (see samba-choreo --help)");
}
