// SPDX-License-Identifier: MIT
// test_kappa_search.cpp: kappa_search.h against sequences worked out by hand from its rules.
#include "core/solver/kappa_search.h"
#include "core/solver/tuning.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace samba;

TEST_CASE("kappa search: the first kappa converging ends the search") {
  KappaSearch search;
  CHECK(search.next(100, true) == 0);
  CHECK(search.keptAnchor == 100);
}

TEST_CASE("kappa search: doubling until an attempt converges, then two geometric bisections") {
  static_assert(kRefinements == 2, "the sequence below is worked out for two bisections");
  KappaSearch search;
  CHECK(search.next(100, false) == 200);
  CHECK(search.next(200, false) == 400);
  // 400 converges: between 200 (stalled) and 400, 200 * 2^(1/2).
  const double first = search.next(400, true);
  CHECK(first == doctest::Approx(200 * std::sqrt(2.0)).epsilon(1e-15));
  // It stalls: between it and 400, 200 * 2^(3/4).
  const double second = search.next(first, false);
  CHECK(second == doctest::Approx(200 * std::pow(2.0, 0.75)).epsilon(1e-15));
  // It converges: the search is over, and the least kappa that converged is returned.
  CHECK(search.next(second, true) == 0);
  CHECK(search.keptAnchor == second);
  CHECK(search.stalledAnchor == first);
}

TEST_CASE("kappa search: a last bisection that stalls returns the least kappa that converged") {
  KappaSearch search;
  CHECK(search.next(100, false) == 200);
  const double first = search.next(200, true);
  CHECK(first == doctest::Approx(100 * std::sqrt(2.0)).epsilon(1e-15));
  const double second = search.next(first, true);
  CHECK(second == doctest::Approx(100 * std::pow(2.0, 0.25)).epsilon(1e-15));
  CHECK(search.next(second, false) == 0);
  CHECK(search.keptAnchor == first);
}

TEST_CASE("stall test: corrections that halve every pass never stall before the attempt's last pass") {
  StallTest test;
  double correction = 1;
  for (int pass = 1; pass < kAttemptPasses; ++pass, correction /= 2) CHECK_FALSE(test.stalled(correction));
  CHECK(test.stalled(correction));
}

TEST_CASE("stall test: corrections that stop halving stall once kStallPasses passes have not halved") {
  StallTest test;
  // Ten passes halving from 1 (the tenth 2^-9), then 2^-9 on: at pass a the passes before the
  // last kStallPasses are 1 to a - kStallPasses, whose least is 2^-(a - kStallPasses - 1) up to the
  // tenth; 2^-9 exceeds half of it first when those are passes 1 to 10, at pass 10 + kStallPasses.
  double correction = 1;
  for (int pass = 1; pass <= 10; ++pass, correction /= 2) CHECK_FALSE(test.stalled(correction));
  const double flat = correction * 2;
  int pass = 11;
  while (!test.stalled(flat)) ++pass;
  CHECK(pass == 10 + kStallPasses);
  test.clear();
  CHECK_FALSE(test.stalled(flat));
}
