#include "compiler/driver/fmt_command.h"

#include <ostream>

#include "compiler/base/atomic_file.h"
#include "compiler/fmt/fmt.h"

namespace btgc::driver {

int RunFmt(const FmtCommandOptions& options, DriverContext& context) {
  if (options.check && options.write)
    return context.usageError("fmt", "--check writes nothing and --write rewrites files; "
                                     "choose one");
  if (options.max_width < 20)
    return context.usageError("fmt", "--max-width must be at least 20");

  fmt::FormatOptions format_options;
  format_options.max_width = options.max_width;
  DiagnosticReporter reporter(context, options.compile);
  bool unformatted = false;
  for (const std::string& path : options.files) {
    SourceMap sources;
    DiagnosticSink diagnostics;
    FileSystem::Status status = FileSystem::Status::Ok;
    std::string reason;
    std::optional<std::string> text = context.fs.read(path, status, reason);
    if (!text) {
      Span at{sources.add(path, ""), 0, 0};
      if (status == FileSystem::Status::IsDirectory)
        diagnostics.report(DiagnosticKind::FileIsDirectory, at, {path});
      else
        diagnostics.report(DiagnosticKind::FileNotFound, at, {path, reason});
      reporter.add(sources, diagnostics, path);
      continue;
    }
    FileId file = sources.add(path, *text);
    std::optional<std::string> formatted =
        fmt::Format(sources, file, format_options, diagnostics);
    reporter.add(sources, diagnostics, path);
    if (!formatted) continue;  // the syntax errors are reported; the file is left alone
    if (options.check) {
      if (*formatted != *text) {
        unformatted = true;
        context.out << fmt::UnifiedDiff(*text, *formatted, path);
      }
    } else if (options.write) {
      std::string error;
      if (*formatted != *text && !writeFileAtomically(path, *formatted, error)) {
        context.err << "btgc fmt: error: cannot write '" << path << "': " << error << "\n";
        unformatted = true;
      }
    } else {
      context.out << *formatted;
    }
  }
  reporter.finish();
  if (reporter.exitCode() != ExitCode::Ok) return static_cast<int>(reporter.exitCode());
  return static_cast<int>(unformatted ? ExitCode::InputErrors : ExitCode::Ok);
}

}  // namespace btgc::driver
