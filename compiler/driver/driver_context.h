// What every subcommand shares: the streams, the file system, the environment, the import search
// path, and the reporting of diagnostics (format, --werror, colours) with the exit code it implies.
// No CLI11 here: subcommands receive plain option structs filled by driver.cpp.
#pragma once

#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/diagnostics/render.h"
#include "compiler/driver/driver.h"

namespace btgc::driver {

enum class ColorMode { Auto, Always, Never };

// The flags every subcommand that compiles .btg files accepts: how to find and read the files,
// and how to report what is wrong with them.
struct CompileOptions {
  DiagnosticFormat format = DiagnosticFormat::Text;
  bool werror = false;
  ColorMode color = ColorMode::Auto;
  std::vector<std::string> import_dirs;  // -I DIR, searched in order after the importer's folder
  std::set<DiagnosticKind> allowed;      // lint --allow: dropped whichever phase reports them
  std::size_t max_file_bytes = 64u << 20;  // --max-file-size: larger files are E004
};

struct DriverContext {
  const FileSystem& fs;
  std::ostream& out;
  std::ostream& err;
  const DriverEnvironment& environment;

  // Import search path after the importing file's own folder: each -I, then the stdlib root
  // ($BTGC_STDLIB, else the source tree's stdlib/, else <exe dir>/../share/btgc/stdlib).
  std::vector<std::string> importPaths(const std::vector<std::string>& import_dirs) const;
  std::string stdlibDir() const;
  // The checker's options for these flags (import search path, file size limit).
  CheckOptions checkOptions(const CompileOptions& options) const;

  // Prints "btgc <command>: error: <message>" and a hint line; returns ExitCode::Usage.
  int usageError(const std::string& command, const std::string& message) const;
};

// Collects the diagnostics of every compilation a command runs and prints them: text at once (to
// err), JSON/SARIF as one document (to out) on finish(). Counts errors after --werror.
class DiagnosticReporter {
 public:
  DiagnosticReporter(DriverContext& context, const CompileOptions& options);
  ~DiagnosticReporter();

  // `root_as_given` is the command-line path of the compilation's root file: paths equal to it
  // are printed as given, other paths under the working directory relative to it.
  void add(const SourceMap& sources, const DiagnosticSink& diagnostics,
           const std::string& root_as_given);
  void finish();

  std::size_t errorCount() const { return errors_; }
  std::size_t warningCount() const { return warnings_; }
  ExitCode exitCode() const { return errors_ > 0 ? ExitCode::InputErrors : ExitCode::Ok; }

 private:
  DriverContext& context_;
  CompileOptions options_;
  std::vector<LocatedDiagnostic> buffered_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
};

}  // namespace btgc::driver
