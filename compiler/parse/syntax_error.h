// Syntax errors: an ANTLR error strategy that stops at the first error of a declaration and
// describes it in words ("expected ';' after the goal of task 'easy'") instead of token dumps.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/base/source.h"
#include "compiler/parse/lex.h"

namespace antlr4 {
class ANTLRErrorStrategy;
}

namespace btgc::parse {

// The tokens of the declaration being parsed, and what surrounds it (for "found ..." at its end).
struct ChunkView {
  const std::string& text;
  const std::vector<Token>& tokens;  // the whole file's significant tokens
  std::size_t begin = 0;             // the declaration's tokens are [begin, end)
  std::size_t end = 0;
  FileId file = kNoFile;
};

struct SyntaxErrorReport {
  Span span;
  std::string message;
  std::string hint;
  std::optional<Span> opened_at;  // the bracket an "expected '}'" error is about
};

// The strategy writes the first error into `out`, then throws antlr4::ParseCancellationException.
std::shared_ptr<antlr4::ANTLRErrorStrategy> makeFirstErrorStrategy(
    const ChunkView& chunk, std::optional<SyntaxErrorReport>& out);

// Where a diagnostic about the end of the file goes: the last non-blank byte (offset 0 when the
// file is empty or blank), so it never points past the end of a line or of the file.
Span endOfFileSpan(const std::string& text, FileId file);

}  // namespace btgc::parse
