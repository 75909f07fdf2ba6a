// SPDX-License-Identifier: MIT
// test_printable.cpp: printableText keeps well-formed, printable UTF-8 as it is and escapes the rest,
// so any bytes come out as one line of valid UTF-8 (checked with glibc's decoder).
#include "core/model/printable.h"

#include "utf8_oracle.h"

#include <doctest/doctest.h>

#include <random>
#include <string>

using samba::printableText;

TEST_CASE("printable text comes back unchanged") {
  for (const std::string& text :
       {std::string(""), std::string("start[3][1]: not a finite number"), std::string("Bea \"B\" \xc3\xa9"),
        std::string("\xe2\x82\xac 100"), std::string("\xf0\x9f\x98\x80"), std::string("\xef\xbf\xbf"),
        std::string("a\\xFF b")}) {
    CHECK(printableText(text) == text);
  }
}

TEST_CASE("bytes that begin no well-formed sequence are written \\xNN, one per byte") {
  CHECK(printableText("\xff") == "\\xFF");
  CHECK(printableText("a\x80z") == "a\\x80z");
  CHECK(printableText("\xc0\xaf") == "\\xC0\\xAF");              // overlong '/'
  CHECK(printableText("\xe0\x80\xaf") == "\\xE0\\x80\\xAF");     // overlong '/'
  CHECK(printableText("\xed\xa0\x80") == "\\xED\\xA0\\x80");     // a surrogate, U+D800
  CHECK(printableText("\xf4\x90\x80\x80") == "\\xF4\\x90\\x80\\x80");  // past U+10FFFF
  CHECK(printableText("x\xe2\x82") == "x\\xE2\\x82");            // cut short at the end
  CHECK(printableText("\xe2\x82x") == "\\xE2\\x82x");            // cut short by a letter
  CHECK(printableText("\xc3\xc3\xa9") == "\\xC3\xc3\xa9");       // resumes at the next byte
}

TEST_CASE("controls, line breaks and bidirectional controls are written \\uNNNN") {
  CHECK(printableText("a\nb\rc\td") == "a\\u000ab\\u000dc\\u0009d");
  CHECK(printableText(std::string("\0", 1)) == "\\u0000");
  CHECK(printableText("\x1b[31mred") == "\\u001b[31mred");
  CHECK(printableText("\x7f") == "\\u007f");
  CHECK(printableText("\xc2\x85") == "\\u0085");                 // NEL, a C1 control
  CHECK(printableText("\xe2\x80\xa8|\xe2\x80\xa9") == "\\u2028|\\u2029");
  CHECK(printableText("\xe2\x80\xae" "abc") == "\\u202eabc");     // right-to-left override
  CHECK(printableText("\xe2\x81\xa6") == "\\u2066");
}

TEST_CASE("any bytes come out as one line of well-formed UTF-8, and printing twice changes nothing") {
  std::mt19937 random(12);
  std::uniform_int_distribution<int> length(0, 24), anyByte(0, 255), kind(0, 3);
  const std::string pieces[] = {"\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80", "\xed\xbf\xbf", "\xe2\x80\xa8"};
  for (int trial = 0; trial < 20000; ++trial) {
    std::string bytes;
    for (int k = length(random); k > 0; --k) {
      // Mostly bytes at random, some whole or cut sequences, so both paths are exercised.
      if (kind(random) == 0) {
        const std::string& piece = pieces[anyByte(random) % 5];
        bytes += piece.substr(0, 1 + anyByte(random) % piece.size());
      } else {
        bytes += static_cast<char>(anyByte(random));
      }
    }
    const std::string printed = printableText(bytes);
    REQUIRE_MESSAGE(isWellFormedUtf8(printed), printed);
    for (unsigned char c : printed) REQUIRE((c >= 0x20 && c != 0x7f));
    CHECK(printableText(printed) == printed);
    if (isWellFormedUtf8(bytes) && printed.find('\\') == std::string::npos) CHECK(printed == bytes);
  }
}
