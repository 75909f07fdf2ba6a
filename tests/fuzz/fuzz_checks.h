// SPDX-License-Identifier: MIT
// fuzz_checks.h: what every fuzz target asserts of the core's answers. A failed check aborts, which
// libFuzzer reports as a crash with the input that caused it.
#pragma once

#include "core/model/printable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace samba::fuzz {

inline void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

// A refusal is one non-empty line of valid UTF-8 with nothing left to escape.
inline void requireMessage(const std::string& message) {
  require(!message.empty(), "a refusal has a message");
  require(printableText(message) == message, "a message is printable UTF-8 on one line");
}

inline void requireFiniteCount(double x, const char* what) {
  require(std::isfinite(x) && x >= 0 && x == std::floor(x), what);
}

}  // namespace samba::fuzz
