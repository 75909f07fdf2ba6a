// SPDX-License-Identifier: MIT
// output.cpp: see output.h.
#include "output.h"

#include "core/model/printable.h"

#include <cmath>
#include <cstdio>

namespace samba::cli {

// Messages quote file names and user text: printableText keeps them to the one line of valid UTF-8
// the exit-2 contract promises, whatever bytes a file name or an input holds.
int fail(int code, const std::string& message) {
  std::fprintf(stderr, "samba-choreo: %s\n", samba::printableText(message).c_str());
  return code;
}

int writeOutput(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fputc('\n', stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    return fail(kFailure, "cannot write standard output");
  return 0;
}

bool allFinite(const samba::Result& result) {
  if (!std::isfinite(result.error)) return false;
  for (double e : result.history)
    if (!std::isfinite(e)) return false;
  for (const samba::Formation& frame : result.frames)
    for (const samba::Point& p : frame)
      if (!p.allFinite()) return false;
  return true;
}

}  // namespace samba::cli
