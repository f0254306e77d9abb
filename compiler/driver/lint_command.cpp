#include "compiler/driver/lint_command.h"

#include "compiler/check/check.h"
#include "compiler/check/lint.h"

namespace btgc::driver {

int RunLint(const LintCommandOptions& options, DriverContext& context) {
  LintOptions lint_options;
  for (const std::string& code : options.allow) {
    std::optional<DiagnosticKind> kind = kindFromCode(code);
    if (!kind)
      return context.usageError("lint", "--allow " + code + ": no such diagnostic code or name");
    if (info(*kind).severity != Severity::Warning)
      return context.usageError("lint", "--allow " + code + ": only warnings (W0xx) can be "
                                        "allowed; errors must be fixed");
    lint_options.allowed.insert(*kind);
  }

  const CheckOptions check_options = context.checkOptions(options.compile);
  CompileOptions compile_options = options.compile;
  compile_options.allowed.insert(lint_options.allowed.begin(), lint_options.allowed.end());
  DiagnosticReporter reporter(context, compile_options);
  for (const std::string& file : options.files) {
    SourceMap sources;
    DiagnosticSink diagnostics;
    CheckResult result = Check(file, context.fs, sources, check_options, diagnostics);
    // Lint reasons about a consistent model; with errors there is none, and the errors say why.
    if (result.domain) {
      LintOptions file_options = lint_options;
      file_options.sources = &sources;  // maps `// btg-allow(...)` comments to lines
      Lint(*result.domain, result.files, file_options, diagnostics);
    }
    reporter.add(sources, diagnostics, file);
  }
  reporter.finish();
  return static_cast<int>(reporter.exitCode());
}

}  // namespace btgc::driver
