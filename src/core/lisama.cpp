#include "lisama.h"

#include "affine.h"

#include <optional>

namespace samba {

using Eigen::Matrix2d;

namespace {

// Below this shape measure 4 det N / tr(N)^2 (0 for collinear neighbours, 1 for isotropic ones) the
// fit is pulled towards the similarity fit, fully at 0.
constexpr double kShapeGate = 0.25;
constexpr double kPull = 0.05;
// Below this power margin (see powerMargin) the prediction blends from the fit's steady power to the
// similarity's, reaching it where the fit has no real power: the paper's hard switch made continuous
// (it happened at some dancer every pass on random formations and kept them from settling; blended,
// their final steadiness error fell 2 to 10 times on most of six random 30-dancer cases).
constexpr double kPowerMargin = 0.2;

double kernelWeight(const Point& center, const Point& other, double radiusSquared) {
  const double d2 = (other - center).squaredNorm();
  if (d2 >= radiusSquared) return 0;
  const double x = 1 - d2 / radiusSquared;
  return x * x * x;
}

// Accumulates eq. 7's sums and the similarity fit's over the dancers k != i with weight(k) > 0.
template <class Weight>
LocalFit fitWithWeights(const Formation& a, const Formation& c, int i, Weight weight) {
  Matrix2d N = Matrix2d::Zero(), M = Matrix2d::Zero();
  double dot = 0, cross = 0;
  const int n = static_cast<int>(a.size());
  for (int k = 0; k < n; ++k) {
    if (k == i) continue;
    const double w = weight(k);
    if (w <= 0) continue;
    const Point va = a[k] - a[i], vc = c[k] - c[i];
    N += w * va * va.transpose();
    M += w * vc * va.transpose();
    dot += w * va.dot(vc);
    cross += w * (va.x() * vc.y() - va.y() * vc.x());
  }
  LocalFit fit;
  const double traceN = N.trace();
  if (!(traceN > 0)) return fit;
  fit.hasNeighbours = true;
  const double p = dot / traceN, q = cross / traceN;
  fit.similarity << p, -q, q, p;
  const double detN = N(0, 0) * N(1, 1) - N(0, 1) * N(1, 0);
  const double shape = 4 * detN / (traceN * traceN);
  const double gate = shape >= kShapeGate ? 0 : (1 - shape / kShapeGate) * (1 - shape / kShapeGate);
  const double lambda = kPull * traceN * gate;
  const Matrix2d regularisedN = N + lambda * Matrix2d::Identity();
  const double det = regularisedN(0, 0) * regularisedN(1, 1) - regularisedN(0, 1) * regularisedN(1, 0);
  Matrix2d inverseN;
  inverseN << regularisedN(1, 1) / det, -regularisedN(0, 1) / det, -regularisedN(1, 0) / det,
      regularisedN(0, 0) / det;
  fit.affine = (M + lambda * fit.similarity) * inverseN;
  return fit;
}

}  // namespace

LocalFit fitLocal(const Formation& a, const Formation& b, const Formation& c, int dancer,
                  double radius) {
  const double r2 = radius * radius;
  return fitWithWeights(a, c, dancer,
                        [&](int k) { return kernelWeight(b[dancer], b[k], r2); });
}

LocalFit fitLocalAveraged(const Formation& a, const Formation& c, int dancer, double radius) {
  const double r2 = radius * radius;
  return fitWithWeights(a, c, dancer, [&](int k) {
    return (kernelWeight(a[dancer], a[k], r2) + kernelWeight(c[dancer], c[k], r2)) / 2;
  });
}

namespace {

std::optional<Matrix2d> translationFactor(const Matrix2d& L, double u) {
  if (u == 0.5) return halfwayTranslationFactor(L);
  const auto factors = steadyPowerFactors(L, u);
  if (!factors) return std::nullopt;
  return factors->translation;
}

// How far L is from the matrices without a real steady power, in [0, 1]: the lesser of
// det L / (|L|^2 / 2) (0 where L collapses or flips orientation) and
// (tr L + 2 sqrt(det L)) / (2 |L| / sqrt(2) + |tr L|) (0 where an eigenvalue turns negative: for a
// turn by theta it is (1 + cos theta) / (1 + |cos theta|)); 1 for any turn up to a quarter turn.
double powerMargin(const Matrix2d& L) {
  const double det = L(0, 0) * L(1, 1) - L(0, 1) * L(1, 0);
  // Summed in a fixed order: Eigen's own reduction order differs between vectorised (native) and
  // WebAssembly builds, and so would the bits.
  const double size = (L(0, 0) * L(0, 0) + L(0, 1) * L(0, 1) + (L(1, 0) * L(1, 0) + L(1, 1) * L(1, 1))) / 2;
  if (!(det > 0) || !(size > 0)) return 0;
  const double trace = L.trace();
  return std::min(det / size, (trace + 2 * std::sqrt(det)) / (2 * std::sqrt(size) + std::fabs(trace)));
}

double smoothStep(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x); }

}  // namespace

Point predict(const LocalFit& fit, const Point& pa, const Point& pc, double u) {
  if (!fit.hasNeighbours) return pa + u * (pc - pa);
  const double affineShare = smoothStep(powerMargin(fit.affine) / kPowerMargin);
  const auto affine = affineShare > 0 ? translationFactor(fit.affine, u) : std::nullopt;
  if (affine && affineShare == 1) return pa + *affine * (pc - pa);
  const auto similar = translationFactor(fit.similarity, u);
  const Matrix2d fallback = similar ? *similar : u * Matrix2d::Identity();
  if (!affine) return pa + fallback * (pc - pa);
  return pa + (affineShare * *affine + (1 - affineShare) * fallback) * (pc - pa);
}

}  // namespace samba
