// SPDX-License-Identifier: MIT
// choreography_stream.cpp: parseChoreographyStreamed (choreography_json.h), the reader of large
// choreographies. It follows the parser's events (nlohmann's SAX interface): the places of start,
// end and the key formations go straight into formations, a JSON value is built only of one element
// of dancers, links or pins at a time and of the small fields (format, version, title, settings,
// stage, timing, limits), and the first problem of each field is kept, to be reported in the order the
// tree reader (choreography_json.cpp) checks the fields, with its messages. Its PathTracker is told
// the events the tree reader's parser callback is told (json_reading.h), so the limits checked
// while parsing are refused at the same places with the same messages.
#include "model/choreography_json.h"
#include "model/json_reading.h"
#include "model/printable.h"
#include "model/validation.h"

#include <string>
#include <utility>
#include <vector>

namespace samba {
namespace {

using namespace json_reading;
using Event = json::parse_event_t;

// The first problem met in a field, kept until the fields are checked in order.
struct Problem {
  std::string message;  // "" while none

  bool found() const { return !message.empty(); }
  void note(std::string text) {
    if (message.empty()) message = std::move(text);
  }
};

// A field of the top level or of a key formation, as read so far: whether the input has it, its
// value and its first problem.
template <class T>
struct FieldRead {
  bool present = false;
  T value{};
  Problem problem;

  void restart() { *this = FieldRead(); present = true; }
  T take() {
    if (problem.found()) throw InputError(problem.message);
    return std::move(value);
  }
};

// A JSON value built from parser events as nlohmann's DOM parser builds one (a repeated key keeps its
// last value).
class ValueBuilder {
 public:
  bool building() const { return building_; }
  void begin() {
    building_ = true;
    open_.clear();
  }
  // Each returns true once the value is whole.
  bool scalar(json&& value) {
    place(std::move(value));
    return open_.empty();
  }
  void start(bool isArray) { open_.push_back(place(isArray ? json::array() : json::object())); }
  void key(const std::string& text) { slot_ = &(*open_.back())[text]; }
  bool end() {
    open_.pop_back();
    return open_.empty();
  }
  json take() {
    building_ = false;
    return std::move(value_);
  }

 private:
  // Where a value goes: the whole value, the end of the array open, or the slot of the last key.
  // A container's address stays valid while it is open: its parent gets nothing else meanwhile.
  json* place(json&& value) {
    if (open_.empty()) {
      value_ = std::move(value);
      return &value_;
    }
    json& parent = *open_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    *slot_ = std::move(value);
    return slot_;
  }

  bool building_ = false;
  json value_;
  std::vector<json*> open_;
  json* slot_ = nullptr;
};

// The top-level fields, and what a key formation's key names.
enum class Field { Start, End, Dancers, Links, Pins, Formations, Small, Ignored };
enum class EntryKey { T, At, Other };

class StreamedChoreography {
 public:
  explicit StreamedChoreography(PathTracker& tracker) : tracker_(tracker) {}

  // ---- nlohmann's SAX events (is_sax_static_asserts) ----
  bool null() { return scalar(json()); }
  bool boolean(bool value) { return scalar(json(value)); }
  bool number_integer(json::number_integer_t value) { return scalar(json(value)); }
  bool number_unsigned(json::number_unsigned_t value) { return scalar(json(value)); }
  bool number_float(json::number_float_t value, const std::string&) { return scalar(json(value)); }
  bool string(std::string& value) { return scalar(json(value)); }
  bool binary(json::binary_t& value) { return scalar(json(value)); }
  bool start_object(std::size_t) { return startContainer(false); }
  bool start_array(std::size_t) { return startContainer(true); }
  bool key(std::string& text) {
    lastKeyKept_ = tracker_.onEvent(static_cast<int>(open_.size()), Event::key, text);
    onKey(text);
    return true;
  }
  bool end_object() { return endContainer(); }
  bool end_array() { return endContainer(); }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& error) {
    throw error;
  }

  // The choreography, its fields checked in the tree reader's order.
  Choreography finish() {
    if (!rootIsObject_) throw InputError("input: must be an object");
    readHeader(small_);
    if (!start_.present) throw InputError("start: missing (it is required)");
    if (!end_.present) throw InputError("end: missing (it is required)");
    Choreography c;
    if (small_.contains("title")) c.title = readString(small_["title"], "title");
    c.start = start_.take();
    c.end = end_.take();
    if (dancers_.present) c.dancers = dancers_.take();
    c.links = links_.present ? links_.take() : chainLinks(c.start.size());
    if (pins_.present) c.pins = pins_.take();
    if (formations_.present) c.formations = formations_.take();
    readRest(small_, c);
    return c;
  }

 private:
  // What a container being read is: skipped, the top level, a formation, one of its points, the
  // dancers, links or pins, the key formations, or one key formation.
  enum class Role { Skip, Root, Formation, Point, Elements, Formations, Entry };
  struct Frame {
    Role role;
    size_t count = 0;                   // its elements so far
    FieldRead<Formation>* formation = nullptr;  // Formation, Point: the formation it belongs to
    const char* path = nullptr;         // Formation, Point: the formation's path, if not a key formation's
    size_t index = 0;                   // Point: its index in the formation
    double x = 0, y = 0;                // Point: its coordinates, where numbers
    bool xIsNumber = false, yIsNumber = false;
  };

  // ---- the events nlohmann's callback parser reports to its callback (json_sax.hpp,
  // json_sax_dom_callback_parser): a start always; a value only in a container whose start was
  // kept; an end, and a kept key's container, only where every enclosing container is kept ----
  struct Open {
    bool isArray;
    bool kept;   // its start's answer
    bool built;  // it is part of the value being built
  };

  bool startContainer(bool isArray) {
    const bool kept = tracker_.onEvent(static_cast<int>(open_.size()), isArray ? Event::array_start : Event::object_start);
    const bool built = kept && (open_.empty() || (open_.back().built && (open_.back().isArray || lastKeyKept_)));
    open_.push_back({isArray, kept, built});
    onStart(isArray);
    return true;
  }

  bool endContainer() {
    const Open closing = open_.back();
    if (closing.built)
      tracker_.onEvent(static_cast<int>(open_.size()) - 1, closing.isArray ? Event::array_end : Event::object_end);
    open_.pop_back();
    onEnd();
    return true;
  }

  bool scalar(json&& value) {
    if (open_.empty() || open_.back().kept) tracker_.onEvent(static_cast<int>(open_.size()), Event::value);
    onScalar(std::move(value));
    return true;
  }

  // ---- reading ----
  void push(Role role) { frames_.push_back({role}); }

  void onStart(bool isArray) {
    if (builder_.building()) return builder_.start(isArray);
    if (frames_.empty()) {
      rootIsObject_ = !isArray;
      return push(isArray ? Role::Skip : Role::Root);
    }
    Frame& frame = frames_.back();
    switch (frame.role) {
      case Role::Skip: return push(Role::Skip);
      case Role::Root: return startField(isArray);
      case Role::Formation: {
        const size_t i = frame.count++;
        if (!isArray) {
          notePoint(frame, i, PointProblem::Shape);
          return push(Role::Skip);
        }
        Frame point{Role::Point};
        point.formation = frame.formation;
        point.path = frame.path;
        point.index = i;
        frames_.push_back(point);
        return;
      }
      case Role::Point:
        ++frame.count;
        return push(Role::Skip);
      case Role::Elements: {
        const size_t k = frame.count++;
        if (elementsProblem().found()) return push(Role::Skip);
        element_ = k;
        builder_.begin();
        return builder_.start(isArray);
      }
      case Role::Formations: {
        const size_t k = frame.count++;
        if (formations_.problem.found()) return push(Role::Skip);
        if (isArray) {
          formations_.problem.note(at("formations", k) + ": must be an object");
          return push(Role::Skip);
        }
        entry_ = Entry();
        entry_.index = k;
        return push(Role::Entry);
      }
      case Role::Entry:
        if (entryKey_ == EntryKey::T) {
          builder_.begin();
          return builder_.start(isArray);
        }
        if (entryKey_ == EntryKey::At && isArray) return pushFormation(&entry_.at, nullptr);
        if (entryKey_ == EntryKey::At) entry_.at.problem.note(entryPath() + ".at: must be an array of " + kPointsAre);
        return push(Role::Skip);
    }
  }

  void onScalar(json&& value) {
    if (builder_.building()) {
      if (builder_.scalar(std::move(value))) builtValue();
      return;
    }
    if (frames_.empty()) {
      rootIsObject_ = false;
      return;
    }
    Frame& frame = frames_.back();
    switch (frame.role) {
      case Role::Skip: return;
      case Role::Root: return scalarField(std::move(value));
      case Role::Formation: return notePoint(frame, frame.count++, PointProblem::Shape);
      case Role::Point: {
        const size_t k = frame.count++;
        if (k == 0 && value.is_number()) frame.xIsNumber = true, frame.x = value.get<double>();
        if (k == 1 && value.is_number()) frame.yIsNumber = true, frame.y = value.get<double>();
        return;
      }
      case Role::Elements: {
        const size_t k = frame.count++;
        if (!elementsProblem().found()) readElement(k, value);
        return;
      }
      case Role::Formations: {
        const size_t k = frame.count++;
        formations_.problem.note(at("formations", k) + ": must be an object");
        return;
      }
      case Role::Entry:
        if (entryKey_ == EntryKey::T) entry_.t = std::move(value);
        if (entryKey_ == EntryKey::At) entry_.at.problem.note(entryPath() + ".at: must be an array of " + kPointsAre);
        return;
    }
  }

  void onKey(const std::string& text) {
    if (builder_.building()) return builder_.key(text);
    if (frames_.empty()) return;
    const Role role = frames_.back().role;
    if (role == Role::Root) {
      fieldKey_ = text;
      field_ = fieldNamed(text);
    } else if (role == Role::Entry) {
      entryKey_ = text == "t" ? EntryKey::T : text == "at" ? EntryKey::At : EntryKey::Other;
      if (entryKey_ == EntryKey::T) entry_.hasT = true;
      if (entryKey_ == EntryKey::At) entry_.at.restart();
      if (entryKey_ == EntryKey::Other && (!entry_.unknown.found() || text < entry_.unknownKey)) {
        entry_.unknownKey = text;
        entry_.unknown.message = entryPath() + ": unknown field " + quotedName(text);
      }
    }
  }

  void onEnd() {
    if (builder_.building()) {
      if (builder_.end()) builtValue();
      return;
    }
    const Frame frame = frames_.back();
    frames_.pop_back();
    if (frame.role == Role::Point) endPoint(frame);
    if (frame.role == Role::Entry) endEntry();
  }

  static Field fieldNamed(const std::string& key) {
    if (key == "start") return Field::Start;
    if (key == "end") return Field::End;
    if (key == "dancers") return Field::Dancers;
    if (key == "links") return Field::Links;
    if (key == "pins") return Field::Pins;
    if (key == "formations") return Field::Formations;
    for (const char* name : {"format", "version", "title", "settings", "stage", "timing", "limits"})
      if (key == name) return Field::Small;
    // The fields a result adds (an unknown field has been refused by the tracker).
    return Field::Ignored;
  }

  // The value of a top-level field begins: an array or an object.
  void startField(bool isArray) {
    switch (field_) {
      case Field::Start:
      case Field::End: {
        FieldRead<Formation>& formation = field_ == Field::Start ? start_ : end_;
        formation.restart();
        if (isArray) return pushFormation(&formation, fieldKey_ == "start" ? "start" : "end");
        formation.problem.note(fieldKey_ + ": must be an array of " + kPointsAre);
        return push(Role::Skip);
      }
      case Field::Dancers:
      case Field::Links:
      case Field::Pins:
      case Field::Formations:
        restartElements();
        if (isArray) return push(field_ == Field::Formations ? Role::Formations : Role::Elements);
        noteNotAnArray();
        return push(Role::Skip);
      case Field::Small:
        builder_.begin();
        return builder_.start(isArray);
      case Field::Ignored: return push(Role::Skip);
    }
  }

  // The value of a top-level field is a number, a string, true, false or null.
  void scalarField(json&& value) {
    switch (field_) {
      case Field::Start:
      case Field::End: {
        FieldRead<Formation>& formation = field_ == Field::Start ? start_ : end_;
        formation.restart();
        formation.problem.note(fieldKey_ + ": must be an array of " + kPointsAre);
        return;
      }
      case Field::Dancers:
      case Field::Links:
      case Field::Pins:
      case Field::Formations:
        restartElements();
        return noteNotAnArray();
      case Field::Small: small_[fieldKey_] = std::move(value); return;
      case Field::Ignored: return;
    }
  }

  void pushFormation(FieldRead<Formation>* formation, const char* path) {
    Frame frame{Role::Formation};
    frame.formation = formation;
    frame.path = path;
    frames_.push_back(frame);
  }

  std::string entryPath() const { return at("formations", entry_.index); }

  void notePoint(const Frame& frame, size_t i, PointProblem problem) {
    if (frame.formation->problem.found()) return;
    frame.formation->problem.note(pointError(frame.path ? frame.path : entryPath() + ".at", i, problem));
  }

  void endPoint(const Frame& point) {
    if (point.formation->problem.found()) return;
    if (point.count != 2) return notePoint(point, point.index, PointProblem::Shape);
    if (!point.xIsNumber) return notePoint(point, point.index, PointProblem::X);
    if (!point.yIsNumber) return notePoint(point, point.index, PointProblem::Y);
    point.formation->value.emplace_back(point.x, point.y);
  }

  // A key formation ends: checked as the tree reader checks it (its fields, then t, then at).
  void endEntry() {
    if (formations_.problem.found()) return;
    const std::string path = entryPath();
    if (entry_.unknown.found()) return formations_.problem.note(entry_.unknown.message);
    if (!entry_.hasT) return formations_.problem.note(path + ".t: missing");
    if (!entry_.at.present) return formations_.problem.note(path + ".at: missing");
    KeyFormation formation;
    try {
      formation.t = readNumber(entry_.t, path + ".t");
      formation.at = entry_.at.take();
    } catch (const InputError& e) {
      return formations_.problem.note(e.what());
    }
    formations_.value.push_back(std::move(formation));
  }

  void restartElements() {
    switch (field_) {
      case Field::Dancers: return dancers_.restart();
      case Field::Links: return links_.restart();
      case Field::Pins: return pins_.restart();
      default: return formations_.restart();
    }
  }

  Problem& elementsProblem() {
    switch (field_) {
      case Field::Dancers: return dancers_.problem;
      case Field::Links: return links_.problem;
      case Field::Pins: return pins_.problem;
      default: return formations_.problem;
    }
  }

  void noteNotAnArray() {
    const char* are = field_ == Field::Dancers ? kDancersAre
                      : field_ == Field::Links ? kLinksAre
                      : field_ == Field::Pins  ? kPinsAre
                                               : kFormationsAre;
    elementsProblem().note(fieldKey_ + ": must be an array of " + are);
  }

  // Element k of dancers, links or pins, read as the tree reader reads it.
  void readElement(size_t k, const json& value) {
    try {
      if (field_ == Field::Dancers) dancers_.value.push_back(readDancer(value, k));
      if (field_ == Field::Links) links_.value.push_back(readLink(value, k));
      if (field_ == Field::Pins) pins_.value.push_back(readPin(value, k));
    } catch (const InputError& e) {
      elementsProblem().note(e.what());
    }
  }

  // The value being built is whole: a small field, an element, or a key formation's t.
  void builtValue() {
    json value = builder_.take();
    const Role role = frames_.back().role;
    if (role == Role::Root) small_[fieldKey_] = std::move(value);
    else if (role == Role::Elements) readElement(element_, value);
    else if (role == Role::Entry) entry_.t = std::move(value);
  }

  PathTracker& tracker_;
  std::vector<Open> open_;
  bool lastKeyKept_ = true;

  std::vector<Frame> frames_;
  ValueBuilder builder_;
  bool rootIsObject_ = true;
  std::string fieldKey_;  // the top-level field being read, and what it is
  Field field_ = Field::Ignored;
  size_t element_ = 0;    // the index of the element of dancers, links or pins being built

  // The key formation being read.
  struct Entry {
    size_t index = 0;
    bool hasT = false;
    json t;
    FieldRead<Formation> at;
    Problem unknown;         // its first field in key order that is neither t nor at
    std::string unknownKey;
  };
  Entry entry_;
  EntryKey entryKey_ = EntryKey::Other;

  json small_ = json::object();  // format, version, title, settings, stage, timing, limits
  FieldRead<Formation> start_, end_;
  FieldRead<std::vector<Dancer>> dancers_;
  FieldRead<std::vector<std::array<int, 2>>> links_;
  FieldRead<std::vector<Pin>> pins_;
  FieldRead<std::vector<KeyFormation>> formations_;
};

}  // namespace

ParsedChoreography parseChoreographyStreamed(const std::string& text) {
  ParsedChoreography parsed;
  try {
    const InputShape shape = choreographyShape();
    PathTracker tracker(shape);
    StreamedChoreography reader(tracker);
    runParser(text, tracker, [&] { json::sax_parse(text, &reader); });
    parsed.value = reader.finish();
    parsed.error = checkChoreography(parsed.value);
  } catch (const InputError& e) {
    parsed.error = printableText(e.what());
  }
  return parsed;
}

}  // namespace samba
