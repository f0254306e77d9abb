#include "compiler/parse/utf8.h"

namespace btgc::parse {

std::size_t utf8SequenceLength(std::string_view text, std::size_t at) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte (RFC 3629, table 3-7)
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) lo = 0xA0;        // no overlong forms
    if (lead == 0xED) hi = 0x9F;        // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) lo = 0x90;        // no overlong forms
    if (lead == 0xF4) hi = 0x8F;        // nothing beyond U+10FFFF
  } else {
    return 0;                           // C0, C1, F5..FF, or a continuation byte
  }
  if (at + length > text.size()) return 0;
  if (byte(at + 1) < lo || byte(at + 1) > hi) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if (byte(at + i) < 0x80 || byte(at + i) > 0xBF) return 0;
  return length;
}

std::vector<std::uint32_t> invalidUtf8Bytes(std::string_view text) {
  std::vector<std::uint32_t> invalid;
  for (std::size_t i = 0; i < text.size();) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {  // the common case, kept cheap
      ++i;
      continue;
    }
    std::size_t length = utf8SequenceLength(text, i);
    if (length == 0) {
      invalid.push_back(static_cast<std::uint32_t>(i));
      ++i;
    } else {
      i += length;
    }
  }
  return invalid;
}

}  // namespace btgc::parse
