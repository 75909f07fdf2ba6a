// SPDX-License-Identifier: MIT
// json_reading.h: what the readers of the file formats (choreography_json.h) share, inside the core.
//
// InputError: a problem with the input; its what() is the one-line message a reader returns.
// PathTracker follows the parser's events (those nlohmann's callback parser reports: depth = the
// containers open, a key's text) to know the JSON path of the value being read, and refuses while
// parsing, before the input is held: nesting deeper, or more values, than a legitimate file holds
// (json_reading.cpp), an array of a place listed in the InputShape past its limit, an unknown
// top-level field (when the shape refuses others); it skips the top-level fields the shape ignores. runParser(text, tracker,
// parse) runs a parse over text (at most kMaxInputBytes) and turns nlohmann's errors into messages:
// `malformed JSON at byte 12: ...`, `start[0][1]: not a finite number` for a number too large for a
// double.
//
// The readers of values (a json value and its path in, the value out, or an InputError naming the
// path): readNumber, readInteger (an integral number, clamped to int), readString, readBoolean,
// readPoint ([x, y]), requireObject (an object of the listed fields; the first other field in key order is
// refused), requireArray, and the fields of a choreography: readDancer, readLink and readPin (an
// element of dancers, links, pins), readHeader (format and version) and readRest (settings, stage
// or the one fitted to the places, timing and limits: the fields read last). pointError(path, i, kind) is the message of point i of a formation at path that is not a
// number pair (kind: which part is wrong), as readPoint gives it.
#pragma once

#include "model/choreography.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace samba::json_reading {

using nlohmann::json;

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A quoted, shortened copy of a name the user wrote, safe to put in a one-line message.
std::string quotedName(const std::string& name);

// An array that a valid input keeps to `most` elements, at a place given as its path with every
// index written [] ("formations[].at"); `what` names its elements in the message.
struct ArrayLimit {
  const char* place;
  size_t most;
  const char* what;
};

// What a reader takes from the input: the top-level fields it reads, those it ignores (never
// built), whether any other top-level field is refused (else ignored too), and its arrays' limits.
struct InputShape {
  std::vector<std::string> read;
  std::vector<std::string> ignored;
  bool refuseOthers;
  std::vector<ArrayLimit> arrays;
};

InputShape choreographyShape();

class PathTracker {
 public:
  explicit PathTracker(const InputShape& shape) : shape_(shape) {}

  // The parser callback's answer: false drops the value (and, for a key, the field). `key` is the
  // key's text for a key event.
  bool onEvent(int depth, json::parse_event_t event, const std::string& key = std::string());

  // The path of the value being read ("start[3][1]"), "input" at the top.
  std::string path() const { return pathOf(levels_.size(), true); }

 private:
  struct Level {
    bool isArray;
    size_t elements;   // elements of an array read so far
    std::string key;   // key of the object's member being read
    size_t most;       // an array's limit, 0 for none
    const char* what;  // what its elements are
  };

  bool topLevelFieldIsRead(const std::string& key) const;
  std::string pathOf(size_t count, bool lastIndex) const;
  void startArray();
  void countElement();

  const InputShape& shape_;
  std::vector<Level> levels_;
  long values_ = 0;
  bool skipping_ = false;
};

// Runs parse() (a parse of text reporting its events to tracker) and turns the parser's errors
// into InputErrors; text over kMaxInputBytes is refused first (inputOverLimit()).
void runParser(const std::string& text, const PathTracker& tracker, const std::function<void()>& parse);

std::string at(const std::string& path, size_t i);

// The first field of `j` (an object) not in `known`, in key order, refused; `path` empty for the top.
void requireObject(const json& j, const std::string& path, const std::vector<std::string>& known);
const json& requireArray(const json& j, const std::string& path, const char* ofWhat);
double readNumber(const json& j, const std::string& path);
int readInteger(const json& j, const std::string& path);
std::string readString(const json& j, const std::string& path);
bool readBoolean(const json& j, const std::string& path);
Point readPoint(const json& j, const std::string& path);

// What is wrong with point i of the formation at `path`: not [x, y] (shape), or its x or its y not a
// number.
enum class PointProblem { Shape, X, Y };
std::string pointError(const std::string& path, size_t i, PointProblem problem);

// What a choreography's `dancers`, `links` and `pins` hold, and their elements' readers (k: the index).
constexpr const char* kDancersAre = "{\"name\", \"color\"} objects";
constexpr const char* kLinksAre = "[i, j] pairs";
constexpr const char* kPinsAre = "{\"dancer\", \"t\", \"at\"} objects";
constexpr const char* kFormationsAre = "{\"t\", \"at\"} objects";
constexpr const char* kPointsAre = "[x, y] points";
Dancer readDancer(const json& j, size_t k);
std::array<int, 2> readLink(const json& j, size_t k);
Pin readPin(const json& j, size_t k);
// The links of a file without `links`: a chain in dancer order, 0-1, 1-2, ...
std::vector<std::array<int, 2>> chainLinks(size_t dancers);

// Format and version, of `j` (the top-level object or the fields of it read as values).
void readHeader(const json& j);
// Settings, stage (or, without, the stage fitted to c's places), timing and limits of `j` into c.
void readRest(const json& j, Choreography& c);

}  // namespace samba::json_reading
