// SPDX-License-Identifier: MIT
// validation.h: checks that a choreography (or a list of frames) is one the solver can take.
//
// checkChoreography(c) returns "" when c is valid, else one message that names the field, as a JSON
// path of the file format (choreography_json.h), and what is wrong with it, e.g.
//   start[3][1]: not a finite number        end has 4 points, start has 5
//   settings.step: must be in (0, 1]        pins[1].dancer: no dancer 9
// The first problem found is reported, in the order of the file format's fields. The solver
// (samba.h) assumes its input passed this check; every limit here (the constants below, which the
// messages quote) exists so that it cannot overflow, run out of memory or produce NaN, or so that
// a name or a title stays one line of text:
//   a title of at most kMaxTitleCharacters characters (code points) without control characters;
//   1..kMaxDancers dancers; coordinates finite with |x| <= kMaxCoordinate; dancers empty or one
//   entry per dancer, each name at most kMaxNameCharacters characters without control characters,
//   each colour empty or "#" and 3, 4, 6 or 8 hex digits; at most kMaxLinks links between two
//   different existing dancers; at most kMaxPins pins, each of an existing dancer at a time strictly
//   inside (0, 1), no two pins placing one dancer at one time in different places; at most
//   kMaxFormations key formations of n points at strictly increasing times strictly inside (0, 1),
//   agreeing with every pin at their time; frames 1..kMaxIntermediateFrames; radius in
//   [kMinRadius, kMaxRadius]; spread 1..kMaxSpread; step in (0, 1]; maxPasses 0..kMaxPassCap;
//   tolerance finite and >= 0; DYNAMIC and SPIRAL need exactly 2 dancers, SAM exactly 3; stage width
//   and depth kMinStageSize..kMaxStageSize, scale kMinStageScale..kMaxStageScale, corner |x| <=
//   kMaxCorner; tempo kMinTempo..kMaxTempo bpm, counts 1..kMaxCounts, offset |s| <=
//   kMaxOffsetSeconds, audio name at most kMaxAudioNameBytes bytes; limits: spacing in (0,
//   kMaxSpacingMetres] m, speed in (0, kMaxSpeedMetresPerSecond] m/s, acceleration in (0,
//   kMaxAccelerationMetresPerSecondSquared] m/s^2.
//
// checkFrames(frames, radius) checks the input of a steadiness measurement (steadiness.h) the same
// way: 2..kMaxResultFrames frames (as many as a result can have: f + 2, and one more for each pin or
// key formation time, timeline.h) of 1..kMaxDancers points each, all the same size, coordinates as
// above, radius as above; times, when given (a result's), one per frame, finite, increasing strictly
// from 0 to 1. Paths are frames[k][i][j], times[k] and settings.radius.
//
// writtenLimit(x) is a limit as the messages write it, and the tool's usage with them: an integer
// below a million in digits (100000), any other number as the shortest decimal that reads back as
// it, its exponent without a plus sign or leading zeros (1e7, 1e-6, 0.5).
//
// None of these functions throws (the WebAssembly build calls them at its boundary).
#pragma once

#include "model/choreography.h"

#include <string>
#include <vector>

namespace samba {

constexpr int kMaxTitleCharacters = 200;
constexpr int kMaxDancers = 10000;
constexpr double kMaxCoordinate = 1e7;
constexpr int kMaxNameCharacters = 100;
constexpr int kMaxLinks = 100000;
constexpr int kMaxPins = 10000;
constexpr int kMaxFormations = 100;
constexpr int kMaxIntermediateFrames = 2000;
// Below kMinRadius r^2 nears the underflow range and the kernel of eq. 3 could divide 0 by 0; above
// kMaxRadius every dancer is a full-weight neighbour of every other, which a smaller radius gives.
constexpr double kMinRadius = 1e-6;
constexpr double kMaxRadius = 1e8;
constexpr int kMaxSpread = 2000;
constexpr int kMaxPassCap = 100000;
constexpr double kMinStageSize = 0.5;
constexpr double kMaxStageSize = 100000;
constexpr double kMinStageScale = 1e-6;
constexpr double kMaxStageScale = 1e6;
// The corner may lie a little beyond the places (a fitted stage has a margin).
constexpr double kMaxCorner = 2 * kMaxCoordinate;
constexpr double kMinTempo = 20;
constexpr double kMaxTempo = 400;
constexpr int kMaxCounts = 100000;
constexpr double kMaxOffsetSeconds = 86400;  // a day
constexpr int kMaxAudioNameBytes = 255;      // a file name's longest on common file systems
constexpr double kMaxSpacingMetres = 1000;
constexpr double kMaxSpeedMetresPerSecond = 100000;
constexpr double kMaxAccelerationMetresPerSecondSquared = 100000;
constexpr int kMaxResultFrames = kMaxIntermediateFrames + 2 + kMaxPins + kMaxFormations;

std::string checkChoreography(const Choreography& choreography);

std::string checkFrames(const std::vector<Formation>& frames, double radius,
                        const std::vector<double>& times = {});

std::string writtenLimit(double x);

}  // namespace samba
