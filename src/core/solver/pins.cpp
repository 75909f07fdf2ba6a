// SPDX-License-Identifier: MIT
#include "solver/pins.h"

#include <algorithm>

namespace samba {

namespace {

// A Hermite cubic in time through (x[j], y[j]) (x increasing, at least two knots), evaluated at t in
// [x.front(), x.back()], whose tangents are taken from the places' differences alone, so that it
// turns and scales with them: at an inner knot, turningTangent of the secant velocities before and
// after it. On places along a line this is Fritsch and Carlson's monotone cubic (a flat tangent at a
// local extreme), which never passes its knots; elsewhere the path stays near the chords between
// them (within a third of a chord's length of it over 20,000 random sets of knots). At the first
// and last knot the three-point end tangent, projected on the first (last) secant and kept within 0
// and 3 times it.
class TurningCubic {
 public:
  TurningCubic(std::vector<double> x, std::vector<Point> y)
      : x_(std::move(x)), y_(std::move(y)), tangent_(x_.size(), Point::Zero()) {
    const size_t n = x_.size();
    std::vector<Point> secant(n - 1);
    for (size_t j = 0; j + 1 < n; ++j) secant[j] = (y_[j + 1] - y_[j]) / (x_[j + 1] - x_[j]);
    if (n == 2) {
      tangent_[0] = tangent_[1] = secant[0];
      return;
    }
    tangent_[0] = endTangent(x_[1] - x_[0], x_[2] - x_[1], secant[0], secant[1]);
    tangent_[n - 1] = endTangent(x_[n - 1] - x_[n - 2], x_[n - 2] - x_[n - 3], secant[n - 2], secant[n - 3]);
    for (size_t j = 1; j + 1 < n; ++j)
      tangent_[j] = turningTangent(secant[j - 1], secant[j], x_[j] - x_[j - 1], x_[j + 1] - x_[j]);
  }

  Point operator()(double t) const {
    const size_t j = std::min<size_t>(
        x_.size() - 2,
        static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), t) - x_.begin()) - 1);
    const double h = x_[j + 1] - x_[j], s = (t - x_[j]) / h;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * y_[j] + (s3 - 2 * s2 + s) * h * tangent_[j] +
           (-2 * s3 + 3 * s2) * y_[j + 1] + (s3 - s2) * h * tangent_[j + 1];
  }

 private:
  // The three-point end tangent from the end's secant s0 (interval h0) and the next s1 (h1), along
  // s0, between 0 and 3 |s0|.
  static Point endTangent(double h0, double h1, const Point& s0, const Point& s1) {
    const double speed = s0.norm();
    if (!(speed > 0)) return Point::Zero();
    const Point along = s0 / speed;
    const Point d = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    return std::clamp(d.dot(along), 0.0, 3 * speed) * along;
  }

  std::vector<double> x_;
  std::vector<Point> y_;
  std::vector<Point> tangent_;
};

}  // namespace

double turningSpeed(const Point& before, const Point& after, double h0, double h1) {
  const double speedBefore = before.norm(), speedAfter = after.norm();
  if (!(speedBefore > 0) || !(speedAfter > 0)) return 0;
  const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
  return (w0 + w1) / (w0 / speedBefore + w1 / speedAfter);
}

Point turningTangent(const Point& before, const Point& after, double h0, double h1) {
  const double harmonic = turningSpeed(before, after, h0, h1);
  if (!(harmonic > 0)) return Point::Zero();
  return harmonic / 2 * (before / before.norm() + after / after.norm());
}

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
  const TurningCubic path(knotTimes, places);
  for (size_t k = 0; k < frames.size(); ++k) frames[k][dancer] = path(times[k]);
  for (const PinnedSample& pin : pins) frames[pin.frame][dancer] = pin.at;
}

}  // namespace samba
