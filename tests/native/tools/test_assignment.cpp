// SPDX-License-Identifier: MIT
// test_assignment.cpp: the linear assignment against brute force over every permutation, and the
// reassignment of a choreography's places: least total travel (against every joint reassignment),
// kept and pinned dancers in their places, the same places in another order, no crossing paths on a
// line to a circle, bad input named.
#include "core/model/validation.h"
#include "core/tools/assignment.h"
#include "samples/samples.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace samba;

namespace {

double totalCost(const std::vector<double>& cost, int n, const std::vector<int>& column) {
  double total = 0;
  for (int i = 0; i < n; ++i) total += cost[size_t(i) * n + column[i]];
  return total;
}

double bruteForceLeast(const std::vector<double>& cost, int n) {
  std::vector<int> column(n);
  std::iota(column.begin(), column.end(), 0);
  double least = totalCost(cost, n, column);
  while (std::next_permutation(column.begin(), column.end()))
    least = std::min(least, totalCost(cost, n, column));
  return least;
}

bool isPermutation(std::vector<int> column, int n) {
  std::sort(column.begin(), column.end());
  for (int i = 0; i < n; ++i)
    if (column[i] != i) return false;
  return true;
}

Formation randomFormation(std::mt19937_64& random, int n) {
  std::uniform_real_distribution<double> coordinate(0, 400);
  Formation f(n);
  for (Point& p : f) p = {coordinate(random), coordinate(random)};
  return f;
}

// Whether the segments pq and rs cross at a point inside both (touching ends do not count).
bool cross(const Point& p, const Point& q, const Point& r, const Point& s) {
  auto side = [](const Point& a, const Point& b, const Point& c) {
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return (det > 1e-9) - (det < -1e-9);
  };
  return side(p, q, r) * side(p, q, s) < 0 && side(r, s, p) * side(r, s, q) < 0;
}

int crossings(const Choreography& c) {
  int count = 0;
  for (size_t i = 0; i < c.start.size(); ++i)
    for (size_t j = i + 1; j < c.start.size(); ++j)
      count += cross(c.start[i], c.end[i], c.start[j], c.end[j]);
  return count;
}

std::vector<Point> sortedPlaces(Formation f) {
  std::sort(f.begin(), f.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  return f;
}

}  // namespace

TEST_CASE("linear assignment: least total against every permutation, n = 1..8") {
  std::mt19937_64 random(7);
  for (int n = 1; n <= 8; ++n) {
    const int seeds = n <= 6 ? 60 : 12;
    for (int seed = 0; seed < seeds; ++seed) {
      std::vector<double> cost(size_t(n) * n);
      // Half the cases with small integer costs: many ties, and equal totals of different choices.
      if (seed % 2) {
        std::uniform_int_distribution<int> small(0, 3);
        for (double& c : cost) c = small(random);
      } else {
        std::uniform_real_distribution<double> any(-50, 100);
        for (double& c : cost) c = any(random);
      }
      const std::vector<int> column = linearAssignment(cost, n);
      REQUIRE(column.size() == size_t(n));
      REQUIRE(isPermutation(column, n));
      CHECK(totalCost(cost, n, column) == doctest::Approx(bruteForceLeast(cost, n)).epsilon(1e-12));
    }
  }
}

TEST_CASE("linear assignment: the identity when the diagonal is free, and none for no rows") {
  const int n = 5;
  std::vector<double> cost(n * n, 1);
  for (int i = 0; i < n; ++i) cost[i * n + i] = 0;
  CHECK(linearAssignment(cost, n) == std::vector<int>{0, 1, 2, 3, 4});
  CHECK(linearAssignment({}, 0).empty());
}

TEST_CASE("assignEndPlaces: least total travel over every joint reassignment, kept and pinned stay") {
  std::mt19937_64 random(11);
  for (int seed = 0; seed < 40; ++seed) {
    const int n = 3 + seed % 4;  // 3..6 dancers
    Choreography c;
    c.start = randomFormation(random, n);
    c.end = randomFormation(random, n);
    c.formations.push_back({0.5, randomFormation(random, n)});
    std::vector<int> kept;
    if (seed % 3 == 1) kept = {n - 1};
    if (seed % 3 == 2) c.pins.push_back({0, 0.25, Point(200, 200)});
    REQUIRE(checkChoreography(c) == "");

    const AssignedChoreography assigned = assignEndPlaces(c, kept);
    REQUIRE(assigned.error == "");
    const Choreography& a = assigned.value;
    // Start untouched; the other formations the same places in some order.
    CHECK(a.start == c.start);
    CHECK(sortedPlaces(a.end) == sortedPlaces(c.end));
    CHECK(sortedPlaces(a.formations[0].at) == sortedPlaces(c.formations[0].at));
    std::vector<int> stay = kept;
    for (const Pin& pin : c.pins) stay.push_back(pin.dancer);
    for (int i : stay) {
      CHECK(a.end[i] == c.end[i]);
      CHECK(a.formations[0].at[i] == c.formations[0].at[i]);
    }
    CHECK(checkChoreography(a) == "");

    // The oracle: every permutation of the key formation's places times every permutation of the
    // end's, among the dancers that may move.
    std::vector<int> movable;
    for (int i = 0; i < n; ++i)
      if (std::find(stay.begin(), stay.end(), i) == stay.end()) movable.push_back(i);
    std::vector<int> middle = movable;
    double least = totalSquaredTravel(c);
    do {
      std::vector<int> last = movable;
      do {
        Choreography trial = c;
        for (size_t k = 0; k < movable.size(); ++k) {
          trial.formations[0].at[movable[k]] = c.formations[0].at[middle[k]];
          trial.end[movable[k]] = c.end[last[k]];
        }
        least = std::min(least, totalSquaredTravel(trial));
      } while (std::next_permutation(last.begin(), last.end()));
    } while (std::next_permutation(middle.begin(), middle.end()));
    CHECK(totalSquaredTravel(a) == doctest::Approx(least).epsilon(1e-12));
  }
}

// Pairs of dancers whose straight paths cross although exchanging their end places would not add
// squared travel.
int needlessCrossings(const Choreography& c) {
  int count = 0;
  for (size_t i = 0; i < c.start.size(); ++i)
    for (size_t j = i + 1; j < c.start.size(); ++j) {
      const double kept = (c.start[i] - c.end[i]).squaredNorm() + (c.start[j] - c.end[j]).squaredNorm();
      const double exchanged = (c.start[i] - c.end[j]).squaredNorm() + (c.start[j] - c.end[i]).squaredNorm();
      count += cross(c.start[i], c.end[i], c.start[j], c.end[j]) && exchanged <= kept * (1 + 1e-12);
    }
  return count;
}

TEST_CASE("assignEndPlaces: a line through a circle's centre to the circle crosses no path after") {
  for (int n : {8, 12, 30, 100}) {
    const Choreography c = lineToCircle(n);
    REQUIRE(crossings(c) > 0);
    const AssignedChoreography assigned = assignEndPlaces(c, {});
    REQUIRE(assigned.error == "");
    CHECK(crossings(assigned.value) == 0);
    CHECK(totalSquaredTravel(assigned.value) < totalSquaredTravel(c));
    // Optimal already: assigning again finds no less travel; the same input gives the same output.
    CHECK(totalSquaredTravel(assignEndPlaces(assigned.value, {}).value) ==
          doctest::Approx(totalSquaredTravel(assigned.value)).epsilon(1e-12));
    CHECK(assignEndPlaces(c, {}).value.end == assigned.value.end);
  }
}

TEST_CASE("assignEndPlaces: a line below a circle: crossings only where the least squared travel needs them") {
  // Two places of the circle straight above one another are equally far, squared, from two places of
  // the line: the tie goes to the uncrossed pair. Near the line's ends the least squared travel
  // itself crosses a few paths (exchanging two of them would add about 2% to their squared travel).
  for (int n : {8, 12, 30}) {
    for (const Choreography& c : {lineBesideCircle(n, 380, 200, 180, 150), lineBesideCircle(n, 300, 200, 150, 100)}) {
      const Choreography a = assignEndPlaces(c, {}).value;
      CAPTURE(n);
      CHECK(needlessCrossings(a) == 0);
      CAPTURE(crossings(c));
      CHECK(crossings(a) * 10 <= crossings(c));
    }
  }
}

TEST_CASE("assignEndPlaces: names, colours, links and settings stay with the dancers") {
  Choreography c = lineToCircle(6);
  c.dancers.assign(6, Dancer{"x", "#123"});
  c.dancers[2].name = "Ana";
  c.settings.frames = 12;
  const Choreography a = assignEndPlaces(c, {2}).value;
  CHECK(a.dancers[2].name == "Ana");
  CHECK(a.links == c.links);
  CHECK(a.settings.frames == 12);
  CHECK(a.end[2] == c.end[2]);
}

TEST_CASE("assignEndPlaces: bad input names the field") {
  Choreography c = lineToCircle(5);
  CHECK(assignEndPlaces(c, {0, 5}).error == "keep[1]: no dancer 5 (dancers are 0..4)");
  CHECK(assignEndPlaces(c, {-1}).error == "keep[0]: no dancer -1 (dancers are 0..4)");
  Choreography shortEnd = c;
  shortEnd.end.pop_back();
  CHECK(assignEndPlaces(shortEnd, {}).error == "end has 4 points, start has 5");
  Choreography shortFormation = c;
  shortFormation.formations.push_back({0.3, c.end});
  shortFormation.formations.push_back({0.6, Formation(3, Point(1, 1))});
  CHECK(assignEndPlaces(shortFormation, {}).error == "formations[1].at has 3 points, start has 5");
  // Too many dancers to move: refused before the costs are allocated.
  const Choreography large = randomPair(kMaxAssignedDancers + 2, 1);
  CHECK(assignEndPlaces(large, {}).error ==
        "start: at most 3000 dancers can be assigned places (3002 would move; keep some)");
}
