// SPDX-License-Identifier: MIT
// samples.h: sample choreographies, built the same way on every platform: the cases `samba-choreo
// bench` times (and bench-wasm.mjs, through the WebAssembly module), the families the solver's
// tests drag and solve, and random dances of every kind a choreographer makes.
//
// Every case is n dancers on a 400 x 400 stage (coordinates in [0, 400]) with 30 intermediate frames,
// radius 150 and the other settings at their defaults (SAMBA, halving spread from 8, step 0.5,
// tolerance 1e-6, at most 1000 passes); links are the default chain.
//   "line-circle": dancer i from evenly spaced on the horizontal line y = 200, x in [40, 360], to
//                  evenly spaced on the circle of radius 150 about (200, 200), at angle 2 pi i / n.
//   "random":      start and end drawn uniformly on the stage from std::mt19937_64 seeded with
//                  kBenchSeed (all n start points, then all n end points, x before y).
// The circle uses the core's own sin and cos (core/elementary.h; glibc's and Emscripten's differ in
// the last bit), so the native and the WebAssembly builds time bit-identical inputs. No timing and no
// I/O here: the caller runs and times the cases.
#pragma once

#include "core/model/choreography.h"

#include <cstdint>
#include <string>
#include <vector>

namespace samba {

constexpr std::uint64_t kBenchSeed = 20120101;

struct BenchCase {
  std::string name;  // "line-circle" or "random"
  Choreography choreography;
};

// Maps 64 random bits to [0, 1) with the top 53 bits, the same on every platform (unlike
// std::uniform_real_distribution, whose algorithm the standard leaves open).
double unitInterval(std::uint64_t bits);


// Dances through key formations, for the turn measurement of `samba-choreo bench formations`:
//   "line-circle-v": n dancers from a line (y = 400) to the circle (t = 0.5) to a V above the stage
//                    (y from -200 to -120), 30 frames.
//   "random-3":      n dancers through three random key formations (t = 0.25, 0.5, 0.75).
std::vector<BenchCase> formationDances();
// A dance through one key formation of another shape (seed decides all): 3 to 30 dancers going from
// a line, a circle, a block, a V or a random group, through one of the other four at t in [0.2, 0.8],
// to any of the five, each placed, sized and turned at random on the stage; in every other seed the
// key formation's places are dealt to the dancers in a random order. 30 frames, radius 150.
Choreography keyFormationDance(std::uint64_t seed);

Choreography lineToCircle(int dancers);
Choreography randomPair(int dancers, std::uint64_t seed);

// A line of n dancers at y = lineY from x = 40 to 360, ending on a circle about (cx, cy) of radius R,
// dancer i at angle 2 pi i / n: below the circle when lineY < cy - R (the fits near a half turn).
Choreography lineBesideCircle(int dancers, double lineY, double cx, double cy, double radius);
// A line of n dancers at y = 200 from x = 40 to 360 whose dancers end in the reverse order, moved by dy.
Choreography reversedLine(int dancers, double dy);
// Figure 7: two clusters of 8 that swap sides, gap apart (a random offset in [-40, 40] per dancer).
Choreography twoClusters(std::uint64_t seed, double gap);
// A 4 x 4 grid (spacing 60) that moves by 300 and turns by `angle`.
Choreography gridToTurnedGrid(double angle);
// A random dance of the kinds the solver must survive (seed decides all): 1 to 60 dancers on a 400 x
// 400 stage, at random; ending on one spot (or starting there); from a line; a line reversed and
// moved; barely moving (by 0.01); a line to a circle; from a small corner to the whole stage; a
// third of them with one to three pins.
Choreography randomDance(std::uint64_t seed);
// The property test's dances (tests/native/solver/test_property.cpp): randomDance's kinds with 1 to
// 200 dancers, and of a quarter of them one to three key formations (at random places, or between
// start and end moved at random); then, for one in eight each, the dance scaled up so that its
// coordinates reach the limit of validation.h (1e7), scaled down by 1e-6, or moved to the limit
// with its size kept, the radius scaled alike or kept. Valid by validation.h for every seed.
Choreography propertyDance(std::uint64_t seed);

// The formations a choreographer drags, for the continuity measurement (`samba-choreo bench
// drags`, tests/native/solver/test_samba.cpp): lines beside circles of several sizes and offsets
// (the first is the line of 11 below the circle about (200, 270) of radius 105), a line through its
// circle, random pairs of 10 to 40 dancers, two clusters passing each other, a grid to a turned grid,
// reversed lines.
struct NamedChoreography {
  std::string name;
  Choreography choreography;
};
std::vector<NamedChoreography> dragFamilies();
// The same kinds at sizes and offsets drawn from seed (std::mt19937_64), so that the continuity
// measured is not that of a few chosen cases: 12 lines of 8 to 30 beside circles (line at y 40 to
// 100, centre x 150 to 250 and y 220 to 320, radius 70 to 140), 20 random pairs of 10 to 40 dancers,
// 3 pairs of clusters (gap 300 to 600), 3 grids turned by 0.3 to 3.1 and 3 reversed lines of 6 to
// 16 moved by 0 to 150; each named with its parameters.
std::vector<NamedChoreography> dragVariants(std::uint64_t seed);

// Formations a choreographer starts from or ends on, going to a straight line: a block of rows x
// columns (spacing apart) to a line of rows * columns (lineSpacing apart) across its centre, the
// dancers taking the line's places row by row, column by column, or row by row turning back at the
// end of each row (snake); a circle of n (radius about the same centre) to a line, in the circle's
// order; a hollow square of 4 (side - 1) dancers (spacing apart) to a line, going round. `reverse`
// swaps start and end (the line goes to the block). 30 frames, radius 150.
enum class LineOrder { Rows, Columns, Snake };
Choreography blockToLine(int rows, int columns, double spacing, double lineSpacing, LineOrder order, bool reverse);
Choreography circleToLine(int dancers, double radius, double lineSpacing, bool reverse);
Choreography squareToLine(int side, double spacing, double lineSpacing, bool reverse);
// A group within the radius turned rigidly by `degrees` (either way) about a point near its centre and
// moved: a circle of n (radius 60), a triangle, or n dancers at random in a disc of radius 60.
enum class RigidShape { Circle, Triangle, Random };
Choreography rigidTurn(RigidShape shape, int dancers, double degrees, std::uint64_t seed);
// Two lines of n (40 apart, 120 long) that pass through each other: the upper one moves down by
// 2 * gap, the lower one up, each keeping its order.
Choreography linesPassing(int dancers, double gap);
// n dancers at random within a disc of radius 60 whose end is their start mirrored across a line
// through the disc's centre at `degrees` (a reflection: the fit's determinant is negative), moved
// by (shift, 0).
Choreography mirroredGroup(int dancers, double degrees, double shift, std::uint64_t seed);
// `samba-choreo bench lines`: blocks of 3 x 3 to 8 x 8 in every order, circles and hollow squares
// going to lines and back, at the line's spacing equal to the formation's and at half of it.
std::vector<NamedChoreography> lineFamilies();
// The same kinds at sizes, spacings and offsets drawn from seed (std::mt19937_64): blocks of 2 to 9
// rows and columns, circles of 5 to 40 of radius 40 to 200, squares of side 3 to 8, the line's
// spacing 0.3 to 1.5 times the formation's and its centre moved by up to 200.
std::vector<NamedChoreography> lineVariants(std::uint64_t seed);
// `samba-choreo bench formations`: 432 dances of lines, circles, blocks and V's facing the front
// (not turned), from one at the bottom of the stage (y = 330) through a key formation of another
// shape in the middle (t = 0.3, 0.5 or 0.7) to any of the four at the top (y = 70), of 6, 12 and 25
// dancers (30 apart, 24 for 25), each dancer taking the same place in every formation's order.
std::vector<NamedChoreography> frontFormationDances();

// The cases in the order bench prints them: for 10, 30, 100 and 300 dancers, line-circle then random.
std::vector<BenchCase> benchCases();

// Crowds at a constant density, about 10 dancers within the radius (150) of each: n dancers drawn
// uniformly on a square of side sqrt(n pi 150^2 / 10), 30 frames.
//   "crowd-turn":   the crowd shrunk to 0.7 and turned by 0.6 about the square's centre, each dancer
//                   then moved by up to a tenth of the spacing at random (so the fits are not exact);
//   "crowd-random": start and end drawn at random on the square.
// For 250, 500, 1000, 2000, 4000 and 10,000 dancers, turn then random.
std::vector<BenchCase> crowdCases();
Choreography crowd(int dancers, bool turned, std::uint64_t seed);

}  // namespace samba
