// Diagnostics: kinds come from diagnostic_kinds.def; a DiagnosticSink collects them for one run.
// Rendering (text with carets, JSON, SARIF) lives in render.h so the core stays small.
#pragma once

#include <cstdint>
#include <deque>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/base/source.h"

namespace btgc {

enum class Severity : std::uint8_t { Error, Warning, Note };

enum class DiagnosticKind : std::uint16_t {
#define BTGC_DIAGNOSTIC(Name, Code, Sev, Short, Message) Name,
#include "compiler/diagnostics/diagnostic_kinds.def"
};

struct DiagnosticKindInfo {
  DiagnosticKind kind;
  const char* code;       // "E031"
  Severity severity;
  const char* short_name; // "unknown-type"
  const char* message;    // template with {0}, {1}, ...
};

const std::vector<DiagnosticKindInfo>& allDiagnosticKinds();
const DiagnosticKindInfo& info(DiagnosticKind kind);
std::optional<DiagnosticKind> kindFromCode(std::string_view code);  // "W003" -> GoalNeverAdded

// A secondary location ("note: declared here").
struct DiagnosticNote {
  Span span;
  std::string message;
};

// A machine-applicable edit (LSP quick fixes, "did you mean").
struct DiagnosticFix {
  Span span;
  std::string replacement;
  std::string title;
};

struct Diagnostic {
  DiagnosticKind kind;
  Severity severity;  // from the table; --werror turns warnings into errors at render time
  Span span;
  std::string message;  // the formatted template
  std::string hint;     // how to fix it; may be empty
  std::vector<DiagnosticNote> notes;
  std::vector<DiagnosticFix> fixes;
  bool unnecessary = false;  // "unused" kinds: editors fade the span
};

// Formats a kind's template with arguments: "{0}" -> args[0].
std::string formatMessage(DiagnosticKind kind, const std::vector<std::string>& args);

class DiagnosticSink {
 public:
  // Returns the stored diagnostic so the caller can add a hint, notes or fixes; the reference
  // stays valid while more are reported (a deque does not move its elements when it grows).
  Diagnostic& report(DiagnosticKind kind, Span span, std::vector<std::string> args = {});
  const std::deque<Diagnostic>& diagnostics() const { return diagnostics_; }
  std::size_t errorCount() const;
  bool hasErrors() const { return errorCount() > 0; }
  // Stable order for output: by file, then offset, then insertion.
  void sortByLocation();

 private:
  std::deque<Diagnostic> diagnostics_;
};

}  // namespace btgc
