// Source buffers and spans. Every diagnostic and every model element points into a SourceMap.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace btgc {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = ~FileId{0};

// A half-open byte range [begin, end) in one file. Spans are cheap values; a default span points
// nowhere (diagnostics without a location are a bug, see diagnostics/).
struct Span {
  FileId file = kNoFile;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;

  bool valid() const { return file != kNoFile; }
  static Span cover(Span a, Span b);  // the smallest span holding both (same file), else a
  bool operator==(const Span& o) const {
    return file == o.file && begin == o.begin && end == o.end;
  }
};

// 1-based line and column (column counts bytes; tabs count as one).
struct LineCol {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);
  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  std::size_t lineCount() const { return line_starts_.size(); }
  // Clamped: an offset past the end maps to the last position of the file, never beyond.
  LineCol lineCol(std::uint32_t offset) const;
  std::uint32_t offsetOf(LineCol lc) const;  // clamped to the line's end
  std::string_view line(std::uint32_t line_number) const;  // 1-based, without the newline

 private:
  std::string path_;
  std::string text_;
  std::vector<std::uint32_t> line_starts_;
};

// Owns every file loaded in one compilation. Files are never removed, so FileIds stay valid.
class SourceMap {
 public:
  FileId add(std::string path, std::string text);
  const SourceFile& file(FileId id) const { return *files_.at(id); }
  std::size_t size() const { return files_.size(); }
  // The id of a file already loaded under this (normalised) path, or kNoFile.
  FileId find(const std::string& path) const;

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace btgc
