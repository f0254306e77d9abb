// `btgc lsp`: the language server on stdin/stdout (compiler/lsp), with the same import search
// path and file size limit as every other command.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "compiler/driver/driver_context.h"

namespace btgc::driver {

struct LspCommandOptions {
  std::vector<std::string> import_dirs;  // -I DIR
  int debounce_ms = 30;                  // quiet time after an edit before diagnostics
  bool stdio = true;                     // --stdio: what editors pass; the only transport
};

// Serves on the process's stdin and stdout (not on the context's streams: the protocol needs the
// raw byte stream). `in` and `out` are parameters so tests can run it on string streams.
int RunLsp(const LspCommandOptions& options, DriverContext& context);
int RunLspOn(const LspCommandOptions& options, DriverContext& context, std::istream& in,
             std::ostream& out);

}  // namespace btgc::driver
