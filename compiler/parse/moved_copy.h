// Deep copies of top-level declarations with their spans moved: how a ParseCache hands out a
// declaration parsed earlier, at another offset (text was inserted or deleted before it) and
// possibly under another FileId (a new SourceMap).
#pragma once

#include <cstdint>

#include "compiler/ast/ast.h"

namespace btgc::parse {

// Every valid span of `decl` (and of its doc comment) is put into `file` and moved by `delta`
// bytes; invalid spans (an absent cost, say) stay invalid.
ast::TopLevel movedCopy(const ast::TopLevel& decl, FileId file, std::int64_t delta);

// Whether every valid span of `decl` lies in file `file` within [begin, end]: only such a
// declaration depends on nothing but its own text and may be cached.
bool spansWithin(const ast::TopLevel& decl, FileId file, std::uint32_t begin, std::uint32_t end);

}  // namespace btgc::parse
