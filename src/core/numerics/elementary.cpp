// SPDX-License-Identifier: MIT
// elementary.cpp: the functions of elementary.h. Algorithms and coefficients are those of fdlibm
// (Sun Microsystems, 1993) as maintained in FreeBSD msun (e_exp.c, s_expm1.c, e_log.c, s_log1p.c,
// k_sin.c, k_cos.c, e_rem_pio2.c, s_atan.c, e_atan2.c, e_sinh.c, e_cosh.c); see those files for the
// error analyses. fdlibm's separate k == 0 formulas are folded into the general ones where they give
// the same bits. Where fdlibm rounds twice at the end (exp's last sum, atan2 in the left half plane,
// sinh and cosh) the sum is kept as a double-double and rounded once. pow is not fdlibm's: it uses a
// double-double log and exp's kernel.
//
// fdlibm's notice, which its terms require to be kept (LICENSE has e_exp.c's too):
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided that
//   this notice is preserved.
#include "numerics/elementary.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace samba::elementary {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint64_t bits(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

double fromBits(std::uint64_t u) {
    double x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

// fdlibm decides on the high 32 bits: sign, exponent and the top 20 mantissa bits.
std::int32_t high(double x) { return static_cast<std::int32_t>(bits(x) >> 32); }

double withHigh(double x, std::int32_t h) {
    return fromBits(std::uint64_t(std::uint32_t(h)) << 32 | (bits(x) & 0xffffffffu));
}

// x 2^k, the same bits as std::ldexp (both round the exact x 2^k once), without a library call
// where 2^k is a normal double (the calls were 3.5% of the instructions of a pass of the random crowd
// of 10,000).
double scaled(double x, int k) {
    if (k < -1022 || k > 1023) return std::ldexp(x, k);
    return x * fromBits(std::uint64_t(k + 1023) << 52);
}

// The exponent std::frexp gives x (x = m 2^e, 0.5 <= |m| < 1), read from the bits of a normal x.
int frexpExponent(double x) {
    const int field = static_cast<int>(bits(x) >> 52 & 0x7ff);
    if (field != 0 && field != 0x7ff) return field - 1022;
    int e;
    std::frexp(x, &e);
    return e;
}

// ln 2 = ln2Hi + ln2Lo; ln2Hi has 32 significant bits, so k * ln2Hi is exact for |k| < 2^21.
constexpr double ln2Hi = 6.93147180369123816490e-01;
constexpr double ln2Lo = 1.90821492927058770002e-10;
constexpr double invLn2 = 1.44269504088896338700e+00;

// Error-free transformations (Dekker), exact without FMA given round-to-nearest doubles.
struct DD {
    double hi, lo;
};

DD fastTwoSum(double a, double b) {  // |a| >= |b|
    const double s = a + b;
    return {s, b - (s - a)};
}

DD twoSum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}

DD twoProd(double a, double b) {
    const double p = a * b;
    const double ca = 134217729.0 * a, ah = ca - (ca - a), al = a - ah;
    const double cb = 134217729.0 * b, bh = cb - (cb - b), bl = b - bh;
    return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

// e^(x + tail) = (hi + lo) 2^k for x in [-745.2, 709.8] and |tail| < 1e-7 (as k ln2Lo): fdlibm's
// exp, with its final 1 + r + r c / (2 - c) left as a double-double.
struct ExpParts {
    double hi, lo;
    int k;
};

ExpParts expParts(double x, double tail) {
    constexpr double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
                     P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
                     P5 = 4.13813679705723846039e-08;
    // x = k ln2 + r, |r| <= ln2 / 2; r = hi - lo with the rounding of hi - lo kept apart.
    int k = 0;
    double hi = x, lo = 0.0;
    if (std::fabs(x) > 0.5 * ln2Hi) {
        k = static_cast<int>(invLn2 * x + (x < 0 ? -0.5 : 0.5));
        hi = x - k * ln2Hi;
        lo = k * ln2Lo;
    }
    lo -= tail;
    const double r = hi - lo, t = r * r;
    const double c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
    const DD one = fastTwoSum(1.0, hi);
    return {one.hi, one.lo + ((r * c) / (2.0 - c) - lo), k};
}

double expKernel(double x, double tail) {
    if (x != x) return x;
    // Just past the thresholds where e^x rounds to inf or 0, so that with a tail the scaling decides.
    if (x > 709.8) return kInf;
    if (x < -745.2) return 0.0;
    if (std::fabs(x) < 0x1p-28) return 1.0 + x;
    const ExpParts e = expParts(x, tail);
    return scaled(e.hi + e.lo, e.k);
}

// e^x as hi + lo for |x| < 22 (no overflow, so the scaling is exact).
DD expDD(double x) {
    const ExpParts e = expParts(x, 0.0);
    return {scaled(e.hi, e.k), scaled(e.lo, e.k)};
}

// log(x) for finite x > 0 as hi + lo, relative error about 2^-65: pow's y * log(x) reaches 745 in
// magnitude and needs its absolute error well below 2^-53.
DD logDD(double x) {
    int k = 0;
    if (x < 0x1p-1022) {
        x *= 0x1p54;
        k = -54;
    }
    const std::uint64_t u = bits(x);
    k += static_cast<int>(u >> 52) - 1023;
    double m = fromBits((u & 0x000fffffffffffffu) | 0x3ff0000000000000u);
    if (m > 1.4142135623730951) {
        m *= 0.5;
        ++k;
    }
    // log m = 2 atanh(s) = 2s + s^3 (2/3 + 2/5 s^2 + ...), s = f / (2 + f), |s| < 0.172.
    const double f = m - 1.0;
    const DD d = fastTwoSum(2.0, f);
    const double sh = f / d.hi;
    const DD p = twoProd(sh, d.hi);
    const double sl = (((f - p.hi) - p.lo) - sh * d.lo) / d.hi;
    const DD z = twoProd(sh, sh);
    double q = 2.0 / 29;
    for (int n = 27; n >= 5; n -= 2) q = 2.0 / n + z.hi * q;
    constexpr double twoThirdsLo = 3.700743415417188e-17;  // 2/3 - double(2.0 / 3)
    const DD poly = fastTwoSum(2.0 / 3, z.hi * q);
    const double polyLo = poly.lo + twoThirdsLo;
    const DD cube = twoProd(sh, z.hi);
    const double cubeLo = cube.lo + sh * z.lo;
    const DD tail = twoProd(cube.hi, poly.hi);
    const double tailLo = tail.lo + cube.hi * polyLo + cubeLo * poly.hi;
    const DD logm = fastTwoSum(2.0 * sh, tail.hi);
    const double logmLo = logm.lo + 2.0 * sl + tailLo + 2.0 * z.hi * sl;
    const DD sum = twoSum(k * ln2Hi, logm.hi);
    return fastTwoSum(sum.hi, sum.lo + logmLo + k * ln2Lo);
}

// sin and cos on [-pi/4, pi/4], argument x + y with |y| <= ulp(x) / 2.
double kernelSin(double x, double y, bool hasTail) {
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    const double z = x * x, w = z * z, v = z * x;
    const double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    if (!hasTail) return x + v * (S1 + z * r);
    return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

double kernelCos(double x, double y) {
    constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                     C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                     C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    const double z = x * x, w = z * z;
    const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    const double hz = 0.5 * z, one = 1.0 - hz;
    return one + (((1.0 - one) - hz) + (z * r - x * y));
}

// x = n pi/2 + y0 + y1 for finite x >= 0, |y0 + y1| <= pi/4 (slightly more after rounding); returns n
// mod 4. pi/2 = pio2_1 + pio2_2 + pio2_3 + pio2_3t, each of the first three with 33 bits.
int remPio2(double x, double& y0, double& y1) {
    constexpr double invPio2 = 6.36619772367581382433e-01;
    constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_1t = 6.07710050650619224932e-11;
    constexpr double pio2_2 = 6.07710050630396597660e-11, pio2_2t = 2.02226624879595063154e-21;
    constexpr double pio2_3 = 2.02226624871116645580e-21, pio2_3t = 8.47842766036889956997e-32;
    // Beyond 2^20 pi/2, fn * pio2_1 below would round. A coarser step instead removes multiples of 4
    // (so n is kept) with at most 20 significant bits, keeping fn * pio2_1 exact; ignoring pio2_2t
    // leaves an error of about 1e-21 x. (fdlibm switches to Payne-Hanek here.)
    while (x >= 0x1.921fb6p20) {
        const int e = frexpExponent(x * invPio2);
        const int drop = e - 20 > 2 ? e - 20 : 2;
        const double fn = scaled(std::floor(scaled(x * invPio2, -drop)), drop);
        x = (x - fn * pio2_1) - fn * pio2_1t;
    }
    const double fn = (x * invPio2 + 0x1.8p52) - 0x1.8p52;  // round to nearest integer
    double r = x - fn * pio2_1, w = fn * pio2_1t;
    y0 = r - w;
    // When r - w cancels, fn * pio2_1t lost bits that matter: redo with the next 33 bits of pi/2.
    const auto exponent = [](double v) { return static_cast<int>(bits(v) >> 52 & 0x7ff); };
    if (exponent(x) - exponent(y0) > 16) {
        double t = r;
        w = fn * pio2_2;
        r = t - w;
        w = fn * pio2_2t - ((t - r) - w);
        y0 = r - w;
        if (exponent(x) - exponent(y0) > 49) {
            t = r;
            w = fn * pio2_3;
            r = t - w;
            w = fn * pio2_3t - ((t - r) - w);
            y0 = r - w;
        }
    }
    y1 = (r - y0) - w;
    return static_cast<int>(fn) & 3;
}

// atan(x) as hi + lo for 0 <= x < 2^66: fdlibm's s_atan.c with its last sum left unrounded.
DD atanDD(double x) {
    constexpr double atanHi[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                                 9.82793723247329054082e-01, 1.57079632679489655800e+00};
    constexpr double atanLo[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                                 1.39033110312309984516e-17, 6.12323399573676603587e-17};
    constexpr double aT[] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01,
                             1.42857142725034663711e-01,  -1.11111104054623557880e-01,
                             9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                             6.66107313738753120669e-02,  -5.83357013379057348645e-02,
                             4.97687799461593236017e-02,  -3.65315727442169155270e-02,
                             1.62858201153657823623e-02};
    const std::int32_t ix = high(x);
    // Reduce to |x| < 7/16 around the nearest of atan(1/2), atan(1), atan(3/2), atan(inf).
    int id = -1;
    if (ix < 0x3fdc0000) {  // x < 7/16
        if (ix < 0x3e400000) return {x, 0.0};  // x < 2^-27
    } else {
        if (ix < 0x3ff30000) {      // x < 19/16
            if (ix < 0x3fe60000) {  // x < 11/16
                id = 0;
                x = (2.0 * x - 1.0) / (2.0 + x);
            } else {
                id = 1;
                x = (x - 1.0) / (x + 1.0);
            }
        } else if (ix < 0x40038000) {  // x < 39/16
            id = 2;
            x = (x - 1.5) / (1.0 + 1.5 * x);
        } else {
            id = 3;
            x = -1.0 / x;
        }
    }
    const double z = x * x, w = z * z;
    const double s1 = z * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
    const double s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
    const double corr = x * (s1 + s2);
    if (id < 0) return {x, -corr};
    const DD s = fastTwoSum(atanHi[id], x);
    return {s.hi, s.lo - (corr - atanLo[id])};
}

// e^x / 2 for x >= 22 as e^(x - ln2), which overflows only when the result does, instead of fdlibm's
// e^(x/2) e^(x/2) / 2 near overflow (three roundings). x - ln2Hi is exact for x < 2^21, and beyond
// the result is inf anyway.
double halfExp(double x) { return expKernel(x - ln2Hi, -ln2Lo); }

}  // namespace

double exp(double x) { return expKernel(x, 0.0); }

double expm1(double x) {
    constexpr double Q1 = -3.33333333333331316428e-02, Q2 = 1.58730158725481460165e-03,
                     Q3 = -7.93650757867487942473e-05, Q4 = 4.00821782732936239552e-06,
                     Q5 = -2.01099218183624371326e-07;
    const std::int32_t hx = high(x) & 0x7fffffff;
    const bool negative = high(x) < 0;
    if (hx >= 0x4043687a) {  // |x| >= 56 ln2
        if (x != x) return x;
        if (x > 7.09782712893383973096e+02) return kInf;
        if (negative) return -1.0;  // e^x < 2^-56 vanishes against -1
    }
    // x = k ln2 + r with r = hi - lo computed as x and its rounding error c.
    int k = 0;
    double c = 0.0;
    if (hx > 0x3fd62e42) {  // |x| > ln2 / 2
        k = static_cast<int>(invLn2 * x + (negative ? -0.5 : 0.5));
        const double hi = x - k * ln2Hi, lo = k * ln2Lo;
        x = hi - lo;
        c = (hi - x) - lo;
    } else if (hx < 0x3c900000) {  // |x| < 2^-54
        return x;
    }
    const double hfx = 0.5 * x, hxs = x * hfx;
    const double r1 = 1.0 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
    const double t = 3.0 - r1 * hfx;
    double e = hxs * ((r1 - t) / (6.0 - x * t));
    if (k == 0) return x - (x * e - hxs);
    e = (x * (e - c) - c) - hxs;
    if (k == -1) return 0.5 * (x - e) - 0.5;
    if (k == 1) return x < -0.25 ? -2.0 * (e - (x + 0.5)) : 1.0 + 2.0 * (x - e);
    if (k <= -2 || k > 56) return scaled(1.0 - (e - x), k) - 1.0;
    // Subtract 1 (as 2^-k before scaling) where it cancels least.
    const double twoMinusK = fromBits(std::uint64_t(0x3ff - k) << 52);
    if (k < 20) return scaled((1.0 - twoMinusK) - (e - x), k);
    return scaled((x - (e + twoMinusK)) + 1.0, k);
}

double log(double x) {
    constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01,
                     Lg3 = 2.857142874366239149e-01, Lg4 = 2.222219843214978396e-01,
                     Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                     Lg7 = 1.479819860511658591e-01;
    std::int32_t hx = high(x);
    int k = 0;
    if (hx < 0x00100000) {  // subnormal, zero or negative
        if ((bits(x) & 0x7fffffffffffffffu) == 0) return -kInf;
        if (hx < 0) return kNaN;
        k = -54;
        x *= 0x1p54;
        hx = high(x);
    }
    if (hx >= 0x7ff00000) return x + x;
    k += (hx >> 20) - 1023;
    hx &= 0x000fffff;
    const std::int32_t i = (hx + 0x95f64) & 0x100000;
    x = withHigh(x, hx | (i ^ 0x3ff00000));  // x or x / 2, in [sqrt(2)/2, sqrt(2))
    k += i >> 20;
    const double f = x - 1.0, dk = k;
    if ((0x000fffff & (2 + hx)) < 3) {  // |f| < 2^-20
        if (f == 0.0) return dk * ln2Hi + dk * ln2Lo;
        const double R = f * f * (0.5 - 0.33333333333333333 * f);
        return dk * ln2Hi - ((R - dk * ln2Lo) - f);
    }
    // log(1 + f) = 2s + s R(s^2), s = f / (2 + f).
    const double s = f / (2.0 + f), z = s * s, w = z * z;
    const double R = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7))) + w * (Lg2 + w * (Lg4 + w * Lg6));
    if (((hx - 0x6147a) | (0x6b851 - hx)) > 0) {  // f beyond about +-0.38: f^2/2 split is more accurate
        const double hfsq = 0.5 * f * f;
        return dk * ln2Hi - ((hfsq - (s * (hfsq + R) + dk * ln2Lo)) - f);
    }
    return dk * ln2Hi - ((s * (f - R) - dk * ln2Lo) - f);
}

double log1p(double x) {
    constexpr double Lp1 = 6.666666666666735130e-01, Lp2 = 3.999999999940941908e-01,
                     Lp3 = 2.857142874366239149e-01, Lp4 = 2.222219843214978396e-01,
                     Lp5 = 1.818357216161805012e-01, Lp6 = 1.531383769920937332e-01,
                     Lp7 = 1.479819860511658591e-01;
    const std::int32_t hx = high(x), ax = hx & 0x7fffffff;
    int k = 1;
    double f = 0.0, c = 0.0;  // 1 + x = 2^k (1 + f) + c
    std::int32_t hu = 0;
    if (hx < 0x3fda827a) {  // 1 + x < sqrt(2)
        if (ax >= 0x3ff00000) return x == -1.0 ? -kInf : kNaN;  // x <= -1
        if (ax < 0x3e200000) return ax < 0x3c900000 ? x : x - x * x * 0.5;  // |x| < 2^-29
        if (hx > 0 || hx <= std::int32_t(0xbfd2bec4)) {  // sqrt(2)/2 <= 1 + x: no reduction
            k = 0;
            f = x;
            hu = 1;
        }
    }
    if (hx >= 0x7ff00000) return x + x;
    if (k != 0) {
        double u;
        if (hx < 0x43400000) {  // x < 2^53: keep the rounding error of 1 + x in c
            u = 1.0 + x;
            hu = high(u);
            k = (hu >> 20) - 1023;
            c = (k > 0 ? 1.0 - (u - x) : x - (u - 1.0)) / u;
        } else {
            u = x;
            hu = high(u);
            k = (hu >> 20) - 1023;
        }
        hu &= 0x000fffff;
        if (hu < 0x6a09e) {
            u = withHigh(u, hu | 0x3ff00000);  // u in [1, sqrt(2))
        } else {
            ++k;
            u = withHigh(u, hu | 0x3fe00000);  // u in [sqrt(2)/2, 1)
            hu = (0x00100000 - hu) >> 2;
        }
        f = u - 1.0;
    }
    const double hfsq = 0.5 * f * f, dk = k;
    if (hu == 0) {  // |f| < 2^-20
        if (f == 0.0) return dk * ln2Hi + (c + dk * ln2Lo);
        const double R = hfsq * (1.0 - 0.66666666666666666 * f);
        return dk * ln2Hi - ((R - (dk * ln2Lo + c)) - f);
    }
    const double s = f / (2.0 + f), z = s * s;
    const double R =
        z * (Lp1 + z * (Lp2 + z * (Lp3 + z * (Lp4 + z * (Lp5 + z * (Lp6 + z * Lp7))))));
    return dk * ln2Hi - ((hfsq - (s * (hfsq + R) + (dk * ln2Lo + c))) - f);
}

double sin(double x) {
    const std::int32_t ix = high(x) & 0x7fffffff;
    if (ix <= 0x3fe921fb) {                   // |x| <~ pi/4
        if (ix < 0x3e500000) return x;        // |x| < 2^-26, keeps -0
        return kernelSin(x, 0.0, false);
    }
    if (ix >= 0x7ff00000) return x - x;  // inf or NaN
    double y0, y1;
    const int n = remPio2(std::fabs(x), y0, y1);
    const double r = n == 0   ? kernelSin(y0, y1, true)
                     : n == 1 ? kernelCos(y0, y1)
                     : n == 2 ? -kernelSin(y0, y1, true)
                              : -kernelCos(y0, y1);
    return x < 0 ? -r : r;
}

double cos(double x) {
    const std::int32_t ix = high(x) & 0x7fffffff;
    if (ix <= 0x3fe921fb) return kernelCos(x, 0.0);
    if (ix >= 0x7ff00000) return x - x;
    double y0, y1;
    const int n = remPio2(std::fabs(x), y0, y1);
    return n == 0   ? kernelCos(y0, y1)
           : n == 1 ? -kernelSin(y0, y1, true)
           : n == 2 ? -kernelCos(y0, y1)
                    : kernelSin(y0, y1, true);
}

double atan2(double y, double x) {
    constexpr double pi = 3.1415926535897931160e+00, piLo = 1.2246467991473531772e-16;
    constexpr double piO2 = 1.5707963267948965580e+00, piO4 = 7.8539816339744827900e-01;
    if (x != x || y != y) return x + y;
    const bool yNeg = std::signbit(y), xNeg = std::signbit(x);
    if (y == 0.0) return xNeg ? (yNeg ? -pi : pi) : y;
    if (x == 0.0) return yNeg ? -piO2 : piO2;
    if (std::fabs(x) == kInf) {
        if (std::fabs(y) == kInf) {
            const double r = xNeg ? 3.0 * piO4 : piO4;
            return yNeg ? -r : r;
        }
        const double r = xNeg ? pi : 0.0;
        return yNeg ? -r : r;
    }
    if (std::fabs(y) == kInf) return yNeg ? -piO2 : piO2;
    // Within 2^-60 of an axis atan(y / x) is pi/2 or 0 (and y / x could overflow or underflow).
    const int k = ((high(y) & 0x7fffffff) - (high(x) & 0x7fffffff)) >> 20;
    if (k > 60) return yNeg ? -(piO2 + 0.5 * piLo) : piO2 + 0.5 * piLo;
    DD z{0.0, 0.0};
    if (k >= -60) {
        // Add the rounding error of y / x to first order: alone it costs half an ulp. Scaling by a
        // power of 2 keeps both normal (|k| <= 60) so that the remainder ys - q xs is exact.
        const int e = frexpExponent(x);
        const double xs = scaled(std::fabs(x), -e), ys = scaled(std::fabs(y), -e);
        const double q = ys / xs;
        const DD p = twoProd(q, xs);
        z = atanDD(q);
        z.lo += (((ys - p.hi) - p.lo) / xs) / (1.0 + q * q);
    } else if (!xNeg) {
        z = atanDD(std::fabs(y / x));
    }
    // Round once, also in the left half plane where the result is pi - z.
    double r = z.hi + z.lo;
    if (xNeg) {
        const DD d = fastTwoSum(pi, -z.hi);
        r = d.hi + (d.lo + (piLo - z.lo));
    }
    return yNeg ? -r : r;
}

double sinh(double x) {
    const std::int32_t ix = high(x) & 0x7fffffff;
    if (ix >= 0x7ff00000) return x + x;
    if (ix < 0x3e300000) return x;  // |x| < 2^-28
    const double ax = std::fabs(x);
    double r;
    if (ix < 0x3ff00000) {  // |x| < 1: Taylor series to x^21 / 21!, below 2^-60 x
        const double z = x * x;
        double q = 0.0;  // 1/3! + z/5! + ...
        for (int n = 10; n >= 1; --n) q = (1.0 + z * q) / ((2.0 * n) * (2.0 * n + 1.0));
        return x + x * (z * q);
    }
    if (ix < 0x40360000) {  // |x| < 22: (e^x - e^-x) / 2 with a single rounding
        const DD p = expDD(ax), m = expDD(-ax), d = fastTwoSum(p.hi, -m.hi);
        r = 0.5 * (d.hi + (d.lo + (p.lo - m.lo)));
    } else {
        r = halfExp(ax);
    }
    return x < 0 ? -r : r;
}

double cosh(double x) {
    const std::int32_t ix = high(x) & 0x7fffffff;
    if (ix >= 0x7ff00000) return x * x;
    const double ax = std::fabs(x);
    if (ix < 0x40360000) {  // |x| < 22: (e^x + e^-x) / 2 with a single rounding
        const DD p = expDD(ax), m = expDD(-ax), s = fastTwoSum(p.hi, m.hi);
        return 0.5 * (s.hi + (s.lo + (p.lo + m.lo)));
    }
    return halfExp(ax);  // e^-|x| is below half an ulp
}

double pow(double x, double y) {
    if (y == 0.0 || x == 1.0) return 1.0;  // also for NaN, as std::pow
    if (x != x || y != y) return x + y;
    if (x < 0.0) return kNaN;
    if (x == 0.0 || x == kInf) return (y > 0) == (x > 0) ? kInf : 0.0;
    const DD l = logDD(x);
    const double t = y * l.hi;
    // Far beyond exp's overflow and underflow thresholds; also keeps twoProd's splitting finite.
    if (!(std::fabs(t) < 2048.0)) return t > 0 ? kInf : 0.0;
    const DD p = twoProd(y, l.hi);
    return expKernel(p.hi, p.lo + y * l.lo);
}

}  // namespace samba::elementary
