// lisama.h: LISAMA, the Local Instantaneous Steady Affine Motion Approximation (paper, section 4).
//
// For dancer i and two frames a and c (formations of n points, same dancer order), fitLocal computes
// the 2x2 matrix L minimising sum_k w_k |(cP_k - cP_i) - L (aP_k - aP_i)|^2 (eq. 4, solved by eq. 7),
// with kernel weights w_k = (1 - (|bP_k - bP_i| / r)^2)^3 inside the radius r and 0 outside (eq. 3;
// their normalisation does not change L), taken from a third formation b (or averaged over a and c,
// as in SAMBA's first pass). The affinity of LISAMA maps aP_i to cP_i with linear part L, and predict
// evaluates its steady power at time u in [0, 1]: Q = aP_i + G_u(L) (cP_i - aP_i) (affine.h).
//
// Where the paper is fragile we deviate, measured in tests/native/test_samba.cpp: when the
// neighbours are close to collinear (N = sum_k w_k aV_k aV_k^T near singular, eq. 7 ill-posed), L is
// pulled towards the weighted similarity fit S by a Tikhonov term lambda |L - S|^2 with lambda up to
// 5% of tr N, fading to 0 once the shape measure 4 det N / tr(N)^2 reaches 1/4; well-spread
// neighbourhoods (three dancers in a fair triangle, any exact affinity) keep the exact eq. 7 fit.
// Thin neighbourhoods keep the pull even where an affinity explains them exactly: without it a line
// to a V diverged (rounding in the thin direction is amplified pass after pass).
// Where L has no real steady power we use S (paper, section 4), weighted by the fraction of the
// neighbours' motion it explains with linear motion for the rest, and where neither has one, or the
// dancer has no neighbour, linear motion; as L nears the matrices without a real power (a collapse,
// a flip of orientation, a half turn) the prediction blends continuously from L's towards S's, where
// the paper switches abruptly (lisama.cpp).
#pragma once

#include "choreography.h"

#include <Eigen/Core>

#include <vector>

namespace samba {

struct LocalFit {
  bool hasNeighbours = false;                             // a weighted neighbour apart at frame a
  Eigen::Matrix2d affine = Eigen::Matrix2d::Identity();  // L of eq. 7, regularised as above
  Eigen::Matrix2d similarity = Eigen::Matrix2d::Identity();
  // The fraction of the neighbours' weighted motion sum_k w_k |cP_k - cP_i|^2 that the similarity
  // fit explains (its R^2), in [0, 1].
  double similarityExplains = 1;
};

// One dancer's neighbours in a formation and their kernel weights (eq. 3): neighbour[j] with weight
// weight[j] > 0 for j < count, in increasing order, the dancer itself left out. findNeighbours
// reuses out's storage (n entries), so a frame's fits allocate nothing after the first.
struct Neighbours {
  std::vector<int> neighbour;
  std::vector<double> weight;
  int count = 0;
};
void findNeighbours(const Formation& b, int dancer, double radius, Neighbours& out);

// Weights from the dancer's neighbours (found in formation b).
LocalFit fitLocal(const Formation& a, const Formation& c, int dancer, const Neighbours& weights);
// Weights from formation b.
LocalFit fitLocal(const Formation& a, const Formation& b, const Formation& c, int dancer,
                  double radius);
// Weights averaged over formations a and c.
LocalFit fitLocalAveraged(const Formation& a, const Formation& c, int dancer, double radius);

// The position at time u of the dancer that is at pa in frame a and at pc in frame c.
Point predict(const LocalFit& fit, const Point& pa, const Point& pc, double u);

// The predictions of every dancer at frame b from frames a and c, weights from frame b (eq. 3), at
// time u: out[i] = predict(fitLocal(a, b, c, i, radius), a[i], c[i], u). scratch is reused.
void predictFormation(const Formation& a, const Formation& b, const Formation& c, double u,
                      double radius, Neighbours& scratch, Formation& out);

}  // namespace samba
