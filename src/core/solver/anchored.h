// SPDX-License-Identifier: MIT
// anchored.h: SAMBA Studio's steadied choreography, the solution of the anchored steadiness problem
// (docs/solver.md gives the formulation, why it is well posed and how it reduces to the paper's
// closed forms).
//
// Unknowns: the samples P_b,i (frame b, dancer i) that are not held (frames.h). The spread-1 LISAMA
// prediction of a sample from its neighbours in the frames before and after it is
//     Q_b,i(P) = P_b-1,i + G_b,i(P) (P_b+1,i - P_b-1,i),
// G the factor of lisama.h's predictionFactor (weights from frame b, time u of frame b between its
// neighbours). The solution satisfies, for every sample not held,
//     (1 + e_b,i) P_b,i = Q_b,i(P) + e_b,i F_b,i,                                        (A)
// F the frames as given (the first pass), e_b,i = kappa s_i c_b,i h_b^2 / 2 with h_b the mean
// spacing of the frame times around b: a pull towards the first pass, scaled so that it means the
// same in continuous time for any number of frames, stiffened by s_i = max(1, (l_i / (3 r))^2) for a
// dancer whose first-pass path is l_i long, more than 3 radii r (travelStiffness), and by
// c_b,i = max(1, (v_b,i / (1.5 r))^2) where the first pass's neighbours pass the dancer at a mean
// speed v_b,i of more than 1.5 radii per unit of the dance's time (passingStiffness). A steady
// choreography (Q = P, as the paper's closed forms are) that is also the first pass solves (A)
// exactly, whatever the pull.
// At a key formation's or a pin's frame k, where dancer i's samples at k - 1 and k + 1 are free, its
// held place has an equation too: its own prediction r = P_k-1,i + G_k,i (P_k+1,i - P_k-1,i) - P_k,i is added, as
// the gradient of mu |r|^2 / 2 by those two samples, to their equations (A)                      (K)
// (mu = frames.through, by how much the straight lines into the place and out of it agree; G_k,i the
// place's factor at the dancer's pace, frames.pace, not at the frames' own time of it), so that
// the path passes its place as one steady motion, not at the two velocities of the transitions on
// either side. A steady choreography through its key places (r = 0) still solves both.
//
// solveAnchored solves (A) by passes of a lagged iteration: each pass takes the factors G at the
// current choreography and solves the linear system of (A) per dancer exactly (a banded LU solve
// over its path), mixed with the previous passes' corrections (Anderson
// acceleration). It stops once no sample's correction exceeds tolerance * size, or after maxPasses
// passes in all (counting the first pass). Where the iteration does not settle (12 passes that do
// not halve the largest correction, or 200 passes) it starts again from the first pass with kappa
// doubled until an attempt converges, then bisects
// kappa between the last that stalled and the least that converged, twice (kappa_search.h): the
// result is then the solution with the weakest pull, to within 2^(1/4), that the passes reach from
// the first pass.
// frames.positions holds the result; history[p] the paper's steadiness error (steadiness.h) after
// pass p + 1 of all attempts, the first pass's first.
#pragma once

#include "solver/frames.h"
#include "solver/tuning.h"

#include <vector>

namespace samba {

struct AnchoredSolve {
  int passes = 1;
  std::vector<double> history;
  double anchor = kAnchor;  // the kappa of the returned solution
  int threads = 1;          // how many shared the passes
};

// s_i of (A) for each dancer of the first pass (frames 0..m of n dancers): max(1, (l_i / (3 r))^2),
// l_i the length of dancer i's path, r the radius.
std::vector<double> travelStiffness(const std::vector<Formation>& first, double radius);

// c_b,i of (A) for dancer i at frame b of the first pass, from the formations before and after it
// (frames b - 1 and b + 1, dt apart in time) and its neighbours at frame b (their kernel weights w_k):
// max(1, (v / (1.5 r))^2) with v^2 = sum_k w_k |V_k - V_i|^2 / max(sum_k w_k, kLeastWeight),
// V = (after - before) / dt. The floor is the prediction's own (lisama.h): a lone faint neighbour
// counts as little here as in the fit, so c is continuous as neighbours enter the radius.
double passingStiffness(const Formation& before, const Formation& after, double dt, int dancer,
                        const Neighbours& neighbours, double radius);

// Multiplies stiffness (frame-major, one per sample: c_b,i of (A)) by how much more the pull of (A)
// holds dancer i's sample at frame b near its held places that (K) holds (docs/solver.md, "Pins and
// key formations"): 1 + kNearKnotPull mu_k smoothStep(1 - |t_b - t_k| / kNearKnotTime), the largest
// over its held places k, mu_k = frames.through; 1 (nothing changed) without any. The first pass
// turns a path through such a place over the whole transitions on either side of it (its C1 step),
// and the steadied paths keep nearer that there.
void stiffenNearKnots(const Frames& frames, std::vector<double>& stiffness);

// threads: how many share each pass (0: as parallel.h threadsFor chooses); the same bits for any number.
// onPass is told each entry of history as it is made.
AnchoredSolve solveAnchored(Frames& frames, double radius, double tolerance, int maxPasses,
                            double size, int threads = 0, const PassObserver& onPass = {});

}  // namespace samba
