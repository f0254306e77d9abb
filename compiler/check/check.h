// Check phase: a root file and its imports -> the immutable Domain model.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/file_system.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"
#include "compiler/parse/parse_cache.h"

namespace btgc {

struct CheckOptions {
  // Directories searched for `import "std/..."` after the importing file's own directory;
  // the stdlib/ folder is one of them.
  std::vector<std::string> import_paths;
  std::size_t max_file_bytes = 64u << 20;
  ParseCache* parse_cache = nullptr;  // optional, the caller's (the language server's): Parse() reuses
                                      // what did not change since the last check (parse_cache.h)
};

struct CheckResult {
  std::vector<ast::File> files;                 // the root first, then imports in load order
  std::shared_ptr<const model::Domain> domain;  // null when there were errors
};

// Loads `root` and its imports through `fs` into `sources`, parses, resolves and checks them.
// Reports every error it can find in one run; follow-on errors from one mistake are suppressed.
CheckResult Check(const std::string& root, const FileSystem& fs, SourceMap& sources,
                  const CheckOptions& options, DiagnosticSink& diagnostics);

}  // namespace btgc
