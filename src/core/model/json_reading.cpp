// SPDX-License-Identifier: MIT
#include "model/json_reading.h"

#include "model/choreography_json.h"
#include "model/stage.h"
#include "model/validation.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace samba::json_reading {
namespace {

// Legitimate files nest 6 levels deep; a choreography holds about 3.5 million values at most
// (kMaxFormations key formations of kMaxDancers points); a steadiness input holds what
// kMaxInputBytes of frames can. The caps keep a hostile file of kMaxInputBytes from building a far
// larger tree in memory.
constexpr int kMaxDepth = 16;
constexpr long kMaxValues = 8000000;

}  // namespace

std::string quotedName(const std::string& name) {
  constexpr size_t kLongest = 40;
  std::string text = json(name.substr(0, kLongest)).dump(-1, ' ', false,
                                                         json::error_handler_t::replace);
  return name.size() > kLongest ? text + "..." : text;
}

InputShape choreographyShape() {
  return {{"format", "version", "title", "start", "end", "dancers", "links", "pins", "formations",
           "settings", "stage", "timing", "limits"},
          {"frames", "times", "passes", "error", "history"},
          true,
          {{"start", kMaxDancers, "dancers"},
           {"end", kMaxDancers, "points"},
           {"dancers", kMaxDancers, "entries"},
           {"links", kMaxLinks, "links"},
           {"pins", kMaxPins, "pins"},
           {"formations", kMaxFormations, "formations"},
           {"formations[].at", kMaxDancers, "points"}}};
}

// nlohmann refuses a number too big for a double (1e400) with no path; with the path known it is
// reported like any other non-finite coordinate, e.g. `start[0][1]: not a finite number`.
bool PathTracker::onEvent(int depth, json::parse_event_t event, const std::string& key) {
  if (depth > kMaxDepth) throw InputError("input nests deeper than " + std::to_string(kMaxDepth) + " levels");
  if (event == json::parse_event_t::key && depth == 1) {
    skipping_ = !topLevelFieldIsRead(key);
    if (skipping_) return false;
  }
  // The parser reports no end of a dropped container, so nothing inside one is tracked.
  if (skipping_ && depth >= 1) return event == json::parse_event_t::value;
  if (event == json::parse_event_t::value || event == json::parse_event_t::object_start ||
      event == json::parse_event_t::array_start) {
    if (++values_ > kMaxValues) throw InputError("input holds more than " + std::to_string(kMaxValues) + " values");
  }
  switch (event) {
    case json::parse_event_t::object_start: levels_.push_back({false, 0, "", 0, nullptr}); break;
    case json::parse_event_t::array_start: startArray(); break;
    case json::parse_event_t::key: levels_.back().key = key; break;
    case json::parse_event_t::object_end:
    case json::parse_event_t::array_end:
      levels_.pop_back();
      countElement();
      break;
    case json::parse_event_t::value: countElement(); break;
  }
  return true;
}

bool PathTracker::topLevelFieldIsRead(const std::string& key) const {
  for (const std::string& name : shape_.read)
    if (key == name) return true;
  for (const std::string& name : shape_.ignored)
    if (key == name) return false;
  if (shape_.refuseOthers) throw InputError("input: unknown field " + quotedName(key));
  return false;
}

// The path of the first `count` levels, with the index of the last one's current element or not.
std::string PathTracker::pathOf(size_t count, bool lastIndex) const {
  std::string path;
  for (size_t k = 0; k < count; ++k) {
    const Level& level = levels_[k];
    if (level.isArray) {
      if (k + 1 < count || lastIndex) path += "[" + std::to_string(level.elements) + "]";
    } else {
      path += (path.empty() ? "" : ".") + level.key;
    }
  }
  return path.empty() ? "input" : path;
}

void PathTracker::startArray() {
  Level level{true, 0, "", 0, nullptr};
  // Every limited place lies within 3 levels of the top; deeper arrays (points) are not looked up.
  if (levels_.size() <= 3) {
    std::string place;
    for (const Level& outer : levels_)
      place += outer.isArray ? "[]" : (place.empty() ? "" : ".") + outer.key;
    for (const ArrayLimit& limit : shape_.arrays)
      if (place == limit.place) level.most = limit.most, level.what = limit.what;
  }
  levels_.push_back(level);
}

void PathTracker::countElement() {
  if (levels_.empty() || !levels_.back().isArray) return;
  Level& array = levels_.back();
  if (++array.elements > array.most && array.most > 0)
    throw InputError(pathOf(levels_.size(), false) + ": at most " + writtenLimit(static_cast<double>(array.most)) +
                     " " + array.what);
}

void runParser(const std::string& text, const PathTracker& tracker, const std::function<void()>& parse) {
  if (text.size() > kMaxInputBytes) throw InputError(inputOverLimit());
  try {
    parse();
  } catch (const json::out_of_range& e) {
    if (e.id == 406) throw InputError(tracker.path() + ": not a finite number");
    throw InputError(std::string("malformed JSON: ") + e.what());
  } catch (const json::parse_error& e) {
    // nlohmann's text reads "[json.exception.parse_error.101] parse error at line 1, column 5: what";
    // keep the "what" and give the byte position it reports.
    std::string what = e.what();
    const std::string marker = "parse error";
    size_t found = what.find(marker);
    size_t colon = found == std::string::npos ? std::string::npos : what.find(": ", found);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError("malformed JSON at byte " + std::to_string(e.byte) + ": " + what);
  }
}

std::string at(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

void requireObject(const json& j, const std::string& path, const std::vector<std::string>& known) {
  if (!j.is_object()) throw InputError((path.empty() ? "input" : path) + ": must be an object");
  for (auto item = j.begin(); item != j.end(); ++item) {
    const std::string& key = item.key();
    bool listed = false;
    for (const std::string& name : known) listed = listed || key == name;
    if (!listed) throw InputError((path.empty() ? "input" : path) + ": unknown field " + quotedName(key));
  }
}

double readNumber(const json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(path + ": must be a number");
  return j.get<double>();
}

// Integers may arrive as floats (3e1, 30.0); values beyond int are clamped, which the range checks
// of validation.h then refuse.
int readInteger(const json& j, const std::string& path) {
  if (j.is_number_integer()) {
    if (j.is_number_unsigned()) {
      auto value = j.get<std::uint64_t>();
      return value > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                 ? std::numeric_limits<int>::max()
                 : static_cast<int>(value);
    }
    auto value = j.get<std::int64_t>();
    if (value > std::numeric_limits<int>::max()) return std::numeric_limits<int>::max();
    if (value < std::numeric_limits<int>::min()) return std::numeric_limits<int>::min();
    return static_cast<int>(value);
  }
  if (j.is_number_float()) {
    double value = j.get<double>();
    if (std::isfinite(value) && value == std::floor(value)) {
      if (value > std::numeric_limits<int>::max()) return std::numeric_limits<int>::max();
      if (value < std::numeric_limits<int>::min()) return std::numeric_limits<int>::min();
      return static_cast<int>(value);
    }
  }
  throw InputError(path + ": must be an integer");
}

std::string readString(const json& j, const std::string& path) {
  if (!j.is_string()) throw InputError(path + ": must be a string");
  return j.get<std::string>();
}

bool readBoolean(const json& j, const std::string& path) {
  if (!j.is_boolean()) throw InputError(path + ": must be true or false");
  return j.get<bool>();
}

const json& requireArray(const json& j, const std::string& path, const char* ofWhat) {
  if (!j.is_array()) throw InputError(path + ": must be an array of " + ofWhat);
  return j;
}

std::string pointError(const std::string& path, size_t i, PointProblem problem) {
  switch (problem) {
    case PointProblem::Shape: return at(path, i) + ": must be [x, y]";
    case PointProblem::X: return at(at(path, i), 0) + ": must be a number";
    case PointProblem::Y: return at(at(path, i), 1) + ": must be a number";
  }
  return at(path, i) + ": must be [x, y]";
}

Point readPoint(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw InputError(path + ": must be [x, y]");
  // x before y: the arguments of a call may be evaluated in any order.
  const double x = readNumber(j[0], at(path, 0));
  return Point(x, readNumber(j[1], at(path, 1)));
}

namespace {

Motion readMotion(const json& j, const std::string& path) {
  std::string name = readString(j, path);
  if (name == "linear") return Motion::Linear;
  if (name == "dynamic") return Motion::Dynamic;
  if (name == "spiral") return Motion::Spiral;
  if (name == "sam") return Motion::Sam;
  if (name == "lisama") return Motion::Lisama;
  if (name == "samba") return Motion::Samba;
  throw InputError(path + ": unknown motion " + quotedName(name) +
                   " (linear, dynamic, spiral, sam, lisama or samba)");
}

Schedule readSchedule(const json& j, const std::string& path) {
  std::string name = readString(j, path);
  if (name == "halving") return Schedule::Halving;
  if (name == "fixed") return Schedule::Fixed;
  throw InputError(path + ": unknown schedule " + quotedName(name) + " (halving or fixed)");
}

Solver readSolver(const json& j, const std::string& path) {
  std::string name = readString(j, path);
  if (name == "steady") return Solver::Steady;
  if (name == "paper") return Solver::Paper;
  throw InputError(path + ": unknown solver " + quotedName(name) + " (steady or paper)");
}

Settings readSettings(const json& j) {
  const std::string path = "settings";
  requireObject(j, path, {"motion", "frames", "radius", "solver", "apart", "spread", "schedule", "step",
                          "maxPasses", "tolerance"});
  Settings s;
  if (j.contains("motion")) s.motion = readMotion(j["motion"], path + ".motion");
  if (j.contains("frames")) s.frames = readInteger(j["frames"], path + ".frames");
  if (j.contains("radius")) s.radius = readNumber(j["radius"], path + ".radius");
  if (j.contains("solver")) s.solver = readSolver(j["solver"], path + ".solver");
  if (j.contains("apart")) s.apart = readBoolean(j["apart"], path + ".apart");
  if (j.contains("spread")) s.spread = readInteger(j["spread"], path + ".spread");
  if (j.contains("schedule")) s.schedule = readSchedule(j["schedule"], path + ".schedule");
  if (j.contains("step")) s.step = readNumber(j["step"], path + ".step");
  if (j.contains("maxPasses")) s.maxPasses = readInteger(j["maxPasses"], path + ".maxPasses");
  if (j.contains("tolerance")) s.tolerance = readNumber(j["tolerance"], path + ".tolerance");
  return s;
}

Unit readUnit(const json& j, const std::string& path) {
  std::string name = readString(j, path);
  if (name == "m") return Unit::Metre;
  if (name == "ft") return Unit::Foot;
  throw InputError(path + ": unknown unit " + quotedName(name) + " (m or ft)");
}

Audience readAudience(const json& j, const std::string& path) {
  std::string name = readString(j, path);
  if (name == "bottom") return Audience::Bottom;
  if (name == "top") return Audience::Top;
  if (name == "left") return Audience::Left;
  if (name == "right") return Audience::Right;
  if (name == "none") return Audience::None;
  throw InputError(path + ": unknown side " + quotedName(name) + " (bottom, top, left, right or none)");
}

Hashes readHashes(const json& j, const std::string& path) {
  std::string name = readString(j, path);
  if (name == "college") return Hashes::College;
  if (name == "high-school") return Hashes::HighSchool;
  if (name == "pro") return Hashes::Pro;
  throw InputError(path + ": unknown hashes " + quotedName(name) + " (college, high-school or pro)");
}

Stage readStage(const json& j) {
  const std::string path = "stage";
  requireObject(j, path, {"width", "depth", "unit", "audience", "scale", "corner", "hashes"});
  Stage s;
  if (j.contains("width")) s.width = readNumber(j["width"], path + ".width");
  if (j.contains("depth")) s.depth = readNumber(j["depth"], path + ".depth");
  if (j.contains("unit")) s.unit = readUnit(j["unit"], path + ".unit");
  if (j.contains("audience")) s.audience = readAudience(j["audience"], path + ".audience");
  if (j.contains("scale")) s.scale = readNumber(j["scale"], path + ".scale");
  if (j.contains("corner")) s.corner = readPoint(j["corner"], path + ".corner");
  if (j.contains("hashes")) s.hashes = readHashes(j["hashes"], path + ".hashes");
  return s;
}

Timing readTiming(const json& j) {
  const std::string path = "timing";
  requireObject(j, path, {"tempo", "counts", "offset", "audio"});
  Timing t;
  if (j.contains("tempo")) t.tempo = readNumber(j["tempo"], path + ".tempo");
  if (j.contains("counts")) t.counts = readInteger(j["counts"], path + ".counts");
  if (j.contains("offset")) t.offset = readNumber(j["offset"], path + ".offset");
  if (j.contains("audio")) t.audio = readString(j["audio"], path + ".audio");
  return t;
}

Limits readLimits(const json& j) {
  const std::string path = "limits";
  requireObject(j, path, {"spacing", "speed", "acceleration"});
  Limits l;
  if (j.contains("spacing")) l.spacing = readNumber(j["spacing"], path + ".spacing");
  if (j.contains("speed")) l.speed = readNumber(j["speed"], path + ".speed");
  if (j.contains("acceleration")) l.acceleration = readNumber(j["acceleration"], path + ".acceleration");
  return l;
}

}  // namespace

Dancer readDancer(const json& j, size_t k) {
  const std::string path = at("dancers", k);
  requireObject(j, path, {"name", "color", "straight"});
  Dancer dancer;
  if (j.contains("name")) dancer.name = readString(j["name"], path + ".name");
  if (j.contains("color")) dancer.color = readString(j["color"], path + ".color");
  if (j.contains("straight")) dancer.straight = readBoolean(j["straight"], path + ".straight");
  return dancer;
}

std::array<int, 2> readLink(const json& j, size_t k) {
  const std::string path = at("links", k);
  if (!j.is_array() || j.size() != 2) throw InputError(path + ": must be [i, j]");
  return {readInteger(j[0], at(path, 0)), readInteger(j[1], at(path, 1))};
}

Pin readPin(const json& j, size_t k) {
  const std::string path = at("pins", k);
  requireObject(j, path, {"dancer", "t", "at"});
  for (const char* key : {"dancer", "t", "at"})
    if (!j.contains(key)) throw InputError(path + "." + key + ": missing");
  Pin pin;
  pin.dancer = readInteger(j["dancer"], path + ".dancer");
  pin.t = readNumber(j["t"], path + ".t");
  pin.at = readPoint(j["at"], path + ".at");
  return pin;
}

std::vector<std::array<int, 2>> chainLinks(size_t dancers) {
  std::vector<std::array<int, 2>> links;
  for (size_t i = 1; i < dancers; ++i) links.push_back({static_cast<int>(i - 1), static_cast<int>(i)});
  return links;
}

void readHeader(const json& j) {
  if (j.contains("format") && j["format"] != "samba") throw InputError("format: must be \"samba\"");
  if (j.contains("version")) {
    int version = readInteger(j["version"], "version");
    if (version != 1) throw InputError("version: unsupported version " + std::to_string(version));
  }
}

void readRest(const json& j, Choreography& c) {
  if (j.contains("settings")) c.settings = readSettings(j["settings"]);
  // A file from before stages opens on the stage that fits it (an empty start is refused later).
  if (j.contains("stage")) c.stage = readStage(j["stage"]);
  else if (!c.start.empty()) c.stage = fittedStage(c);
  if (j.contains("timing")) c.timing = readTiming(j["timing"]);
  if (j.contains("limits")) c.limits = readLimits(j["limits"]);
}

}  // namespace samba::json_reading
