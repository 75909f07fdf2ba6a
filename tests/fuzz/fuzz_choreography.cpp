// SPDX-License-Identifier: MIT
// fuzz_choreography.cpp: libFuzzer target of the choreography reader and its validation, as
// samba-choreo steady reads a file. Any bytes: refused with a printable one-line message, or read
// into a choreography that passes checkChoreography and writes back to text that reads as the same
// choreography (write, read, write gives the same text: every number keeps its bits). Both readers
// (the tree reader of small files and the streamed one of large files) give the same message, or
// the same choreography.
#include "core/model/choreography_json.h"
#include "core/model/validation.h"
#include "fuzz_checks.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace samba;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const ParsedChoreography parsed = parseChoreography(text);
  const ParsedChoreography tree = parseChoreographyTree(text);
  const ParsedChoreography streamed = parseChoreographyStreamed(text);
  fuzz::require(tree.error == streamed.error, "both readers give the same message");
  fuzz::require(parsed.error == tree.error, "the reader chosen gives the same message");
  if (!parsed.error.empty()) {
    fuzz::requireMessage(parsed.error);
    return 0;
  }
  fuzz::require(writeChoreography(tree.value) == writeChoreography(streamed.value) &&
                    tree.value.dancers.size() == streamed.value.dancers.size(),
                "both readers read the same choreography");
  fuzz::require(checkChoreography(parsed.value).empty(), "a parsed choreography is valid");
  const std::string written = writeChoreography(parsed.value);
  const ParsedChoreography reread = parseChoreography(written);
  fuzz::require(reread.error.empty(), "a written choreography reads back");
  fuzz::require(writeChoreography(reread.value) == written, "write, read, write gives the same text");
  return 0;
}
