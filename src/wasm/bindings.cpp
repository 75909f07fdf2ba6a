// SPDX-License-Identifier: MIT
// bindings.cpp: the one Embind file over the SAMBA core, for the browser and Node.
//
// A choreography crosses as its JSON text, read by the core's one reader (the same checks and
// messages as samba-choreo); results cross as typed arrays. Every entry point returns an object
// whose `message` is "" on success and otherwise the core's explanation; the JS wrapper
// (web/solver/samba.js) turns a message into a thrown SambaError. Nothing is thrown across the
// boundary: with this Emscripten a C++ exception reaching JS would arrive as a bare number.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <new>
#include <string>
#include <vector>

#include "core/model/choreography.h"
#include "core/model/choreography_json.h"
#include "core/model/choreography_text.h"
#include "core/model/validation.h"
#include "core/numerics/parallel.h"
#include "core/solver/samba.h"
#include "core/tools/assignment.h"
#include "core/tools/checks.h"
#include "core/tools/checks_json.h"
#include "core/tools/proof.h"

using emscripten::val;

namespace {

val failure(const std::string& message) {
  val out = val::object();
  out.set("message", message);
  return out;
}

// When the WebAssembly memory cannot grow, the heap stays at its largest: the caller should start
// a fresh module (web/solver/worker.js says so to the page, which restarts the worker). Built of JS
// values only: a std::string of the message would need memory there is none of.
val outOfMemory() {
  val out = val::object();
  out.set("message", val("the solver ran out of memory"));
  out.set("outOfMemory", true);
  return out;
}

// A copy of `values` as a fresh Float64Array that survives later growth of the wasm memory.
val float64Array(const std::vector<double>& values) {
  return val(emscripten::typed_memory_view(values.size(), values.data())).call<val>("slice");
}

// The text a JS caller passed, copied into the module's memory only when it can be a choreography:
// a string, and no longer than the core reads (a UTF-16 unit is at least one UTF-8 byte, so a longer
// string is over the limit), so a huge string never grows the WebAssembly heap; and Unicode text,
// since this Emscripten's UTF-8 encoder pairs a lone surrogate with whatever follows it (a quote
// included) and the core would read other text than the caller's. "" or a message.
std::string textArgument(const val& text, std::string& bytes) {
  if (!text.isString()) return "a choreography must be given as JSON text";
  if (text["length"].as<double>() > static_cast<double>(samba::kMaxInputBytes)) return samba::inputOverLimit();
  // String.prototype.isWellFormed is in Chromium 111, Firefox 119, Safari 16.4 and Node 20 on;
  // where it is missing the check is left to the reader.
  if (!text["isWellFormed"].isUndefined() && !text.call<bool>("isWellFormed"))
    return "input: not Unicode text (a lone UTF-16 surrogate)";
  bytes = text.as<std::string>();
  return "";
}

// Reads a choreography's JSON text (a file, a link, or the page's own state) with the core's one
// reader and solves it. Returns {message, dancers, frames, times, passes, error, history, threads}
// with dancers n and frames flat: one formation of n (x, y) pairs per time (f + 2 of them, more
// when pins or key formations add frames, see src/core/model/timeline.h). onPass, when a function,
// is called (pass, error) after each SAMBA pass (samba.h), on this thread, while the solve runs;
// {message, outOfMemory: true} when the memory ran out. threads: how many share the passes (0: as
// parallel.h threadsFor chooses; the module without threads always uses one); the same bits for any
// number.
val solveOnThreads(const val& text, const val& onPass, int threads) {
  try {
    std::string bytes;
    if (std::string message = textArgument(text, bytes); !message.empty()) return failure(message);
    const samba::ParsedChoreography parsed = samba::parseChoreography(bytes);
    if (!parsed.error.empty()) return failure(parsed.error);

    samba::PassObserver observer;
    if (onPass.typeOf().as<std::string>() == "function")
      observer = [&onPass](int pass, double error) { onPass(pass, error); };
    const samba::Result result = samba::steady(parsed.value, threads, observer);
    std::vector<double> frames;
    frames.reserve(result.frames.size() * parsed.value.start.size() * 2);
    for (const samba::Formation& frame : result.frames)
      for (const samba::Point& point : frame) frames.push_back(point.x()), frames.push_back(point.y());

    val out = val::object();
    out.set("message", std::string());
    out.set("dancers", static_cast<double>(parsed.value.start.size()));
    out.set("frames", float64Array(frames));
    out.set("times", float64Array(result.times));
    out.set("passes", result.passes);
    out.set("error", result.error);
    out.set("history", float64Array(result.history));
    out.set("threads", result.threads);
    return out;
  } catch (const std::bad_alloc&) {
    return outOfMemory();
  } catch (const std::exception& exception) {
    return failure(std::string("solver failed: ") + exception.what());
  }
}

val solve(const val& text, const val& onPass) { return solveOnThreads(text, onPass, 0); }
val solveUnobserved(const val& text) { return solve(text, val::undefined()); }

// The threads a large solve shares its passes among: the cores up to the module's pool of threads
// (parallel.h), 1 in the module without threads.
int threads() { return samba::threadsToUse(0); }

// Reads a choreography file's or link's text with the core (choreography_text.h). Returns {message,
// json, cost}: json is the normalized choreography (every default filled in) and cost what solving
// it takes ({frames, bytes, pairsBeforePasses, pairsPerPass, passCap}, solve_cost.h) when message is "".
val validate(const val& text) {
  try {
    std::string bytes;
    if (std::string message = textArgument(text, bytes); !message.empty()) return failure(message);
    const samba::ChoreographyText read = samba::readChoreographyText(bytes);
    if (!read.error.empty()) return failure(read.error);
    val cost = val::object();
    cost.set("frames", read.cost.frames);
    cost.set("bytes", read.cost.bytes);
    cost.set("pairsBeforePasses", read.cost.pairsBeforePasses);
    cost.set("pairsPerPass", read.cost.pairsPerPass);
    cost.set("passCap", read.cost.passCap);
    val out = val::object();
    out.set("message", std::string());
    out.set("json", read.normalized);
    out.set("cost", cost);
    return out;
  } catch (const std::exception& exception) {
    return failure(std::string("validation failed: ") + exception.what());
  }
}

// Reads a choreography's JSON text as solve does and gives the places of its end and key formations
// to the dancers with the least total squared travel (assignment.h), the dancers of `kept` (an array
// of integers, checked by the JS wrapper) in their own places. Returns {message, json, travelBefore,
// travelAfter}: json the reassigned choreography as a file, and the total squared travel before and
// after.
val assign(const val& text, const val& kept) {
  try {
    std::string bytes;
    if (std::string message = textArgument(text, bytes); !message.empty()) return failure(message);
    const samba::ParsedChoreography parsed = samba::parseChoreography(bytes);
    if (!parsed.error.empty()) return failure(parsed.error);
    const samba::AssignedChoreography assigned =
        samba::assignEndPlaces(parsed.value, emscripten::vecFromJSArray<int>(kept));
    if (!assigned.error.empty()) return failure(assigned.error);
    val out = val::object();
    out.set("message", std::string());
    out.set("json", samba::writeChoreography(assigned.value));
    out.set("travelBefore", samba::totalSquaredTravel(parsed.value));
    out.set("travelAfter", samba::totalSquaredTravel(assigned.value));
    return out;
  } catch (const std::exception& exception) {
    return failure(std::string("assignment failed: ") + exception.what());
  }
}

// The spacing, speed and acceleration checks (checks.h) and the separation proof (proof.h) of a
// result the page already holds: the choreography's
// JSON text, its frames flat as _solve gives them and each frame's time. Returns {message, json}:
// json the text `samba-choreo check` prints for the same choreography (writeChecks).
val check(const val& text, const val& flatFrames, const val& frameTimes) {
  try {
    std::string bytes;
    if (std::string message = textArgument(text, bytes); !message.empty()) return failure(message);
    const samba::ParsedChoreography parsed = samba::parseChoreography(bytes);
    if (!parsed.error.empty()) return failure(parsed.error);
    const std::vector<double> flat = emscripten::convertJSArrayToNumberVector<double>(flatFrames);
    const std::vector<double> times = emscripten::convertJSArrayToNumberVector<double>(frameTimes);
    const size_t n = parsed.value.start.size();
    if (times.size() < 2 || flat.size() != times.size() * n * 2)
      return failure("the frames do not fit the choreography and times");
    std::vector<samba::Formation> frames(times.size(), samba::Formation(n));
    for (size_t k = 0; k < times.size(); ++k)
      for (size_t i = 0; i < n; ++i)
        frames[k][i] = samba::Point(flat[2 * (k * n + i)], flat[2 * (k * n + i) + 1]);
    if (std::string message = samba::checkFrames(frames, parsed.value.settings.radius, times); !message.empty())
      return failure(message);
    val out = val::object();
    out.set("message", std::string());
    const samba::DanceChecks checks = samba::checkDance(parsed.value, frames, times);
    out.set("json", samba::writeChecks(parsed.value, checks, samba::proveSeparation(parsed.value, frames, times)));
    return out;
  } catch (const std::exception& exception) {
    return failure(std::string("checks failed: ") + exception.what());
  }
}

// ---- the core's rules, for the page to restate none of them ----

// A one-dancer choreography with these settings, as the core's writer spells it: the names of the
// motion and schedule come from the one place that writes them.
val writtenSettings(const samba::Settings& settings) {
  samba::Choreography choreography;
  choreography.start = {samba::Point::Zero()};
  choreography.end = choreography.start;
  choreography.settings = settings;
  return val::global("JSON").call<val>("parse", samba::writeChoreography(choreography))["settings"];
}

// How many dancers the validator lets `motion` move: the one count of 1 to 4 it accepts, or 0 when it
// accepts every count (a motion for any group).
int dancersForMotion(samba::Motion motion) {
  int accepted = 0;
  int count = 0;
  for (int n = 1; n <= 4; ++n) {
    samba::Choreography choreography;
    for (int i = 0; i < n; ++i) {
      choreography.start.emplace_back(10.0 * i, 0.0);
      choreography.end.emplace_back(10.0 * i, 10.0);
    }
    choreography.settings.motion = motion;
    if (samba::checkChoreography(choreography).empty()) accepted = n, ++count;
  }
  return count == 4 ? 0 : accepted;
}

// {defaults: the Settings of choreography.h as the file format writes them, motions: [{name,
// dancers}] in the order of samba::Motion (dancers: 0 for any group, else the exact count),
// solvers: the names of samba::Solver, schedules: the names of samba::Schedule, limits: the bounds of validation.h and
// choreography_json.h, defaultTiming and defaultLimits: the `timing` and `limits` of a file without them}.
val rules() {
  val motions = val::array();
  // samba::Motion runs from Linear to Samba (choreography.h).
  for (int m = static_cast<int>(samba::Motion::Linear); m <= static_cast<int>(samba::Motion::Samba); ++m) {
    samba::Settings settings;
    settings.motion = static_cast<samba::Motion>(m);
    val motion = val::object();
    motion.set("name", writtenSettings(settings)["motion"]);
    motion.set("dancers", dancersForMotion(settings.motion));
    motions.call<void>("push", motion);
  }
  val solvers = val::array();
  for (samba::Solver solver : {samba::Solver::Steady, samba::Solver::Paper}) {
    samba::Settings settings;
    settings.solver = solver;
    solvers.call<void>("push", writtenSettings(settings)["solver"]);
  }
  val schedules = val::array();
  for (samba::Schedule schedule : {samba::Schedule::Halving, samba::Schedule::Fixed}) {
    samba::Settings settings;
    settings.schedule = schedule;
    schedules.call<void>("push", writtenSettings(settings)["schedule"]);
  }
  val limits = val::object();
  limits.set("maxDancers", samba::kMaxDancers);
  limits.set("maxCoordinate", samba::kMaxCoordinate);
  limits.set("maxFrames", samba::kMaxIntermediateFrames);
  limits.set("maxFormations", samba::kMaxFormations);
  limits.set("maxPins", samba::kMaxPins);
  limits.set("maxLinks", samba::kMaxLinks);
  limits.set("maxSpread", samba::kMaxSpread);
  limits.set("maxPasses", samba::kMaxPassCap);
  limits.set("minRadius", samba::kMinRadius);
  limits.set("maxRadius", samba::kMaxRadius);
  limits.set("maxInputBytes", static_cast<double>(samba::kMaxInputBytes));
  // The timing and limits a file without them takes, as the writer spells them.
  samba::Choreography blank;
  blank.start = {samba::Point::Zero()};
  blank.end = blank.start;
  const val written = val::global("JSON").call<val>("parse", samba::writeChoreography(blank));
  limits.set("minTempo", samba::kMinTempo);
  limits.set("maxTempo", samba::kMaxTempo);
  limits.set("maxCounts", samba::kMaxCounts);
  limits.set("minStageSize", samba::kMinStageSize);
  limits.set("maxStageSize", samba::kMaxStageSize);
  limits.set("maxOffset", samba::kMaxOffsetSeconds);
  limits.set("maxSpacing", samba::kMaxSpacingMetres);
  limits.set("maxSpeed", samba::kMaxSpeedMetresPerSecond);
  limits.set("maxAcceleration", samba::kMaxAccelerationMetresPerSecondSquared);
  limits.set("maxTitleCharacters", samba::kMaxTitleCharacters);
  limits.set("maxNameCharacters", samba::kMaxNameCharacters);
  limits.set("minStageScale", samba::kMinStageScale);
  limits.set("maxStageScale", samba::kMaxStageScale);
  limits.set("maxCorner", samba::kMaxCorner);
  limits.set("maxAudioNameBytes", samba::kMaxAudioNameBytes);
  val out = val::object();
  out.set("defaults", writtenSettings(samba::Settings{}));
  out.set("defaultTiming", written["timing"]);
  out.set("defaultLimits", written["limits"]);
  out.set("motions", motions);
  out.set("solvers", solvers);
  out.set("schedules", schedules);
  out.set("limits", limits);
  return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(samba) {
  // _solve(text), _solve(text, onPass) and _solve(text, onPass, threads): Embind tells them apart by
  // their number of arguments.
  emscripten::function("_solve", &solveUnobserved);
  emscripten::function("_solve", &solve);
  emscripten::function("_solve", &solveOnThreads);
  emscripten::function("_threads", &threads);
  emscripten::function("_validate", &validate);
  emscripten::function("_assign", &assign);
  emscripten::function("_check", &check);
  emscripten::function("_rules", &rules);
}
