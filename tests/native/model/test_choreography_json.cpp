// SPDX-License-Identifier: MIT
// test_choreography_json.cpp: the file format's reader and writers: defaults, every field, exact
// round trips, and a one-line message naming the JSON path for every kind of bad input.
#include "core/model/choreography_json.h"

#include "same_choreography.h"
#include "utf8_oracle.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>
#include <string>

using namespace samba;
using namespace samba::testing;

namespace {

// The message of parseChoreography, which both readers give (test_choreography_stream.cpp).
std::string errorOf(const std::string& text) {
  const std::string message = parseChoreography(text).error;
  CHECK(parseChoreographyTree(text).error == message);
  CHECK(parseChoreographyStreamed(text).error == message);
  return message;
}

// A valid file with n dancers on a line, as text, with `extra` spliced in as further top-level fields.
std::string lineFile(int n, const std::string& extra = "") {
  std::string start, end;
  for (int i = 0; i < n; ++i) {
    start += (i ? "," : "") + std::string("[") + std::to_string(i) + ",0]";
    end += (i ? "," : "") + std::string("[") + std::to_string(i) + ",10]";
  }
  return "{\"start\":[" + start + "],\"end\":[" + end + "]" + extra + "}";
}

// Every field away from its default, with numbers whose shortest decimal text is long.
Choreography everyField() {
  Choreography c;
  c.start = {Point(0.1, 1.0 / 3), Point(-0.0, 1e7), Point(5e-324, -2.0 / 7),
             Point(std::acos(-1.0), 1e-300)};
  c.end = {Point(1, 2), Point(3.0000000000000004, 4), Point(-1e7, 0.7), Point(123.456, 9.99e-5)};
  c.dancers = {{"Ana", "#d33"}, {"Bea \"B\" \xc3\xa9", ""}, {"", "#112233"}, {"Dee", "#abcd"}};
  c.links = {{0, 2}, {3, 1}};
  c.pins = {{1, 0.1, Point(0.3, -0.6)}, {3, 0.7, Point(2.0 / 3, 1e-7)}};
  c.formations = {{0.25, {Point(1, 1), Point(2, 2), Point(3, 3), Point(0.1, 0.2)}},
                  {0.75, {Point(4, 4), Point(5, 5), Point(6, 6), Point(0.3, 0.4)}}};
  c.settings.motion = Motion::Lisama;
  c.settings.frames = 17;
  c.settings.radius = 0.1 + 0.2;
  c.settings.spread = 3;
  c.settings.schedule = Schedule::Fixed;
  c.settings.step = 1.0 / 3;
  c.settings.maxPasses = 12;
  c.settings.tolerance = 1e-9;
  c.stage = {12.5, 8.0 / 3, Unit::Foot, Audience::Left, 0.1 + 0.7, Point(-0.1, 2.0 / 3)};
  c.timing = {97.3, 24, -1.0 / 7, "Song \xc3\xa9 \"one\".ogg"};
  c.limits = {0.1 + 0.2, 2.0 / 3, 1.0 / 3};
  return c;
}

}  // namespace

TEST_CASE("only start and end are required; the rest takes the brief's defaults") {
  ParsedChoreography parsed = parseChoreography(lineFile(4));
  REQUIRE(parsed.error == "");
  const Choreography& c = parsed.value;
  CHECK(c.start.size() == 4);
  CHECK(c.end[3] == Point(3, 10));
  CHECK(c.dancers.empty());
  CHECK(c.links == std::vector<std::array<int, 2>>{{0, 1}, {1, 2}, {2, 3}});
  CHECK(c.pins.empty());
  CHECK(c.formations.empty());
  const Settings defaults;
  CHECK(c.settings.motion == Motion::Samba);
  CHECK(c.settings.frames == 30);
  CHECK(c.settings.radius == 150);
  CHECK(c.settings.spread == 8);
  CHECK(c.settings.schedule == Schedule::Halving);
  CHECK(c.settings.step == 0.5);
  CHECK(c.settings.maxPasses == 1000);
  CHECK(c.settings.tolerance == 1e-6);
  CHECK(c.settings.tolerance == defaults.tolerance);

  CHECK(parseChoreography(lineFile(1)).value.links.empty());
  CHECK(parseChoreography(lineFile(3, ",\"links\":[]")).value.links.empty());
  CHECK(parseChoreography(lineFile(3, ",\"settings\":{}")).value.settings.frames == 30);
}

TEST_CASE("every field is read") {
  const std::string text = R"({"format": "samba", "version": 1,
    "start": [[0, 0], [10, 0], [20, 0]], "end": [[0, 5], [10, 5], [20, 5.5]],
    "dancers": [{"name": "Ana", "color": "#d33"}, {"name": "Bo"}, {}],
    "links": [[0, 2]],
    "pins": [{"dancer": 2, "t": 0.25, "at": [1.5, -2]}],
    "formations": [{"t": 0.4, "at": [[1, 1], [2, 2], [3, 3]]}],
    "settings": {"motion": "sam", "frames": 12, "radius": 75.5, "spread": 4,
                 "schedule": "fixed", "step": 0.25, "maxPasses": 9, "tolerance": 0}})";
  ParsedChoreography parsed = parseChoreography(text);
  REQUIRE(parsed.error == "");
  const Choreography& c = parsed.value;
  CHECK(c.end[2] == Point(20, 5.5));
  REQUIRE(c.dancers.size() == 3);
  CHECK(c.dancers[0].name == "Ana");
  CHECK(c.dancers[0].color == "#d33");
  CHECK(c.dancers[1].name == "Bo");
  CHECK(c.dancers[1].color == "");
  CHECK(c.dancers[2].name == "");
  CHECK(c.links == std::vector<std::array<int, 2>>{{0, 2}});
  REQUIRE(c.pins.size() == 1);
  CHECK(c.pins[0].dancer == 2);
  CHECK(c.pins[0].t == 0.25);
  CHECK(c.pins[0].at == Point(1.5, -2));
  REQUIRE(c.formations.size() == 1);
  CHECK(c.formations[0].t == 0.4);
  CHECK(c.formations[0].at[2] == Point(3, 3));
  CHECK(c.settings.motion == Motion::Sam);
  CHECK(c.settings.frames == 12);
  CHECK(c.settings.radius == 75.5);
  CHECK(c.settings.spread == 4);
  CHECK(c.settings.schedule == Schedule::Fixed);
  CHECK(c.settings.step == 0.25);
  CHECK(c.settings.maxPasses == 9);
  CHECK(c.settings.tolerance == 0);
}

TEST_CASE("motion and schedule names") {
  const std::pair<const char*, Motion> motions[] = {
      {"linear", Motion::Linear}, {"lisama", Motion::Lisama}, {"samba", Motion::Samba}};
  for (const auto& [name, motion] : motions) {
    ParsedChoreography parsed =
        parseChoreography(lineFile(4, ",\"settings\":{\"motion\":\"" + std::string(name) + "\"}"));
    REQUIRE(parsed.error == "");
    CHECK(parsed.value.settings.motion == motion);
  }
  CHECK(parseChoreography(lineFile(2, R"(,"settings":{"motion":"dynamic"})")).value.settings.motion ==
        Motion::Dynamic);
  CHECK(parseChoreography(lineFile(2, R"(,"settings":{"motion":"spiral"})")).value.settings.motion ==
        Motion::Spiral);
  CHECK(errorOf(lineFile(4, R"(,"settings":{"motion":"fast"})")) ==
        "settings.motion: unknown motion \"fast\" (linear, dynamic, spiral, sam, lisama or samba)");
  CHECK(errorOf(lineFile(4, R"(,"settings":{"motion":"Samba"})")).find("unknown motion") !=
        std::string::npos);
  CHECK(errorOf(lineFile(4, R"(,"settings":{"schedule":"linear"})")) ==
        "settings.schedule: unknown schedule \"linear\" (halving or fixed)");
  CHECK(parseChoreography(lineFile(4, R"(,"settings":{"solver":"paper"})")).value.settings.solver ==
        Solver::Paper);
  CHECK(parseChoreography(lineFile(4, "")).value.settings.solver == Solver::Steady);
  CHECK(errorOf(lineFile(4, R"(,"settings":{"solver":"fast"})")) ==
        "settings.solver: unknown solver \"fast\" (steady or paper)");
  CHECK(errorOf(lineFile(4, R"(,"settings":{"solver":1})")).rfind("settings.solver: ", 0) == 0);
  CHECK(errorOf(lineFile(4, R"(,"settings":{"motion":"spiral"})")) ==
        "settings.motion: spiral needs exactly 2 dancers");
}

TEST_CASE("integers may be written as integral numbers") {
  CHECK(parseChoreography(lineFile(3, R"(,"settings":{"frames":3e1})")).value.settings.frames == 30);
  CHECK(parseChoreography(lineFile(3, R"(,"settings":{"frames":12.0})")).value.settings.frames == 12);
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frames":12.5})")) == "settings.frames: must be an integer");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frames":1e30})")) == "settings.frames: must be 1..2000");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frames":-99999999999})")) ==
        "settings.frames: must be 1..2000");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"maxPasses":18446744073709551615})")) ==
        "settings.maxPasses: must be 0..100000");
}

TEST_CASE("write then parse gives the same bits") {
  const Choreography original = everyField();
  const std::string text = writeChoreography(original);
  ParsedChoreography parsed = parseChoreography(text);
  REQUIRE(parsed.error == "");
  checkSameChoreography(original, parsed.value);
  CHECK(writeChoreography(parsed.value) == text);

  // Random doubles of every magnitude the format allows.
  std::mt19937_64 bits(7);
  Choreography random;
  for (int i = 0; i < 500; ++i) {
    auto draw = [&bits] {
      double mantissa = static_cast<double>(bits() >> 11) * 0x1.0p-53;
      int exponent = static_cast<int>(bits() % 1100) - 1074 + 23;
      double x = std::ldexp(mantissa, std::min(exponent, 23));
      return bits() % 2 ? x : -x;
    };
    double x = draw();
    random.start.emplace_back(x, draw());
    x = draw();
    random.end.emplace_back(x, draw());
  }
  ParsedChoreography back = parseChoreography(writeChoreography(random));
  REQUIRE(back.error == "");
  checkSameBits(random.start, back.value.start);
  checkSameBits(random.end, back.value.end);
}

TEST_CASE("the writer fills default dancers and writes every field") {
  Choreography c = parseChoreography(lineFile(3)).value;
  nlohmann::json j = nlohmann::json::parse(writeChoreography(c));
  CHECK(j["format"] == "samba");
  CHECK(j["version"] == 1);
  CHECK(j["dancers"] == nlohmann::json::parse(
                            R"([{"name":"","color":""},{"name":"","color":""},{"name":"","color":""}])"));
  CHECK(j["links"] == nlohmann::json::parse("[[0,1],[1,2]]"));
  CHECK(j["pins"] == nlohmann::json::array());
  CHECK(j["formations"] == nlohmann::json::array());
  CHECK(j["settings"] == nlohmann::json::parse(R"({"motion":"samba","frames":30,"radius":150,"solver":"steady","apart":false,
      "spread":8,"schedule":"halving","step":0.5,"maxPasses":1000,"tolerance":1e-6})"));
  ParsedChoreography back = parseChoreography(j.dump());
  REQUIRE(back.error == "");
  CHECK(back.value.dancers.size() == 3);
}

TEST_CASE("a result is the choreography plus frames, passes, error and history, and reads back") {
  const Choreography c = everyField();
  Result result;
  for (int k = 0; k < c.settings.frames + 2; ++k) {
    Formation frame = c.start;
    for (Point& p : frame) p += Point(k / 3.0, -k / 7.0);
    result.frames.push_back(frame);
  }
  result.passes = 3;
  result.history = {0.3, 0.1 / 3, 1e-17};
  result.error = result.history.back();

  const std::string text = writeResult(c, result);
  CHECK(text.find("null") == std::string::npos);
  nlohmann::json j = nlohmann::json::parse(text);
  REQUIRE(j["frames"].size() == result.frames.size());
  for (size_t k = 0; k < result.frames.size(); ++k) {
    REQUIRE(j["frames"][k].size() == c.start.size());
    for (size_t i = 0; i < c.start.size(); ++i)
      for (int d = 0; d < 2; ++d)
        CHECK(bitsOf(j["frames"][k][i][d].get<double>()) == bitsOf(result.frames[k][i][d]));
  }
  CHECK(j["passes"] == 3);
  CHECK(bitsOf(j["error"].get<double>()) == bitsOf(result.error));
  CHECK(j["history"].get<std::vector<double>>() == result.history);

  ParsedChoreography back = parseChoreography(text);
  REQUIRE(back.error == "");
  checkSameChoreography(c, back.value);

  ParsedFrames frames = parseFrames(text);
  REQUIRE(frames.error == "");
  CHECK(bitsOf(frames.radius) == bitsOf(c.settings.radius));
  REQUIRE(frames.frames.size() == result.frames.size());
  for (size_t k = 0; k < result.frames.size(); ++k) checkSameBits(frames.frames[k], result.frames[k]);
}

TEST_CASE("malformed JSON gives nlohmann's byte position") {
  CHECK(errorOf("{\"start\": NaN}").rfind("malformed JSON at byte 11: ", 0) == 0);
  CHECK(errorOf("{\"start\": [[0, 0]], \"end\": [[1, Infinity]]}").rfind("malformed JSON at byte ", 0) ==
        0);
  CHECK(errorOf("").rfind("malformed JSON at byte 1: ", 0) == 0);
  CHECK(errorOf("{\"start\": [[0, 0]]").rfind("malformed JSON at byte ", 0) == 0);
  CHECK(errorOf(lineFile(2) + " x").rfind("malformed JSON at byte ", 0) == 0);
  for (const std::string& text : {std::string("{\"start\": NaN}"), std::string("[1, 2,]"),
                                  std::string("{\"a\": \"\n\"}")})
    CHECK(errorOf(text).find('\n') == std::string::npos);
}

TEST_CASE("wrong types name the JSON path") {
  CHECK(errorOf("[]") == "input: must be an object");
  CHECK(errorOf("{\"end\": [[0, 0]]}") == "start: missing (it is required)");
  CHECK(errorOf("{\"start\": [[0, 0]]}") == "end: missing (it is required)");
  CHECK(errorOf(R"({"start": {}, "end": []})") == "start: must be an array of [x, y] points");
  CHECK(errorOf(R"({"start": [[0, 0], [1, 1], [2]], "end": []})") == "start[2]: must be [x, y]");
  CHECK(errorOf(R"({"start": [[0, 0], [1, 1], [2, 3, 4]], "end": []})") == "start[2]: must be [x, y]");
  CHECK(errorOf(R"({"start": [[0, 0], [1, 1], 5], "end": []})") == "start[2]: must be [x, y]");
  CHECK(errorOf(R"({"start": [[0, 0]], "end": [[0, "1"]]})") == "end[0][1]: must be a number");
  CHECK(errorOf(R"({"start": [[0, null]], "end": [[0, 1]]})") == "start[0][1]: must be a number");
  CHECK(errorOf(lineFile(3, R"(,"format":"other")")) == "format: must be \"samba\"");
  CHECK(errorOf(lineFile(3, R"(,"format":1)")) == "format: must be \"samba\"");
  CHECK(errorOf(lineFile(3, R"(,"version":3)")) == "version: unsupported version 3");
  CHECK(errorOf(lineFile(3, R"(,"version":"1")")) == "version: must be an integer");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frames":"30"})")) == "settings.frames: must be an integer");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"radius":"big"})")) == "settings.radius: must be a number");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"motion":3})")) == "settings.motion: must be a string");
  CHECK(errorOf(lineFile(3, R"(,"settings":[])")) == "settings: must be an object");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frame":30})")) == "settings: unknown field \"frame\"");
  CHECK(errorOf(lineFile(3, R"(,"name":"x")")) == "input: unknown field \"name\"");
  CHECK(errorOf(lineFile(3, R"(,"title":7)")) == "title: must be a string");
  CHECK(errorOf(lineFile(3, R"(,"dancers":[{"straight": 1}, {}, {}])")) == "dancers[0].straight: must be true or false");
  CHECK(errorOf(lineFile(3, R"(,"dancers":{})")) ==
        "dancers: must be an array of {\"name\", \"color\"} objects");
  CHECK(errorOf(lineFile(3, R"(,"dancers":[{}, {"name": 5}, {}])")) == "dancers[1].name: must be a string");
  CHECK(errorOf(lineFile(3, R"(,"links":[[0, 1], [1]])")) == "links[1]: must be [i, j]");
  CHECK(errorOf(lineFile(3, R"(,"links":[[0, 1], [1, 1.5]])")) == "links[1][1]: must be an integer");
  CHECK(errorOf(lineFile(3, R"(,"links":[[0, 1], [1, 7]])")) == "links[1][1]: no dancer 7");
  CHECK(errorOf(lineFile(3, R"(,"pins":[{"dancer": 0, "t": 0.5}])")) == "pins[0].at: missing");
  CHECK(errorOf(lineFile(3, R"(,"pins":[{"dancer": 0, "t": 0.5, "at": [1, 2], "x": 1}])")) ==
        "pins[0]: unknown field \"x\"");
  CHECK(errorOf(lineFile(3, R"(,"pins":[{"dancer": "0", "t": 0.5, "at": [1, 2]}])")) ==
        "pins[0].dancer: must be an integer");
  CHECK(errorOf(lineFile(3, R"(,"pins":[{"dancer": 9, "t": 0.5, "at": [1, 2]}])")) ==
        "pins[0].dancer: no dancer 9");
  CHECK(errorOf(lineFile(3, R"(,"pins":[{"dancer": 1, "t": 1, "at": [1, 2]}])")) ==
        "pins[0].t: must be in (0, 1)");
  CHECK(errorOf(lineFile(3, R"(,"pins":[{"dancer": 1, "t": 0.5, "at": [1]}])")) ==
        "pins[0].at: must be [x, y]");
  CHECK(errorOf(lineFile(3, R"(,"formations":[{"t": 0.5, "at": [[1, 1]]}])")) ==
        "formations[0].at has 1 points, start has 3");
  CHECK(errorOf(lineFile(3, R"(,"formations":[{"at": [[1, 1]]}])")) == "formations[0].t: missing");
  CHECK(errorOf(lineFile(3, R"(,"formations":[{"t": 0.5, "at": [[0,0],[1,1],[2,2]]},
                                               {"t": 0.5, "at": [[0,0],[1,1],[2,2]]}])")) ==
        "formations[1].t: must be after formations[0].t");
}

TEST_CASE("non-finite, huge and out-of-range numbers") {
  // JSON has no NaN or infinity; a number too big for a double reads as infinity.
  CHECK(errorOf(R"({"start": [[0, 1e400]], "end": [[0, 0]]})") == "start[0][1]: not a finite number");
  CHECK(errorOf(R"({"start": [[0, 0]], "end": [[-1e400, 0]]})") == "end[0][0]: not a finite number");
  CHECK(errorOf(R"({"start": [[1e308, 0]], "end": [[0, 0]]})") ==
        "start[0][0]: out of range (|x| <= 1e7)");
  CHECK(errorOf(R"({"start": [[10000001, 0]], "end": [[0, 0]]})") ==
        "start[0][0]: out of range (|x| <= 1e7)");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"radius":1e400})")) == "settings.radius: not a finite number");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"radius":0})")) == "settings.radius: must be in [1e-6, 1e8]");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"radius":-5})")) == "settings.radius: must be in [1e-6, 1e8]");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"tolerance":1e999})")) ==
        "settings.tolerance: not a finite number");
  CHECK(errorOf(R"({"start": [[0, 0], [1, 1]], "end": [[0, 0]]})") == "end has 1 points, start has 2");
}

TEST_CASE("size limits") {
  CHECK(errorOf(lineFile(10000)) == "");
  CHECK(errorOf(lineFile(10001)) == "start: at most 10000 dancers");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frames":2000})")) == "");
  CHECK(errorOf(lineFile(3, R"(,"settings":{"frames":2001})")) == "settings.frames: must be 1..2000");

  std::string padded = lineFile(3);
  padded.append(kMaxInputBytes - padded.size(), ' ');
  CHECK(errorOf(padded) == "");
  padded.push_back(' ');
  CHECK(errorOf(padded) == "input is over 64 MiB");

  CHECK(errorOf(std::string(100, '[') + std::string(100, ']')) == "input nests deeper than 16 levels");
  std::string manyValues = "[0";
  for (int i = 0; i < 8000000; ++i) manyValues += ",0";
  manyValues += "]";
  CHECK(errorOf(manyValues) == "input holds more than 8000000 values");
}

TEST_CASE("arrays past their limit are refused as the parser reaches them") {
  auto pointList = [](int count) {
    std::string list = "[";
    for (int i = 0; i < count; ++i) list += (i ? ",[" : "[") + std::to_string(i) + ",0]";
    return list + "]";
  };
  auto list = [](int count, const std::string& item) {
    std::string text = "[";
    for (int i = 0; i < count; ++i) text += (i ? "," : "") + item;
    return text + "]";
  };
  // Each refusal comes before the rest of the file is read: the malformed tail is never reached.
  const std::string tail = ", \"end\": [[0, 0]], oops";
  CHECK(errorOf("{\"start\": " + pointList(10001) + tail) == "start: at most 10000 dancers");
  CHECK(errorOf("{\"start\": [[0, 0]], \"end\": " + pointList(10001) + ", oops") ==
        "end: at most 10000 points");
  CHECK(errorOf(lineFile(3, ",\"formations\": [{\"t\": 0.5, \"at\": " + pointList(10001) + "}], oops")) ==
        "formations[0].at: at most 10000 points");
  CHECK(errorOf(lineFile(3, ",\"formations\": " + list(101, "0") + ", oops")) ==
        "formations: at most 100 formations");
  CHECK(errorOf(lineFile(3, ",\"links\": " + list(100001, "[0,1]") + ", oops")) ==
        "links: at most 100000 links");
  // The count is checked before the entries are: numbers in place of objects are refused by count.
  CHECK(errorOf(lineFile(3, ",\"pins\": " + list(10001, "0") + ", oops")) == "pins: at most 10000 pins");
  CHECK(errorOf(lineFile(3, ",\"dancers\": " + list(10001, "0") + ", oops")) ==
        "dancers: at most 10000 entries");
  // A field the format does not have is refused at its name, before its value is read.
  CHECK(errorOf("{\"name\": [1, 2, oops") == "input: unknown field \"name\"");

  // The limits themselves are allowed.
  CHECK(errorOf(lineFile(2, ",\"links\": " + list(100000, "[0,1]"))) == "");
  CHECK(errorOf(lineFile(2, ",\"formations\": " + list(100, "{\"t\": 0.5, \"at\": [[0,0],[1,1]]}"))) ==
        "formations[1].t: must be after formations[0].t");

  std::string frames = "{\"frames\": [[[0, 0]]";
  for (int k = 1; k < 12103; ++k) frames += ", [[0, 0]]";
  CHECK(parseFrames(frames + ", oops").error == "frames: at most 12102 frames");
  CHECK(parseFrames("{\"frames\": [[[0, 0]], " + pointList(10001) + ", oops").error ==
        "frames[1]: at most 10000 points");
}

TEST_CASE("the fields a reader ignores are skipped, not refused") {
  // A result reads as its choreography, whatever its frames hold; a steadiness input ignores all
  // but frames and settings.
  ParsedChoreography fromResult = parseChoreography(
      lineFile(2, ",\"frames\": [[[0, 0]], {\"any\": [\"thing\"]}], \"history\": [1, 2], \"passes\": 3, "
                  "\"error\": 0.5, \"times\": [0, 1]"));
  CHECK(fromResult.error == "");
  CHECK(fromResult.value.start.size() == 2);
  ParsedFrames frames = parseFrames(
      "{\"start\": {\"a\": [1, [2, {\"b\": 3}]]}, \"frames\": [[[0, 0]], [[1, 1]]], \"title\": \"x\", "
      "\"settings\": {\"radius\": 20}}");
  CHECK(frames.error == "");
  CHECK(frames.frames.size() == 2);
  CHECK(frames.radius == 20);
  // Still parsed: a skipped field must be well-formed JSON, and deeply nested values are refused.
  CHECK(errorOf(lineFile(2, ",\"history\": [1, 2")).rfind("malformed JSON at byte ", 0) == 0);
  CHECK(errorOf(lineFile(2, ",\"history\": " + std::string(40, '[') + std::string(40, ']'))) ==
        "input nests deeper than 16 levels");
}

TEST_CASE("messages are one line of well-formed UTF-8 whatever the input's bytes") {
  // nlohmann quotes the bytes it last read; those that are not UTF-8 come out escaped.
  const std::string invalid = errorOf("{\"start\": [[0, 0]], \"end\": \"\xff\xfe\"}");
  CHECK(invalid.rfind("malformed JSON at byte ", 0) == 0);
  CHECK(invalid.find("\\xFF") != std::string::npos);
  CHECK(isWellFormedUtf8(invalid));
  const std::string truncated = errorOf("{\"start\": [[0, 0]], \"en\xe2\x82");
  CHECK(isWellFormedUtf8(truncated));
  // A key holding a line separator or an escape sequence, quoted in a path.
  const std::string separator =
      errorOf(lineFile(2, ",\"settings\": {\"\xe2\x80\xa8x\": 1e400}"));
  CHECK(separator == "settings.\\u2028x: not a finite number");
  CHECK(errorOf("{\"\\u001b[2J\": 1}") == "input: unknown field \"\\u001b[2J\"");

  std::mt19937 random(5);
  const std::string valid = lineFile(3, ",\"dancers\": [{\"name\": \"Ana\"}, {}, {}]");
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = valid;
    for (int k = 0; k < 3; ++k)
      text[std::uniform_int_distribution<size_t>(0, text.size() - 1)(random)] =
          static_cast<char>(std::uniform_int_distribution<int>(0, 255)(random));
    for (const std::string& message : {errorOf(text), parseFrames(text).error}) {
      REQUIRE_MESSAGE(isWellFormedUtf8(message), message);
      for (unsigned char c : message) REQUIRE((c >= 0x20 && c != 0x7f));
    }
  }
}

TEST_CASE("parseFrames: the input of a steadiness measurement") {
  ParsedFrames parsed = parseFrames(R"({"frames": [[[0, 0], [1, 0]], [[0, 1], [1, 1]]]})");
  REQUIRE(parsed.error == "");
  CHECK(parsed.frames.size() == 2);
  CHECK(parsed.frames[1][1] == Point(1, 1));
  CHECK(parsed.radius == 150);
  CHECK(parsed.times == std::vector<double>{0, 1});
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[1, 1]], [[0, 2]]], "times": [0, 0.25, 1]})").times ==
        std::vector<double>{0, 0.25, 1});
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[1, 1]], [[0, 2]]], "times": {}})").error ==
        "times: must be an array of numbers");
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[1, 1]], [[0, 2]]], "times": [0, 1]})").error ==
        "times has 2 entries, frames has 3");
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[0, 1]]], "settings": {"radius": 20, "frames": 3}})")
            .radius == 20);
  CHECK(parseFrames("{}").error == "frames: missing (it is required)");
  CHECK(parseFrames("[]").error == "input: must be an object");
  CHECK(parseFrames(R"({"frames": [[[0, 0]]]})").error == "frames: needs at least 2 frames");
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[0, 0], [1, 1]]]})").error ==
        "frames[1] has 2 points, frames[0] has 1");
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[0, 1e400]]]})").error ==
        "frames[1][0][1]: not a finite number");
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[0, "a"]]]})").error == "frames[1][0][1]: must be a number");
  CHECK(parseFrames(R"({"frames": [[[0, 0]], [[0, 1]]], "settings": {"radius": -1}})").error ==
        "settings.radius: must be in [1e-6, 1e8]");
  CHECK(parseFrames(R"({"frames": 5})").error == "frames: must be an array of formations");
  CHECK(parseFrames("{\"frames\": NaN}").error.rfind("malformed JSON at byte ", 0) == 0);
}

TEST_CASE("stage, timing and limits: read, defaults, written, and refused out of range") {
  ParsedChoreography parsed = parseChoreography(lineFile(2, R"(,"stage":{"width":12,"depth":8,"unit":"ft",
      "audience":"none","scale":10,"corner":[-60,-40]},"timing":{"tempo":96,"counts":32,"offset":1.25,
      "audio":"song.ogg"},"limits":{"spacing":1.5,"speed":2,"acceleration":6})"));
  REQUIRE(parsed.error == "");
  const Choreography& c = parsed.value;
  CHECK(c.stage.width == 12);
  CHECK(c.stage.depth == 8);
  CHECK(c.stage.unit == Unit::Foot);
  CHECK(c.stage.audience == Audience::None);
  CHECK(c.stage.scale == 10);
  CHECK(c.stage.corner == Point(-60, -40));
  CHECK(c.timing.tempo == 96);
  CHECK(c.timing.counts == 32);
  CHECK(c.timing.offset == 1.25);
  CHECK(c.timing.audio == "song.ogg");
  CHECK(c.limits.spacing == 1.5);
  CHECK(c.limits.speed == 2);
  CHECK(c.limits.acceleration == 6);
  nlohmann::json j = nlohmann::json::parse(writeChoreography(c));
  CHECK(j["stage"] == nlohmann::json::parse(
                          R"({"width":12,"depth":8,"unit":"ft","audience":"none","scale":10,"corner":[-60,-40],
                              "hashes":"college"})"));
  CHECK(j["timing"] == nlohmann::json::parse(R"({"tempo":96,"counts":32,"offset":1.25,"audio":"song.ogg"})"));
  CHECK(j["limits"] == nlohmann::json::parse(R"({"spacing":1.5,"speed":2,"acceleration":6})"));

  // A partial stage takes the defaults for the rest; timing and limits default to 8 counts at
  // 120 bpm (the 4 s the app always played) and 0.75 m, 3 m/s, 4 m/s^2.
  const Choreography partial = parseChoreography(lineFile(2, R"(,"stage":{"width":12,"depth":8})")).value;
  CHECK(partial.stage.unit == Unit::Metre);
  CHECK(partial.stage.audience == Audience::Bottom);
  CHECK(partial.stage.scale == 50);
  CHECK(partial.stage.corner == Point(0, 0));
  CHECK(partial.timing.tempo == 120);
  CHECK(partial.timing.counts == 8);
  CHECK(partial.timing.offset == 0);
  CHECK(partial.timing.audio == "");
  CHECK(partial.limits.spacing == 0.75);
  CHECK(partial.limits.speed == 3);
  CHECK(partial.limits.acceleration == 4);

  CHECK(errorOf(lineFile(2, R"(,"stage":{"width":0})")) == "stage.width: must be in [0.5, 100000]");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"depth":1e6})")) == "stage.depth: must be in [0.5, 100000]");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"width":"12"})")) == "stage.width: must be a number");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"unit":"yd"})")) == "stage.unit: unknown unit \"yd\" (m or ft)");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"audience":"front"})")) ==
        "stage.audience: unknown side \"front\" (bottom, top, left, right or none)");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"scale":-1})")) == "stage.scale: must be in [1e-6, 1e6]");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"corner":[0]})")) == "stage.corner: must be [x, y]");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"corner":[0, -2.5e7]})")) == "stage.corner[1]: must be in [-2e7, 2e7]");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"size":3})")) == "stage: unknown field \"size\"");
  CHECK(errorOf(lineFile(2, R"(,"stage":{"hashes":"nfl"})")) ==
        "stage.hashes: unknown hashes \"nfl\" (college, high-school or pro)");
  CHECK(errorOf(lineFile(2, R"(,"stage":[])")) == "stage: must be an object");
  CHECK(errorOf(lineFile(2, R"(,"timing":{"tempo":19.9})")) == "timing.tempo: must be in [20, 400] beats per minute");
  CHECK(errorOf(lineFile(2, R"(,"timing":{"tempo":401})")) == "timing.tempo: must be in [20, 400] beats per minute");
  CHECK(errorOf(lineFile(2, R"(,"timing":{"counts":0})")) == "timing.counts: must be 1..100000");
  CHECK(errorOf(lineFile(2, R"(,"timing":{"counts":8.5})")) == "timing.counts: must be an integer");
  CHECK(errorOf(lineFile(2, R"(,"timing":{"offset":1e9})")) == "timing.offset: must be in [-86400, 86400] seconds");
  CHECK(errorOf(lineFile(2, ",\"timing\":{\"audio\":\"" + std::string(256, 'a') + "\"}")) ==
        "timing.audio: at most 255 bytes");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"spacing":0})")) == "limits.spacing: must be in (0, 1000] metres");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"speed":-3})")) == "limits.speed: must be in (0, 100000] metres per second");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"speed":1e999})")) == "limits.speed: not a finite number");
  // Acceleration in (0, 100000] m/s^2: 0, below it, NaN (as the page sends a blank) and beyond it refused.
  const std::string accelerationRange = "limits.acceleration: must be in (0, 100000] metres per second squared";
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":0})")) == accelerationRange);
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":-4})")) == accelerationRange);
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":100000.00000001})")) == accelerationRange);
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":1e999})")) == "limits.acceleration: not a finite number");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":"fast"})")) == "limits.acceleration: must be a number");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":100000})")) == "");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"acceleration":1e-9})")) == "");
  CHECK(errorOf(lineFile(2, R"(,"limits":{"jerk":1})")) == "limits: unknown field \"jerk\"");
  // A name read from a file is held to the rule of the app's roster.
  CHECK(errorOf(lineFile(2, ",\"dancers\":[{\"name\":\"Ana\"},{\"name\":\"" + std::string(101, 'b') + "\"}]")) ==
        "dancers[1].name: at most 100 characters");
  CHECK(errorOf(lineFile(2, R"(,"dancers":[{"name":"Ana\tBen"},{}])")) ==
        "dancers[0].name: cannot hold control characters (such as tabs or line breaks)");
}

TEST_CASE("a file from before stages opens on the stage that fits it, in whole metres") {
  // Places from x = 0 to 400 and y = 0 to 10 (file units, 50 to the metre): 0 to 8 m by 0 to 0.2 m,
  // a metre to spare on each side, rounded out: from (-1, -1) m, 10 x 3 m.
  const std::string text = R"({"start":[[0,0],[400,0]],"end":[[0,10],[400,10]]})";
  const Choreography c = parseChoreography(text).value;
  CHECK(c.stage.unit == Unit::Metre);
  CHECK(c.stage.scale == 50);
  CHECK(c.stage.corner == Point(-50, -50));
  CHECK(c.stage.width == 10);
  CHECK(c.stage.depth == 3);
  // The places, key formations and pins are all inside it; written out, it reads back the same.
  const std::string written = writeChoreography(c);
  CHECK(writeChoreography(parseChoreography(written).value) == written);
  const Choreography pinned = parseChoreography(
      R"({"start":[[0,0]],"end":[[0,0]],"pins":[{"dancer":0,"t":0.5,"at":[-120,260]}]})").value;
  CHECK(pinned.stage.corner == Point(-200, -50));   // -2.4 m - 1 m, down to -4 m
  CHECK(pinned.stage.width == 5);                   // to 1 m
  CHECK(pinned.stage.depth == 8);                   // -1 m to 5.2 + 1 m, up to 7 m
}

TEST_CASE("the title and the dancers kept straight: read, written only where set, read back") {
  ParsedChoreography parsed = parseChoreography(lineFile(3, R"(,"title":"Spring show: the finale",
      "dancers":[{"name":"Ana","straight":true},{"straight":false},{}],"stage":{"hashes":"high-school"})"));
  REQUIRE(parsed.error == "");
  const Choreography& c = parsed.value;
  CHECK(c.title == "Spring show: the finale");
  CHECK(c.dancers[0].straight);
  CHECK_FALSE(c.dancers[1].straight);
  CHECK_FALSE(c.dancers[2].straight);
  CHECK(c.stage.hashes == Hashes::HighSchool);
  nlohmann::json j = nlohmann::json::parse(writeChoreography(c));
  CHECK(j["title"] == "Spring show: the finale");
  CHECK(j["dancers"][0] == nlohmann::json::parse(R"({"name":"Ana","color":"","straight":true})"));
  CHECK(j["dancers"][1] == nlohmann::json::parse(R"({"name":"","color":""})"));
  CHECK(j["stage"]["hashes"] == "high-school");
  CHECK(writeChoreography(parseChoreography(writeChoreography(c)).value) == writeChoreography(c));
  // No title: an empty one, written as such.
  CHECK(parseChoreography(lineFile(2)).value.title.empty());
  CHECK(nlohmann::json::parse(writeChoreography(parseChoreography(lineFile(2)).value))["title"] == "");
}
