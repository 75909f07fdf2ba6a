// SPDX-License-Identifier: MIT
// The grid's neighbours, plain and averaged over two formations (SAMBA's first pass), against the
// brute-force search: the same dancers, weights and order.
#include "core/solver/reused_neighbours.h"

#include <doctest/doctest.h>

#include <limits>
#include <random>

using namespace samba;

namespace {

void checkSame(const Neighbours& grid, const Neighbours& brute) {
  REQUIRE(grid.count == brute.count);
  for (int j = 0; j < grid.count; ++j) {
    CHECK(grid.neighbour[j] == brute.neighbour[j]);
    CHECK(grid.weight[j] == brute.weight[j]);
  }
}

// SAMBA's first pass's weights by brute force, straight from their definition (neighbours.h): every
// other dancer in increasing order, at (w_a + w_c) / 2 of eq. 3's kernel in formations a and c, kept
// where that is above 0.
void averagedByEveryDancer(const Formation& a, const Formation& c, int dancer, double radius, Neighbours& out) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  out.neighbour.clear();
  out.weight.clear();
  for (int k = 0; k < static_cast<int>(a.size()); ++k) {
    const double w = (kernelWeight(a[dancer], a[k], r2, inverseR2) + kernelWeight(c[dancer], c[k], r2, inverseR2)) / 2;
    if (k == dancer || !(w > 0)) continue;
    out.neighbour.push_back(k);
    out.weight.push_back(w);
  }
  out.count = static_cast<int>(out.neighbour.size());
}

}  // namespace

TEST_CASE("a dancer's neighbours are those inside the radius, with eq. 3's weights, in order") {
  const Formation b{Point(0, 0), Point(100, 0), Point(0, 149.9), Point(0, 150), Point(60, 80),
                    Point(0, 0)};
  Neighbours found;
  for (int i = 0; i < static_cast<int>(b.size()); ++i) {
    findNeighbours(b, i, 150, found);
    std::vector<int> expected;
    for (int k = 0; k < static_cast<int>(b.size()); ++k)
      if (k != i && (b[k] - b[i]).norm() < 150) expected.push_back(k);
    CAPTURE(i);
    CHECK(std::vector<int>(found.neighbour.begin(), found.neighbour.begin() + found.count) == expected);
    for (int j = 0; j < found.count; ++j) {
      const double x = 1 - (b[found.neighbour[j]] - b[i]).squaredNorm() / (150.0 * 150.0);
      CHECK(found.weight[j] == doctest::Approx(x * x * x).epsilon(1e-14));
    }
  }
  // A coincident dancer has weight 1; one at exactly the radius (dancer 3 from dancer 0) has none.
  findNeighbours(b, 0, 150, found);
  REQUIRE(found.count == 4);  // dancers 1, 2, 4 and 5
  CHECK(found.neighbour[3] == 5);
  CHECK(found.weight[3] == 1);
}

TEST_CASE("a formation bunched on a large stage is queried by the grid, its lists over the bound") {
  // 667 of 2000 dancers within a unit, the rest spread over 200 radii: the bunch has 666 neighbours
  // each (222 a dancer on average, over kMostListedPerDancer), and the grid's queries weigh far
  // fewer than half of all pairs, so neither every dancer nor the lists: the grid's own queries.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const double radius = 150;
  Formation b;
  for (int i = 0; i < 2000; ++i)
    b.emplace_back(i % 3 == 0 ? Point(unit(rng), unit(rng)) : Point(30000 * unit(rng), 30000 * unit(rng)));
  FormationNeighbours formation;
  formation.build(b, radius);
  Neighbours found, expected;
  long listed = 0;
  for (int i = 0; i < static_cast<int>(b.size()); ++i) {
    CAPTURE(i);
    formation.find(i, found);
    findNeighbours(b, i, radius, expected);
    checkSame(found, expected);
    listed += expected.count;
  }
  CHECK(listed > static_cast<long>(samba::kMostListedPerDancer) * static_cast<long>(b.size()));
}

TEST_CASE("the grid and a formation's queries find what the brute-force search finds, bit for bit") {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  NeighbourGrid grid, other;
  // By the grid on the wide stages, by every dancer on the narrow, by its table of every pair for
  // small dances on the narrow; one object for every trial, as a solve's scratch is reused.
  FormationNeighbours formation;
  Neighbours fromGrid, fromAll;
  for (int trial = 0; trial < 80; ++trial) {
    const int n = 1 + static_cast<int>(rng() % (trial < 30 ? samba::kPairTableDancers + 1 : 400));
    // Stages from a hundredth of the radius to a thousand radii across, dancers spread or bunched.
    const double radius = 150, span = radius * std::pow(10.0, 5 * unit(rng) - 2);
    Formation a, c;
    for (int i = 0; i < n; ++i) {
      const bool bunched = trial % 3 == 0 && i % 2 == 0;
      a.emplace_back(span * unit(rng), bunched ? 7.0 : span * unit(rng));
      c.emplace_back(span * unit(rng) - span / 2, span * unit(rng));
    }
    // Pairs exactly at the radius, and on one spot.
    if (n > 3) {
      a[1] = a[0] + Point(radius, 0);
      a[2] = a[0];
    }
    // A few dancers thrown far out, as a wandering pass can (the grid then hashes its cells): a pair
    // within the radius of each other, and two on one spot beyond the cells' clamp.
    if (trial % 4 == 1 && n > 6) {
      a[3] = Point(1e8, 5);
      a[4] = Point(1e8 + 100, 5);
      a[5] = a[6] = Point(1e21, -1e21);
      c[5] = Point(-3e15, 0);
    }
    // Places that are not finite, as no valid input has but a failing pass might make: no one's
    // neighbours, the first dancer's among them.
    if (trial % 4 == 3 && n > 8) {
      const double nan = std::numeric_limits<double>::quiet_NaN(), infinity = std::numeric_limits<double>::infinity();
      a[7] = Point(nan, 3);
      a[8] = Point(-infinity, 3);
      c[7] = Point(infinity, nan);
      if (trial % 8 == 3) a[0] = Point(nan, nan);
    }
    grid.build(a, radius);
    other.build(c, radius);
    formation.build(a, radius);
    for (int i = 0; i < n; ++i) {
      CAPTURE(trial);
      CAPTURE(i);
      grid.find(i, fromGrid);
      findNeighbours(a, i, radius, fromAll);
      checkSame(fromGrid, fromAll);
      formation.find(i, fromGrid);
      checkSame(fromGrid, fromAll);
      grid.findAveraged(other, i, fromGrid);
      averagedByEveryDancer(a, c, i, radius, fromAll);
      checkSame(fromGrid, fromAll);
    }
  }
}

TEST_CASE("an empty formation builds, and a formation of places none finite finds no neighbours") {
  NeighbourGrid grid;
  FormationNeighbours formation;
  const Formation empty;
  grid.build(empty, 150);
  formation.build(empty, 150);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Formation lost{Point(nan, 0), Point(nan, 0), Point(0, std::numeric_limits<double>::infinity())};
  grid.build(lost, 150);
  formation.build(lost, 150);
  Neighbours found;
  for (int i = 0; i < 3; ++i) {
    grid.find(i, found);
    CHECK(found.count == 0);
    formation.find(i, found);
    CHECK(found.count == 0);
  }
}

TEST_CASE("lists kept from pass to pass find what the brute-force search finds, bit for bit") {
  // A formation moved as a solver's passes move it: by small steps that keep the candidates (some
  // pairs crossing the radius on the way), by steps that list them anew, through places that are
  // not finite and back; on a crowd's stage, and on a small stage where the candidates are too many.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const double radius = 150, nan = std::numeric_limits<double>::quiet_NaN();
  for (const double span : {3000.0, 400.0}) {
    const int n = 400;
    Formation places;
    for (int i = 0; i < n; ++i) places.emplace_back(span * unit(rng), span * unit(rng));
    // Pairs at the radius, and just inside and outside it, so that small steps carry them across.
    places[1] = places[0] + Point(radius, 0);
    places[2] = places[0] + Point(0, radius * (1 - 1e-12));
    places[3] = places[0] + Point(-radius * (1 + 1e-12), 0);
    ReusedNeighbours kept;
    FormationNeighbours builder;
    Neighbours fromKept, fromAll;
    int keptPasses = 0;
    for (int pass = 0; pass < 40; ++pass) {
      const double step = pass % 10 == 9 ? 2 * kSkin * radius : 0.02 * kSkin * radius;
      Formation moved = places;
      for (Point& p : moved) p += step * Point(unit(rng) - 0.5, unit(rng) - 0.5);
      if (pass == 20) moved[5] = Point(nan, 0);
      places = moved;
      const bool candidatesKept = kept.update(places, radius, builder, fromKept);
      keptPasses += candidatesKept;
      // A step of 2 kSkin r, and a place that is not finite, list them anew.
      if (pass % 10 == 9 || pass == 20) CHECK_FALSE(candidatesKept);
      for (int i = 0; i < n; ++i) {
        CAPTURE(span);
        CAPTURE(pass);
        CAPTURE(i);
        kept.find(i, fromKept);
        findNeighbours(places, i, radius, fromAll);
        checkSame(fromKept, fromAll);
      }
      if (pass == 20) places[5] = Point(span / 2, span / 2);
    }
    // On the crowd's stage the passes of small steps keep them (nine such steps move a dancer by at
    // most 0.13 kSkin r); on the small stage every dancer's candidates are nearly all, too many.
    CAPTURE(span);
    if (span > 1000) CHECK(keptPasses >= 30);
    if (span < 1000) CHECK(keptPasses == 0);
  }
}
