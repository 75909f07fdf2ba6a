// SPDX-License-Identifier: MIT
#include "lisama.h"

#include "affine.h"
#include "elementary.h"
#include "tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace samba {

namespace el = elementary;
using Eigen::Array2d;
using Eigen::Matrix2d;

namespace {

double smoothStep(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x); }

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

namespace {

// A turn whose eigenvalues mu +- i omega have omega above this times -mu (or mu >= 0) is more than
// kHalfTurnBand short of a half turn (with half a degree to spare): neither halfTurnShare nor
// groupWayShare looks at it, and no angle (an arc tangent) is needed.
double halfTurnTangent() {
  static const double tangent = [] {
    const double angle = kHalfTurnBand + 0.5 * 3.14159265358979323846 / 180;
    return el::sin(angle) / el::cos(angle);
  }();
  return tangent;
}

// How much of an affine fit turning by theta (in (0, pi]) the similarity's power replaces: 0 up to
// kHalfTurnBand short of a half turn, 1 from half the band short of it, smooth between.
double halfTurnShare(double theta) {
  constexpr double kPi = 3.14159265358979323846;
  return smoothStep((theta - (kPi - kHalfTurnBand)) / (kHalfTurnBand / 2));
}

// How far L is from the matrices whose steady power the prediction cannot follow continuously, in
// [0, 1] (the prediction takes the similarity's power at 0): 0 for two negative eigenvalues or
// eigenvalues of both signs (no real power; steadyShare has already left the power where an
// eigenvalue nears 0), and kNormalityMargin (in omega / (|N| / sqrt 2) for L = mu I + N turning by
// more than a quarter turn, 0 where its complex eigenvalues meet on the negative axis, 1 for a
// similarity) away, that margin widened for a fit that explains the share explains (in [0, 1]) of
// its neighbours' motion.
double powerMargin(const Matrix2d& L, double explains) {
  const double det = L(0, 0) * L(1, 1) - L(0, 1) * L(1, 0);
  const double mu = (L(0, 0) + L(1, 1)) / 2, half = (L(0, 0) - L(1, 1)) / 2;
  const double D = half * half + L(0, 1) * L(1, 0);
  // Two negative eigenvalues (-c I among them: a half turn), or of both signs: no real power to
  // follow.
  if (D >= 0) return mu + std::sqrt(D) > 0 && det >= 0 ? 1 : 0;
  if (!(mu < 0)) return 1;
  // |N|^2 / 2 = half^2 + (b^2 + c^2) / 2 >= -D; the power grows as 1 / omega near the meeting
  // point, so the margin is taken in omega^2 (it falls faster than the power grows). At -c I the
  // half turn has no one axis (every J with J^2 = -I gives a real square root; rounding picks
  // one), so there the similarity's turn takes over: kScalarTurn * mu^2 keeps the margin near 0
  // within about 0.06 degrees of -c I, where the two agree.
  const double normalSize = half * half + (L(0, 1) * L(0, 1) + L(1, 0) * L(1, 0)) / 2;
  const double loose = std::min(1.0, std::max(0.0, (1 - explains) / (1 - kExplainsNothing)));
  const double normality = kNormalityMargin + (kLooseNormalityMargin - kNormalityMargin) * loose;
  const double margin = smoothStep(-D / (normalSize + kScalarTurn * mu * mu) / (normality * normality));
  // Near a half turn the similarity's power takes over (halfTurnShare).
  const double omega = std::sqrt(-D);
  if (omega > halfTurnTangent() * -mu) return margin;
  return std::min(margin, 1 - halfTurnShare(el::atan2(omega, mu)));
}

// L's smaller singular value over its larger (1 for a similarity, 0 for a matrix onto a line).
double thinnessOf(const Matrix2d& L) {
  const double det = L(0, 0) * L(1, 1) - L(0, 1) * L(1, 0);
  // The singular values' squares sum to |L|^2 and multiply to det^2.
  const double squares = L(0, 0) * L(0, 0) + L(0, 1) * L(0, 1) + (L(1, 0) * L(1, 0) + L(1, 1) * L(1, 1));
  const double area = std::fabs(det);
  // (squares >= 2 area; rounding can take a similarity's difference below 0.)
  const double largest = (squares + std::sqrt(std::max(0.0, squares - 2 * area) * (squares + 2 * area))) / 2;
  return largest > 0 ? area / largest : 0;
}

// How much of L's steady power its prediction keeps, in [0, 1], against an even pace (linear
// motion): 0 where L collapses its neighbours towards a line or a point, 1 once it is well away
// from both, smooth in between. Two measures, both invariant under turning and scaling the input
// and continuous in L, the smaller deciding:
// - L's eigenvalue nearest 0, or its complex eigenvalues' modulus (the two meet at a double
//   eigenvalue), against the fit's pace band (paceBand): 0 at its low end and below (and for
//   eigenvalues of both signs), 1 from its high end, smooth in the logarithm between. The steady
//   power covers that eigenvalue's direction at the rate lambda^t, nearly all of it in the first
//   instant when lambda is near 0.
// - L's thinness: 0 below a quarter of kThinBelow, 1 from it. A thin L maps its neighbours nearly
//   onto a line; where it also shears (a block going to a line row by row), its power strays
//   sideways and back, and the share of that stray changes fast as a dancer leaves the line.
// An even pace in the collapsing direction is the limit a performer can dance: no rush at the start,
// and straight lines where nothing else is steady.
double steadyShare(const Matrix2d& L, const PaceBand& band, double thinness) {
  const double det = L(0, 0) * L(1, 1) - L(0, 1) * L(1, 0);
  const double mu = (L(0, 0) + L(1, 1)) / 2, half = (L(0, 0) - L(1, 1)) / 2;
  const double D = half * half + L(0, 1) * L(1, 0);
  // The eigenvalues' magnitudes, nearest 0 and farthest (the complex ones' modulus for both; at a
  // double eigenvalue the real and complex measures meet); eigenvalues of both signs (a fold) have
  // none.
  double nearest, farthest;
  if (D >= 0) {
    if (!(det > 0)) return 0;
    const double s = std::sqrt(D), outer = std::fabs(mu) + s;
    farthest = outer;
    nearest = det / outer;  // without cancellation
  } else {
    nearest = farthest = std::sqrt(det);
  }
  if (!(nearest > band.low) || !(farthest * band.low < 1)) return 0;
  const double thin = smoothStep((thinness - kThinBelow / 4) / (0.75 * kThinBelow));
  if (nearest >= band.high && farthest * band.high <= 1) return thin;
  // Between the band's ends in the logarithm, as the rate of the collapse (or of the growth, the
  // same motion run backwards).
  const double rate = std::max(el::log(1 / nearest), el::log(farthest));
  const double pace = smoothStep((rate + el::log(band.low)) / el::log(band.low / band.high));
  return std::min(pace, thin);
}

// How much the similarity's power counts where the prediction falls back on it (a loose fit, too few
// neighbours, or no real power of L), against an even pace: 0 up to kThinBelow of thinness, 1 from
// kThickFrom, smooth between. A thin fit's similarity is a poor model of a collapse (a circle going
// to a line: a turn by 136 degrees at the rim), and it comes in only once the fit is well clear of
// the collapse, so that a dancer dragged off a line is not swung by it.
double fallbackShare(double thinness) {
  return smoothStep((thinness - kThinBelow) / (kThickFrom - kThinBelow));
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

// The share of the turn the group's way round for a fit that turns by psi that way (2 pi - psi the
// other), in (0, 2 pi): 1 up to half kHalfTurnBand past the half turn, 0 from the band past it (the
// fit then turns its own, shorter, way), smooth (C1) in between. A fit turning less than a half turn
// the group's way, or against it by less than a half turn less the band, keeps its own power
// exactly; neighbours whose fits straddle the half turn go round together, and a fit crossing it
// changes continuously.
double groupWayShare(double psi) {
  constexpr double kPi = 3.14159265358979323846;
  return 1 - smoothStep((psi - kPi) / (kHalfTurnBand / 2) - 1);
}

// G_u of L's principal power, as taken for one fit, so that its two predictions take it once.
struct PrincipalFactor {
  bool known = false;
  Matrix2d of;
  std::optional<Matrix2d> factor;
};

// G_u of L; near a half turn, turning the way round `sense` gives (or blending both ways round, see
// groupWayShare); 0 takes the principal power, which is kept in `principal` when given. Nothing
// where L has no real power.
std::optional<Matrix2d> translationFactor(const Matrix2d& L, double u, int sense,
                                          PrincipalFactor* principal = nullptr) {
  // With no sense (the paper's prediction) the turn is not looked at: its angle near a half turn is
  // an arc tangent, and half of those of a pass of the random crowd of 10,000 were asked for here.
  const Turn turn = sense == 0 ? Turn{} : turnOf(L, halfTurnTangent());
  if (turn.sense == 0 || turn.angle == 0) {
    const auto factor = branchFactor(L, u, Branch::Principal);
    if (principal) *principal = {true, L, factor};
    return factor;
  }
  constexpr double kPi = 3.14159265358979323846;
  const double share = groupWayShare(turn.sense == sense ? turn.angle : 2 * kPi - turn.angle);
  const Branch groupWay = turn.sense == sense ? Branch::Principal : Branch::OtherWay;
  const Branch otherWay = turn.sense == sense ? Branch::OtherWay : Branch::Principal;
  if (share == 1) return branchFactor(L, u, groupWay);
  if (share == 0) return branchFactor(L, u, otherWay);
  const auto one = branchFactor(L, u, groupWay), other = branchFactor(L, u, otherWay);
  if (!one || !other) return std::nullopt;
  return share * *one + (1 - share) * *other;
}

// G_u of L's steady power, shared with an even pace by steadyShare; nothing where L has no real
// power and keeps some share of it.
std::optional<Matrix2d> pacedFactor(const Matrix2d& L, double u, int sense, const PaceBand& band,
                                    PrincipalFactor* principal) {
  const Matrix2d linear = u * Matrix2d::Identity();
  const double steady = steadyShare(L, band, thinnessOf(L));
  if (steady == 0) return linear;
  const auto power = translationFactor(L, u, sense, principal);
  if (!power || steady == 1) return power;
  return Matrix2d(steady * *power + (1 - steady) * linear);
}

// The principal powers a fit's continuous prediction took, for its paper's prediction.
struct SharedPowers {
  PrincipalFactor affine, similarity;
};

Matrix2d continuousFactor(const LocalFit& fit, double u, int sense, const PaceBand& band, SharedPowers* shared) {
  const Matrix2d linear = u * Matrix2d::Identity();
  if (!fit.hasNeighbours) return linear;
  // A fit that collapses its neighbours moves the dancer at an even pace, whatever else holds.
  const double thinness = thinnessOf(fit.affine);
  const double steady = steadyShare(fit.affine, band, thinness);
  // A fit that folds its neighbours over (a reflection, negative determinant) has no steady motion,
  // nor does its similarity describe one: its dancer goes straight.
  const double thick = fit.affine(0, 0) * fit.affine(1, 1) - fit.affine(0, 1) * fit.affine(1, 0) > 0 ? fallbackShare(thinness) : 0;
  if (steady == 0 && thick == 0) return linear;
  const double present = smoothStep(fit.weight / kLeastWeight);
  const double affineShare = powerMargin(fit.affine, fit.affineExplains) * smoothStep((fit.affineExplains - kExplainsNothing) /
                                                                  (kExplainsAll - kExplainsNothing)) *
                             smoothStep((fit.effectiveNeighbours - kFewestNeighbours) /
                                        (kEnoughNeighbours - kFewestNeighbours));
  PrincipalFactor* principal = shared ? &shared->affine : nullptr;
  std::optional<Matrix2d> affine;
  if (affineShare > 0 && steady == 0) {
    affine = linear;
  } else if (affineShare > 0) {
    if (const auto power = translationFactor(fit.affine, u, sense, principal))
      affine = steady == 1 ? *power : Matrix2d(steady * *power + (1 - steady) * linear);
  }
  Matrix2d fitted;
  if (affine && affineShare == 1) {
    // The fallback would count for nothing (most fits): its power is not taken.
    fitted = *affine;
  } else {
    const auto similar = thick > 0 ? pacedFactor(fit.similarity, u, sense, band, shared ? &shared->similarity : nullptr)
                                   : std::nullopt;
    // The similarity counts as much as it explains, linear motion for the rest: neighbours that
    // move at random give a similarity near 0, a "collapse" whose steady power sends the dancer most
    // of the way at once (one such sample held a random 100-dancer case at 134 passes; with it, 8).
    const Matrix2d fallback =
        similar ? Matrix2d(thick * fit.similarityExplains * (*similar - linear) + linear) : linear;
    fitted = affine ? Matrix2d(affineShare * *affine + (1 - affineShare) * fallback) : fallback;
  }
  // How much of the neighbours' motion the prediction rests on, and so how far it may stray (kStray).
  const double explained = affine ? affineShare * fit.affineExplains + (1 - affineShare) * fit.similarityExplains
                                  : fit.similarityExplains;
  Matrix2d stray = fitted - linear;
  const double size = std::sqrt(stray(0, 0) * stray(0, 0) + stray(0, 1) * stray(0, 1) +
                                (stray(1, 0) * stray(1, 0) + stray(1, 1) * stray(1, 1)));
  // Beyond the bound the stray grows ever more slowly, to twice it (continuous with its slope).
  const double bound = explained < 1 ? kStray * explained / (1 - explained) : size;
  if (size > bound) stray *= bound * (2 - bound / size) / size;
  return linear + present * stray;
}

// G_u of L's principal power, from `known` where it was taken of the same matrix.
std::optional<Matrix2d> principalFactor(const Matrix2d& L, double u, const PrincipalFactor* known) {
  if (known && known->known && known->of == L) return known->factor;
  return translationFactor(L, u, 0);
}

Matrix2d paperFactor(const LocalFit& fit, double u, const SharedPowers* shared) {
  if (fit.hasNeighbours) {
    if (const auto affine = principalFactor(fit.paperAffine, u, shared ? &shared->affine : nullptr)) return *affine;
    if (const auto similar = principalFactor(fit.similarity, u, shared ? &shared->similarity : nullptr))
      return *similar;
  }
  return u * Matrix2d::Identity();
}

}  // namespace

PaceBand paceBand(double span) {
  if (span == 1) return {kEvenPaceBelow / 4, kEvenPaceBelow};
  const double high = el::exp(span * el::log(kEvenPaceBelow));
  return {std::min(el::exp(span * el::log(kEvenPaceBelow / 4)), high * kLeastPaceBand), high};
}

Matrix2d predictionFactor(const LocalFit& fit, double u, int sense, const PaceBand& band) {
  return continuousFactor(fit, u, sense, band, nullptr);
}

Point predict(const LocalFit& fit, const Point& pa, const Point& pc, double u, int sense, const PaceBand& band) {
  return pa + predictionFactor(fit, u, sense, band) * (pc - pa);
}

Matrix2d paperPredictionFactor(const LocalFit& fit, double u) { return paperFactor(fit, u, nullptr); }

PredictionFactors predictionFactors(const LocalFit& fit, double u, int sense, const PaceBand& band) {
  SharedPowers shared;
  PredictionFactors factors;
  factors.continuous = continuousFactor(fit, u, sense, band, &shared);
  factors.paper = paperFactor(fit, u, &shared);
  return factors;
}

int groupSense(const Formation& a, const Formation& c) {
  Point centroidA = Point::Zero(), centroidC = Point::Zero();
  for (size_t k = 0; k < a.size(); ++k) {
    centroidA += a[k];
    centroidC += c[k];
  }
  centroidA /= static_cast<double>(a.size());
  centroidC /= static_cast<double>(c.size());
  double cross = 0, scale = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const Point va = a[k] - centroidA, vc = c[k] - centroidC;
    cross += va.x() * vc.y() - va.y() * vc.x();
    scale += va.norm() * vc.norm();
  }
  return cross >= -1e-9 * scale ? 1 : -1;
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
