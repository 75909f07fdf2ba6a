// SPDX-License-Identifier: MIT
// formations.h: what the solver tests share beyond the sample choreographies (src/samples): a
// choreography from two formations, and measurements of the resulting paths.
#pragma once

#include "core/model/choreography.h"
#include "core/solver/containment.h"
#include "core/solver/samba.h"
#include "samples/samples.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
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

// Whether the motion of L is one a performer can dance at its own steady pace, by its eigenvalues
// (or their complex modulus) and singular values as Eigen computes them: every eigenvalue's
// magnitude within [0.05, 20] (an exponential pace from 1 to 0.05 over 31 steps puts 3 times the
// mean step into the first), both of one sign, and the smaller singular value at least 0.03 of the
// larger. Elsewhere SAMBA Studio moves the collapsing direction at an even pace
// (continuous_prediction.h).
inline bool danceable(const Eigen::Matrix2d& L) {
  const Eigen::EigenSolver<Eigen::Matrix2d> eigen(L);
  const auto values = eigen.eigenvalues();
  for (int k = 0; k < 2; ++k)
    if (std::abs(values[k]) < 0.05 || std::abs(values[k]) > 20) return false;
  if (values[0].imag() == 0 && values[0].real() * values[1].real() <= 0) return false;
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(L);
  return svd.singularValues()[1] >= 0.03 * svd.singularValues()[0];
}

// The size of the circle about the centroid of the start and end points that holds them all.
inline double size(const Choreography& c) { return stageSize(c.start, c.end); }

inline Point rotated(const Point& p, double angle) {
  return {std::cos(angle) * p.x() - std::sin(angle) * p.y(),
          std::sin(angle) * p.x() + std::cos(angle) * p.y()};
}

// frames as SAMBA Studio returns them: within a quarter of its diagonal of the held places' box
// (containment.h). A closed form that swings farther out is compared with this.
inline std::vector<Formation> onStage(const Choreography& c, std::vector<Formation> frames) {
  contain(heldBox(c), frames);
  return frames;
}

// How far the farthest sample lies outside the held places' box, in units of its diagonal (0 inside).
inline double outsideHeldBox(const Choreography& c, const std::vector<Formation>& frames) {
  return farthestOutside(heldBox(c), frames);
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

// Whether the stage's box could have bent sample p of a result of c: containment.h moves no sample
// within 0.2 of the diagonal of the held places' box, and leaves every one it moves farther out.
inline bool mayBeBent(const Choreography& c, const Point& p) {
  const HeldBox box = heldBox(c);
  return (p - p.cwiseMax(box.low).cwiseMin(box.high)).norm() > 0.2 * box.diagonal();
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
