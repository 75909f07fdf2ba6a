// SPDX-License-Identifier: MIT
// run_size.h: how many cases the slow test cases run. With SAMBA_TEST_SIZE=reduced (the sanitizer
// run of build-scripts/test.sh, where every case costs ten to forty times its native time) they run
// about a fifth of their cases, each with the same assertions; unset or "full", every case.
#pragma once

#include <cstdlib>
#include <cstring>

namespace samba::testing {

inline bool reducedRun() {
  const char* size = std::getenv("SAMBA_TEST_SIZE");
  return size != nullptr && std::strcmp(size, "reduced") == 0;
}

// full cases, or `reduced` of them in a reduced run.
inline int sized(int full, int reduced) { return reducedRun() ? reduced : full; }

// Whether case `index` of a list runs: every case, or every `stride`-th in a reduced run (the first
// included), so that every kind of a list grouped by kind keeps some.
inline bool runs(size_t index, size_t stride) { return !reducedRun() || index % stride == 0; }

}  // namespace samba::testing
