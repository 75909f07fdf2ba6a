// SPDX-License-Identifier: MIT
// smooth_step.h: the C1 step with which the solver's bands and gates blend one behaviour into
// another: 0 at x <= 0, 1 at x >= 1, 3 x^2 - 2 x^3 between (slope 0 at both ends).
#pragma once

namespace samba {

inline double smoothStep(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x); }

}  // namespace samba
