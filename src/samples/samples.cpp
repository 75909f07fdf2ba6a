// SPDX-License-Identifier: MIT
#include "samples.h"

#include "core/model/validation.h"
#include "core/numerics/elementary.h"
#include "core/solver/containment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace samba {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStage = 400;
constexpr double kCentre = 200;
constexpr double kCircleRadius = 150;
constexpr double kLineLeft = 40;
constexpr double kLineRight = 360;

Choreography benchChoreography(Formation start, Formation end) {
  Choreography c;
  c.start = std::move(start);
  c.end = std::move(end);
  for (size_t i = 1; i < c.start.size(); ++i)
    c.links.push_back({static_cast<int>(i - 1), static_cast<int>(i)});
  c.settings.frames = 30;
  c.settings.radius = 150;
  return c;
}

}  // namespace

double unitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }
Choreography lineToCircle(int dancers) {
  Formation start, end;
  for (int i = 0; i < dancers; ++i) {
    double x = dancers == 1 ? kCentre
                            : kLineLeft + (kLineRight - kLineLeft) * i / (dancers - 1);
    start.emplace_back(x, kCentre);
    double angle = 2 * kPi * i / dancers;
    end.emplace_back(kCentre + kCircleRadius * elementary::cos(angle),
                     kCentre + kCircleRadius * elementary::sin(angle));
  }
  return benchChoreography(start, end);
}

Choreography randomPair(int dancers, std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  auto coordinate = [&bits] { return kStage * unitInterval(bits()); };
  Formation start, end;
  // x is drawn on its own line: the order in which function arguments are evaluated is unspecified.
  for (int i = 0; i < dancers; ++i) {
    double x = coordinate();
    start.emplace_back(x, coordinate());
  }
  for (int i = 0; i < dancers; ++i) {
    double x = coordinate();
    end.emplace_back(x, coordinate());
  }
  return benchChoreography(start, end);
}

Choreography lineBesideCircle(int dancers, double lineY, double cx, double cy, double radius) {
  Formation start, end;
  for (int i = 0; i < dancers; ++i) {
    start.emplace_back(kLineLeft + (kLineRight - kLineLeft) * i / (dancers - 1), lineY);
    const double angle = 2 * kPi * i / dancers;
    end.emplace_back(cx + radius * elementary::cos(angle), cy + radius * elementary::sin(angle));
  }
  return benchChoreography(start, end);
}

Choreography reversedLine(int dancers, double dy) {
  Formation start, end;
  for (int i = 0; i < dancers; ++i) {
    start.emplace_back(kLineLeft + (kLineRight - kLineLeft) * i / (dancers - 1), kCentre);
    end.emplace_back(kLineLeft + (kLineRight - kLineLeft) * (dancers - 1 - i) / (dancers - 1), kCentre + dy);
  }
  return benchChoreography(start, end);
}

Choreography twoClusters(std::uint64_t seed, double gap) {
  std::mt19937_64 bits(seed);
  Formation start, end;
  for (int i = 0; i < 16; ++i) {
    const double dx = 80 * unitInterval(bits()) - 40;
    const Point offset(dx, 80 * unitInterval(bits()) - 40);
    const bool right = i < 8;
    start.push_back(Point(right ? 150 : 150 + gap, right ? 250 : 260) + offset);
    end.push_back(Point(right ? 150 + gap : 150, right ? 250 : 260) + offset);
  }
  return benchChoreography(start, end);
}

Choreography gridToTurnedGrid(double angle) {
  Formation start, end;
  const double c = elementary::cos(angle), s = elementary::sin(angle);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Point p(-90 + 60 * i, -90 + 60 * j);
      start.push_back(Point(250, 250) + p);
      end.push_back(Point(550, 250) + Point(c * p.x() - s * p.y(), s * p.x() + c * p.y()));
    }
  return benchChoreography(start, end);
}

namespace {

Choreography randomDanceOf(std::uint64_t seed, int mostDancers);

}  // namespace

Choreography randomDance(std::uint64_t seed) { return randomDanceOf(seed, 60); }

Choreography propertyDance(std::uint64_t seed) {
  Choreography dance = randomDanceOf(seed, 200);
  // Another stream than the dance's own, so that these choices do not repeat its first draws.
  std::mt19937_64 bits(seed ^ 0x9E3779B97F4A7C15ULL);
  auto unit = [&bits] { return unitInterval(bits()); };
  const size_t n = dance.start.size();
  if (bits() % 4 == 0) {
    const int count = 1 + static_cast<int>(bits() % 3);
    double t = 0;
    for (int k = 0; k < count; ++k) {
      t += (1 - t) * (0.1 + 0.8 * unit()) / (count - k);
      KeyFormation formation{t, Formation(n)};
      const bool between = bits() % 2 == 0;
      for (size_t i = 0; i < n; ++i) {
        const Point random(kStage * unit(), kStage * unit());
        formation.at[i] = between ? dance.start[i] + t * (dance.end[i] - dance.start[i]) +
                                        0.1 * (random - Point(kCentre, kCentre))
                                  : random;
      }
      dance.formations.push_back(std::move(formation));
    }
    // A pin at a key formation's time must agree with it; none is left there.
    std::vector<Pin> pins;
    for (const Pin& pin : dance.pins) {
      bool atFormation = false;
      for (const KeyFormation& formation : dance.formations) atFormation = atFormation || formation.t == pin.t;
      if (!atFormation) pins.push_back(pin);
    }
    dance.pins = pins;
  }
  auto transform = [&](double scale, const Point& offset, bool scaleRadius) {
    auto move = [&](Point& p) { p = scale * p + offset; };
    for (Point& p : dance.start) move(p);
    for (Point& p : dance.end) move(p);
    for (Pin& pin : dance.pins) move(pin.at);
    for (KeyFormation& formation : dance.formations)
      for (Point& p : formation.at) move(p);
    if (scaleRadius) dance.settings.radius *= scale;
  };
  // The held places reach past the stage (a line moved by dy, a circle about a point near its edge),
  // so the scale to the limit is taken from their own extent.
  auto extent = [&dance] {
    const HeldBox box = heldBox(dance);
    return std::max(box.low.cwiseAbs().maxCoeff(), box.high.cwiseAbs().maxCoeff());
  };
  switch (bits() % 8) {
    case 0: {
      const double scale = kMaxCoordinate * (0.5 + 0.4 * unit()) / std::max(extent(), 1.0);
      transform(scale, Point::Zero(), bits() % 2 == 0);
      break;
    }
    case 1: transform(1e-6, Point::Zero(), bits() % 2 == 0); break;
    case 2: {
      const double offset = (kMaxCoordinate - 2 * kStage) * (bits() % 2 == 0 ? 1 : -1);
      transform(1, Point(offset, -offset), false);
      break;
    }
    default: break;
  }
  return dance;
}

namespace {

Choreography randomDanceOf(std::uint64_t seed, int mostDancers) {
  std::mt19937_64 bits(seed);
  auto unit = [&bits] { return unitInterval(bits()); };
  auto place = [&](double size) {
    const double x = size * unit();
    return Point(x, size * unit());
  };
  const int n = 1 + static_cast<int>(bits() % mostDancers);
  auto onLine = [&](int i) { return n == 1 ? kCentre : kLineLeft + (kLineRight - kLineLeft) * i / (n - 1); };
  Formation start, end;
  switch (bits() % 7) {
    case 0:
      for (int i = 0; i < n; ++i) start.push_back(place(kStage));
      for (int i = 0; i < n; ++i) end.push_back(place(kStage));
      break;
    case 1: {
      const Point spot = place(kStage);
      for (int i = 0; i < n; ++i) {
        start.push_back(place(kStage));
        end.push_back(spot);
      }
      if (bits() % 2) std::swap(start, end);
      break;
    }
    case 2: {
      const double y = kStage * unit();
      for (int i = 0; i < n; ++i) {
        start.emplace_back(onLine(i), y);
        end.push_back(place(kStage));
      }
      break;
    }
    case 3: {
      const double y = kStage * unit(), dy = 200 * unit() - 100;
      for (int i = 0; i < n; ++i) {
        start.emplace_back(onLine(i), y);
        end.emplace_back(onLine(n - 1 - i), y + dy);
      }
      break;
    }
    case 4:
      for (int i = 0; i < n; ++i) {
        const Point p = place(kStage);
        start.push_back(p);
        end.push_back(p + place(0.01));
      }
      break;
    case 5: {
      const double y = kStage * unit();
      const Point centre = place(kStage);
      const double radius = 50 + 150 * unit();
      for (int i = 0; i < n; ++i) {
        start.emplace_back(onLine(i), y);
        const double angle = 2 * kPi * i / n;
        end.push_back(centre + radius * Point(elementary::cos(angle), elementary::sin(angle)));
      }
      break;
    }
    default:
      for (int i = 0; i < n; ++i) start.push_back(place(kStage / 4));
      for (int i = 0; i < n; ++i) end.push_back(place(kStage));
  }
  Choreography dance = benchChoreography(start, end);
  if (bits() % 3 == 0) {
    const int pins = 1 + static_cast<int>(bits() % 3);
    for (int p = 0; p < pins; ++p) {
      const int dancer = static_cast<int>(bits() % n);
      const double t = 0.05 + 0.9 * unit();
      const Point at = place(kStage);
      bool clash = false;  // one dancer pinned twice at one time is refused by validation
      for (const Pin& pin : dance.pins) clash = clash || (pin.dancer == dancer && pin.t == t);
      if (!clash) dance.pins.push_back({dancer, t, at});
    }
  }
  return dance;
}

}  // namespace

std::vector<NamedChoreography> dragFamilies() {
  std::vector<NamedChoreography> families{{"line below circle 11", lineBesideCircle(11, 70, 200, 270, 105)}};
  for (int n : {8, 16, 24})
    for (int cy : {230, 300})
      for (int radius : {80, 130})
        families.push_back({"line beside circle " + std::to_string(n) + " at " + std::to_string(cy) +
                                " radius " + std::to_string(radius),
                            lineBesideCircle(n, 70, 200, cy, radius)});
  families.push_back({"line through circle 12", lineBesideCircle(12, 200, 200, 200, 150)});
  for (int seed = 1; seed <= 6; ++seed) {
    const int n = 10 + (seed * 7) % 31;
    families.push_back({"random " + std::to_string(n) + " seed " + std::to_string(seed), randomPair(n, seed)});
  }
  families.push_back({"two clusters", twoClusters(3, 500)});
  families.push_back({"two clusters close", twoClusters(7, 350)});
  families.push_back({"grid to turned grid", gridToTurnedGrid(0.9)});
  families.push_back({"grid to half-turned grid", gridToTurnedGrid(2.5)});
  families.push_back({"reversed line 12", reversedLine(12, 100)});
  families.push_back({"reversed line in place 9", reversedLine(9, 0)});
  return families;
}

std::vector<NamedChoreography> dragVariants(std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  auto unit = [&bits] { return unitInterval(bits()); };
  auto between = [&](int least, int most) { return least + static_cast<int>(bits() % (most - least + 1)); };
  auto number = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return std::string(text);
  };
  std::vector<NamedChoreography> variants;
  for (int k = 0; k < 12; ++k) {
    const int n = between(8, 30);
    const double lineY = 40 + 60 * unit(), cx = 150 + 100 * unit(), cy = 220 + 100 * unit(), radius = 70 + 70 * unit();
    variants.push_back({"line of " + std::to_string(n) + " at y " + number(lineY) + " beside circle (" + number(cx) +
                            ", " + number(cy) + ") radius " + number(radius),
                        lineBesideCircle(n, lineY, cx, cy, radius)});
  }
  for (int k = 0; k < 20; ++k) {
    const int n = between(10, 40);
    const std::uint64_t pairSeed = bits();
    variants.push_back({"random " + std::to_string(n) + " seed " + std::to_string(pairSeed), randomPair(n, pairSeed)});
  }
  for (int k = 0; k < 3; ++k) {
    const std::uint64_t clusterSeed = bits();
    const double gap = 300 + 300 * unit();
    variants.push_back({"two clusters seed " + std::to_string(clusterSeed) + " gap " + number(gap), twoClusters(clusterSeed, gap)});
  }
  for (int k = 0; k < 3; ++k) {
    const double angle = 0.3 + 2.8 * unit();
    variants.push_back({"grid to grid turned by " + number(angle), gridToTurnedGrid(angle)});
  }
  for (int k = 0; k < 3; ++k) {
    const int n = between(6, 16);
    const double dy = 150 * unit();
    variants.push_back({"reversed line " + std::to_string(n) + " moved by " + number(dy), reversedLine(n, dy)});
  }
  return variants;
}

Choreography crowd(int dancers, bool turned, std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  const double side = std::sqrt(dancers * kPi * kCircleRadius * kCircleRadius / 10);
  const double spacing = side / std::sqrt(static_cast<double>(dancers));
  auto place = [&] {
    const double x = side * unitInterval(bits());
    return Point(x, side * unitInterval(bits()));
  };
  Formation start, end;
  for (int i = 0; i < dancers; ++i) start.push_back(place());
  const Point centre(side / 2, side / 2);
  const double c = 0.7 * elementary::cos(0.6), s = 0.7 * elementary::sin(0.6);
  for (int i = 0; i < dancers; ++i) {
    if (!turned) {
      end.push_back(place());
      continue;
    }
    const Point v = start[i] - centre;
    const double jitterX = spacing * (0.2 * unitInterval(bits()) - 0.1);
    const Point jitter(jitterX, spacing * (0.2 * unitInterval(bits()) - 0.1));
    end.push_back(centre + Point(c * v.x() - s * v.y(), s * v.x() + c * v.y()) + jitter);
  }
  return benchChoreography(start, end);
}

std::vector<BenchCase> crowdCases() {
  std::vector<BenchCase> cases;
  for (int dancers : {250, 500, 1000, 2000, 4000, 10000}) {
    cases.push_back({"crowd-turn", crowd(dancers, true, kBenchSeed + dancers)});
    cases.push_back({"crowd-random", crowd(dancers, false, kBenchSeed + dancers)});
  }
  return cases;
}

namespace {

// n places spacing apart on the horizontal line through centre.
Formation lineOf(int n, double spacing, const Point& centre) {
  Formation line;
  for (int i = 0; i < n; ++i) line.emplace_back(centre.x() + spacing * (i - (n - 1) / 2.0), centre.y());
  return line;
}

Choreography toLine(Formation formation, double lineSpacing, const Point& lineCentre, bool reverse) {
  Formation line = lineOf(static_cast<int>(formation.size()), lineSpacing, lineCentre);
  return reverse ? benchChoreography(std::move(line), std::move(formation))
                 : benchChoreography(std::move(formation), std::move(line));
}

Choreography blockToLineAt(int rows, int columns, double spacing, double lineSpacing, LineOrder order,
                           bool reverse, const Point& lineCentre) {
  Formation block;
  for (int k = 0; k < rows * columns; ++k) {
    int row = k / columns, column = k % columns;
    if (order == LineOrder::Columns) {
      column = k / rows;
      row = k % rows;
    } else if (order == LineOrder::Snake && row % 2 == 1) {
      column = columns - 1 - column;
    }
    block.emplace_back(kCentre + spacing * (column - (columns - 1) / 2.0), kCentre + spacing * (row - (rows - 1) / 2.0));
  }
  return toLine(std::move(block), lineSpacing, lineCentre, reverse);
}

Formation circleOf(int n, double radius) {
  Formation circle;
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * kPi * i / n;
    circle.push_back(Point(kCentre, kCentre) + radius * Point(elementary::cos(angle), elementary::sin(angle)));
  }
  return circle;
}

// The hollow square of side places a side, going round from its top left corner.
Formation squareOf(int side, double spacing) {
  Formation square;
  const double half = spacing * (side - 1) / 2;
  const Point corner(kCentre - half, kCentre - half);
  for (int k = 0; k < side - 1; ++k) square.push_back(corner + Point(spacing * k, 0));
  for (int k = 0; k < side - 1; ++k) square.push_back(corner + Point(2 * half, spacing * k));
  for (int k = 0; k < side - 1; ++k) square.push_back(corner + Point(2 * half - spacing * k, 2 * half));
  for (int k = 0; k < side - 1; ++k) square.push_back(corner + Point(0, 2 * half - spacing * k));
  return square;
}

const char* orderName(LineOrder order) {
  return order == LineOrder::Rows ? "rows" : order == LineOrder::Columns ? "columns" : "snake";
}

}  // namespace

Choreography blockToLine(int rows, int columns, double spacing, double lineSpacing, LineOrder order, bool reverse) {
  return blockToLineAt(rows, columns, spacing, lineSpacing, order, reverse, Point(kCentre, kCentre));
}

Choreography circleToLine(int dancers, double radius, double lineSpacing, bool reverse) {
  return toLine(circleOf(dancers, radius), lineSpacing, Point(kCentre, kCentre), reverse);
}

Choreography squareToLine(int side, double spacing, double lineSpacing, bool reverse) {
  return toLine(squareOf(side, spacing), lineSpacing, Point(kCentre, kCentre), reverse);
}

Choreography rigidTurn(RigidShape shape, int dancers, double degrees, std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  Formation start;
  if (shape == RigidShape::Circle) {
    start = circleOf(dancers, 60);
  } else if (shape == RigidShape::Triangle) {
    start = {Point(170, 180), Point(240, 190), Point(200, 250)};
  } else {
    while (static_cast<int>(start.size()) < dancers) {
      const double x = 120 * unitInterval(bits()) - 60;
      const Point p(x, 120 * unitInterval(bits()) - 60);
      if (p.norm() <= 60) start.push_back(Point(kCentre, kCentre) + p);
    }
  }
  const double angle = degrees * kPi / 180, c = elementary::cos(angle), s = elementary::sin(angle);
  const Point pivot(kCentre + 15, kCentre - 10), shift(20, 10);
  Formation end;
  for (const Point& p : start) {
    const Point v = p - pivot;
    end.push_back(pivot + Point(c * v.x() - s * v.y(), s * v.x() + c * v.y()) + shift);
  }
  return benchChoreography(std::move(start), std::move(end));
}

Choreography linesPassing(int dancers, double gap) {
  Formation start, end;
  for (const double side : {-1.0, 1.0})
    for (int i = 0; i < dancers; ++i) {
      const double x = kCentre + (dancers == 1 ? 0 : 120.0 * i / (dancers - 1) - 60) + 20 * side;
      start.emplace_back(x, kCentre + side * gap);
      end.emplace_back(x, kCentre - side * gap);
    }
  return benchChoreography(std::move(start), std::move(end));
}

Choreography mirroredGroup(int dancers, double degrees, double shift, std::uint64_t seed) {
  Choreography group = rigidTurn(RigidShape::Random, dancers, 0, seed);
  const double angle = 2 * degrees * kPi / 180, c = elementary::cos(angle), s = elementary::sin(angle);
  for (size_t i = 0; i < group.start.size(); ++i) {
    const Point v = group.start[i] - Point(kCentre, kCentre);
    group.end[i] = Point(kCentre + shift, kCentre) + Point(c * v.x() + s * v.y(), s * v.x() - c * v.y());
  }
  return group;
}

std::vector<NamedChoreography> lineFamilies() {
  std::vector<NamedChoreography> families;
  for (const bool reverse : {false, true}) {
    const std::string to = reverse ? " from a line" : " to a line";
    for (int k = 3; k <= 8; ++k)
      for (const LineOrder order : {LineOrder::Rows, LineOrder::Columns, LineOrder::Snake})
        for (const double lineSpacing : {40.0, 20.0})
          families.push_back({"block " + std::to_string(k) + "x" + std::to_string(k) + " by " + orderName(order) + to +
                                  " spaced " + std::to_string(static_cast<int>(lineSpacing)),
                              blockToLine(k, k, 40, lineSpacing, order, reverse)});
    for (int n : {6, 8, 12, 16, 24})
      for (const double lineSpacing : {40.0, 20.0})
        families.push_back({"circle of " + std::to_string(n) + to + " spaced " + std::to_string(static_cast<int>(lineSpacing)),
                            circleToLine(n, 20.0 * n / kPi, lineSpacing, reverse)});
    for (int side : {3, 4, 6})
      families.push_back({"square of side " + std::to_string(side) + to, squareToLine(side, 40, 40, reverse)});
  }
  return families;
}

std::vector<NamedChoreography> lineVariants(std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  auto unit = [&bits] { return unitInterval(bits()); };
  auto between = [&](int least, int most) { return least + static_cast<int>(bits() % (most - least + 1)); };
  auto number = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return std::string(text);
  };
  std::vector<NamedChoreography> variants;
  for (int k = 0; k < 6; ++k) {
    const int rows = between(2, 9), columns = between(2, 9);
    const LineOrder order = static_cast<LineOrder>(bits() % 3);
    const bool reverse = bits() % 2 == 1;
    const double spacing = 20 + 40 * unit(), lineSpacing = spacing * (0.3 + 1.2 * unit());
    const Point centre(kCentre + 400 * unit() - 200, kCentre + 400 * unit() - 200);
    variants.push_back({"block " + std::to_string(rows) + "x" + std::to_string(columns) + " by " + orderName(order) + " spaced " +
                            number(spacing) + (reverse ? " from" : " to") + " a line spaced " + number(lineSpacing) +
                            " at (" + number(centre.x()) + ", " + number(centre.y()) + ")",
                        blockToLineAt(rows, columns, spacing, lineSpacing, order, reverse, centre)});
  }
  for (int k = 0; k < 3; ++k) {
    const int n = between(5, 40);
    const bool reverse = bits() % 2 == 1;
    const double radius = 40 + 160 * unit(), lineSpacing = 2 * kPi * radius / n * (0.3 + 1.2 * unit());
    const Point centre(kCentre + 400 * unit() - 200, kCentre + 400 * unit() - 200);
    variants.push_back({"circle of " + std::to_string(n) + " radius " + number(radius) + (reverse ? " from" : " to") +
                            " a line spaced " + number(lineSpacing) + " at (" + number(centre.x()) + ", " + number(centre.y()) + ")",
                        toLine(circleOf(n, radius), lineSpacing, centre, reverse)});
  }
  for (int k = 0; k < 2; ++k) {
    const int side = between(3, 8);
    const bool reverse = bits() % 2 == 1;
    const double spacing = 20 + 40 * unit(), lineSpacing = spacing * (0.3 + 1.2 * unit());
    const Point centre(kCentre + 400 * unit() - 200, kCentre + 400 * unit() - 200);
    variants.push_back({"square of side " + std::to_string(side) + " spaced " + number(spacing) + (reverse ? " from" : " to") +
                            " a line spaced " + number(lineSpacing) + " at (" + number(centre.x()) + ", " + number(centre.y()) + ")",
                        toLine(squareOf(side, spacing), lineSpacing, centre, reverse)});
  }
  return variants;
}

std::vector<BenchCase> benchCases() {
  std::vector<BenchCase> cases;
  for (int dancers : {10, 30, 100, 300}) {
    cases.push_back({"line-circle", lineToCircle(dancers)});
    cases.push_back({"random", randomPair(dancers, kBenchSeed)});
  }
  return cases;
}

std::vector<BenchCase> formationDances() {
  std::vector<BenchCase> dances;
  for (int n : {10, 30}) {
    // The line at the bottom of the stage, the circle in the middle, the V at the top: the dancers
    // travel on, so a steadied path has no reason to turn sharply at the circle.
    Choreography dance = lineToCircle(n);
    Formation v;
    for (int i = 0; i < n; ++i) {
      const double x = kLineLeft + (kLineRight - kLineLeft) * i / (n - 1);
      dance.start[i].y() = kStage;
      v.emplace_back(x, (x > kCentre ? x - kCentre : kCentre - x) * 0.5 - kStage / 2);
    }
    dance.formations.push_back({0.5, dance.end});
    dance.end = v;
    dances.push_back({"line-circle-v", dance});

    Choreography random = randomPair(n, kBenchSeed + n);
    for (int k = 1; k <= 3; ++k)
      random.formations.push_back({0.25 * k, randomPair(n, kBenchSeed + 100 * k + n).start});
    dances.push_back({"random-3", random});
  }
  return dances;
}

namespace {

// n places in the given shape (0 a line, 1 a circle, 2 a block, 3 a V, 4 random, drawn from bits)
// about centre, spacing apart and turned by angle.
Formation shapeAt(int shape, int n, const Point& centre, double angle, double spacing, std::mt19937_64& bits) {
  auto unit = [&bits] { return unitInterval(bits()); };
  const double c = elementary::cos(angle), s = elementary::sin(angle);
  const int width = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  Formation formation;
  for (int i = 0; i < n; ++i) {
    const double along = spacing * (i - (n - 1) / 2.0);
    Point p;
    switch (shape) {
      case 0: p = Point(along, 0); break;
      case 1: {
        const double around = 2 * kPi * i / n, radius = std::max(40.0, spacing * n / (2 * kPi));
        p = radius * Point(elementary::cos(around), elementary::sin(around));
        break;
      }
      case 2: p = spacing * Point(i % width - (width - 1) / 2.0, i / width - (width - 1) / 2.0); break;
      case 3: p = Point(along, 0.6 * std::abs(along)); break;
      default: {
        const double x = 300 * (unit() - 0.5);
        p = Point(x, 300 * (unit() - 0.5));
      }
    }
    formation.push_back(centre + Point(c * p.x() - s * p.y(), s * p.x() + c * p.y()));
  }
  return formation;
}

// n places in the given shape, placed, sized and turned by the next draws.
Formation shapeOf(int shape, int n, std::mt19937_64& bits) {
  auto unit = [&bits] { return unitInterval(bits()); };
  const Point centre(100 + 200 * unit(), 100 + 200 * unit());
  const double angle = 2 * kPi * unit(), spacing = 20 + 20 * unit();
  return shapeAt(shape, n, centre, angle, spacing, bits);
}

}  // namespace

Choreography keyFormationDance(std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  const int n = 3 + static_cast<int>(bits() % 28);
  const int from = static_cast<int>(bits() % 5);
  const int through = (from + 1 + static_cast<int>(bits() % 4)) % 5;
  const int to = static_cast<int>(bits() % 5);
  Formation start = shapeOf(from, n, bits);
  Formation key = shapeOf(through, n, bits);
  Formation end = shapeOf(to, n, bits);
  if (seed % 2 == 1)
    for (int i = n - 1; i > 0; --i) std::swap(key[i], key[bits() % (i + 1)]);
  Choreography dance = benchChoreography(std::move(start), std::move(end));
  dance.formations.push_back({0.2 + 0.6 * unitInterval(bits()), std::move(key)});
  return dance;
}

std::vector<NamedChoreography> frontFormationDances() {
  static const char* const names[] = {"line", "circle", "block", "V"};
  std::mt19937_64 unused(0);  // no shape here is random
  std::vector<NamedChoreography> dances;
  for (const int n : {6, 12, 25})
    for (int from = 0; from < 4; ++from)
      for (int through = 0; through < 4; ++through)
        for (int to = 0; through != from && to < 4; ++to)
          for (const double t : {0.3, 0.5, 0.7}) {
            const double spacing = n == 25 ? 24 : 30;
            Choreography dance = benchChoreography(shapeAt(from, n, Point(kCentre, 330), 0, spacing, unused),
                                                   shapeAt(to, n, Point(kCentre, 70), 0, spacing, unused));
            dance.formations.push_back({t, shapeAt(through, n, Point(kCentre, kCentre), 0, spacing, unused)});
            dances.push_back({std::string(names[from]) + "-" + names[through] + "-" + names[to] + " of " +
                                  std::to_string(n) + " at " + std::to_string(t).substr(0, 3),
                              std::move(dance)});
          }
  return dances;
}

}  // namespace samba
