// SPDX-License-Identifier: MIT
// motions.h: the closed-form motions of the paper's sections 1 and 2.
//
// Each takes the start and end formations (n points each) and the frame times (increasing, 0 first
// and 1 last; uniformTimes(f) gives f intermediate frames at k / (f + 1)), and returns one formation
// per time, the first equal to start and the last equal to end, bit for bit.
// - linearMotion: every dancer at constant velocity, (1 - t) start + t end (eq. 1); any n.
// - dynamicMotion: two dancers; the midpoint moves linearly, the distance varies linearly, and the
//   turn of the pair takes the shortest way with constant angular momentum (angle rate ~ 1 / d^2).
// - spiralMotion: two dancers; the steady power of the similarity that maps the start pair to the end
//   pair: a logarithmic spiral about its fixed point (a circular arc when the distance is unchanged).
// - samMotion: three dancers; SAM, A^t B with B, C the affinities of the start and end triangles and
//   A = C B^-1 (section 2).
// Where a motion is undefined (a pair that starts or ends on one spot for SPIRAL, a collinear start
// triangle or an A with no real power for SAM) the dancers follow SAMBA's first pass instead
// (lisama.h), which handles those cases.
#pragma once

#include "model/choreography.h"
#include "solver/continuous_prediction.h"

#include <vector>

namespace samba {

using Times = std::vector<double>;

// 0, 1 / (f + 1), ..., 1.
Times uniformTimes(int frames);

std::vector<Formation> linearMotion(const Formation& start, const Formation& end, const Times& times);
std::vector<Formation> dynamicMotion(const Formation& start, const Formation& end, const Times& times);
std::vector<Formation> spiralMotion(const Formation& start, const Formation& end, const Times& times,
                                    double radius);
std::vector<Formation> samMotion(const Formation& start, const Formation& end, const Times& times,
                                 double radius);

// SAMBA's first pass (section 5): every dancer follows the LISAMA of its own start and end, with
// kernel weights averaged over the two, predicted as `prediction` asks (lisama.h).
std::vector<Formation> firstPassMotion(const Formation& start, const Formation& end,
                                       const Times& times, double radius,
                                       Prediction prediction = Prediction::Continuous);

}  // namespace samba
