// SPDX-License-Identifier: MIT
// Steady power A^t against Eigen's MatrixPower on the 3x3 homogeneous matrix, and its identities.
#include "core/numerics/affine.h"
#include "matrix_oracle.h"

#include <Eigen/LU>
#include <doctest/doctest.h>

#include <cmath>
#include <random>

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using samba::Affine;

namespace {

Matrix3d homogeneous(const Affine& a) {
  Matrix3d h = Matrix3d::Identity();
  h.topLeftCorner<2, 2>() = a.linear;
  h.topRightCorner<2, 1>() = a.translation;
  return h;
}

// Eigen's MatrixPower (Schur decomposition and Pade approximants), the independent oracle, run in
// long double: in double it is itself off by up to 2e-10 near the identity (measured against a
// binomial series), where the closed form is exact to 1e-16.
Matrix3d oraclePower(const Affine& a, double t) {
  return samba::testing::matrixPowers(homogeneous(a).cast<long double>(), {static_cast<long double>(t)})[0].cast<double>();
}

double relativeError(const Affine& got, const Matrix3d& expected) {
  return (homogeneous(got) - expected).norm() / expected.norm();
}

Affine rotationScale(double angle, double scale, Vector2d translation) {
  Matrix2d l;
  l << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return {scale * l, translation};
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

TEST_CASE("steady power matches Eigen's MatrixPower on random affinities") {
  std::mt19937_64 rng(20120501);
  int compared = 0, none = 0;
  double worst = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    Affine a;
    a.linear << uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2);
    a.translation << uniform(rng, -100, 100), uniform(rng, -100, 100);
    const double t = uniform(rng, -2, 3);
    const auto power = samba::steadyPower(a, t);
    const double det = a.linear.determinant();
    const double disc = std::pow((a.linear(0, 0) - a.linear(1, 1)) / 2, 2) +
                        a.linear(0, 1) * a.linear(1, 0);
    const bool realLog = det > 0 && (disc < 0 || a.linear.trace() > 0);
    REQUIRE(power.has_value() == realLog);
    if (!power) {
      ++none;
      continue;
    }
    const double err = relativeError(*power, oraclePower(a, t));
    worst = std::max(worst, err);
    CHECK(err < 1e-10);
    ++compared;
  }
  MESSAGE("compared " << compared << ", no real power " << none << ", worst " << worst);
  CHECK(compared > 2000);
  CHECK(none > 500);
}

TEST_CASE("steady power on hard affinities") {
  const double ts[] = {-1.5, -0.25, 1.0 / 31, 0.5, 0.9, 2.5};
  SUBCASE("near identity") {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
      Affine a;
      a.linear << 1 + uniform(rng, -1e-9, 1e-9), uniform(rng, -1e-9, 1e-9),
          uniform(rng, -1e-9, 1e-9), 1 + uniform(rng, -1e-9, 1e-9);
      a.translation << uniform(rng, -50, 50), uniform(rng, -50, 50);
      for (double t : ts) {
        const auto power = samba::steadyPower(a, t);
        REQUIRE(power);
        CHECK(relativeError(*power, oraclePower(a, t)) < 1e-10);
      }
    }
  }
  SUBCASE("pure translation") {
    const Affine a{Matrix2d::Identity(), Vector2d(3, -4)};
    for (double t : ts) {
      const auto power = samba::steadyPower(a, t);
      REQUIRE(power);
      CHECK(power->linear == Matrix2d::Identity());
      CHECK((power->translation - t * a.translation).norm() <= 1e-15 * 5 * std::fabs(t));
    }
  }
  SUBCASE("shear, a Jordan block") {
    for (double s : {1e-6, 0.3, 7.0, 1e3}) {
      for (double lambda : {1.0, 0.5, 2.0}) {
        Affine a;
        a.linear << lambda, s, 0, lambda;
        a.translation << 2, -1;
        for (double t : ts) {
          const auto power = samba::steadyPower(a, t);
          REQUIRE(power);
          CHECK(relativeError(*power, oraclePower(a, t)) < 1e-10);
        }
      }
    }
  }
  SUBCASE("scale from 1e-3 to 1e3, uniform and not") {
    for (double sx : {1e-3, 0.1, 1.0, 10.0, 1e3}) {
      for (double sy : {1e-3, 1.0, 1e3}) {
        Matrix2d l;
        l << sx, 0, 0, sy;
        const Affine a{rotationScale(0.4, 1, Vector2d::Zero()).linear * l *
                           rotationScale(-0.4, 1, Vector2d::Zero()).linear,
                       Vector2d(5, 7)};
        for (double t : ts) {
          const auto power = samba::steadyPower(a, t);
          REQUIRE(power);
          CHECK(relativeError(*power, oraclePower(a, t)) < 1e-10);
        }
      }
    }
  }
  SUBCASE("rotation within 1e-6 of a half turn, where the power is ill-conditioned") {
    for (double off : {1e-6, -1e-6, 3e-7}) {
      for (double scale : {1.0, 0.7, 4.0}) {
        const Affine a = rotationScale(M_PI - off, scale, Vector2d(1, 2));
        for (double t : ts) {
          const auto power = samba::steadyPower(a, t);
          REQUIRE(power);
          CHECK(relativeError(*power, oraclePower(a, t)) < 1e-9);
        }
      }
    }
  }
  SUBCASE("eigenvalue 1 beside another eigenvalue") {
    for (double other : {1e-3, 0.5, 1 + 1e-7, 1.5, 1e3}) {
      Matrix2d l;
      l << 1, 0.7, 0, other;
      const Affine a{l, Vector2d(-3, 8)};
      for (double t : ts) {
        const auto power = samba::steadyPower(a, t);
        REQUIRE(power);
        CHECK(relativeError(*power, oraclePower(a, t)) < 1e-10);
      }
    }
  }
}

TEST_CASE("steady power identities") {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    Affine a;
    a.linear << uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2);
    a.translation << uniform(rng, -10, 10), uniform(rng, -10, 10);
    if (!samba::steadyPower(a, 0.5)) continue;
    const double size = homogeneous(a).norm();
    const auto one = samba::steadyPower(a, 1);
    REQUIRE(one);
    CHECK((homogeneous(*one) - homogeneous(a)).norm() < 1e-12 * size);
    const auto zero = samba::steadyPower(a, 0);
    REQUIRE(zero);
    CHECK((homogeneous(*zero) - Matrix3d::Identity()).norm() < 1e-15);
    const double s = uniform(rng, -1, 1), t = uniform(rng, -1, 1);
    const auto as = samba::steadyPower(a, s), at = samba::steadyPower(a, t),
               ast = samba::steadyPower(a, s + t);
    REQUIRE((as && at && ast));
    const Matrix3d product = homogeneous(samba::compose(*as, *at));
    CHECK((product - homogeneous(*ast)).norm() < 1e-10 * homogeneous(*ast).norm());
    const auto minusOne = samba::steadyPower(a, -1);
    const auto inv = samba::inverse(a);
    REQUIRE((minusOne && inv));
    CHECK((homogeneous(*minusOne) - homogeneous(*inv)).norm() < 1e-9 * homogeneous(*inv).norm());
  }
}

TEST_CASE("no real steady power is reported, never NaN") {
  Matrix2d reflection;
  reflection << 1, 0, 0, -1;
  CHECK_FALSE(samba::steadyPower({reflection, Vector2d(1, 1)}, 0.5));
  Matrix2d negativeDistinct;
  negativeDistinct << -1, 0, 0, -2;
  CHECK_FALSE(samba::steadyPower({negativeDistinct, Vector2d::Zero()}, 0.5));
  Matrix2d negativeJordan;
  negativeJordan << -1, 1, 0, -1;
  CHECK_FALSE(samba::steadyPower({negativeJordan, Vector2d::Zero()}, 0.5));
  CHECK_FALSE(samba::steadyPower({Matrix2d::Zero(), Vector2d::Zero()}, 0.5));
  Matrix2d nan = Matrix2d::Identity();
  nan(0, 1) = std::nan("");
  CHECK_FALSE(samba::steadyPower({nan, Vector2d::Zero()}, 0.5));
  CHECK_FALSE(samba::steadyPower({Matrix2d::Identity(), Vector2d::Zero()}, INFINITY));
}

TEST_CASE("a half turn -I is taken as a turn by +pi") {
  const Affine halfTurn{-2 * Matrix2d::Identity(), Vector2d(4, 0)};
  const auto half = samba::steadyPower(halfTurn, 0.5);
  REQUIRE(half);
  // sqrt(2) times a quarter turn towards +y, about the fixed point (4/3, 0).
  Matrix2d expected;
  expected << 0, -std::sqrt(2.0), std::sqrt(2.0), 0;
  CHECK((half->linear - expected).norm() < 1e-14);
  const Affine twice = samba::compose(*half, *half);
  CHECK((homogeneous(twice) - homogeneous(halfTurn)).norm() < 1e-13);
}

TEST_CASE("the halfway factor (sqrt(L) + I)^-1 equals G_1/2 of the general formula") {
  std::mt19937_64 rng(11);
  int compared = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    Matrix2d l;
    l << uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2);
    const auto general = samba::steadyPowerFactors(l, 0.5);
    const auto halfway = samba::halfwayTranslationFactor(l);
    REQUIRE(general.has_value() == halfway.has_value());
    if (!general) continue;
    CHECK((general->translation - *halfway).norm() <= 1e-12 * general->translation.norm());
    ++compared;
  }
  CHECK(compared > 2000);
  const auto halfTurn = samba::halfwayTranslationFactor(-3 * Matrix2d::Identity());
  const auto general = samba::steadyPowerFactors(-3 * Matrix2d::Identity(), 0.5);
  REQUIRE((halfTurn && general));
  CHECK((*halfTurn - general->translation).norm() < 1e-15);
}

TEST_CASE("the halfway factor keeps its precision as a turn nears a half turn") {
  // L = rho S R(theta) S^-1, sheared so that it is not a similarity, theta up to 1e-14 short of pi:
  // (sqrt(L) + I)^-1 against Eigen's principal square root in long double (the independent oracle).
  using Matrix2l = Eigen::Matrix<long double, 2, 2>;
  for (int digits = 1; digits <= 14; ++digits)
    for (int sample = 0; sample < 20; ++sample) {
      const double shortOfHalf = std::pow(10.0, -digits) * (1 + sample / 20.0);
      const double theta = (sample % 2 == 0 ? 1 : -1) * (M_PI - shortOfHalf);
      Matrix2d shear;
      shear << 1, 0.3 * (sample % 7 - 3), 0.1 * (sample % 3), 1;
      const Matrix2d l = (0.3 + 0.2 * sample) * shear * rotationScale(theta, 1, Vector2d::Zero()).linear * shear.inverse();
      const Matrix2l root = samba::testing::matrixSqrt(l.cast<long double>());
      const Matrix2d expected = (root + Matrix2l::Identity()).inverse().cast<double>();
      const auto halfway = samba::halfwayTranslationFactor(l);
      REQUIRE(halfway);
      CHECK((*halfway - expected).norm() < 1e-14 * expected.norm());
    }
}

TEST_CASE("the other way round is the real power of the other logarithm, exp(t (log L - 2 pi J))") {
  using Matrix2l = Eigen::Matrix<long double, 2, 2>;
  std::mt19937_64 rng(31);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Matrix2d l;
    l << uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2);
    const samba::Turn turn = samba::turnOf(l);
    if (turn.sense == 0 || turn.cosine > -0.5) continue;  // turns of more than 120 degrees
    const double t = uniform(rng, -1.5, 1.5);
    const auto other = samba::steadyPowerFactors(l, t, samba::Branch::OtherWay);
    REQUIRE(other);
    // L = mu I + omega J with J^2 = -I; the principal logarithm turns by theta, the other one by
    // theta - 2 pi about the same J.
    const double mu = l.trace() / 2, omega = std::sqrt(l.determinant() - mu * mu);
    const Matrix2l j = ((l - mu * Matrix2d::Identity()) / omega).cast<long double>();
    const Matrix2l log = samba::testing::matrixLog(l.cast<long double>()) - 2 * 3.14159265358979323846264338L * j;
    const Matrix2l power = samba::testing::matrixExp(t * log);
    const Matrix2l factor = (power - Matrix2l::Identity()) * (l.cast<long double>() - Matrix2l::Identity()).inverse();
    CHECK((other->linear - power.cast<double>()).norm() < 1e-12 * (1 + power.cast<double>().norm()));
    CHECK((other->translation - factor.cast<double>()).norm() < 1e-12 * (1 + factor.cast<double>().norm()));
    const auto halfway = samba::halfwayTranslationFactor(l, samba::Branch::OtherWay);
    const auto general = samba::steadyPowerFactors(l, 0.5, samba::Branch::OtherWay);
    REQUIRE((halfway && general));
    CHECK((*halfway - general->translation).norm() < 1e-12 * (1 + general->translation.norm()));
    ++compared;
  }
  CHECK(compared > 200);
  // -I: a half turn by -pi the other way round.
  const auto minus = samba::steadyPowerFactors(-Matrix2d::Identity(), 0.5, samba::Branch::OtherWay);
  REQUIRE(minus);
  Matrix2d quarter;
  quarter << 0, 1, -1, 0;
  CHECK((minus->linear - quarter).norm() < 1e-15);
  // Real eigenvalues have one real logarithm: both ways are the principal power.
  Matrix2d stretch;
  stretch << 2, 0.3, 0, 0.5;
  CHECK(samba::steadyPowerFactors(stretch, 0.3, samba::Branch::OtherWay)->linear ==
        samba::steadyPowerFactors(stretch, 0.3)->linear);
}

TEST_CASE("the turn of L: its sense and the cosine of its eigenvalues' angle") {
  for (double angle : {0.3, 1.5, 2.9, -0.3, -2.9}) {
    Matrix2d turn;
    turn << 1.7 * std::cos(angle), -1.7 * std::sin(angle), 1.7 * std::sin(angle), 1.7 * std::cos(angle);
    const samba::Turn t = samba::turnOf(turn);
    CHECK(t.sense == (angle > 0 ? 1 : -1));
    CHECK(t.cosine == doctest::Approx(std::cos(angle)).epsilon(1e-14));
  }
  Matrix2d stretch;
  stretch << 2, 1, 0, -3;
  CHECK(samba::turnOf(stretch).sense == 0);
  CHECK(samba::turnOf(-2 * Matrix2d::Identity()).sense == 1);
  CHECK(samba::turnOf(-2 * Matrix2d::Identity()).cosine == -1);
}
