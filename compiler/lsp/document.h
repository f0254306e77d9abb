// Open documents: the editor's text of a file, changed incrementally, and the conversion between
// LSP positions (0-based line, UTF-16 code units) and byte offsets.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace btgc::lsp {

struct Position {
  std::uint32_t line = 0;
  std::uint32_t character = 0;  // UTF-16 code units, as LSP counts by default
};

// Line starts of a text, for offset <-> position in either direction.
class LineMap {
 public:
  explicit LineMap(std::string_view text);
  // Clamped: a position past a line's end is the line's end; past the last line, the text's end.
  std::uint32_t offsetOf(Position position) const;
  Position positionOf(std::uint32_t offset) const;

 private:
  std::string_view text_;
  std::vector<std::uint32_t> starts_;
};

struct Document {
  std::string uri;
  std::string path;  // the file system path the compiler sees (an overlay over the disk)
  std::int64_t version = 0;
  std::string text;

  // A contentChange: `text` replaces [start, end).
  void replace(Position start, Position end, const std::string& replacement);
};

// file:///a%20b/c.btg <-> /a b/c.btg. Other schemes map to a path under /untitled/.
std::string pathFromUri(const std::string& uri);
std::string uriFromPath(const std::string& path);

}  // namespace btgc::lsp
