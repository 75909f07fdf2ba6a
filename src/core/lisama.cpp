#include "lisama.h"

#include "affine.h"

#include <algorithm>
#include <optional>
#include <vector>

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

// Multiplies by 1 / r^2: a division per pair was half the time of a pass. Never negative, as
// d^2 * (1 / r^2) rounds to at most 1 for d < r.
double kernelWeight(const Point& center, const Point& other, double radiusSquared,
                    double inverseRadiusSquared) {
  const double dx = other.x() - center.x(), dy = other.y() - center.y();
  const double d2 = dx * dx + dy * dy;
  const double x = d2 < radiusSquared ? 1 - d2 * inverseRadiusSquared : 0;
  return x * x * x;
}

// Eq. 7's sums and the similarity fit's over dancer i's neighbours, in scalars: N is symmetric, and
// the similarity's sums are M's trace (sum w va . vc) and M(1,0) - M(0,1) (sum w va x vc).
LocalFit fitWithWeights(const Formation& a, const Formation& c, int i, const int* neighbour,
                        const double* weight, int count) {
  double n00 = 0, n01 = 0, n11 = 0, m00 = 0, m01 = 0, m10 = 0, m11 = 0, c2 = 0;
  const double ax = a[i].x(), ay = a[i].y(), cx = c[i].x(), cy = c[i].y();
  for (int j = 0; j < count; ++j) {
    const int k = neighbour[j];
    const double vax = a[k].x() - ax, vay = a[k].y() - ay;
    const double vcx = c[k].x() - cx, vcy = c[k].y() - cy;
    const double wx = weight[j] * vax, wy = weight[j] * vay;
    n00 += wx * vax;
    n01 += wx * vay;
    n11 += wy * vay;
    m00 += vcx * wx;
    m01 += vcx * wy;
    m10 += vcy * wx;
    m11 += vcy * wy;
    c2 += weight[j] * (vcx * vcx + vcy * vcy);
  }
  LocalFit fit;
  const double traceN = n00 + n11;
  if (!(traceN > 0)) return fit;
  fit.hasNeighbours = true;
  const double p = (m00 + m11) / traceN, q = (m10 - m01) / traceN;
  fit.similarity << p, -q, q, p;
  // The similarity's least-squares residual is c2 - tr N (p^2 + q^2).
  fit.similarityExplains = c2 > 0 ? std::min(1.0, traceN * (p * p + q * q) / c2) : 1;
  const double detN = n00 * n11 - n01 * n01;
  const double shape = 4 * detN / (traceN * traceN);
  const double gate = shape >= kShapeGate ? 0 : (1 - shape / kShapeGate) * (1 - shape / kShapeGate);
  const double lambda = kPull * traceN * gate;
  const double r00 = n00 + lambda, r11 = n11 + lambda;
  const double det = r00 * r11 - n01 * n01;
  const double s00 = m00 + lambda * p, s01 = m01 - lambda * q, s10 = m10 + lambda * q,
               s11 = m11 + lambda * p;
  // (M + lambda S) (N + lambda I)^-1, the inverse written out.
  fit.affine << (s00 * r11 - s01 * n01) / det, (s01 * r00 - s00 * n01) / det,
      (s10 * r11 - s11 * n01) / det, (s11 * r00 - s10 * n01) / det;
  return fit;
}

// Dancer i's neighbours with weightOf(k) > 0, written branch-free: every dancer is written at the
// end of the list, which moves past it only if it has a weight (whether a pair is inside the radius
// is as good as random to a branch predictor).
template <class Weight>
void listNeighbours(int dancers, int i, Weight weightOf, Neighbours& out) {
  out.neighbour.resize(dancers);
  out.weight.resize(dancers);
  int count = 0;
  for (int k = 0; k < dancers; ++k) {
    const double w = weightOf(k);
    out.neighbour[count] = k;
    out.weight[count] = w;
    count += (w > 0) & (k != i);
  }
  out.count = count;
}

}  // namespace

void findNeighbours(const Formation& b, int dancer, double radius, Neighbours& out) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  listNeighbours(static_cast<int>(b.size()), dancer,
                 [&](int k) { return kernelWeight(b[dancer], b[k], r2, inverseR2); }, out);
}

LocalFit fitLocal(const Formation& a, const Formation& c, int dancer, const Neighbours& weights) {
  return fitWithWeights(a, c, dancer, weights.neighbour.data(), weights.weight.data(), weights.count);
}

LocalFit fitLocal(const Formation& a, const Formation& b, const Formation& c, int dancer,
                  double radius) {
  Neighbours weights;
  findNeighbours(b, dancer, radius, weights);
  return fitLocal(a, c, dancer, weights);
}

LocalFit fitLocalAveraged(const Formation& a, const Formation& c, int dancer, double radius) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  Neighbours weights;
  listNeighbours(static_cast<int>(a.size()), dancer, [&](int k) {
    return (kernelWeight(a[dancer], a[k], r2, inverseR2) +
            kernelWeight(c[dancer], c[k], r2, inverseR2)) / 2;
  }, weights);
  return fitLocal(a, c, dancer, weights);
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
  // The similarity counts as much as it explains, linear motion for the rest: neighbours that move
  // at random give a similarity near 0, a "collapse" whose steady power sends the dancer most of
  // the way at once (one such sample held a random 100-dancer case at 134 passes; with it, 8).
  const Matrix2d linear = u * Matrix2d::Identity();
  const Matrix2d fallback =
      similar ? fit.similarityExplains * *similar + (1 - fit.similarityExplains) * linear : linear;
  if (!affine) return pa + fallback * (pc - pa);
  return pa + (affineShare * *affine + (1 - affineShare) * fallback) * (pc - pa);
}

void predictFormation(const Formation& a, const Formation& b, const Formation& c, double u,
                      double radius, Neighbours& scratch, Formation& out) {
  out.resize(b.size());
  for (size_t i = 0; i < b.size(); ++i) {
    findNeighbours(b, static_cast<int>(i), radius, scratch);
    out[i] = predict(fitLocal(a, c, static_cast<int>(i), scratch), a[i], c[i], u);
  }
}

}  // namespace samba
