#include "choreography_json.h"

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

// A problem with the input; its message is the one-line error returned to the caller.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A quoted, shortened copy of a name the user wrote, safe to put in a one-line message.
std::string quotedName(const std::string& name) {
  constexpr size_t kLongest = 40;
  std::string text = json(name.substr(0, kLongest)).dump(-1, ' ', false,
                                                         json::error_handler_t::replace);
  return name.size() > kLongest ? text + "..." : text;
}

// Legitimate files nest 6 levels deep; a choreography holds about 3.5 million values at most (100
// key formations of 10,000 points); a steadiness input holds what 64 MiB of frames can. The caps
// keep a hostile 64 MiB file from building a far larger tree in memory.
constexpr int kMaxDepth = 16;
constexpr long kMaxValues = 8000000;

// An array that a valid input keeps to `most` elements, at a place given as its path with every
// index written [] ("formations[].at"); `what` names its elements in the message.
struct ArrayLimit {
  const char* place;
  size_t most;
  const char* what;
};

// What a reader takes from the input, checked while the parser builds the tree so that an input
// beyond the limits is refused before it is held in memory: the top-level fields it reads, those
// it ignores (never built), and whether any other top-level field is refused (else ignored too).
struct InputShape {
  std::vector<std::string> read;
  std::vector<std::string> ignored;
  bool refuseOthers;
  std::vector<ArrayLimit> arrays;
};

// Follows the parser's events to know the JSON path of the value being read, to skip the top-level
// fields a reader ignores, and to refuse an array as soon as it grows past its limit. nlohmann
// refuses a number too big for a double (1e400) with no path; with this it is reported like any
// other non-finite coordinate, e.g. `start[0][1]: not a finite number`.
class PathTracker {
 public:
  explicit PathTracker(const InputShape& shape) : shape_(shape) {}

  // The parser callback's answer: false drops the value (and, for a key, the field).
  bool onEvent(int depth, json::parse_event_t event, const json& parsed) {
    if (depth > kMaxDepth) throw InputError("input nests deeper than 16 levels");
    if (event == json::parse_event_t::key && depth == 1) {
      skipping_ = !topLevelFieldIsRead(parsed.get<std::string>());
      if (skipping_) return false;
    }
    // The parser reports no end of a dropped container, so nothing inside one is tracked.
    if (skipping_ && depth >= 1) return event == json::parse_event_t::value;
    if (event == json::parse_event_t::value || event == json::parse_event_t::object_start ||
        event == json::parse_event_t::array_start) {
      if (++values_ > kMaxValues) throw InputError("input holds more than 8000000 values");
    }
    switch (event) {
      case json::parse_event_t::object_start: levels_.push_back({false, 0, "", 0, nullptr}); break;
      case json::parse_event_t::array_start: startArray(); break;
      case json::parse_event_t::key: levels_.back().key = parsed.get<std::string>(); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        levels_.pop_back();
        countElement();
        break;
      case json::parse_event_t::value: countElement(); break;
    }
    return true;
  }

  std::string path() const { return pathOf(levels_.size(), true); }

 private:
  struct Level {
    bool isArray;
    size_t elements;   // elements of an array read so far
    std::string key;   // key of the object's member being read
    size_t most;       // an array's limit, 0 for none
    const char* what;  // what its elements are
  };

  bool topLevelFieldIsRead(const std::string& key) const {
    for (const std::string& name : shape_.read)
      if (key == name) return true;
    for (const std::string& name : shape_.ignored)
      if (key == name) return false;
    if (shape_.refuseOthers) throw InputError("input: unknown field " + quotedName(key));
    return false;
  }

  // The path of the first `count` levels, with the index of the last one's current element or not.
  std::string pathOf(size_t count, bool lastIndex) const {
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

  void startArray() {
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

  void countElement() {
    if (levels_.empty() || !levels_.back().isArray) return;
    Level& array = levels_.back();
    if (++array.elements > array.most && array.most > 0)
      throw InputError(pathOf(levels_.size(), false) + ": at most " + std::to_string(array.most) +
                       " " + array.what);
  }

  const InputShape& shape_;
  std::vector<Level> levels_;
  long values_ = 0;
  bool skipping_ = false;
};

json parseText(const std::string& text, const InputShape& shape) {
  if (text.size() > kMaxInputBytes) throw InputError("input is over 64 MiB");
  PathTracker tracker(shape);
  auto callback = [&tracker](int depth, json::parse_event_t event, json& parsed) {
    return tracker.onEvent(depth, event, parsed);
  };
  try {
    return json::parse(text, callback);
  } catch (const json::out_of_range& e) {
    if (e.id == 406) throw InputError(tracker.path() + ": not a finite number");
    throw InputError(std::string("malformed JSON: ") + e.what());
  } catch (const json::parse_error& e) {
    // nlohmann's text reads "[json.exception.parse_error.101] parse error at line 1, column 5: what";
    // keep the "what" and give the byte position it reports.
    std::string what = e.what();
    const std::string marker = "parse error";
    size_t at = what.find(marker);
    size_t colon = at == std::string::npos ? std::string::npos : what.find(": ", at);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError("malformed JSON at byte " + std::to_string(e.byte) + ": " + what);
  }
}

// The reader of choreographies: a result's own fields are ignored, so a result reads as its
// choreography.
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

// The reader of steadiness inputs: everything but frames, times and settings is ignored.
InputShape framesShape() {
  return {{"frames", "times", "settings"},
          {},
          false,
          {{"frames", kMaxResultFrames, "frames"},
           {"frames[]", kMaxDancers, "points"},
           {"times", kMaxResultFrames, "times"}}};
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

Point readPoint(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) throw InputError(path + ": must be [x, y]");
  return Point(readNumber(j[0], at(path, 0)), readNumber(j[1], at(path, 1)));
}

Formation readFormation(const json& j, const std::string& path) {
  requireArray(j, path, "[x, y] points");
  Formation formation;
  formation.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i) formation.push_back(readPoint(j[i], at(path, i)));
  return formation;
}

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

std::vector<Dancer> readDancers(const json& j) {
  requireArray(j, "dancers", "{\"name\", \"color\"} objects");
  std::vector<Dancer> dancers;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string path = at("dancers", i);
    requireObject(j[i], path, {"name", "color", "straight"});
    Dancer dancer;
    if (j[i].contains("name")) dancer.name = readString(j[i]["name"], path + ".name");
    if (j[i].contains("color")) dancer.color = readString(j[i]["color"], path + ".color");
    if (j[i].contains("straight")) dancer.straight = readBoolean(j[i]["straight"], path + ".straight");
    dancers.push_back(dancer);
  }
  return dancers;
}

std::vector<std::array<int, 2>> readLinks(const json& j) {
  requireArray(j, "links", "[i, j] pairs");
  std::vector<std::array<int, 2>> links;
  for (size_t k = 0; k < j.size(); ++k) {
    const std::string path = at("links", k);
    if (!j[k].is_array() || j[k].size() != 2) throw InputError(path + ": must be [i, j]");
    links.push_back({readInteger(j[k][0], at(path, 0)), readInteger(j[k][1], at(path, 1))});
  }
  return links;
}

std::vector<Pin> readPins(const json& j) {
  requireArray(j, "pins", "{\"dancer\", \"t\", \"at\"} objects");
  std::vector<Pin> pins;
  for (size_t k = 0; k < j.size(); ++k) {
    const std::string path = at("pins", k);
    requireObject(j[k], path, {"dancer", "t", "at"});
    for (const char* key : {"dancer", "t", "at"})
      if (!j[k].contains(key)) throw InputError(path + "." + key + ": missing");
    Pin pin;
    pin.dancer = readInteger(j[k]["dancer"], path + ".dancer");
    pin.t = readNumber(j[k]["t"], path + ".t");
    pin.at = readPoint(j[k]["at"], path + ".at");
    pins.push_back(pin);
  }
  return pins;
}

std::vector<KeyFormation> readFormations(const json& j) {
  requireArray(j, "formations", "{\"t\", \"at\"} objects");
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
  if (j.contains("format") && j["format"] != "samba") throw InputError("format: must be \"samba\"");
  if (j.contains("version")) {
    int version = readInteger(j["version"], "version");
    if (version != 1) throw InputError("version: unsupported version " + std::to_string(version));
  }
  for (const char* key : {"start", "end"})
    if (!j.contains(key)) throw InputError(std::string(key) + ": missing (it is required)");
  Choreography c;
  if (j.contains("title")) c.title = readString(j["title"], "title");
  c.start = readFormation(j["start"], "start");
  c.end = readFormation(j["end"], "end");
  if (j.contains("dancers")) c.dancers = readDancers(j["dancers"]);
  if (j.contains("links")) {
    c.links = readLinks(j["links"]);
  } else {
    for (size_t i = 1; i < c.start.size(); ++i)
      c.links.push_back({static_cast<int>(i - 1), static_cast<int>(i)});
  }
  if (j.contains("pins")) c.pins = readPins(j["pins"]);
  if (j.contains("formations")) c.formations = readFormations(j["formations"]);
  if (j.contains("settings")) c.settings = readSettings(j["settings"]);
  // A file from before stages opens on the stage that fits it (an empty start is refused later).
  if (j.contains("stage")) c.stage = readStage(j["stage"]);
  else if (!c.start.empty()) c.stage = fittedStage(c);
  if (j.contains("timing")) c.timing = readTiming(j["timing"]);
  if (j.contains("limits")) c.limits = readLimits(j["limits"]);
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

ordered_json limitsJson(const Limits& limits) {
  return {{"spacing", limits.spacing}, {"speed", limits.speed}, {"acceleration", limits.acceleration}};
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
                   {"apart", s.apart},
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
  j["limits"] = limitsJson(c.limits);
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

ordered_json accelerationJson(const Timing& timing, const AccelerationWarning& w) {
  const double seconds = secondsPerTime(timing);
  return {{"dancer", w.dancer},
          {"acceleration", w.acceleration},
          {"t", {w.t0, w.t, w.t1}},
          {"seconds", {w.t0 * seconds, w.t * seconds, w.t1 * seconds}},
          {"count", {1 + w.t0 * timing.counts, 1 + w.t * timing.counts, 1 + w.t1 * timing.counts}}};
}

// A closest pair with its time in seconds and counts, or null where there is no pair.
ordered_json pairJson(const Timing& timing, const ClosestPair& pair) {
  if (!pair.found) return nullptr;
  return {{"dancers", {pair.a, pair.b}},
          {"distance", pair.distance},
          {"t", pair.t},
          {"seconds", pair.t * secondsPerTime(timing)},
          {"count", 1 + pair.t * timing.counts}};
}

ordered_json proofJson(const Choreography& c, const SeparationProof& proof) {
  static const char* const kHeld[] = {"start", "formation", "pins", "end"};
  ordered_json forbidding = ordered_json::array();
  for (const HeldTooClose& pair : proof.forbidding) {
    ordered_json entry = {{"dancers", {pair.a, pair.b}},
                          {"distance", pair.distance},
                          {"t", pair.t},
                          {"seconds", pair.t * secondsPerTime(c.timing)},
                          {"count", 1 + pair.t * c.timing.counts},
                          {"held", kHeld[static_cast<int>(pair.held)]}};
    if (pair.held == Held::Formation) entry["formation"] = pair.formation;
    forbidding.push_back(entry);
  }
  return {{"limit", c.limits.spacing},
          {"kept", proof.kept},
          {"margin", proof.closest.found ? ordered_json(proof.margin) : ordered_json(nullptr)},
          {"closest", pairJson(c.timing, proof.closest)},
          {"straight", pairJson(c.timing, proof.straight)},
          {"forbidding", forbidding}};
}

}  // namespace

ParsedChoreography parseChoreography(const std::string& text) {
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

std::string writeChecks(const Choreography& c, const DanceChecks& checks, const SeparationProof& proof) {
  const double seconds = secondsPerTime(c.timing);
  ordered_json j;
  j["limits"] = limitsJson(c.limits);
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
  ordered_json acceleration = ordered_json::array();
  for (const AccelerationWarning& w : checks.acceleration) acceleration.push_back(accelerationJson(c.timing, w));
  j["acceleration"] = acceleration;
  j["largestAcceleration"] = accelerationJson(c.timing, checks.largestAcceleration);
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
  j["proof"] = proofJson(c, proof);
  return dump(j);
}

}  // namespace samba
