// SPDX-License-Identifier: MIT
// choreography_text.h: the text of a choreography file or shared link, read the way every front end
// reads it.
//
// readChoreographyText(text) parses and checks text with parseChoreography (choreography_json.h).
// When it is valid, `value` is the choreography, `normalized` the same choreography written back by
// writeChoreography (every default filled in, every number with the same bits) and `cost` what
// solving it will take (solve_cost.h), and `error` is "". Otherwise `error` is the reader's one-line
// message (valid UTF-8, naming the field) and the rest is left empty. The WebAssembly module reads
// files and links with this function, and the link fuzz target (tests/fuzz) runs it.
#pragma once

#include "model/choreography.h"
#include "solver/solve_cost.h"

#include <string>

namespace samba {

struct ChoreographyText {
  Choreography value;
  std::string normalized;
  SolveCost cost;
  std::string error;  // "" on success
};

ChoreographyText readChoreographyText(const std::string& text);

}  // namespace samba
