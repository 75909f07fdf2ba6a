// bindings.cpp: the one Embind file over the SAMBA core, for the browser and Node.
//
// Numbers cross as typed arrays (one copy each way, no per-point JS objects). Every entry point
// returns an object whose `message` is "" on success and otherwise the core's explanation; the JS
// wrapper (web/samba.js) turns a message into a thrown SambaError. Nothing is thrown across the
// boundary: with this Emscripten a C++ exception reaching JS would arrive as a bare number.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <string>
#include <vector>

#include "samples/samples.h"
#include "choreography.h"
#include "choreography_json.h"
#include "samba.h"
#include "validation.h"

using emscripten::val;

namespace {

std::vector<double> numbers(const val& array) {
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

val failure(const std::string& message) {
  val out = val::object();
  out.set("message", message);
  return out;
}

// A copy of `values` as a fresh Float64Array that survives later growth of the wasm memory.
val float64Array(const std::vector<double>& values) {
  return val(emscripten::typed_memory_view(values.size(), values.data())).call<val>("slice");
}

samba::Formation formation(const std::vector<double>& flat, size_t first, size_t count) {
  samba::Formation points(count);
  for (size_t i = 0; i < count; ++i) points[i] = samba::Point(flat[first + 2 * i], flat[first + 2 * i + 1]);
  return points;
}

// Reads the settings object ({motion, frames, radius, solver, spread, schedule, step, maxPasses,
// tolerance});
// a missing field keeps the core's default. Returns "" or a message naming the bad field.
std::string readSettings(const val& object, samba::Settings& settings) {
  auto has = [&](const char* key) { return !object[key].isUndefined() && !object[key].isNull(); };
  if (has("motion")) {
    static const std::pair<const char*, samba::Motion> motions[] = {
        {"linear", samba::Motion::Linear}, {"dynamic", samba::Motion::Dynamic},
        {"spiral", samba::Motion::Spiral}, {"sam", samba::Motion::Sam},
        {"lisama", samba::Motion::Lisama}, {"samba", samba::Motion::Samba}};
    const std::string name = object["motion"].as<std::string>();
    bool known = false;
    for (const auto& [motionName, motion] : motions)
      if (name == motionName) settings.motion = motion, known = true;
    if (!known) return "settings.motion: unknown motion \"" + name + "\"";
  }
  if (has("solver")) {
    const std::string name = object["solver"].as<std::string>();
    if (name == "steady") settings.solver = samba::Solver::Steady;
    else if (name == "paper") settings.solver = samba::Solver::Paper;
    else return "settings.solver: unknown solver \"" + name + "\"";
  }
  if (has("schedule")) {
    const std::string name = object["schedule"].as<std::string>();
    if (name == "halving") settings.schedule = samba::Schedule::Halving;
    else if (name == "fixed") settings.schedule = samba::Schedule::Fixed;
    else return "settings.schedule: unknown schedule \"" + name + "\"";
  }
  if (has("frames")) settings.frames = object["frames"].as<int>();
  if (has("radius")) settings.radius = object["radius"].as<double>();
  if (has("spread")) settings.spread = object["spread"].as<int>();
  if (has("step")) settings.step = object["step"].as<double>();
  if (has("maxPasses")) settings.maxPasses = object["maxPasses"].as<int>();
  if (has("tolerance")) settings.tolerance = object["tolerance"].as<double>();
  return "";
}

// start, end: n (x, y) pairs; pins: (dancer, t, x, y) quadruples; formationTimes: k times;
// formationPoints: k formations of n (x, y) pairs. Returns {message, frames, times, passes, error,
// history} with frames flat: one formation of n (x, y) pairs per time (f + 2 of them, more when pins
// or key formations add frames, see src/core/timeline.h).
val solve(const val& startArray, const val& endArray, const val& pinArray, const val& formationTimeArray,
          const val& formationPointArray, const val& settingsObject) {
  try {
    const std::vector<double> start = numbers(startArray), end = numbers(endArray), pins = numbers(pinArray),
                              formationTimes = numbers(formationTimeArray),
                              formationPoints = numbers(formationPointArray);
    if (start.size() % 2 != 0) return failure("start: an odd count of coordinates");
    if (end.size() % 2 != 0) return failure("end: an odd count of coordinates");
    if (pins.size() % 4 != 0) return failure("pins: not (dancer, t, x, y) quadruples");
    const size_t n = start.size() / 2;
    if (formationPoints.size() != formationTimes.size() * 2 * n)
      return failure("formations: each key formation needs one point per dancer");

    samba::Choreography choreography;
    choreography.start = formation(start, 0, n);
    choreography.end = formation(end, 0, end.size() / 2);
    for (size_t p = 0; p < pins.size(); p += 4) {
      samba::Pin pin;
      pin.dancer = static_cast<int>(pins[p]);
      if (pin.dancer != pins[p]) return failure("pins: a dancer index is not an integer");
      pin.t = pins[p + 1];
      pin.at = samba::Point(pins[p + 2], pins[p + 3]);
      choreography.pins.push_back(pin);
    }
    for (size_t k = 0; k < formationTimes.size(); ++k)
      choreography.formations.push_back({formationTimes[k], formation(formationPoints, k * 2 * n, n)});
    if (std::string message = readSettings(settingsObject, choreography.settings); !message.empty())
      return failure(message);
    if (std::string message = samba::checkChoreography(choreography); !message.empty()) return failure(message);

    const samba::Result result = samba::steady(choreography);
    std::vector<double> frames;
    frames.reserve(result.frames.size() * n * 2);
    for (const samba::Formation& frame : result.frames)
      for (const samba::Point& point : frame) frames.push_back(point.x()), frames.push_back(point.y());

    val out = val::object();
    out.set("message", std::string());
    out.set("frames", float64Array(frames));
    out.set("times", float64Array(result.times));
    out.set("passes", result.passes);
    out.set("error", result.error);
    out.set("history", float64Array(result.history));
    return out;
  } catch (const std::exception& exception) {
    return failure(std::string("solver failed: ") + exception.what());
  }
}

// Parses and checks a choreography file's text with the core's one validator. Returns
// {message, json}: json is the normalized choreography (every default filled in) when message is "".
val validate(const std::string& text) {
  try {
    auto parsed = samba::parseChoreography(text);
    if (!parsed.error.empty()) return failure(parsed.error);
    if (std::string message = samba::checkChoreography(parsed.value); !message.empty()) return failure(message);
    val out = val::object();
    out.set("message", std::string());
    out.set("json", samba::writeChoreography(parsed.value));
    return out;
  } catch (const std::exception& exception) {
    return failure(std::string("validation failed: ") + exception.what());
  }
}

// The cases `samba-choreo bench` times (src/samples/samples.h), built by the same code, so the
// WebAssembly timings are of bit-identical inputs. Returns [{name, json}] with json a choreography file.
val benchCases() {
  val out = val::array();
  for (const samba::BenchCase& benchCase : samba::benchCases()) {
    val entry = val::object();
    entry.set("name", benchCase.name);
    entry.set("json", samba::writeChoreography(benchCase.choreography));
    out.call<void>("push", entry);
  }
  return out;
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
// choreography_json.h}.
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
  val out = val::object();
  out.set("defaults", writtenSettings(samba::Settings{}));
  out.set("motions", motions);
  out.set("solvers", solvers);
  out.set("schedules", schedules);
  out.set("limits", limits);
  return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(samba) {
  emscripten::function("_solve", &solve);
  emscripten::function("_validate", &validate);
  emscripten::function("_benchCases", &benchCases);
  emscripten::function("_rules", &rules);
}
