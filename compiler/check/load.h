// Internal to compiler/check: loading the root file and, transitively, its imports.
#pragma once

#include <string>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"

namespace btgc::check {

struct LoadedFiles {
  std::vector<ast::File> files;           // the root first, then imports in load order
  std::vector<std::size_t> dependency_order;  // indices into files: every file after its imports
};

// Where `written` (an import or a urdf path) may be, in search order: next to the file `from`,
// then in each import path. An absolute path is only itself.
std::vector<std::string> searchPaths(const std::string& written, const std::string& from,
                                     const std::vector<std::string>& import_paths);

// Reads and parses `root` and everything it imports, each file once (diamonds are fine).
// Reports E001/E002/E004 for files that cannot be read, E020 for missing imports and E021 for
// import cycles. An unreadable root still gets a FileId (empty text) so its diagnostic has a
// location; `files` is then empty.
LoadedFiles loadFiles(const std::string& root, const FileSystem& fs, SourceMap& sources,
                      const CheckOptions& options, DiagnosticSink& diagnostics);

}  // namespace btgc::check
