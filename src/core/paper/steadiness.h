// SPDX-License-Identifier: MIT
// steadiness.h: the paper's steadiness error of a discretised choreography (section 2).
//
// Input: frames, m + 1 >= 2 formations of n points each (frame 0 the start, frame m the end), their
// times (increasing from 0 to 1; uniform, k / m, when not given), and the kernel radius r > 0. For
// every intermediate frame b (0 < b < m) and dancer i, Q is the LISAMA prediction of dancer i at frame
// b from frames a = b - 1 and c = b + 1 (weights from frame b, time u = (t_b - t_a) / (t_c - t_a)),
// and the error is the mean of |Q - P|^2 over those (m - 1) * n samples; 0 when there is no
// intermediate frame. threads: how many share the frames (0: as parallel.h threadsFor chooses for
// n (m + 1) samples); the same bits for any number.
#pragma once

#include "model/choreography.h"

#include <vector>

namespace samba {

double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius, int threads = 1);
// The same, keeping the predictions: predictions[b][i] is Q of dancer i at frame b (0 < b < m);
// frames 0 and m are left empty.
double steadinessError(const std::vector<Formation>& frames, const std::vector<double>& times,
                       double radius, std::vector<Formation>& predictions, int threads = 1);
double steadinessError(const std::vector<Formation>& frames, double radius);

}  // namespace samba
