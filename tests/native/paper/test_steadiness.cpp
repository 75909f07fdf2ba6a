// SPDX-License-Identifier: MIT
// The steadiness error (paper, section 2): zero on steady motions, the mean squared deviation from
// the LISAMA prediction otherwise, the same bits on any number of threads.
#include "core/paper/lisama.h"
#include "core/paper/motions.h"
#include "core/paper/steadiness.h"
#include "formations.h"

#include <doctest/doctest.h>

using namespace samba;

TEST_CASE("a steady motion has no steadiness error") {
  const Formation start{Point(0, 0), Point(100, 10), Point(30, 90)};
  const Formation end{Point(300, 40), Point(380, 120), Point(260, 150)};
  CHECK(steadinessError(samMotion(start, end, uniformTimes(30), 150), 150) < 1e-18);
  CHECK(steadinessError(linearMotion({Point(0, 0)}, {Point(50, 80)}, uniformTimes(30)), 150) < 1e-20);
}

TEST_CASE("a lone dancer's error is its mean squared distance from the midpoints") {
  std::vector<Formation> frames{{Point(0, 0)}, {Point(3, 4)}, {Point(10, 0)}, {Point(12, 2)}};
  // Frame 1 is 3 off its midpoint (5, 0) in x and 4 in y; frame 2 is (10, 0) against (7.5, 3).
  const double expected = ((5.0 - 3) * (5 - 3) + 4 * 4 + 2.5 * 2.5 + 3 * 3) / 2;
  CHECK(steadinessError(frames, 150) == doctest::Approx(expected));
}

TEST_CASE("fewer than three frames have no intermediate frame") {
  CHECK(steadinessError({{Point(0, 0)}, {Point(1, 1)}}, 150) == 0);
}

TEST_CASE("the error with its predictions kept is the same error, and each prediction is LISAMA's") {
  const Choreography pair = randomPair(12, 4);
  const auto frames = firstPassMotion(pair.start, pair.end, uniformTimes(9), 150);
  std::vector<Formation> predictions;
  const double error = steadinessError(frames, uniformTimes(9), 150, predictions);
  CHECK(error == steadinessError(frames, 150));
  REQUIRE(predictions.size() == frames.size());
  double sum = 0;
  for (size_t b = 1; b + 1 < frames.size(); ++b) {
    for (size_t i = 0; i < 12; ++i) {
      const LocalFit fit = fitLocal(frames[b - 1], frames[b], frames[b + 1], static_cast<int>(i), 150);
      const Point q = frames[b - 1][i] + paperPredictionFactor(fit, 0.5) * (frames[b + 1][i] - frames[b - 1][i]);
      CHECK(predictions[b][i] == q);
      sum += (q - frames[b][i]).squaredNorm();
    }
  }
  CHECK(error == doctest::Approx(sum / (9 * 12)).epsilon(1e-15));
}

TEST_CASE("the error and its predictions are the same bits on any number of threads") {
  // Crowds of several sizes and seeds, and fewer intermediate frames than threads.
  const struct { int dancers, frames, seed; } cases[] = {{400, 16, 7}, {60, 2, 11}, {1000, 5, 3}, {3, 30, 5}};
  for (const auto& c : cases) {
    INFO(c.dancers << " dancers, " << c.frames << " frames, seed " << c.seed);
    const Choreography crowd = randomPair(c.dancers, c.seed);
    const auto frames = firstPassMotion(crowd.start, crowd.end, uniformTimes(c.frames), 150);
    std::vector<Formation> alone;
    const double error = steadinessError(frames, uniformTimes(c.frames), 150, alone, 1);
    CHECK(error > 0);
    for (int threads : {0, 2, 3, 7}) {
      INFO(threads << " threads");
      std::vector<Formation> shared;
      CHECK(steadinessError(frames, uniformTimes(c.frames), 150, shared, threads) == error);
      CHECK(shared == alone);
    }
  }
}
