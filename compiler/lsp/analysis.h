// One analysis of an open document: parse + check + lint of the document and its imports, the
// diagnostics of each, and the symbol index the navigation features use.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/lsp/index.h"

namespace btgc::lsp {

struct Analysis {
  std::string path;
  std::int64_t version = 0;
  SourceMap sources;
  FileId root = kNoFile;
  std::vector<ast::File> files;  // root first, then imports
  bool checked = false;          // no errors: the model exists and lint ran
  std::vector<Diagnostic> diagnostics;
  SymbolIndex index;

  const ast::File* rootFile() const { return files.empty() ? nullptr : &files.front(); }
  std::string textOf(Span span) const;  // the source text of a span ("" when invalid)
};

// `cache` (optional, one per open document) keeps what parsing the document and its imports
// learned, so that the next analysis parses only the declarations an edit changed; it ends up
// holding only what this analysis used. The result is the same with or without it.
std::unique_ptr<Analysis> Analyze(const std::string& path, std::int64_t version,
                                  const FileSystem& fs, const CheckOptions& options,
                                  ParseCache* cache = nullptr);

}  // namespace btgc::lsp
