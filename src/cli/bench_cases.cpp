#include "bench_cases.h"

#include "core/elementary.h"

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

std::vector<BenchCase> benchCases() {
  std::vector<BenchCase> cases;
  for (int dancers : {10, 30, 100, 300}) {
    cases.push_back({"line-circle", lineToCircle(dancers)});
    cases.push_back({"random", randomPair(dancers, kBenchSeed)});
  }
  return cases;
}

}  // namespace samba
