// SPDX-License-Identifier: MIT
#include "paper/motions.h"

#include "numerics/affine.h"
#include "numerics/elementary.h"
#include "solver/continuous_prediction.h"

#include <cmath>

namespace samba {

using Eigen::Matrix2d;

namespace {

std::vector<Formation> endpointFrames(const Formation& start, const Formation& end,
                                      const Times& times) {
  std::vector<Formation> result(times.size(), Formation(start.size(), Point::Zero()));
  result.front() = start;
  result.back() = end;
  return result;
}

int intermediateFrames(const Times& times) { return static_cast<int>(times.size()) - 2; }

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// Every dancer follows x + G_t(L) (end - x), the steady power of the affinity with linear part L
// that maps its start to its end (affine.h); false when L has no real steady power.
bool followSteadyPower(const Matrix2d& L, const Formation& start, const Formation& end,
                       const Times& times, std::vector<Formation>& result) {
  for (int k = 1; k <= intermediateFrames(times); ++k) {
    const auto power = steadyPowerFactors(L, times[k]);
    if (!power) return false;
    for (size_t i = 0; i < start.size(); ++i)
      result[k][i] = start[i] + power->translation * (end[i] - start[i]);
  }
  return true;
}

}  // namespace

Times uniformTimes(int frames) {
  Times times(frames + 2);
  for (int k = 0; k <= frames + 1; ++k) times[k] = static_cast<double>(k) / (frames + 1);
  return times;
}

std::vector<Formation> linearMotion(const Formation& start, const Formation& end, const Times& times) {
  auto result = endpointFrames(start, end, times);
  for (int k = 1; k <= intermediateFrames(times); ++k) {
    const double t = times[k];
    for (size_t i = 0; i < start.size(); ++i) result[k][i] = (1 - t) * start[i] + t * end[i];
  }
  return result;
}

std::vector<Formation> dynamicMotion(const Formation& start, const Formation& end,
                                     const Times& times) {
  auto result = endpointFrames(start, end, times);
  const Point v0 = start[1] - start[0], v1 = end[1] - end[0];
  const double d0 = v0.norm(), d1 = v1.norm();
  const double angle0 = d0 > 0 ? elementary::atan2(v0.y(), v0.x()) : elementary::atan2(v1.y(), v1.x());
  const double turn = d0 > 0 && d1 > 0 ? elementary::atan2(cross(v0, v1), v0.dot(v1)) : 0;
  for (int k = 1; k <= intermediateFrames(times); ++k) {
    const double t = times[k];
    const Point center = (1 - t) * (start[0] + start[1]) / 2 + t * (end[0] + end[1]) / 2;
    const double distance = (1 - t) * d0 + t * d1;
    // Constant angular momentum: the angle rate is K / d(t)^2, whose integral gives the fraction
    // t d1 / d(t) of the turn.
    const double fraction = distance > 0 ? t * d1 / distance : t;
    const double angle = angle0 + turn * fraction;
    const Point half = distance / 2 * Point(elementary::cos(angle), elementary::sin(angle));
    result[k][0] = center - half;
    result[k][1] = center + half;
  }
  return result;
}

std::vector<Formation> spiralMotion(const Formation& start, const Formation& end, const Times& times,
                                    double radius) {
  auto result = endpointFrames(start, end, times);
  const Point v0 = start[1] - start[0], v1 = end[1] - end[0];
  const double n0 = v0.squaredNorm();
  if (n0 > 0 && v1.squaredNorm() > 0) {
    // The similarity p + i q = v1 / v0 as complex numbers.
    const double p = v0.dot(v1) / n0, q = cross(v0, v1) / n0;
    Matrix2d similarity;
    similarity << p, -q, q, p;
    if (followSteadyPower(similarity, start, end, times, result)) return result;
  }
  return firstPassMotion(start, end, times, radius);
}

std::vector<Formation> samMotion(const Formation& start, const Formation& end, const Times& times,
                                 double radius) {
  auto result = endpointFrames(start, end, times);
  const Affine b = affineFromTriangle(start[0], start[1], start[2]);
  const Affine c = affineFromTriangle(end[0], end[1], end[2]);
  if (const auto bInverse = inverse(b)) {
    const Affine a = compose(c, *bInverse);
    if (followSteadyPower(a.linear, start, end, times, result)) return result;
  }
  return firstPassMotion(start, end, times, radius);
}

std::vector<Formation> firstPassMotion(const Formation& start, const Formation& end,
                                       const Times& times, double radius, Prediction prediction) {
  auto result = endpointFrames(start, end, times);
  const int sense = groupSense(start, end);
  NeighbourGrid atStart, atEnd;
  atStart.build(start, radius);
  atEnd.build(end, radius);
  Neighbours neighbours;
  for (size_t i = 0; i < start.size(); ++i) {
    atStart.findAveraged(atEnd, static_cast<int>(i), neighbours);
    const LocalFit fit = fitLocal(start, end, static_cast<int>(i), neighbours);
    for (int k = 1; k <= intermediateFrames(times); ++k) {
      const Matrix2d factor = prediction == Prediction::Paper ? paperPredictionFactor(fit, times[k])
                                                              : predictionFactor(fit, times[k], sense);
      result[k][i] = start[i] + factor * (end[i] - start[i]);
    }
  }
  return result;
}

}  // namespace samba
