// SPDX-License-Identifier: MIT
// affine.h: planar affinities and their steady power A^t (Rossignac and Vinacua's steady affine
// motions, [RV11] in the paper, section 2).
//
// An affinity A maps a point x to L x + d (L a 2x2 matrix, d a vector). Its steady power for a real
// t is A^t = exp(t log A), the motion that moves every point with a constant "velocity" in the
// affinity's own frame; A^0 is the identity, A^1 = A, A^s A^t = A^(s+t), and A^(-1) is the inverse.
// It exists (as a real affinity) exactly when L has a real logarithm: det L > 0 and L has no negative
// eigenvalue, except a negative multiple of the identity, -c I, which we take as a turn by +pi (from
// the x axis towards the y axis) scaled by c.
//
// In homogeneous form A^t = [L^t, G_t(L) d; 0, 1], where G_t is the matrix function of
// g(lambda) = (lambda^t - 1) / (lambda - 1) (g(1) = t). Both L^t and G_t(L) are evaluated in closed
// form on the eigenvalues of L, switching between three exact formulas so that none divides by a small
// difference (see affine.cpp): near a repeated eigenvalue, near the eigenvalue 1, and near both.
//
// A useful identity: A^t(x) = x + G_t(L) (A(x) - x) for every point x, so a dancer that moves from p
// to q under A follows p + G_t(L) (q - p), free of the translation's size.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace samba {

struct Affine {
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();

  Eigen::Vector2d operator()(const Eigen::Vector2d& x) const { return linear * x + translation; }
};

// outer o inner: x -> outer(inner(x)).
Affine compose(const Affine& outer, const Affine& inner);

// The inverse, or nothing when det L is zero or not finite.
std::optional<Affine> inverse(const Affine& a);

// The affinity mapping (0, 0), (1, 0), (0, 1) to p0, p1, p2 (the paper's B and C of SAM).
Affine affineFromTriangle(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                          const Eigen::Vector2d& p2);

// Which real logarithm a turning L (complex eigenvalues rho e^(+-i theta), 0 < theta < pi, or -c I)
// is taken with: the principal one turns by theta, the shorter way (-c I: by +pi, towards the y
// axis); the other one turns the other way round, by 2 pi - theta (-c I: by -pi). For L without
// complex eigenvalues the two are the same.
enum class Branch { Principal, OtherWay };

// L^t and G_t(L) (see above), for L with a real logarithm; nothing otherwise (never NaN for finite
// input and finite t).
struct PowerFactors {
  Eigen::Matrix2d linear;       // L^t
  Eigen::Matrix2d translation;  // G_t(L)
};
std::optional<PowerFactors> steadyPowerFactors(const Eigen::Matrix2d& L, double t,
                                               Branch branch = Branch::Principal);

// G_(1/2)(L) = (sqrt(L) + I)^(-1), the factor of the halfway point, with the principal square root
// sqrt(L) = (L + sqrt(det L) I) / sqrt(tr L + 2 sqrt(det L)) (the other branch's root is -sqrt(L)):
// square roots only, so it is exact to rounding and fast, up to a half turn (where tr L + 2 sqrt(det L)
// would cancel, it is taken as 2 omega^2 / (sqrt(det L) - mu), L's eigenvalues mu +- i omega). Nothing
// when no real steady power exists.
std::optional<Eigen::Matrix2d> halfwayTranslationFactor(const Eigen::Matrix2d& L,
                                                        Branch branch = Branch::Principal);

// The turn of L: +1 when L turns from the x axis towards the y axis (complex eigenvalues, or -c I),
// -1 the other way, 0 when L has real eigenvalues; and the angle theta in (0, pi] of its complex
// eigenvalues rho e^(+-i theta) with its cosine (0 and 1 when real). Where theta nears pi both ways
// round are nearly as short.
struct Turn {
  int sense = 0;
  double cosine = 1;
  double angle = 0;
};
Turn turnOf(const Eigen::Matrix2d& L);
// The same, but the angle (an atan2, most of turnOf's cost) only where the turn is within
// atan(halfTurnTangent) of a half turn, omega <= halfTurnTangent * -mu for eigenvalues mu +- i omega;
// elsewhere the angle is left 0 (0 for real eigenvalues, as ever).
Turn turnOf(const Eigen::Matrix2d& L, double halfTurnTangent);

// A^t, or nothing when no real steady power exists.
std::optional<Affine> steadyPower(const Affine& a, double t);

}  // namespace samba
