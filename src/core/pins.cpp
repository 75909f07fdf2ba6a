#include "pins.h"

#include <algorithm>
#include <cmath>

namespace samba {

namespace {

// The monotone cubic (Fritsch and Carlson's shape-preserving Hermite interpolant, per coordinate)
// through (x[j], y[j]) (x increasing, at least two knots), evaluated at t in [x.front(), x.back()]:
// between two knots each coordinate stays between its values at them.
class MonotoneCubic {
 public:
  MonotoneCubic(std::vector<double> x, std::vector<Point> y)
      : x_(std::move(x)), y_(std::move(y)), slope_(x_.size(), Point::Zero()) {
    const size_t n = x_.size();
    std::vector<Point> secant(n - 1);
    for (size_t j = 0; j + 1 < n; ++j) secant[j] = (y_[j + 1] - y_[j]) / (x_[j + 1] - x_[j]);
    for (int c = 0; c < 2; ++c) {
      if (n == 2) {
        slope_[0][c] = slope_[1][c] = secant[0][c];
        continue;
      }
      slope_[0][c] = endSlope(x_[1] - x_[0], x_[2] - x_[1], secant[0][c], secant[1][c]);
      slope_[n - 1][c] = endSlope(x_[n - 1] - x_[n - 2], x_[n - 2] - x_[n - 3], secant[n - 2][c],
                                  secant[n - 3][c]);
      for (size_t j = 1; j + 1 < n; ++j) {
        const double s0 = secant[j - 1][c], s1 = secant[j][c];
        if (s0 * s1 <= 0) continue;  // a local extreme of the data: a flat tangent
        // The weighted harmonic mean of the secants (Fritsch and Butland), which keeps the
        // interpolant monotone on both sides.
        const double h0 = x_[j] - x_[j - 1], h1 = x_[j + 1] - x_[j];
        const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
        slope_[j][c] = (w0 + w1) / (w0 / s0 + w1 / s1);
      }
    }
  }

  Point operator()(double t) const {
    const size_t j = std::min<size_t>(
        x_.size() - 2,
        static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), t) - x_.begin()) - 1);
    const double h = x_[j + 1] - x_[j], s = (t - x_[j]) / h;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * y_[j] + (s3 - 2 * s2 + s) * h * slope_[j] +
           (-2 * s3 + 3 * s2) * y_[j + 1] + (s3 - s2) * h * slope_[j + 1];
  }

 private:
  // The three-point end slope, kept to the sign of the first secant and at most three times it.
  static double endSlope(double h0, double h1, double s0, double s1) {
    const double d = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if (d * s0 <= 0) return 0;
    if (s0 * s1 <= 0 && std::fabs(d) > 3 * std::fabs(s0)) return 3 * s0;
    return d;
  }

  std::vector<double> x_;
  std::vector<Point> y_;
  std::vector<Point> slope_;
};

}  // namespace

void bendThroughPins(std::vector<Formation>& frames, const std::vector<double>& times,
                     const std::vector<int>& heldFrames, int dancer,
                     std::vector<PinnedSample> pins) {
  if (pins.empty()) return;
  for (int frame : heldFrames) pins.push_back({frame, frames[frame][dancer]});
  // Held frames and pins that agree (validation refuses those that do not) are one knot.
  std::stable_sort(pins.begin(), pins.end(),
                   [](const PinnedSample& a, const PinnedSample& b) { return a.frame < b.frame; });
  pins.erase(std::unique(pins.begin(), pins.end(),
                         [](const PinnedSample& a, const PinnedSample& b) { return a.frame == b.frame; }),
             pins.end());
  std::vector<double> knotTimes;
  std::vector<Point> places;
  for (const PinnedSample& pin : pins) {
    knotTimes.push_back(times[pin.frame]);
    places.push_back(pin.at);
  }
  const MonotoneCubic path(knotTimes, places);
  for (size_t k = 0; k < frames.size(); ++k) frames[k][dancer] = path(times[k]);
  for (const PinnedSample& pin : pins) frames[pin.frame][dancer] = pin.at;
}

}  // namespace samba
