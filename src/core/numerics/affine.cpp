// SPDX-License-Identifier: MIT
#include "numerics/affine.h"

#include "numerics/elementary.h"
#include "solver/tuning.h"

#include <algorithm>
#include <cmath>

namespace samba {

namespace el = elementary;
using Eigen::Matrix2d;
using Eigen::Vector2d;

Affine compose(const Affine& outer, const Affine& inner) {
  return {outer.linear * inner.linear, outer.linear * inner.translation + outer.translation};
}

std::optional<Affine> inverse(const Affine& a) {
  const double det = a.linear(0, 0) * a.linear(1, 1) - a.linear(0, 1) * a.linear(1, 0);
  if (!(det != 0) || !std::isfinite(det)) return std::nullopt;
  Matrix2d inv;
  inv << a.linear(1, 1) / det, -a.linear(0, 1) / det, -a.linear(1, 0) / det, a.linear(0, 0) / det;
  return Affine{inv, -(inv * a.translation)};
}

Affine affineFromTriangle(const Vector2d& p0, const Vector2d& p1, const Vector2d& p2) {
  Matrix2d linear;
  linear.col(0) = p1 - p0;
  linear.col(1) = p2 - p0;
  return {linear, p0};
}

namespace {

constexpr double kPi = 3.14159265358979323846;

double square(double x) { return x * x; }

// g(1 + e) = ((1 + e)^t - 1) / e, the eigenvalue function of G_t, exact near e = 0.
double translationFactorAt(double e, double t) {
  if (e == 0) return t;
  return el::expm1(t * el::log1p(e)) / e;
}

// The matrix functions f(L) of L = mu I + N (N^2 = D I) are e I + o N; these are (e, o) pairs.
struct Pair {
  double e;
  double o;
};

// G_t(L) = (L^t - I)(L - I)^(-1), for eigenvalues clustered away from 1 (det(L - I) not small).
Pair divideByLMinusOne(Pair powerMinusOne, double muMinusOne, double D, double detLMinusOne) {
  return {(powerMinusOne.e * muMinusOne - powerMinusOne.o * D) / detLMinusOne,
          (powerMinusOne.o * muMinusOne - powerMinusOne.e) / detLMinusOne};
}

// G_t(L) = sum_k binom(t, k + 1) E^k with E = L - I, for both eigenvalues of E near 0. Powers of E
// are kept as alpha I + beta E (Cayley-Hamilton: E^2 = tr(E) E - det(E) I). Returns (a, b) with
// G = a I + b E.
Pair seriesNearIdentity(double traceE, double detE, double t) {
  double alpha = 1, beta = 0, coefficient = t;
  Pair sum{0, 0};
  for (int k = 0; k < 80; ++k) {
    const Pair term{coefficient * alpha, coefficient * beta};
    sum.e += term.e;
    sum.o += term.o;
    if (k > 0 && std::fabs(term.e) <= 1e-18 * std::fabs(sum.e) &&
        std::fabs(term.o) <= 1e-18 * std::fabs(sum.o))
      break;
    const double nextAlpha = -detE * beta;
    beta = alpha + traceE * beta;
    alpha = nextAlpha;
    coefficient *= (t - (k + 1)) / (k + 2);
  }
  return sum;
}

// The steady power of L = -c I (c > 0): a turn by t pi (by -t pi the other way) scaled by c^t, with
// J the quarter turn.
PowerFactors negativeScalarPower(double c, double t, Branch branch) {
  const double m = el::log(c);
  const double growth = el::exp(t * m);
  const double cosine = el::cos(t * kPi), sine = el::sin(t * kPi);
  Matrix2d J;
  J << 0, -1, 1, 0;
  if (branch == Branch::OtherWay) J = -J;
  // g(-c) = ((-c)^t - 1) / (-c - 1), with (-c)^t = c^t e^(i t pi).
  const double realNumerator = el::expm1(t * m) * cosine - 2 * square(el::sin(t * kPi / 2));
  const double imagNumerator = growth * sine;
  const double denominator = -(1 + c);
  return {growth * cosine * Matrix2d::Identity() + growth * sine * J,
          realNumerator / denominator * Matrix2d::Identity() + imagNumerator / denominator * J};
}

// turnOf, with the angle where `angle` says, given mu and omega (mu +- i omega the eigenvalues).
template <class WantAngle>
Turn turnWithAngle(const Matrix2d& L, WantAngle angle) {
  const double a = L(0, 0), b = L(0, 1), c = L(1, 0), d = L(1, 1);
  const double det = a * d - b * c;
  if (!(det > 0)) return {};
  if (b == 0 && c == 0 && a == d && a < 0) return {1, -1, kPi};
  const double half = (a - d) / 2, D = half * half + b * c;
  if (!(D < 0)) return {};
  // Complex eigenvalues: b c < -half^2 <= 0, so b and c have opposite signs and c - b is nonzero.
  const double mu = (a + d) / 2, omega = std::sqrt(-D);
  return {c > b ? 1 : -1, mu / std::sqrt(det), angle(mu, omega) ? el::atan2(omega, mu) : 0};
}

}  // namespace

Turn turnOf(const Matrix2d& L) {
  return turnWithAngle(L, [](double, double) { return true; });
}

Turn turnOf(const Matrix2d& L, double halfTurnTangent) {
  return turnWithAngle(L, [&](double mu, double omega) { return mu < 0 && omega <= halfTurnTangent * -mu; });
}

std::optional<PowerFactors> steadyPowerFactors(const Matrix2d& L, double t, Branch branch) {
  if (!L.allFinite() || !std::isfinite(t)) return std::nullopt;
  const double a = L(0, 0), b = L(0, 1), c = L(1, 0), d = L(1, 1);
  const double det = a * d - b * c;
  if (!(det > 0)) return std::nullopt;
  if (b == 0 && c == 0 && a == d && a < 0) return negativeScalarPower(-a, t, branch);

  // L = mu I + N with N traceless, N^2 = D I; D = ((a - d) / 2)^2 + b c avoids the cancellation of
  // mu^2 - det near a half turn.
  const double mu = (a + d) / 2, half = (a - d) / 2;
  const double D = half * half + b * c;
  // Two negative eigenvalues, not a multiple of I: no real log. Checked before the logarithm: the
  // halfway factor asks here for such matrices only, and nearly all the logarithms of a pass of the
  // random crowd of 10,000 were of these.
  if (D >= 0 && mu <= 0) return std::nullopt;
  Matrix2d N;
  N << half, b, c, -half;
  const double muMinusOne = ((a - 1) + (d - 1)) / 2;
  const double detLMinusOne = (a - 1) * (d - 1) - b * c;
  const double m = el::log(det) / 2;  // log of the geometric mean rho of the eigenvalues
  const double rho = el::exp(m);

  Pair power, translation;
  if (D >= 0) {
    const double s = std::sqrt(D);
    const double lambda1 = mu + s, lambda2 = det / lambda1;
    const double delta = el::log1p(2 * s / lambda2) / 2;  // half the difference of the logs
    const double coshT = el::cosh(t * delta), sinhT = el::sinh(t * delta);
    power.e = el::exp(t * m) * coshT;
    // rho^(t-1) sinh(t delta) / sinh(delta), with its limit t at delta = 0 (a Jordan block or c I).
    power.o = s > 0 ? el::exp(t * m) * sinhT / s : t * el::exp((t - 1) * m);
    const double separation = 2 * s;
    if (separation >= kSeparated * std::max(1.0, lambda1)) {
      // Distinct eigenvalues: G = (g1 + g2) / 2 I + (g1 - g2) / (lambda1 - lambda2) N, with each
      // lambda - 1 taken without cancellation.
      double e1, e2;
      if (muMinusOne >= 0) {
        e1 = muMinusOne + s;
        e2 = detLMinusOne / e1;
      } else {
        e2 = muMinusOne - s;
        e1 = detLMinusOne / e2;
      }
      const double g1 = translationFactorAt(e1, t), g2 = translationFactorAt(e2, t);
      translation = {(g1 + g2) / 2, (g1 - g2) / separation};
    } else if (std::fabs(muMinusOne) >= kAwayFromOne) {
      const double powerMinusOne = el::expm1(t * m) * coshT + 2 * square(el::sinh(t * delta / 2));
      translation = divideByLMinusOne({powerMinusOne, power.o}, muMinusOne, D, detLMinusOne);
    } else {
      const Pair series =
          seriesNearIdentity(2 * muMinusOne, detLMinusOne, t);
      // a I + b E = (a + b (mu - 1)) I + b N.
      translation = {series.e + series.o * muMinusOne, series.o};
    }
  } else {
    // Complex eigenvalues mu +- i omega = rho e^(+-i theta).
    const double omega = std::sqrt(-D);
    // The other way round turns by theta - 2 pi: sin(theta) and so omega stay the same.
    const double theta = el::atan2(omega, mu) - (branch == Branch::OtherWay ? 2 * kPi : 0);
    const double cosT = el::cos(t * theta), sinT = el::sin(t * theta);
    const double growth = el::exp(t * m);
    power.e = growth * cosT;
    power.o = growth * sinT / omega;  // rho^(t-1) sin(t theta) / sin(theta)
    const double powerMinusOne = el::expm1(t * m) * cosT - 2 * square(el::sin(t * theta / 2));
    if (2 * omega >= kSeparated * std::max(1.0, rho)) {
      // g(lambda1) for lambda1 = mu + i omega: G = Re g1 I + Im g1 / omega N.
      const double re = powerMinusOne, im = growth * sinT;
      const double denominator = square(muMinusOne) + square(omega);
      const double gRe = (re * muMinusOne + im * omega) / denominator;
      const double gIm = (im * muMinusOne - re * omega) / denominator;
      translation = {gRe, gIm / omega};
    } else if (std::fabs(muMinusOne) >= kAwayFromOne) {
      translation = divideByLMinusOne({powerMinusOne, power.o}, muMinusOne, D, detLMinusOne);
    } else {
      const Pair series =
          seriesNearIdentity(2 * muMinusOne, detLMinusOne, t);
      translation = {series.e + series.o * muMinusOne, series.o};
    }
  }
  PowerFactors result{power.e * Matrix2d::Identity() + power.o * N,
                      translation.e * Matrix2d::Identity() + translation.o * N};
  if (!result.linear.allFinite() || !result.translation.allFinite()) return std::nullopt;
  return result;
}

std::optional<Matrix2d> halfwayTranslationFactor(const Matrix2d& L, Branch branch) {
  const double det = L(0, 0) * L(1, 1) - L(0, 1) * L(1, 0);
  if (!(det > 0) || !L.allFinite()) return std::nullopt;
  const double s = std::sqrt(det);
  // tau = tr L + 2 s = 2 (mu + s). Turning by more than a quarter (mu < 0, complex eigenvalues
  // mu +- i omega) mu + s cancels as the turn nears a half: there it is omega^2 / (s - mu), and
  // L + s I = (mu + s) I + N with N = L - mu I (the relative error then stays about 1e-16 up to
  // within 1e-14 radians of a half turn, where tr L + 2 s lost all of it at 1e-8).
  const double mu = (L(0, 0) + L(1, 1)) / 2, half = (L(0, 0) - L(1, 1)) / 2;
  const double D = half * half + L(0, 1) * L(1, 0);  // -omega^2 for complex eigenvalues
  const bool turnsFar = mu < 0 && D < 0;
  const double muPlusS = turnsFar ? -D / (s - mu) : mu + s;
  const double tau = turnsFar ? 2 * muPlusS : L(0, 0) + L(1, 1) + 2 * s;
  // tau = 0 for -c I (a half turn, handled by the general formula) and for a negative Jordan block;
  // tau < 0 for two distinct negative eigenvalues.
  if (!(tau > 0)) {
    const auto factors = steadyPowerFactors(L, 0.5, branch);
    if (!factors) return std::nullopt;
    return factors->translation;
  }
  const double r = std::sqrt(tau);
  // The other way round only differs for complex eigenvalues: its root is -sqrt(L).
  const double root = branch == Branch::OtherWay && turnOf(L, 0).sense != 0 ? -r : r;
  // sqrt(L) + I = (L + (s + root) I) / root; its inverse is root adj(L + (s + root) I) / det(...),
  // that determinant (mu + s + root)^2 - D a sum of two positive terms where L turns far.
  const double b = L(0, 1), c = L(1, 0);
  const double a = turnsFar ? muPlusS + root + half : L(0, 0) + s + root;
  const double d = turnsFar ? muPlusS + root - half : L(1, 1) + s + root;
  const double scale = root / (turnsFar ? (muPlusS + root) * (muPlusS + root) - D : a * d - b * c);
  Matrix2d result;
  result << d * scale, -b * scale, -c * scale, a * scale;
  if (!result.allFinite()) return std::nullopt;
  return result;
}

std::optional<Affine> steadyPower(const Affine& a, double t) {
  const auto factors = steadyPowerFactors(a.linear, t);
  if (!factors) return std::nullopt;
  return Affine{factors->linear, factors->translation * a.translation};
}

}  // namespace samba
