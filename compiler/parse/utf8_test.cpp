#include <doctest/doctest.h>

#include "compiler/parse/utf8.h"

using btgc::parse::invalidUtf8Bytes;
using btgc::parse::utf8SequenceLength;

TEST_CASE("well-formed UTF-8 has no invalid bytes") {
  CHECK(invalidUtf8Bytes("").empty());
  CHECK(invalidUtf8Bytes("plain ASCII ;{}").empty());
  CHECK(invalidUtf8Bytes("h\xC3\xA9llo \xE2\x9C\x93 \xF0\x9F\x98\x80").empty());  // é ✓ 😀
  CHECK(invalidUtf8Bytes("\xF4\x8F\xBF\xBF").empty());                            // U+10FFFF
  CHECK(utf8SequenceLength("\xE2\x9C\x93", 0) == 3);
  CHECK(utf8SequenceLength("a", 0) == 1);
}

TEST_CASE("each byte outside a well-formed sequence is reported at its offset") {
  using V = std::vector<std::uint32_t>;
  CHECK(invalidUtf8Bytes("a\xFF" "b") == V{1});          // never valid
  CHECK(invalidUtf8Bytes("\x80") == V{0});               // stray continuation
  CHECK(invalidUtf8Bytes("\xC0\xAF") == V{0, 1});        // overlong '/'
  CHECK(invalidUtf8Bytes("\xE0\x80\xAF") == V{0, 1, 2}); // overlong, 3 bytes
  CHECK(invalidUtf8Bytes("\xED\xA0\x80") == V{0, 1, 2}); // a UTF-16 surrogate
  CHECK(invalidUtf8Bytes("\xF4\x90\x80\x80") == V{0, 1, 2, 3});  // beyond U+10FFFF
  CHECK(invalidUtf8Bytes("ok\xE2\x9C") == V{2, 3});      // truncated at the end of the file
  CHECK(invalidUtf8Bytes("\xE2(x") == V{0});             // a lead byte without continuation
}
