// SPDX-License-Identifier: MIT
#include "read_input.h"

#include "core/model/choreography_json.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace samba {

InputText readInput(const std::string& file) {
  InputText input;
  const bool fromStandardInput = file.empty() || file == "-";
  input.source = fromStandardInput ? "standard input" : file;
  std::FILE* stream = fromStandardInput ? stdin : std::fopen(file.c_str(), "rb");
  if (!stream) {
    input.error = "cannot read " + input.source + ": " + std::strerror(errno);
    return input;
  }
  const size_t limit = kMaxInputBytes + 1;
  char buffer[1 << 16];
  errno = 0;
  while (input.text.size() < limit) {
    size_t wanted = std::min(sizeof buffer, limit - input.text.size());
    size_t got = std::fread(buffer, 1, wanted, stream);
    input.text.append(buffer, got);
    if (got < wanted) break;
  }
  if (std::ferror(stream)) {
    input.error = "cannot read " + input.source + ": " +
                  std::strerror(errno != 0 ? errno : EIO);
    input.text.clear();
  }
  if (!fromStandardInput) std::fclose(stream);
  return input;
}

}  // namespace samba
