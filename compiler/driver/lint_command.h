// `btgc lint FILE...`: check each file, then run the static lint of its action models.
#pragma once

#include <string>
#include <vector>

#include "compiler/driver/driver_context.h"

namespace btgc::driver {

struct LintCommandOptions {
  std::vector<std::string> files;
  std::vector<std::string> allow;  // --allow W003 / --allow goal-never-added: never reported
  CompileOptions compile;
};

int RunLint(const LintCommandOptions& options, DriverContext& context);

}  // namespace btgc::driver
