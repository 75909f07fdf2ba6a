// SPDX-License-Identifier: MIT
#include "model/choreography_text.h"

#include "model/choreography_json.h"

namespace samba {

ChoreographyText readChoreographyText(const std::string& text) {
  ChoreographyText read;
  ParsedChoreography parsed = parseChoreography(text);
  if (!parsed.error.empty()) {
    read.error = parsed.error;
    return read;
  }
  read.value = std::move(parsed.value);
  read.normalized = writeChoreography(read.value);
  read.cost = estimateSolveCost(read.value);
  return read;
}

}  // namespace samba
