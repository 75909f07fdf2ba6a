// SPDX-License-Identifier: MIT
// banded.h: solves a banded system in place by LU with partial pivoting (as LAPACK's gbsv).
//
// Input: A (n x n) with kl subdiagonals and ku superdiagonals, row-major in rows of
// bandRowWidth(kl, ku) = 2 kl + ku + 1 entries: band[i * width + (j - i + kl)] = A(i, j) for j - i in
// [-kl, ku], and 0 in each row's last kl entries (the room for the fill-in that exchanging rows
// makes); the right-hand side x (n entries). Output: x = A^-1 x; band is overwritten by the factors.
// Each column's pivot is its largest entry on or below the diagonal, the first of equals; a pivot
// smaller than 1.5e-154 (A singular, or nearly) is raised to that size, so nothing divides by zero
// and the result stays finite.
// O(n kl (kl + ku)), no allocation.
#pragma once

#include <vector>

namespace samba {

constexpr int bandRowWidth(int kl, int ku) { return 2 * kl + ku + 1; }

void solveBanded(std::vector<double>& band, int n, int kl, int ku, std::vector<double>& x);

}  // namespace samba
