// SPDX-License-Identifier: MIT
// choreography_json.h: reads and writes the SAMBA file format (JSON text, in memory, no I/O).
//
// parseChoreography(text) reads a choreography:
//   { "format": "samba", "version": 1, "title": "Spring show",
//     "start": [[x, y], ...], "end": [[x, y], ...],
//     "dancers": [{"name": "Ana", "color": "#d33", "straight": false}, ...],
//     "links": [[0, 1], [1, 2]],
//     "pins": [{"dancer": 0, "t": 0.5, "at": [x, y]}],
//     "formations": [{"t": 0.4, "at": [[x, y], ...]}],
//     "settings": {"motion": "samba", "frames": 30, "radius": 150, "solver": "steady", "apart": false,
//                  "spread": 8, "schedule": "halving", "step": 0.5, "maxPasses": 1000, "tolerance": 1e-6},
//     "stage": {"width": 12, "depth": 8, "unit": "m", "audience": "bottom", "scale": 50,
//               "corner": [0, 0], "hashes": "college"},
//     "timing": {"tempo": 120, "counts": 8, "offset": 0, "audio": ""},
//     "limits": {"spacing": 0.75, "speed": 3, "acceleration": 4} }
// Only `start` and `end` are required. Defaults: no title, no dancer names or colours and no dancer
// kept straight (`dancers` stays empty),
// links a chain in dancer order (0-1, 1-2, ...; written out explicitly into `value.links`), no pins,
// no key formations, the Settings, Timing and Limits defaults of choreography.h, and without `stage`
// the stage that fits the places (fittedStage, stage.h); a partial stage takes the Stage defaults
// for the fields it lacks. unit is m or ft; audience one of bottom, top, left, right, none; hashes
// one of college, high-school, pro. motion is one of linear, dynamic,
// spiral, sam, lisama, samba; solver one of steady, paper; schedule one of halving, fixed. Integers may be written as integral
// numbers (30 or 30.0 or 3e1). The fields a result adds (frames, times, passes, error, history) are ignored,
// so a result reads back as its choreography; any other unknown field is refused, to catch typos.
// On success `error` is ""; otherwise `value` is unspecified and `error` is one line naming the JSON
// path and the problem: inputOverLimit() (`input is over` kMaxInputBytes in MiB), `malformed JSON at byte 12: ...` (nlohmann's
// position and message), `settings.frames: must be an integer`, `start[2]: must be [x, y]`,
// `format: must be "samba"`, `version: unsupported version 3`, `settings.motion: unknown motion
// "fast" ...`, or a message of checkChoreography (validation.h), which every parsed value passes.
// Every message is valid UTF-8 with no control character (printable.h): bytes of the input that are
// not UTF-8, quoted by the parser, come out as \xNN.
//
// A text of kStreamedInputBytes or more is read by parseChoreographyStreamed, without a JSON tree
// of the whole input (the places go straight from the parser's events into formations; a piece of
// 10,000 dancers is read several times faster), a smaller one by parseChoreographyTree; the two
// give the same value and the same message for every input.
//
// The limits that bound memory are checked while the text is parsed, so an input beyond them is
// refused before it is held: more than kMaxDancers dancers (`start: at most` so many `dancers`), points
// in `end` or a key formation, or `dancers` entries, kMaxLinks links, kMaxPins pins or
// kMaxFormations key formations (validation.h); an unknown top-level field at its name; nesting
// deeper, or more values, than a legitimate file holds (json_reading.cpp).
// The fields a result adds are skipped unbuilt.
//
// parseFrames(text) reads the input of a steadiness measurement: {"frames": [formation, ...],
// "times": [t, ...], "settings": {"radius": r}} with times (each frame's, as a result gives them;
// without, `times` is filled with the uniform k / (m - 1), motions.h), settings and radius optional
// (radius 150); other fields (skipped unbuilt), and other settings, are ignored so that a result file can be
// measured as it is. Checked with checkFrames; more than kMaxResultFrames frames or kMaxDancers points in a frame
// are refused while parsing.
//
// writeChoreography(c) writes every field of the format (dancers written as n entries, empty names
// and colours when c.dancers is empty; `straight` only for a dancer kept straight). writeResult(c, r)
// writes c's fields followed by `frames` (f + 2 arrays of n [x, y]), `passes`, `error` and
// `history`. Numbers are written as the shortest text that reads back to the same double, so
// write-then-parse gives the same bits. The writers do not check their input: a non-finite number would be written as null, and is a bug of the caller.
#pragma once

#include "model/choreography.h"

#include <cstddef>
#include <string>
#include <vector>

namespace samba {

constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;
// The message of an input longer than kMaxInputBytes.
std::string inputOverLimit();

struct ParsedChoreography {
  Choreography value;
  std::string error;  // "" on success
};

struct ParsedFrames {
  std::vector<Formation> frames;
  std::vector<double> times;  // one per frame
  double radius = 150;
  std::string error;  // "" on success
};

// About 600 dancers' start and end.
constexpr std::size_t kStreamedInputBytes = std::size_t{64} << 10;

ParsedChoreography parseChoreography(const std::string& text);

// The two readers parseChoreography chooses between, by the size of the text.
ParsedChoreography parseChoreographyTree(const std::string& text);
ParsedChoreography parseChoreographyStreamed(const std::string& text);

ParsedFrames parseFrames(const std::string& text);

std::string writeChoreography(const Choreography& choreography);

std::string writeResult(const Choreography& choreography, const Result& result);

}  // namespace samba
