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
// F the frames as given (the first pass), e_b,i = kappa s_i h_b^2 / 2 with h_b the mean spacing of
// the frame times around b: a pull towards the first pass, scaled so that it means the same in
// continuous time for any number of frames, and stiffened by s_i = max(1, (l_i / (3 r))^2) for a
// dancer whose first-pass path is l_i long, more than 3 radii r (travelStiffness). A steady
// choreography (Q = P, as the paper's closed forms are) that is also the first pass solves (A)
// exactly, whatever the pull.
//
// solveAnchored solves (A) by passes of a lagged iteration: each pass takes the factors G at the
// current choreography and solves the linear system of (A) per dancer exactly (a banded LU solve
// over its path), mixed with the previous passes' corrections (Anderson
// acceleration). It stops once no sample's correction exceeds tolerance * size, or after maxPasses
// passes in all (counting the first pass). Where the iteration does not settle (12 passes that do
// not halve the largest correction, or 200 passes) it starts again from the first pass with kappa
// doubled until an attempt converges, then bisects
// kappa between the last that stalled and the least that converged, twice: the result is then the
// solution with the weakest pull, to within 2^(1/4), that the passes reach from the first pass.
// frames.positions holds the result; history[p] the paper's steadiness error (steadiness.h) after
// pass p + 1 of all attempts, the first pass's first.
#pragma once

#include "frames.h"

#include <vector>

namespace samba {

// kappa of (A): measured in docs/solver.md (100 keeps every drag family continuous and converged;
// 30 let the lines beside circles jump, 300 left the steadiness error twice as high).
constexpr double kAnchor = 100;
// How many radii a dancer's first pass may travel before its pull is stiffened (docs/solver.md):
// at 3 the turned crowds of 2000 to 10,000 dancers converge at kappa 100 (at 4.5 and 6 the turned
// 10,000 stalled and restarted), and the random dances with a dancer that travels farther are as
// steady as before.
constexpr double kTravelRadii = 3;

struct AnchoredSolve {
  int passes = 1;
  std::vector<double> history;
  double anchor = kAnchor;  // the kappa of the returned solution
  int threads = 1;          // how many shared the passes
};

// s_i of (A) for each dancer of the first pass (frames 0..m of n dancers): max(1, (l_i / (3 r))^2),
// l_i the length of dancer i's path, r the radius.
std::vector<double> travelStiffness(const std::vector<Formation>& first, double radius);

// threads: how many share each pass (0: as parallel.h threadsFor chooses); the same bits for any number.
// onPass is told each entry of history as it is made.
AnchoredSolve solveAnchored(Frames& frames, double radius, double tolerance, int maxPasses,
                            double size, int threads = 0, const PassObserver& onPass = {});

}  // namespace samba
