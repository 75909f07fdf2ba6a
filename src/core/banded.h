// banded.h: solves a symmetric positive definite banded system in place (Cholesky, no pivoting).
//
// Input: the lower band of H (n x n, half bandwidth p), row-major: band[i * (p + 1) + d] = H(i, i - d)
// for d = 0..p (entries left of column 0 are ignored), and the right-hand side x (n entries).
// Output: x = H^-1 x; band is overwritten by the Cholesky factor L (its diagonal by 1 / L(i, i)). A pivot that is not positive (H not
// positive definite to rounding) is replaced by the smallest positive double, so nothing divides by
// zero; the callers' systems are positive definite by construction. O(n p^2), no allocation.
#pragma once

#include <vector>

namespace samba {

void solveBandedPositiveDefinite(std::vector<double>& band, int n, int p, std::vector<double>& x);

}  // namespace samba
