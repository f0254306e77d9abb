#include "compiler/diagnostics/render.h"

#include <algorithm>
#include <cctype>
#include <ostream>

#include <nlohmann/json.hpp>

namespace btgc {
namespace {

using Json = nlohmann::ordered_json;  // keeps the documented field order

// ---------- source lines as shown to people

// Length of the valid UTF-8 sequence starting at s[i], or 0 when the byte does not start one.
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char b = byte(i);
  std::size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  if (n == 2 && b < 0xC2) return 0;  // overlong
  return n;
}

bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD: shown for bytes we cannot print

// Walks the code points of s[from, to): calls `visit(display_text, is_tab)` once per column.
template <typename Visit>
void forEachColumn(std::string_view s, std::size_t from, std::size_t to, Visit visit) {
  for (std::size_t i = from; i < to;) {
    unsigned char b = static_cast<unsigned char>(s[i]);
    if (b == '\t') {
      visit(std::string_view("\t"), true);
      ++i;
    } else if (b < 0x20 || b == 0x7F) {  // NUL and other control bytes would garble a terminal
      visit(std::string_view(kReplacement), false);
      ++i;
    } else if (std::size_t n = utf8SequenceLength(s, i); n == 0) {
      visit(std::string_view(kReplacement), false);
      ++i;
    } else {
      visit(s.substr(i, n), false);
      i += n;
    }
  }
}

// What is printed of one source line: at most kMaxShownBytes around the caret, so a 10 MB line
// costs no more than a short one.
constexpr std::size_t kMaxShownBytes = 160;
constexpr std::size_t kContextBeforeCaret = 60;

struct ShownLine {
  std::string text;   // sanitised, with "..." where the line was cut
  std::string caret;  // the underline, aligned under `text`
};

ShownLine showLine(std::string_view line, std::size_t caret_begin, std::size_t caret_length) {
  caret_begin = std::min(caret_begin, line.size());
  std::size_t from = 0, to = line.size();
  if (line.size() > kMaxShownBytes) {
    from = caret_begin > kContextBeforeCaret ? caret_begin - kContextBeforeCaret : 0;
    while (from > 0 && isContinuationByte(line[from])) --from;
    to = std::min(line.size(), from + kMaxShownBytes);
    while (to < line.size() && isContinuationByte(line[to])) ++to;
  }
  ShownLine shown;
  if (from > 0) {
    shown.text = "...";
    shown.caret = "   ";
  }
  forEachColumn(line, from, to, [&](std::string_view text, bool) { shown.text += text; });
  if (to < line.size()) shown.text += "...";

  forEachColumn(line, from, caret_begin,
                [&](std::string_view, bool tab) { shown.caret += tab ? '\t' : ' '; });
  shown.caret += '^';
  std::size_t caret_end = std::min(caret_begin + caret_length, to);
  bool first = true;
  forEachColumn(line, caret_begin, caret_end, [&](std::string_view, bool) {
    if (!first) shown.caret += '~';
    first = false;
  });
  return shown;
}

// ---------- colours

struct Style {
  bool enabled;
  const char* code(const char* ansi) const { return enabled ? ansi : ""; }
  const char* bold() const { return code("\x1b[1m"); }
  const char* reset() const { return code("\x1b[0m"); }
  const char* caret() const { return code("\x1b[1;32m"); }
  const char* severity(Severity s) const {
    switch (s) {
      case Severity::Error: return code("\x1b[1;31m");
      case Severity::Warning: return code("\x1b[1;35m");
      case Severity::Note: return code("\x1b[1;36m");
    }
    return "";
  }
};

// ---------- locations

const SourceFile* fileOf(Span span, const SourceMap& sources) {
  if (!span.valid() || span.file >= sources.size()) return nullptr;
  return &sources.file(span.file);
}

std::string displayPath(const SourceFile* file, const RenderOptions& options) {
  if (!file) return options.fallback_path;
  return options.display_path ? options.display_path(file->path()) : file->path();
}

std::uint32_t utf16Column(const SourceFile& file, LineCol lc) {
  std::string_view line = file.line(lc.line);
  std::size_t end = std::min<std::size_t>(lc.column - 1, line.size());
  std::uint32_t units = 1;
  for (std::size_t i = 0; i < end;) {
    std::size_t n = utf8SequenceLength(line, i);
    units += n == 4 ? 2 : 1;  // astral code points are surrogate pairs; bad bytes count once
    i += n == 0 ? 1 : n;
  }
  return units;
}

std::optional<SourceRange> rangeOf(Span span, const SourceMap& sources,
                                   const RenderOptions& options) {
  const SourceFile* file = fileOf(span, sources);
  if (!file) return std::nullopt;
  LineCol begin = file->lineCol(span.begin);
  LineCol end = file->lineCol(std::max(span.begin, span.end));
  SourceRange range{{begin.line, begin.column, 0}, {end.line, end.column, 0}};
  if (options.utf16_columns) {
    range.start.utf16_column = utf16Column(*file, begin);
    range.end.utf16_column = utf16Column(*file, end);
  }
  return range;
}

// ---------- text

void renderLocationLine(Span span, const SourceMap& sources, const RenderOptions& options,
                        Severity severity, const char* code, const std::string& message,
                        std::ostream& out) {
  Style style{options.color};
  const SourceFile* file = fileOf(span, sources);
  out << style.bold() << displayPath(file, options);
  LineCol begin{};
  if (file) {
    begin = file->lineCol(span.begin);
    out << ':' << begin.line << ':' << begin.column;
  }
  out << ':' << style.reset() << ' ' << style.severity(severity) << severityName(severity);
  if (code) out << '[' << code << ']';
  out << ':' << style.reset() << ' ' << style.bold() << message << style.reset() << '\n';
  if (!file) return;

  std::string_view line = file->line(begin.line);
  if (line.empty()) return;  // an empty line or the end of the file: a caret under nothing
  LineCol end = file->lineCol(std::max(span.begin, span.end));
  std::size_t caret_begin = begin.column - 1;
  std::size_t caret_length = end.line == begin.line ? end.column - begin.column
                                                    : line.size() - std::min(line.size(), caret_begin);
  ShownLine shown = showLine(line, caret_begin, caret_length);
  out << shown.text << '\n' << style.caret() << shown.caret << style.reset() << '\n';
}

// ---------- JSON and SARIF

Json jsonRange(const std::optional<SourceRange>& range) {
  if (!range) return nullptr;
  auto position = [](const SourcePosition& p) { return Json{{"line", p.line}, {"col", p.column}}; };
  return Json{{"start", position(range->start)}, {"end", position(range->end)}};
}

// A SARIF artifact URI: relative paths stay relative references, absolute ones become file://.
std::string fileUri(const std::string& path) {
  static const char* kHex = "0123456789ABCDEF";
  std::string uri = !path.empty() && path[0] == '/' ? "file://" : "";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 0xF];
    }
  }
  return uri;
}

Json sarifRegion(const SourceRange& range) {
  auto column = [](const SourcePosition& p) { return p.utf16_column ? p.utf16_column : p.column; };
  return Json{{"startLine", range.start.line},
              {"startColumn", column(range.start)},
              {"endLine", range.end.line},
              {"endColumn", column(range.end)}};
}

Json sarifPhysicalLocation(const std::string& file, const std::optional<SourceRange>& range) {
  Json location{{"artifactLocation", {{"uri", fileUri(file)}}}};
  if (range) location["region"] = sarifRegion(*range);
  return location;
}

const char* sarifLevel(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "none";
}

// "unknown type '{0}'" -> "unknown type '…'": a rule describes every instance.
std::string ruleDescription(std::string_view message_template) {
  std::string out;
  for (std::size_t i = 0; i < message_template.size(); ++i) {
    if (message_template[i] == '{' && i + 2 < message_template.size() &&
        message_template[i + 2] == '}') {
      out += "\xE2\x80\xA6";
      i += 2;
    } else {
      out += message_template[i];
    }
  }
  return out;
}

}  // namespace

const char* severityName(Severity severity) {
  switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

Severity effectiveSeverity(const Diagnostic& diagnostic, const RenderOptions& options) {
  if (options.werror && diagnostic.severity == Severity::Warning) return Severity::Error;
  return diagnostic.severity;
}

std::string caretLine(std::string_view line, std::uint32_t begin_column, std::uint32_t length) {
  std::size_t begin = begin_column > 0 ? begin_column - 1 : 0;
  return showLine(line, begin, length).caret;
}

LocatedDiagnostic locate(const Diagnostic& d, const SourceMap& sources,
                         const RenderOptions& options) {
  LocatedDiagnostic located{d.kind, effectiveSeverity(d, options),
                            displayPath(fileOf(d.span, sources), options),
                            rangeOf(d.span, sources, options), d.message, d.hint, {}, {},
                            d.unnecessary};
  for (const auto& note : d.notes)
    located.notes.push_back({displayPath(fileOf(note.span, sources), options),
                             rangeOf(note.span, sources, options), note.message});
  for (const auto& fix : d.fixes)
    located.fixes.push_back({displayPath(fileOf(fix.span, sources), options),
                             rangeOf(fix.span, sources, options), fix.replacement, fix.title});
  return located;
}

void renderText(const Diagnostic& d, const SourceMap& sources, const RenderOptions& options,
                std::ostream& out) {
  renderLocationLine(d.span, sources, options, effectiveSeverity(d, options), info(d.kind).code,
                     d.message, out);
  for (const auto& note : d.notes)
    renderLocationLine(note.span, sources, options, Severity::Note, nullptr, note.message, out);
  if (!d.hint.empty()) out << "  = help: " << d.hint << '\n';
}

std::string renderJson(const std::vector<LocatedDiagnostic>& diagnostics) {
  Json all = Json::array();
  for (const auto& d : diagnostics) {
    const DiagnosticKindInfo& kind = info(d.kind);
    Json notes = Json::array();
    for (const auto& n : d.notes)
      notes.push_back({{"message", n.message}, {"file", n.file}, {"range", jsonRange(n.range)}});
    Json fixes = Json::array();
    for (const auto& f : d.fixes)
      fixes.push_back({{"title", f.title},
                       {"replacement", f.replacement},
                       {"file", f.file},
                       {"range", jsonRange(f.range)}});
    all.push_back({{"code", kind.code},
                   {"severity", severityName(d.severity)},
                   {"name", kind.short_name},
                   {"message", d.message},
                   {"file", d.file},
                   {"range", jsonRange(d.range)},
                   {"hint", d.hint},
                   {"notes", std::move(notes)},
                   {"fixes", std::move(fixes)}});
  }
  // Invalid UTF-8 in a message (e.g. an echoed source byte) must not make dumping throw.
  return all.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string renderSarif(const std::vector<LocatedDiagnostic>& diagnostics,
                        const std::string& tool_version) {
  Json rules = Json::array();
  for (const auto& kind : allDiagnosticKinds())
    rules.push_back({{"id", kind.code},
                     {"name", kind.short_name},
                     {"shortDescription", {{"text", ruleDescription(kind.message)}}},
                     {"defaultConfiguration", {{"level", sarifLevel(kind.severity)}}}});

  Json results = Json::array();
  for (const auto& d : diagnostics) {
    std::string text = d.message;
    if (!d.hint.empty()) text += "\nhelp: " + d.hint;
    Json result{{"ruleId", info(d.kind).code},
                {"ruleIndex", static_cast<std::size_t>(d.kind)},
                {"level", sarifLevel(d.severity)},
                {"message", {{"text", text}}},
                {"locations", Json::array({{{"physicalLocation",
                                             sarifPhysicalLocation(d.file, d.range)}}})}};
    if (!d.notes.empty()) {
      Json related = Json::array();
      for (std::size_t i = 0; i < d.notes.size(); ++i)
        related.push_back({{"id", i},
                           {"message", {{"text", d.notes[i].message}}},
                           {"physicalLocation",
                            sarifPhysicalLocation(d.notes[i].file, d.notes[i].range)}});
      result["relatedLocations"] = std::move(related);
    }
    if (!d.fixes.empty()) {
      Json fixes = Json::array();
      for (const auto& f : d.fixes) {
        if (!f.range) continue;  // a fix must say what it replaces
        Json replacement{{"deletedRegion", sarifRegion(*f.range)},
                         {"insertedContent", {{"text", f.replacement}}}};
        fixes.push_back(
            {{"description", {{"text", f.title}}},
             {"artifactChanges",
              Json::array({{{"artifactLocation", {{"uri", fileUri(f.file)}}},
                            {"replacements", Json::array({std::move(replacement)})}}})}});
      }
      if (!fixes.empty()) result["fixes"] = std::move(fixes);
    }
    results.push_back(std::move(result));
  }

  Json log{{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
           {"version", "2.1.0"},
           {"runs", Json::array({{{"tool", {{"driver", {{"name", "btgc"},
                                                       {"version", tool_version},
                                                       {"rules", std::move(rules)}}}}},
                                  {"columnKind", "utf16CodeUnits"},
                                  {"results", std::move(results)}}})}};
  return log.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace btgc
