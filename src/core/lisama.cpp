#include "lisama.h"

#include "affine.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

namespace samba {

using Eigen::Array2d;
using Eigen::Matrix2d;

namespace {

// Below this shape measure 4 det N / tr(N)^2 (0 for collinear neighbours, 1 for isotropic ones) the
// fit is pulled towards the similarity fit, fully at 0 (the brief's gate), unless eq. 7 explains the
// neighbours' motion relative to the dancer to within kExactFit of it (an exact affinity, such as
// any three dancers', which the pull would bend: a thin triangle missed SAM by up to 27 units) and
// they are not collinear to rounding (kCollinear: a neighbour on a line, or so faint beside the
// other that N's condition passes 1e8; a SAM triangle with a faint far vertex reached 1e-4).
constexpr double kShapeGate = 0.25;
constexpr double kPull = 0.05;
constexpr double kExactFit = 1e-10;
constexpr double kCollinear = 1e-8;
// The same pull where the neighbours are well spread only through far, faint ones: below this
// shape of the directions alone, sum_k w_k va_k va_k^T / |va_k|^2. A far neighbour at the rim of the
// radius weighs little but has a long lever (|va|^2 in N), so such fits swing as it moves: a random
// 11-dancer dance cycled for ever between two fits of one sample, 12 units apart (docs/solver.md).
// Exact affinities keep eq. 7 unless one neighbour's direction carries under 1.3% of the weight.
constexpr double kDirectionGate = 0.05;
// Where the fit nears the matrices without a continuous steady power the prediction blends from the
// fit's power to the similarity's: below these margins (see powerMargin), fully where no power is
// left. The paper switches abruptly. Every exact affinity of the tested range (stretches to 5:1
// either way, shears to 2, turns to 170 degrees, scales 0.05 to 8, mixed) lies above the first (its
// least det L / (|L|^2 / 2) was 0.014, and rho^2 is at least det L) and all but 1 in 20,000 above
// the third (least 0.029).
// A fit that collapses onto a line keeps its power up to the collapse and, folding over, goes on
// as the folded factor (affine.h) to the similarity's by lambda2 = -kFoldMargin lambda1. Blending
// already before the collapse (at det L / (|L|^2 / 2) under 0.005) moved G by up to 0.4 between
// passes as a fit hovered there, and stalled the random 30-dancer bench case at two anchors (50
// passes; now 20). Fold margins of 0.05 to 0.25 left one drag family (random 38, seed 4) with two
// jumps; 0.5 and 1 none, and 0.5 is nearer the paper.
constexpr double kDeterminantMargin = 0.005;
constexpr double kFoldMargin = 0.5;
constexpr double kNormalityMargin = 0.03;
// A loose fit's normality margin widens as it explains less of its neighbours' motion, linearly from
// kNormalityMargin for an exact fit to kLooseNormalityMargin at kExplainsNothing (where the affine
// fit stops counting), so exact affinities keep their power. A loose fit near a half turn (in the
// random 2000-dancer crowd of the bench, one explaining 74%) has complex eigenvalues that become real
// as D crosses 0 by 1e-4 of |N|^2 / 2 from pass to pass; with the exact fits' margin its G moved by
// 0.14 over that, and the crowd stalled at every kappa up to 25,600 (docs/benchmarks.md).
constexpr double kLooseNormalityMargin = 1;
constexpr double kScalarTurn = 1e-6;
// The affine fit counts as far as it explains its neighbours' motion: not at all below 30%, fully
// from 80% (smoothly between). A loose fit near the loss of its power swung a random dance's dancer
// by 29 units on a drag of half a unit.
constexpr double kExplainsNothing = 0.3;
constexpr double kExplainsAll = 0.8;
// The affine fit counts as far as it rests on more than two neighbours in effect: not at all at 1.3
// (one neighbour, or two of which one is faint), half at 2 (two alike), fully from 2.7. A fit of two
// neighbours explains any motion of theirs, so each of them moves it as much as the motion does: an
// edge dancer of a 1000-dancer crowd whose two neighbours lay nearly side by side was predicted
// squeezed across by 0.1 to 0.8 from pass to pass and held the crowd at 51 passes (now 15), and 4 of
// 200 random pairs of 20 to 40 dancers took more than 30 passes (now none; the paper's error rose
// from 0.293 to 0.318 of the first pass's over them, as the paper follows such fits).
constexpr double kFewestNeighbours = 1.3;
constexpr double kEnoughNeighbours = 2.7;
// The prediction strays from linear motion by at most about kStray * e / (1 - e) chords, e being
// the share of the neighbours' motion its fit explains: exact fits are untouched, a loose one near
// a half turn threw a dancer half the stage's size off it.
constexpr double kStray = 0.05;
// Near a half turn both ways round are nearly as short, and neighbours whose fits straddle pi would
// part: within kHalfTurnBand of it the prediction blends the two ways, leaning the way the whole
// group turns (groupSense), continuous in the fit (groupWayShare). Turns up to 170 degrees keep
// their exact steady power; a line reversed in place turns as a flattened swirl (2 * 0.55 - 1 = 0.1
// of the circle's width after the first pass, 0.4 after the passes: 0.21 of its length off its
// box, where 0.6 reached 0.24 and a circle reaches 0.5).
constexpr double kHalfTurnBand = 0.17453292519943295;  // 10 degrees
constexpr double kGroupWayAtHalfTurn = 0.55;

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

LocalFit fitLocalAveraged(const Formation& a, const Formation& c, int dancer, double radius) {
  Neighbours weights;
  findNeighboursAveraged(a, c, dancer, radius, weights);
  return fitLocal(a, c, dancer, weights);
}

namespace {

// How far L is from the matrices whose prediction has no continuous steady power, in [0, 1], 0
// beyond: 1 at least kDeterminantMargin (in rho^2 / (|L|^2 / 2), rho the largest real eigenvalue, or
// the complex ones' modulus: 0 where L nears a nilpotent matrix, whose power blows up) away;
// for folded L (eigenvalues lambda1 > 0 > lambda2, foldedTranslationFactor) 1 at lambda2 = 0 down to
// 0 at lambda2 = -kFoldMargin lambda1; and kNormalityMargin (in omega / (|N| / sqrt 2) for
// L = mu I + N turning by more than a quarter turn, 0 where its complex eigenvalues meet on the
// negative axis, 1 for a similarity) away, that margin widened for a fit that explains the share
// explains (in [0, 1]) of its neighbours' motion.
double powerMargin(const Matrix2d& L, double explains) {
  const double det = L(0, 0) * L(1, 1) - L(0, 1) * L(1, 0);
  // Summed in a fixed order: Eigen's own reduction order differs between vectorised (native) and
  // WebAssembly builds, and so would the bits.
  const double size = (L(0, 0) * L(0, 0) + L(0, 1) * L(0, 1) + (L(1, 0) * L(1, 0) + L(1, 1) * L(1, 1))) / 2;
  if (!(size > 0)) return 0;
  const double mu = (L(0, 0) + L(1, 1)) / 2, half = (L(0, 0) - L(1, 1)) / 2;
  const double D = half * half + L(0, 1) * L(1, 0);
  if (D >= 0) {
    // -c I: a half turn, whose power is taken as a turn by +pi (affine.h).
    if (L(0, 1) == 0 && L(1, 0) == 0 && half == 0 && mu < 0) return 1;
    const double lambda1 = mu + std::sqrt(D);
    // Two negative eigenvalues (or none positive): no real power, nor a fold of one.
    if (!(lambda1 > 0)) return 0;
    const double margin = smoothStep(lambda1 * lambda1 / size / kDeterminantMargin);
    if (det >= 0) return margin;
    return margin * smoothStep(1 + det / (lambda1 * lambda1) / kFoldMargin);
  }
  double margin = smoothStep(det / size / kDeterminantMargin);
  if (mu < 0) {
    // |N|^2 / 2 = half^2 + (b^2 + c^2) / 2 >= -D; the power grows as 1 / omega near the meeting
    // point, so the margin is taken in omega^2 (it falls faster than the power grows). At -c I the
    // half turn has no one axis (every J with J^2 = -I gives a real square root; rounding picks
    // one), so there the similarity's turn takes over: kScalarTurn * mu^2 keeps the margin near 0
    // within about 0.06 degrees of -c I, where the two agree.
    const double normalSize = half * half + (L(0, 1) * L(0, 1) + L(1, 0) * L(1, 0)) / 2;
    const double loose = std::min(1.0, std::max(0.0, (1 - explains) / (1 - kExplainsNothing)));
    const double normality = kNormalityMargin + (kLooseNormalityMargin - kNormalityMargin) * loose;
    margin = std::min(margin, smoothStep(-D / (normalSize + kScalarTurn * mu * mu) / (normality * normality)));
  }
  return margin;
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
// other): 1 up to kHalfTurnBand short of a half turn, 0 beyond it by as much, kGroupWayAtHalfTurn at
// the half turn itself, smooth in between (C1).
double groupWayShare(double psi) {
  constexpr double kPi = 3.14159265358979323846;
  const double x = (psi - kPi) / kHalfTurnBand;
  if (x <= -1) return 1;
  if (x >= 1) return 0;
  if (x <= 0) return 1 - (1 - kGroupWayAtHalfTurn) * smoothStep(x + 1);
  return kGroupWayAtHalfTurn * (1 - smoothStep(x));
}

// tan(10.5 degrees): a turn whose eigenvalues mu +- i omega have omega above this times -mu (or
// mu >= 0) is more than kHalfTurnBand short of a half turn, where groupWayShare is exactly 1 the
// group's way and 0 the other, and both pick the principal power: no angle is needed.
constexpr double kOutsideBandTangent = 0.18533904493153439;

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
  const Turn turn = sense == 0 ? Turn{} : turnOf(L, kOutsideBandTangent);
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

// The principal powers a fit's continuous prediction took, for its paper's prediction.
struct SharedPowers {
  PrincipalFactor affine, similarity;
};

Matrix2d continuousFactor(const LocalFit& fit, double u, int sense, SharedPowers* shared) {
  const Matrix2d linear = u * Matrix2d::Identity();
  if (!fit.hasNeighbours) return linear;
  const double present = smoothStep(fit.weight / kLeastWeight);
  const double affineShare = powerMargin(fit.affine, fit.affineExplains) * smoothStep((fit.affineExplains - kExplainsNothing) /
                                                                  (kExplainsAll - kExplainsNothing)) *
                             smoothStep((fit.effectiveNeighbours - kFewestNeighbours) /
                                        (kEnoughNeighbours - kFewestNeighbours));
  const bool folded = fit.affine(0, 0) * fit.affine(1, 1) - fit.affine(0, 1) * fit.affine(1, 0) <= 0;
  PrincipalFactor* principal = shared ? &shared->affine : nullptr;
  const auto affine = !(affineShare > 0) ? std::nullopt
                      : folded           ? foldedTranslationFactor(fit.affine, u)
                                         : translationFactor(fit.affine, u, sense, principal);
  Matrix2d fitted;
  if (affine && affineShare == 1) {
    // The fallback would count for nothing (most fits): its power is not taken.
    fitted = *affine;
  } else {
    const auto similar = translationFactor(fit.similarity, u, sense, shared ? &shared->similarity : nullptr);
    // The similarity counts as much as it explains, linear motion for the rest: neighbours that
    // move at random give a similarity near 0, a "collapse" whose steady power sends the dancer most
    // of the way at once (one such sample held a random 100-dancer case at 134 passes; with it, 8).
    const Matrix2d fallback =
        similar ? Matrix2d(fit.similarityExplains * *similar + (1 - fit.similarityExplains) * linear) : linear;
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

Matrix2d predictionFactor(const LocalFit& fit, double u, int sense) {
  return continuousFactor(fit, u, sense, nullptr);
}

Point predict(const LocalFit& fit, const Point& pa, const Point& pc, double u, int sense) {
  return pa + predictionFactor(fit, u, sense) * (pc - pa);
}

Matrix2d paperPredictionFactor(const LocalFit& fit, double u) { return paperFactor(fit, u, nullptr); }

PredictionFactors predictionFactors(const LocalFit& fit, double u, int sense) {
  SharedPowers shared;
  PredictionFactors factors;
  factors.continuous = continuousFactor(fit, u, sense, &shared);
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
