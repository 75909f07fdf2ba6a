#include "bench_cases.h"

#include <random>

namespace samba {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStage = 400;
constexpr double kCentre = 200;
constexpr double kCircleRadius = 150;
constexpr double kLineLeft = 40;
constexpr double kLineRight = 360;
constexpr int kTaylorTerms = 30;  // the 30th term of either series is below 1e-40 for |angle| <= pi

// Brings angle into [-pi, pi], where the Taylor series below converge fast.
double reduced(double angle) {
  if (angle > kPi) return angle - 2 * kPi;
  if (angle < -kPi) return angle + 2 * kPi;
  return angle;
}

// Sums the series x^k0/k0! - x^(k0+2)/(k0+2)! + ... (k0 = 1 for sin, 0 for cos), a fixed number
// of terms so the result is the same everywhere.
double taylor(double x, int firstPower) {
  double term = firstPower == 1 ? x : 1.0;
  double sum = term;
  for (int k = firstPower + 1; k < firstPower + 2 * kTaylorTerms; k += 2) {
    term = -term * x * x / (k * (k + 1));
    sum += term;
  }
  return sum;
}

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

double portableSin(double angle) { return taylor(reduced(angle), 1); }

double portableCos(double angle) { return taylor(reduced(angle), 0); }

Choreography lineToCircle(int dancers) {
  Formation start, end;
  for (int i = 0; i < dancers; ++i) {
    double x = dancers == 1 ? kCentre
                            : kLineLeft + (kLineRight - kLineLeft) * i / (dancers - 1);
    start.emplace_back(x, kCentre);
    double angle = 2 * kPi * i / dancers;
    end.emplace_back(kCentre + kCircleRadius * portableCos(angle),
                     kCentre + kCircleRadius * portableSin(angle));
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
