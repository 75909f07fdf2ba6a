// SPDX-License-Identifier: MIT
// bench.h: `samba-choreo bench ...`, the measurements of docs/benchmarks.md: each writes one JSON
// line per case to standard output (usage in main.cpp's kUsage).
//
// runBenchCommand(args) takes the words after "bench": none (the solver's bench cases, beside the
// paper's Algorithm 1), "digest", "drags", "lines [SEEDS]", "random [COUNT]", "checks", "crowds [THREADS]", "passes",
// "assign" or "formations". Returns the exit code: 0, 2 on bad usage (one line on standard error),
// 1 on a failure.
#pragma once

#include <string>
#include <vector>

namespace samba::cli {

int runBenchCommand(const std::vector<std::string>& args);

}  // namespace samba::cli
