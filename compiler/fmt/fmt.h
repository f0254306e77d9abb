// Formatting: the canonical layout of a .btg file (`btgc fmt`, the language server's formatting).
//
// The formatter rewrites only the whitespace between tokens: the token sequence and every comment
// are kept, in order, so a formatted file means exactly what the original meant. Layout: two
// spaces per block, one declaration or clause per line, one space after `,` and `:`, literal
// lists (pre/add/del/init/goal) continued under their first literal, `sense` bindings of
// consecutive predicates and the `goal`s of consecutive tasks aligned. A line break the author
// put after a comma of a literal list is kept (it groups related atoms); a list line longer than
// the width limit is broken at its last comma that fits. Format(Format(x)) == Format(x).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/base/source.h"
#include "compiler/diagnostics/diagnostics.h"

namespace btgc::fmt {

struct FormatOptions {
  std::size_t max_width = 100;  // literal lists wrap before passing this column
  std::size_t indent = 2;       // spaces per block level
};

// The formatted text of `file`, or nullopt when it has lexical or syntax errors (reported into
// `diagnostics`): with errors the parser's recovery has dropped text, and a formatter must never
// drop text.
std::optional<std::string> Format(const SourceMap& sources, FileId file,
                                  const FormatOptions& options, DiagnosticSink& diagnostics);

// The same for a text that is not in a SourceMap (diagnostics are discarded).
std::optional<std::string> Format(std::string_view text, const FormatOptions& options = {});

// A replacement of the bytes [begin, end) of the original text.
struct TextEdit {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::string replacement;
};

// The edits that turn `original` into `formatted`, where `formatted` is Format(original): one per
// stretch of whitespace and comments between two tokens that changed, in order, never
// overlapping. An editor applies them without moving the user's cursor across untouched text,
// and range formatting keeps only the edits inside the range.
std::vector<TextEdit> FormattingEdits(std::string_view original, std::string_view formatted);

// A unified diff (`--- a/PATH`, `+++ b/PATH`, hunks with 3 lines of context) from `before` to
// `after`; empty when they are equal. For `btgc fmt --check`.
std::string UnifiedDiff(std::string_view before, std::string_view after, const std::string& path);

}  // namespace btgc::fmt
