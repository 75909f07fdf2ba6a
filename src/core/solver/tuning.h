// SPDX-License-Identifier: MIT
// tuning.h: every tuning constant of the solver in one place, as Box2D keeps its constants.h: each
// with what it decides, in present tense what changing it does where that was measured, and where
// the measurement is (docs/solver.md for the formulation, docs/history.md for the runs). A value
// marked "not measured against other values" is a reasoned choice that no run has compared.
//
// Changing any of them changes the solver's bits: `samba-choreo bench digest` and
// tests/data/solver-digest.json tell, and the drag, line and random benches (docs/benchmarks.md)
// measure what it did.
#pragma once

namespace samba {

// The anchored problem (A) and its solver (anchored.h, docs/solver.md)

// kappa of (A): measured in docs/solver.md (100 keeps every drag family continuous and converged;
// 30 let the lines beside circles jump, 300 left the steadiness error twice as high).
inline constexpr double kAnchor = 100;
// How many radii a dancer's first pass may travel before its pull is stiffened (docs/solver.md):
// at 3 the turned crowds of 2000 to 10,000 dancers converge at kappa 100 (at 4.5 and 6 the turned
// 10,000 stalled and restarted), and the random dances with a dancer that travels farther are as
// steady as before.
inline constexpr double kTravelRadii = 3;

// How fast, in radii per unit of the dance's time (time runs over [0, 1]), a dancer's neighbours may
// pass it in the first pass before its pull is stiffened (docs/solver.md): at 1.5 the random crowds
// of 1000 dancers converge at kappa 100 (at 3 some stall), and the drag families jump
// less; the lines to circles are less steady by up to a third.
inline constexpr double kPassingRadii = 1.5;

// Anderson acceleration keeps this many past corrections (5 took the fewest passes over the bench
// cases; 0, plain passes, cycled on a third of the random ones) and moves half of the way the mixed
// correction points (with the whole way the passes overshoot on lines beside circles).
inline constexpr int kMixedPasses = 5;
inline constexpr double kMixing = 0.5;
// An attempt whose last kStallPasses passes have not halved the largest correction of the passes
// before them, or that has run kAttemptPasses, has stalled: it starts again with kappa doubled.
// Converging passes halve it every one or two passes; stalled ones wander (without this test a
// random 30-dancer case wandered for 80 passes; 12 passes without halving catch it at 36). Waiting
// 25 passes without a new least correction takes 2.5 times as long on those; 8 lets a random
// 38-dancer drag switch kappa back and forth. Slow passes are not spared once the correction is small: such
// an attempt of randomDance(10750) (kappa 673, a 100 times finer tolerance) wandered between 1e-7
// and 3e-5 of the size for 400 passes, and sparing attempts within 1e-5 sent the random crowds'
// last attempts on to kAttemptPasses (crowd-random 2000: 413 passes against 237).
inline constexpr int kStallPasses = 12;
inline constexpr int kAttemptPasses = 200;  // a bound of last resort: no bench or test attempt reaches it
inline constexpr double kStallShare = 0.5;  // "halved"
// After a stall, the kappa returned is found to within 2^(1 / 2^kRefinements) by bisection. Over
// 492 drag families at random sizes and offsets (`samba-choreo bench drags 12`), 5 jumped more than
// once with no bisection, 2 with one, 1 with two, three or four; each costs an attempt more where
// an attempt stalls (random dances: 12.8 passes on average with none, 13.9 with two, 15.1 with four).
inline constexpr int kRefinements = 2;

// How fully a key formation's place or a pin is held to be passed as one steady motion ((K) of
// anchored.h, docs/solver.md "Pins and key formations"): fully where the dancer's straight lines
// into the place and out of it turn by up to 120 degrees (cosine -0.5); not at all where they turn
// by 150 degrees (-0.866) or more. Going back about the way it came, a dancer held to pass through ran
// past the place and back: over the 300 dances of `samba-choreo bench formations`, 24 stepped back
// near the place with (K) held fully wherever the lines turn by less than 150 degrees, at any speeds
// and at the frames' own pace (0 with no (K)). (K) predicts the place at the dancer's pace
// (frames.h), the speeds into the place and out of it weighed in: with the frames' own fraction
// instead, a dancer much slower on one side than on the other was pulled past the place and back,
// so (K) fell to nothing where one speed was under a tenth of the other (full from a fifth), and
// such dancers kinked at the place: 66 of the 300 turned by more than 60 degrees near it, against
// 36 with the pace and no such limit (on seeds 300 to 1499: 199 against 88; 7 stepping back against
// 7). Speeds under kThroughStill radii per unit time count as standing.
inline constexpr double kThroughFullCosine = -0.5;
inline constexpr double kThroughNoneCosine = -0.866;
inline constexpr double kThroughStill = 1e-3;

// Where a dancer's steady motions meet a key formation's place nearly head on, the first pass's C1
// tangent there (frames.cpp) also carries it round at kRoundingSpeed times its speed, across their
// axis and to the side its straight lines pass the place: in full where they turn straight back,
// falling to nothing where they turn by 120 degrees (the cosine of half the turn at kRoundingCosine),
// and only where the straight lines themselves turn by less (their half-turn cosine from 0 up to
// kRoundingCosine). Over `samba-choreo bench formations` (docs/solver.md; docs/history.md has the
// sweep): 12 of 300, 13 of 432 turning by more than 60 degrees near the place, 14 of seeds 300 to
// 1499, against 30, 26 and 60 without it, and 15, 14 and 19 at its speed (1): the passes take the
// dancer's speed at the place back to within 1.54 times its speed three frames away, and the drags
// of key-formation families jumped less (2 and 3 of 42 families more than once, against 3 and 4 at
// its speed and 3 and 3 without the term).
inline constexpr double kRoundingCosine = 0.5;
inline constexpr double kRoundingSpeed = 1.5;

// Near a held place (K) holds, the pull towards the first pass is up to 1 + kNearKnotPull times as
// strong, falling smoothly to 1 at kNearKnotTime of the dance's time from it (stiffenNearKnots,
// anchored.h): the first pass turns the path over the whole transitions on either side, the passes
// alone turned it at the frame beside the place where the dancers change speed there. Measured with
// `samba-choreo bench formations` (300 dances through a key formation; the lines, circles, blocks
// and V's of docs/solver.md): 5 and 0.2: 66 of 300 and 88 of 432 turning by more than 60 degrees near
// the place, against 104 and 145 with no stiffening; 5 and 0.1: 77 and 114, the line of 30 through
// a V 62.7 degrees; 10 and 0.15: 64 and 80, the line of 30 64.1; by frames (three on either side)
// rather than time, 5: 65 and 83, but the frames beside a place change as its time crosses another
// frame's.
inline constexpr double kNearKnotPull = 5;
inline constexpr double kNearKnotTime = 0.2;

// The prediction (continuous_prediction.h; docs/solver.md, "The prediction")

// Below this total kernel weight (one neighbour at 95% of the radius) the prediction blends towards
// linear motion, reached with no neighbour: a lone neighbour entering the radius would otherwise
// decide the whole fit at once.
inline constexpr double kLeastWeight = 1e-3;

// Below this shape measure 4 det N / tr(N)^2 (0 for collinear neighbours, 1 for isotropic ones) the
// fit is pulled towards the similarity fit, fully at 0, unless eq. 7 explains the
// neighbours' motion relative to the dancer to within kExactFit of it (an exact affinity, such as
// any three dancers', which the pull would bend: a thin triangle missed SAM by up to 27 units) and
// they are not collinear to rounding (kCollinear: a neighbour on a line, or so faint beside the
// other that N's condition passes 1e8; a SAM triangle with a faint far vertex reached 1e-4).
inline constexpr double kShapeGate = 0.25;
inline constexpr double kPull = 0.05;  // of tr N at shape 0; not measured against other values
inline constexpr double kExactFit = 1e-10;
inline constexpr double kCollinear = 1e-8;
// The same pull where the neighbours are well spread only through far, faint ones: below this
// shape of the directions alone, sum_k w_k va_k va_k^T / |va_k|^2. A far neighbour at the rim of the
// radius weighs little but has a long lever (|va|^2 in N), so such fits swing as it moves: a random
// 11-dancer dance cycled for ever between two fits of one sample, 12 units apart (docs/solver.md).
// Exact affinities keep eq. 7 unless one neighbour's direction carries under 1.3% of the weight.
inline constexpr double kDirectionGate = 0.05;
// A fit that collapses its neighbours towards a line or a point moves the dancer at an even pace
// instead of by its steady power (steadyShare): fully below a quarter of these, not at all above
// them. kEvenPaceBelow bounds the smaller eigenvalue (or complex modulus): an exponential pace
// from 1 to lambda over 31 steps puts 3.0 times the mean step into the first at lambda = 0.05, so
// above it the power keeps every dancer's fastest step within 3 times its mean. kThinBelow bounds
// the thinness, the smaller singular value over the larger (1 / 33 of the larger): blocks going to
// lines row by row, whose fits shear as they collapse, jumped by 10 units on half-unit drags with
// the eigenvalue alone (docs/solver.md).
inline constexpr double kEvenPaceBelow = 0.05;
inline constexpr double kThinBelow = 0.03;
// Between nearby frames the band kEvenPaceBelow^span is narrow (0.75 to 0.82 for neighbouring frames
// of 31), and fits near a collinear start or a fold crossed it within one pass: its low end is kept
// at least a factor e below its high end (0.30 there). Without that floor, lines beside circles
// stall and restart on drags (up to 146 passes) and mirrored groups move by up to 6% of their size
// under a 100 times finer tolerance; with e^-2, 16 of 960 mirrored groups do.
inline constexpr double kLeastPaceBand = 0.36787944117144233;  // 1 / e, to the last bit
// The similarity's power, where the prediction falls back on it, counts from kThinBelow of
// thinness and fully from this (fallbackShare).
inline constexpr double kThickFrom = 0.3;
// Where complex eigenvalues of a fit turning by more than a quarter meet on the negative axis, its
// power blows up: within this normality margin (see powerMargin) the prediction blends from the
// fit's power to the similarity's. The paper switches abruptly. Every exact affinity of the tested
// range (stretches to 5:1 either way, shears to 2, turns to 170 degrees, scales 0.05 to 8, mixed)
// but 1 in 20,000 lies above it (least 0.029).
inline constexpr double kNormalityMargin = 0.03;
// A loose fit's normality margin widens as it explains less of its neighbours' motion, linearly from
// kNormalityMargin for an exact fit to kLooseNormalityMargin at kExplainsNothing (where the affine
// fit stops counting), so exact affinities keep their power. A loose fit near a half turn (in the
// random 2000-dancer crowd of the bench, one explaining 74%) has complex eigenvalues that become real
// as D crosses 0 by 1e-4 of |N|^2 / 2 from pass to pass; with the exact fits' margin its G moved by
// 0.14 over that, and the crowd stalled at every kappa up to 25,600 (docs/history.md).
inline constexpr double kLooseNormalityMargin = 1;
// Keeps the margin near 0 within about 0.06 degrees of -c I, where the half turn has no one axis
// and the similarity's turn takes over (powerMargin); not measured against other values.
inline constexpr double kScalarTurn = 1e-6;
// The affine fit counts as far as it explains its neighbours' motion: not at all below 30%, fully
// from 80% (smoothly between). A loose fit near the loss of its power swung a random dance's dancer
// by 29 units on a drag of half a unit.
inline constexpr double kExplainsNothing = 0.3;
inline constexpr double kExplainsAll = 0.8;
// The affine fit counts as far as it rests on more than two neighbours in effect: not at all at 1.3
// (one neighbour, or two of which one is faint), half at 2 (two alike), fully from 2.7. A fit of two
// neighbours explains any motion of theirs, so each of them moves it as much as the motion does: an
// edge dancer of a 1000-dancer crowd whose two neighbours lay nearly side by side was predicted
// squeezed across by 0.1 to 0.8 from pass to pass and held the crowd at 51 passes without this
// count (15 with it), and 4 of 200 random pairs of 20 to 40 dancers took more than 30 passes (none
// with it; the paper's error is 0.318 of the first pass's over them with it, 0.293 without, as the
// paper follows such fits).
inline constexpr double kFewestNeighbours = 1.3;
inline constexpr double kEnoughNeighbours = 2.7;
// The prediction strays from linear motion by at most about kStray * e / (1 - e) chords, e being
// the share of the neighbours' motion its fit explains: exact fits are untouched, a loose one near
// a half turn threw a dancer half the stage's size off it.
inline constexpr double kStray = 0.05;
// Near a half turn both ways round are nearly as short, and the steady power of a fit there is
// ill-conditioned: its logarithm moves by about 1 / sin(theta) times a change of the fit. From
// kHalfTurnBand short of a half turn to half the band short of it the prediction goes over from the
// affine fit's power to its similarity's (halfTurnShare), whose turn is well-conditioned and which equals
// the affine fit's on a rigid motion; and every fit or similarity turns the way the whole group
// turns (groupSense) up to half the band past the half turn, its own way from the band past it on
// (groupWayShare). A rigid group then keeps its exact power for any turn either way, neighbours whose
// fits straddle pi go round together, and a line reversed in place turns as a circle about its
// middle, which the stage's box bends back (containment.h). Blending both ways round across the half
// turn instead (0.55 the group's way at it) shrinks a rigid group turned by 179 degrees to a quarter
// of its radius halfway; following the affine fit's power up to the half turn makes a grid turned by
// 178 degrees jump on 19 of 19 half-unit drags of one end place.
inline constexpr double kHalfTurnBand = 10 * 3.14159265358979323846 / 180;  // 10 degrees

// The steady power (affine.h): where divided differences change formula

// Above this separation of the eigenvalues (relative to their size), divided differences over the two
// eigenvalues lose at most ~1e-13; below it, both eigenvalues are treated as one cluster.
inline constexpr double kSeparated = 1e-3;
// Beyond this distance of the clustered eigenvalues from 1, dividing by L - I loses at most ~1e-13.
inline constexpr double kAwayFromOne = 2e-3;

// The stage (containment.h), in units of the held places' box diagonal D

// Of D. kContainmentLimit is the product's promise: no sample farther out. The onset leaves the paper's motion alone nearly
// everywhere (at 0.2 the map touches 2 of 1000 randomDance dances, 2 of the 40 pairs and 4 of the
// 112 affinities of the closed-form tests) and still bends the few it touches over a band of 0.05.
inline constexpr double kContainmentOnset = 0.2;
inline constexpr double kContainmentLimit = 0.25;

// Apart (separation.h; docs/solver.md, "Apart")

// A pair closer than (1 - kSeparationSlack) of its target is pushed towards the straight lines: each
// round raises both dancers' beta by up to kSeparationGain times the pair's shortfall
// (1 - distance / target), growing smoothly from nothing at that edge to all of it from
// (1 - kSeparationShort) of the target down, so that beta grows continuously as a drag brings the
// pair closer. The rounds go on while they raise some beta at all (a round that raises by e moves a
// sample by at most e of its way to its straight line, so where the rounds stop moves the paths
// continuously), at most kSeparationRounds unless a pair is still closer than
// (1 - kSeparationShort) of its target. Slacks of 0.02 and 0.05 raised beta on three times as many
// samples of the drag families, and with them three families jumped on more than one of 19
// half-unit drags; gains of 1 and 3, four and six.
inline constexpr double kSeparationSlack = 0.06;
inline constexpr double kSeparationShort = 0.09;
inline constexpr double kSeparationGain = 0.5;
// How far in the dance's time either side of the pair's closest approach beta is raised, falling off
// smoothly: the blend's own speed is beta' |L - S|, which a short window makes a rush (at 0.25, the
// drag families jumped more).
inline constexpr double kSeparationWindow = 0.4;
// After this many rounds a dancer still closer than (1 - kSeparationShort) of a target goes straight
// for the whole dance; on its straight line it keeps every target with any dancer also on its own.
inline constexpr int kSeparationRounds = 30;
// The rounds measure a list of the pairs within (1 + kSeparationListMargin) of the limit, listed again
// for a dancer on an interval where it has moved by kSeparationRelist of the margin since (at most a
// quarter, so that a pair not listed has not closed the margin: the same pairs as a scan of every
// pair). keepApart on the random crowd of 10,000 took 2.5 s at 0.1, 2.9 at 0.25, 3.4 at 0.5 and 4.5
// at 1 (a larger margin lists more pairs, a smaller one lists them again more often); 600 random
// dances' solves with it 3.3 s in all at 0.1 to 0.5, 3.6 at 1 (one run each; 3.5 s with a scan of
// every pair in each round).
inline constexpr double kSeparationListMargin = 0.1;
inline constexpr double kSeparationRelist = 0.24;

}  // namespace samba
