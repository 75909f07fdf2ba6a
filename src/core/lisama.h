// SPDX-License-Identifier: MIT
// lisama.h: LISAMA, the Local Instantaneous Steady Affine Motion Approximation (paper, section 4).
//
// For dancer i and two frames a and c (formations of n points, same dancer order), fitLocal computes
// the 2x2 matrix L minimising sum_k w_k |(cP_k - cP_i) - L (aP_k - aP_i)|^2 (eq. 4, solved by eq. 7),
// with kernel weights w_k = (1 - (|bP_k - bP_i| / r)^2)^3 inside the radius r and 0 outside (eq. 3;
// their normalisation does not change L), taken from a third formation b (or averaged over a and c,
// as in SAMBA's first pass). The affinity of LISAMA maps aP_i to cP_i with linear part L, and predict
// evaluates its steady power at time u in [0, 1]: Q = aP_i + G_u(L) (cP_i - aP_i) (affine.h).
//
// The fit. When the neighbours are thin (N = sum_k w_k aV_k aV_k^T near
// singular, eq. 7 ill-posed), L is pulled towards the weighted similarity fit S by a Tikhonov term
// lambda |L - S|^2, lambda up to 5% of tr N, fading to 0 once the shape 4 det N / tr(N)^2 reaches
// 1/4 (the brief's gate: paperAffine). For SAMBA Studio's own prediction (affine) the pull also
// acts where a direction is carried only by far, faint neighbours, and not where eq. 7 fits the
// whole group exactly (an exact affinity, as any three dancers are) unless the neighbours are
// collinear to rounding. Constants and their measurements: lisama.cpp.
//
// The paper's prediction (paperPredictionFactor): paperAffine's principal steady power where it has
// one, else S's, else (and with no neighbour) linear motion. It jumps where L loses its power and
// where a fit crosses a half turn, and its power rushes where a fit collapses its neighbours, so
// SAMBA's steadiness error (steadiness.h) measures with it, but the solver (anchored.h) predicts
// with predictionFactor, continuous in the fit and equal to the paper's wherever the fit is a steady
// motion a performer can dance:
// - a fit that collapses its neighbours towards a line or a point (an eigenvalue or its complex
//   modulus below the band of paceBand, or a thin fit) moves the dancer at an even pace, as does a
//   fit that grows them as fast (the same motion run backwards), and one that folds them over (a
//   negative determinant: no steady motion);
// - near the matrices without a real power (complex eigenvalues meeting on the negative axis,
//   within a margin that widens as the fit explains less; two negative eigenvalues) it blends
//   towards S's power, S weighted by the share of the neighbours' motion it explains and by how far
//   the fit is from thin, linear motion for the rest;
// - a loose affine fit (explaining under 80% of the neighbours' motion) counts less, none under 30%;
// - so does one that rests on fewer than three neighbours in effect: two neighbours determine L
//   exactly, whatever their motion, so its fit is no evidence of an affinity (unless they are the
//   whole group, as for SAM);
// - the prediction strays from linear motion only as far as its fit explains the motion;
// - near a half turn, where the steady power is ill-conditioned, the similarity's power takes over
//   from the affine fit's (from 170 to 175 degrees), and every power turns the way the whole group
//   turns (groupSense) up to 5 degrees past the half turn, so neighbours whose fits straddle pi
//   move together and a rigid group keeps its exact power for any turn either way;
// - a lone faint neighbour (total weight under 1e-3) counts for little: linear motion at none.
#pragma once

#include "choreography.h"
#include "formation_neighbours.h"
#include "tuning.h"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace samba {

// Which LISAMA predicts: SAMBA Studio's, continuous in the fit (predictionFactor), or the paper's
// own (paperPredictionFactor).
enum class Prediction { Continuous, Paper };

struct LocalFit {
  bool hasNeighbours = false;                             // a weighted neighbour apart at frame a
  Eigen::Matrix2d affine = Eigen::Matrix2d::Identity();  // L of eq. 7, regularised as above
  Eigen::Matrix2d paperAffine = Eigen::Matrix2d::Identity();  // the same with the brief's gate alone
  Eigen::Matrix2d similarity = Eigen::Matrix2d::Identity();
  // The fraction of the neighbours' weighted motion sum_k w_k |cP_k - cP_i|^2 that the similarity
  // fit explains (its R^2), in [0, 1].
  double similarityExplains = 1;
  double affineExplains = 1;  // the same for the affine fit
  double weight = 0;  // the sum of the neighbours' kernel weights (each at most 1)
  // How many neighbours the fit rests on in effect, (sum w)^2 / sum w^2 (k for k equal weights);
  // infinite where they are the whole group (eq. 7 then fits every dancer).
  double effectiveNeighbours = std::numeric_limits<double>::infinity();
};

// Weights from the dancer's neighbours (found in formation b).
LocalFit fitLocal(const Formation& a, const Formation& c, int dancer, const Neighbours& weights);
// Weights from formation b.
LocalFit fitLocal(const Formation& a, const Formation& b, const Formation& c, int dancer,
                  double radius);

// The eigenvalues of a fit between which its prediction goes from an even pace (at `low` and below)
// to its steady power (from `high` up), for a fit between frames `span` of their transition's time
// apart (in (0, 1]; 1 for the first pass, from the start of a transition to its end). A steady
// motion whose eigenvalue over the whole transition is lambda has the eigenvalue lambda^span over
// such a span, so the band is kEvenPaceBelow^span (and a quarter of it to that power): exact
// motions keep their power at every spread alike, and between nearby frames the band lies near 1,
// where the power and the even pace nearly agree.
struct PaceBand {
  double low, high;
};
PaceBand paceBand(double span);

// The factor G of the prediction at time u: the dancer that is at pa in frame a and at pc in frame c
// is predicted at pa + G (pc - pa) (the identity of affine.h, with G = G_u of the fit's steady power
// or the blend described above). A fit turning by nearly a half turn goes the way round `sense`
// gives (+1 from the x axis towards the y axis, -1 the other way; see groupSense). `band` is that
// of the fit's span (paceBand).
Eigen::Matrix2d predictionFactor(const LocalFit& fit, double u, int sense, const PaceBand& band = paceBand(1));

// The position at time u of the dancer that is at pa in frame a and at pc in frame c.
Point predict(const LocalFit& fit, const Point& pa, const Point& pc, double u, int sense,
              const PaceBand& band = paceBand(1));

// The paper's own prediction factor (section 4, as the brief states it): G_u of the fit's principal
// steady power where it has one, else of the similarity's, else (or with no neighbour) linear motion.
// Discontinuous where the fit loses its power; the steadiness error (steadiness.h) measures with it.
Eigen::Matrix2d paperPredictionFactor(const LocalFit& fit, double u);

// Both factors of one fit, the same bits as predictionFactor and paperPredictionFactor, the steady
// powers they have in common taken once.
struct PredictionFactors {
  Eigen::Matrix2d continuous, paper;
};
PredictionFactors predictionFactors(const LocalFit& fit, double u, int sense, const PaceBand& band = paceBand(1));

// The way the whole group turns from formation a to formation c: the sign of the cross term of the
// least-squares rotation about the centroids, +1 (towards the y axis) when it is zero to rounding,
// as for a line that reverses about its middle.
int groupSense(const Formation& a, const Formation& c);

// What a formation's fits reuse from one formation to the next: its neighbour queries and one list.
struct FitScratch {
  FormationNeighbours queries;
  Neighbours neighbours;
};

// The paper's predictions of every dancer at frame b from frames a and c, weights from frame b
// (eq. 3), at time u: out[i] = a[i] + paperPredictionFactor(fitLocal(a, b, c, i, radius), u)
// (c[i] - a[i]).
void predictFormation(const Formation& a, const Formation& b, const Formation& c, double u,
                      double radius, FitScratch& scratch, Formation& out);

}  // namespace samba
