// SPDX-License-Identifier: MIT
#include "solver/anchored.h"

#include "model/timeline.h"
#include "numerics/banded.h"
#include "numerics/parallel.h"
#include "numerics/smooth_step.h"
#include "solver/continuous_prediction.h"
#include "solver/kappa_search.h"
#include "solver/reused_neighbours.h"
#include "solver/tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace samba {

using Eigen::Matrix2d;

namespace {

// The dot product of x and y (of the same size) in four interleaved sums added pairwise: the order
// is fixed (Eigen's reductions sum in another order when vectorised natively than in WebAssembly),
// and the four sums do not wait for each other (2% off a pass of the random 30-dancer bench case).
double dot(const std::vector<double>& x, const std::vector<double>& y) {
  double sums[4] = {0, 0, 0, 0};
  const size_t size = x.size(), whole = size - size % 4;
  for (size_t j = 0; j < whole; j += 4)
    for (int lane = 0; lane < 4; ++lane) sums[lane] += x[j + lane] * y[j + lane];
  for (size_t j = whole; j < size; ++j) sums[j - whole] += x[j] * y[j];
  return (sums[0] + sums[1]) + (sums[2] + sums[3]);
}

// The mixing of the last kMixedPasses (iterate, correction) differences, in plain loops.
class AndersonMixing {
 public:
  explicit AndersonMixing(size_t size) : previousX_(size), previousF_(size), gamma_(kMixedPasses) {
    for (int k = 0; k < kMixedPasses; ++k) {
      dX_[k].resize(size);
      dF_[k].resize(size);
    }
  }

  void clear() {
    count_ = 0;
    havePrevious_ = false;
  }

  // The next iterate from x and its correction f (both of the given size), into next.
  void next(const std::vector<double>& x, const std::vector<double>& f, std::vector<double>& next) {
    const size_t size = x.size();
    if (havePrevious_) {
      const int slot = newest_ = (newest_ + 1) % kMixedPasses;
      for (size_t j = 0; j < size; ++j) {
        dX_[slot][j] = x[j] - previousX_[j];
        dF_[slot][j] = f[j] - previousF_[j];
      }
      count_ = std::min(count_ + 1, kMixedPasses);
      // The new difference's products with those kept (the others' products stay as they were).
      for (int p = 0; p < count_; ++p) {
        const int other = slotOf(p);
        products_[slot][other] = products_[other][slot] = dot(dF_[slot], dF_[other]);
      }
    }
    previousX_ = x;
    previousF_ = f;
    havePrevious_ = true;
    for (size_t j = 0; j < size; ++j) next[j] = x[j] + kMixing * f[j];
    if (count_ == 0) return;
    // gamma minimises |f - dF gamma|: (dF^T dF + tiny I) gamma = dF^T f, by Cholesky.
    double a[kMixedPasses][kMixedPasses], g[kMixedPasses];
    for (int p = 0; p < count_; ++p) {
      g[p] = dot(dF_[slotOf(p)], f);
      for (int q = 0; q <= p; ++q) a[p][q] = a[q][p] = products_[slotOf(p)][slotOf(q)];
    }
    double trace = 0;
    for (int p = 0; p < count_; ++p) trace += a[p][p];
    if (!(trace > 0)) return;
    for (int p = 0; p < count_; ++p) a[p][p] += 1e-10 * trace;
    for (int p = 0; p < count_; ++p) {
      for (int q = 0; q <= p; ++q) {
        double sum = a[p][q];
        for (int k = 0; k < q; ++k) sum -= a[p][k] * a[q][k];
        a[p][q] = p == q ? std::sqrt(std::max(sum, std::numeric_limits<double>::min())) : sum / a[q][q];
      }
    }
    for (int p = 0; p < count_; ++p) {
      double sum = g[p];
      for (int k = 0; k < p; ++k) sum -= a[p][k] * gamma_[k];
      gamma_[p] = sum / a[p][p];
    }
    for (int p = count_ - 1; p >= 0; --p) {
      double sum = gamma_[p];
      for (int k = p + 1; k < count_; ++k) sum -= a[k][p] * gamma_[k];
      gamma_[p] = sum / a[p][p];
    }
    for (int p = 0; p < count_; ++p) {
      const std::vector<double>& dx = dX_[slotOf(p)];
      const std::vector<double>& df = dF_[slotOf(p)];
      for (size_t j = 0; j < size; ++j) next[j] -= gamma_[p] * (dx[j] + kMixing * df[j]);
    }
  }

 private:
  // The p-th newest stored difference, p = 0 the newest.
  int slotOf(int p) const { return (newest_ - p + kMixedPasses) % kMixedPasses; }

  std::vector<double> dX_[kMixedPasses], dF_[kMixedPasses];
  std::vector<double> previousX_, previousF_;
  std::vector<double> gamma_;
  double products_[kMixedPasses][kMixedPasses] = {};  // dF_[s] . dF_[t], kept from pass to pass
  int count_ = 0, newest_ = 0;
  bool havePrevious_ = false;
};

// One dancer's path: the equations (A) of its free samples, with (K) of its held places added to
// those beside them, the factors fixed, linear in the correction, solved for it (zero at held
// samples). The unknowns are the 2 (m + 1) coordinates of
// frames 0..m; free frame b's two equations take rows 2 b and 2 b + 1 and couple it with its two
// neighbours (columns 2 b - 2 to 2 b + 3), a held frame's rows are the identity. As many equations as
// unknowns: solved directly (LU with partial pivoting, banded.h), not by normal equations, which
// square the condition (and with their assembly took 5% more of a pass).
class PathSolver {
 public:
  // wide: some held places have an equation (K), which couples the frames on either side of them
  // (columns 2 b - 4 to 2 b + 5 of frame b's rows).
  PathSolver(int frames, bool wide)
      : below_(wide ? 5 : 3), above_(below_), width_(bandRowWidth(below_, above_)), dimension_(2 * frames),
        band_(dimension_ * width_), rhs_(dimension_) {}

  void correct(const Frames& frames, const std::vector<Formation>& first,
               const std::vector<Matrix2d>& factors, const std::vector<double>& anchor,
               double stiffness, const std::vector<double>& passing, int dancer,
               std::vector<Point>& correction) {
    const std::vector<Formation>& p = frames.positions;
    const int last = frames.last(), n = frames.dancers;
    std::fill(band_.begin(), band_.end(), 0.0);
    held_.resize(last + 1);
    for (int f = 0; f <= last; ++f) held_[f] = frames.isHeld(f, dancer);
    for (int b = 0; b <= last; ++b) {
      double* const row0 = &band_[(2 * b) * width_];
      double* const row1 = &band_[(2 * b + 1) * width_];
      if (held_[b]) {
        // Held samples do not move: the identity with a zero right-hand side.
        row0[below_] = row1[below_] = 1;
        rhs_[2 * b] = rhs_[2 * b + 1] = 0;
        continue;
      }
      const Matrix2d& G = factors[b * n + dancer];
      const double e = stiffness * passing[b * n + dancer] * anchor[b], diagonal = 1 + e;
      // The residual of (A) and its derivatives by the samples of frames b - 1, b and b + 1.
      const double jacobian[3][2][2] = {{{G(0, 0) - 1, G(0, 1)}, {G(1, 0), G(1, 1) - 1}},
                                        {{diagonal, 0}, {0, diagonal}},
                                        {{-G(0, 0), -G(0, 1)}, {-G(1, 0), -G(1, 1)}}};
      const Point& before = p[b - 1][dancer];
      const Point& after = p[b + 1][dancer];
      const double dx = after.x() - before.x(), dy = after.y() - before.y();
      rhs_[2 * b] =
          -(diagonal * p[b][dancer].x() - (before.x() + (G(0, 0) * dx + G(0, 1) * dy)) - e * first[b][dancer].x());
      rhs_[2 * b + 1] =
          -(diagonal * p[b][dancer].y() - (before.y() + (G(1, 0) * dx + G(1, 1) * dy)) - e * first[b][dancer].y());
      for (int x = 0; x < 3; ++x) {
        const int fx = b - 1 + x;
        if (held_[fx]) continue;
        // Column 2 fx + cx of row 2 b + c sits at 2 (fx - b) + cx - c + below_.
        const int offset = 2 * (x - 1) + below_;
        row0[offset] = jacobian[x][0][0];
        row0[offset + 1] = jacobian[x][0][1];
        row1[offset - 1] = jacobian[x][1][0];
        row1[offset] = jacobian[x][1][1];
      }
    }
    for (int k = 1; k < last && !frames.through.empty(); ++k) {
      const double mu = frames.through[k * n + dancer];
      if (mu == 0 || !held_[k] || held_[k - 1] || held_[k + 1]) continue;
      // The held place's equation (K): its residual r = P_k-1 + G (P_k+1 - P_k-1) - P_k, the place's
      // own prediction from the samples beside it, enters their equations as the gradient of
      // mu |r|^2 / 2 would, (I - G)^T mu r in frame k - 1's and G^T mu r in frame k + 1's.
      const Matrix2d& G = factors[k * n + dancer];
      const Matrix2d blocks[2] = {Matrix2d::Identity() - G, G};
      const Point r = p[k - 1][dancer] + G * (p[k + 1][dancer] - p[k - 1][dancer]) - p[k][dancer];
      for (int side = 0; side < 2; ++side) {
        const int row = k - 1 + 2 * side;
        const Matrix2d weighted = mu * blocks[side].transpose();
        const Point push = weighted * r;
        rhs_[2 * row] -= push.x();
        rhs_[2 * row + 1] -= push.y();
        for (int other = 0; other < 2; ++other) {
          const Matrix2d block = weighted * blocks[other];
          const int column = k - 1 + 2 * other;
          for (int c = 0; c < 2; ++c)
            for (int cx = 0; cx < 2; ++cx)
              band_[(2 * row + c) * width_ + 2 * (column - row) + cx - c + below_] += block(c, cx);
        }
      }
    }
    solveBanded(band_, dimension_, below_, above_, rhs_);
    for (int b = 0; b <= last; ++b) correction[b] = Point(rhs_[2 * b], rhs_[2 * b + 1]);
  }

 private:
  int below_, above_, width_, dimension_;
  std::vector<double> band_, rhs_;
  std::vector<char> held_;  // whether each frame's sample of the dancer is held
};

}  // namespace

std::vector<double> travelStiffness(const std::vector<Formation>& first, double radius) {
  const int dancers = first.empty() ? 0 : static_cast<int>(first[0].size());
  std::vector<double> stiffness(dancers, 1.0);
  for (int i = 0; i < dancers; ++i) {
    double length = 0;
    for (size_t b = 1; b < first.size(); ++b) length += (first[b][i] - first[b - 1][i]).norm();
    const double radii = length / (kTravelRadii * radius);
    if (radii > 1) stiffness[i] = radii * radii;
  }
  return stiffness;
}

double passingStiffness(const Formation& before, const Formation& after, double dt, int dancer,
                        const Neighbours& neighbours, double radius) {
  const Point own = (after[dancer] - before[dancer]) / dt;
  double squares = 0, weight = 0;
  for (int j = 0; j < neighbours.count; ++j) {
    const int k = neighbours.neighbour[j];
    squares += neighbours.weight[j] * ((after[k] - before[k]) / dt - own).squaredNorm();
    weight += neighbours.weight[j];
  }
  const double reach = kPassingRadii * radius;
  return std::max(1.0, squares / std::max(weight, kLeastWeight) / (reach * reach));
}

void stiffenNearKnots(const Frames& frames, std::vector<double>& stiffness) {
  if (frames.through.empty()) return;
  const int last = frames.last(), n = frames.dancers;
  const std::vector<double>& t = frames.times;
  std::vector<double> largest(last + 1);
  for (int i = 0; i < n; ++i) {
    std::fill(largest.begin(), largest.end(), 1.0);
    bool any = false;
    for (int k = 1; k < last; ++k) {
      const double mu = frames.through[k * n + i];
      if (mu == 0) continue;
      any = true;
      // Only the frames within kNearKnotTime of the place: the times increase from frame to frame.
      auto stiffen = [&](int b) {
        const double near = smoothStep(1 - std::abs(t[b] - t[k]) / kNearKnotTime);
        largest[b] = std::max(largest[b], 1 + kNearKnotPull * mu * near);
      };
      for (int b = k; b >= 0 && t[k] - t[b] < kNearKnotTime; --b) stiffen(b);
      for (int b = k + 1; b <= last && t[b] - t[k] < kNearKnotTime; ++b) stiffen(b);
    }
    if (any)
      for (int b = 0; b <= last; ++b) stiffness[b * n + i] *= largest[b];
  }
}

AnchoredSolve solveAnchored(Frames& frames, double radius, double tolerance, int maxPasses,
                            double size, int threads, const PassObserver& onPass) {
  const std::vector<Formation> first = frames.positions;
  const int last = frames.last(), n = frames.dancers;
  AnchoredSolve solve;
  std::vector<double> anchor(last + 1, 0.0);
  auto setAnchor = [&](double kappa) {
    solve.anchor = kappa;
    for (int b = 1; b < last; ++b) {
      const double h = (frames.times[b + 1] - frames.times[b - 1]) / 2;
      anchor[b] = kappa * h * h / 2;
    }
  };
  setAnchor(kAnchor);
  const std::vector<double> stiffness = travelStiffness(first, radius);

  const size_t unknowns = 2 * static_cast<size_t>(n) * (last + 1);
  std::vector<Matrix2d> factors((last + 1) * n, Matrix2d::Identity());
  // c_b,i of (A), from the first pass's neighbours as its first fits find them.
  std::vector<double> passing((last + 1) * n, 1.0);
  std::vector<double> x(unknowns), f(unknowns), next(unknowns);
  const int workers = std::min(threadsFor(threads, static_cast<double>(n) * (last + 1)), std::max(1, std::max(n, last - 1)));
  WorkerPool pool(workers);
  solve.threads = pool.threads();
  std::vector<std::vector<Point>> paths(workers, std::vector<Point>(last + 1));
  AndersonMixing mixing(unknowns);
  const bool knots = std::any_of(frames.through.begin(), frames.through.end(), [](double mu) { return mu > 0; });
  std::vector<PathSolver> solvers(workers, PathSolver(last + 1, knots));
  std::vector<FitScratch> scratch(workers);
  // Each frame's neighbour lists, kept from pass to pass while its places move little (each frame is
  // fitted by one worker in a pass).
  std::vector<ReusedNeighbours> lists(last + 1);
  std::vector<double> frameErrors(last + 1, 0.0), largestOf(workers, 0.0);
  const double threshold = tolerance * size;
  StallTest stall;
  KappaSearch search;
  std::vector<Formation> kept;  // the solution of search.keptAnchor

  while (true) {
    std::vector<Formation>& p = frames.positions;
    // The factors of the current choreography, and its steadiness error by the paper's prediction
    // from the same fits, frame by frame (each frame's sum its own, added in order after).
    pool.forEachChunk(last - 1, [&](int begin, int end, int worker) {
      FitScratch& fits = scratch[worker];
      for (int b = begin + 1; b < end + 1; ++b) {
        const double u = fractionBetween(frames.times, b - 1, b, b + 1);
        const double transition = frames.times[frames.formationAfter[b]] - frames.times[frames.formationBefore[b]];
        const PaceBand band = paceBand((frames.times[b + 1] - frames.times[b - 1]) / transition);
        lists[b].update(p[b], radius, fits.queries, fits.neighbours);
        double frameError = 0;
        for (int i = 0; i < n; ++i) {
          lists[b].find(i, fits.neighbours);
          const LocalFit fit = fitLocal(p[b - 1], p[b + 1], i, fits.neighbours);
          const PredictionFactors both = predictionFactors(fit, u, frames.sense[b], band);
          factors[b * n + i] = both.continuous;
          // A held place's factor serves only (K), which predicts it at the dancer's pace.
          if (!frames.through.empty() && frames.through[b * n + i] > 0 && frames.isHeld(b, i))
            factors[b * n + i] = predictionFactors(fit, frames.pace[b * n + i], frames.sense[b], band).continuous;
          if (solve.passes == 1)
            passing[b * n + i] = passingStiffness(p[b - 1], p[b + 1], frames.times[b + 1] - frames.times[b - 1], i,
                                                  fits.neighbours, radius);
          const Point q = p[b - 1][i] + both.paper * (p[b + 1][i] - p[b - 1][i]);
          frameError += (q - p[b][i]).squaredNorm();
        }
        frameErrors[b] = frameError;
      }
    });
    if (solve.passes == 1) stiffenNearKnots(frames, passing);
    double error = 0;
    for (int b = 1; b < last; ++b) error += frameErrors[b];
    solve.history.push_back(last > 1 ? error / (static_cast<double>(last - 1) * n) : 0);
    if (onPass) onPass(solve.passes, solve.history.back());
    if (solve.passes >= maxPasses) {
      if (search.keptAnchor > 0) {
        p = kept;
        solve.anchor = search.keptAnchor;
      }
      break;
    }

    std::fill(largestOf.begin(), largestOf.end(), 0.0);
    pool.forEachChunk(n, [&](int begin, int end, int worker) {
      std::vector<Point>& path = paths[worker];
      double largest = 0;
      for (int i = begin; i < end; ++i) {
        solvers[worker].correct(frames, first, factors, anchor, stiffness[i], passing, i, path);
        for (int b = 0; b <= last; ++b) {
          const size_t j = 2 * (static_cast<size_t>(b) * n + i);
          x[j] = p[b][i].x();
          x[j + 1] = p[b][i].y();
          f[j] = path[b].x();
          f[j + 1] = path[b].y();
          largest = std::max(largest, path[b].norm());
        }
      }
      largestOf[worker] = std::max(largestOf[worker], largest);
    });
    const double largest = *std::max_element(largestOf.begin(), largestOf.end());
    ++solve.passes;
    const bool converged = largest <= threshold;
    if (converged)
      for (int b = 1; b < last; ++b)
        for (int i = 0; i < n; ++i) {
          const size_t j = 2 * (static_cast<size_t>(b) * n + i);
          p[b][i] += Point(f[j], f[j + 1]);
        }
    if (converged || stall.stalled(largest)) {
      // The attempt has ended (kappa_search.h): try the next kappa from the first pass, or return
      // the solution of the least kappa that converged.
      const double nextAnchor = search.next(solve.anchor, converged);
      if (nextAnchor == 0) {
        if (!converged) p = kept;
        solve.anchor = search.keptAnchor;
        break;
      }
      if (converged) kept = p;
      stall.clear();
      setAnchor(nextAnchor);
      p = first;
      mixing.clear();
      continue;
    }
    mixing.next(x, f, next);
    for (int b = 1; b < last; ++b)
      for (int i = 0; i < n; ++i) {
        if (frames.isHeld(b, i)) continue;
        const size_t j = 2 * (static_cast<size_t>(b) * n + i);
        p[b][i] = Point(next[j], next[j + 1]);
      }
  }
  return solve;
}

}  // namespace samba
