// SPDX-License-Identifier: MIT
// fuzz_frames.cpp: libFuzzer target of the result reader, the input of samba-choreo steadiness
// ({"frames": [...], "times": [...], "settings": {"radius": r}}, a result file as it is). Any
// bytes: refused with a printable one-line message, or frames that pass checkFrames and whose
// steadiness error is a finite number >= 0, as the tool prints it.
#include "core/model/choreography_json.h"
#include "core/model/validation.h"
#include "core/paper/steadiness.h"
#include "fuzz_checks.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace samba;
  const ParsedFrames parsed = parseFrames(std::string(reinterpret_cast<const char*>(data), size));
  if (!parsed.error.empty()) {
    fuzz::requireMessage(parsed.error);
    return 0;
  }
  fuzz::require(checkFrames(parsed.frames, parsed.radius, parsed.times).empty(), "parsed frames are valid");
  const double error = steadinessError(parsed.frames, parsed.times, parsed.radius);
  fuzz::require(std::isfinite(error) && error >= 0, "the steadiness error is finite and >= 0");
  return 0;
}
