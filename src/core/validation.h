// SPDX-License-Identifier: MIT
// validation.h: checks that a choreography (or a list of frames) is one the solver can take.
//
// checkChoreography(c) returns "" when c is valid, else one message that names the field, as a JSON
// path of the file format (choreography_json.h), and what is wrong with it, e.g.
//   start[3][1]: not a finite number        end has 4 points, start has 5
//   settings.frames: must be 1..2000        pins[1].dancer: no dancer 9
// The first problem found is reported, in the order of the file format's fields. The solver
// (samba.h) assumes its input passed this check; every limit here exists so that it cannot overflow,
// run out of memory or produce NaN:
//   a title of at most 200 characters (code points) without control characters;
//   1..10,000 dancers; coordinates finite with |x| <= 1e7; dancers empty or one entry per dancer,
//   colours empty or "#" and 3, 4, 6 or 8 hex digits; at most 100,000 links between two different
//   existing dancers; at most 10,000 pins, each of an existing dancer at a time strictly inside (0, 1),
//   no two pins placing one dancer at one time in different places; at most 100 key formations of n
//   points at strictly increasing times strictly inside (0, 1), agreeing with every pin at their time;
//   frames 1..2000; radius in [1e-6, 1e8]; spread 1..2000; step in (0, 1]; maxPasses 0..100,000;
//   tolerance finite and >= 0; DYNAMIC and SPIRAL need exactly 2 dancers, SAM exactly 3; stage width
//   and depth 0.5..100000, scale 1e-6..1e6, corner |x| <= 2e7; tempo 20..400 bpm, counts 1..100000,
//   offset |s| <= 86400, audio name at most 255 bytes; limits: spacing in (0, 1000] m, speed in
//   (0, 100000] m/s, acceleration in (0, 100000] m/s^2.
//
// checkFrames(frames, radius) checks the input of a steadiness measurement (steadiness.h) the same
// way: 2..12,102 frames (as many as a result can have: f + 2, and one more for each pin or key
// formation time, timeline.h) of 1..10,000 points each, all the same size, coordinates as above,
// radius as above; times, when given (a result's), one per frame, finite, increasing strictly from
// 0 to 1. Paths are frames[k][i][j], times[k] and settings.radius.
//
// Both functions throw no exception (the WebAssembly build calls them at its boundary).
#pragma once

#include "choreography.h"

#include <string>
#include <vector>

namespace samba {

constexpr int kMaxDancers = 10000;
constexpr double kMaxCoordinate = 1e7;
constexpr int kMaxIntermediateFrames = 2000;
constexpr int kMaxFormations = 100;
constexpr int kMaxPins = 10000;
constexpr int kMaxLinks = 100000;
constexpr int kMaxSpread = 2000;
constexpr int kMaxPassCap = 100000;
constexpr double kMinRadius = 1e-6;
constexpr double kMaxRadius = 1e8;
constexpr double kMinStageSize = 0.5;
constexpr double kMaxStageSize = 100000;
constexpr double kMinTempo = 20;
constexpr double kMaxTempo = 400;
constexpr int kMaxCounts = 100000;
constexpr int kMaxTitleCharacters = 200;
constexpr double kMaxOffsetSeconds = 86400;
constexpr double kMaxSpacingMetres = 1000;
constexpr double kMaxSpeedMetresPerSecond = 100000;
constexpr double kMaxAccelerationMetresPerSecondSquared = 100000;
constexpr int kMaxResultFrames = kMaxIntermediateFrames + 2 + kMaxPins + kMaxFormations;

std::string checkChoreography(const Choreography& choreography);

std::string checkFrames(const std::vector<Formation>& frames, double radius,
                        const std::vector<double>& times = {});

}  // namespace samba
