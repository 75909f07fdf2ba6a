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

}  // namespace samba
