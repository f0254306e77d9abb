// Completion that knows where the cursor is. The text before the cursor is scanned (a half-typed
// declaration does not parse, so the AST cannot say); the symbol index supplies the candidates.
#include <algorithm>
#include <cctype>

#include "compiler/lsp/features.h"

namespace btgc::lsp {
namespace {

// LSP CompletionItemKind numbers.
constexpr int kFunction = 3, kField = 5, kVariable = 6, kClass = 7, kInterface = 8, kModule = 9,
              kUnit = 11, kKeyword = 14, kSnippet = 15, kConstant = 21, kEvent = 23;

struct OpenParen {
  std::string callee;   // the word before `(`, if any
  std::size_t arg = 0;  // commas seen at this level
};

// Where the cursor is, from the text before it.
struct CursorContext {
  std::vector<std::vector<std::string>> blocks;  // the statement that opened each open block
  std::vector<std::vector<std::vector<std::string>>> finished;  // each open block's statements
  std::vector<std::string> statement;            // tokens of the current statement
  std::vector<OpenParen> parens;                 // ( [ and set braces open in the statement
};

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

CursorContext scan(const std::string& text, std::size_t end) {
  CursorContext cx;
  // The word being typed is not part of the context.
  std::size_t stop = end;
  while (stop > 0 && isWordChar(text[stop - 1])) --stop;
  std::vector<bool> set_brace;
  for (std::size_t i = 0; i < stop;) {
    char c = text[i];
    if (c == '/' && i + 1 < stop && text[i + 1] == '/') {
      while (i < stop && text[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < stop && text[i + 1] == '*') {
      std::size_t close = text.find("*/", i + 2);
      i = close == std::string::npos ? stop : close + 2;
    } else if (c == '"') {
      ++i;
      while (i < stop && text[i] != '"' && text[i] != '\n') i += text[i] == '\\' ? 2 : 1;
      ++i;
      cx.statement.push_back("\"\"");
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (isWordChar(c)) {
      std::size_t j = i;
      while (j < stop && (isWordChar(text[j]) || (text[j] == '.' && std::isdigit(static_cast<unsigned char>(text[i]))))) ++j;
      cx.statement.push_back(text.substr(i, j - i));
      i = j;
    } else {
      std::string p(1, c);
      if (c == '-' && i + 1 < stop && text[i + 1] == '>') p = "->";
      i += p.size();
      const bool set = c == '{' && !cx.statement.empty() && cx.statement.back() == "in";
      if (c == '(' || c == '[' || set) {
        std::string callee = !cx.statement.empty() && isWordChar(cx.statement.back()[0]) ? cx.statement.back() : "";
        cx.parens.push_back({c == '(' ? callee : "", 0});
        set_brace.push_back(set);
      } else if ((c == ')' || c == ']' || (c == '}' && !set_brace.empty() && set_brace.back())) && !cx.parens.empty()) {
        cx.parens.pop_back();
        set_brace.pop_back();
        p = c == '}' ? "}set" : p;
      } else if (c == ',' && !cx.parens.empty()) {
        ++cx.parens.back().arg;
      } else if (c == ';' && cx.parens.empty()) {
        if (!cx.finished.empty()) cx.finished.back().push_back(cx.statement);
        cx.statement.clear();
        continue;
      } else if (c == '{') {
        cx.blocks.push_back(cx.statement);
        cx.finished.emplace_back();
        cx.statement.clear();
        cx.parens.clear();
        set_brace.clear();
        continue;
      } else if (c == '}') {
        if (!cx.blocks.empty()) cx.blocks.pop_back();
        if (!cx.finished.empty()) cx.finished.pop_back();
        cx.statement.clear();
        cx.parens.clear();
        set_brace.clear();
        continue;
      }
      cx.statement.push_back(p);
    }
  }
  return cx;
}

// The names the innermost block declares, read from the text (its declaration may not parse
// yet): the parameters of its header, its hyperparameters (`param d: length ...;`) and its
// symbolic objects (`objects a, b: block;`).
struct Local {
  std::string name, type;
  bool hyperparameter = false;
};
std::vector<Local> localsOf(const CursorContext& cx) {
  std::vector<Local> out;
  if (cx.blocks.empty()) return out;
  const std::vector<std::string>& opener = cx.blocks.back();
  int depth = 0;
  for (std::size_t i = 0; i < opener.size(); ++i) {
    if (opener[i] == "(") ++depth;
    if (opener[i] == ")") --depth;
    if (depth == 1 && i + 2 < opener.size() && opener[i + 1] == ":" && isWordChar(opener[i][0]) &&
        (opener[i - 1] == "(" || opener[i - 1] == ","))
      out.push_back({opener[i], opener[i + 2]});
  }
  for (const std::vector<std::string>& st : cx.finished.back()) {
    if (st.size() >= 4 && st[0] == "param" && st[2] == ":") out.push_back({st[1], st[3], true});
    if (st.size() >= 4 && st[0] == "objects") {
      auto colon = std::find(st.begin(), st.end(), ":");
      if (colon == st.end() || colon + 1 == st.end()) continue;
      for (auto it = st.begin() + 1; it != colon; ++it)
        if (*it != ",") out.push_back({*it, *(colon + 1)});
    }
  }
  return out;
}

struct Candidates {
  json items = json::array();
  void add(const std::string& label, int kind, const std::string& detail = "",
           const std::string& snippet = "") {
    json item = {{"label", label}, {"kind", kind}};
    if (!detail.empty()) item["detail"] = detail;
    if (!snippet.empty()) {
      item["insertText"] = snippet;
      item["insertTextFormat"] = 2;
    }
    items.push_back(item);
  }
};

std::vector<const Symbol*> members(const SymbolIndex& index, std::size_t container) {
  std::vector<const Symbol*> out;
  for (const Symbol& s : index.symbols())
    if (s.container == container && container != kNoSymbol) out.push_back(&s);
  return out;
}

void addPredicates(const SymbolIndex& index, Candidates& out) {
  for (std::size_t i = 0; i < index.symbols().size(); ++i) {
    const Symbol& s = index.symbols()[i];
    if (s.kind != SymbolKind::Predicate || s.container != kNoSymbol) continue;
    std::string snippet = s.name + "(", detail = s.name + "(";
    std::size_t n = 0;
    for (const Symbol* p : members(index, i)) {
      if (p->kind != SymbolKind::Parameter) continue;
      snippet += (n ? ", " : "") + std::string("${") + std::to_string(n + 1) + ":" + p->name + "}";
      detail += (n ? ", " : "") + p->name + ": " + p->type;
      ++n;
    }
    out.add(s.name, kInterface, "predicate " + detail + ")", snippet + ")");
  }
}

void addGlobals(const SymbolIndex& index, SymbolKind kind, int item_kind, Candidates& out,
                bool only_values = false, bool only_steps = false) {
  for (const Symbol& s : index.symbols()) {
    if (s.kind != kind || s.container != kNoSymbol) continue;
    if (only_values && s.type.empty()) continue;
    if (only_steps && !s.type.empty()) continue;
    out.add(s.name, item_kind, std::string(kindName(kind)) + (s.type.empty() ? "" : " -> " + s.type));
  }
}

// The type a predicate's argument `arg` must have ("" when unknown).
std::string expectedType(const SymbolIndex& index, const std::string& predicate, std::size_t arg) {
  std::size_t id = index.find(SymbolKind::Predicate, predicate);
  if (id == kNoSymbol || arg >= index.symbols()[id].param_types.size()) return "";
  return index.symbols()[id].param_types[arg];
}

void addDeclarationSnippets(Candidates& out) {
  out.add("action", kSnippet, "action model",
          "action ${1:Name}(${2:r: arm}, ${3:x: movable}) {\n  pre: $4;\n  add: $5;\n  del: $6;\n"
          "  policy: ${7:policy};\n}");
  out.add("predicate", kSnippet, "predicate with its sense",
          "predicate ${1:Name}(${2:x: movable}) sense ${3:sense}(${4:x});");
  out.add("policy", kSnippet, "policy template",
          "policy ${1:name}(${2:r: arm}, ${3:x: movable}) {\n"
          "  param ${4:approach}: ${5:length} in [${6:4cm}, ${7:20cm}] = ${8:10cm};\n  $0\n}");
  out.add("scene", kSnippet, "scene",
          "scene ${1:name} {\n  robot ${2:panda}: arm = urdf(\"${3:robots/panda.urdf}\") at (0, 0, 0);\n  $0\n}");
  out.add("tasks", kSnippet, "task set",
          "tasks ${1:Name} in ${2:scene} {\n  init: $3;\n  task ${4:easy}: goal $5;\n}");
  out.add("type", kSnippet, "type", "type ${1:name} : ${2:movable};");
  out.add("import", kSnippet, "import", "import \"${1:std/manipulation.btg}\";");
  out.add("domain", kSnippet, "domain name", "domain ${1:name};");
  out.add("sense", kSnippet, "sense function", "sense ${1:name}(${2:x: movable});");
  out.add("primitive", kSnippet, "motion primitive", "primitive ${1:name}(${2:r: arm});");
}

const char* const kValueKinds[] = {"length", "angle", "mass", "duration", "scalar", "point"};

}  // namespace

json completion(const FeatureContext& context, const json& params) {
  const Analysis& a = context.analysis;
  const SymbolIndex& index = a.index;
  const std::uint32_t offset = context.offset(params.at("position"));
  CursorContext cx = scan(context.document.text, offset);
  Candidates out;

  // `10c|`: units.
  {
    std::size_t start = offset;
    while (start > 0 && isWordChar(context.document.text[start - 1])) --start;
    std::string word = context.document.text.substr(start, offset - start);
    if (!word.empty() && std::isdigit(static_cast<unsigned char>(word[0]))) {
      for (const char* unit : {"m", "cm", "mm", "deg", "rad", "kg", "g", "s", "ms"}) {
        std::size_t digits = word.find_first_not_of("0123456789.");
        std::string number = word.substr(0, digits);
        out.add(number + unit, kUnit, "unit");
      }
      return {{"isIncomplete", false}, {"items", out.items}};
    }
  }

  const std::vector<std::string>& st = cx.statement;
  const std::string first = st.empty() ? "" : st.front();
  const std::string previous = st.empty() ? "" : st.back();
  const std::vector<std::string> opener = cx.blocks.empty() ? std::vector<std::string>{} : cx.blocks.back();
  const std::string block = opener.empty() ? "" : opener.front();

  const bool in_header = cx.blocks.empty() && !cx.parens.empty();
  if (previous == ":" && first == "param") {
    for (const char* kind : kValueKinds) out.add(kind, kKeyword, "value kind");
  } else if (previous == "->" ||
             (previous == ":" && (in_header || first == "objects" || first == "type" ||
                                  block == "scene"))) {
    // A parameter's, an object's, a parent or a result type.
    for (const Symbol& s : index.symbols())
      if (s.kind == SymbolKind::Type) out.add(s.name, kClass, s.type.empty() ? "type" : "type : " + s.type);
    if (previous == "->" || first == "primitive" || first == "sense")
      for (const char* kind : kValueKinds) out.add(kind, kKeyword, "value kind");
  } else if (previous == "." && st.size() >= 2 && block == "policy") {
    for (const Local& p : localsOf(cx))
      if (p.name == st[st.size() - 2])
        for (std::size_t k : index.keypointsOf(p.type))
          out.add(index.symbols()[k].name, kField, "keypoint of " + index.symbols()[k].type);
  } else if (!cx.parens.empty()) {
    const OpenParen& paren = cx.parens.back();
    if (block == "action" && (first == "pre" || first == "add" || first == "del")) {
      std::string expected = expectedType(index, paren.callee, paren.arg);
      for (const Local& p : localsOf(cx))
        if (expected.empty() || index.isSubtype(p.type, expected))
          out.add(p.name, kVariable, p.name + ": " + p.type);
      if (first == "del") out.add("_", kKeyword, "any object (del only)");
    } else if (block == "tasks" && (first == "init" || first == "task")) {
      std::string expected = expectedType(index, paren.callee, paren.arg);
      std::vector<Local> objects = localsOf(cx);
      for (std::size_t i = 0; i + 1 < opener.size(); ++i)
        if (opener[i] == "in") {
          std::size_t scene = index.find(SymbolKind::Scene, opener[i + 1]);
          for (const Symbol* o : members(index, scene)) objects.push_back({o->name, o->type});
        }
      for (const Local& o : objects)
        if (expected.empty() || index.isSubtype(o.type, expected))
          out.add(o.name, kVariable, "object " + o.name + ": " + o.type);
    } else if (block == "policy") {
      for (const Local& p : localsOf(cx))
        out.add(p.name, p.hyperparameter ? kConstant : kVariable, p.name + ": " + p.type);
      addGlobals(index, SymbolKind::Primitive, kFunction, out, /*only_values=*/true);
    }
  } else if (cx.blocks.empty()) {
    if (st.empty()) addDeclarationSnippets(out);
    else if (first == "predicate" && previous == ")") out.add("sense", kKeyword, "bind to a sense");
    else if (first == "predicate" && previous == "sense") addGlobals(index, SymbolKind::Sense, kEvent, out);
  } else if (block == "action") {
    if (st.empty()) {
      for (const char* clause : {"pre", "add", "del"})
        out.add(std::string(clause) + ":", kKeyword, "clause", std::string(clause) + ": $0;");
      out.add("policy:", kKeyword, "policy templates", "policy: ${1:policy};");
      out.add("cost:", kKeyword, "action cost", "cost: ${1:1};");
    } else if (first == "pre" || first == "add" || first == "del") {
      addPredicates(index, out);
      if (first != "add" && (previous == ":" || previous == ",")) out.add("not", kKeyword, "negation");
    } else if (first == "policy") {
      addGlobals(index, SymbolKind::Policy, kModule, out);
    }
  } else if (block == "tasks") {
    if (st.empty()) {
      out.add("init:", kKeyword, "initial state", "init: $0;");
      out.add("task", kSnippet, "task", "task ${1:name}: goal $0;");
      out.add("objects", kSnippet, "symbolic objects", "objects ${1:x}: ${2:type};");
    } else if (first == "init" || (first == "task" && std::find(st.begin(), st.end(), "goal") != st.end())) {
      addPredicates(index, out);
    } else if (first == "task" && previous == ":") {
      out.add("goal", kKeyword, "the task's goal");
    }
  } else if (block == "policy") {
    if (st.empty()) {
      addGlobals(index, SymbolKind::Primitive, kFunction, out, false, /*only_steps=*/true);
      out.add("param", kSnippet, "hyperparameter",
              "param ${1:name}: ${2:length} in [${3:lo}, ${4:hi}] = ${5:default};");
    }
  } else if (block == "scene") {
    if (st.empty())
      for (const char* item : {"robot", "fixture", "object"})
        out.add(item, kSnippet, std::string("scene ") + item,
                std::string(item) + " ${1:name}: ${2:type} = ${3:box(4cm, 4cm, 4cm)} at (${4:0}, ${5:0}, ${6:0});");
  }
  return {{"isIncomplete", false}, {"items", out.items}};
}

}  // namespace btgc::lsp
