// SPDX-License-Identifier: MIT
// elementary.h: exp, expm1, log, log1p, sin, cos, atan2, sinh, cosh and pow computed with + - * /,
// comparisons and bit manipulation only (all IEEE-exact or correctly rounded everywhere), so that the
// solver's results are bit for bit the same natively (glibc) and in every browser (Emscripten's musl
// libm): the platforms' own libm functions differ in the last bit.
//
// Algorithms and coefficients follow fdlibm / FreeBSD msun. Accuracy: within about 1 ulp of the
// true value, as fdlibm (tests/native/numerics/test_elementary.cpp measures it against the C
// library):
//   - sin, cos: Cody-Waite reduction by pi/2, accurate for |x| < 2^20 * pi/2 (about 1.6e6). Beyond,
//     a coarser reduction keeps the result finite and in [-1, 1], with an absolute error growing
//     like |x| * 1e-21 (the solver only calls them with |x| < 100).
//   - pow(x, y) is exp(y * log(x)) with log(x) and the product carried in double-double, so the error
//     is that of exp. Domain x >= 0 (+0 and -0 both act as +0); x < 0 gives NaN, even for integer y.
// Special values behave as the standard functions: NaN in -> NaN out, exp overflow -> +inf, underflow
// -> 0, log(0) = -inf, log(x < 0) = NaN, sin/cos(inf) = NaN.
//
// Determinism needs IEEE double evaluation without contraction: compile with -ffp-contract=off
// (g++ ignores #pragma STDC FP_CONTRACT) and without -ffast-math; no long double or x87 is used.
#pragma once

namespace samba::elementary {

double exp(double x);
double expm1(double x);
double log(double x);
double log1p(double x);
double sin(double x);
double cos(double x);
double atan2(double y, double x);
double sinh(double x);
double cosh(double x);
double pow(double x, double y);

}  // namespace samba::elementary
