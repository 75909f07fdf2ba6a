// SPDX-License-Identifier: MIT
// stage.h: the real floor under a choreography's numbers (Stage and Timing of choreography.h).
//
// fittedStage(c) is the stage a file without `stage` opens on: in metres, 50 file units to the
// metre (so the 800 x 500 units the app used to show are 16 x 10 m), audience at the bottom, just
// big enough to hold every place of c (start, end, key formations, pins) with at least a metre
// to spare on each side, its corner and size in whole metres, at least 2 x 2 m and at most
// kMaxStageSize m a side. c's coordinates must be finite (validation.h).
//
// metresPerUnit(unit) is 1 for a metre and 0.3048 for a foot; metresPerFileUnit(stage) how many
// metres one file unit is. secondsPerTime(timing) is how many seconds the time from 0 to 1 lasts:
// counts * 60 / tempo.
#pragma once

#include "model/choreography.h"

namespace samba {

constexpr double kFittedScale = 50;

Stage fittedStage(const Choreography& choreography);

inline double metresPerUnit(Unit unit) { return unit == Unit::Foot ? 0.3048 : 1.0; }

inline double metresPerFileUnit(const Stage& stage) { return metresPerUnit(stage.unit) / stage.scale; }

inline double secondsPerTime(const Timing& timing) { return timing.counts * 60.0 / timing.tempo; }

}  // namespace samba
