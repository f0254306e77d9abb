#include "compiler/base/source.h"

#include <algorithm>

namespace btgc {

Span Span::cover(Span a, Span b) {
  if (!a.valid()) return b;
  if (!b.valid() || a.file != b.file) return a;
  return Span{a.file, std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::uint32_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

LineCol SourceFile::lineCol(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  std::uint32_t line = static_cast<std::uint32_t>(it - line_starts_.begin());  // >= 1
  return LineCol{line, offset - line_starts_[line - 1] + 1};
}

std::uint32_t SourceFile::offsetOf(LineCol lc) const {
  std::uint32_t line = std::clamp<std::uint32_t>(lc.line, 1, static_cast<std::uint32_t>(lineCount()));
  std::uint32_t start = line_starts_[line - 1];
  std::uint32_t len = static_cast<std::uint32_t>(this->line(line).size());
  return start + std::min(lc.column > 0 ? lc.column - 1 : 0, len);
}

std::string_view SourceFile::line(std::uint32_t line_number) const {
  if (line_number < 1 || line_number > lineCount()) return {};
  std::uint32_t start = line_starts_[line_number - 1];
  std::uint32_t end = line_number < lineCount() ? line_starts_[line_number] - 1
                                                : static_cast<std::uint32_t>(text_.size());
  std::string_view v(text_.data() + start, end - start);
  if (!v.empty() && v.back() == '\r') v.remove_suffix(1);
  return v;
}

FileId SourceMap::add(std::string path, std::string text) {
  files_.push_back(std::make_unique<SourceFile>(std::move(path), std::move(text)));
  return static_cast<FileId>(files_.size() - 1);
}

FileId SourceMap::find(const std::string& path) const {
  for (std::size_t i = 0; i < files_.size(); ++i)
    if (files_[i]->path() == path) return static_cast<FileId>(i);
  return kNoFile;
}

}  // namespace btgc
