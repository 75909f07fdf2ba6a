// SPDX-License-Identifier: MIT
// printable.h: text from an input (bytes of a file, a file name) made safe to quote in a one-line
// message: valid UTF-8, no control character, no line break.
//
// printableText(bytes) returns bytes with every well-formed UTF-8 sequence (RFC 3629: shortest form,
// no surrogate, at most U+10FFFF) kept as it is, except the characters that would break the line or
// act on a terminal instead of showing: C0 and C1 controls (U+0000..U+001F, U+007F..U+009F), the
// line and paragraph separators U+2028 and U+2029, and the bidirectional controls U+202A..U+202E and
// U+2066..U+2069, each written as \u followed by 4 lower-case hex digits. Every byte that does not
// begin a well-formed sequence is written as \x and 2 upper-case hex digits (an overlong, a surrogate,
// a truncated sequence: one escape per byte, resuming at the next byte). Backslashes are kept, so the
// result is for reading, not for decoding back. Text that is already printable comes back unchanged.
#pragma once

#include <string>

namespace samba {

std::string printableText(const std::string& bytes);

}  // namespace samba
