#include "compiler/lsp/document.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace btgc::lsp {
namespace {

// UTF-16 code units of the UTF-8 sequence starting with `lead` (2 for code points past U+FFFF).
std::uint32_t utf16Units(unsigned char lead) { return lead >= 0xF0 ? 2 : 1; }
bool isContinuation(unsigned char byte) { return (byte & 0xC0) == 0x80; }

}  // namespace

LineMap::LineMap(std::string_view text) : text_(text) {
  starts_.push_back(0);
  for (std::uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts_.push_back(i + 1);
}

std::uint32_t LineMap::offsetOf(Position position) const {
  if (position.line >= starts_.size()) return static_cast<std::uint32_t>(text_.size());
  std::uint32_t offset = starts_[position.line];
  std::uint32_t line_end = position.line + 1 < starts_.size() ? starts_[position.line + 1] - 1
                                                              : static_cast<std::uint32_t>(text_.size());
  std::uint32_t units = 0;
  while (offset < line_end && units < position.character) {
    units += utf16Units(static_cast<unsigned char>(text_[offset]));
    ++offset;
    while (offset < line_end && isContinuation(static_cast<unsigned char>(text_[offset]))) ++offset;
  }
  return offset;
}

Position LineMap::positionOf(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  std::uint32_t line = static_cast<std::uint32_t>(it - starts_.begin()) - 1;
  std::uint32_t units = 0;
  for (std::uint32_t i = starts_[line]; i < offset; ++i) {
    unsigned char byte = static_cast<unsigned char>(text_[i]);
    if (!isContinuation(byte)) units += utf16Units(byte);
  }
  return {line, units};
}

void Document::replace(Position start, Position end, const std::string& replacement) {
  LineMap lines(text);
  std::uint32_t begin = lines.offsetOf(start);
  std::uint32_t stop = std::max(begin, lines.offsetOf(end));
  text.replace(begin, stop - begin, replacement);
}

std::string pathFromUri(const std::string& uri) {
  const std::string scheme = "file://";
  if (uri.compare(0, scheme.size(), scheme) != 0) {
    std::string name = uri.substr(uri.find(':') == std::string::npos ? 0 : uri.find(':') + 1);
    std::replace(name.begin(), name.end(), '/', '_');
    return "/untitled/" + name;
  }
  std::string path;
  for (std::size_t i = scheme.size(); i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      unsigned value = 0;
      if (std::sscanf(uri.substr(i + 1, 2).c_str(), "%2x", &value) == 1) {
        path += static_cast<char>(value);
        i += 2;
        continue;
      }
    }
    path += uri[i];
  }
  return path;
}

std::string uriFromPath(const std::string& path) {
  std::string uri = "file://";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", c);
      uri += buffer;
    }
  }
  return uri;
}

}  // namespace btgc::lsp
