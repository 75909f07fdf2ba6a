#include "choreography_json.h"

#include "json_reading.h"
#include "motions.h"
#include "printable.h"
#include "stage.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace samba {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

using namespace json_reading;

json parseText(const std::string& text, const InputShape& shape) {
  PathTracker tracker(shape);
  auto callback = [&tracker](int depth, json::parse_event_t event, json& parsed) {
    return tracker.onEvent(depth, event,
                           event == json::parse_event_t::key ? parsed.get_ref<const std::string&>() : std::string());
  };
  json parsed;
  runParser(text, tracker, [&] { parsed = json::parse(text, callback); });
  return parsed;
}

// The reader of steadiness inputs: everything but frames, times and settings is ignored.
InputShape framesShape() {
  return {{"frames", "times", "settings"},
          {},
          false,
          {{"frames", kMaxResultFrames, "frames"},
           {"frames[]", kMaxDancers, "points"},
           {"times", kMaxResultFrames, "times"}}};
}

Formation readFormation(const json& j, const std::string& path) {
  requireArray(j, path, kPointsAre);
  Formation formation;
  formation.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i) formation.push_back(readPoint(j[i], at(path, i)));
  return formation;
}

std::vector<KeyFormation> readFormations(const json& j) {
  requireArray(j, "formations", kFormationsAre);
  std::vector<KeyFormation> formations;
  for (size_t k = 0; k < j.size(); ++k) {
    const std::string path = at("formations", k);
    requireObject(j[k], path, {"t", "at"});
    for (const char* key : {"t", "at"})
      if (!j[k].contains(key)) throw InputError(path + "." + key + ": missing");
    KeyFormation formation;
    formation.t = readNumber(j[k]["t"], path + ".t");
    formation.at = readFormation(j[k]["at"], path + ".at");
    formations.push_back(formation);
  }
  return formations;
}

Choreography readChoreography(const json& j, const std::vector<std::string>& fields) {
  // The parser has refused unknown fields already and skipped those of a result.
  requireObject(j, "", fields);
  readHeader(j);
  for (const char* key : {"start", "end"})
    if (!j.contains(key)) throw InputError(std::string(key) + ": missing (it is required)");
  Choreography c;
  if (j.contains("title")) c.title = readString(j["title"], "title");
  c.start = readFormation(j["start"], "start");
  c.end = readFormation(j["end"], "end");
  if (j.contains("dancers")) {
    const json& dancers = requireArray(j["dancers"], "dancers", kDancersAre);
    for (size_t k = 0; k < dancers.size(); ++k) c.dancers.push_back(readDancer(dancers[k], k));
  }
  if (j.contains("links")) {
    const json& links = requireArray(j["links"], "links", kLinksAre);
    for (size_t k = 0; k < links.size(); ++k) c.links.push_back(readLink(links[k], k));
  } else {
    c.links = chainLinks(c.start.size());
  }
  if (j.contains("pins")) {
    const json& pins = requireArray(j["pins"], "pins", kPinsAre);
    for (size_t k = 0; k < pins.size(); ++k) c.pins.push_back(readPin(pins[k], k));
  }
  if (j.contains("formations")) c.formations = readFormations(j["formations"]);
  readRest(j, c);
  return c;
}

ordered_json pointJson(const Point& p) { return ordered_json::array({p.x(), p.y()}); }

ordered_json formationJson(const Formation& formation) {
  ordered_json points = ordered_json::array();
  for (const Point& p : formation) points.push_back(pointJson(p));
  return points;
}

const char* motionName(Motion motion) {
  switch (motion) {
    case Motion::Linear: return "linear";
    case Motion::Dynamic: return "dynamic";
    case Motion::Spiral: return "spiral";
    case Motion::Sam: return "sam";
    case Motion::Lisama: return "lisama";
    case Motion::Samba: return "samba";
  }
  return "samba";
}

const char* hashesName(Hashes hashes) {
  switch (hashes) {
    case Hashes::College: return "college";
    case Hashes::HighSchool: return "high-school";
    case Hashes::Pro: return "pro";
  }
  return "college";
}

const char* audienceName(Audience audience) {
  switch (audience) {
    case Audience::Bottom: return "bottom";
    case Audience::Top: return "top";
    case Audience::Left: return "left";
    case Audience::Right: return "right";
    case Audience::None: return "none";
  }
  return "bottom";
}

ordered_json choreographyJson(const Choreography& c) {
  ordered_json j;
  j["format"] = "samba";
  j["version"] = 1;
  j["title"] = c.title;
  j["start"] = formationJson(c.start);
  j["end"] = formationJson(c.end);
  ordered_json dancers = ordered_json::array();
  for (size_t i = 0; i < c.start.size(); ++i) {
    const Dancer dancer = i < c.dancers.size() ? c.dancers[i] : Dancer{};
    ordered_json entry = {{"name", dancer.name}, {"color", dancer.color}};
    if (dancer.straight) entry["straight"] = true;
    dancers.push_back(entry);
  }
  j["dancers"] = dancers;
  ordered_json links = ordered_json::array();
  for (const auto& link : c.links) links.push_back({link[0], link[1]});
  j["links"] = links;
  ordered_json pins = ordered_json::array();
  for (const Pin& pin : c.pins)
    pins.push_back({{"dancer", pin.dancer}, {"t", pin.t}, {"at", pointJson(pin.at)}});
  j["pins"] = pins;
  ordered_json formations = ordered_json::array();
  for (const KeyFormation& formation : c.formations)
    formations.push_back({{"t", formation.t}, {"at", formationJson(formation.at)}});
  j["formations"] = formations;
  const Settings& s = c.settings;
  j["settings"] = {{"motion", motionName(s.motion)},
                   {"frames", s.frames},
                   {"radius", s.radius},
                   {"solver", s.solver == Solver::Paper ? "paper" : "steady"},
                   {"spread", s.spread},
                   {"schedule", s.schedule == Schedule::Fixed ? "fixed" : "halving"},
                   {"step", s.step},
                   {"maxPasses", s.maxPasses},
                   {"tolerance", s.tolerance}};
  const Stage& stage = c.stage;
  j["stage"] = {{"width", stage.width},
                {"depth", stage.depth},
                {"unit", stage.unit == Unit::Foot ? "ft" : "m"},
                {"audience", audienceName(stage.audience)},
                {"scale", stage.scale},
                {"corner", pointJson(stage.corner)},
                {"hashes", hashesName(stage.hashes)}};
  const Timing& timing = c.timing;
  j["timing"] = {{"tempo", timing.tempo}, {"counts", timing.counts}, {"offset", timing.offset},
                 {"audio", timing.audio}};
  j["limits"] = {{"spacing", c.limits.spacing}, {"speed", c.limits.speed}};
  return j;
}

// Names and colours are user text; invalid UTF-8 in them is replaced rather than thrown on.
std::string dump(const ordered_json& j) {
  return j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
}

ordered_json speedJson(const Timing& timing, const SpeedWarning& w) {
  const double seconds = secondsPerTime(timing);
  return {{"dancer", w.dancer},
          {"speed", w.speed},
          {"perCount", w.metresPerCount},
          {"t", {w.t0, w.t1}},
          {"seconds", {w.t0 * seconds, w.t1 * seconds}},
          {"count", {1 + w.t0 * timing.counts, 1 + w.t1 * timing.counts}}};
}

}  // namespace

ParsedChoreography parseChoreography(const std::string& text) {
  return text.size() < kStreamedInputBytes ? parseChoreographyTree(text) : parseChoreographyStreamed(text);
}

ParsedChoreography parseChoreographyTree(const std::string& text) {
  ParsedChoreography parsed;
  try {
    const InputShape shape = choreographyShape();
    parsed.value = readChoreography(parseText(text, shape), shape.read);
    parsed.error = checkChoreography(parsed.value);
  } catch (const InputError& e) {
    parsed.error = printableText(e.what());
  }
  return parsed;
}

ParsedFrames parseFrames(const std::string& text) {
  ParsedFrames parsed;
  try {
    json j = parseText(text, framesShape());
    if (!j.is_object()) throw InputError("input: must be an object");
    if (!j.contains("frames")) throw InputError("frames: missing (it is required)");
    const json& frames = requireArray(j["frames"], "frames", "formations");
    for (size_t k = 0; k < frames.size(); ++k)
      parsed.frames.push_back(readFormation(frames[k], at("frames", k)));
    if (j.contains("times")) {
      const json& times = requireArray(j["times"], "times", "numbers");
      for (size_t k = 0; k < times.size(); ++k) parsed.times.push_back(readNumber(times[k], at("times", k)));
    }
    if (j.contains("settings")) {
      const json& settings = j["settings"];
      if (!settings.is_object()) throw InputError("settings: must be an object");
      if (settings.contains("radius"))
        parsed.radius = readNumber(settings["radius"], "settings.radius");
    }
    parsed.error = checkFrames(parsed.frames, parsed.radius, parsed.times);
    if (parsed.error.empty() && parsed.times.empty())
      parsed.times = uniformTimes(static_cast<int>(parsed.frames.size()) - 2);
  } catch (const InputError& e) {
    parsed.error = printableText(e.what());
  }
  return parsed;
}

std::string writeChoreography(const Choreography& choreography) {
  return dump(choreographyJson(choreography));
}

std::string writeResult(const Choreography& choreography, const Result& result) {
  ordered_json j = choreographyJson(choreography);
  ordered_json frames = ordered_json::array();
  for (const Formation& frame : result.frames) frames.push_back(formationJson(frame));
  j["frames"] = frames;
  j["times"] = result.times;
  j["passes"] = result.passes;
  j["error"] = result.error;
  j["history"] = result.history;
  return dump(j);
}

std::string writeChecks(const Choreography& c, const DanceChecks& checks) {
  const double seconds = secondsPerTime(c.timing);
  ordered_json j;
  j["limits"] = {{"spacing", c.limits.spacing}, {"speed", c.limits.speed}};
  j["units"] = {{"metresPerFileUnit", metresPerFileUnit(c.stage)}, {"secondsPerTime", seconds}};
  ordered_json spacing = ordered_json::array();
  for (const SpacingWarning& w : checks.spacing)
    spacing.push_back({{"dancers", {w.a, w.b}},
                       {"distance", w.distance},
                       {"t", w.t},
                       {"seconds", w.t * seconds},
                       {"count", 1 + w.t * c.timing.counts}});
  j["spacing"] = spacing;
  ordered_json speed = ordered_json::array();
  for (const SpeedWarning& w : checks.speed) speed.push_back(speedJson(c.timing, w));
  j["speed"] = speed;
  j["fastest"] = speedJson(c.timing, checks.fastest);
  ordered_json offStage = ordered_json::array();
  static const char* const kEdges[] = {"left", "right", "top", "bottom"};
  for (const OffStageWarning& w : checks.offStage)
    offStage.push_back({{"dancer", w.dancer},
                        {"distance", w.distance},
                        {"t", w.t},
                        {"seconds", w.t * seconds},
                        {"count", 1 + w.t * c.timing.counts},
                        {"at", pointJson(w.at)},
                        {"edge", kEdges[static_cast<int>(w.edge)]}});
  j["offStage"] = offStage;
  return dump(j);
}

}  // namespace samba
