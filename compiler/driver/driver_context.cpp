#include "compiler/driver/driver_context.h"

#include <algorithm>
#include <filesystem>
#include <ostream>

namespace btgc::driver {
namespace {

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string DriverContext::stdlibDir() const {
  if (environment.stdlib_override && !environment.stdlib_override->empty())
    return *environment.stdlib_override;
  // The source tree's stdlib/ serves builds that are run without installing; an installed btgc
  // finds its copy next to the executable.
  std::string in_source_tree = BTGC_SOURCE_STDLIB;
  std::error_code ec;
  if (std::filesystem::is_directory(in_source_tree, ec) || environment.executable_dir.empty())
    return in_source_tree;
  return (std::filesystem::path(environment.executable_dir) / ".." / "share" / "btgc" / "stdlib")
      .lexically_normal()
      .string();
}

std::vector<std::string> DriverContext::importPaths(
    const std::vector<std::string>& import_dirs) const {
  std::vector<std::string> paths = import_dirs;
  paths.push_back(stdlibDir());
  return paths;
}

CheckOptions DriverContext::checkOptions(const CompileOptions& options) const {
  CheckOptions check;
  check.import_paths = importPaths(options.import_dirs);
  check.max_file_bytes = options.max_file_bytes;
  return check;
}

int DriverContext::usageError(const std::string& command, const std::string& message) const {
  std::string program = command.empty() ? "btgc" : "btgc " + command;
  err << program << ": error: " << message << "\n"
      << "hint: run '" << program << " --help' for usage\n";
  return static_cast<int>(ExitCode::Usage);
}

DiagnosticReporter::DiagnosticReporter(DriverContext& context, const CompileOptions& options)
    : context_(context), options_(options) {}

DiagnosticReporter::~DiagnosticReporter() = default;

void DiagnosticReporter::add(const SourceMap& sources, const DiagnosticSink& sink,
                             const std::string& root_as_given) {
  RenderOptions render;
  render.werror = options_.werror;
  render.color = options_.color == ColorMode::Always ||
                 (options_.color == ColorMode::Auto && context_.environment.stderr_is_terminal);
  render.fallback_path = root_as_given;
  render.utf16_columns = options_.format == DiagnosticFormat::Sarif;
  const FileSystem& fs = context_.fs;
  const std::string root_key = fs.normalize(root_as_given);
  const std::string cwd = context_.environment.current_dir;
  render.display_path = [&](const std::string& stored) {
    if (stored == root_as_given) return stored;
    std::string key = fs.normalize(stored);
    if (key == root_key) return root_as_given;
    if (!cwd.empty() && startsWith(key, cwd + "/")) return key.substr(cwd.size() + 1);
    return stored;
  };

  // By file, then position: the order people read in, and the one golden tests rely on.
  std::vector<const Diagnostic*> ordered;
  for (const auto& d : sink.diagnostics())
    if (!options_.allowed.count(d.kind)) ordered.push_back(&d);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Diagnostic* a, const Diagnostic* b) {
    if (a->span.file != b->span.file) return a->span.file < b->span.file;
    return a->span.begin < b->span.begin;
  });

  for (const Diagnostic* d : ordered) {
    Severity severity = effectiveSeverity(*d, render);
    if (severity == Severity::Error) ++errors_;
    if (severity == Severity::Warning) ++warnings_;
    if (options_.format == DiagnosticFormat::Text)
      renderText(*d, sources, render, context_.err);
    else
      buffered_.push_back(locate(*d, sources, render));
  }
}

void DiagnosticReporter::finish() {
  switch (options_.format) {
    case DiagnosticFormat::Text: break;
    case DiagnosticFormat::Json: context_.out << renderJson(buffered_); break;
    case DiagnosticFormat::Sarif: context_.out << renderSarif(buffered_, Version()); break;
  }
  buffered_.clear();
}

}  // namespace btgc::driver
