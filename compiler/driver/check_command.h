// `btgc check FILE...`: parse, resolve and type-check each file (and its imports).
#pragma once

#include <string>
#include <vector>

#include "compiler/driver/driver_context.h"

namespace btgc::driver {

enum class DumpKind { None, Ast, Model };

struct CheckCommandOptions {
  std::vector<std::string> files;
  DumpKind dump = DumpKind::None;  // --dump=ast|model: a stable text dump on stdout
  CompileOptions compile;
};

int RunCheck(const CheckCommandOptions& options, DriverContext& context);

}  // namespace btgc::driver
