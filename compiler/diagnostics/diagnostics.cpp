#include "compiler/diagnostics/diagnostics.h"

#include <algorithm>
#include <stdexcept>

namespace btgc {

const std::vector<DiagnosticKindInfo>& allDiagnosticKinds() {
  static const std::vector<DiagnosticKindInfo> table = {
#define BTGC_DIAGNOSTIC(Name, Code, Sev, Short, Message) \
  {DiagnosticKind::Name, Code, Severity::Sev, Short, Message},
#include "compiler/diagnostics/diagnostic_kinds.def"
  };
  return table;
}

const DiagnosticKindInfo& info(DiagnosticKind kind) {
  return allDiagnosticKinds().at(static_cast<std::size_t>(kind));
}

std::optional<DiagnosticKind> kindFromCode(std::string_view code) {
  for (const auto& k : allDiagnosticKinds())
    if (code == k.code || code == k.short_name) return k.kind;
  return std::nullopt;
}

std::string formatMessage(DiagnosticKind kind, const std::vector<std::string>& args) {
  std::string_view tmpl = info(kind).message;
  std::string out;
  for (std::size_t i = 0; i < tmpl.size(); ++i) {
    if (tmpl[i] == '{' && i + 2 < tmpl.size() && tmpl[i + 2] == '}' &&
        tmpl[i + 1] >= '0' && tmpl[i + 1] <= '9') {
      std::size_t index = static_cast<std::size_t>(tmpl[i + 1] - '0');
      out += index < args.size() ? args[index] : std::string("?");
      i += 2;
    } else {
      out += tmpl[i];
    }
  }
  return out;
}

Diagnostic& DiagnosticSink::report(DiagnosticKind kind, Span span, std::vector<std::string> args) {
  Diagnostic d;
  d.kind = kind;
  d.severity = info(kind).severity;
  d.span = span;
  d.message = formatMessage(kind, args);
  diagnostics_.push_back(std::move(d));
  return diagnostics_.back();
}

std::size_t DiagnosticSink::errorCount() const {
  return static_cast<std::size_t>(std::count_if(diagnostics_.begin(), diagnostics_.end(),
      [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

void DiagnosticSink::sortByLocation() {
  std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     if (a.span.file != b.span.file) return a.span.file < b.span.file;
                     return a.span.begin < b.span.begin;
                   });
}

}  // namespace btgc
