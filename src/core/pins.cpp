#include "pins.h"

#include <algorithm>

namespace samba {

namespace {

// The natural cubic spline through (x[j], y[j]) (x increasing, at least two knots), evaluated at t in
// [x.front(), x.back()]: second derivatives from the tridiagonal system, zero at both ends.
class NaturalSpline {
 public:
  NaturalSpline(std::vector<double> x, std::vector<Point> y)
      : x_(std::move(x)), y_(std::move(y)), m_(x_.size(), Point::Zero()) {
    const size_t n = x_.size();
    if (n < 3) return;
    std::vector<double> diagonal(n), upper(n);
    std::vector<Point> rhs(n, Point::Zero());
    for (size_t j = 1; j + 1 < n; ++j) {
      const double h0 = x_[j] - x_[j - 1], h1 = x_[j + 1] - x_[j];
      diagonal[j] = 2 * (h0 + h1);
      upper[j] = h1;
      rhs[j] = 6 * ((y_[j + 1] - y_[j]) / h1 - (y_[j] - y_[j - 1]) / h0);
      if (j > 1) {
        // Eliminate the sub-diagonal entry h0 with the previous row.
        const double factor = h0 / diagonal[j - 1];
        diagonal[j] -= factor * upper[j - 1];
        rhs[j] -= factor * rhs[j - 1];
      }
    }
    for (int j = static_cast<int>(n) - 2; j >= 1; --j)
      m_[j] = (rhs[j] - upper[j] * m_[j + 1]) / diagonal[j];
  }

  Point operator()(double t) const {
    const size_t j = std::min<size_t>(
        x_.size() - 2,
        static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), t) - x_.begin()) - 1);
    const double h = x_[j + 1] - x_[j], a = x_[j + 1] - t, b = t - x_[j];
    return (m_[j] * a * a * a + m_[j + 1] * b * b * b) / (6 * h) +
           (y_[j] / h - m_[j] * h / 6) * a + (y_[j + 1] / h - m_[j + 1] * h / 6) * b;
  }

 private:
  std::vector<double> x_;
  std::vector<Point> y_;
  std::vector<Point> m_;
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
  std::vector<Point> corrections;
  std::vector<bool> knot(frames.size(), false);
  for (const PinnedSample& pin : pins) {
    knotTimes.push_back(times[pin.frame]);
    corrections.push_back(pin.at - frames[pin.frame][dancer]);
    knot[pin.frame] = true;
  }
  const NaturalSpline correction(knotTimes, corrections);
  for (size_t k = 0; k < frames.size(); ++k)
    if (!knot[k]) frames[k][dancer] += correction(times[k]);
  for (const PinnedSample& pin : pins) frames[pin.frame][dancer] = pin.at;
}

}  // namespace samba
