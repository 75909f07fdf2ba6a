// SPDX-License-Identifier: MIT
// test_cli.cpp: runs the built samba-choreo (path SAMBA_CHOREO_PATH, set by CMake) as a user would:
// exit codes, the one-line messages on standard error, files, standard input, and degenerate but
// valid choreographies solved to finite frames that start and end exactly where they must.
#include "core/model/choreography_json.h"
#include "core/solver/samba.h"
#include "samples/samples.h"

#include "../native/utf8_oracle.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Run {
  int exitCode = -1;
  std::string out;
  std::string err;
};

const fs::path& scratchDirectory() {
  static const fs::path directory = [] {
    fs::path path = fs::temp_directory_path() / ("samba_cli_tests_" + std::to_string(getpid()));
    fs::create_directories(path);
    return path;
  }();
  return directory;
}

std::string quotedForShell(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string readWhole(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

fs::path writeFile(const std::string& name, const std::string& text) {
  fs::path path = scratchDirectory() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Runs samba-choreo with `arguments` (already quoted for the shell) and standard input from `input`.
Run runTool(const std::string& arguments, const std::string& input = "/dev/null") {
  const fs::path out = scratchDirectory() / "stdout";
  const fs::path err = scratchDirectory() / "stderr";
  std::string command = quotedForShell(SAMBA_CHOREO_PATH) + " " + arguments + " < " +
                        quotedForShell(input) + " > " + quotedForShell(out.string()) + " 2> " +
                        quotedForShell(err.string());
  int status = std::system(command.c_str());
  Run run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = readWhole(out);
  run.err = readWhole(err);
  return run;
}

Run steadyText(const std::string& text) {
  return runTool("steady " + quotedForShell(writeFile("input.json", text).string()));
}

// Bad input: exit 2, nothing on standard output, and exactly one line on standard error that starts
// "samba-choreo: " and contains `expected`.
void checkRefused(const Run& run, const std::string& expected) {
  CHECK(run.exitCode == 2);
  CHECK(run.out == "");
  CHECK(run.err.rfind("samba-choreo: ", 0) == 0);
  REQUIRE(!run.err.empty());
  CHECK(run.err.back() == '\n');
  CHECK(run.err.find('\n') == run.err.size() - 1);
  CHECK_MESSAGE(run.err.find(expected) != std::string::npos, run.err);
}

std::string points(const std::vector<std::pair<double, double>>& list) {
  json array = json::array();
  for (const auto& [x, y] : list) array.push_back({x, y});
  return array.dump();
}

// Solves `text` through the tool and checks the result: exit 0, finite numbers only, f + 2 frames of
// n points with the first equal to start and the last equal to end bit for bit.
json solvedFinite(const std::string& text) {
  Run run = steadyText(text);
  REQUIRE_MESSAGE(run.exitCode == 0, run.err);
  CHECK(run.err == "");
  CHECK(run.out.find("null") == std::string::npos);
  json input = json::parse(text);
  json result = json::parse(run.out);
  const size_t n = input["start"].size();
  const size_t f = result["settings"]["frames"].get<size_t>();
  REQUIRE(result["frames"].size() == f + 2);
  for (const json& frame : result["frames"]) {
    REQUIRE(frame.size() == n);
    for (const json& p : frame) {
      REQUIRE(p.size() == 2);
      CHECK(p[0].is_number());
      CHECK(p[1].is_number());
      CHECK(std::isfinite(p[0].get<double>()));
      CHECK(std::isfinite(p[1].get<double>()));
    }
  }
  CHECK(result["frames"][0] == input["start"]);
  CHECK(result["frames"][f + 1] == input["end"]);
  CHECK(result["error"].is_number());
  CHECK(std::isfinite(result["error"].get<double>()));
  CHECK(result["passes"].get<int>() == static_cast<int>(result["history"].size()));
  for (const json& e : result["history"]) CHECK(std::isfinite(e.get<double>()));
  return result;
}

}  // namespace

TEST_CASE("help") {
  for (const char* arguments : {"--help", "-h", ""}) {
    Run run = runTool(arguments);
    CHECK(run.exitCode == 0);
    CHECK(run.err == "");
    for (const char* word : {"steady [FILE]", "steadiness [FILE]", "bench", "\"start\"", "\"settings\"",
                             "\"pins\"", "\"formations\"", "history", "assign [--keep LIST] [FILE]"})
      CHECK_MESSAGE(run.out.find(word) != std::string::npos, word);
    // The crowd cases' seed as the samples make them.
    CHECK(run.out.find("seed is " + std::to_string(samba::kBenchSeed) + " + N") != std::string::npos);
    CHECK(run.out.find("{benchSeed}") == std::string::npos);
  }
}

TEST_CASE("bad usage exits 2 with one line") {
  checkRefused(runTool("dance"), "unknown command \"dance\"");
  checkRefused(runTool("steady a.json b.json"), "steady takes at most one FILE");
  checkRefused(runTool("steadiness a.json b.json"), "steadiness takes at most one FILE");
  checkRefused(runTool("bench 10"), "bench takes no arguments");
  checkRefused(runTool("bench drags 0"), "bench drags takes a count of seeds of 1..100000");
  checkRefused(runTool("bench drags many"), "bench drags takes a count of seeds of 1..100000");
  checkRefused(runTool("bench drags 5x"), "bench drags takes a count of seeds of 1..100000");
  checkRefused(runTool("bench lines -1"), "bench lines takes a count of seeds of 0..100000");
  checkRefused(runTool("bench lines 3 4"), "bench takes no arguments but");
  checkRefused(runTool("bench random 0"), "bench random takes a count of 1..10000000");
  checkRefused(runTool("bench random 1e3"), "bench random takes a count of 1..10000000");
  checkRefused(runTool("bench apart 0"), "bench apart takes a count of 1..10000000");
  checkRefused(runTool("bench apart 2 3"), "bench takes no arguments but");
  checkRefused(runTool("bench crowds two"), "bench crowds takes a count of threads of 0..1024 (0: every core)");
  checkRefused(runTool("bench crowds -1"), "bench crowds takes a count of threads of 0..1024 (0: every core)");
  checkRefused(runTool("bench passes 8"), "bench takes no arguments but apart [COUNT], assign, checks, formations, digest, drags [SEEDS], lines [SEEDS], threads, random [COUNT], crowds [THREADS], passes or crowd");
  const std::string crowdUsage = "bench crowd takes turn or random, a count of dancers of 1..10000, a seed of "
                                 "0..18446744073709551615 and optionally a count of threads of 0..1024 or --write";
  checkRefused(runTool("bench crowd"), "bench takes no arguments");
  checkRefused(runTool("bench crowd walk 250 1"), crowdUsage);
  checkRefused(runTool("bench crowd turn 0 1"), crowdUsage);
  checkRefused(runTool("bench crowd turn 10001 1"), crowdUsage);
  checkRefused(runTool("bench crowd random 250 -1"), crowdUsage);
  checkRefused(runTool("bench crowd random 250 18446744073709551616"), crowdUsage);
  checkRefused(runTool("bench crowd random 250 7 two"), crowdUsage);
  checkRefused(runTool("bench crowd random 250 7 --writ"), crowdUsage);
  checkRefused(runTool("bench crowd random 250 7 --write 2"), "bench takes no arguments");
}

TEST_CASE("bench crowd solves the crowd it names, at its size and seed") {
  for (const bool turned : {true, false}) {
    const samba::Result expected = samba::steady(samba::crowd(250, turned, 7), 1);
    const Run run = runTool(std::string("bench crowd ") + (turned ? "turn" : "random") + " 250 7 1");
    REQUIRE(run.exitCode == 0);
    const json line = json::parse(run.out);
    CHECK(line["case"] == (turned ? "crowd-turn" : "crowd-random"));
    CHECK(line["dancers"] == 250);
    CHECK(line["seed"] == 7);
    CHECK(line["passes"] == expected.passes);
    CHECK(line["ms"].get<double>() > 0);
  }
}

TEST_CASE("bench crowd --write writes the crowd as a file that steady solves as the bench does") {
  const samba::Choreography crowd = samba::crowd(300, false, 11);
  const Run written = runTool("bench crowd random 300 11 --write");
  REQUIRE(written.exitCode == 0);
  CHECK(written.err == "");
  const samba::ParsedChoreography parsed = samba::parseChoreography(written.out);
  REQUIRE(parsed.error.empty());
  CHECK(parsed.value.start == crowd.start);
  CHECK(parsed.value.end == crowd.end);
  CHECK(parsed.value.settings.frames == crowd.settings.frames);
  CHECK(parsed.value.settings.radius == crowd.settings.radius);
  const fs::path file = writeFile("crowd-random-300.json", written.out);
  const Run solved = runTool("steady " + quotedForShell(file.string()));
  REQUIRE(solved.exitCode == 0);
  const Run timed = runTool("bench crowd random 300 11 1");
  REQUIRE(timed.exitCode == 0);
  CHECK(json::parse(solved.out)["passes"] == json::parse(timed.out)["passes"]);
}

TEST_CASE("unreadable files") {
  const std::string missing = (scratchDirectory() / "missing.json").string();
  checkRefused(runTool("steady " + quotedForShell(missing)),
               "samba-choreo: cannot read " + missing + ": No such file or directory");
  checkRefused(runTool("steady " + quotedForShell(scratchDirectory().string())),
               "samba-choreo: cannot read " + scratchDirectory().string() + ": Is a directory");
  checkRefused(runTool("steadiness " + quotedForShell(missing)), "cannot read " + missing);
}

TEST_CASE("a file, standard input and - give the same result") {
  const std::string text = "{\"start\": [[0, 0], [100, 0], [200, 0]], "
                           "\"end\": [[0, 100], [100, 150], [200, 100]], \"settings\": {\"frames\": 8}}";
  const fs::path file = writeFile("three.json", text);
  Run fromFile = runTool("steady " + quotedForShell(file.string()));
  REQUIRE_MESSAGE(fromFile.exitCode == 0, fromFile.err);
  CHECK(fromFile.out.back() == '\n');
  Run fromStandardInput = runTool("steady", file.string());
  Run fromDash = runTool("steady -", file.string());
  CHECK(fromStandardInput.exitCode == 0);
  CHECK(fromDash.exitCode == 0);
  CHECK(fromStandardInput.out == fromFile.out);
  CHECK(fromDash.out == fromFile.out);
}

TEST_CASE("bad choreographies exit 2 naming the file and the field") {
  const fs::path file = writeFile("nan.json", "{\"start\": [[0, NaN]], \"end\": [[0, 0]]}");
  checkRefused(runTool("steady " + quotedForShell(file.string())),
               "samba-choreo: " + file.string() + ": malformed JSON at byte ");
  checkRefused(runTool("steady", file.string()), "samba-choreo: standard input: malformed JSON at byte ");

  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]"), "malformed JSON at byte ");
  checkRefused(steadyText("{\"start\": [[0, Infinity]], \"end\": [[0, 0]]}"), "malformed JSON");
  checkRefused(steadyText("{\"start\": [[0, 1e400]], \"end\": [[0, 0]]}"),
               "start[0][1]: not a finite number");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[-1e400, 0]]}"),
               "end[0][0]: not a finite number");
  checkRefused(steadyText("{\"start\": [[1e308, 0]], \"end\": [[0, 0]]}"),
               "start[0][0]: out of range (|x| <= 1e7)");
  checkRefused(steadyText("{\"start\": [[0, 0], [1, 1]], \"end\": [[0, 0]]}"),
               "end has 1 points, start has 2");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], \"settings\": {\"radius\": 0}}"),
               "settings.radius: must be in [1e-6, 1e8]");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], \"settings\": {\"radius\": -2}}"),
               "settings.radius: must be in [1e-6, 1e8]");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], \"settings\": {\"frames\": 2001}}"),
               "settings.frames: must be 1..2000");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], \"settings\": {\"frames\": \"9\"}}"),
               "settings.frames: must be an integer");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], \"settings\": {\"motion\": \"sam\"}}"),
               "settings.motion: sam needs exactly 3 dancers");
  checkRefused(steadyText("{\"start\": [[0, 0], [1, 1]], \"end\": [[0, 0], [2, 2]], "
                          "\"links\": [[0, 7]]}"),
               "links[0][1]: no dancer 7");
  checkRefused(steadyText("{\"format\": \"samba\", \"version\": 3, \"start\": [[0, 0]], \"end\": [[0, 0]]}"),
               "version: unsupported version 3");
  checkRefused(steadyText("{\"start\": [[0, 0], [1, 1], 2], \"end\": []}"), "start[2]: must be [x, y]");
  checkRefused(steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], "
                          "\"dancers\": [{\"name\": \"a\\nb\", \"colour\": \"#fff\"}]}"),
               "dancers[0]: unknown field \"colour\"");

  std::vector<std::pair<double, double>> many(10001, {1.0, 2.0});
  checkRefused(steadyText("{\"start\": " + points(many) + ", \"end\": " + points(many) + "}"),
               "start: at most 10000 dancers");
}

TEST_CASE("a message is one line of valid UTF-8 whatever the bytes of the input or its file name") {
  // Invalid UTF-8 inside a string, where the parser quotes the bytes it last read.
  Run invalid = steadyText("{\"start\": [[0, 0]], \"end\": [[0, 0]], \"dancers\": [{\"name\": \"\xff\xfe\"}]}");
  checkRefused(invalid, "malformed JSON at byte ");
  CHECK(isWellFormedUtf8(invalid.err));
  CHECK_MESSAGE(invalid.err.find("\\xFF") != std::string::npos, invalid.err);

  // A file name with a line break, an escape sequence and a byte that is not UTF-8.
  const fs::path named = writeFile("bad\n\x1b[2J\xfe.json", "{\"start\": [[0, 0]]}");
  Run badName = runTool("steady " + quotedForShell(named.string()));
  checkRefused(badName, "\\u000a\\u001b[2J\\xFE.json: end: missing");
  CHECK(isWellFormedUtf8(badName.err));

  // Byte mutations of a valid file: every refusal is one valid line.
  const std::string valid = "{\"start\": [[0, 0], [10, 0]], \"end\": [[5, 5], [15, 5]], "
                            "\"dancers\": [{\"name\": \"Zo\xc3\xab\"}, {}], \"settings\": {\"frames\": 4}}";
  unsigned state = 7;
  for (int trial = 0; trial < 40; ++trial) {
    std::string text = valid;
    for (int k = 0; k < 2; ++k) {
      state = state * 1103515245u + 12345u;
      text[(state >> 8) % text.size()] = static_cast<char>(0x80 + (state >> 20) % 128);
    }
    Run run = steadyText(text);
    if (run.exitCode == 0) continue;
    checkRefused(run, "samba-choreo: ");
    CHECK_MESSAGE(isWellFormedUtf8(run.err), run.err);
  }
}

TEST_CASE("cost tells what solving takes, before solving") {
  const std::string text =
      "{\"start\": [[0, 0], [100, 0], [200, 0]], \"end\": [[0, 100], [100, 100], [200, 100]], "
      "\"pins\": [{\"dancer\": 1, \"t\": 0.52, \"at\": [160, 20]}, {\"dancer\": 2, \"t\": 0.49, \"at\": [150, 20]}], "
      "\"settings\": {\"frames\": 9, \"maxPasses\": 20}}";
  const fs::path file = writeFile("cost.json", text);
  Run cost = runTool("cost " + quotedForShell(file.string()));
  REQUIRE_MESSAGE(cost.exitCode == 0, cost.err);
  json estimate = json::parse(cost.out);
  Run solved = runTool("steady " + quotedForShell(file.string()));
  REQUIRE_MESSAGE(solved.exitCode == 0, solved.err);
  // Both pins are nearest frame 5: one moves it, the other adds a frame.
  CHECK(estimate["frames"] == json::parse(solved.out)["frames"].size());
  CHECK(estimate["frames"] == 12);
  CHECK(estimate["passCap"] == 19);
  for (const char* field : {"bytes", "pairsBeforePasses", "pairsPerPass"})
    CHECK(estimate[field].get<double>() > 0);
  checkRefused(runTool("cost", writeFile("bad.json", "{\"start\": [[0, 0]]}").string()),
               "samba-choreo: standard input: end: missing");
  checkRefused(runTool("cost a.json b.json"), "cost takes at most one FILE");
}

TEST_CASE("input over 64 MiB is refused without reading an unbounded stream") {
  std::string big = "{\"start\": [[0, 0]], \"end\": [[0, 0]]}";
  big.append(samba::kMaxInputBytes + 1 - big.size(), ' ');
  const fs::path file = writeFile("big.json", big);
  checkRefused(runTool("steady " + quotedForShell(file.string())), "input is over 64 MiB");
  fs::remove(file);
  checkRefused(runTool("steady", "/dev/zero"), "samba-choreo: standard input: input is over 64 MiB");
  checkRefused(runTool("steady /dev/zero"), "samba-choreo: /dev/zero: input is over 64 MiB");
  checkRefused(runTool("steadiness", "/dev/zero"), "input is over 64 MiB");
}

TEST_CASE("steadiness measures frames, and agrees with the error steady reports") {
  Run measured =
      runTool("steadiness", writeFile("frames.json",
                                      "{\"frames\": [[[0, 0], [10, 0]], [[5, 5], [15, 5]], "
                                      "[[10, 0], [20, 0]]], \"settings\": {\"radius\": 50}}")
                                .string());
  REQUIRE_MESSAGE(measured.exitCode == 0, measured.err);
  json error = json::parse(measured.out);
  REQUIRE(error.size() == 1);
  REQUIRE(error["error"].is_number());
  CHECK(error["error"].get<double>() >= 0);

  Run solved = steadyText("{\"start\": [[0, 0], [100, 0], [200, 0], [300, 0]], "
                          "\"end\": [[150, 100], [250, 150], [150, 200], [50, 150]], "
                          "\"settings\": {\"frames\": 10}}");
  REQUIRE_MESSAGE(solved.exitCode == 0, solved.err);
  Run remeasured = runTool("steadiness", writeFile("result.json", solved.out).string());
  REQUIRE_MESSAGE(remeasured.exitCode == 0, remeasured.err);
  CHECK(json::parse(remeasured.out)["error"] == json::parse(solved.out)["error"]);
}

TEST_CASE("steadiness of a result with pins and a key formation is the solver's own error") {
  // Pins and key formations move frames off their even times; the result carries them.
  json dance = json::parse(R"({"start": [[10, 20], [80, 40], [150, 30], [60, 120], [140, 150], [220, 90],
      [30, 200], [110, 230], [200, 210], [260, 160], [300, 60], [320, 240]],
    "end": [[300, 250], [240, 310], [180, 280], [320, 180], [90, 300], [150, 200],
      [260, 100], [40, 260], [120, 110], [200, 40], [60, 60], [280, 20]],
    "pins": [{"dancer": 3, "t": 0.37, "at": [200, 160]}],
    "settings": {"frames": 20}})");
  json formation = json::array();
  for (size_t i = 0; i < dance["start"].size(); ++i)
    formation.push_back({(dance["start"][i][0].get<double>() + dance["end"][i][0].get<double>()) / 2 + 25,
                         (dance["start"][i][1].get<double>() + dance["end"][i][1].get<double>()) / 2});
  dance["formations"] = json::array({{{"t", 0.61}, {"at", formation}}});
  Run solved = steadyText(dance.dump());
  REQUIRE_MESSAGE(solved.exitCode == 0, solved.err);
  const json result = json::parse(solved.out);
  bool moved = false;
  const size_t last = result["times"].size() - 1;
  for (size_t k = 0; k <= last; ++k) moved = moved || result["times"][k].get<double>() != static_cast<double>(k) / last;
  REQUIRE(moved);
  Run measured = runTool("steadiness " + quotedForShell(writeFile("result.json", solved.out).string()));
  REQUIRE_MESSAGE(measured.exitCode == 0, measured.err);
  CHECK(json::parse(measured.out)["error"] == result["error"]);
  // The same frames measured as if evenly spaced give another number.
  json even = result;
  even.erase("times");
  Run evenly = runTool("steadiness " + quotedForShell(writeFile("even.json", even.dump()).string()));
  REQUIRE_MESSAGE(evenly.exitCode == 0, evenly.err);
  CHECK(json::parse(evenly.out)["error"] != result["error"]);
}

TEST_CASE("the same input gives the same bytes in another process, and the bench cases their stored digest") {
  std::string dancers = "{\"start\": " + points({{0, 0}, {90, 10}, {200, 40}, {40, 150}, {170, 190}, {300, 120}}) +
                        ", \"end\": " + points({{250, 300}, {120, 260}, {330, 200}, {60, 40}, {210, 80}, {20, 300}}) + "}";
  const Run first = steadyText(dancers), second = steadyText(dancers);
  REQUIRE(first.exitCode == 0);
  CHECK(first.out == second.out);
  const Run digest = runTool("bench digest");
  REQUIRE_MESSAGE(digest.exitCode == 0, digest.err);
  // A change of these bits is a decision: run `samba-choreo bench digest > tests/data/solver-digest.json`.
  CHECK(json::parse(digest.out) == json::parse(readWhole(fs::path(SAMBA_TEST_DATA) / "solver-digest.json")));
}

TEST_CASE("steadiness measures a result with pins as steady did: its frame times, its extra frames") {
  // 2000 frames and two pins nearest the same frame: the result has 2003 frames, not evenly spaced.
  Run solved = steadyText(
      "{\"start\": [[0, 0], [100, 0], [200, 0]], \"end\": [[0, 100], [100, 150], [200, 100]], "
      "\"pins\": [{\"dancer\": 0, \"t\": 0.5, \"at\": [10, 40]}, {\"dancer\": 2, \"t\": 0.5001, \"at\": [190, 70]}], "
      "\"settings\": {\"frames\": 2000, \"maxPasses\": 3}}");
  REQUIRE_MESSAGE(solved.exitCode == 0, solved.err);
  const json result = json::parse(solved.out);
  REQUIRE(result["frames"].size() == 2003);
  Run measured = runTool("steadiness", writeFile("pinned-result.json", solved.out).string());
  REQUIRE_MESSAGE(measured.exitCode == 0, measured.err);
  CHECK(json::parse(measured.out)["error"] == result["error"]);

  // Times that do not fit their frames.
  auto steadiness = [](const std::string& text) {
    return runTool("steadiness " + quotedForShell(writeFile("frames.json", text).string()));
  };
  const std::string frames = "\"frames\": [[[0, 0]], [[1, 1]], [[2, 0]]]";
  checkRefused(steadiness("{" + frames + ", \"times\": [0, 1]}"), "times has 2 entries, frames has 3");
  checkRefused(steadiness("{" + frames + ", \"times\": [0, 0.7, 0.6]}"), "times[2]: must be 1");
  checkRefused(steadiness("{" + frames + ", \"times\": [0, 1, 1]}"), "times[2]: must be after times[1]");
  checkRefused(steadiness("{" + frames + ", \"times\": [0.1, 0.5, 1]}"), "times[0]: must be 0");
  checkRefused(steadiness("{" + frames + ", \"times\": [0, \"half\", 1]}"), "times[1]: must be a number");
  CHECK(steadiness("{" + frames + ", \"times\": [0, 0.25, 1]}").exitCode == 0);
}

TEST_CASE("steadiness refuses bad frames") {
  auto steadiness = [](const std::string& text) {
    return runTool("steadiness " + quotedForShell(writeFile("frames.json", text).string()));
  };
  checkRefused(steadiness("{\"frames\": [[[0, 0]]]}"), "frames: needs at least 2 frames");
  checkRefused(steadiness("{\"frames\": [[[0, 0]], [[0, 0], [1, 1]]]}"),
               "frames[1] has 2 points, frames[0] has 1");
  checkRefused(steadiness("{\"frames\": [[[0, 0]], [[0, 1e400]]]}"), "frames[1][0][1]: not a finite number");
  checkRefused(steadiness("{\"frames\": [[[0, 0]], [[0, 0]]], \"settings\": {\"radius\": 0}}"),
               "settings.radius: must be in [1e-6, 1e8]");
  checkRefused(steadiness("{\"frames\": [[[0, 0]], [[0, NaN]]]}"), "malformed JSON at byte ");
  std::string tooMany = "{\"frames\": [[[0, 0]]";
  for (int k = 1; k < 12103; ++k) tooMany += ", [[0, 0]]";
  checkRefused(steadiness(tooMany + "]}"), "frames: at most 12102 frames");
}

TEST_CASE("degenerate but valid choreographies are solved to finite frames") {
  const std::string settings = ", \"settings\": {\"frames\": 12}";
  SUBCASE("one dancer") {
    solvedFinite("{\"start\": [[10, 20]], \"end\": [[300, 40]]" + settings + "}");
  }
  SUBCASE("coincident dancers") {
    solvedFinite("{\"start\": [[50, 50], [50, 50], [50, 50]], "
                 "\"end\": [[50, 50], [50, 50], [50, 50]]" + settings + "}");
    solvedFinite("{\"start\": [[50, 50], [50, 50], [50, 50], [10, 10]], "
                 "\"end\": [[0, 0], [100, 0], [0, 100], [10, 10]]" + settings + "}");
  }
  SUBCASE("dancers that do not move stay put") {
    const std::string formation = "[[0, 0], [100, 0], [50, 80], [20, 200]]";
    json result = solvedFinite("{\"start\": " + formation + ", \"end\": " + formation + settings + "}");
    for (const json& frame : result["frames"])
      for (size_t i = 0; i < frame.size(); ++i)
        for (int d = 0; d < 2; ++d)
          CHECK(std::fabs(frame[i][d].get<double>() - result["start"][i][d].get<double>()) < 1e-6);
  }
  SUBCASE("all dancers end on one spot") {
    solvedFinite("{\"start\": [[0, 0], [100, 0], [200, 50], [0, 300]], "
                 "\"end\": [[150, 150], [150, 150], [150, 150], [150, 150]]" + settings + "}");
  }
  SUBCASE("a line of dancers") {
    std::vector<std::pair<double, double>> line, circle, shifted;
    for (int i = 0; i < 12; ++i) {
      line.push_back({40.0 + 30 * i, 200.0});
      shifted.push_back({40.0 + 30 * i, 260.0});
      circle.push_back({200 + 150 * std::cos(i * 0.5235987755982988),
                        200 + 150 * std::sin(i * 0.5235987755982988)});
    }
    solvedFinite("{\"start\": " + points(line) + ", \"end\": " + points(circle) + settings + "}");
    solvedFinite("{\"start\": " + points(line) + ", \"end\": " + points(shifted) + settings + "}");
    solvedFinite("{\"start\": " + points(circle) + ", \"end\": " + points(line) + settings + "}");
  }
  SUBCASE("every motion on a small case") {
    const std::string two = "\"start\": [[0, 0], [100, 0]], \"end\": [[100, 100], [0, 100]]";
    const std::string three = "\"start\": [[0, 0], [100, 0], [0, 100]], "
                              "\"end\": [[100, 100], [0, 100], [50, 0]]";
    for (const char* motion : {"linear", "dynamic", "spiral", "lisama", "samba"})
      solvedFinite("{" + two + ", \"settings\": {\"frames\": 9, \"motion\": \"" + motion + "\"}}");
    for (const char* motion : {"linear", "sam", "lisama", "samba"})
      solvedFinite("{" + three + ", \"settings\": {\"frames\": 9, \"motion\": \"" + motion + "\"}}");
  }
}

TEST_CASE("steady honours pins, at their own time, and key formations") {
  // With 9 intermediate frames, t = 0.5 is frame 5; t = 0.52 moves that frame to 0.52.
  json result = solvedFinite(
      "{\"start\": [[0, 0], [100, 0], [200, 0]], \"end\": [[0, 100], [100, 100], [200, 100]], "
      "\"pins\": [{\"dancer\": 1, \"t\": 0.52, \"at\": [160, 20]}], "
      "\"formations\": [{\"t\": 0.25, \"at\": [[10, 40], [110, 30], [210, 40]]}], "
      "\"settings\": {\"frames\": 9}}");
  const auto& times = result["times"];
  REQUIRE(times.size() == result["frames"].size());
  CHECK(times[5].get<double>() == 0.52);
  CHECK(result["frames"][5][1] == json::array({160, 20}));
  const auto k = std::find(times.begin(), times.end(), json(0.25)) - times.begin();
  REQUIRE(k < static_cast<long>(times.size()));
  CHECK(result["frames"][k] == json::parse("[[10, 40], [110, 30], [210, 40]]"));
}

TEST_CASE("assign gives the end places to the nearest dancers, keeps --keep dancers, and reads back") {
  // Three dancers on a line whose end places are listed in the reverse order: each has a place
  // straight ahead of it, so the least total travel sends every dancer straight up.
  const std::string text = "{\"start\": [[0, 0], [100, 0], [200, 0]], "
                           "\"end\": [[200, 100], [100, 100], [0, 100]], "
                           "\"dancers\": [{\"name\": \"Ana\", \"color\": \"#d33\"}, {\"name\": \"Bo\", \"color\": \"\"}, "
                           "{\"name\": \"Cy\", \"color\": \"\"}]}";
  const fs::path file = writeFile("reversed.json", text);
  Run run = runTool("assign " + quotedForShell(file.string()));
  REQUIRE_MESSAGE(run.exitCode == 0, run.err);
  CHECK(run.err == "");
  json assigned = json::parse(run.out);
  CHECK(assigned["start"] == json::parse(text)["start"]);
  CHECK(assigned["end"] == json::parse("[[0, 100], [100, 100], [200, 100]]"));
  CHECK(assigned["dancers"][0]["name"] == "Ana");
  // The output is a choreography the tool reads: assigned again (from standard input) it stays.
  const fs::path again = writeFile("assigned.json", run.out);
  Run second = runTool("assign -", again.string());
  REQUIRE(second.exitCode == 0);
  CHECK(json::parse(second.out) == assigned);
  CHECK(steadyText(run.out).exitCode == 0);

  // Ana kept in her place (the far right end): the other two share the two places that are left.
  Run kept = runTool("assign --keep 0 " + quotedForShell(file.string()));
  REQUIRE_MESSAGE(kept.exitCode == 0, kept.err);
  CHECK(json::parse(kept.out)["end"] == json::parse("[[200, 100], [0, 100], [100, 100]]"));
  Run keptAfter = runTool("assign " + quotedForShell(file.string()) + " --keep 0,0");
  CHECK(keptAfter.out == kept.out);
  Run all = runTool("assign --keep 2,1,0 " + quotedForShell(file.string()));
  CHECK(json::parse(all.out)["end"] == json::parse(text)["end"]);
}

TEST_CASE("assign refuses bad input with one line naming the field") {
  const fs::path file = writeFile("three-assign.json", "{\"start\": [[0, 0], [1, 0], [2, 0]], \"end\": [[0, 1], [1, 1], [2, 1]]}");
  const std::string name = quotedForShell(file.string());
  checkRefused(runTool("assign --keep 3 " + name), file.string() + ": keep[0]: no dancer 3 (dancers are 0..2)");
  checkRefused(runTool("assign --keep 0,7 " + name), "keep[1]: no dancer 7");
  checkRefused(runTool("assign --keep 0,x " + name), "--keep: \"x\" is not a dancer index");
  checkRefused(runTool("assign --keep -1 " + name), "--keep: \"-1\" is not a dancer index");
  checkRefused(runTool("assign --keep 1, " + name), "--keep: \"\" is not a dancer index");
  checkRefused(runTool("assign " + name + " --keep"), "--keep needs a list of dancer indices");
  checkRefused(runTool("assign " + name + " " + name), "assign takes [--keep LIST] [FILE]");
  checkRefused(runTool("assign --fast " + name), "assign takes [--keep LIST] [FILE], not \"--fast\"");
  const fs::path uneven = writeFile("uneven.json", "{\"start\": [[0, 0], [1, 0]], \"end\": [[0, 1], [1, 1]], "
                                                   "\"formations\": [{\"t\": 0.5, \"at\": [[0, 0]]}]}");
  checkRefused(runTool("assign " + quotedForShell(uneven.string())), "formations[0].at");
  const fs::path shortEnd = writeFile("short-end.json", "{\"start\": [[0, 0], [1, 0]], \"end\": [[0, 1]]}");
  checkRefused(runTool("assign " + quotedForShell(shortEnd.string())), "end has 1 points, start has 2");
}

TEST_CASE("check: the spacing, speed and stage warnings as JSON, exit 1 when a limit is broken or a dancer leaves the stage") {
  // Two dancers cross in straight lines 0.4 m apart at t = 0.5 (2 s, count 5 of 8 at 120 bpm), each
  // walking 4 m in 4 s; a third stands still far away.
  const std::string crossing = R"({"start": [[0, 0], [200, 20], [500, 300]],
    "end": [[200, 0], [0, 20], [500, 300]], "settings": {"motion": "linear"},
    "stage": {"width": 12, "depth": 8}, "timing": {"tempo": 120, "counts": 8}})";
  Run run = runTool("check " + quotedForShell(writeFile("crossing.json", crossing).string()));
  CHECK(run.exitCode == 1);
  CHECK(run.err == "");
  json out = json::parse(run.out);
  CHECK(out["limits"] == json::parse(R"({"spacing": 0.75, "speed": 3, "acceleration": 4})"));
  CHECK(out["units"]["metresPerFileUnit"].get<double>() == doctest::Approx(0.02).epsilon(1e-15));
  CHECK(out["units"]["secondsPerTime"].get<double>() == doctest::Approx(4).epsilon(1e-15));
  REQUIRE(out["spacing"].size() == 1);
  CHECK(out["spacing"][0]["dancers"] == json::parse("[0, 1]"));
  CHECK(out["spacing"][0]["distance"].get<double>() == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(out["spacing"][0]["seconds"].get<double>() == doctest::Approx(2).epsilon(1e-12));
  CHECK(out["spacing"][0]["count"].get<double>() == doctest::Approx(5).epsilon(1e-12));
  CHECK(out["speed"].empty());
  CHECK(out["fastest"]["speed"].get<double>() == doctest::Approx(1).epsilon(1e-9));
  // The proof: not kept, 0.35 m short, the same pair; straight lines are the motion itself; their
  // places are apart, so nothing held forbids it.
  json proof = out["proof"];
  CHECK(proof["limit"] == 0.75);
  CHECK(proof["kept"] == false);
  CHECK(proof["margin"].get<double>() == doctest::Approx(-0.35).epsilon(1e-12));
  CHECK(proof["closest"]["dancers"] == json::parse("[0, 1]"));
  CHECK(proof["closest"]["distance"].get<double>() == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(proof["closest"]["count"].get<double>() == doctest::Approx(5).epsilon(1e-12));
  CHECK(proof["straight"]["distance"].get<double>() == doctest::Approx(0.4).epsilon(1e-12));
  CHECK(proof["forbidding"].empty());

  // Apart by a metre and walking slowly: nothing to warn of, exit 0; from standard input too. The
  // proof: kept, by 0.25 m, when they pass at t = 0.5.
  const std::string apart = R"({"start": [[0, 0], [200, 50]], "end": [[200, 0], [0, 50]],
    "settings": {"motion": "linear"}, "limits": {"spacing": 0.75, "speed": 3}})";
  run = runTool("check", writeFile("apart.json", apart).string());
  CHECK(run.exitCode == 0);
  out = json::parse(run.out);
  CHECK(out["spacing"].empty());
  CHECK(out["proof"]["kept"] == true);
  CHECK(out["proof"]["margin"].get<double>() == doctest::Approx(0.25).epsilon(1e-12));
  CHECK(out["proof"]["closest"]["t"].get<double>() == doctest::Approx(0.5).epsilon(1e-12));

  // Two places of the end 0.5 m apart: no motion keeps them apart, and the proof names them.
  run = runTool("check", writeFile("held.json", R"({"start": [[0, 0], [200, 0]], "end": [[100, 200], [125, 200]]})").string());
  CHECK(run.exitCode == 1);
  proof = json::parse(run.out)["proof"];
  CHECK(proof["kept"] == false);
  REQUIRE(proof["forbidding"].size() == 1);
  CHECK(proof["forbidding"][0]["dancers"] == json::parse("[0, 1]"));
  CHECK(proof["forbidding"][0]["held"] == "end");
  CHECK(proof["forbidding"][0]["distance"].get<double>() == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(proof["forbidding"][0]["count"] == 9);

  // A tempo beyond 400 bpm is refused; 4 m in 8 counts at 240 bpm is 2 m/s, over a 1.5 m/s limit.
  checkRefused(runTool("check", writeFile("fast.json", R"({"start": [[0, 0]], "end": [[200, 0]],
    "timing": {"tempo": 480}})").string()), "standard input: timing.tempo: must be in [20, 400]");
  run = runTool("check", writeFile("run.json", R"({"start": [[0, 0]], "end": [[200, 0]],
    "settings": {"motion": "linear"}, "timing": {"tempo": 240}, "limits": {"speed": 1.5}})").string());
  CHECK(run.exitCode == 1);
  out = json::parse(run.out);
  REQUIRE(out["speed"].size() == 1);
  CHECK(out["speed"][0]["dancer"] == 0);
  CHECK(out["speed"][0]["speed"].get<double>() == doctest::Approx(2).epsilon(1e-9));

  // Turning at a key formation: 1 m/s to the right, then 1 m/s down, frames 0.5 s apart: a change
  // of sqrt(2) m/s over 0.5 s at the key formation (2 s, count 5), over a 2.5 m/s^2 limit, exit 1;
  // under a 3 m/s^2 one, exit 0.
  const auto withLimit = [](const std::string& limit) {
    return R"({"start": [[0, 0]], "end": [[100, 100]], "formations": [{"t": 0.5, "at": [[100, 0]]}],
      "settings": {"motion": "linear", "frames": 7}, "stage": {"width": 12, "depth": 8},
      "limits": {"acceleration": )" + limit + "}}";
  };
  run = runTool("check", writeFile("turn.json", withLimit("2.5")).string());
  CHECK(run.exitCode == 1);
  out = json::parse(run.out);
  REQUIRE(out["acceleration"].size() == 1);
  CHECK(out["acceleration"][0]["dancer"] == 0);
  CHECK(out["acceleration"][0]["acceleration"].get<double>() == doctest::Approx(2 * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(out["acceleration"][0]["t"] == json::parse("[0.375, 0.5, 0.625]"));
  CHECK(out["acceleration"][0]["seconds"] == json::parse("[1.5, 2, 2.5]"));
  CHECK(out["acceleration"][0]["count"] == json::parse("[4, 5, 6]"));
  CHECK(out["largestAcceleration"] == out["acceleration"][0]);
  run = runTool("check", writeFile("turn.json", withLimit("3")).string());
  CHECK(run.exitCode == 0);
  CHECK(json::parse(run.out)["acceleration"].empty());
  checkRefused(runTool("check", writeFile("turn.json", withLimit("0")).string()),
               "standard input: limits.acceleration: must be in (0, 100000] metres per second squared");

  // Walking 2 m past the right edge of a 12 x 8 m stage (50 units a metre): off the stage, exit 1.
  run = runTool("check", writeFile("off.json", R"({"start": [[300, 200]], "end": [[700, 200]],
    "settings": {"motion": "linear"}, "stage": {"width": 12, "depth": 8}})").string());
  CHECK(run.exitCode == 1);
  out = json::parse(run.out);
  REQUIRE(out["offStage"].size() == 1);
  CHECK(out["offStage"][0]["dancer"] == 0);
  CHECK(out["offStage"][0]["distance"].get<double>() == doctest::Approx(2).epsilon(1e-12));
  CHECK(out["offStage"][0]["edge"] == "right");
  CHECK(out["offStage"][0]["at"] == json::parse("[700, 200]"));
  CHECK(out["offStage"][0]["count"].get<double>() == doctest::Approx(9).epsilon(1e-12));

  checkRefused(runTool("check " + quotedForShell(writeFile("bad.json", R"({"start": [[0, 0]], "end": [[1, 0]],
    "stage": {"unit": "yd"}})").string())), "bad.json: stage.unit: unknown unit \"yd\" (m or ft)");
  checkRefused(runTool("check a b"), "check takes at most one FILE");
}
