// SPDX-License-Identifier: MIT
#include "matrix_oracle.h"

#include <unsupported/Eigen/MatrixFunctions>

namespace samba::testing {

std::vector<Matrix3l> matrixPowers(const Matrix3l& m, const std::vector<long double>& times) {
  Eigen::MatrixPower<Matrix3l> power(m);
  std::vector<Matrix3l> result;
  for (const long double t : times) result.push_back(power(t));
  return result;
}

Matrix2l matrixSqrt(const Matrix2l& m) { return m.sqrt(); }

Matrix2l matrixLog(const Matrix2l& m) { return m.log(); }

Matrix2l matrixExp(const Matrix2l& m) { return m.exp(); }

}  // namespace samba::testing
