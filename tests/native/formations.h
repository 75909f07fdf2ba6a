// formations.h: formations shared by the solver tests: the paper's configurations and random ones,
// and measurements of the resulting paths.
#pragma once

#include "choreography.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace samba::testing {

inline Choreography choreography(Formation start, Formation end) {
  Choreography c;
  c.start = std::move(start);
  c.end = std::move(end);
  return c;
}

inline Choreography lineToCircle(int n) {
  Formation start, end;
  for (int i = 0; i < n; ++i) {
    start.emplace_back(100 + 600.0 * i / (n - 1), 250);
    const double angle = 2 * M_PI * i / n;
    end.emplace_back(400 + 150 * std::cos(angle), 250 + 150 * std::sin(angle));
  }
  return choreography(start, end);
}

// Figure 7: two clusters that swap sides.
inline Choreography twoClusters() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> offset(-40, 40);
  Formation start, end;
  for (int i = 0; i < 16; ++i) {
    const Point o(offset(rng), offset(rng));
    const bool right = i < 8;
    start.push_back(Point(right ? 150 : 650, right ? 250 : 260) + o);
    end.push_back(Point(right ? 650 : 150, right ? 250 : 260) + o);
  }
  return choreography(start, end);
}

inline Point rotated(const Point& p, double angle) {
  return {std::cos(angle) * p.x() - std::sin(angle) * p.y(),
          std::sin(angle) * p.x() + std::cos(angle) * p.y()};
}

inline Choreography gridToTurnedGrid() {
  Formation start, end;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Point p(-90 + 60 * i, -90 + 60 * j);
      start.push_back(Point(250, 250) + p);
      end.push_back(Point(550, 250) + rotated(p, 0.9));
    }
  return choreography(start, end);
}

inline Choreography randomPair(int n, unsigned seed, double size = 400) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(0, size);
  Formation start, end;
  for (int i = 0; i < n; ++i) start.emplace_back(coordinate(rng), coordinate(rng));
  for (int i = 0; i < n; ++i) end.emplace_back(coordinate(rng), coordinate(rng));
  return choreography(start, end);
}

// The largest turn, in degrees, of any dancer's path between consecutive frames.
inline double largestTurnDegrees(const std::vector<Formation>& frames) {
  double worst = 0;
  for (size_t i = 0; i < frames[0].size(); ++i)
    for (size_t k = 1; k + 1 < frames.size(); ++k) {
      const Point a = frames[k][i] - frames[k - 1][i], b = frames[k + 1][i] - frames[k][i];
      if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
      const double cosine = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
      worst = std::max(worst, std::acos(cosine) * 180 / M_PI);
    }
  return worst;
}

inline double largestDistance(const std::vector<Formation>& a, const std::vector<Formation>& b) {
  double worst = 0;
  for (size_t k = 0; k < a.size(); ++k)
    for (size_t i = 0; i < a[k].size(); ++i) worst = std::max(worst, (a[k][i] - b[k][i]).norm());
  return worst;
}

inline bool allFinite(const std::vector<Formation>& frames) {
  for (const Formation& f : frames)
    for (const Point& p : f)
      if (!p.allFinite()) return false;
  return true;
}

}  // namespace samba::testing
