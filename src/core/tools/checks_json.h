// SPDX-License-Identifier: MIT
// checks_json.h: the text `samba-choreo check` prints and the page reads (no I/O).
//
// writeChecks(c, checks, proof) writes the spacing, speed and acceleration checks of c's result
// (checks.h), with each time also in seconds and counts of c.timing (count 1 + t * counts):
//   {"limits": {"spacing": 0.75, "speed": 3, "acceleration": 4},
//    "units": {"metresPerFileUnit": 0.02, "secondsPerTime": 4}  (stage.h),
//    "spacing": [{"dancers": [a, b], "distance": m, "t": t, "seconds": s, "count": k}, ...],
//    "speed": [{"dancer": i, "speed": m/s, "perCount": m, "t": [t0, t1], "seconds": [s0, s1],
//               "count": [k0, k1]}, ...],
//    "fastest": one speed entry (the fastest dancer of all),
//    "acceleration": [{"dancer": i, "acceleration": m/s^2, "t": [t0, t, t1], "seconds": [s0, s, s1],
//                      "count": [k0, k, k1]}, ...]  (the frame t between the steps from t0 and to t1),
//    "largestAcceleration": one acceleration entry (the largest of all),
//    "offStage": [{"dancer": i, "distance": m, "t": t, "seconds": s, "count": k, "at": [x, y],
//                  "edge": "left" | "right" | "top" | "bottom"}, ...],
//    "proof": {"limit": m, "kept": true | false, "margin": m (closest distance - limit; null
//              without a pair), "closest": pair, "straight": pair (straight lines' closest),
//              "forbidding": [{pair, "held": "start" | "formation" | "pins" | "end",
//                              "formation": k (for a key formation)}, ...]}}
//   with pair {"dancers": [a, b], "distance": m, "t": t, "seconds": s, "count": k}, or null with
//   fewer than two dancers (proof.h).
#pragma once

#include "model/choreography.h"
#include "tools/checks.h"
#include "tools/proof.h"

#include <string>

namespace samba {

std::string writeChecks(const Choreography& choreography, const DanceChecks& checks, const SeparationProof& proof);

}  // namespace samba
