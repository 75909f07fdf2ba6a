// main.cpp: samba-choreo, the command-line tool of SAMBA Studio (usage in kUsage below).
//
// Exit codes: 0 on success; 2 on bad input or bad usage, with exactly one line on standard error
// starting "samba-choreo: "; 1 when the solver fails (a non-finite result, out of memory) or the
// output cannot be written.
#include "bench_cases.h"
#include "read_input.h"

#include "core/choreography_json.h"
#include "core/printable.h"
#include "core/samba.h"
#include "core/solve_cost.h"
#include "core/steadiness.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

constexpr int kBadInput = 2;
constexpr int kFailure = 1;

const char* const kUsage = R"(samba-choreo: steadied group choreographies (SAMBA, Rossignac, Luffel, Vinacua 2012)

Usage:
  samba-choreo steady [FILE]       read a choreography from FILE (or standard input when FILE is
                                   absent or -), write the steadied result as JSON to standard output
  samba-choreo steadiness [FILE]   read {"frames": [formation, ...], "times": [t, ...],
                                   "settings": {"radius": 150}} (2..12102 frames of the same
                                   1..10000 points; times optional, each frame's, uniform without;
                                   a result file works as it is) and print {"error": E}, the
                                   paper's steadiness error
  samba-choreo cost [FILE]         read a choreography as steady does and print what solving it
                                   takes, before solving it: {"frames", "bytes" (the solver's peak
                                   memory), "pairsBeforePasses", "pairsPerPass", "passCap"} (dancer
                                   pairs weighed; 8 to 22 ns each, docs/benchmarks.md)
  samba-choreo bench               time the solver: one JSON line per case (line-circle and random,
                                   10, 30, 100, 300 dancers, 30 frames, 400 x 400 stage, radius 150)
  samba-choreo bench formations    the turn of the paths at key formations (degrees between the
                                   frame before and after), SAMBA against per-transition LINEAR
  samba-choreo --help | -h         this text

Choreography file (JSON; only start and end are required):
  { "format": "samba", "version": 1,
    "start": [[x, y], ...], "end": [[x, y], ...],          one point per dancer, |x| <= 1e7
    "dancers": [{"name": "Ana", "color": "#d33"}, ...],    default: no names, no colours
    "links": [[0, 1], [1, 2]],                             default: a chain in dancer order
    "pins": [{"dancer": 0, "t": 0.5, "at": [x, y]}],       a dancer at a place at 0 < t < 1
    "formations": [{"t": 0.4, "at": [[x, y], ...]}],       every dancer at a place at 0 < t < 1
    "settings": {"motion": "samba", "frames": 30, "radius": 150, "spread": 8,
                 "schedule": "halving", "step": 0.5, "maxPasses": 1000, "tolerance": 1e-6} }
  motion: linear, dynamic (2 dancers), spiral (2), sam (3), lisama (first pass only) or samba;
  schedule: halving or fixed; frames 1..2000; radius > 0; spread 1..2000; step in (0, 1];
  maxPasses 0..100000; tolerance >= 0; at most 10000 dancers; input at most 64 MiB.
  The result adds "frames" (frames + 2 formations: the first is start, the last end; a pin or key
  formation between frames moves the nearest frame to its time or adds one), "times" (each frame's
  time), "passes", "error" (steadiness error of the result: for samba the best the passes reached)
  and "history" (the error after each pass). samba stops once the error is at most
  tolerance * size^2 (size: the diameter of the circle about the centroid of the start and end
  points that holds them all), when no dancer moves by more than tolerance * size, or at maxPasses;
  with pins or key formations also after 50 passes without a steadier result.

Exit status: 0 on success, 2 on bad input or usage (one line on standard error), 1 on failure.
)";

// Messages quote file names and user text: printableText keeps them to the one line of valid UTF-8
// the exit-2 contract promises, whatever bytes a file name or an input holds.
int fail(int code, const std::string& message) {
  std::fprintf(stderr, "samba-choreo: %s\n", samba::printableText(message).c_str());
  return code;
}

int writeOutput(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fputc('\n', stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    return fail(kFailure, "cannot write standard output");
  return 0;
}

bool allFinite(const samba::Result& result) {
  if (!std::isfinite(result.error)) return false;
  for (double e : result.history)
    if (!std::isfinite(e)) return false;
  for (const samba::Formation& frame : result.frames)
    for (const samba::Point& p : frame)
      if (!p.allFinite()) return false;
  return true;
}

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

// Rounds to 1 / scale (scale a power of ten). Dividing the integer by the exact scale gives the double
// nearest to the decimal, which the JSON writer then prints short (58419 * 1e-5 would not be).
double rounded(double value, double scale) { return std::round(value * scale) / scale; }

// Median wall time to convergence over repeated runs: at least 5 runs and about 0.5 s per case.
int runBench() {
  using Clock = std::chrono::steady_clock;
  constexpr int kMinRuns = 5;
  constexpr double kMinSecondsPerCase = 0.5;
  for (const samba::BenchCase& benchCase : samba::benchCases()) {
    std::vector<double> milliseconds;
    double totalSeconds = 0;
    samba::Result result;
    while (static_cast<int>(milliseconds.size()) < kMinRuns || totalSeconds < kMinSecondsPerCase) {
      Clock::time_point begin = Clock::now();
      result = samba::steady(benchCase.choreography);
      std::chrono::duration<double> elapsed = Clock::now() - begin;
      milliseconds.push_back(elapsed.count() * 1000);
      totalSeconds += elapsed.count();
    }
    std::sort(milliseconds.begin(), milliseconds.end());
    size_t middle = milliseconds.size() / 2;
    double median = milliseconds.size() % 2 ? milliseconds[middle]
                                            : (milliseconds[middle - 1] + milliseconds[middle]) / 2;
    nlohmann::ordered_json line = {
        {"case", benchCase.name},
        {"dancers", benchCase.choreography.start.size()},
        {"frames", benchCase.choreography.settings.frames},
        {"passes", result.passes},
        {"error", result.error},
        {"ms", rounded(median, 1e3)},
        {"msPerPass", rounded(median / std::max(result.passes, 1), 1e5)},
        {"runs", milliseconds.size()}};
    int written = writeOutput(line.dump());
    if (written != 0) return written;
  }
  return 0;
}

// Mean and largest turn (degrees) of the dancers' paths at the key formations, between the frame
// before and the frame after each.
std::pair<double, double> turnsAtFormations(const samba::Choreography& dance,
                                            const samba::Result& result) {
  double sum = 0, largest = 0;
  int count = 0;
  for (const samba::KeyFormation& formation : dance.formations) {
    const size_t k = std::find(result.times.begin(), result.times.end(), formation.t) - result.times.begin();
    for (size_t i = 0; i < dance.start.size(); ++i) {
      const samba::Point a = result.frames[k][i] - result.frames[k - 1][i];
      const samba::Point b = result.frames[k + 1][i] - result.frames[k][i];
      if (a.norm() == 0 || b.norm() == 0) continue;
      const double cosine = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
      const double degrees = std::acos(cosine) * 180 / 3.14159265358979323846;
      sum += degrees;
      largest = std::max(largest, degrees);
      ++count;
    }
  }
  return {count ? sum / count : 0, largest};
}

int runFormationBench() {
  for (const samba::BenchCase& dance : samba::formationDances()) {
    samba::Choreography linear = dance.choreography;
    linear.settings.motion = samba::Motion::Linear;
    const samba::Result steadied = samba::steady(dance.choreography);
    const auto [sambaMean, sambaMax] = turnsAtFormations(dance.choreography, steadied);
    const auto [linearMean, linearMax] = turnsAtFormations(linear, samba::steady(linear));
    nlohmann::ordered_json line = {
        {"case", dance.name},
        {"dancers", dance.choreography.start.size()},
        {"formations", dance.choreography.formations.size()},
        {"passes", steadied.passes},
        {"sambaMeanTurn", rounded(sambaMean, 10)},
        {"sambaMaxTurn", rounded(sambaMax, 10)},
        {"linearMeanTurn", rounded(linearMean, 10)},
        {"linearMaxTurn", rounded(linearMax, 10)}};
    int written = writeOutput(line.dump());
    if (written != 0) return written;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const std::string& command = args[0];
  try {
    if (command == "steady" || command == "steadiness" || command == "cost") {
      if (args.size() > 2) return fail(kBadInput, command + " takes at most one FILE");
      std::string file = args.size() == 2 ? args[1] : "";
      if (command == "steady") return runSteady(file);
      return command == "cost" ? runCost(file) : runSteadiness(file);
    }
    if (command == "bench") {
      if (args.size() == 2 && args[1] == "formations") return runFormationBench();
      if (args.size() > 1) return fail(kBadInput, "bench takes no arguments but formations");
      return runBench();
    }
  } catch (const std::exception& e) {
    return fail(kFailure, std::string("internal error: ") + e.what());
  }
  return fail(kBadInput, "unknown command \"" + command + "\" (see samba-choreo --help)");
}
