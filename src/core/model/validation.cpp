// SPDX-License-Identifier: MIT
#include "model/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>

namespace samba {
namespace {

// The shortest decimal text that reads back as exactly x, so that a message quotes the value the
// user wrote (0.5, not 0.50000000000000000).
std::string shortest(double x) {
  char text[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

std::string index(int i) { return "[" + std::to_string(i) + "]"; }

// "low..high" and "[low, high]", as the messages write a range.
std::string dots(double low, double high) { return writtenLimit(low) + ".." + writtenLimit(high); }
std::string closed(double low, double high) { return "[" + writtenLimit(low) + ", " + writtenLimit(high) + "]"; }

std::string checkCoordinate(double x, const std::string& path) {
  if (!std::isfinite(x)) return path + ": not a finite number";
  if (std::fabs(x) > kMaxCoordinate) return path + ": out of range (|x| <= " + writtenLimit(kMaxCoordinate) + ")";
  return "";
}

std::string checkPoint(const Point& p, const std::string& path) {
  for (int j = 0; j < 2; ++j) {
    std::string problem = checkCoordinate(p[j], path + index(j));
    if (!problem.empty()) return problem;
  }
  return "";
}

std::string checkFormation(const Formation& formation, const std::string& path) {
  for (size_t i = 0; i < formation.size(); ++i) {
    std::string problem = checkPoint(formation[i], path + index(static_cast<int>(i)));
    if (!problem.empty()) return problem;
  }
  return "";
}

std::string checkRadius(double radius, const std::string& path) {
  if (!std::isfinite(radius)) return path + ": not a finite number";
  if (!(radius >= kMinRadius && radius <= kMaxRadius)) return path + ": must be in " + closed(kMinRadius, kMaxRadius);
  return "";
}

bool isHexDigit(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

// "" (no colour: the front end picks one) or a CSS hex colour: #rgb, #rgba, #rrggbb, #rrggbbaa.
bool isColour(const std::string& colour) {
  if (colour.empty()) return true;
  size_t digits = colour.size() - 1;
  if (colour[0] != '#' || !(digits == 3 || digits == 4 || digits == 6 || digits == 8)) return false;
  return std::all_of(colour.begin() + 1, colour.end(), isHexDigit);
}

// A title or a dancer's name is one line of text: at most `most` code points (the reader has made
// sure it is UTF-8) and no C0, DEL or C1 control character.
std::string checkLine(const std::string& text, int most, const std::string& path) {
  int characters = 0;
  for (size_t k = 0; k < text.size(); ++k) {
    const auto byte = static_cast<unsigned char>(text[k]);
    if ((byte & 0xC0) != 0x80) ++characters;
    const bool c1 = byte == 0xC2 && k + 1 < text.size() &&
                    static_cast<unsigned char>(text[k + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[k + 1]) <= 0x9F;
    if (byte < 0x20 || byte == 0x7F || c1)
      return path + ": cannot hold control characters (such as tabs or line breaks)";
  }
  if (characters > most) return path + ": at most " + writtenLimit(most) + " characters";
  return "";
}

std::string checkDancers(const Choreography& c) {
  const std::vector<Dancer>& dancers = c.dancers;
  if (!dancers.empty() && dancers.size() != c.start.size())
    return "dancers has " + std::to_string(dancers.size()) + " entries, start has " +
           std::to_string(c.start.size());
  for (size_t i = 0; i < dancers.size(); ++i) {
    const std::string path = "dancers" + index(static_cast<int>(i));
    std::string problem = checkLine(dancers[i].name, kMaxNameCharacters, path + ".name");
    if (!problem.empty()) return problem;
    if (!isColour(dancers[i].color))
      return path + ".color: must be empty or #rgb, #rgba, #rrggbb or #rrggbbaa";
  }
  return "";
}

std::string checkLinks(const Choreography& c) {
  const int n = static_cast<int>(c.start.size());
  if (c.links.size() > static_cast<size_t>(kMaxLinks)) return "links: at most " + writtenLimit(kMaxLinks) + " links";
  for (size_t k = 0; k < c.links.size(); ++k) {
    const std::string path = "links" + index(static_cast<int>(k));
    for (int j = 0; j < 2; ++j) {
      int dancer = c.links[k][j];
      if (dancer < 0 || dancer >= n) return path + index(j) + ": no dancer " + std::to_string(dancer);
    }
    if (c.links[k][0] == c.links[k][1])
      return path + ": links dancer " + std::to_string(c.links[k][0]) + " to itself";
  }
  return "";
}

std::string checkPins(const Choreography& c) {
  const int n = static_cast<int>(c.start.size());
  if (c.pins.size() > static_cast<size_t>(kMaxPins)) return "pins: at most " + writtenLimit(kMaxPins) + " pins";
  for (size_t k = 0; k < c.pins.size(); ++k) {
    const Pin& pin = c.pins[k];
    const std::string path = "pins" + index(static_cast<int>(k));
    if (pin.dancer < 0 || pin.dancer >= n)
      return path + ".dancer: no dancer " + std::to_string(pin.dancer);
    if (!std::isfinite(pin.t)) return path + ".t: not a finite number";
    if (!(pin.t > 0 && pin.t < 1)) return path + ".t: must be in (0, 1)";
    std::string problem = checkPoint(pin.at, path + ".at");
    if (!problem.empty()) return problem;
  }
  // Two pins of one dancer at one time must agree; sorting by (dancer, t) keeps this O(p log p).
  std::vector<size_t> order(c.pins.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const Pin& pa = c.pins[a];
    const Pin& pb = c.pins[b];
    return pa.dancer != pb.dancer ? pa.dancer < pb.dancer : pa.t < pb.t;
  });
  for (size_t k = 1; k < order.size(); ++k) {
    const Pin& earlier = c.pins[order[k - 1]];
    const Pin& later = c.pins[order[k]];
    if (earlier.dancer == later.dancer && earlier.t == later.t && earlier.at != later.at)
      return "pins" + index(static_cast<int>(order[k])) + ": dancer " +
             std::to_string(later.dancer) + " is pinned at t = " + shortest(later.t) + " where pins" +
             index(static_cast<int>(order[k - 1])) + " places it elsewhere";
  }
  return "";
}

std::string checkFormations(const Choreography& c) {
  if (c.formations.size() > static_cast<size_t>(kMaxFormations))
    return "formations: at most " + writtenLimit(kMaxFormations) + " formations";
  for (size_t k = 0; k < c.formations.size(); ++k) {
    const KeyFormation& formation = c.formations[k];
    const std::string path = "formations" + index(static_cast<int>(k));
    if (!std::isfinite(formation.t)) return path + ".t: not a finite number";
    if (!(formation.t > 0 && formation.t < 1)) return path + ".t: must be in (0, 1)";
    if (k > 0 && !(formation.t > c.formations[k - 1].t))
      return path + ".t: must be after formations" + index(static_cast<int>(k - 1)) + ".t";
    if (formation.at.size() != c.start.size())
      return path + ".at has " + std::to_string(formation.at.size()) + " points, start has " +
             std::to_string(c.start.size());
    std::string problem = checkFormation(formation.at, path + ".at");
    if (!problem.empty()) return problem;
  }
  return "";
}

// A pin at the time of a key formation must put its dancer where the formation does.
std::string checkPinsAgainstFormations(const Choreography& c) {
  for (size_t k = 0; k < c.pins.size(); ++k) {
    const Pin& pin = c.pins[k];
    for (size_t f = 0; f < c.formations.size(); ++f) {
      const KeyFormation& formation = c.formations[f];
      if (formation.t == pin.t && formation.at[pin.dancer] != pin.at)
        return "pins" + index(static_cast<int>(k)) + ": dancer " + std::to_string(pin.dancer) +
               " is pinned at t = " + shortest(pin.t) + " where formations" +
               index(static_cast<int>(f)) + " places it elsewhere";
    }
  }
  return "";
}

std::string checkSettings(const Settings& s, size_t dancers) {
  if (s.frames < 1 || s.frames > kMaxIntermediateFrames) return "settings.frames: must be " + dots(1, kMaxIntermediateFrames);
  std::string problem = checkRadius(s.radius, "settings.radius");
  if (!problem.empty()) return problem;
  if (s.solver != Solver::Steady && s.solver != Solver::Paper)
    return "settings.solver: must be steady or paper";
  if (s.spread < 1 || s.spread > kMaxSpread) return "settings.spread: must be " + dots(1, kMaxSpread);
  if (s.schedule != Schedule::Halving && s.schedule != Schedule::Fixed)
    return "settings.schedule: must be halving or fixed";
  if (!std::isfinite(s.step)) return "settings.step: not a finite number";
  if (!(s.step > 0 && s.step <= 1)) return "settings.step: must be in (0, 1]";
  if (s.maxPasses < 0 || s.maxPasses > kMaxPassCap) return "settings.maxPasses: must be " + dots(0, kMaxPassCap);
  if (!std::isfinite(s.tolerance)) return "settings.tolerance: not a finite number";
  if (s.tolerance < 0) return "settings.tolerance: must be >= 0";
  switch (s.motion) {
    case Motion::Dynamic:
      if (dancers != 2) return "settings.motion: dynamic needs exactly 2 dancers";
      break;
    case Motion::Spiral:
      if (dancers != 2) return "settings.motion: spiral needs exactly 2 dancers";
      break;
    case Motion::Sam:
      if (dancers != 3) return "settings.motion: sam needs exactly 3 dancers";
      break;
    case Motion::Linear:
    case Motion::Lisama:
    case Motion::Samba:
      break;
    default:
      return "settings.motion: must be linear, dynamic, spiral, sam, lisama or samba";
  }
  return "";
}

// x in [low, high]; `units`, when given, follow the range in the message.
std::string checkInRange(double x, double low, double high, const std::string& path,
                         const std::string& units = "") {
  if (!std::isfinite(x)) return path + ": not a finite number";
  if (!(x >= low && x <= high)) return path + ": must be in " + closed(low, high) + units;
  return "";
}

std::string checkStage(const Stage& s) {
  std::string problem = checkInRange(s.width, kMinStageSize, kMaxStageSize, "stage.width");
  if (problem.empty()) problem = checkInRange(s.depth, kMinStageSize, kMaxStageSize, "stage.depth");
  if (problem.empty()) problem = checkInRange(s.scale, kMinStageScale, kMaxStageScale, "stage.scale");
  for (int j = 0; j < 2 && problem.empty(); ++j)
    problem = checkInRange(s.corner[j], -kMaxCorner, kMaxCorner, "stage.corner" + index(j));
  return problem;
}

std::string checkTiming(const Timing& t) {
  std::string problem = checkInRange(t.tempo, kMinTempo, kMaxTempo, "timing.tempo", " beats per minute");
  if (problem.empty() && (t.counts < 1 || t.counts > kMaxCounts)) problem = "timing.counts: must be " + dots(1, kMaxCounts);
  if (problem.empty())
    problem = checkInRange(t.offset, -kMaxOffsetSeconds, kMaxOffsetSeconds, "timing.offset", " seconds");
  if (problem.empty() && t.audio.size() > static_cast<size_t>(kMaxAudioNameBytes))
    problem = "timing.audio: at most " + writtenLimit(kMaxAudioNameBytes) + " bytes";
  return problem;
}

// In (0, high]: a limit of 0 would warn of everything.
std::string checkPositive(double x, double high, const std::string& path, const std::string& units) {
  if (!std::isfinite(x)) return path + ": not a finite number";
  if (!(x > 0 && x <= high)) return path + ": must be in (0, " + writtenLimit(high) + "] " + units;
  return "";
}

std::string checkLimits(const Limits& l) {
  std::string problem = checkPositive(l.spacing, kMaxSpacingMetres, "limits.spacing", "metres");
  if (problem.empty())
    problem = checkPositive(l.speed, kMaxSpeedMetresPerSecond, "limits.speed", "metres per second");
  if (problem.empty())
    problem = checkPositive(l.acceleration, kMaxAccelerationMetresPerSecondSquared, "limits.acceleration",
                            "metres per second squared");
  return problem;
}

}  // namespace

std::string writtenLimit(double x) {
  if (x == std::floor(x) && std::fabs(x) < 1e6) return std::to_string(static_cast<long>(x));
  std::string text = shortest(x);
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;
  size_t digits = e + 1;
  if (digits < text.size() && text[digits] == '+') text.erase(digits, 1);
  if (digits < text.size() && text[digits] == '-') ++digits;
  while (digits + 1 < text.size() && text[digits] == '0') text.erase(digits, 1);
  return text;
}

std::string checkChoreography(const Choreography& c) {
  std::string titleProblem = checkLine(c.title, kMaxTitleCharacters, "title");
  if (!titleProblem.empty()) return titleProblem;
  if (c.start.empty()) return "start: needs at least 1 dancer";
  if (c.start.size() > static_cast<size_t>(kMaxDancers))
    return "start: at most " + writtenLimit(kMaxDancers) + " dancers";
  std::string problem = checkFormation(c.start, "start");
  if (problem.empty() && c.end.size() != c.start.size())
    problem = "end has " + std::to_string(c.end.size()) + " points, start has " +
              std::to_string(c.start.size());
  if (problem.empty()) problem = checkFormation(c.end, "end");
  if (problem.empty()) problem = checkDancers(c);
  if (problem.empty()) problem = checkLinks(c);
  if (problem.empty()) problem = checkPins(c);
  if (problem.empty()) problem = checkFormations(c);
  if (problem.empty()) problem = checkPinsAgainstFormations(c);
  if (problem.empty()) problem = checkSettings(c.settings, c.start.size());
  if (problem.empty()) problem = checkStage(c.stage);
  if (problem.empty()) problem = checkTiming(c.timing);
  if (problem.empty()) problem = checkLimits(c.limits);
  return problem;
}

std::string checkFrames(const std::vector<Formation>& frames, double radius,
                        const std::vector<double>& times) {
  if (frames.size() < 2) return "frames: needs at least 2 frames";
  if (frames.size() > static_cast<size_t>(kMaxResultFrames)) return "frames: at most " + writtenLimit(kMaxResultFrames) + " frames";
  const size_t n = frames[0].size();
  if (n == 0) return "frames[0]: needs at least 1 point";
  if (n > static_cast<size_t>(kMaxDancers)) return "frames[0]: at most " + writtenLimit(kMaxDancers) + " points";
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::string path = "frames" + index(static_cast<int>(k));
    if (frames[k].size() != n)
      return path + " has " + std::to_string(frames[k].size()) + " points, frames[0] has " +
             std::to_string(n);
    std::string problem = checkFormation(frames[k], path);
    if (!problem.empty()) return problem;
  }
  if (!times.empty()) {
    if (times.size() != frames.size())
      return "times has " + std::to_string(times.size()) + " entries, frames has " +
             std::to_string(frames.size());
    for (size_t k = 0; k < times.size(); ++k) {
      const std::string path = "times" + index(static_cast<int>(k));
      if (!std::isfinite(times[k])) return path + ": not a finite number";
      if (k == 0 && times[k] != 0) return path + ": must be 0";
      if (k + 1 == times.size() && times[k] != 1) return path + ": must be 1";
      if (k > 0 && !(times[k] > times[k - 1])) return path + ": must be after times" + index(static_cast<int>(k - 1));
    }
  }
  return checkRadius(radius, "settings.radius");
}

}  // namespace samba
