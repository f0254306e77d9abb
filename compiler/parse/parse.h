// Parse phase: source text -> AST. The only public entry point of compiler/parse; ANTLR stays
// behind it (no ANTLR header is included by any file outside compiler/parse).
#pragma once

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/parse/parse_cache.h"

namespace btgc {

struct ParseOptions {
  std::size_t max_nesting = 64;  // deeper expressions report NestingTooDeep instead of recursing
  // Optional, owned by the caller: parsing again after an edit then lexes and parses only what
  // changed (parse_cache.h). The result is the same with or without it.
  ParseCache* cache = nullptr;
};

// Never throws on bad input: lexical and syntax errors become diagnostics and the parser
// recovers, so the AST holds every declaration it could make sense of.
ast::File Parse(const SourceMap& sources, FileId file, const ParseOptions& options,
                DiagnosticSink& diagnostics);

}  // namespace btgc
