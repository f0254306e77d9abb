#include "compiler/lsp/features.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "compiler/diagnostics/render.h"

namespace btgc::lsp {
namespace {

// LSP SymbolKind numbers.
int lspSymbolKind(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::Type: return 5;         // Class
    case SymbolKind::Keypoint: return 8;     // Field
    case SymbolKind::Sense: return 24;       // Event
    case SymbolKind::Primitive: return 12;   // Function
    case SymbolKind::Predicate: return 17;   // Boolean
    case SymbolKind::Action: return 6;       // Method
    case SymbolKind::Policy: return 9;       // Constructor
    case SymbolKind::Scene: return 3;        // Namespace
    case SymbolKind::TaskSet: return 2;      // Module
    case SymbolKind::Task: return 20;        // Key
    case SymbolKind::Object: return 19;      // Object
    case SymbolKind::Parameter: return 13;   // Variable
    case SymbolKind::HyperParam: return 14;  // Constant
  }
  return 13;
}

const Occurrence* occurrenceAt(const FeatureContext& context, const json& params) {
  const Analysis& a = context.analysis;
  if (a.root == kNoFile) return nullptr;
  return a.index.at(a.root, context.offset(params.at("position")));
}

// The file an `import "..."` under the cursor loaded, if the cursor is on one.
std::optional<FileId> importAt(const FeatureContext& context, const json& params) {
  const Analysis& a = context.analysis;
  if (!a.rootFile()) return std::nullopt;
  const std::uint32_t offset = context.offset(params.at("position"));
  for (const ast::ImportDecl& import : a.rootFile()->imports) {
    if (offset < import.span.begin || offset > import.span.end) continue;
    for (FileId file = 0; file < a.sources.size(); ++file) {
      const std::string& path = a.sources.file(file).path();
      if (file != a.root && path.size() >= import.path.size() + 1 &&
          path.compare(path.size() - import.path.size() - 1, std::string::npos, "/" + import.path) == 0)
        return file;
    }
  }
  return std::nullopt;
}

// The first line of a declaration, or all of it when it is short (an action with its clauses).
std::string signatureOf(const Analysis& a, const Symbol& s) {
  std::string text = a.textOf(s.decl_span);
  if (s.kind == SymbolKind::Parameter || s.kind == SymbolKind::Object ||
      s.kind == SymbolKind::HyperParam || s.kind == SymbolKind::Keypoint) {
    const Symbol* owner = s.container != kNoSymbol ? &a.index.symbols()[s.container] : nullptr;
    std::string line = s.kind == SymbolKind::Keypoint ? "keypoint " + s.name + " of type " + s.type
                       : s.kind == SymbolKind::Object ? "object " + s.name + ": " + s.type
                       : s.kind == SymbolKind::HyperParam ? text
                                                          : s.name + ": " + s.type;
    if (owner) line += "\n// " + std::string(kindName(s.kind)) + " of " + kindName(owner->kind) + " " + owner->name;
    return line;
  }
  const bool whole = s.kind == SymbolKind::Action || s.kind == SymbolKind::Task ||
                     std::count(text.begin(), text.end(), '\n') < 12;
  if (!whole) {
    std::size_t brace = text.find('{');
    text = (brace == std::string::npos ? text : text.substr(0, brace + 1) + " ... }");
  }
  return text;
}

bool isIdentifier(const std::string& name) {
  static const char* const kKeywords[] = {
      "domain", "import", "type", "keypoints", "sense", "primitive", "predicate", "action",
      "pre", "add", "del", "policy", "cost", "not", "param", "in", "scene", "at", "keypoint",
      "tasks", "objects", "init", "task", "goal", "_"};
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  for (const char* k : kKeywords)
    if (name == k) return false;
  return true;
}

json textEdit(const FeatureContext& context, Span span, const std::string& text) {
  return {{"range", context.range(span)}, {"newText", text}};
}

}  // namespace

// ---------- positions

const LineMap& FeatureContext::linesOf(FileId file) const {
  std::shared_ptr<LineMap>& lines = line_maps_[file];
  if (!lines) lines = std::make_shared<LineMap>(analysis.sources.file(file).text());
  return *lines;
}

const LineMap& FeatureContext::documentLines() const {
  if (!document_lines_) document_lines_ = std::make_shared<LineMap>(document.text);
  return *document_lines_;
}

namespace {
json rangeJson(const LineMap& lines, std::uint32_t begin, std::uint32_t end) {
  Position a = lines.positionOf(begin), b = lines.positionOf(end);
  return {{"start", {{"line", a.line}, {"character", a.character}}},
          {"end", {{"line", b.line}, {"character", b.character}}}};
}
}  // namespace

json FeatureContext::range(Span span) const { return rangeJson(linesOf(span.file), span.begin, span.end); }

json FeatureContext::range(std::uint32_t begin, std::uint32_t end) const {
  return rangeJson(documentLines(), begin, end);
}

json FeatureContext::location(Span span) const {
  return {{"uri", uri_of_path(analysis.sources.file(span.file).path())}, {"range", range(span)}};
}

std::uint32_t FeatureContext::offset(const json& position) const {
  return documentLines().offsetOf({position.at("line").get<std::uint32_t>(),
                                   position.at("character").get<std::uint32_t>()});
}

// ---------- diagnostics

json diagnosticsOf(const FeatureContext& context, FileId file) {
  const Analysis& a = context.analysis;
  if (file == kNoFile) file = a.root;
  json out = json::array();
  for (const Diagnostic& d : a.diagnostics) {
    if (!d.span.valid() || d.span.file != file) continue;
    const DiagnosticKindInfo& kind = info(d.kind);
    json item = {{"range", context.range(d.span)},
                 {"severity", d.severity == Severity::Error ? 1 : d.severity == Severity::Warning ? 2 : 3},
                 {"code", kind.code},
                 {"source", "btgc"},
                 {"message", d.hint.empty() ? d.message : d.message + "\nhelp: " + d.hint}};
    if (d.unnecessary) item["tags"] = {1};
    json related = json::array();
    for (const DiagnosticNote& note : d.notes)
      if (note.span.valid() && note.span.file < a.sources.size())
        related.push_back({{"location", context.location(note.span)}, {"message", note.message}});
    if (!related.empty()) item["relatedInformation"] = related;
    out.push_back(item);
  }
  return out;
}

// ---------- navigation

json hover(const FeatureContext& context, const json& params) {
  const Occurrence* o = occurrenceAt(context, params);
  if (!o) {
    std::optional<FileId> imported = importAt(context, params);
    if (!imported) return nullptr;
    return {{"contents", {{"kind", "markdown"},
                          {"value", "imports `" + context.analysis.sources.file(*imported).path() + "`"}}}};
  }
  const Symbol& s = context.analysis.index.symbols()[o->symbol];
  std::string value = "```btg\n" + signatureOf(context.analysis, s) + "\n```";
  if (!s.doc.empty()) value += "\n\n" + s.doc;
  return {{"contents", {{"kind", "markdown"}, {"value", value}}}, {"range", context.range(o->span)}};
}

json definition(const FeatureContext& context, const json& params) {
  const Occurrence* o = occurrenceAt(context, params);
  if (!o) {
    std::optional<FileId> imported = importAt(context, params);
    if (!imported) return nullptr;
    return context.location(Span{*imported, 0, 0});
  }
  return context.location(context.analysis.index.symbols()[o->symbol].name_span);
}

json references(const FeatureContext& context, const json& params) {
  const Occurrence* o = occurrenceAt(context, params);
  if (!o) return nullptr;
  bool declaration = params.value("context", json::object()).value("includeDeclaration", true);
  json out = json::array();
  for (const Occurrence& r : context.analysis.index.occurrencesOf(o->symbol))
    if (declaration || !r.declaration) out.push_back(context.location(r.span));
  return out;
}

json prepareRename(const FeatureContext& context, const json& params) {
  const Occurrence* o = occurrenceAt(context, params);
  if (!o) return nullptr;
  return {{"range", context.range(o->span)},
          {"placeholder", context.analysis.index.symbols()[o->symbol].name}};
}

json rename(const FeatureContext& context, const json& params) {
  const Occurrence* o = occurrenceAt(context, params);
  if (!o) throw RequestError{kRequestFailed, "there is no name to rename here"};
  const std::string new_name = params.at("newName").get<std::string>();
  if (!isIdentifier(new_name))
    throw RequestError{kInvalidParams, "'" + new_name + "' is not a valid name (letters, digits "
                                       "and _, not starting with a digit, not a keyword)"};
  json changes = json::object();
  for (const Occurrence& r : context.analysis.index.occurrencesOf(o->symbol)) {
    std::string uri = context.uri_of_path(context.analysis.sources.file(r.span.file).path());
    changes[uri].push_back(textEdit(context, r.span, new_name));
  }
  return {{"changes", changes}};
}

json documentSymbols(const FeatureContext& context) {
  const Analysis& a = context.analysis;
  const std::vector<Symbol>& symbols = a.index.symbols();
  std::map<std::size_t, json> children;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    const Symbol& s = symbols[i];
    if (s.name_span.file != a.root || s.container == kNoSymbol) continue;
    children[s.container].push_back({{"name", s.name},
                                     {"detail", s.type},
                                     {"kind", lspSymbolKind(s.kind)},
                                     {"range", context.range(s.decl_span)},
                                     {"selectionRange", context.range(s.name_span)}});
  }
  json out = json::array();
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    const Symbol& s = symbols[i];
    if (s.name_span.file != a.root || s.container != kNoSymbol) continue;
    json item = {{"name", s.name},
                 {"detail", kindName(s.kind)},
                 {"kind", lspSymbolKind(s.kind)},
                 {"range", context.range(s.decl_span)},
                 {"selectionRange", context.range(s.name_span)}};
    if (children.count(i)) item["children"] = children[i];
    out.push_back(item);
  }
  return out;
}

void workspaceSymbols(const FeatureContext& context, const std::string& query, json& out) {
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string q = lower(query);
  const Analysis& a = context.analysis;
  for (const Symbol& s : a.index.symbols()) {
    bool global = s.container == kNoSymbol || s.kind == SymbolKind::Task || s.kind == SymbolKind::Object;
    if (!global || lower(s.name).find(q) == std::string::npos) continue;
    json item = {{"name", s.name}, {"kind", lspSymbolKind(s.kind)}, {"location", context.location(s.name_span)}};
    if (s.container != kNoSymbol) item["containerName"] = a.index.symbols()[s.container].name;
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
}

// ---------- formatting

json formatting(const FeatureContext& context, const json& params, bool range_only) {
  const std::string& text = context.document.text;
  std::optional<std::string> formatted = fmt::Format(text);
  json out = json::array();
  if (!formatted) return out;  // syntax errors: the diagnostics say where; nothing to format
  std::uint32_t begin = 0, end = static_cast<std::uint32_t>(text.size());
  if (range_only) {
    begin = context.offset(params.at("range").at("start"));
    end = context.offset(params.at("range").at("end"));
  }
  for (const fmt::TextEdit& edit : fmt::FormattingEdits(text, *formatted)) {
    if (range_only && (edit.end < begin || edit.begin > end)) continue;
    out.push_back({{"range", context.range(edit.begin, edit.end)}, {"newText", edit.replacement}});
  }
  return out;
}

// ---------- code actions

json codeActions(const FeatureContext& context, const json& params) {
  const Analysis& a = context.analysis;
  const std::string& uri = context.document.uri;
  std::uint32_t begin = context.offset(params.at("range").at("start"));
  std::uint32_t end = context.offset(params.at("range").at("end"));
  json out = json::array();
  const json published = diagnosticsOf(context);
  std::size_t published_index = 0;
  for (const Diagnostic& d : a.diagnostics) {
    if (!d.span.valid() || d.span.file != a.root) continue;
    const json& lsp_diagnostic = published.at(published_index++);
    if (d.span.end < begin || d.span.begin > end) continue;
    const std::string code = info(d.kind).code;
    for (const DiagnosticFix& fix : d.fixes) {
      if (!fix.span.valid()) continue;
      json edits;
      edits[context.uri_of_path(a.sources.file(fix.span.file).path())].push_back(
          textEdit(context, fix.span, fix.replacement));
      out.push_back({{"title", fix.title}, {"kind", "quickfix"}, {"isPreferred", d.fixes.size() == 1},
                     {"diagnostics", {lsp_diagnostic}}, {"edit", {{"changes", edits}}}});
    }
    if (d.kind == DiagnosticKind::DeleteNotRequired && a.rootFile()) {
      // Lint's suggestion: the precondition should require what the action deletes.
      const std::string atom = a.textOf(d.span);
      for (const ast::TopLevel& top : a.rootFile()->decls) {
        const auto* action = std::get_if<ast::ActionDecl>(&top.decl);
        if (!action || d.span.begin < action->span.begin || d.span.end > action->span.end) continue;
        json edit;
        if (action->pre && !action->pre->hole && !action->pre->literals.empty()) {
          Span last = action->pre->literals.back().span;
          edit = textEdit(context, Span{a.root, last.end, last.end}, ", " + atom);
        } else if (!action->pre) {
          const std::string& text = a.sources.file(a.root).text();
          std::size_t brace = text.find('{', action->name.span.end);
          if (brace == std::string::npos || brace > action->span.end) break;
          std::uint32_t at = static_cast<std::uint32_t>(brace + 1);
          edit = textEdit(context, Span{a.root, at, at}, "\n  pre: " + atom + ";");
        } else {
          break;  // a hole or an empty list: the author means something else
        }
        json edits;
        edits[uri].push_back(edit);
        out.push_back({{"title", "Require " + atom + " in the precondition of " + action->name.text},
                       {"kind", "quickfix"},
                       {"diagnostics", {lsp_diagnostic}},
                       {"edit", {{"changes", edits}}}});
        break;
      }
    }
    if (d.severity == Severity::Warning) {
      const std::string& text = a.sources.file(a.root).text();
      std::uint32_t line_start = d.span.begin;
      while (line_start > 0 && text[line_start - 1] != '\n') --line_start;
      std::uint32_t indent_end = line_start;
      while (indent_end < text.size() && (text[indent_end] == ' ' || text[indent_end] == '\t')) ++indent_end;
      std::string indent = text.substr(line_start, indent_end - line_start);
      json edits;
      edits[uri].push_back(textEdit(context, Span{a.root, line_start, line_start},
                                    indent + "// btg-allow(" + code + ")\n"));
      out.push_back({{"title", "Suppress " + code + " (" + info(d.kind).short_name + ") on this line"},
                     {"kind", "quickfix"},
                     {"diagnostics", {lsp_diagnostic}},
                     {"edit", {{"changes", edits}}}});
    }
  }
  return out;
}

}  // namespace btgc::lsp
