// SPDX-License-Identifier: MIT
// matrix_oracle.h: the tests' independent oracle for steady powers, Eigen's unsupported
// MatrixFunctions (MatrixPower: a Schur decomposition and Pade approximants; the matrix square root,
// logarithm and exponential), in long double. Compiled once, in matrix_oracle.cpp: its templates took most of the
// build time of each test file that used them.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace samba::testing {

using Matrix2l = Eigen::Matrix<long double, 2, 2>;
using Matrix3l = Eigen::Matrix<long double, 3, 3>;

// m^t for each t of `times` (m with no eigenvalue on the closed negative real axis), by MatrixPower.
std::vector<Matrix3l> matrixPowers(const Matrix3l& m, const std::vector<long double>& times);

// The principal square root, logarithm and exponential of a 2 x 2 matrix.
Matrix2l matrixSqrt(const Matrix2l& m);
Matrix2l matrixLog(const Matrix2l& m);
Matrix2l matrixExp(const Matrix2l& m);

}  // namespace samba::testing
