// UTF-8 validation for the lexer: which bytes of a file are not part of a well-formed sequence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace btgc::parse {

// Length of the well-formed UTF-8 sequence that starts at `at` (1 for ASCII), or 0 when the byte
// there does not start one (stray continuation, overlong form, surrogate, beyond U+10FFFF,
// truncated sequence).
std::size_t utf8SequenceLength(std::string_view text, std::size_t at);

// Offsets of every byte that is not part of a well-formed sequence, in order.
std::vector<std::uint32_t> invalidUtf8Bytes(std::string_view text);

}  // namespace btgc::parse
