#include "compiler/ast/ast.h"

#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <sstream>

namespace btgc::ast {

Span Expr::span() const {
  return std::visit(
      [](const auto& n) -> Span {
        if constexpr (std::is_same_v<std::decay_t<decltype(n)>, NameExpr>)
          return n.name.span;
        else
          return n.span;
      },
      node);
}

namespace {

// Writes one node per line: `kind details  line:col-line:col`, children indented by two.
class Dumper {
 public:
  Dumper(const File& file, const SourceMap& sources) : file_(file), sources_(sources) {}

  std::string run() {
    const bool known = file_.file < sources_.size();
    line(0, "file " + (known ? sources_.file(file_.file).path() : std::string("<unknown>")));
    if (file_.domain) line(1, "domain " + file_.domain->text, file_.domain->span);
    for (const ImportDecl& i : file_.imports) line(1, "import " + quote(i.path), i.span);
    for (const TopLevel& top : file_.decls) {
      std::visit([&](const auto& d) { decl(d, top.doc); }, top.decl);
    }
    for (const Suppression& s : file_.suppressions) {
      std::string codes;
      for (const std::string& c : s.codes) codes += (codes.empty() ? "" : ", ") + c;
      line(1, "allow(" + codes + ")", s.span);
    }
    return out_.str();
  }

 private:
  // ---------- output

  std::string where(Span span) const {
    if (!span.valid() || span.file >= sources_.size()) return "?";
    const SourceFile& f = sources_.file(span.file);
    LineCol b = f.lineCol(span.begin), e = f.lineCol(span.end);
    std::string s = std::to_string(b.line) + ":" + std::to_string(b.column) + "-";
    if (e.line != b.line) s += std::to_string(e.line) + ":";
    return s + std::to_string(e.column);
  }

  void line(int depth, const std::string& text, std::optional<Span> span = std::nullopt) {
    out_ << std::string(static_cast<std::size_t>(depth) * 2, ' ') << text;
    if (span) out_ << "  " << where(*span);
    out_ << '\n';
  }

  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      if (c == '\n') { q += "\\n"; continue; }
      q += c;
    }
    return q + "\"";
  }

  void doc(const std::optional<DocComment>& d) {
    if (d) line(2, "doc " + quote(d->text), d->span);
  }

  void params(const std::vector<Param>& ps, int depth) {
    for (const Param& p : ps) line(depth, "param " + p.name.text + ": " + p.type.text, p.span);
  }

  static std::string join(const std::vector<Name>& names, const char* sep = ", ") {
    std::string s;
    for (const Name& n : names) s += (s.empty() ? "" : sep) + n.text;
    return s;
  }

  // ---------- inline forms (expressions and literals read best as source)

  static std::string number(const NumberExpr& n) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", n.value);
    // Shortest form that reads back the same value.
    for (int precision = 1; precision <= 17; ++precision) {
      char candidate[32];
      std::snprintf(candidate, sizeof candidate, "%.*g", precision, n.value);
      if (std::strtod(candidate, nullptr) == n.value) {
        std::snprintf(buffer, sizeof buffer, "%s", candidate);
        break;
      }
    }
    return buffer + n.unit;
  }

  static std::string expr(const Expr* e) {
    if (e == nullptr) return "<none>";
    return std::visit([](const auto& n) { return exprNode(n); }, e->node);
  }
  static std::string exprNode(const NumberExpr& n) { return number(n); }
  static std::string exprNode(const NameExpr& n) { return n.name.text; }
  static std::string exprNode(const KeypointExpr& n) { return n.object.text + "." + n.keypoint.text; }
  static std::string exprNode(const StringExpr& n) { return quote(n.value); }
  static std::string exprNode(const NegateExpr& n) { return "-" + expr(n.operand.get()); }
  static std::string exprNode(const CallExpr& n) { return call(n); }
  static std::string exprNode(const TupleExpr& n) { return "(" + list(n.elements) + ")"; }
  static std::string list(const std::vector<ExprPtr>& es) {
    std::string s;
    for (const ExprPtr& e : es) s += (s.empty() ? "" : ", ") + expr(e.get());
    return s;
  }
  static std::string call(const CallExpr& c) { return c.callee.text + "(" + list(c.args) + ")"; }

  static std::string literal(const Literal& l) {
    std::string s = l.negated ? "not " : "";
    s += l.predicate.text + "(";
    for (std::size_t i = 0; i < l.args.size(); ++i) s += (i ? ", " : "") + l.args[i].name.text;
    return s + ")";
  }

  // ---------- declarations

  void decl(const TypeDecl& t, const std::optional<DocComment>& d) {
    std::string s = "type " + join(t.names);
    if (t.parent) s += " : " + t.parent->text;
    if (!t.keypoints.empty()) s += " keypoints(" + join(t.keypoints) + ")";
    line(1, s, t.span);
    doc(d);
  }
  void decl(const SenseDecl& s, const std::optional<DocComment>& d) {
    line(1, "sense " + s.name.text, s.span);
    doc(d);
    params(s.params, 2);
  }
  void decl(const PrimitiveDecl& p, const std::optional<DocComment>& d) {
    line(1, "primitive " + p.name.text + (p.result ? " -> " + p.result->text : ""), p.span);
    doc(d);
    params(p.params, 2);
  }
  void decl(const PredicateDecl& p, const std::optional<DocComment>& d) {
    line(1, "predicate " + p.name.text, p.span);
    doc(d);
    params(p.params, 2);
    if (p.sense) line(2, "sense " + p.sense->sense.text + "(" + join(p.sense->args) + ")", p.sense->span);
  }
  void literals(const char* kind, const std::optional<LiteralList>& l) {
    if (!l) return;
    line(2, std::string(kind) + (l->hole ? " ?" : ""), l->span);
    for (const Literal& lit : l->literals) line(3, literal(lit), lit.span);
  }
  void decl(const ActionDecl& a, const std::optional<DocComment>& d) {
    line(1, "action " + a.name.text, a.span);
    doc(d);
    params(a.params, 2);
    literals("pre", a.pre);
    literals("add", a.add);
    literals("del", a.del);
    if (!a.policies.empty()) line(2, "policy " + join(a.policies, " | "));
    if (a.cost) line(2, "cost " + number(NumberExpr{*a.cost, "", {}}), a.cost_span);
  }
  void decl(const PolicyDecl& p, const std::optional<DocComment>& d) {
    line(1, "policy " + p.name.text, p.span);
    doc(d);
    params(p.params, 2);
    for (const HyperParamDecl& h : p.hyperparams) {
      std::string s = "hyperparam " + h.name.text + ": " + h.kind.text;
      if (h.range) s += " in [" + expr(h.range->first.get()) + ", " + expr(h.range->second.get()) + "]";
      if (!h.choices.empty()) s += " in {" + list(h.choices) + "}";
      if (h.default_value) s += " = " + expr(h.default_value.get());
      line(2, s, h.span);
    }
    for (const CallExpr& c : p.steps) line(2, "step " + call(c), c.span);
  }
  void decl(const SceneDecl& s, const std::optional<DocComment>& d) {
    line(1, "scene " + s.name.text, s.span);
    doc(d);
    for (const SceneItem& i : s.items) {
      const char* kind = i.kind == SceneItemKind::Robot ? "robot"
                       : i.kind == SceneItemKind::Fixture ? "fixture" : "object";
      std::string text = std::string(kind) + " " + i.name.text + ": " + i.type.text + " = " + call(i.shape);
      if (i.position) text += " at " + expr(i.position.get());
      line(2, text, i.span);
      for (const SceneProperty& p : i.properties)
        line(3, p.key.text + (p.sub_name ? " " + p.sub_name->text + " =" : "") + " " + expr(p.value.get()),
             p.span);
    }
  }
  void decl(const TaskSetDecl& t, const std::optional<DocComment>& d) {
    line(1, "tasks " + t.name.text + (t.scene ? " in " + t.scene->text : ""), t.span);
    doc(d);
    for (const ObjectDecl& o : t.objects) line(2, "objects " + join(o.names) + ": " + o.type.text, o.span);
    if (!t.init.empty() || t.init_span.valid()) {
      line(2, "init", t.init_span);
      for (const Literal& l : t.init) line(3, literal(l), l.span);
    }
    for (const TaskDecl& task : t.tasks) {
      line(2, "task " + task.name.text, task.span);
      for (const Literal& l : task.goal) line(3, literal(l), l.span);
    }
  }

  const File& file_;
  const SourceMap& sources_;
  std::ostringstream out_;
};

}  // namespace

std::string dump(const File& file, const SourceMap& sources) { return Dumper(file, sources).run(); }

}  // namespace btgc::ast
