// SPDX-License-Identifier: MIT
#include "model/printable.h"

#include <cstdio>

namespace samba {
namespace {

// The length of the well-formed UTF-8 sequence at text[at] and its code point, or 0 when the byte
// there does not begin one (RFC 3629, table 3-7 of the Unicode standard).
size_t sequenceAt(const std::string& text, size_t at, char32_t& codePoint) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) {
    codePoint = lead;
    return 1;
  }
  size_t length;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong
    if (lead == 0xED) high = 0x9F;  // no surrogate
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // no overlong
    if (lead == 0xF4) high = 0x8F;  // at most U+10FFFF
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  if (byte(at + 1) < low || byte(at + 1) > high) return 0;
  for (size_t k = 2; k < length; ++k)
    if (byte(at + k) < 0x80 || byte(at + k) > 0xBF) return 0;
  codePoint = lead & (0x7F >> length);
  for (size_t k = 1; k < length; ++k) codePoint = (codePoint << 6) | (byte(at + k) & 0x3F);
  return length;
}

bool breaksOrActs(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace

std::string printableText(const std::string& bytes) {
  std::string out;
  out.reserve(bytes.size());
  char escape[8];
  for (size_t at = 0; at < bytes.size();) {
    char32_t codePoint = 0;
    const size_t length = sequenceAt(bytes, at, codePoint);
    if (length == 0) {
      std::snprintf(escape, sizeof escape, "\\x%02X", static_cast<unsigned char>(bytes[at]));
      out += escape;
      ++at;
    } else if (breaksOrActs(codePoint)) {
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(codePoint));
      out += escape;
      at += length;
    } else {
      out.append(bytes, at, length);
      at += length;
    }
  }
  return out;
}

}  // namespace samba
