// SPDX-License-Identifier: MIT
#include "paper/neighbours.h"

namespace samba {

void findNeighbours(const Formation& b, int dancer, double radius, Neighbours& out) {
  const double r2 = radius * radius, inverseR2 = 1 / r2;
  listNeighbours(nullptr, static_cast<int>(b.size()), dancer,
                 [&](int k) { return kernelWeight(b[dancer], b[k], r2, inverseR2); }, out);
}

}  // namespace samba
