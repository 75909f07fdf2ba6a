// SPDX-License-Identifier: MIT
// lisama.h: LISAMA, the Local Instantaneous Steady Affine Motion Approximation (paper, section 4).
//
// For dancer i and two frames a and c (formations of n points, same dancer order), fitLocal computes
// the 2x2 matrix L minimising sum_k w_k |(cP_k - cP_i) - L (aP_k - aP_i)|^2 (eq. 4, solved by eq. 7),
// with kernel weights w_k = (1 - (|bP_k - bP_i| / r)^2)^3 inside the radius r and 0 outside (eq. 3;
// their normalisation does not change L), taken from a third formation b (or averaged over a and c,
// as in SAMBA's first pass). The affinity of LISAMA maps aP_i to cP_i with linear part L, and a
// prediction evaluates its steady power at time u in [0, 1]: Q = aP_i + G_u(L) (cP_i - aP_i) (affine.h).
//
// The fit. When the neighbours are thin (N = sum_k w_k aV_k aV_k^T near
// singular, eq. 7 ill-posed), L is pulled towards the weighted similarity fit S by a Tikhonov term
// lambda |L - S|^2, lambda up to 5% of tr N, fading to 0 once the shape 4 det N / tr(N)^2 reaches
// 1/4 (the brief's gate: paperAffine). For SAMBA Studio's own prediction (affine) the pull also
// acts where a direction is carried only by far, faint neighbours, and not where eq. 7 fits the
// whole group exactly (an exact affinity, as any three dancers are) unless the neighbours are
// collinear to rounding. Constants and their measurements: tuning.h.
//
// The paper's prediction (paperPredictionFactor): paperAffine's principal steady power where it has
// one, else S's, else (and with no neighbour) linear motion. It jumps where L loses its power and
// where a fit crosses a half turn, and its power rushes where a fit collapses its neighbours, so
// SAMBA's steadiness error (steadiness.h) measures with it, while the solver predicts with SAMBA
// Studio's departures from it, continuous in the fit (continuous_prediction.h).
#pragma once

#include "model/choreography.h"
#include "numerics/affine.h"
#include "solver/formation_neighbours.h"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace samba {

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

// G_u of L's steady power on a branch (affine.h), nothing where L has no real power. Halfway
// between two frames (u = 1/2) by square roots alone.
std::optional<Eigen::Matrix2d> branchFactor(const Eigen::Matrix2d& L, double u, Branch branch);

// G_u of L's principal power as one prediction of a fit took it, so that another prediction of the
// same fit takes it once: known, of which matrix, and the factor (nothing where L has no power).
struct PrincipalFactor {
  bool known = false;
  Eigen::Matrix2d of;
  std::optional<Eigen::Matrix2d> factor;
};
// Those of a fit's affine L and its similarity.
struct FitPowers {
  PrincipalFactor affine, similarity;
};

// The paper's own prediction factor (section 4, as the brief states it): G_u of the fit's principal
// steady power where it has one, else of the similarity's, else (or with no neighbour) linear motion.
// Discontinuous where the fit loses its power; the steadiness error (steadiness.h) measures with it.
// `known`: the powers another prediction of the same fit took (the same bits either way).
Eigen::Matrix2d paperPredictionFactor(const LocalFit& fit, double u, const FitPowers* known = nullptr);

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
