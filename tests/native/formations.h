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

// A line of n dancers at y = lineY from x = 40 to 360, ending on a circle about (cx, cy) of radius
// R, dancer i at angle 2 pi i / n (below the circle when lineY < cy - R).
inline Choreography lineBesideCircle(int n, double lineY, double cx, double cy, double R) {
  Formation start, end;
  for (int i = 0; i < n; ++i) {
    start.emplace_back(40 + 320.0 * i / (n - 1), lineY);
    const double angle = 2 * M_PI * i / n;
    end.emplace_back(cx + R * std::cos(angle), cy + R * std::sin(angle));
  }
  return choreography(start, end);
}

// A line whose dancers end in the reverse order, moved by dy.
inline Choreography reversedLine(int n, double dy) {
  Formation start, end;
  for (int i = 0; i < n; ++i) {
    start.emplace_back(40 + 320.0 * i / (n - 1), 200);
    end.emplace_back(40 + 320.0 * (n - 1 - i) / (n - 1), 200 + dy);
  }
  return choreography(start, end);
}

// A random dance of the kinds a choreographer makes and the solver must survive: 1 to 60 dancers,
// at random, all ending on one spot, starting on a line, reversing a line, barely moving, a line to
// a circle, from a small area to the whole stage; a third of them with one to three pins.
inline Choreography randomDance(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const int n = 1 + static_cast<int>(rng() % 60);
  auto place = [&](double size) {
    const double x = size * unit(rng);
    return Point(x, size * unit(rng));
  };
  auto onLine = [&](int i) { return n == 1 ? 200.0 : 40 + 320.0 * i / (n - 1); };
  Choreography c;
  switch (rng() % 7) {
    case 0:
      for (int i = 0; i < n; ++i) c.start.push_back(place(400));
      for (int i = 0; i < n; ++i) c.end.push_back(place(400));
      break;
    case 1: {
      const Point spot = place(400);
      for (int i = 0; i < n; ++i) {
        c.start.push_back(place(400));
        c.end.push_back(spot);
      }
      if (rng() % 2) std::swap(c.start, c.end);
      break;
    }
    case 2: {
      const double y = 400 * unit(rng);
      for (int i = 0; i < n; ++i) {
        c.start.emplace_back(onLine(i), y);
        c.end.push_back(place(400));
      }
      break;
    }
    case 3: {
      const double y = 400 * unit(rng), dy = 200 * unit(rng) - 100;
      for (int i = 0; i < n; ++i) {
        c.start.emplace_back(onLine(i), y);
        c.end.emplace_back(onLine(n - 1 - i), y + dy);
      }
      break;
    }
    case 4:
      for (int i = 0; i < n; ++i) {
        const Point p = place(400);
        c.start.push_back(p);
        c.end.push_back(p + place(0.01));
      }
      break;
    case 5: {
      const double y = 400 * unit(rng);
      const Point centre = place(400);
      const double radius = 50 + 150 * unit(rng);
      for (int i = 0; i < n; ++i) {
        c.start.emplace_back(onLine(i), y);
        const double angle = 2 * M_PI * i / n;
        c.end.push_back(centre + radius * Point(std::cos(angle), std::sin(angle)));
      }
      break;
    }
    default:
      for (int i = 0; i < n; ++i) c.start.push_back(place(100));
      for (int i = 0; i < n; ++i) c.end.push_back(place(400));
  }
  if (rng() % 3 == 0) {
    const int pins = 1 + static_cast<int>(rng() % 3);
    for (int p = 0; p < pins; ++p) {
      const int dancer = static_cast<int>(rng() % n);
      const double t = 0.05 + 0.9 * unit(rng);
      const Point at = place(400);
      bool clash = false;  // validation refuses one dancer pinned twice at one time
      for (const Pin& pin : c.pins) clash = clash || (pin.dancer == dancer && pin.t == t);
      if (!clash) c.pins.push_back({dancer, t, at});
    }
  }
  return c;
}

// The box of the held places (start, end, pins, key formations) and its diagonal.
struct HeldBox {
  Point low, high;
  double size() const { return (high - low).norm(); }
};
inline HeldBox heldBox(const Choreography& c) {
  HeldBox box{c.start[0], c.start[0]};
  auto add = [&](const Point& p) {
    box.low = box.low.cwiseMin(p);
    box.high = box.high.cwiseMax(p);
  };
  for (const Point& p : c.start) add(p);
  for (const Point& p : c.end) add(p);
  for (const Pin& pin : c.pins) add(pin.at);
  for (const KeyFormation& f : c.formations)
    for (const Point& p : f.at) add(p);
  return box;
}

// How far the farthest sample lies outside the held box, in units of the box's diagonal (0 inside).
inline double outsideHeldBox(const Choreography& c, const std::vector<Formation>& frames) {
  const HeldBox box = heldBox(c);
  double worst = 0;
  for (const Formation& f : frames)
    for (const Point& p : f) {
      const Point outside = (box.low - p).cwiseMax(p - box.high).cwiseMax(Point::Zero());
      worst = std::max(worst, outside.norm());
    }
  return box.size() > 0 ? worst / box.size() : worst;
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

inline double largestDistance(const std::vector<Formation>& a, const std::vector<Formation>& b,
                              int except = -1) {
  double worst = 0;
  for (size_t k = 0; k < a.size(); ++k)
    for (size_t i = 0; i < a[k].size(); ++i)
      if (static_cast<int>(i) != except) worst = std::max(worst, (a[k][i] - b[k][i]).norm());
  return worst;
}

inline bool allFinite(const std::vector<Formation>& frames) {
  for (const Formation& f : frames)
    for (const Point& p : f)
      if (!p.allFinite()) return false;
  return true;
}

}  // namespace samba::testing
