// SPDX-License-Identifier: MIT
#include "paper/lisama.h"

#include "numerics/smooth_step.h"
#include "solver/tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace samba {

using Eigen::Array2d;
using Eigen::Matrix2d;

namespace {

// Eq. 7's sums and the similarity fit's over dancer i's neighbours, in scalars: N is symmetric, and
// the similarity's sums are M's trace (sum w va . vc) and M(1,0) - M(0,1) (sum w va x vc).
LocalFit fitWithWeights(const Formation& a, const Formation& c, int i, const int* neighbour,
                        const double* weight, int count) {
  // Pairs of sums in Array2d, one lane each (packed where the machine has it; each lane rounds as a
  // scalar would, so the bits are the same): N's diagonal (n00, n11), M's rows (m00, m01) and
  // (m10, m11), and the directions' diagonal (d00, d11).
  Array2d nDiagonal = Array2d::Zero(), mRow0 = Array2d::Zero(), mRow1 = Array2d::Zero();
  Array2d dDiagonal = Array2d::Zero();  // the directions' sum
  double n01 = 0, c2 = 0, d01 = 0;
  const Array2d at = a[i].array(), ct = c[i].array();
  for (int j = 0; j < count; ++j) {
    const int k = neighbour[j];
    const Array2d va = a[k].array() - at, vc = c[k].array() - ct;
    const Array2d wv = weight[j] * va;      // (wx, wy)
    const Array2d square = wv * va;         // (wx vax, wy vay)
    const double cross = wv.x() * va.y();   // wx vay
    nDiagonal += square;
    n01 += cross;
    mRow0 += vc.x() * wv;
    mRow1 += vc.y() * wv;
    c2 += weight[j] * (vc.x() * vc.x() + vc.y() * vc.y());
    const double length2 = va.x() * va.x() + va.y() * va.y();
    // One division (two more cost 8% of a pass); from the least normal length on, so that its
    // inverse is finite.
    if (length2 >= std::numeric_limits<double>::min()) {
      const double inverse = 1 / length2;
      dDiagonal += square * inverse;
      d01 += cross * inverse;
    }
  }
  const double n00 = nDiagonal.x(), n11 = nDiagonal.y(), m00 = mRow0.x(), m01 = mRow0.y(), m10 = mRow1.x(),
               m11 = mRow1.y(), d00 = dDiagonal.x(), d11 = dDiagonal.y();
  const double ax = a[i].x(), ay = a[i].y(), cx = c[i].x(), cy = c[i].y();
  LocalFit fit;
  const double traceN = n00 + n11;
  if (!(traceN > 0)) return fit;
  fit.hasNeighbours = true;
  double squares = 0;
  for (int j = 0; j < count; ++j) {
    fit.weight += weight[j];
    squares += weight[j] * weight[j];
  }
  const double p = (m00 + m11) / traceN, q = (m10 - m01) / traceN;
  fit.similarity << p, -q, q, p;
  // The similarity's least-squares residual is c2 - tr N (p^2 + q^2).
  fit.similarityExplains = c2 > 0 ? std::min(1.0, traceN * (p * p + q * q) / c2) : 1;
  auto pullAt = [](double shape, double threshold) {
    return shape >= threshold ? 0 : (1 - shape / threshold) * (1 - shape / threshold);
  };
  const double shape = 4 * (n00 * n11 - n01 * n01) / (traceN * traceN);
  const double traceD = d00 + d11;
  const double directions = traceD > 0 ? 4 * (d00 * d11 - d01 * d01) / (traceD * traceD) : 0;
  const double collinear = pullAt(shape, kCollinear);
  const double thin = std::max(pullAt(shape, kShapeGate), pullAt(directions, kDirectionGate));
  // Where the neighbours are thin, eq. 7's own fit and how much of their motion relative to the
  // dancer it leaves unexplained, summed term by term (the closed form c2 - tr(E M^T) cancels to
  // 1e-13): an exact affinity needs no pull unless they are all but collinear.
  double misfit = 1;
  const double detN = n00 * n11 - n01 * n01;
  // An exact fit is evidence of an affinity when the neighbours are the whole group (any three
  // dancers, for SAM; a group all within the radius). Within a larger dance, fits of two neighbours
  // are always exact and smooth motion makes others so: freed of the pull, lines of eight and eleven
  // beside circles jumped by 19 to 37 units on half-unit drags.
  const bool evidence = count + 1 == static_cast<int>(a.size());
  // (squares is 0 only for weights under 1e-162, which count for nothing: see kLeastWeight.)
  if (!evidence && squares > 0) fit.effectiveNeighbours = fit.weight * fit.weight / squares;
  if (evidence && thin > collinear && detN > 0 && c2 > 0) {
    const double e00 = (m00 * n11 - m01 * n01) / detN, e01 = (m01 * n00 - m00 * n01) / detN,
                 e10 = (m10 * n11 - m11 * n01) / detN, e11 = (m11 * n00 - m10 * n01) / detN;
    double unexplained = 0, moved = 0;
    for (int j = 0; j < count; ++j) {
      const int k = neighbour[j];
      const double vax = a[k].x() - ax, vay = a[k].y() - ay;
      const double vcx = c[k].x() - cx, vcy = c[k].y() - cy;
      const double rx = vcx - (e00 * vax + e01 * vay), ry = vcy - (e10 * vax + e11 * vay);
      unexplained += weight[j] * (rx * rx + ry * ry);
      moved += weight[j] * ((vcx - vax) * (vcx - vax) + (vcy - vay) * (vcy - vay));
    }
    misfit = moved > 0 ? smoothStep(unexplained / moved / kExactFit) : 0;
  }
  const double gate = collinear + (1 - collinear) * misfit * thin;
  // (M + lambda S) (N + lambda I)^-1, the inverse written out, with one division instead of four
  // (with the paper's reuse below, 5% off a pass of the random 30-dancer bench case).
  auto pulled = [&](double lambda) {
    const double r00 = n00 + lambda, r11 = n11 + lambda;
    const double inverseDet = 1 / (r00 * r11 - n01 * n01);
    const double s00 = m00 + lambda * p, s01 = m01 - lambda * q, s10 = m10 + lambda * q,
                 s11 = m11 + lambda * p;
    Matrix2d l;
    l << (s00 * r11 - s01 * n01) * inverseDet, (s01 * r00 - s00 * n01) * inverseDet,
        (s10 * r11 - s11 * n01) * inverseDet, (s11 * r00 - s10 * n01) * inverseDet;
    return l;
  };
  const double pull = kPull * traceN * gate, paperPull = kPull * traceN * pullAt(shape, kShapeGate);
  fit.affine = pulled(pull);
  fit.paperAffine = paperPull == pull ? fit.affine : pulled(paperPull);
  // Its residual sum_k w |vc - L va|^2 = c2 - 2 sum L .* M + sum_rows L_r N L_r^T.
  const Matrix2d& L = fit.affine;
  const double cross = L(0, 0) * m00 + L(0, 1) * m01 + (L(1, 0) * m10 + L(1, 1) * m11);
  const double quadratic = (L(0, 0) * L(0, 0) * n00 + 2 * L(0, 0) * L(0, 1) * n01 + L(0, 1) * L(0, 1) * n11) +
                           (L(1, 0) * L(1, 0) * n00 + 2 * L(1, 0) * L(1, 1) * n01 + L(1, 1) * L(1, 1) * n11);
  fit.affineExplains = c2 > 0 ? std::clamp(1 - (c2 - 2 * cross + quadratic) / c2, 0.0, 1.0) : 1;
  return fit;
}

}  // namespace

LocalFit fitLocal(const Formation& a, const Formation& c, int dancer, const Neighbours& weights) {
  return fitWithWeights(a, c, dancer, weights.neighbour.data(), weights.weight.data(), weights.count);
}

LocalFit fitLocal(const Formation& a, const Formation& b, const Formation& c, int dancer,
                  double radius) {
  Neighbours weights;
  findNeighbours(b, dancer, radius, weights);
  return fitLocal(a, c, dancer, weights);
}

// Halfway between two frames (equally spaced) the factor takes square roots only, for every turn:
// in the first 20 passes of the random crowd of 10,000, 73% of the factors taken turn by more than
// a quarter, and the general formula there (exponential, logarithm, sines) made a pass 1.3 times as
// long (291 ms against 221; 1000 dancers, with 18%: 19.9 against 18.9).
std::optional<Matrix2d> branchFactor(const Matrix2d& L, double u, Branch branch) {
  if (u == 0.5) return halfwayTranslationFactor(L, branch);
  const auto factors = steadyPowerFactors(L, u, branch);
  if (!factors) return std::nullopt;
  return factors->translation;
}

namespace {

// G_u of L's principal power, from `known` where it was taken of the same matrix.
std::optional<Matrix2d> principalFactor(const Matrix2d& L, double u, const PrincipalFactor* known) {
  if (known && known->known && known->of == L) return known->factor;
  return branchFactor(L, u, Branch::Principal);
}

}  // namespace

Matrix2d paperPredictionFactor(const LocalFit& fit, double u, const FitPowers* known) {
  if (fit.hasNeighbours) {
    if (const auto affine = principalFactor(fit.paperAffine, u, known ? &known->affine : nullptr)) return *affine;
    if (const auto similar = principalFactor(fit.similarity, u, known ? &known->similarity : nullptr))
      return *similar;
  }
  return u * Matrix2d::Identity();
}

void predictFormation(const Formation& a, const Formation& b, const Formation& c, double u,
                      double radius, FitScratch& scratch, Formation& out) {
  out.resize(b.size());
  scratch.queries.build(b, radius);
  for (size_t i = 0; i < b.size(); ++i) {
    scratch.queries.find(static_cast<int>(i), scratch.neighbours);
    const LocalFit fit = fitLocal(a, c, static_cast<int>(i), scratch.neighbours);
    out[i] = a[i] + paperPredictionFactor(fit, u) * (c[i] - a[i]);
  }
}

}  // namespace samba
