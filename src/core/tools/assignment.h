// SPDX-License-Identifier: MIT
// assignment.h: who goes where. The linear assignment problem, and the reassignment of a
// choreography's places that minimises the dancers' total squared travel.
//
// linearAssignment(cost, n) solves the n x n linear assignment problem: cost is row-major, cost[i * n
// + j] the cost of giving row i column j, every entry finite. It returns `column`, a permutation of
// 0..n-1 (column[i] is row i's column) whose total sum_i cost[i * n + column[i]] is the least. It is
// the shortest augmenting path method of Jonker and Volgenant in Crouse's formulation (IEEE TAES 52,
// 2016): one row is added at a time along a Dijkstra shortest path in reduced costs, with dual
// variables kept so that reduced costs stay >= 0; O(n^3) time, O(n) memory beside the costs. Ties
// go to the lowest index, so the result is the same on every run and platform (only + - and
// comparisons of the given costs).
//
// assignEndPlaces(choreography, kept) keeps every dancer's start place and who the dancers are (names,
// colours, links, settings), and permutes the places of `end` and of every key formation among the
// dancers so that the total squared travel between consecutive held formations (start, the key
// formations in time order, end), sum over transitions and dancers of |place before - place after|^2,
// is the least. The dancers of `kept` (indices, in any order, repeats allowed) keep their own place in
// every formation, as does every dancer with a pin: a pin is where that dancer passes on the way to its
// own places, drawn for its own path, so the pinned dancer's places stay with it (and the pins stay
// consistent with the key formations). Each transition's permutation can be chosen independently of
// the others (only the pairing of consecutive formations' places enters the total), so the transitions
// are solved one after another in time order, each a linear assignment of the dancers that are not
// kept to the places that are not kept, and the total is the least over all reassignments. Where two
// choices tie (a line facing a circle has many: two places one above the other are equally far,
// squared, from two places on a horizontal line), the one whose straight paths do not cross is taken:
// two dancers whose paths cross swap places when that leaves their squared travel the same. Squared
// travel is the criterion of drone-show planners (Turpin, Michael, Kumar, "CAPT", 2014): on straight
// constant-speed paths it keeps any two dancers apart at every time.
//
// The costs of a transition are held whole (m^2 doubles for m dancers that move) and the time grows as
// m^3, so at most kMaxAssignedDancers dancers may move: so many take 72 MB and seconds
// (docs/history.md); more are refused before anything is allocated.
//
// On bad input `error` names the field and `value` is unspecified: `end has 4 points, start has 5`,
// `formations[1].at has 3 points, start has 4`, `keep[0]: no dancer 7 (dancers are 0..4)`,
// `start: at most kMaxAssignedDancers dancers can be assigned places (4000 would move; keep some)`. No other
// check is made (the choreography is assumed to pass checkChoreography, validation.h). No exception is
// thrown (the WebAssembly build calls it at its boundary).
//
// totalSquaredTravel(choreography) is that total for the choreography as it is.
#pragma once

#include "model/choreography.h"

#include <string>
#include <vector>

namespace samba {

constexpr int kMaxAssignedDancers = 3000;

std::vector<int> linearAssignment(const std::vector<double>& cost, int n);

struct AssignedChoreography {
  Choreography value;
  std::string error;  // "" on success
};

AssignedChoreography assignEndPlaces(const Choreography& choreography, const std::vector<int>& kept);

double totalSquaredTravel(const Choreography& choreography);

}  // namespace samba
