// SPDX-License-Identifier: MIT
// test_validation.cpp: checkChoreography and checkFrames accept valid input and name the first
// problem of invalid input, field by field.
#include "core/model/validation.h"

#include <doctest/doctest.h>

#include <limits>

using namespace samba;

namespace {

Choreography fiveDancers() {
  Choreography c;
  for (int i = 0; i < 5; ++i) {
    c.start.emplace_back(10.0 * i, 0.0);
    c.end.emplace_back(10.0 * i, 50.0);
  }
  for (int i = 1; i < 5; ++i) c.links.push_back({i - 1, i});
  return c;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

TEST_CASE("a plain choreography is valid") {
  CHECK(checkChoreography(fiveDancers()) == "");
}

TEST_CASE("a title is one line of at most 200 characters, checked before the places") {
  Choreography c = fiveDancers();
  c.title = "Spring show";
  CHECK(checkChoreography(c) == "");
  // 200 characters of two bytes each (é) are 200 characters, not 400.
  std::string accented;
  for (int k = 0; k < 200; ++k) accented += "\xC3\xA9";
  c.title = accented;
  CHECK(checkChoreography(c) == "");
  c.title = accented + "a";
  CHECK(checkChoreography(c) == "title: at most 200 characters");
  c.title = std::string(200, 'a');
  CHECK(checkChoreography(c) == "");
  c.title = std::string(201, 'a');
  CHECK(checkChoreography(c) == "title: at most 200 characters");
  for (const std::string& control : {std::string("a\nb"), std::string("tab\t"), std::string("\x7F"),
                                    std::string("c1 \xC2\x85 next line"), std::string(1, '\0')}) {
    c.title = control;
    CHECK(checkChoreography(c) == "title: cannot hold control characters (such as tabs or line breaks)");
  }
  // U+00A0 (C2 A0) is just past the C1 controls, and allowed.
  c.title = "no\xC2\xA0" "break";
  CHECK(checkChoreography(c) == "");
  // The title is the first field checked, before an empty start.
  Choreography empty;
  empty.title = std::string(300, 'a');
  CHECK(checkChoreography(empty) == "title: at most 200 characters");
}

TEST_CASE("dancer counts") {
  Choreography c;
  CHECK(checkChoreography(c) == "start: needs at least 1 dancer");

  c.start = {Point(1, 2)};
  c.end = {Point(3, 4)};
  CHECK(checkChoreography(c) == "");

  c.start.assign(10000, Point(1, 1));
  c.end.assign(10000, Point(2, 2));
  CHECK(checkChoreography(c) == "");
  c.start.push_back(Point(1, 1));
  c.end.push_back(Point(2, 2));
  CHECK(checkChoreography(c) == "start: at most 10000 dancers");

  c = fiveDancers();
  c.end.pop_back();
  CHECK(checkChoreography(c) == "end has 4 points, start has 5");
}

TEST_CASE("coordinates must be finite and in range") {
  Choreography c = fiveDancers();
  c.start[3][1] = kNaN;
  CHECK(checkChoreography(c) == "start[3][1]: not a finite number");
  c.start[3][1] = -kInfinity;
  CHECK(checkChoreography(c) == "start[3][1]: not a finite number");

  c = fiveDancers();
  c.start[0][0] = 1e7;
  CHECK(checkChoreography(c) == "");
  c.start[0][0] = 1.0000001e7;
  CHECK(checkChoreography(c) == "start[0][0]: out of range (|x| <= 1e7)");
  c.start[0][0] = -1e308;
  CHECK(checkChoreography(c) == "start[0][0]: out of range (|x| <= 1e7)");

  c = fiveDancers();
  c.end[4][0] = kInfinity;
  CHECK(checkChoreography(c) == "end[4][0]: not a finite number");
}

TEST_CASE("dancers and their colours") {
  Choreography c = fiveDancers();
  c.dancers.resize(3);
  CHECK(checkChoreography(c) == "dancers has 3 entries, start has 5");
  c.dancers.resize(5);
  CHECK(checkChoreography(c) == "");
  for (const char* colour : {"#d33", "#d33a", "#DD3300", "#dd3300ff"}) {
    c.dancers[2].color = colour;
    CHECK(checkChoreography(c) == "");
  }
  for (const char* colour : {"red", "#d3", "#ggg", "d33", "#"}) {
    c.dancers[2].color = colour;
    CHECK(checkChoreography(c) ==
          "dancers[2].color: must be empty or #rgb, #rgba, #rrggbb or #rrggbbaa");
  }
}

TEST_CASE("a dancer's name is one line of at most 100 characters, checked before its colour") {
  Choreography c = fiveDancers();
  c.dancers.resize(5);
  c.dancers[3].name = "Ana \xE2\x80\x9Cthe first\xE2\x80\x9D";
  CHECK(checkChoreography(c) == "");
  // 100 characters of four bytes each (an emoji) are 100 characters, not 400.
  std::string emoji;
  for (int k = 0; k < 100; ++k) emoji += "\xF0\x9F\x98\x80";
  c.dancers[3].name = emoji;
  CHECK(checkChoreography(c) == "");
  c.dancers[3].name = emoji + "a";
  CHECK(checkChoreography(c) == "dancers[3].name: at most 100 characters");
  c.dancers[3].name = std::string(100, 'a');
  CHECK(checkChoreography(c) == "");
  c.dancers[3].name = std::string(101, 'a');
  c.dancers[3].color = "red";
  CHECK(checkChoreography(c) == "dancers[3].name: at most 100 characters");
  c.dancers[3].color = "";
  for (const std::string& control : {std::string("a\nb"), std::string("tab\t"), std::string("\x7F"),
                                    std::string("\x1B[31m"), std::string("c1 \xC2\x85 next line"),
                                    std::string(1, '\0')}) {
    c.dancers[1].name = control;
    CHECK(checkChoreography(c) == "dancers[1].name: cannot hold control characters (such as tabs or line breaks)");
  }
  c.dancers[1].name = "no\xC2\xA0" "break";
  CHECK(checkChoreography(c) == "dancers[3].name: at most 100 characters");
  c.dancers[3].name = "";
  CHECK(checkChoreography(c) == "");
}

TEST_CASE("every limit's message quotes it as the limits are written") {
  CHECK(writtenLimit(100000) == "100000");
  CHECK(writtenLimit(86400) == "86400");
  CHECK(writtenLimit(-86400) == "-86400");
  CHECK(writtenLimit(0.5) == "0.5");
  CHECK(writtenLimit(1e6) == "1e6");
  CHECK(writtenLimit(1e7) == "1e7");
  CHECK(writtenLimit(-2e7) == "-2e7");
  CHECK(writtenLimit(1e-6) == "1e-6");
  CHECK(writtenLimit(1.5e-12) == "1.5e-12");
  CHECK(writtenLimit(1e100) == "1e100");
}

TEST_CASE("links join two different dancers") {
  Choreography c = fiveDancers();
  c.links[2][1] = 7;
  CHECK(checkChoreography(c) == "links[2][1]: no dancer 7");
  c.links[2] = {-1, 0};
  CHECK(checkChoreography(c) == "links[2][0]: no dancer -1");
  c.links[2] = {3, 3};
  CHECK(checkChoreography(c) == "links[2]: links dancer 3 to itself");
  c.links.assign(100000, {0, 1});
  CHECK(checkChoreography(c) == "");
  c.links.push_back({0, 1});
  CHECK(checkChoreography(c) == "links: at most 100000 links");
}

TEST_CASE("pins") {
  Choreography c = fiveDancers();
  c.pins.push_back({0, 0.5, Point(3, 4)});
  CHECK(checkChoreography(c) == "");

  for (double t : {0.0, 1.0, -0.25, 1.5}) {
    c.pins[0].t = t;
    CHECK(checkChoreography(c) == "pins[0].t: must be in (0, 1)");
  }
  c.pins[0].t = kNaN;
  CHECK(checkChoreography(c) == "pins[0].t: not a finite number");

  c.pins[0].t = 0.5;
  c.pins.push_back({9, 0.5, Point(1, 1)});
  CHECK(checkChoreography(c) == "pins[1].dancer: no dancer 9");
  c.pins[1] = {1, 0.5, Point(kNaN, 1)};
  CHECK(checkChoreography(c) == "pins[1].at[0]: not a finite number");
  c.pins[1] = {1, 0.5, Point(1, 2e7)};
  CHECK(checkChoreography(c) == "pins[1].at[1]: out of range (|x| <= 1e7)");

  c.pins.assign(10000, {1, 0.5, Point(1, 2)});
  CHECK(checkChoreography(c) == "");
  c.pins.push_back({1, 0.5, Point(1, 2)});
  CHECK(checkChoreography(c) == "pins: at most 10000 pins");
}

TEST_CASE("two pins of one dancer at one time must agree") {
  Choreography c = fiveDancers();
  c.pins = {{1, 0.25, Point(0, 0)}, {2, 0.25, Point(5, 5)}, {1, 0.25, Point(0, 0)}};
  CHECK(checkChoreography(c) == "");
  c.pins.push_back({1, 0.25, Point(0, 1)});
  CHECK(checkChoreography(c) ==
        "pins[3]: dancer 1 is pinned at t = 0.25 where pins[2] places it elsewhere");
}

TEST_CASE("key formations") {
  Choreography c = fiveDancers();
  Formation middle = c.start;
  c.formations.push_back({0.4, middle});
  c.formations.push_back({0.6, middle});
  CHECK(checkChoreography(c) == "");

  c.formations[1].t = 0.4;
  CHECK(checkChoreography(c) == "formations[1].t: must be after formations[0].t");
  c.formations[1].t = 0.3;
  CHECK(checkChoreography(c) == "formations[1].t: must be after formations[0].t");
  c.formations[1].t = 1;
  CHECK(checkChoreography(c) == "formations[1].t: must be in (0, 1)");
  c.formations[1].t = kInfinity;
  CHECK(checkChoreography(c) == "formations[1].t: not a finite number");

  c.formations[1].t = 0.6;
  c.formations[0].at.resize(3);
  CHECK(checkChoreography(c) == "formations[0].at has 3 points, start has 5");
  c.formations[0].at = middle;
  c.formations[0].at[2][1] = kNaN;
  CHECK(checkChoreography(c) == "formations[0].at[2][1]: not a finite number");

  c.formations.clear();
  for (int k = 0; k < 100; ++k) c.formations.push_back({(k + 1) / 102.0, middle});
  CHECK(checkChoreography(c) == "");
  c.formations.push_back({101 / 102.0, middle});
  CHECK(checkChoreography(c) == "formations: at most 100 formations");
}

TEST_CASE("a pin at a key formation's time must agree with it") {
  Choreography c = fiveDancers();
  c.formations.push_back({0.5, c.start});
  c.pins.push_back({3, 0.25, Point(7, 7)});
  c.pins.push_back({2, 0.5, c.start[2]});
  CHECK(checkChoreography(c) == "");
  c.pins.push_back({1, 0.5, Point(-1, -1)});
  CHECK(checkChoreography(c) ==
        "pins[2]: dancer 1 is pinned at t = 0.5 where formations[0] places it elsewhere");
}

TEST_CASE("settings ranges") {
  Choreography c = fiveDancers();
  auto problem = [&c](auto change) {
    Choreography changed = c;
    change(changed.settings);
    return checkChoreography(changed);
  };
  CHECK(problem([](Settings& s) { s.frames = 0; }) == "settings.frames: must be 1..2000");
  CHECK(problem([](Settings& s) { s.frames = 2001; }) == "settings.frames: must be 1..2000");
  CHECK(problem([](Settings& s) { s.frames = 1; }) == "");
  CHECK(problem([](Settings& s) { s.frames = 2000; }) == "");
  CHECK(problem([](Settings& s) { s.radius = 0; }) == "settings.radius: must be in [1e-6, 1e8]");
  CHECK(problem([](Settings& s) { s.radius = -3; }) == "settings.radius: must be in [1e-6, 1e8]");
  CHECK(problem([](Settings& s) { s.radius = kNaN; }) == "settings.radius: not a finite number");
  CHECK(problem([](Settings& s) { s.radius = kInfinity; }) ==
        "settings.radius: not a finite number");
  CHECK(problem([](Settings& s) { s.radius = 1e-300; }) == "settings.radius: must be in [1e-6, 1e8]");
  CHECK(problem([](Settings& s) { s.radius = 1e9; }) == "settings.radius: must be in [1e-6, 1e8]");
  CHECK(problem([](Settings& s) { s.spread = 0; }) == "settings.spread: must be 1..2000");
  CHECK(problem([](Settings& s) { s.spread = 2001; }) == "settings.spread: must be 1..2000");
  CHECK(problem([](Settings& s) { s.spread = 1; }) == "");
  CHECK(problem([](Settings& s) { s.schedule = static_cast<Schedule>(7); }) ==
        "settings.schedule: must be halving or fixed");
  CHECK(problem([](Settings& s) { s.step = 0; }) == "settings.step: must be in (0, 1]");
  CHECK(problem([](Settings& s) { s.step = 1.01; }) == "settings.step: must be in (0, 1]");
  CHECK(problem([](Settings& s) { s.step = kNaN; }) == "settings.step: not a finite number");
  CHECK(problem([](Settings& s) { s.step = 1; }) == "");
  CHECK(problem([](Settings& s) { s.maxPasses = -1; }) == "settings.maxPasses: must be 0..100000");
  CHECK(problem([](Settings& s) { s.maxPasses = 100001; }) ==
        "settings.maxPasses: must be 0..100000");
  CHECK(problem([](Settings& s) { s.maxPasses = 0; }) == "");
  CHECK(problem([](Settings& s) { s.tolerance = -1e-9; }) == "settings.tolerance: must be >= 0");
  CHECK(problem([](Settings& s) { s.tolerance = kInfinity; }) ==
        "settings.tolerance: not a finite number");
  CHECK(problem([](Settings& s) { s.tolerance = 0; }) == "");
  CHECK(problem([](Settings& s) { s.motion = static_cast<Motion>(42); }) ==
        "settings.motion: must be linear, dynamic, spiral, sam, lisama or samba");
}

TEST_CASE("closed-form motions need their number of dancers") {
  Choreography c = fiveDancers();
  c.settings.motion = Motion::Dynamic;
  CHECK(checkChoreography(c) == "settings.motion: dynamic needs exactly 2 dancers");
  c.settings.motion = Motion::Spiral;
  CHECK(checkChoreography(c) == "settings.motion: spiral needs exactly 2 dancers");
  c.settings.motion = Motion::Sam;
  CHECK(checkChoreography(c) == "settings.motion: sam needs exactly 3 dancers");
  for (Motion motion : {Motion::Linear, Motion::Lisama, Motion::Samba}) {
    c.settings.motion = motion;
    CHECK(checkChoreography(c) == "");
  }

  c.start.resize(2);
  c.end.resize(2);
  c.links = {{0, 1}};
  for (Motion motion : {Motion::Dynamic, Motion::Spiral}) {
    c.settings.motion = motion;
    CHECK(checkChoreography(c) == "");
  }
  c.start.emplace_back(7, 7);
  c.end.emplace_back(8, 8);
  c.settings.motion = Motion::Sam;
  CHECK(checkChoreography(c) == "");
}

TEST_CASE("frames for a steadiness measurement") {
  std::vector<Formation> frames(3, Formation{Point(0, 0), Point(1, 1)});
  CHECK(checkFrames(frames, 150) == "");
  CHECK(checkFrames({frames[0]}, 150) == "frames: needs at least 2 frames");
  CHECK(checkFrames(std::vector<Formation>(12103, frames[0]), 150) == "frames: at most 12102 frames");
  CHECK(checkFrames(std::vector<Formation>(12102, frames[0]), 150) == "");
  CHECK(checkFrames(std::vector<Formation>(2, Formation{}), 150) ==
        "frames[0]: needs at least 1 point");
  CHECK(checkFrames(std::vector<Formation>(2, Formation(10001, Point(0, 0))), 150) ==
        "frames[0]: at most 10000 points");

  std::vector<Formation> changed = frames;
  changed[2].pop_back();
  CHECK(checkFrames(changed, 150) == "frames[2] has 1 points, frames[0] has 2");
  changed = frames;
  changed[1][1][0] = kNaN;
  CHECK(checkFrames(changed, 150) == "frames[1][1][0]: not a finite number");
  changed = frames;
  changed[1][0][1] = 1e308;
  CHECK(checkFrames(changed, 150) == "frames[1][0][1]: out of range (|x| <= 1e7)");
  CHECK(checkFrames(frames, 0) == "settings.radius: must be in [1e-6, 1e8]");

  const size_t m = frames.size();
  std::vector<double> times(m);
  for (size_t k = 0; k < m; ++k) times[k] = static_cast<double>(k) / (m - 1);
  CHECK(checkFrames(frames, 150, times) == "");
  CHECK(checkFrames(frames, 150, {0, 1}) == "times has 2 entries, frames has " + std::to_string(m));
  std::vector<double> bad = times;
  bad[1] = kNaN;
  CHECK(checkFrames(frames, 150, bad) == "times[1]: not a finite number");
  bad = times;
  bad[0] = -0.5;
  CHECK(checkFrames(frames, 150, bad) == "times[0]: must be 0");
  bad = times;
  bad.back() = 0.99;
  CHECK(checkFrames(frames, 150, bad) == "times[" + std::to_string(m - 1) + "]: must be 1");
  bad = times;
  bad[1] = bad[2];
  CHECK(checkFrames(frames, 150, bad) == "times[2]: must be after times[1]");
}
