// SPDX-License-Identifier: MIT
#include "tools/checks_json.h"

#include "model/json_writing.h"
#include "model/stage.h"

#include <nlohmann/json.hpp>

namespace samba {
namespace {

using nlohmann::ordered_json;
using namespace json_writing;

ordered_json speedJson(const Timing& timing, const SpeedWarning& w) {
  const double seconds = secondsPerTime(timing);
  return {{"dancer", w.dancer},
          {"speed", w.speed},
          {"perCount", w.metresPerCount},
          {"t", {w.t0, w.t1}},
          {"seconds", {w.t0 * seconds, w.t1 * seconds}},
          {"count", {1 + w.t0 * timing.counts, 1 + w.t1 * timing.counts}}};
}

ordered_json accelerationJson(const Timing& timing, const AccelerationWarning& w) {
  const double seconds = secondsPerTime(timing);
  return {{"dancer", w.dancer},
          {"acceleration", w.acceleration},
          {"t", {w.t0, w.t, w.t1}},
          {"seconds", {w.t0 * seconds, w.t * seconds, w.t1 * seconds}},
          {"count", {1 + w.t0 * timing.counts, 1 + w.t * timing.counts, 1 + w.t1 * timing.counts}}};
}

// A closest pair with its time in seconds and counts, or null where there is no pair.
ordered_json pairJson(const Timing& timing, const ClosestPair& pair) {
  if (!pair.found) return nullptr;
  return {{"dancers", {pair.a, pair.b}},
          {"distance", pair.distance},
          {"t", pair.t},
          {"seconds", pair.t * secondsPerTime(timing)},
          {"count", 1 + pair.t * timing.counts}};
}

ordered_json proofJson(const Choreography& c, const SeparationProof& proof) {
  static const char* const kHeld[] = {"start", "formation", "pins", "end"};
  ordered_json forbidding = ordered_json::array();
  for (const HeldTooClose& pair : proof.forbidding) {
    ordered_json entry = {{"dancers", {pair.a, pair.b}},
                          {"distance", pair.distance},
                          {"t", pair.t},
                          {"seconds", pair.t * secondsPerTime(c.timing)},
                          {"count", 1 + pair.t * c.timing.counts},
                          {"held", kHeld[static_cast<int>(pair.held)]}};
    if (pair.held == Held::Formation) entry["formation"] = pair.formation;
    forbidding.push_back(entry);
  }
  return {{"limit", c.limits.spacing},
          {"kept", proof.kept},
          {"margin", proof.closest.found ? ordered_json(proof.margin) : ordered_json(nullptr)},
          {"closest", pairJson(c.timing, proof.closest)},
          {"straight", pairJson(c.timing, proof.straight)},
          {"forbidding", forbidding}};
}

}  // namespace

std::string writeChecks(const Choreography& c, const DanceChecks& checks, const SeparationProof& proof) {
  const double seconds = secondsPerTime(c.timing);
  ordered_json j;
  j["limits"] = limitsJson(c.limits);
  j["units"] = {{"metresPerFileUnit", metresPerFileUnit(c.stage)}, {"secondsPerTime", seconds}};
  ordered_json spacing = ordered_json::array();
  for (const SpacingWarning& w : checks.spacing)
    spacing.push_back({{"dancers", {w.a, w.b}},
                       {"distance", w.distance},
                       {"t", w.t},
                       {"seconds", w.t * seconds},
                       {"count", 1 + w.t * c.timing.counts}});
  j["spacing"] = spacing;
  ordered_json speed = ordered_json::array();
  for (const SpeedWarning& w : checks.speed) speed.push_back(speedJson(c.timing, w));
  j["speed"] = speed;
  j["fastest"] = speedJson(c.timing, checks.fastest);
  ordered_json acceleration = ordered_json::array();
  for (const AccelerationWarning& w : checks.acceleration) acceleration.push_back(accelerationJson(c.timing, w));
  j["acceleration"] = acceleration;
  j["largestAcceleration"] = accelerationJson(c.timing, checks.largestAcceleration);
  ordered_json offStage = ordered_json::array();
  static const char* const kEdges[] = {"left", "right", "top", "bottom"};
  for (const OffStageWarning& w : checks.offStage)
    offStage.push_back({{"dancer", w.dancer},
                        {"distance", w.distance},
                        {"t", w.t},
                        {"seconds", w.t * seconds},
                        {"count", 1 + w.t * c.timing.counts},
                        {"at", pointJson(w.at)},
                        {"edge", kEdges[static_cast<int>(w.edge)]}});
  j["offStage"] = offStage;
  j["proof"] = proofJson(c, proof);
  return dump(j);
}

}  // namespace samba
