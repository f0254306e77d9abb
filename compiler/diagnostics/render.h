// Rendering diagnostics for people (text with a source line and carets) and for tools (JSON,
// SARIF 2.1.0). The driver and the language server render through here, so every output format
// shows the same locations. JSON support stays inside render.cpp (no JSON header here).
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <cstdint>
#include <string_view>
#include <string>
#include <vector>

#include "compiler/diagnostics/diagnostics.h"

namespace btgc {

enum class DiagnosticFormat { Text, Json, Sarif };

struct RenderOptions {
  bool werror = false;  // warnings are rendered (and counted) as errors
  bool color = false;   // ANSI colours; the driver enables them only on a terminal
  // How a file's stored path is printed (the driver prints paths as given on the command line).
  std::function<std::string(const std::string&)> display_path;
  // Printed in place of a location when a diagnostic has no valid span (an internal bug, but
  // one that must not crash the output): usually the file being compiled.
  std::string fallback_path = "btgc";
  // Also compute UTF-16 columns (SARIF's default column unit, and the LSP's). Off by default:
  // it costs a scan of the line up to the column, which matters on pathological long lines.
  bool utf16_columns = false;
};

// The severity a diagnostic is shown and counted with.
Severity effectiveSeverity(const Diagnostic& diagnostic, const RenderOptions& options);
const char* severityName(Severity severity);  // "error", "warning", "note"

// A position for tools: 1-based line and column; the column counts bytes, like the text format.
struct SourcePosition {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
  std::uint32_t utf16_column = 0;  // 1-based; 0 unless RenderOptions::utf16_columns
};
struct SourceRange {
  SourcePosition start;
  SourcePosition end;  // exclusive: the position just after the last byte of the span
};

// A diagnostic resolved against its SourceMap: paths and line/columns instead of FileIds and
// offsets, so diagnostics of several compilations can be rendered together (JSON, SARIF, LSP).
struct LocatedNote {
  std::string file;
  std::optional<SourceRange> range;  // nullopt when the note's span is invalid
  std::string message;
};
struct LocatedFix {
  std::string file;
  std::optional<SourceRange> range;
  std::string replacement;
  std::string title;
};
struct LocatedDiagnostic {
  DiagnosticKind kind;
  Severity severity;                  // effective (after --werror)
  std::string file;                   // as displayed
  std::optional<SourceRange> range;   // nullopt when the span is invalid (a bug upstream)
  std::string message;
  std::string hint;
  std::vector<LocatedNote> notes;
  std::vector<LocatedFix> fixes;
  bool unnecessary = false;
};

LocatedDiagnostic locate(const Diagnostic& diagnostic, const SourceMap& sources,
                         const RenderOptions& options);

// `path:line:col: error[E031]: message`, the source line, a `^~~~` underline, then the notes
// (each with its own source line) and `  = help: hint`.
void renderText(const Diagnostic& diagnostic, const SourceMap& sources,
                const RenderOptions& options, std::ostream& out);

// One JSON array of diagnostics (the schema is in docs/cli.md), pretty-printed, newline-terminated.
std::string renderJson(const std::vector<LocatedDiagnostic>& diagnostics);

// A SARIF 2.1.0 log with one run; tool.driver.rules lists every kind of the diagnostic table.
std::string renderSarif(const std::vector<LocatedDiagnostic>& diagnostics,
                        const std::string& tool_version);

// The underline of a span's first line, e.g. "    ^~~~" for columns 5..8. `line` is the
// source line, `begin_column` 1-based, `length` in bytes (0 = a single caret). Tabs in the
// source line before the caret are kept so the caret lines up; the underline never runs past
// the end of the line. Exposed for tests and the language server's hover text.
std::string caretLine(std::string_view line, std::uint32_t begin_column, std::uint32_t length);

}  // namespace btgc
