// SPDX-License-Identifier: MIT
// Tests of samba::elementary against the C library (glibc, within about half an ulp) and, for a
// fractional error, against its long double functions (11 more bits on x86-64).
#include "core/numerics/elementary.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace el = samba::elementary;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kQuietNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kPio2 = 1.5707963267948966;

// Doubles in the order of the reals, as integers: neighbouring doubles differ by 1, -0 == +0.
std::int64_t ordered(double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
}

// Distance in ulps; 0 for two NaNs, huge for one.
std::uint64_t ulps(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : ~0ull;
    const std::int64_t ia = ordered(a), ib = ordered(b);
    return ia > ib ? std::uint64_t(ia) - std::uint64_t(ib) : std::uint64_t(ib) - std::uint64_t(ia);
}

// |got - exact| in units of the ulp of exact rounded to double.
double ulpError(double got, long double exact) {
    const double e = std::fabs(static_cast<double>(exact));
    if (!std::isfinite(e)) return got == static_cast<double>(exact) ? 0.0 : kInf;
    const double ulp = e < 0x1p-1021 ? kTiny : std::nextafter(e, kInf) - e;
    return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

bool same(double a, double b) {  // bit for bit, any NaN equal to any NaN
    return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

struct Stats {
    std::uint64_t maxUlps = 0;  // against std::, integer ulps
    double maxError = 0;        // against long double, fractional ulps
    double worstArg = 0, worstArg2 = 0, worstErrArg = 0, worstErrArg2 = 0;
    long count = 0;
    void add(double got, double libm, long double exact, double a, double b = 0) {
        const std::uint64_t u = ulps(got, libm);
        if (u > maxUlps) {
            maxUlps = u;
            worstArg = a;
            worstArg2 = b;
        }
        if (!std::isnan(got) || !std::isnan(libm)) {
            const double e = ulpError(got, exact);
            if (e > maxError) {
                maxError = e;
                worstErrArg = a;
                worstErrArg2 = b;
            }
        }
        ++count;
    }
};

// glibc's sinh and cosh are fdlibm's (e^(x/2) e^(x/2) / 2 near overflow) and reach 2 ulp, so for
// them the long double comparison is the one that matters.
void report(const std::string& name, const Stats& s, std::uint64_t maxUlpsVsStd = 1) {
    MESSAGE(name << ": " << s.count << " arguments, max " << s.maxUlps << " ulp vs std (at "
                  << s.worstArg << ", " << s.worstArg2 << "), max " << s.maxError
                  << " ulp vs long double (at " << s.worstErrArg << ", " << s.worstErrArg2 << ")");
    CHECK(s.maxUlps <= maxUlpsVsStd);
    CHECK(s.maxError < 1.0);
}

std::mt19937_64 rng(20240611);

double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

// +-2^e for e uniform in [lo, hi): spreads arguments over magnitudes.
double logUniform(double lo, double hi, bool bothSigns) {
    const double x = std::exp2(uniform(lo, hi));
    return bothSigns && (rng() & 1) ? -x : x;
}

template <class F, class G, class H>
Stats sweep1(const std::vector<double>& args, F ours, G libm, H exact) {
    Stats s;
    for (double x : args) s.add(ours(x), libm(x), exact(static_cast<long double>(x)), x);
    return s;
}

template <class Gen>
std::vector<double> draw(int n, Gen gen) {
    std::vector<double> v(n);
    for (double& x : v) x = gen();
    return v;
}

void append(std::vector<double>& v, std::initializer_list<double> xs) { v.insert(v.end(), xs); }

// The double nearest each of x and its neighbours within k ulps.
void appendAround(std::vector<double>& v, double x, int k) {
    double lo = x, hi = x;
    v.push_back(x);
    for (int i = 0; i < k; ++i) {
        lo = std::nextafter(lo, -kInf);
        hi = std::nextafter(hi, kInf);
        v.push_back(lo);
        v.push_back(hi);
    }
}

}  // namespace

TEST_CASE("elementary: special values match the standard functions bit for bit") {
    const double specials[] = {0.0, -0.0, kTiny, -kTiny, 1.0, -1.0, kMax, -kMax, kInf, -kInf, kQuietNaN};
    for (double x : specials) {
        if (std::fabs(x) == 1.0) continue;  // not special for these (exp(1) is 1 ulp off)
        CHECK(same(el::exp(x), std::exp(x)));
        CHECK(same(el::expm1(x), std::expm1(x)));
        CHECK(same(el::log(x), std::log(x)));
        CHECK(same(el::log1p(x), std::log1p(x)));
        if (std::fabs(x) != kMax) {  // past the accurate reduction range
            CHECK(same(el::sin(x), std::sin(x)));
            CHECK(same(el::cos(x), std::cos(x)));
        }
        CHECK(same(el::sinh(x), std::sinh(x)));
        CHECK(same(el::cosh(x), std::cosh(x)));
    }
    for (double x : specials) {
        for (double y : specials) {
            INFO("atan2(" << y << ", " << x << ")");
            CHECK(same(el::atan2(y, x), std::atan2(y, x)));
            if (!(x < 0) && !std::signbit(x)) {
                INFO("pow(" << x << ", " << y << ")");
                CHECK(same(el::pow(x, y), std::pow(x, y)));
            }
        }
    }
    CHECK(el::exp(709.8) == kInf);
    CHECK(el::exp(-745.2) == 0.0);
    CHECK(el::exp(-745.1) == kTiny);
    CHECK(el::log(-1e-300) != el::log(-1e-300));
    CHECK(el::log1p(-1.0) == -kInf);
    CHECK(std::isnan(el::log1p(-1.5)));
    CHECK(std::isnan(el::pow(-2.0, 2.0)));
    CHECK(el::pow(-0.0, -1.0) == kInf);  // -0 acts as +0
    CHECK(el::sinh(711.0) == kInf);
    CHECK(el::sinh(-711.0) == -kInf);
    CHECK(el::cosh(-711.0) == kInf);
    CHECK(el::pow(2.0, 1024.0) == kInf);
    CHECK(el::pow(2.0, -1075.0) == 0.0);
    CHECK(el::pow(2.0, -1074.0) == kTiny);
    CHECK(el::pow(10.0, 308.0) == 1e308);
}

TEST_CASE("elementary: exp, expm1") {
    std::vector<double> args = draw(200000, [] { return uniform(-745.2, 709.8); });
    const std::vector<double> small = draw(100000, [] { return logUniform(-60, 3, true); });
    args.insert(args.end(), small.begin(), small.end());
    for (double t : {7.09782712893383973096e+02, -7.45133219101941108420e+02, -708.39641853226408,
                     0.5 * 0.6931471805599453, 1.5 * 0.6931471805599453, 0x1p-28, -0x1p-28})
        appendAround(args, t, 20);
    for (int k = -1074; k <= 1023; ++k) appendAround(args, k * 0.6931471805599453, 1);
    report("exp", sweep1(args, el::exp, [](double x) { return std::exp(x); },
                         [](long double x) { return std::exp(x); }));

    std::vector<double> m1 = draw(200000, [] { return uniform(-40.0, 709.7); });
    const std::vector<double> m1small = draw(200000, [] { return logUniform(-60, 3, true); });
    m1.insert(m1.end(), m1small.begin(), m1small.end());
    for (double t : {7.09782712893383973096e+02, 56 * 0.6931471805599453, -56 * 0.6931471805599453,
                     0.5 * 0.6931471805599453, -0.5 * 0.6931471805599453, 0x1p-54, -0x1p-54, -0.25})
        appendAround(m1, t, 20);
    for (int k = -60; k <= 1023; ++k) appendAround(m1, k * 0.6931471805599453, 1);
    report("expm1", sweep1(m1, el::expm1, [](double x) { return std::expm1(x); },
                           [](long double x) { return std::expm1(x); }));
}

TEST_CASE("elementary: expm1 for small arguments against a long double series") {
    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
        const double x = logUniform(-60, -10, true);
        const long double lx = x;
        long double term = lx, sum = 0;
        for (int n = 2; n < 12; ++n) {
            sum += term;
            term *= lx / n;
        }
        const double e = ulpError(el::expm1(x), sum);
        if (e > worst) worst = e;
    }
    MESSAGE("expm1 |x| < 2^-10: max " << worst << " ulp vs the series");
    CHECK(worst < 0.6);
}

TEST_CASE("elementary: log, log1p") {
    std::vector<double> args = draw(200000, [] {
        // Any positive double, subnormals included: uniform bit patterns.
        std::uint64_t u = rng() % 0x7ff0000000000000ull;
        double x;
        std::memcpy(&x, &u, sizeof x);
        return x;
    });
    const std::vector<double> near1 = draw(100000, [] { return 1.0 + logUniform(-52, -1, true); });
    args.insert(args.end(), near1.begin(), near1.end());
    for (double t : {1.0, 0.7071067811865476, 1.4142135623730951, 2.0, 0.5, kTiny, 0x1p-1022, kMax})
        appendAround(args, t, 30);
    report("log", sweep1(args, el::log, [](double x) { return std::log(x); },
                         [](long double x) { return std::log(x); }));

    std::vector<double> p = draw(100000, [] { return logUniform(-60, 1000, false); });
    const std::vector<double> p0 = draw(100000, [] { return logUniform(-60, 0, true); });
    const std::vector<double> pm1 = draw(100000, [] { return -1.0 + logUniform(-53, -1, false); });
    p.insert(p.end(), p0.begin(), p0.end());
    p.insert(p.end(), pm1.begin(), pm1.end());
    for (double t : {0.0, 0x1p-29, -0x1p-29, 0x1p-54, 0.41421356237309503, -0.2928932188134524, 0x1p53,
                     std::nextafter(-1.0, 0.0), 1.0})
        appendAround(p, t, 30);
    report("log1p", sweep1(p, el::log1p, [](double x) { return std::log1p(x); },
                           [](long double x) { return std::log1p(x); }));
}

TEST_CASE("elementary: sin, cos") {
    std::vector<double> args = draw(300000, [] { return uniform(-100.0, 100.0); });
    const std::vector<double> wide = draw(100000, [] { return uniform(-1e5, 1e5); });
    const std::vector<double> small = draw(50000, [] { return logUniform(-40, 0, true); });
    args.insert(args.end(), wide.begin(), wide.end());
    args.insert(args.end(), small.begin(), small.end());
    // Near multiples of pi/2, where the reduction cancels most (the results are tiny there).
    for (int k = -2000; k <= 2000; ++k) appendAround(args, k * kPio2, 3);
    for (int k = 2000; k < 1000000; k = k * 11 / 10) {
        appendAround(args, k * kPio2, 2);
        appendAround(args, -k * kPio2, 2);
    }
    append(args, {0x1p-26, -0x1p-26, 0.7853981633974483, -0.7853981633974483, 0x1p20, 1.6e6});
    report("sin", sweep1(args, el::sin, [](double x) { return std::sin(x); },
                         [](long double x) { return std::sin(x); }));
    report("cos", sweep1(args, el::cos, [](double x) { return std::cos(x); },
                         [](long double x) { return std::cos(x); }));

    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x = uniform(-100.0, 100.0), s = el::sin(x), c = el::cos(x);
        worst = std::fmax(worst, std::fabs((s * s + c * c) - 1.0));
    }
    MESSAGE("max |sin^2 + cos^2 - 1| = " << worst);
    CHECK(worst <= 4e-16);

    // Past the accurate range: finite, within [-1, 1] and still close.
    for (int i = 0; i < 20000; ++i) {
        const double x = logUniform(21, 1024, true), s = el::sin(x), c = el::cos(x);
        REQUIRE(std::fabs(s) <= 1.0);
        REQUIRE(std::fabs(c) <= 1.0);
        if (std::fabs(x) < 1e9) CHECK(std::fabs(s - std::sin(x)) < 1e-12);
    }
    CHECK(std::fabs(el::sin(kMax)) <= 1.0);
    CHECK(std::fabs(el::cos(-kMax)) <= 1.0);
}

TEST_CASE("elementary: atan2") {
    Stats s;
    const auto add = [&](double y, double x) {
        s.add(el::atan2(y, x), std::atan2(y, x),
              std::atan2(static_cast<long double>(y), static_cast<long double>(x)), y, x);
    };
    for (int i = 0; i < 300000; ++i) add(uniform(-10.0, 10.0), uniform(-10.0, 10.0));
    for (int i = 0; i < 200000; ++i) add(logUniform(-80, 80, true), logUniform(-80, 80, true));
    for (int i = 0; i < 20000; ++i) add(logUniform(-1074, 1024, true), logUniform(-1074, 1024, true));
    // Axes and signed zeros, diagonals, and the x == 1 shortcut.
    const double edges[] = {0.0, -0.0, kTiny, -kTiny, 1.0, -1.0, 0.4375, 1.1875, 2.4375, 0x1p66,
                            -0x1p66, kMax, -kMax, kInf, -kInf};
    for (double y : edges)
        for (double x : edges) add(y, x);
    for (int i = 0; i < 20000; ++i) {
        const double y = logUniform(-30, 30, true);
        add(y, 1.0);
        add(y, y);
        add(y, -y);
        add(y, y * 0x1p61);
        add(y * 0x1p61, -y);
    }
    report("atan2", s);
}

TEST_CASE("elementary: sinh, cosh") {
    std::vector<double> args = draw(150000, [] { return uniform(-710.5, 710.5); });
    const std::vector<double> small = draw(100000, [] { return logUniform(-60, 5, true); });
    args.insert(args.end(), small.begin(), small.end());
    for (double t : {22.0, -22.0, 1.0, 0.34657359027997264, 709.782712893384, 710.4758600739439,
                     -710.4758600739439, 0x1p-28, 0x1p-55})
        appendAround(args, t, 20);
    report("sinh", sweep1(args, el::sinh, [](double x) { return std::sinh(x); },
                          [](long double x) { return std::sinh(x); }),
           2);
    report("cosh", sweep1(args, el::cosh, [](double x) { return std::cosh(x); },
                          [](long double x) { return std::cosh(x); }),
           2);
}

TEST_CASE("elementary: pow for x > 0 and exp(log x)") {
    Stats s;
    const auto add = [&](double x, double y) {
        s.add(el::pow(x, y), std::pow(x, y),
              std::pow(static_cast<long double>(x), static_cast<long double>(y)), x, y);
    };
    for (int i = 0; i < 200000; ++i) {
        const double x = logUniform(-1074, 1024, false);
        add(x, uniform(-745.0, 709.0) / std::log(x));  // results over the whole range
    }
    for (int i = 0; i < 100000; ++i) add(uniform(0.0, 10.0), uniform(-20.0, 20.0));
    for (int i = 0; i < 50000; ++i) add(1.0 + logUniform(-52, -5, true), logUniform(0, 60, true));
    for (int i = 0; i < 50000; ++i) add(logUniform(-1074, 1024, false), std::round(uniform(-8, 8)));
    add(2.0, 0.5);
    add(10.0, -3.0);
    add(kTiny, 0.5);
    add(kMax, 1.0);
    report("pow", s);

    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
        const double x = logUniform(-1000, 1000, false), l = el::log(x);
        // exp(log x) inherits log's rounding, amplified by |log x|.
        worst = std::fmax(worst, std::fabs(el::exp(l) / x - 1.0) / ((std::fabs(l) + 2) * 0x1p-53));
    }
    MESSAGE("exp(log x): max relative error " << worst << " (|log x| + 2) * 2^-53");
    CHECK(worst <= 1.0);
}
