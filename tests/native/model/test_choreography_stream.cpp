// SPDX-License-Identifier: MIT
// test_choreography_stream.cpp: the streamed reader of large choreographies (parseChoreographyStreamed)
// against the tree reader (parseChoreographyTree), on many inputs: random choreographies with every
// kind of wrong value, missing, repeated and unknown field, their bytes cut, dropped and changed,
// the fuzz targets' seeds and the same changes of them, and crowds of 10,000 dancers with a fault
// put at random places. Both give the same message, or the same choreography bit for bit. (Every
// message test of test_choreography_json.cpp asks both readers too.)
#include "core/model/choreography_json.h"

#include "run_size.h"
#include "same_choreography.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace samba;
using namespace samba::testing;

namespace {

// Both readers on `text`: the same message, and where none the same choreography. Returns the message.
std::string readBoth(const std::string& text) {
  const ParsedChoreography tree = parseChoreographyTree(text);
  const ParsedChoreography streamed = parseChoreographyStreamed(text);
  INFO("input: " << text.substr(0, 300));
  CHECK(streamed.error == tree.error);
  if (tree.error.empty() && streamed.error.empty()) checkSameChoreography(streamed.value, tree.value);
  return tree.error;
}

// Random JSON text in the shape of a choreography file: clean (valid values of every field, which
// may still break a rule of validation.h), or with a fault of some kind in about every other value:
// a wrong type, a point of other than two numbers, a missing, repeated or unknown field, numbers
// written every way JSON allows.
class RandomFile {
 public:
  explicit RandomFile(std::uint32_t seed) : rng_(seed) {}

  std::string file() {
    faulty_ = chance(0.6);
    std::vector<std::string> fields;
    const int dancers = 1 + pick(5);
    auto add = [&](const std::string& key, const std::string& value) { fields.push_back(quote(key) + ":" + value); };
    if (!fault(0.1)) add("start", formation(dancers));
    if (!fault(0.1)) add("end", formation(dancers));
    if (fault(0.1)) add("start", formation(dancers));  // a repeated field: the last one counts
    if (chance(0.2)) add("format", fault(0.3) ? value(1) : quote("samba"));
    if (chance(0.2)) add("version", fault(0.3) ? number() : "1");
    if (chance(0.4)) add("dancers", list(dancers, [&](int, int) { return dancer(); }, "{\"name\":\"x\"}"));
    if (chance(0.4)) add("links", list(dancers - 1, [&](int k, int) { return link(k, dancers); }, "[0,1]"));
    if (chance(0.3)) add("pins", list(pick(2), [&](int k, int) { return pin(k, dancers); }, "{}"));
    if (chance(0.4)) add("formations", list(pick(3), [&](int k, int count) { return keyFormation(k, count, dancers); }, "[]"));
    if (chance(0.3)) add("settings", object({{"motion", "\"lisama\""}, {"frames", "12"}, {"radius", "150.5"}, {"solver", "\"paper\""}, {"spread", "4"}, {"schedule", "\"fixed\""}, {"step", "0.25"}, {"maxPasses", "3e1"}, {"tolerance", "1E-7"}}));
    if (chance(0.2)) add("stage", object({{"width", "12"}, {"depth", "8.5"}, {"unit", "\"ft\""}, {"audience", "\"none\""}, {"scale", "2.5"}, {"corner", "[-10,0.5]"}, {"hashes", fault(0.2) ? "\"nfl\"" : "\"high-school\""}}));
    if (chance(0.2)) add("timing", object({{"tempo", "96"}, {"counts", "16.0"}, {"offset", "-1.5"}, {"audio", "\"song.ogg\""}}));
    if (chance(0.2)) add("limits", object({{"spacing", "0.5"}, {"speed", "4"}}));
    if (chance(0.15)) add(pickOf({"frames", "times", "passes", "error", "history"}), value(3));
    if (chance(0.3)) add("title", fault(0.2) ? value(1) : quote(pickOf({"Spring show", "", "B\\u00e9a's finale"})));
    if (fault(0.05)) add("titel", value(1));
    std::shuffle(fields.begin(), fields.end(), rng_);
    if (fault(0.03)) return value(2);
    return "{" + join(fields) + "}";
  }

  // The text with `cuts` of its bytes dropped, changed or repeated, or cut short.
  std::string damaged(std::string text, int cuts) {
    static const std::string bytes = "[]{},:\"0123456789.-eE tfn\\\xc3\xa9\x80";
    for (int k = 0; k < cuts && !text.empty(); ++k) {
      const size_t at = std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng_);
      switch (pick(3)) {
        case 0: text.erase(at, 1); break;
        case 1: text[at] = bytes[pick(static_cast<int>(bytes.size()) - 1)]; break;
        case 2: text.insert(at, 1, bytes[pick(static_cast<int>(bytes.size()) - 1)]); break;
        default: text.resize(at); break;
      }
    }
    return text;
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  bool fault(double p) { return faulty_ && chance(p); }
  int pick(int most) { return std::uniform_int_distribution<int>(0, most)(rng_); }
  std::string pickOf(std::vector<std::string> options) { return options[pick(static_cast<int>(options.size()) - 1)]; }
  static std::string quote(const std::string& text) { return "\"" + text + "\""; }
  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
    return out;
  }

  // A coordinate, written every way JSON allows; faulty: also out of range or too large for a double.
  std::string number() {
    switch (pick(faulty_ ? 9 : 6)) {
      case 0: return std::to_string(pick(5));
      case 1: return "-" + std::to_string(pick(400));
      case 2: return "0.5";
      case 3: return "1e2";
      case 4: return "-0";
      case 5: return "2.5E-3";
      case 6: return "3.0";
      case 7: return "123456789012345678901234567890";
      case 8: return "1e400";
      default: return std::to_string(pick(1000)) + "." + std::to_string(pick(99));
    }
  }

  // Any JSON value, nested at most `depth` more levels.
  std::string value(int depth) {
    switch (pick(depth > 0 ? 6 : 3)) {
      case 0: return number();
      case 1: return pickOf({"true", "false", "null"});
      case 2: return quote(pickOf({"", "samba", "linear", "m", "ft", "#d33", "x", "\\u00e9", "halving"}));
      case 3: return "[" + value(depth - 1) + (chance(0.5) ? "," + value(depth - 1) : "") + "]";
      case 4: return "[]";
      default: return "{" + quote(pickOf({"a", "t", "at", "name"})) + ":" + value(depth - 1) + "}";
    }
  }

  std::string point() {
    if (!fault(0.15)) return "[" + number() + "," + number() + "]";
    switch (pick(5)) {
      case 0: return "[" + number() + "]";
      case 1: return "[" + number() + "," + number() + "," + number() + "]";
      case 2: return "[" + value(1) + "," + number() + "]";
      case 3: return "[" + number() + "," + value(1) + "]";
      case 4: return "[[" + number() + "]," + value(1) + "]";
      default: return value(1);
    }
  }

  std::string formation(int dancers) {
    if (fault(0.05)) return value(1);
    std::vector<std::string> points;
    const int count = dancers + (fault(0.1) ? pick(2) - 1 : 0);
    for (int i = 0; i < count; ++i) points.push_back(point());
    return "[" + join(points) + "]";
  }

  // `count` elements made by make(k, count), sometimes not a list at all or with one other element.
  template <class Make>
  std::string list(int count, Make make, const std::string& stray) {
    if (fault(0.05)) return value(1);
    std::vector<std::string> items;
    for (int k = 0; k < count; ++k) items.push_back(make(k, count));
    if (fault(0.1)) items.insert(items.begin() + pick(static_cast<int>(items.size())), chance(0.5) ? stray : value(1));
    return "[" + join(items) + "]";
  }

  // An object of some of the fields (key, a valid value), sometimes with another value, one of them
  // twice or an unknown one.
  std::string object(const std::vector<std::pair<std::string, std::string>>& fields) {
    if (fault(0.05)) return value(1);
    std::vector<std::string> members;
    for (const auto& [key, valid] : fields) {
      if (!chance(0.4)) continue;
      std::string v = valid;
      if (fault(0.3)) v = chance(0.5) ? number() : value(1);
      if (key == "motion" && fault(0.3)) v = quote(pickOf({"samba", "linear", "fast"}));
      if (key == "unit" && fault(0.3)) v = quote(pickOf({"m", "yd"}));
      members.push_back(quote(key) + ":" + v);
    }
    if (fault(0.1) && !members.empty()) members.push_back(members[pick(static_cast<int>(members.size()) - 1)]);
    if (fault(0.05)) members.push_back(quote(pickOf({"zz", "aa", "Radius"})) + ":" + value(1));
    std::shuffle(members.begin(), members.end(), rng_);
    return "{" + join(members) + "}";
  }

  std::string dancer() {
    if (fault(0.05)) return value(1);
    std::vector<std::string> members;
    if (chance(0.7)) members.push_back("\"name\":" + (fault(0.1) ? value(1) : quote(pickOf({"Ana", "", "B\\u00e9a"}))));
    if (chance(0.5)) members.push_back("\"color\":" + (fault(0.1) ? quote("red") : quote(pickOf({"#d33", "", "#112233"}))));
    if (chance(0.3)) members.push_back("\"straight\":" + (fault(0.1) ? number() : pickOf({"true", "false"})));
    if (fault(0.05)) members.push_back(quote(pickOf({"colour", "a", "zz"})) + ":" + value(1));
    if (fault(0.05) && !members.empty()) members.push_back(members.front());
    std::shuffle(members.begin(), members.end(), rng_);
    return "{" + join(members) + "}";
  }

  std::string link(int k, int dancers) {
    if (fault(0.05)) return value(1);
    const std::string a = fault(0.1) ? number() : std::to_string(k);
    const std::string b = fault(0.1) ? number() : std::to_string(std::min(k + 1, dancers - 1));
    return fault(0.1) ? "[" + a + "]" : "[" + a + "," + b + "]";
  }

  std::string pin(int k, int dancers) {
    if (fault(0.05)) return value(1);
    std::vector<std::string> members;
    if (!fault(0.1)) members.push_back("\"dancer\":" + (fault(0.1) ? value(1) : std::to_string(std::min(k, dancers - 1))));
    if (!fault(0.1)) members.push_back("\"t\":" + (fault(0.1) ? value(1) : "0." + std::to_string(3 + 4 * k)));
    if (!fault(0.1)) members.push_back("\"at\":" + point());
    if (fault(0.05)) members.push_back(quote(pickOf({"place", "a"})) + ":" + value(1));
    std::shuffle(members.begin(), members.end(), rng_);
    return "{" + join(members) + "}";
  }

  std::string keyFormation(int k, int count, int dancers) {
    if (fault(0.05)) return value(1);
    std::vector<std::string> members;
    const std::string t = std::to_string((k + 1.0) / (count + 1.0));
    if (!fault(0.1)) members.push_back("\"t\":" + (fault(0.1) ? value(1) : t));
    if (!fault(0.1)) members.push_back("\"at\":" + formation(dancers));
    if (fault(0.1)) members.push_back("\"at\":" + formation(dancers));  // the last one counts
    if (fault(0.05)) members.push_back(quote(pickOf({"time", "a", "zz"})) + ":" + value(1));
    std::shuffle(members.begin(), members.end(), rng_);
    return "{" + join(members) + "}";
  }

  std::mt19937 rng_;
  bool faulty_ = true;
};

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("the streamed reader gives the tree reader's choreography or message on random files") {
  RandomFile random(20261224);
  int valid = 0, refused = 0;
  const int files = sized(6000, 1200);
  for (int k = 0; k < files; ++k) {
    const std::string text = random.file();
    (readBoth(text).empty() ? valid : refused) += 1;
    readBoth(random.damaged(text, 1));
    readBoth(random.damaged(text, 3));
  }
  // Both kinds are met often enough for the comparison to mean something.
  CHECK(valid > files / 4);
  CHECK(refused > files * 5 / 12);
}

TEST_CASE("the streamed reader gives the tree reader's choreography or message on the fuzz seeds") {
  RandomFile random(7);
  int seeds = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(SAMBA_FUZZ_SEEDS)) {
    if (!entry.is_regular_file()) continue;
    ++seeds;
    const std::string text = readFile(entry.path());
    readBoth(text);
    for (int k = 0; k < 40; ++k) readBoth(random.damaged(text, 1 + k % 4));
  }
  CHECK(seeds >= 30);
}

TEST_CASE("the streamed reader gives the tree reader's choreography or message on a crowd of 10,000") {
  const std::string crowd = writeChoreography(samba::crowd(10000, false, 1));
  REQUIRE(crowd.size() > kStreamedInputBytes);
  CHECK(readBoth(crowd) == "");
  CHECK(parseChoreography(crowd).error == "");
  RandomFile random(11);
  // Faults anywhere in the text: most in the places, which most of it is.
  for (int k = 0; k < 12; ++k) readBoth(random.damaged(crowd, 1));
  auto replaced = [&](const std::string& what, const std::string& with, size_t from) {
    std::string text = crowd;
    const size_t at = text.find(what, from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, what.size(), with);
  };
  // A point of three values, in start, in end; a name that is a number; a link of three dancers.
  CHECK(readBoth(replaced("],[", "],[\"x\",", crowd.find("\"end\"") - 200)).find("start[") == 0);
  CHECK(readBoth(replaced("],[", "],[[1],", crowd.find("\"end\"") + 2000)).find("end[") == 0);
  CHECK(readBoth(replaced("\"name\":\"\"", "\"name\":7", crowd.find("\"dancers\"") + 100000)).find("dancers[") == 0);
  CHECK(readBoth(replaced("],[", "],[1,2,3],[", crowd.find("\"links\"") + 100)).find("links[") == 0);
  // One point more in start: refused while parsing; one fewer: by the validation after.
  CHECK(readBoth(replaced("\"start\":[[", "\"start\":[[0,0],[", 0)) == "start: at most 10000 dancers");
  const size_t second = crowd.find("],[", crowd.find("\"start\"")) + 2;
  CHECK(readBoth(crowd.substr(0, crowd.find("\"start\"") + 9) + crowd.substr(second)) ==
        "end has 10000 points, start has 9999");
  CHECK(readBoth(replaced("\"pins\":[]", "\"pins\":[{\"dancer\":9999,\"t\":0.5,\"at\":[1,2]}]", 0)) == "");
  // A key formation of the end's places, then the same with one of them not a point.
  const size_t endAt = crowd.find("\"end\":") + 6;
  const std::string endPlaces = crowd.substr(endAt, crowd.find(",\"dancers\"") - endAt);
  CHECK(readBoth(replaced("\"formations\":[]", "\"formations\":[{\"at\":" + endPlaces + ",\"t\":0.5}]", 0)) == "");
  std::string badPlaces = endPlaces;
  badPlaces.replace(badPlaces.find("],[", badPlaces.size() / 2), 3, "],[null,");
  CHECK(readBoth(replaced("\"formations\":[]", "\"formations\":[{\"t\":0.5,\"at\":" + badPlaces + "}]", 0))
            .find("formations[0].at[") == 0);
}
