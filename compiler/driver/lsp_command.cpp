#include "compiler/driver/lsp_command.h"

#include <iostream>

#include "compiler/lsp/lsp.h"

namespace btgc::driver {

int RunLspOn(const LspCommandOptions& options, DriverContext& context, std::istream& in,
             std::ostream& out) {
  if (options.debounce_ms < 0 || options.debounce_ms > 10000)
    return context.usageError("lsp", "--debounce must be between 0 and 10000 milliseconds");
  CompileOptions compile;
  compile.import_dirs = options.import_dirs;
  lsp::ServerOptions server;
  server.check = context.checkOptions(compile);
  server.debounce = std::chrono::milliseconds(options.debounce_ms);
  return lsp::RunServer(in, out, server);
}

int RunLsp(const LspCommandOptions& options, DriverContext& context) {
  std::ios::sync_with_stdio(false);
  return RunLspOn(options, context, std::cin, std::cout);
}

}  // namespace btgc::driver
