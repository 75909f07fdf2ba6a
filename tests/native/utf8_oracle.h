// SPDX-License-Identifier: MIT
// utf8_oracle.h: whether bytes are well-formed UTF-8, as glibc's iconv decides it (an implementation
// independent of src/core/model/printable.cpp, to test that one against).
#pragma once

#include <iconv.h>

#include <string>

inline bool isWellFormedUtf8(const std::string& bytes) {
  iconv_t converter = iconv_open("UTF-32LE", "UTF-8");
  if (converter == reinterpret_cast<iconv_t>(-1)) return false;
  char* in = const_cast<char*>(bytes.data());
  size_t inLeft = bytes.size();
  std::string out(4 * bytes.size() + 4, '\0');
  char* outAt = out.data();
  size_t outLeft = out.size();
  const size_t converted = iconv(converter, &in, &inLeft, &outAt, &outLeft);
  iconv_close(converter);
  return converted != static_cast<size_t>(-1) && inLeft == 0;
}
