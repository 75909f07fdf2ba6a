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

}  // namespace

Point predict(const LocalFit& fit, const Point& pa, const Point& pc, double u) {
  if (fit.hasNeighbours) {
    if (const auto g = translationFactor(fit.affine, u)) return pa + *g * (pc - pa);
    if (const auto g = translationFactor(fit.similarity, u)) return pa + *g * (pc - pa);
  }
  return pa + u * (pc - pa);
}

}  // namespace samba
