// SPDX-License-Identifier: MIT
// test_approaches.cpp: the close approaches of approaches.h. forEachCloseApproach visits every pair
// that comes within the limit between two frames, as dense sampling of the straight motion finds
// them; closestApproach measures one pair as the scan does, to the bit (keepApart's list of near
// pairs relies on it), on steps longer than the limit (cut into parts) as well as short ones.
#include "core/tools/approaches.h"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

using namespace samba;

namespace {

// Frames of n dancers wandering over a box `side` wide, `frames` of them, steps up to `reach`.
std::vector<Formation> wandering(int n, int frames, double side, double reach, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> place(0, side), step(-reach, reach);
  std::vector<Formation> result(frames, Formation(n));
  for (int i = 0; i < n; ++i) result[0][i] = Point(place(random), place(random));
  for (int k = 1; k < frames; ++k)
    for (int i = 0; i < n; ++i) result[k][i] = result[k - 1][i] + Point(step(random), step(random));
  return result;
}

// The closest approach of a and b on interval k by sampling the straight motion densely.
double sampledClosest(const std::vector<Formation>& frames, int k, int a, int b) {
  double closest = INFINITY;
  for (int s = 0; s <= 20000; ++s) {
    const double u = s / 20000.0;
    const Point pa = frames[k][a] + u * (frames[k + 1][a] - frames[k][a]);
    const Point pb = frames[k][b] + u * (frames[k + 1][b] - frames[k][b]);
    closest = std::min(closest, (pb - pa).norm());
  }
  return closest;
}

}  // namespace

TEST_CASE("close approaches: the scan finds what sampling finds, and one pair measures as the scan does") {
  const double limit = 10;
  // Short steps (one part) and steps of up to 6 limits (cut into parts), in crowds thin and dense.
  for (const double reach : {3.0, 25.0, 60.0})
    for (const int n : {12, 40}) {
      CAPTURE(reach);
      CAPTURE(n);
      const std::vector<Formation> frames = wandering(n, 6, 120, reach, static_cast<unsigned>(n + reach));
      std::map<std::pair<int, int>, CloseApproach> visited;
      int visits = 0;
      forEachCloseApproach(frames, limit, [&](int k, int a, int b, double squared, double along) {
        ++visits;
        const int parts = approachParts(frames[k], frames[k + 1], limit);
        const CloseApproach one = closestApproach(frames[k], frames[k + 1], a, b, parts);
        CHECK(one.squared == squared);
        CHECK(one.along == along);
        visited[{k * n + a, b}] = one;
      });
      CHECK(visits > 0);
      for (int k = 0; k + 1 < 6; ++k)
        for (int a = 0; a < n; ++a)
          for (int b = a + 1; b < n; ++b) {
            const double sampled = sampledClosest(frames, k, a, b);
            const auto found = visited.find({k * n + a, b});
            // Sampling finds the closest approach from above, to within a 20,000th of the steps.
            const double slack = 1e-4 * ((frames[k + 1][a] - frames[k][a]).norm() + (frames[k + 1][b] - frames[k][b]).norm());
            if (sampled < limit - slack) REQUIRE(found != visited.end());
            if (found == visited.end()) continue;
            CHECK(std::sqrt(found->second.squared) <= sampled + 1e-9);
            CHECK(std::sqrt(found->second.squared) >= sampled - slack);
          }
    }
}
