// `btgc fmt FILE...`: the canonical layout of .btg files (compiler/fmt), printed on stdout,
// written back in place (--write), or checked (--check: a diff and exit 1 when not formatted).
#pragma once

#include <string>
#include <vector>

#include "compiler/driver/driver_context.h"

namespace btgc::driver {

struct FmtCommandOptions {
  std::vector<std::string> files;
  bool check = false;  // write nothing; print a diff for each file that is not formatted
  bool write = false;  // rewrite each file that is not formatted, atomically
  std::size_t max_width = 100;
  CompileOptions compile;  // diagnostics format and colours for files with syntax errors
};

int RunFmt(const FmtCommandOptions& options, DriverContext& context);

}  // namespace btgc::driver
