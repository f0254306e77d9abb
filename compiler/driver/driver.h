// The btgc driver: one in-process entry point shared by the `btgc` executable, the golden tests
// and the language server. It takes the command line, a file system and two streams, and returns
// the process exit code; it never calls exit() and never touches std::cout/std::cerr.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"

namespace btgc::driver {

// Exit codes, banded by meaning (documented in docs/cli.md). Scripts rely on them: keep them.
enum class ExitCode : int {
  Ok = 0,
  InputErrors = 1,        // the input has errors (diagnostics say where)
  Usage = 2,              // bad command line
  GroundingIncomplete = 3,  // planning/grounding could not complete the system
  TaskFailed = 4,         // a task failed at run time (btgc run)
  InternalError = 5,      // a bug in btgc: an uncaught exception or a broken invariant
};

// What the driver needs from the process it runs in. main() fills it from the environment;
// tests construct it explicitly so that nothing depends on the machine's environment.
struct DriverEnvironment {
  std::optional<std::string> stdlib_override;  // $BTGC_STDLIB
  std::string executable_dir;                  // for <exe dir>/../share/btgc/stdlib
  bool stderr_is_terminal = false;             // colours for --color=auto
  std::string current_dir;                     // paths under it are shown relative; "" = none

  // $BTGC_STDLIB, the directory of `argv0`, isatty(2) and the working directory.
  static DriverEnvironment fromProcess(const char* argv0);
};

// `args` excludes the program name: {"check", "examples/blocks.btg"}.
int Run(const std::vector<std::string>& args, const FileSystem& fs, std::ostream& out,
        std::ostream& err, const DriverEnvironment& environment);

// The same with DriverEnvironment::fromProcess(nullptr).
int Run(const std::vector<std::string>& args, const FileSystem& fs, std::ostream& out,
        std::ostream& err);

// "0.1.0": the project version from CMake.
const char* Version();

}  // namespace btgc::driver
