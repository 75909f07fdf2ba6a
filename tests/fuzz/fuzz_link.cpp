// SPDX-License-Identifier: MIT
// fuzz_link.cpp: libFuzzer target of what a shared link (or an opened file) reaches in the core: the
// text the page decoded from the link, handed to the WebAssembly module's reader, which is
// readChoreographyText (src/wasm/bindings.cpp, _validate). Any bytes: refused with a printable
// one-line message, or a normalized text that is valid UTF-8 (the page parses it as JSON), reads
// back to the very same text and cost, and a cost in whole, finite numbers.
#include "core/model/choreography_text.h"
#include "fuzz_checks.h"
#include "native/utf8_oracle.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace samba;
  const ChoreographyText read = readChoreographyText(std::string(reinterpret_cast<const char*>(data), size));
  if (!read.error.empty()) {
    fuzz::requireMessage(read.error);
    return 0;
  }
  fuzz::require(isWellFormedUtf8(read.normalized), "the normalized text is valid UTF-8");
  const ChoreographyText again = readChoreographyText(read.normalized);
  fuzz::require(again.error.empty(), "the normalized text reads back");
  fuzz::require(again.normalized == read.normalized, "normalizing twice changes nothing");
  for (double x : {read.cost.frames, read.cost.bytes, read.cost.pairsBeforePasses, read.cost.pairsPerPass,
                   read.cost.passCap})
    fuzz::requireFiniteCount(x, "the cost is in whole, finite numbers");
  fuzz::require(read.cost.frames >= read.value.settings.frames + 2, "at least f + 2 frames");
  fuzz::require(again.cost.bytes == read.cost.bytes && again.cost.frames == read.cost.frames,
                "the cost of the normalized text is the same");
  return 0;
}
