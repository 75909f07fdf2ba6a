// SPDX-License-Identifier: MIT
#include "model/choreography_json.h"

#include "model/json_reading.h"
#include "model/json_writing.h"
#include "model/printable.h"
#include "model/stage.h"
#include "model/validation.h"
#include "paper/motions.h"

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
using namespace json_writing;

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

// JSON text written straight into a string, as dump writes it (compact, invalid UTF-8 in names
// replaced), with one serializer for the whole text: building a JSON value of every point and
// dumping it took most of writing 10,000 dancers (nlohmann's serializer, its own class, is what
// dump uses; each dump makes one, with a buffer of its own).
class JsonText {
 public:
  explicit JsonText(std::string& out)
      : out_(out), serializer_(nlohmann::detail::output_adapter<char>(out), ' ', ordered_json::error_handler_t::replace) {}

  void raw(const char* text) { out_ += text; }
  void value(const ordered_json& j) { serializer_.dump(j, false, false, 0); }

  void point(const Point& p) {
    raw("[");
    value(p.x());
    raw(",");
    value(p.y());
    raw("]");
  }

  void formation(const Formation& formation) {
    raw("[");
    for (size_t i = 0; i < formation.size(); ++i) {
      if (i > 0) raw(",");
      point(formation[i]);
    }
    raw("]");
  }

 private:
  std::string& out_;
  nlohmann::detail::serializer<ordered_json> serializer_;
};

// A choreography's fields as writeChoreography writes them, without the closing brace.
void writeFields(JsonText& out, const Choreography& c) {
  out.raw("{\"format\":\"samba\",\"version\":1,\"title\":");
  out.value(c.title);
  out.raw(",\"start\":");
  out.formation(c.start);
  out.raw(",\"end\":");
  out.formation(c.end);
  out.raw(",\"dancers\":[");
  for (size_t i = 0; i < c.start.size(); ++i) {
    const Dancer dancer = i < c.dancers.size() ? c.dancers[i] : Dancer{};
    out.raw(i > 0 ? ",{\"name\":" : "{\"name\":");
    out.value(dancer.name);
    out.raw(",\"color\":");
    out.value(dancer.color);
    out.raw(dancer.straight ? ",\"straight\":true}" : "}");
  }
  out.raw("],\"links\":[");
  for (size_t k = 0; k < c.links.size(); ++k) {
    out.raw(k > 0 ? ",[" : "[");
    out.value(c.links[k][0]);
    out.raw(",");
    out.value(c.links[k][1]);
    out.raw("]");
  }
  out.raw("],\"pins\":[");
  for (size_t k = 0; k < c.pins.size(); ++k) {
    out.raw(k > 0 ? ",{\"dancer\":" : "{\"dancer\":");
    out.value(c.pins[k].dancer);
    out.raw(",\"t\":");
    out.value(c.pins[k].t);
    out.raw(",\"at\":");
    out.point(c.pins[k].at);
    out.raw("}");
  }
  out.raw("],\"formations\":[");
  for (size_t k = 0; k < c.formations.size(); ++k) {
    out.raw(k > 0 ? ",{\"t\":" : "{\"t\":");
    out.value(c.formations[k].t);
    out.raw(",\"at\":");
    out.formation(c.formations[k].at);
    out.raw("}");
  }
  const Settings& s = c.settings;
  out.raw("],\"settings\":");
  out.value({{"motion", motionName(s.motion)},
             {"frames", s.frames},
             {"radius", s.radius},
             {"solver", s.solver == Solver::Paper ? "paper" : "steady"},
             {"apart", s.apart},
             {"spread", s.spread},
             {"schedule", s.schedule == Schedule::Fixed ? "fixed" : "halving"},
             {"step", s.step},
             {"maxPasses", s.maxPasses},
             {"tolerance", s.tolerance}});
  const Stage& stage = c.stage;
  out.raw(",\"stage\":");
  out.value({{"width", stage.width},
             {"depth", stage.depth},
             {"unit", stage.unit == Unit::Foot ? "ft" : "m"},
             {"audience", audienceName(stage.audience)},
             {"scale", stage.scale},
             {"corner", pointJson(stage.corner)},
             {"hashes", hashesName(stage.hashes)}});
  const Timing& timing = c.timing;
  out.raw(",\"timing\":");
  out.value({{"tempo", timing.tempo}, {"counts", timing.counts}, {"offset", timing.offset}, {"audio", timing.audio}});
  out.raw(",\"limits\":");
  out.value(limitsJson(c.limits));
}

}  // namespace

std::string inputOverLimit() { return "input is over " + writtenLimit(kMaxInputBytes >> 20) + " MiB"; }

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
  std::string text;
  JsonText out(text);
  writeFields(out, choreography);
  out.raw("}");
  return text;
}

std::string writeResult(const Choreography& choreography, const Result& result) {
  std::string text;
  JsonText out(text);
  writeFields(out, choreography);
  out.raw(",\"frames\":[");
  for (size_t k = 0; k < result.frames.size(); ++k) {
    if (k > 0) out.raw(",");
    out.formation(result.frames[k]);
  }
  out.raw("],\"times\":");
  out.value(result.times);
  out.raw(",\"passes\":");
  out.value(result.passes);
  out.raw(",\"error\":");
  out.value(result.error);
  out.raw(",\"history\":");
  out.value(result.history);
  out.raw("}");
  return text;
}

}  // namespace samba
