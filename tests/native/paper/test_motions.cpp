// SPDX-License-Identifier: MIT
// The closed-form motions: LINEAR, DYNAMIC, SPIRAL and SAM (paper, sections 1 and 2).
#include "core/paper/motions.h"
#include "formations.h"
#include "matrix_oracle.h"

#include <Eigen/LU>
#include <doctest/doctest.h>

using namespace samba;
using samba::testing::choreography;

namespace {

const Formation kPairStart{Point(100, 200), Point(220, 150)};
const Formation kPairEnd{Point(400, 260), Point(380, 420)};

double angleOf(const Point& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

TEST_CASE("every motion starts at start and ends at end, bit for bit") {
  const Formation triangleStart{Point(0, 0), Point(100, 10), Point(30, 90)};
  const Formation triangleEnd{Point(300, 40), Point(380, 120), Point(260, 150)};
  for (int frames : {1, 7, 30}) {
    const std::vector<std::vector<Formation>> all{
        linearMotion(kPairStart, kPairEnd, uniformTimes(frames)), dynamicMotion(kPairStart, kPairEnd, uniformTimes(frames)),
        spiralMotion(kPairStart, kPairEnd, uniformTimes(frames), 150),
        samMotion(triangleStart, triangleEnd, uniformTimes(frames), 150),
        firstPassMotion(triangleStart, triangleEnd, uniformTimes(frames), 150)};
    for (const auto& motion : all) {
      REQUIRE(motion.size() == static_cast<size_t>(frames + 2));
      const bool pair = motion[0].size() == 2;
      CHECK(motion.front() == (pair ? kPairStart : triangleStart));
      CHECK(motion.back() == (pair ? kPairEnd : triangleEnd));
    }
  }
}

TEST_CASE("LINEAR moves every dancer at constant velocity") {
  const auto frames = linearMotion(kPairStart, kPairEnd, uniformTimes(9));
  for (int k = 1; k <= 9; ++k)
    for (int i = 0; i < 2; ++i)
      CHECK((frames[k][i] - (kPairStart[i] + k / 10.0 * (kPairEnd[i] - kPairStart[i]))).norm() <
            1e-12);
}

TEST_CASE("DYNAMIC: linear centre and distance, conserved angular momentum, shortest turn") {
  const int f = 400;
  const auto frames = dynamicMotion(kPairStart, kPairEnd, uniformTimes(f));
  const double d0 = (kPairStart[1] - kPairStart[0]).norm(), d1 = (kPairEnd[1] - kPairEnd[0]).norm();
  std::vector<double> momentum;
  double totalTurn = 0;
  for (int k = 0; k <= f; ++k) {
    const double t = static_cast<double>(k) / (f + 1);
    const Point centre = (frames[k][0] + frames[k][1]) / 2;
    const Point expectedCentre = (1 - t) * (kPairStart[0] + kPairStart[1]) / 2 +
                                 t * (kPairEnd[0] + kPairEnd[1]) / 2;
    CHECK((centre - expectedCentre).norm() < 1e-9);
    CHECK((frames[k][1] - frames[k][0]).norm() == doctest::Approx((1 - t) * d0 + t * d1));
    // Angular momentum of two unit masses about the centre: 2 (d/2)^2 dtheta/dt, by central
    // differences at the middle of each step.
    const Point a = frames[k][1] - frames[k][0], b = frames[k + 1][1] - frames[k + 1][0];
    double step = angleOf(b) - angleOf(a);
    if (step > M_PI) step -= 2 * M_PI;
    if (step < -M_PI) step += 2 * M_PI;
    totalTurn += step;
    const double midDistance = (a.norm() + b.norm()) / 2;
    momentum.push_back(midDistance * midDistance * step * (f + 1) / 2);
  }
  for (double m : momentum) CHECK(m == doctest::Approx(momentum[0]).epsilon(1e-4));
  const double expectedTurn = angleOf(kPairEnd[1] - kPairEnd[0]) - angleOf(kPairStart[1] - kPairStart[0]);
  CHECK(std::fabs(totalTurn) <= M_PI);
  CHECK(totalTurn == doctest::Approx(std::remainder(expectedTurn, 2 * M_PI)).epsilon(1e-9));
}

TEST_CASE("SPIRAL: constant turn rate and exponential distance about a fixed point") {
  const int f = 20;
  const auto frames = spiralMotion(kPairStart, kPairEnd, uniformTimes(f), 150);
  const Point v0 = kPairStart[1] - kPairStart[0];
  const double ratio = (kPairEnd[1] - kPairEnd[0]).norm() / v0.norm();
  for (int k = 1; k <= f + 1; ++k) {
    const double t = static_cast<double>(k) / (f + 1);
    const Point v = frames[k][1] - frames[k][0];
    CHECK(v.norm() == doctest::Approx(v0.norm() * std::pow(ratio, t)).epsilon(1e-12));
    const Point previous = frames[k - 1][1] - frames[k - 1][0];
    const double step = std::atan2(previous.x() * v.y() - previous.y() * v.x(), previous.dot(v));
    const Point first = frames[1][1] - frames[1][0];
    CHECK(step == doctest::Approx(std::atan2(v0.x() * first.y() - v0.y() * first.x(), v0.dot(first)))
                      .epsilon(1e-10));
  }
  SUBCASE("a dancer whose start is its end stays put, the other circles it") {
    const Formation start{Point(200, 200), Point(300, 200)};
    const Formation end{Point(200, 200), Point(200, 300)};
    const auto arc = spiralMotion(start, end, uniformTimes(f), 150);
    for (const Formation& frame : arc) {
      CHECK((frame[0] - start[0]).norm() < 1e-12);
      CHECK((frame[1] - start[0]).norm() == doctest::Approx(100).epsilon(1e-12));
    }
  }
}

TEST_CASE("SAM follows A^t B with A = C B^-1, against Eigen's MatrixPower") {
  const Formation start{Point(0, 0), Point(100, 10), Point(30, 90)};
  const Formation end{Point(300, 40), Point(380, 120), Point(260, 150)};
  const int f = 12;
  const auto frames = samMotion(start, end, uniformTimes(f), 150);
  Eigen::Matrix3d b = Eigen::Matrix3d::Identity(), c = Eigen::Matrix3d::Identity();
  b.topLeftCorner<2, 2>() << start[1] - start[0], start[2] - start[0];
  b.topRightCorner<2, 1>() = start[0];
  c.topLeftCorner<2, 2>() << end[1] - end[0], end[2] - end[0];
  c.topRightCorner<2, 1>() = end[0];
  const Eigen::Matrix3d a = c * b.inverse();
  std::vector<long double> times;
  for (int k = 1; k <= f; ++k) times.push_back(static_cast<long double>(k) / (f + 1));
  const auto powers = samba::testing::matrixPowers(a.cast<long double>(), times);
  for (int k = 1; k <= f; ++k) {
    const Eigen::Matrix3d at = powers[k - 1].cast<double>();
    for (int i = 0; i < 3; ++i) {
      const Point expected = at.topLeftCorner<2, 2>() * start[i] + at.topRightCorner<2, 1>();
      CHECK((frames[k][i] - expected).norm() < 1e-9 * 400);
    }
  }
}

TEST_CASE("degenerate pairs and triangles still give finite motions") {
  const Formation together{Point(5, 5), Point(5, 5)};
  const Formation apart{Point(0, 0), Point(50, 0)};
  CHECK(samba::testing::allFinite(spiralMotion(together, apart, uniformTimes(10), 150)));
  CHECK(samba::testing::allFinite(spiralMotion(apart, together, uniformTimes(10), 150)));
  CHECK(samba::testing::allFinite(dynamicMotion(together, apart, uniformTimes(10))));
  CHECK(samba::testing::allFinite(dynamicMotion(apart, together, uniformTimes(10))));
  CHECK(samba::testing::allFinite(dynamicMotion(together, together, uniformTimes(10))));
  const Formation line{Point(0, 0), Point(50, 0), Point(100, 0)};
  const Formation triangle{Point(0, 0), Point(50, 40), Point(100, 0)};
  const Formation mirrored{Point(0, 0), Point(50, -40), Point(100, 0)};
  CHECK(samba::testing::allFinite(samMotion(line, triangle, uniformTimes(10), 150)));
  CHECK(samba::testing::allFinite(samMotion(triangle, mirrored, uniformTimes(10), 150)));
}
