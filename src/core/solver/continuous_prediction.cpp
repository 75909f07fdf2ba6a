// SPDX-License-Identifier: MIT
#include "solver/continuous_prediction.h"

#include "numerics/affine.h"
#include "numerics/elementary.h"
#include "numerics/smooth_step.h"
#include "solver/tuning.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace samba {

namespace el = elementary;
using Eigen::Matrix2d;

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

Matrix2d continuousFactor(const LocalFit& fit, double u, int sense, const PaceBand& band, FitPowers* shared) {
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

PredictionFactors predictionFactors(const LocalFit& fit, double u, int sense, const PaceBand& band) {
  FitPowers shared;
  PredictionFactors factors;
  factors.continuous = continuousFactor(fit, u, sense, band, &shared);
  factors.paper = paperPredictionFactor(fit, u, &shared);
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

}  // namespace samba
