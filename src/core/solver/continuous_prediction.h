// SPDX-License-Identifier: MIT
// continuous_prediction.h: SAMBA Studio's LISAMA prediction, which the solver (anchored.h) predicts
// with: continuous in the fit, and equal to the paper's (lisama.h, paperPredictionFactor) wherever
// the fit is a steady motion a performer can dance. Its departures from the paper's:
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

#include "model/choreography.h"
#include "paper/lisama.h"

#include <Eigen/Core>

namespace samba {

// Which LISAMA predicts: SAMBA Studio's, continuous in the fit (predictionFactor), or the paper's
// own (paperPredictionFactor).
enum class Prediction { Continuous, Paper };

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

}  // namespace samba
