// SPDX-License-Identifier: MIT
// read_input.h: reads the text of an input file, or of standard input, with a bound on its size.
//
// readInput(file) reads `file`, or standard input when file is "" or "-", in binary, and stops after
// kMaxInputBytes + 1 bytes (choreography_json.h), enough for the parser to tell that the input is
// too big without ever holding an unbounded stream. On failure `error` is "cannot read FILE: reason"
// (reason from errno) and `text` is empty. `source` names the input for messages: the file name, or
// "standard input".
#pragma once

#include <string>

namespace samba {

struct InputText {
  std::string source;
  std::string text;
  std::string error;  // "" on success
};

InputText readInput(const std::string& file);

}  // namespace samba
